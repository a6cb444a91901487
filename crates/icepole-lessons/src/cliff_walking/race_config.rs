//! What a CliffWalking race runs: each of the three agents on the same seeds, with the
//! learner's alpha, gamma, epsilon, episodes and ground.

use icepole::agents::{Exploration, QLearningConfig, TdAlgorithm};

use crate::settings::Settings;

/// The most episodes per run the page runs. The page holds every run at once (up to 300 of
/// them) with each episode's sum of rewards, so the core's limit of 100,000 would take
/// hundreds of megabytes; 2000 is four times the book's 500.
pub const MAX_RACE_EPISODES: u32 = 2000;

/// The settings every run of a race shares.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RaceConfig {
    /// The learning rate.
    pub alpha: f64,
    /// The discount.
    pub gamma: f64,
    /// The chance of a random action.
    pub epsilon: f64,
    /// Episodes per run.
    pub episodes: usize,
    /// Whether the ground is slippery (`CliffWalkingSlippery-v1`).
    pub slippery: bool,
    /// The seed of each agent's first run; run `k` uses `first_seed + k` (wrapping).
    pub first_seed: u64,
    /// Runs per agent.
    pub seeds: usize,
}

/// One run of a race: an agent and a seed. Plain data, so it can be handed to a worker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunSpec {
    /// The update rule.
    pub algorithm: TdAlgorithm,
    /// Which of the race's seeds, from 0.
    pub seed_index: usize,
    /// The seed itself.
    pub seed: u64,
}

impl RaceConfig {
    /// The race the settings describe, with at most [`MAX_RACE_EPISODES`] episodes.
    pub fn from_settings(s: &Settings) -> RaceConfig {
        RaceConfig {
            alpha: s.alpha,
            gamma: s.gamma,
            epsilon: s.epsilon,
            episodes: s.episodes.min(MAX_RACE_EPISODES) as usize,
            slippery: s.slippery,
            first_seed: s.seed,
            seeds: s.seeds.max(1) as usize,
        }
    }

    /// Whether the settings ask for more episodes than the page runs.
    pub fn clamps_episodes(s: &Settings) -> bool {
        s.episodes > MAX_RACE_EPISODES
    }

    /// The learner's settings for `algorithm`: epsilon-greedy with random tie-breaking, as in
    /// the book and the command line.
    pub fn learner(&self, algorithm: TdAlgorithm) -> QLearningConfig {
        QLearningConfig {
            algorithm,
            alpha: self.alpha,
            gamma: self.gamma,
            episodes: self.episodes,
            exploration: Exploration::EpsilonGreedyRandomTies {
                epsilon: self.epsilon,
            },
            ..QLearningConfig::cliff_walking(algorithm)
        }
    }

    /// Every run, agent by agent in [`TdAlgorithm::ALL`]'s order, seed by seed.
    pub fn specs(&self) -> Vec<RunSpec> {
        TdAlgorithm::ALL
            .into_iter()
            .flat_map(|algorithm| {
                (0..self.seeds).map(move |seed_index| RunSpec {
                    algorithm,
                    seed_index,
                    seed: self.first_seed.wrapping_add(seed_index as u64),
                })
            })
            .collect()
    }
}

/// The index of `algorithm` in [`TdAlgorithm::ALL`] (the page's order: Q-learning, SARSA,
/// Expected SARSA).
pub fn agent_index(algorithm: TdAlgorithm) -> usize {
    TdAlgorithm::ALL
        .iter()
        .position(|&a| a == algorithm)
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::settings::Lesson;

    #[test]
    fn every_agent_gets_the_same_seeds_and_the_books_settings_by_default() {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        let config = RaceConfig::from_settings(&Settings {
            seed: u64::MAX,
            seeds: 2,
            ..s
        });
        let seeds: Vec<(usize, u64)> = config
            .specs()
            .iter()
            .map(|r| (agent_index(r.algorithm), r.seed))
            .collect();
        assert_eq!(
            seeds,
            [
                (0, u64::MAX),
                (0, 0),
                (1, u64::MAX),
                (1, 0),
                (2, u64::MAX),
                (2, 0)
            ]
        );
        assert_eq!(
            config.learner(TdAlgorithm::Sarsa),
            QLearningConfig::cliff_walking(TdAlgorithm::Sarsa)
        );
    }

    #[test]
    fn the_page_runs_at_most_its_own_episodes() {
        let s = Settings {
            episodes: 100_000,
            ..Settings::default()
        };
        assert!(RaceConfig::clamps_episodes(&s));
        assert_eq!(
            RaceConfig::from_settings(&s).episodes,
            MAX_RACE_EPISODES as usize
        );
    }
}
