//! The race's results as the page reads them, folded in from the runs' reports: for each
//! agent, the sum of rewards per episode averaged over its seeds (only as far as every seed
//! has got, so the curve grows from the left), and each seed's greedy path now: on firm ground
//! the walk its greedy policy makes, on slippery ground one episode of it sampled with the
//! run's seed, at most [`GREEDY_EPISODE_CAP`] moves (both as the command line reports them).
//!
//! Reports may come in any order (one thread round robin, or workers finishing when they
//! finish): each episode's mean is taken over the seeds in seed order once all of them have
//! reached it, so the numbers do not depend on the order.

use icepole::agents::{TdAlgorithm, rollout};
use icepole::env::cliff_walking::{CliffWalking, Walk, walk};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use super::path_kind::PathKind;
use super::race_config::agent_index;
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
    /// Seeds whose run is over.
    finished: usize,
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
            finished: 0,
        };
        Tally {
            agents: [agent.clone(), agent.clone(), agent],
            seeds,
            slippery,
        }
    }

    /// Folds in one report. Reports of a seed must come in episode order (each run's do);
    /// a report that does not follow on from the last one is ignored.
    pub fn absorb(&mut self, report: RunReport) {
        let agent = &mut self.agents[agent_index(report.spec.algorithm)];
        let seed = report.spec.seed_index;
        let Some(sums) = agent.per_seed.get_mut(seed) else {
            return;
        };
        if report.first_episode != sums.len() {
            return;
        }
        sums.extend_from_slice(&report.reward_sums);
        agent.walks[seed] = greedy_walk(&report.policy, self.slippery, report.spec.seed);
        if report.finished {
            agent.finished += 1;
        }
        let reached = agent.per_seed.iter().map(Vec::len).min().unwrap_or(0);
        while agent.means.len() < reached {
            let episode = agent.means.len();
            let total: f64 = agent.per_seed.iter().map(|s| s[episode]).sum();
            agent.means.push(total / self.seeds as f64);
        }
    }

    /// `algorithm`'s sum of rewards per episode, averaged over the seeds, for the episodes
    /// every seed has finished.
    pub fn means(&self, algorithm: TdAlgorithm) -> &[f64] {
        &self.agents[agent_index(algorithm)].means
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
        self.agents.iter().all(|a| a.finished >= self.seeds)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cliff_walking::race_config::RunSpec;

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
        // A report that skips episodes is refused; the next one in order is taken.
        t.absorb(report(TdAlgorithm::Sarsa, 0, 5, &[-1.0]));
        t.absorb(report(TdAlgorithm::Sarsa, 0, 1, &[-40.0, -50.0]));
        assert_eq!(t.means(TdAlgorithm::Sarsa), [-20.0, -30.0, -30.0]);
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
}
