//! Reward design gone wrong, on the lesson's firm lake: pay a little for every step that lands
//! on ice ("stay out of the holes") and the agent learns that never arriving pays best. The
//! run is the lesson's Q-learning (2000 episodes, alpha 0.1, gamma 0.95) on Gymnasium's
//! `reward_schedule` with a bonus for frozen tiles; the trained agent's greedy walk answers.

use icepole::agents::QLearning;
use icepole::env::Environment;
use icepole::env::frozen_lake::{
    Direction, FrozenLake, FrozenLakeOptions, Map, RewardSchedule, Tile,
};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use super::training::config;
use crate::prediction::{Outcome, Question};
use crate::settings::lesson_defaults::FROZEN_LAKE;

/// The bonus for landing on ice. Kept forever, it is worth 0.1 / (1 - 0.95) = 2 to the lesson's
/// discount, twice the goal's 1, which is paid once.
pub const ICE_BONUS: f64 = 0.1;

/// Where the trained agent's greedy walk ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WalkEnd {
    /// On G.
    Goal,
    /// In a hole.
    Hole,
    /// Still on the ice when the time limit stopped it.
    TimeLimit,
}

/// The trained agent's walk from S, following its greedy policy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GreedyWalk {
    /// How it ended.
    pub end: WalkEnd,
    /// Steps taken.
    pub steps: usize,
    /// Rewards collected, undiscounted.
    pub reward: f64,
}

/// Trains the lesson's agent on firm ice paying `bonus` for each landing on ice, and walks its
/// greedy policy.
pub fn trained_walk(seed: u64, bonus: f64) -> Result<GreedyWalk, String> {
    let options = FrozenLakeOptions {
        rewards: RewardSchedule {
            frozen: bonus,
            ..RewardSchedule::default()
        },
        ..FrozenLakeOptions::slippery(false)
    };
    let map = Map::four_by_four();
    let env = FrozenLake::with_options(map.clone(), options).map_err(|e| e.to_string())?;
    let settings = FROZEN_LAKE.settings(false, seed);
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut run = QLearning::new(env.clone().with_time_limit(), config(&settings))
        .map_err(|e| e.to_string())?;
    run.run(&mut rng);
    let policy = run.q_table().greedy_policy();

    // Firm ice moves where it is told, so one walk is the policy's whole story.
    let mut walk = env.with_time_limit();
    let mut state = walk.reset(&mut rng);
    let (mut steps, mut reward) = (0, 0.0);
    loop {
        let action = Direction::try_from(policy[state]).map_err(|e| e.to_string())?;
        let step = walk.step(action, &mut rng);
        steps += 1;
        reward += step.reward;
        state = step.observation;
        if step.terminated {
            let end = match map.tiles()[state] {
                Tile::Goal => WalkEnd::Goal,
                _ => WalkEnd::Hole,
            };
            return Ok(GreedyWalk { end, steps, reward });
        }
        if step.truncated {
            return Ok(GreedyWalk {
                end: WalkEnd::TimeLimit,
                steps,
                reward,
            });
        }
    }
}

/// The question.
pub fn question(seed: u64) -> Question {
    Question {
        id: "lake-bonus",
        text: format!(
            "To reward staying out of the holes, pay +{ICE_BONUS} for every step that lands on ice, \
             and keep the 1 for the goal. Train the lesson's agent on firm ice (seed {seed}) and \
             let it walk its greedy policy from S. Where does the walk end?"
        ),
        choices: vec![
            "At the goal, as before".to_string(),
            "In a hole".to_string(),
            "Nowhere: it stays on the ice until the time limit".to_string(),
        ],
        run_label: "Run it: ice bonus".to_string(),
    }
}

/// The run's answer.
pub fn outcome(seed: u64) -> Result<Outcome, String> {
    let walk = trained_walk(seed, ICE_BONUS)?;
    let (answer, what) = match walk.end {
        WalkEnd::Goal => (0, format!("reached the goal in {} steps", walk.steps)),
        WalkEnd::Hole => (1, format!("fell into a hole after {} steps", walk.steps)),
        WalkEnd::TimeLimit => (
            2,
            format!(
                "was still walking on the ice when the limit stopped it after {} steps",
                walk.steps
            ),
        ),
    };
    Ok(Outcome {
        answer,
        because: format!(
            "The trained agent {what}, collecting {:.1}. Ice paid forever is worth \
             {ICE_BONUS} / (1 - {}) = {:.0} to it, the goal only 1, once: it does exactly what \
             it is paid for.",
            walk.reward,
            FROZEN_LAKE.gamma,
            ICE_BONUS / (1.0 - FROZEN_LAKE.gamma)
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paid_for_ice_the_agent_farms_it_instead_of_finishing() {
        for seed in [0, 1, 2, 3] {
            let walk = trained_walk(seed, ICE_BONUS).unwrap();
            assert_eq!(walk.end, WalkEnd::TimeLimit, "seed {seed}: {walk:?}");
            assert_eq!(walk.steps, 100);
            assert!((walk.reward - 10.0).abs() < 1e-9, "{walk:?}");
            assert_eq!(outcome(seed).unwrap().answer, 2);
        }
    }

    #[test]
    fn without_the_bonus_the_same_training_walks_to_the_goal() {
        for seed in [0, 1, 2, 3] {
            let walk = trained_walk(seed, 0.0).unwrap();
            assert_eq!(walk.end, WalkEnd::Goal, "seed {seed}: {walk:?}");
            assert_eq!((walk.steps, walk.reward), (6, 1.0));
        }
    }
}
