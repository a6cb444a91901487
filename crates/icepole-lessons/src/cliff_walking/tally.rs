//! The race's results as the page reads them, folded in from the runs' reports: for each
//! agent, the sum of rewards per episode averaged over its seeds (only as far as every seed
//! has got, so the curve grows from the left), and each seed's greedy path now: on firm ground
//! the walk its greedy policy makes, on slippery ground one episode of it sampled with the
//! run's seed, at most [`GREEDY_EPISODE_CAP`] moves (both as the command line reports them).
//!
//! Reports may come in any order (one thread round robin, or workers finishing when they
//! finish): each episode's mean is taken over the seeds in seed order once all of them have
//! reached it, so the numbers do not depend on the order. A run may also report episodes the
//! tally has already (a worker starts a run from its seed after the page stepped it): a run
//! is the same wherever it runs, so those are skipped. A seed whose run failed is left out of
//! its agent's means, and the other seeds go on.

use icepole::agents::{TdAlgorithm, rollout};
use icepole::env::cliff_walking::{CliffWalking, Walk, walk};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use super::path_kind::PathKind;
use super::race_config::{RunSpec, agent_index};
use super::run::RunReport;

/// One agent's results.
#[derive(Debug, Clone, PartialEq, Default)]
struct AgentTally {
    /// Each seed's sums of rewards so far.
    per_seed: Vec<Vec<f64>>,
    /// The mean over seeds of each episode every seed has finished.
    means: Vec<f64>,
    /// Each seed's latest greedy path, once it has reported.
    walks: Vec<Option<Walk>>,
    /// Whether each seed's run is over (every episode run, the step limit, or a failure).
    finished: Vec<bool>,
    /// Whether each seed's run failed; its sums are left out of the means.
    failed: Vec<bool>,
}

impl AgentTally {
    /// Extends the means as far as every seed that has not failed has got, each the mean
    /// over those seeds in seed order.
    fn extend_means(&mut self) {
        let live = || {
            self.per_seed
                .iter()
                .zip(&self.failed)
                .filter(|(_, failed)| !**failed)
                .map(|(sums, _)| sums)
        };
        let count = live().count();
        let reached = live().map(Vec::len).min().unwrap_or(0);
        let mut means = Vec::new();
        for episode in self.means.len()..reached {
            let total: f64 = live().map(|s| s[episode]).sum();
            means.push(total / count as f64);
        }
        self.means.extend(means);
    }
}

/// The most moves of a sampled greedy episode on slippery ground (the command line's cap).
pub const GREEDY_EPISODE_CAP: usize = 1000;

/// Where `policy` goes from the start, as the page draws it: on firm ground its certain walk
/// (to the goal, or to the first state it comes back to), on slippery ground one episode
/// sampled from a fresh generator seeded with `seed`, at most [`GREEDY_EPISODE_CAP`] moves.
/// `None` if `policy` is not one action in `0..4` per state.
pub fn greedy_walk(policy: &[usize], slippery: bool, seed: u64) -> Option<Walk> {
    if !slippery {
        return walk(policy);
    }
    let (mut env, mut rng) = (CliffWalking::new(true), Pcg64::seed_from_u64(seed));
    rollout(&mut env, policy, GREEDY_EPISODE_CAP, &mut rng).map(|e| Walk {
        reaches_goal: e.terminated,
        total_reward: e.total_reward,
        states: e.states,
    })
}

/// A distinct greedy path and how many seeds took it.
#[derive(Debug, Clone, PartialEq)]
pub struct PathGroup {
    /// The states, from the start.
    pub walk: Walk,
    /// Which way it goes.
    pub kind: PathKind,
    /// How many seeds' greedy policies walk it.
    pub count: usize,
}

/// The results of every run so far.
#[derive(Debug, Clone, PartialEq)]
pub struct Tally {
    agents: [AgentTally; 3],
    seeds: usize,
    /// Whether greedy episodes are sampled on slippery ground.
    slippery: bool,
}

