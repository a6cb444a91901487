//! A tabular MDP as a value: its outcome lists, checked when built.

use alloc::vec::Vec;

use super::error::MdpError;

/// How far a probability sum may be from 1 (Gymnasium's tables sum to 1 within rounding).
const PROBABILITY_TOLERANCE: f64 = 1e-9;

/// One possible outcome of taking an action in a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// The chance of this outcome.
    pub probability: f64,
    /// The state the agent lands in.
    pub next_state: usize,
    /// The reward paid on the way.
    pub reward: f64,
    /// Whether the episode ends on arrival.
    pub terminated: bool,
}

/// A finite MDP: outcome lists for every state-action pair, and a start distribution.
///
/// Outcome lists keep their order and are never merged, exactly as Gymnasium's `P` (the order
/// decides which outcome a sampled `u` picks).
#[derive(Debug, Clone, PartialEq)]
pub struct Mdp {
    n_states: usize,
    n_actions: usize,
    initial: Vec<f64>,
    /// `outcomes[s * n_actions + a]`.
    outcomes: Vec<Vec<Transition>>,
}

impl Mdp {
    /// Builds an MDP from its outcome lists, one per state-action pair in state-major order
    /// (`outcomes[s * n_actions + a]`), and its start distribution.
    ///
    /// Errors name the first problem: no states or actions, the wrong number of lists, an
    /// empty list, a probability that is negative or not finite, probabilities that do not
    /// sum to 1, a next state out of range, or a reward that is not finite.
    pub fn new(
        n_states: usize,
        n_actions: usize,
        initial: Vec<f64>,
        outcomes: Vec<Vec<Transition>>,
    ) -> Result<Self, MdpError> {
        if n_states == 0 || n_actions == 0 {
            return Err(MdpError::Empty);
        }
        // Checked: a product past usize::MAX cannot be the length of any list.
        if n_states.checked_mul(n_actions) != Some(outcomes.len()) {
            return Err(MdpError::WrongPairCount {
                expected: n_states.saturating_mul(n_actions),
                found: outcomes.len(),
            });
        }
        if initial.len() != n_states {
            return Err(MdpError::WrongInitialLength {
                expected: n_states,
                found: initial.len(),
            });
        }
        check_distribution(initial.iter().copied()).map_err(MdpError::BadInitial)?;
        for (pair, list) in outcomes.iter().enumerate() {
            let (state, action) = (pair / n_actions, pair % n_actions);
            if list.is_empty() {
                return Err(MdpError::NoOutcomes { state, action });
            }
            check_distribution(list.iter().map(|t| t.probability))
                .map_err(|sum| MdpError::BadProbabilities { state, action, sum })?;
            for t in list {
                if t.next_state >= n_states {
                    let next_state = t.next_state;
                    return Err(MdpError::NextStateOutOfRange {
                        state,
                        action,
                        next_state,
                    });
                }
                if !t.reward.is_finite() {
                    return Err(MdpError::RewardNotFinite { state, action });
                }
            }
        }
        Ok(Self {
            n_states,
            n_actions,
            initial,
            outcomes,
        })
    }

    /// Builds an MDP that its caller has built valid (FrozenLake's table, the lesson's MDP).
    pub(crate) fn from_parts(
        n_states: usize,
        n_actions: usize,
        initial: Vec<f64>,
        outcomes: Vec<Vec<Transition>>,
    ) -> Self {
        debug_assert_eq!(outcomes.len(), n_states * n_actions);
        Self {
            n_states,
            n_actions,
            initial,
            outcomes,
        }
    }

    /// The number of states.
    pub fn n_states(&self) -> usize {
        self.n_states
    }

    /// The number of actions (the same in every state).
    pub fn n_actions(&self) -> usize {
        self.n_actions
    }

    /// The start distribution, one probability per state.
    pub fn initial(&self) -> &[f64] {
        &self.initial
    }

    /// The outcomes of `action` in `state`, in table order; empty if either is out of range.
    pub fn outcomes(&self, state: usize, action: usize) -> &[Transition] {
        if state >= self.n_states || action >= self.n_actions {
            return &[];
        }
        &self.outcomes[state * self.n_actions + action]
    }

    /// Every outcome list in state-major order, `[s * n_actions + a]`.
    pub fn all_outcomes(&self) -> &[Vec<Transition>] {
        &self.outcomes
    }
}

/// `Err(sum)` unless every probability is finite and non-negative and they sum to 1.
fn check_distribution(probabilities: impl Iterator<Item = f64>) -> Result<(), f64> {
    let mut sum = 0.0;
    let mut valid = true;
    for p in probabilities {
        valid &= p.is_finite() && p >= 0.0;
        sum += p;
    }
    if valid && (sum - 1.0).abs() <= PROBABILITY_TOLERANCE {
        Ok(())
    } else {
        Err(sum)
    }
}
