//! A partially observable lake: the agent is told its row and nothing else. On the 4 x 4 map
//! no rule "in row r, do a" reaches the goal (the agent enters row 2, counting from 0, at its
//! first square, and must step Right and then Down there: two actions in one row), so the
//! same Q-learning that masters firm ice fails here: the observation, not the learner, is what
//! is missing.

use icepole::agents::{QLearning, RewardsLine, bucket_goal_counts};
use icepole::env::frozen_lake::{Direction, FrozenLake, Map};
use icepole::env::time_limit::TimeLimit;
use icepole::env::{Environment, Step};
use icepole::mdp::TabularEnvironment;
use icepole::rng::Pcg64;
use rand_core::Rng;
use rand_core::SeedableRng as _;

use super::training::{config, returns_of};
use crate::prediction::{Outcome, Question};
use crate::settings::lesson_defaults::FROZEN_LAKE;

/// FrozenLake (with its time limit) seen through its row alone.
#[derive(Debug, Clone)]
pub struct RowOnly {
    env: TimeLimit<FrozenLake>,
    cols: usize,
}

impl RowOnly {
    /// `env`'s lake, observed by row.
    pub fn new(env: FrozenLake) -> RowOnly {
        let cols = env.map().cols().max(1);
        RowOnly {
            env: env.with_time_limit(),
            cols,
        }
    }
}

impl Environment for RowOnly {
    type Observation = usize;
    type Action = Direction;

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        self.env.reset(rng) / self.cols
    }

    fn step<R: Rng + ?Sized>(&mut self, action: Direction, rng: &mut R) -> Step<usize> {
        let step = self.env.step(action, rng);
        Step {
            observation: step.observation / self.cols,
            ..step
        }
    }
}

impl TabularEnvironment for RowOnly {
    fn n_states(&self) -> usize {
        self.env.inner().map().rows()
    }

    fn n_actions(&self) -> usize {
        4
    }

    fn action(&self, index: usize) -> Option<Direction> {
        Direction::try_from(index).ok()
    }
}

/// The lesson's training on firm ice seen by row: goal counts per tenth.
pub fn row_only_counts(seed: u64) -> Result<Vec<usize>, String> {
    let settings = FROZEN_LAKE.settings(false, seed);
    let env = RowOnly::new(FrozenLake::new(Map::four_by_four(), false));
    let mut run = QLearning::new(env, config(&settings)).map_err(|e| e.to_string())?;
    run.run(&mut Pcg64::seed_from_u64(seed));
    Ok(bucket_goal_counts(run.returns(), 10))
}

/// Episodes per tenth of the lesson's run.
const TENTH: usize = FROZEN_LAKE.episodes as usize / 10;

/// The question.
pub fn question(seed: u64) -> Question {
    Question {
        id: "lake-row",
        text: format!(
            "Now the agent is told only which row it is in (0 to 3), not its column. Same firm \
             ice, same training (seed {seed}). Of the last {TENTH} episodes, how many reach the \
             goal?"
        ),
        choices: vec![
            "Nearly all, as with the full state (190 or more)".to_string(),
            "About half (50 to 189)".to_string(),
            "Hardly any (fewer than 50)".to_string(),
        ],
        run_label: "Run it: row only".to_string(),
    }
}

/// The run's answer, beside the full-state run with the same seed.
pub fn outcome(seed: u64) -> Result<Outcome, String> {
    let partial = row_only_counts(seed)?;
    let s = FROZEN_LAKE.settings(false, seed);
    let full = bucket_goal_counts(&returns_of(&Map::four_by_four(), false, seed, &s), 10);
    let last = partial.last().copied().unwrap_or(0);
    let answer = match last {
        190.. => 0,
        50..190 => 1,
        _ => 2,
    };
    Ok(Outcome {
        answer,
        because: format!(
            "Seeing its row only: {} ({last} in the last tenth). Seeing its square: {}. With \
             one action per row, no policy can cross this lake: in row 2 the agent must step \
             Right and then Down, and it cannot tell those squares apart.",
            RewardsLine(&partial),
            RewardsLine(&full)
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_row_is_the_observation_and_the_table_has_a_row_per_lake_row() {
        let mut env = RowOnly::new(FrozenLake::new(Map::four_by_four(), false));
        let mut rng = Pcg64::seed_from_u64(0);
        assert_eq!(env.reset(&mut rng), 0);
        assert_eq!(env.step(Direction::Right, &mut rng).observation, 0);
        assert_eq!(env.step(Direction::Down, &mut rng).observation, 1);
        assert_eq!(env.n_states(), 4);
    }

    #[test]
    fn seeing_only_its_row_the_agent_cannot_learn_the_lake() {
        for seed in [0, 1, 2] {
            let o = outcome(seed).unwrap();
            let partial = row_only_counts(seed).unwrap();
            assert!(partial[9] < 50, "seed {seed}: {partial:?}");
            assert_eq!(o.answer, 2);
            assert!(o.because.contains(&RewardsLine(&partial).to_string()));
        }
    }

    #[test]
    fn no_policy_on_rows_reaches_the_goal() {
        // Every one of the 4^4 rules "in row r, do a" walked on firm ice: none reaches G.
        for code in 0..256usize {
            let rule: Vec<Direction> = (0..4)
                .map(|r| Direction::ALL[(code >> (2 * r)) & 3])
                .collect();
            let mut env = RowOnly::new(FrozenLake::new(Map::four_by_four(), false));
            let mut rng = Pcg64::seed_from_u64(0);
            let mut row = env.reset(&mut rng);
            loop {
                let step = env.step(rule[row], &mut rng);
                row = step.observation;
                assert!(step.reward == 0.0, "rule {rule:?} reached the goal");
                if step.terminated || step.truncated {
                    break;
                }
            }
        }
    }
}