impl Tally {
    /// An empty tally for `seeds` runs per agent on slippery or firm ground.
    pub fn new(seeds: usize, slippery: bool) -> Tally {
        let agent = AgentTally {
            per_seed: vec![Vec::new(); seeds],
            means: Vec::new(),
            walks: vec![None; seeds],
            finished: vec![false; seeds],
            failed: vec![false; seeds],
        };
        Tally {
            agents: [agent.clone(), agent.clone(), agent],
            seeds,
            slippery,
        }
    }

    /// Folds in one report. Reports of a seed must come in episode order (each run's do),
    /// but may repeat episodes already known, which are skipped; a report that leaves a gap
    /// after the known ones, or names no seed of the race, changes nothing. Returns whether
    /// the report was taken.
    pub fn absorb(&mut self, report: RunReport) -> bool {
        let slippery = self.slippery;
        let agent = &mut self.agents[agent_index(report.spec.algorithm)];
        let seed = report.spec.seed_index;
        let Some(sums) = agent.per_seed.get_mut(seed) else {
            return false;
        };
        let known = sums.len();
        if report.first_episode > known || agent.failed[seed] {
            return false;
        }
        let reported = report.first_episode + report.reward_sums.len();
        let new = report.reward_sums.get(known - report.first_episode..);
        sums.extend_from_slice(new.unwrap_or_default());
        // A report behind what is known (a restarted run catching up) has an older policy.
        if reported >= known {
            agent.walks[seed] = greedy_walk(&report.policy, slippery, report.spec.seed);
        }
        agent.finished[seed] |= report.finished && reported >= known;
        agent.extend_means();
        true
    }

    /// Ends `spec`'s run with a failure: its seed is left out of its agent's means and paths.
    pub fn fail(&mut self, spec: RunSpec) {
        let agent = &mut self.agents[agent_index(spec.algorithm)];
        if spec.seed_index >= agent.per_seed.len() {
            return;
        }
        agent.failed[spec.seed_index] = true;
        agent.finished[spec.seed_index] = true;
        agent.walks[spec.seed_index] = None;
        // The means so far counted the failed seed: take them again over the others.
        agent.means.clear();
        agent.extend_means();
    }

    /// The episodes `spec`'s run has reported.
    pub fn episodes_of(&self, spec: RunSpec) -> usize {
        let agent = &self.agents[agent_index(spec.algorithm)];
        agent.per_seed.get(spec.seed_index).map_or(0, Vec::len)
    }

    /// Whether `spec`'s run is over (or failed).
    pub fn is_run_finished(&self, spec: RunSpec) -> bool {
        let agent = &self.agents[agent_index(spec.algorithm)];
        agent.finished.get(spec.seed_index).copied().unwrap_or(true)
    }

    /// Runs that are over with fewer than `episodes` episodes and did not fail: they stopped
    /// at the step limit.
    pub fn stopped_runs(&self, episodes: usize) -> usize {
        let stopped = |a: &AgentTally| {
            (0..self.seeds)
                .filter(|&i| a.finished[i] && !a.failed[i] && a.per_seed[i].len() < episodes)
                .count()
        };
        self.agents.iter().map(stopped).sum()
    }

    /// Episodes reported by all runs together.
    pub fn known_episodes(&self) -> usize {
        let agent = |a: &AgentTally| a.per_seed.iter().map(Vec::len).sum::<usize>();
        self.agents.iter().map(agent).sum()
    }

    /// `algorithm`'s sum of rewards per episode, averaged over the seeds, for the episodes
    /// every seed has finished.
    pub fn means(&self, algorithm: TdAlgorithm) -> &[f64] {
        &self.agents[agent_index(algorithm)].means
    }

