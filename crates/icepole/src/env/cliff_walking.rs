//! CliffWalking, exactly as Gymnasium's `CliffWalking-v1`
//! (`gymnasium/envs/toy_text/cliffwalking.py`), after Sutton and Barto's Example 6.6.
//!
//! ## Description
//!
//! Walk across a 4 x 12 grid from the start in the bottom-left corner to the goal in the
//! bottom-right corner. Between them, along the bottom row, runs a cliff: stepping onto it
//! sends the agent back to the start. Optionally the ground is slippery
//! ([`CliffWalking::new`]`(true)`, Gymnasium's `is_slippery=True`, registered as
//! `CliffWalkingSlippery-v1`).
//!
//! ```text
//! o  o  o  o  o  o  o  o  o  o  o  o      row 0: states  0..12
//! o  o  o  o  o  o  o  o  o  o  o  o      row 1: states 12..24
//! o  o  o  o  o  o  o  o  o  o  o  o      row 2: states 24..36
//! x  C  C  C  C  C  C  C  C  C  C  T      row 3: start 36, cliff 37..47, goal 47
//! ```
//!
//! ## Action space
//!
//! `Discrete(4)`, typed as [`Move`]: 0 up, 1 right, 2 down, 3 left (not FrozenLake's order).
//! A move into the edge of the grid leaves the agent where it is.
//!
//! ## Observation space
//!
//! `Discrete(48)`: the agent's cell as `row * 12 + col`. The agent is never observed on the
//! cliff (it is sent back at once), and the episode ends on the goal, so only 37 values occur;
//! the table still has a row for all 48, as Gymnasium's.
//!
//! ## Rewards
//!
//! -1 per move ([`STEP_REWARD`]), -100 for a move onto the cliff ([`CLIFF_REWARD`]).
//!
//! ## Starting state
//!
//! State 36 (row 3, column 0), always. `reset` still draws one uniform number, as Gymnasium's
//! does (its `categorical_sample` over a one-hot start distribution).
//!
//! ## Episode end
//!
//! Terminated on reaching the goal (47); a fall off the cliff does not end the episode. There
//! is no time limit (Gymnasium registers none), so an episode lasts until the goal. Stepping
//! after the end is allowed and follows the table's row for the goal, as in Gymnasium.
//!
//! ## Slipping
//!
//! With `slippery`, action `a` moves `(a - 1) mod 4`, `a` or `(a + 1) mod 4`, each with
//! probability 1/3, listed in that order in the table ([`CliffWalking::mdp`]), which is
//! Gymnasium's `P`. Each `step` draws exactly one `u` and takes the first outcome whose
//! cumulative probability exceeds it (Gymnasium's `categorical_sample`), firm or slippery.
//!
//! ```
//! use icepole::env::Environment;
//! use icepole::env::cliff_walking::{CliffWalking, Move};
//! use icepole::rng::Pcg64;
//! use rand_core::SeedableRng;
//!
//! let mut env = CliffWalking::new(false);
//! let mut rng = Pcg64::seed_from_u64(42); // env.reset(seed=42)
//! assert_eq!(env.reset(&mut rng), 36);
//! let step = env.step(Move::Right, &mut rng); // off the cliff
//! assert_eq!((step.observation, step.reward, step.terminated), (36, -100.0, false));
//! ```

mod environment;
mod grid;
mod moves;
mod render;
mod table;
mod walk;

pub use environment::CliffWalking;
pub use grid::{COLS, GOAL, N_STATES, ROWS, START, is_cliff};
pub use moves::{InvalidMove, Move};
pub use table::{CLIFF_REWARD, STEP_REWARD};
pub use walk::{Walk, walk};
