//! FrozenLake, exactly as Gymnasium's `FrozenLake-v1` (`gymnasium/envs/toy_text/frozen_lake.py`).
//!
//! ## Description
//!
//! Cross a frozen lake from the start (S) to the goal (G) without falling into a hole (H),
//! walking on frozen tiles (F). On slippery ice the agent does not always move the way it
//! means to. Maps are 4x4 or 8x8 ([`Map::four_by_four`], [`Map::eight_by_eight`]), any
//! rectangular text map (`"SFFF,FHFH,FFFH,HFFG"`), or random ([`Map::random`]).
//!
//! ## Action space
//!
//! `Discrete(4)`, typed as [`Direction`]: 0 Left, 1 Down, 2 Right, 3 Up. A move off the grid
//! leaves the agent where it is.
//!
//! ## Observation space
//!
//! `Discrete(rows * cols)`: the agent's cell as `row * cols + col`. The start of the 4x4 map is
//! 0 and its goal 15.
//!
//! ## Rewards
//!
//! 1 for reaching G, 0 otherwise ([`RewardSchedule`] changes this, as Gymnasium's
//! `reward_schedule`).
//!
//! ## Starting state
//!
//! The S cell. `reset` still draws one uniform number, as Gymnasium's does.
//!
//! ## Episode end
//!
//! Terminated on reaching H or G. Truncated only by a time limit:
//! [`FrozenLake::with_time_limit`] gives Gymnasium's registered 100 steps (200 for the 8x8
//! map).
//!
//! A step after the end is not refused, as in Gymnasium (whose `OrderEnforcing` wrapper only
//! asks for a first reset): from a hole or the goal every action stays put with reward 0 and
//! `terminated` true, and the time limit keeps reporting `truncated`. A new environment
//! stands on S, where `reset` would put it.
//!
//! ## Slipping
//!
//! With `slippery`, action `a` moves `(a - 1) mod 4`, `a` or `(a + 1) mod 4` with
//! probabilities 1/3 each by default, listed in that order in the table ([`FrozenLake::mdp`]),
//! which is Gymnasium's `P`. Each `step` draws exactly one `u` and takes the first outcome
//! whose cumulative probability exceeds it, even on firm ice or in a terminal cell.
//!
//! ```
//! use icepole::env::Environment;
//! use icepole::env::frozen_lake::{Direction, FrozenLake};
//! use icepole::rng::Pcg64;
//! use rand_core::SeedableRng;
//!
//! let mut env = FrozenLake::four_by_four(true).with_time_limit();
//! let mut rng = Pcg64::seed_from_u64(42); // env.reset(seed=42)
//! assert_eq!(env.reset(&mut rng), 0);
//! let step = env.step(Direction::Right, &mut rng);
//! assert_eq!((step.observation, step.reward, step.terminated, step.truncated), (1, 0.0, false, false));
//! ```

mod direction;
mod map;
mod random_map;
mod render;
mod table;

pub use direction::{Direction, InvalidDirection};
pub use map::{EIGHT_BY_EIGHT, FOUR_BY_FOUR, Map, MapError, Tile};
pub use random_map::{
    MAX_RANDOM_MAP_ATTEMPTS, MAX_RANDOM_MAP_DRAWS, RandomMapError, random_map_attempts,
};
pub use table::{FrozenLakeOptions, OptionsError, RewardSchedule};

use alloc::sync::Arc;
use core::num::NonZeroUsize;

use rand_core::Rng;

use super::space::{Discrete, Space, Spaces};
use super::time_limit::TimeLimit;
use super::{Environment, Step};
use crate::mdp::{Mdp, TabularEnvironment, categorical_sample};
use crate::rng::random_f64;

/// The FrozenLake environment. See the [module docs](self).
#[derive(Debug, Clone)]
pub struct FrozenLake {
    map: Arc<Map>,
    options: FrozenLakeOptions,
    mdp: Arc<Mdp>,
    state: usize,
    last_action: Option<Direction>,
    last_move: Option<Direction>,
    last_probability: f64,
}

impl FrozenLake {
    /// FrozenLake on `map` with Gymnasium's default slip and rewards.
    pub fn new(map: Map, slippery: bool) -> Self {
        let options = FrozenLakeOptions::slippery(slippery);
        let mdp = table::transition_table(&map, &options);
        let state = map.start_state();
        Self {
            map: Arc::new(map),
            options,
            mdp: Arc::new(mdp),
            state,
            last_action: None,
            last_move: None,
            last_probability: 1.0,
        }
    }

    /// FrozenLake on `map` with a chosen success rate and rewards (checked).
    pub fn with_options(map: Map, options: FrozenLakeOptions) -> Result<Self, OptionsError> {
        options.validate()?;
        let mut env = Self::new(map, options.slippery);
        env.options = options;
        env.mdp = Arc::new(table::transition_table(&env.map, &options));
        Ok(env)
    }