    /// What the chart draws for `algorithm`: [`Self::means`], and past them, while some of
    /// its runs have not got as far, the mean over those of its runs that are over (each
    /// episode over the runs that reached it, in seed order). Runs in workers land whole, so
    /// without this the curve would stay empty until the last of them landed; once every run
    /// is over it is [`Self::means`] again.
    pub fn curve(&self, algorithm: TdAlgorithm) -> Vec<f64> {
        let a = &self.agents[agent_index(algorithm)];
        if a.finished.iter().all(|f| *f) {
            // (A run stopped at the step limit ends the means early, and the curve with them.)
            return a.means.clone();
        }
        let over: Vec<&Vec<f64>> = (0..self.seeds)
            .filter(|&i| a.finished[i] && !a.failed[i])
            .map(|i| &a.per_seed[i])
            .collect();
        let longest = over.iter().map(|s| s.len()).max().unwrap_or(0);
        let mut curve = a.means.clone();
        for episode in curve.len()..longest {
            let reached = over.iter().filter_map(|s| s.get(episode));
            let (sum, n) = reached.fold((0.0, 0), |(sum, n), v| (sum + v, n + 1));
            curve.push(sum / f64::from(n));
        }
        curve
    }

    /// How many runs, of every agent, are over (failed ones included).
    pub fn runs_over(&self) -> usize {
        let over = |a: &AgentTally| a.finished.iter().filter(|f| **f).count();
        self.agents.iter().map(over).sum()
    }

    /// The mean of the last `window` values of [`Self::means`] (fewer if fewer), `None`
    /// before the first episode.
    pub fn recent_mean(&self, algorithm: TdAlgorithm, window: usize) -> Option<f64> {
        let means = self.means(algorithm);
        let tail = &means[means.len().saturating_sub(window.max(1))..];
        (!tail.is_empty()).then(|| tail.iter().sum::<f64>() / tail.len() as f64)
    }

    /// `algorithm`'s distinct greedy paths, the most common first (ties in the order the
    /// seeds first took them).
    pub fn paths(&self, algorithm: TdAlgorithm) -> Vec<PathGroup> {
        let mut groups: Vec<PathGroup> = Vec::new();
        for w in self.agents[agent_index(algorithm)].walks.iter().flatten() {
            match groups.iter().position(|g| g.walk.states == w.states) {
                Some(mut i) => {
                    groups[i].count += 1;
                    // Keep the most common first: move it up past groups it now outnumbers.
                    while i > 0 && groups[i - 1].count < groups[i].count {
                        groups.swap(i - 1, i);
                        i -= 1;
                    }
                }
                None => groups.push(PathGroup {
                    walk: w.clone(),
                    kind: PathKind::of(w),
                    count: 1,
                }),
            }
        }
        groups
    }

    /// How many of `algorithm`'s seeds' greedy paths go each way, in [`PathKind::ALL`]'s
    /// order.
    pub fn kind_counts(&self, algorithm: TdAlgorithm) -> [usize; 4] {
        let mut counts = [0; 4];
        for w in self.agents[agent_index(algorithm)].walks.iter().flatten() {
            let kind = PathKind::of(w);
            if let Some(i) = PathKind::ALL.iter().position(|&k| k == kind) {
                counts[i] += 1;
            }
        }
        counts
    }

    /// Seeds per agent.
    pub fn seeds(&self) -> usize {
        self.seeds
    }

    /// Episodes every run of every agent has finished.
    pub fn episodes_done(&self) -> usize {
        self.agents.iter().map(|a| a.means.len()).min().unwrap_or(0)
    }

