//! One agent on one seed: the core's learner on CliffWalking with its own RNG, stepped an
//! episode at a time, reporting what it learnt since its last report.

use icepole::agents::{QLearning, QTable};
use icepole::env::cliff_walking::CliffWalking;
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use super::race_config::{RaceConfig, RunSpec};

/// The most environment steps one run may take, as on the command line: CliffWalking has no
/// time limit, and a wandering agent (a tiny alpha, say) could otherwise walk for hours. The
/// book's 500 episodes take some 15,000 steps.
pub const MAX_STEPS_PER_RUN: u64 = 10_000_000;

/// What a run has learnt since its last report.
#[derive(Debug, Clone, PartialEq)]
pub struct RunReport {
    /// Which run.
    pub spec: RunSpec,
    /// The index of the first episode in `reward_sums`.
    pub first_episode: usize,
    /// The sums of rewards of the episodes finished since the last report, in order.
    pub reward_sums: Vec<f64>,
    /// The greedy action in every state now (lowest action on ties).
    pub policy: Vec<usize>,
    /// Whether the run is over (every episode run, or the step limit reached).
    pub finished: bool,
}

/// One run in progress.
#[derive(Debug, Clone)]
pub struct CliffRun {
    spec: RunSpec,
    learner: QLearning<CliffWalking>,
    rng: Pcg64,
    reported: usize,
}

impl CliffRun {
    /// A fresh run of `spec` with the race's settings; the core's message if they are wrong.
    pub fn new(config: &RaceConfig, spec: RunSpec) -> Result<CliffRun, String> {
        let env = CliffWalking::new(config.slippery);
        let learner =
            QLearning::new(env, config.learner(spec.algorithm)).map_err(|e| e.to_string())?;
        Ok(CliffRun {
            spec,
            learner,
            rng: Pcg64::seed_from_u64(spec.seed),
            reported: 0,
        })
    }

    /// Steps until the episode in progress ends or `max_steps` steps are taken; returns the
    /// steps taken (0 once the run is over).
    pub fn advance_episode(&mut self, max_steps: usize) -> usize {
        let mut taken = 0;
        while taken < max_steps && !self.is_finished() {
            let Some(update) = self.learner.step(&mut self.rng) else {
                break;
            };
            taken += 1;
            if update.terminated || update.truncated {
                break;
            }
        }
        taken
    }

    /// Finished episodes.
    pub fn episodes(&self) -> usize {
        self.learner.episode()
    }

    /// Whether the run is over: every episode run, or [`MAX_STEPS_PER_RUN`] steps taken.
    pub fn is_finished(&self) -> bool {
        self.learner.is_finished() || self.hit_step_limit()
    }

    /// Whether the run stopped at [`MAX_STEPS_PER_RUN`] before its last episode.
    pub fn hit_step_limit(&self) -> bool {
        !self.learner.is_finished() && self.learner.env_steps() >= MAX_STEPS_PER_RUN
    }

    /// The table learnt so far.
    pub fn q_table(&self) -> &QTable {
        self.learner.q_table()
    }

    /// Which run this is.
    pub fn spec(&self) -> RunSpec {
        self.spec
    }

    /// The episodes finished since the last report and the greedy policy now.
    pub fn report(&mut self) -> RunReport {
        let sums = self.learner.reward_sums();
        let first_episode = self.reported.min(sums.len());
        self.reported = sums.len();
        RunReport {
            spec: self.spec,
            first_episode,
            reward_sums: sums[first_episode..].to_vec(),
            policy: self.learner.q_table().greedy_policy(),
            finished: self.is_finished(),
        }
    }
}

#[cfg(test)]
mod tests {
    use icepole::agents::TdAlgorithm;

    use super::*;
    use crate::settings::{Lesson, Settings};

    fn config(episodes: u32) -> RaceConfig {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        RaceConfig::from_settings(&Settings { episodes, ..s })
    }

    fn spec(algorithm: TdAlgorithm, seed: u64) -> RunSpec {
        RunSpec {
            algorithm,
            seed_index: 0,
            seed,
        }
    }

    /// The core's run, whole, is the reference: slicing it into episodes and reports must not
    /// change a single number.
    #[test]
    fn reports_in_slices_add_up_to_the_whole_run() {
        let c = config(60);
        let mut whole =
            QLearning::new(CliffWalking::new(false), c.learner(TdAlgorithm::Sarsa)).unwrap();
        whole.run(&mut Pcg64::seed_from_u64(4));
        let mut run = CliffRun::new(&c, spec(TdAlgorithm::Sarsa, 4)).unwrap();
        let mut sums = Vec::new();
        while !run.is_finished() {
            run.advance_episode(7);
            let report = run.report();
            assert_eq!(report.first_episode, sums.len());
            sums.extend(report.reward_sums);
        }
        assert_eq!(sums, whole.reward_sums());
        assert_eq!(run.report().policy, whole.q_table().greedy_policy());
        assert!(run.report().finished && run.report().reward_sums.is_empty());
    }

    #[test]
    fn an_episode_ends_at_the_goal_and_bad_settings_get_the_cores_message() {
        let mut run = CliffRun::new(&config(5), spec(TdAlgorithm::QLearning, 0)).unwrap();
        while run.episodes() == 0 {
            run.advance_episode(1_000_000);
        }
        assert_eq!(run.episodes(), 1);
        let bad = RaceConfig {
            alpha: 0.0,
            ..config(5)
        };
        let err = CliffRun::new(&bad, spec(TdAlgorithm::Sarsa, 0)).unwrap_err();
        assert!(err.contains("alpha"), "{err}");
    }
}