    /// `FrozenLake-v1`'s 4x4 map.
    pub fn four_by_four(slippery: bool) -> Self {
        Self::new(Map::four_by_four(), slippery)
    }

    /// `FrozenLake8x8-v1`'s 8x8 map.
    pub fn eight_by_eight(slippery: bool) -> Self {
        Self::new(Map::eight_by_eight(), slippery)
    }

    /// Gymnasium's registered time limit for this map: 200 steps for the 8x8 map
    /// (`FrozenLake8x8-v1`), 100 otherwise (`FrozenLake-v1`, whatever its `desc`).
    pub fn registered_time_limit(&self) -> NonZeroUsize {
        let steps = if *self.map == Map::eight_by_eight() {
            200
        } else {
            100
        };
        NonZeroUsize::new(steps).unwrap_or(NonZeroUsize::MIN)
    }

    /// Wraps the environment in its registered time limit, as `gymnasium.make` does.
    pub fn with_time_limit(self) -> TimeLimit<Self> {
        let limit = self.registered_time_limit();
        TimeLimit::new(self, limit)
    }

    /// The map.
    pub fn map(&self) -> &Map {
        &self.map
    }

    /// The options in force.
    pub fn options(&self) -> &FrozenLakeOptions {
        &self.options
    }

    /// Whether the ice is slippery.
    pub fn is_slippery(&self) -> bool {
        self.options.slippery
    }

    /// The transition table, Gymnasium's `P`, as an MDP.
    pub fn mdp(&self) -> &Mdp {
        &self.mdp
    }

    /// A shared handle to the transition table.
    pub fn shared_mdp(&self) -> Arc<Mdp> {
        Arc::clone(&self.mdp)
    }

    /// The agent's cell, `row * cols + col`.
    pub fn state(&self) -> usize {
        self.state
    }

    /// The action of the last step, `None` right after a reset (Gymnasium's `lastaction`).
    pub fn last_action(&self) -> Option<Direction> {
        self.last_action
    }

    /// The move the ice actually made on the last step: the action itself on firm ice, or
    /// one of its neighbours after a slip; `None` after a reset or from a hole or the goal.
    pub fn last_move(&self) -> Option<Direction> {
        self.last_move
    }

    /// The probability of the outcome the last step drew from the table, which Gymnasium
    /// returns as `info["prob"]`: 1/3 for the intended move on slippery ice and
    /// 0.33333333333333337 for each slip, 1 on firm ice, from a hole or the goal, and after a
    /// reset (where Gymnasium's `info` is `{"prob": 1}`).
    pub fn last_probability(&self) -> f64 {
        self.last_probability
    }
}

impl Environment for FrozenLake {
    type Observation = usize;
    type Action = Direction;

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        let u = random_f64(rng);
        self.state = categorical_sample(self.mdp.initial().iter().copied(), u);
        self.last_action = None;
        self.last_move = None;
        self.last_probability = 1.0;
        self.state
    }

    fn step<R: Rng + ?Sized>(&mut self, action: Direction, rng: &mut R) -> Step<usize> {
        let outcomes = self.mdp.outcomes(self.state, action.index());
        let u = random_f64(rng);
        let index = categorical_sample(outcomes.iter().map(|t| t.probability), u);
        self.last_action = Some(action);
        self.last_move = match outcomes.len() {
            3 => Some([action.anticlockwise(), action, action.clockwise()][index]),
            _ if self.map.tiles()[self.state].is_terminal() => None,
            _ => Some(action),
        };
        // Every state has an outcome list for each of the four directions.
        match outcomes.get(index) {
            Some(outcome) => {
                self.state = outcome.next_state;
                self.last_probability = outcome.probability;
                Step {
                    observation: outcome.next_state,
                    reward: outcome.reward,
                    terminated: outcome.terminated,
                    truncated: false,
                }
            }
            None => Step {
                observation: self.state,
                reward: 0.0,
                terminated: false,
                truncated: false,
            },
        }
    }
}

impl TabularEnvironment for FrozenLake {
    fn n_states(&self) -> usize {
        self.map.len()
    }

    fn n_actions(&self) -> usize {
        4
    }

    fn action(&self, index: usize) -> Option<Direction> {
        Direction::try_from(index).ok()
    }
}

impl Spaces for FrozenLake {
    fn action_space(&self) -> Space {
        Space::Discrete(Discrete::from_nonzero(NonZeroUsize::MIN.saturating_add(3)))
    }

    fn observation_space(&self) -> Space {
        // A map has at least two cells (S and G).
        let cells = NonZeroUsize::MIN.saturating_add(self.map.len().saturating_sub(1));
        Space::Discrete(Discrete::from_nonzero(cells))
    }
}
