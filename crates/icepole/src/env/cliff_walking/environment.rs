//! The CliffWalking environment: its state, `reset` and `step`.

use alloc::sync::Arc;
use core::num::NonZeroUsize;

use rand_core::Rng;

use super::grid::{N_STATES, START};
use super::moves::Move;
use super::table;
use crate::env::space::{Discrete, Space, Spaces};
use crate::env::{Environment, Step};
use crate::mdp::{Mdp, TabularEnvironment, categorical_sample};
use crate::rng::random_f64;

/// The CliffWalking environment. See the [module docs](super).
#[derive(Debug, Clone)]
pub struct CliffWalking {
    slippery: bool,
    mdp: Arc<Mdp>,
    state: usize,
    last_action: Option<Move>,
    last_move: Option<Move>,
}

impl CliffWalking {
    /// `CliffWalking-v1` (`slippery = false`) or `CliffWalkingSlippery-v1` (`true`), standing
    /// on the start.
    pub fn new(slippery: bool) -> Self {
        Self {
            slippery,
            mdp: Arc::new(table::transition_table(slippery)),
            state: START,
            last_action: None,
            last_move: None,
        }
    }

    /// Whether the ground is slippery.
    pub fn is_slippery(&self) -> bool {
        self.slippery
    }

    /// The transition table, Gymnasium's `P`, as an MDP (all 48 states, cliff and goal
    /// included).
    pub fn mdp(&self) -> &Mdp {
        &self.mdp
    }

    /// A shared handle to the transition table.
    pub fn shared_mdp(&self) -> Arc<Mdp> {
        Arc::clone(&self.mdp)
    }

    /// The agent's cell, `row * 12 + col`.
    pub fn state(&self) -> usize {
        self.state
    }

    /// The action of the last step, `None` right after a reset (Gymnasium's `lastaction`).
    pub fn last_action(&self) -> Option<Move> {
        self.last_action
    }

    /// The move the ground actually made on the last step: the action itself on firm ground,
    /// or one of its two neighbours after a slip; `None` after a reset.
    pub fn last_move(&self) -> Option<Move> {
        self.last_move
    }
}

impl Default for CliffWalking {
    /// `CliffWalking-v1`: firm ground.
    fn default() -> Self {
        Self::new(false)
    }
}

impl Environment for CliffWalking {
    type Observation = usize;
    type Action = Move;

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        let u = random_f64(rng);
        self.state = categorical_sample(self.mdp.initial().iter().copied(), u);
        self.last_action = None;
        self.last_move = None;
        self.state
    }

    fn step<R: Rng + ?Sized>(&mut self, action: Move, rng: &mut R) -> Step<usize> {
        let outcomes = self.mdp.outcomes(self.state, action.index());
        let u = random_f64(rng);
        let index = categorical_sample(outcomes.iter().map(|t| t.probability), u);
        self.last_action = Some(action);
        self.last_move = Some(if self.slippery {
            [action.anticlockwise(), action, action.clockwise()][index]
        } else {
            action
        });
        // Every state has one outcome list per move, of 1 or 3 entries, and `index` is below
        // its length; the fallback only keeps the code free of a panic.
        let outcome = outcomes.get(index).or(outcomes.first()).copied();
        match outcome {
            Some(outcome) => {
                self.state = outcome.next_state;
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

impl TabularEnvironment for CliffWalking {
    fn n_states(&self) -> usize {
        N_STATES
    }

    fn n_actions(&self) -> usize {
        4
    }

    fn action(&self, index: usize) -> Option<Move> {
        Move::try_from(index).ok()
    }
}

impl Spaces for CliffWalking {
    fn action_space(&self) -> Space {
        Space::Discrete(Discrete::from_nonzero(NonZeroUsize::MIN.saturating_add(3)))
    }

    fn observation_space(&self) -> Space {
        Space::Discrete(Discrete::from_nonzero(
            NonZeroUsize::MIN.saturating_add(N_STATES - 1),
        ))
    }
}
