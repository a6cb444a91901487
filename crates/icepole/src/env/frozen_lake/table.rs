//! FrozenLake's transition table `P`, built exactly as Gymnasium builds it.

use alloc::vec;
use alloc::vec::Vec;
use core::fmt;

use super::{Direction, Map, Tile};
use crate::mdp::{Mdp, Transition};

/// Rewards on arrival at each kind of tile (Gymnasium's `reward_schedule`, in its order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RewardSchedule {
    /// Reaching G. Gymnasium: 1.
    pub goal: f64,
    /// Falling into H. Gymnasium: 0.
    pub hole: f64,
    /// Landing on F or S. Gymnasium: 0.
    pub frozen: f64,
}

impl Default for RewardSchedule {
    fn default() -> Self {
        Self {
            goal: 1.0,
            hole: 0.0,
            frozen: 0.0,
        }
    }
}

/// How FrozenLake moves and pays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrozenLakeOptions {
    /// Slippery ice: the intended move happens with `success_rate`, and each of the two
    /// perpendicular moves with half the rest. Gymnasium's `is_slippery`, default true.
    pub slippery: bool,
    /// The chance of the intended move on slippery ice. Gymnasium: 1/3.
    pub success_rate: f64,
    /// Rewards on arrival.
    pub rewards: RewardSchedule,
}

impl Default for FrozenLakeOptions {
    fn default() -> Self {
        Self {
            slippery: true,
            success_rate: 1.0 / 3.0,
            rewards: RewardSchedule::default(),
        }
    }
}

impl FrozenLakeOptions {
    /// Gymnasium's defaults with `is_slippery` set.
    pub fn slippery(slippery: bool) -> Self {
        Self {
            slippery,
            ..Self::default()
        }
    }
}

/// Why FrozenLake options were rejected.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum OptionsError {
    /// The success rate is not in `[0, 1]`.
    SuccessRate(f64),
    /// A reward is NaN or infinite.
    Reward(f64),
}

impl fmt::Display for OptionsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::SuccessRate(rate) => write!(f, "the success rate must be in [0, 1], not {rate}"),
            Self::Reward(reward) => write!(f, "rewards must be finite, not {reward}"),
        }
    }
}

impl core::error::Error for OptionsError {}

impl FrozenLakeOptions {
    /// Checks the success rate and the rewards.
    pub fn validate(&self) -> Result<(), OptionsError> {
        if !(0.0..=1.0).contains(&self.success_rate) {
            return Err(OptionsError::SuccessRate(self.success_rate));
        }
        let r = self.rewards;
        match [r.goal, r.hole, r.frozen]
            .into_iter()
            .find(|x| !x.is_finite())
        {
            Some(bad) => Err(OptionsError::Reward(bad)),
            None => Ok(()),
        }
    }
}

/// Gymnasium's `P` for `map` as an [`Mdp`] with 4 actions (checked `options`).
///
/// A hole or goal cell gets the single entry `(1.0, s, 0, true)`. Otherwise, on slippery ice,
/// the entries for action `a` are the moves `(a - 1) mod 4`, `a`, `(a + 1) mod 4` in that
/// order; on firm ice, the single move `a`. Entries are never merged. The start distribution
/// puts all mass on the S cell.
pub(super) fn transition_table(map: &Map, options: &FrozenLakeOptions) -> Mdp {
    let (rows, cols) = (map.rows(), map.cols());
    let fail_rate = (1.0 - options.success_rate) / 2.0;
    let arrive = |row: usize, col: usize, direction: Direction, probability: f64| {
        let (row, col) = direction.apply(row, col, rows, cols);
        let tile = map.tiles()[row * cols + col];
        let reward = match tile {
            Tile::Goal => options.rewards.goal,
            Tile::Hole => options.rewards.hole,
            Tile::Frozen | Tile::Start => options.rewards.frozen,
        };
        Transition {
            probability,
            next_state: row * cols + col,
            reward,
            terminated: tile.is_terminal(),
        }
    };
    let mut outcomes = Vec::with_capacity(map.len() * 4);
    for (state, tile) in map.tiles().iter().enumerate() {
        let (row, col) = (state / cols, state % cols);
        for action in Direction::ALL {
            outcomes.push(if tile.is_terminal() {
                vec![Transition {
                    probability: 1.0,
                    next_state: state,
                    reward: 0.0,
                    terminated: true,
                }]
            } else if options.slippery {
                vec![
                    arrive(row, col, action.anticlockwise(), fail_rate),
                    arrive(row, col, action, options.success_rate),
                    arrive(row, col, action.clockwise(), fail_rate),
                ]
            } else {
                vec![arrive(row, col, action, 1.0)]
            });
        }
    }
    let mut initial = vec![0.0; map.len()];
    initial[map.start_state()] = 1.0;
    Mdp::from_parts(map.len(), 4, initial, outcomes)
}
