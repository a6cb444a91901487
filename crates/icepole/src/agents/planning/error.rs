//! Why a planner could not be set up, and the checks that find it.

use core::fmt;

use super::bellman::FlatTable;
use super::endless::{Actions, EndlessRewards, endless_rewards};

/// Why a planner could not be set up.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum PlanningError {
    /// `gamma` is not in `[0, 1]`.
    Gamma(f64),
    /// A policy does not have one action per state.
    PolicyLength {
        /// The number of states.
        expected: usize,
        /// The number of actions given.
        found: usize,
    },
    /// A policy names an action that does not exist.
    PolicyAction {
        /// The state.
        state: usize,
        /// The action given there.
        action: usize,
    },
    /// With `gamma = 1`, the start can reach a part of the MDP the episode never leaves where
    /// rewards keep coming, so the undiscounted sum need not be finite (see
    /// [`EndlessRewards`]). For a single policy this means its value is infinite or undefined.
    Endless(EndlessRewards),
}

impl fmt::Display for PlanningError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Gamma(gamma) => write!(f, "gamma must be in [0, 1], not {gamma}"),
            Self::PolicyLength { expected, found } => write!(
                f,
                "a policy needs one action for each of the {expected} states, not {found}"
            ),
            Self::PolicyAction { state, action } => {
                write!(
                    f,
                    "the policy's action {action} in state {state} does not exist"
                )
            }
            Self::Endless(EndlessRewards { state, reward }) => write!(
                f,
                "with gamma = 1 the sum of rewards has no end here: from state {state} the \
                 episode can never end, and rewards such as {reward} there can be paid again \
                 and again; use gamma < 1"
            ),
        }
    }
}

impl core::error::Error for PlanningError {}

/// Checks `gamma` and, for `gamma = 1`, that the agent's `actions` cannot collect rewards
/// forever.
pub(super) fn check_gamma(
    table: &FlatTable,
    gamma: f64,
    actions: Actions<'_>,
) -> Result<(), PlanningError> {
    if !(0.0..=1.0).contains(&gamma) {
        return Err(PlanningError::Gamma(gamma));
    }
    if gamma == 1.0
        && let Some(found) = endless_rewards(table, actions)
    {
        return Err(PlanningError::Endless(found));
    }
    Ok(())
}

/// Checks that `policy` has one existing action per state.
pub(super) fn check_policy(table: &FlatTable, policy: &[usize]) -> Result<(), PlanningError> {
    if policy.len() != table.n_states {
        return Err(PlanningError::PolicyLength {
            expected: table.n_states,
            found: policy.len(),
        });
    }
    match policy.iter().position(|&a| a >= table.n_actions) {
        Some(state) => Err(PlanningError::PolicyAction {
            state,
            action: policy[state],
        }),
        None => Ok(()),
    }
}