    /// Whether every run of every agent is over.
    pub fn is_finished(&self) -> bool {
        self.agents.iter().all(|a| a.finished.iter().all(|f| *f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn report(algorithm: TdAlgorithm, seed_index: usize, first: usize, sums: &[f64]) -> RunReport {
        // Up from the start, along row 2, down to the goal: the edge.
        let mut policy = vec![0; 48];
        policy[24..35].fill(1);
        policy[35] = 2;
        RunReport {
            spec: RunSpec {
                algorithm,
                seed_index,
                seed: seed_index as u64,
            },
            first_episode: first,
            reward_sums: sums.to_vec(),
            policy,
            finished: false,
        }
    }

    #[test]
    fn the_mean_grows_only_as_far_as_every_seed_has_got_in_any_order() {
        let mut t = Tally::new(2, false);
        t.absorb(report(TdAlgorithm::Sarsa, 1, 0, &[-30.0, -20.0, -10.0]));
        assert!(t.means(TdAlgorithm::Sarsa).is_empty());
        t.absorb(report(TdAlgorithm::Sarsa, 0, 0, &[-10.0]));
        assert_eq!(t.means(TdAlgorithm::Sarsa), [-20.0]);
        // A report that skips episodes is refused; the next one in order is taken, and one
        // that repeats known episodes (a run started again) adds only the new ones.
        assert!(!t.absorb(report(TdAlgorithm::Sarsa, 0, 5, &[-1.0])));
        t.absorb(report(TdAlgorithm::Sarsa, 0, 0, &[-10.0, -40.0, -50.0]));
        assert_eq!(t.means(TdAlgorithm::Sarsa), [-20.0, -30.0, -30.0]);
        assert_eq!(
            (
                t.episodes_of(report(TdAlgorithm::Sarsa, 0, 0, &[]).spec),
                t.known_episodes()
            ),
            (3, 6)
        );
        assert_eq!(t.recent_mean(TdAlgorithm::Sarsa, 2), Some(-30.0));
        assert_eq!(t.recent_mean(TdAlgorithm::QLearning, 2), None);
        assert_eq!(t.episodes_done(), 0, "Q-learning has not reported yet");
        let paths = t.paths(TdAlgorithm::Sarsa);
        assert_eq!(
            (paths.len(), paths[0].count, paths[0].kind),
            (1, 2, PathKind::Edge)
        );
        assert_eq!(t.kind_counts(TdAlgorithm::Sarsa), [2, 0, 0, 0]);
        assert!(!t.is_finished());
    }

    #[test]
    fn while_runs_land_whole_the_curve_averages_those_over() {
        let over = |seed, sums: &[f64]| RunReport {
            finished: true,
            ..report(TdAlgorithm::QLearning, seed, 0, sums)
        };
        let mut t = Tally::new(3, false);
        t.absorb(over(2, &[-30.0, -20.0]));
        assert!(
            t.means(TdAlgorithm::QLearning).is_empty(),
            "seeds 0 and 1 have not run"
        );
        assert_eq!(t.curve(TdAlgorithm::QLearning), [-30.0, -20.0]);
        assert_eq!(t.runs_over(), 1);
        // Seed 0 over and seed 1 under way: where every seed has got, the mean over all of
        // them; past that, over the runs that are over.
        t.absorb(report(TdAlgorithm::QLearning, 1, 0, &[-100.0]));
        t.absorb(over(0, &[-10.0, -40.0]));
        assert_eq!(t.curve(TdAlgorithm::QLearning), [-140.0 / 3.0, -30.0]);
        assert!(t.curve(TdAlgorithm::Sarsa).is_empty());
        // Every run over: the means over every seed, and nothing past where one stopped.
        t.absorb(over(1, &[-100.0]));
        assert_eq!(t.means(TdAlgorithm::QLearning), [-140.0 / 3.0]);
        assert_eq!(t.curve(TdAlgorithm::QLearning), [-140.0 / 3.0]);
    }

    #[test]
    fn a_failed_seed_is_left_out_and_the_others_finish_the_race() {
        let mut t = Tally::new(2, false);
        let finish = |mut r: RunReport| {
            r.finished = true;
            r
        };
        for a in TdAlgorithm::ALL {
            t.absorb(finish(report(a, 0, 0, &[-10.0, -20.0])));
        }
        t.absorb(report(TdAlgorithm::QLearning, 1, 0, &[-30.0]));
        assert_eq!(t.means(TdAlgorithm::QLearning), [-20.0]);
        t.fail(report(TdAlgorithm::QLearning, 1, 0, &[]).spec);
        assert_eq!(t.means(TdAlgorithm::QLearning), [-10.0, -20.0]);
        assert_eq!(t.kind_counts(TdAlgorithm::QLearning), [1, 0, 0, 0]);
        assert!(!t.absorb(report(TdAlgorithm::QLearning, 1, 1, &[-1.0])));
        for a in [TdAlgorithm::Sarsa, TdAlgorithm::ExpectedSarsa] {
            t.absorb(finish(report(a, 1, 0, &[-10.0])));
        }
        assert!(t.is_finished());
        assert_eq!(
            t.stopped_runs(2),
            2,
            "the two one-episode runs, not the failed one"
        );
    }
}
