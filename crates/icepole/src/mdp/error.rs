//! What can be wrong with a tabular MDP.

use core::fmt;

/// Why an [`Mdp`](super::Mdp) or an action for it could not be built.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum MdpError {
    /// There are no states or no actions.
    Empty,
    /// The number of outcome lists is not `states * actions`.
    WrongPairCount {
        /// `states * actions`.
        expected: usize,
        /// The number given.
        found: usize,
    },
    /// The start distribution does not have one entry per state.
    WrongInitialLength {
        /// The number of states.
        expected: usize,
        /// The number given.
        found: usize,
    },
    /// The start distribution is not a probability distribution (its sum is given).
    BadInitial(f64),
    /// A state-action pair has no outcomes.
    NoOutcomes {
        /// The state.
        state: usize,
        /// The action.
        action: usize,
    },
    /// A state-action pair's probabilities are invalid or do not sum to 1.
    BadProbabilities {
        /// The state.
        state: usize,
        /// The action.
        action: usize,
        /// Their sum.
        sum: f64,
    },
    /// An outcome leads to a state that does not exist.
    NextStateOutOfRange {
        /// The state.
        state: usize,
        /// The action.
        action: usize,
        /// The offending next state.
        next_state: usize,
    },
    /// An outcome's reward is NaN or infinite.
    RewardNotFinite {
        /// The state.
        state: usize,
        /// The action.
        action: usize,
    },
    /// An action index is not below the number of actions.
    ActionOutOfRange {
        /// The index given.
        action: usize,
        /// The number of actions.
        n_actions: usize,
    },
}

impl fmt::Display for MdpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => write!(f, "an MDP needs at least one state and one action"),
            Self::WrongPairCount { expected, found } => {
                write!(
                    f,
                    "expected {expected} outcome lists (states x actions), found {found}"
                )
            }
            Self::WrongInitialLength { expected, found } => {
                write!(
                    f,
                    "the start distribution needs {expected} entries, found {found}"
                )
            }
            Self::BadInitial(sum) => write!(
                f,
                "the start distribution must be non-negative and sum to 1 (sum {sum})"
            ),
            Self::NoOutcomes { state, action } => {
                write!(f, "state {state}, action {action} has no outcomes")
            }
            Self::BadProbabilities { state, action, sum } => write!(
                f,
                "state {state}, action {action}: probabilities must be non-negative and sum to 1 (sum {sum})"
            ),
            Self::NextStateOutOfRange {
                state,
                action,
                next_state,
            } => write!(
                f,
                "state {state}, action {action} leads to state {next_state}, which does not exist"
            ),
            Self::RewardNotFinite { state, action } => {
                write!(
                    f,
                    "state {state}, action {action} has a reward that is not finite"
                )
            }
            Self::ActionOutOfRange { action, n_actions } => {
                write!(
                    f,
                    "action {action} is out of range (there are {n_actions} actions)"
                )
            }
        }
    }
}

impl core::error::Error for MdpError {}
