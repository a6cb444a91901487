//! What can stop DQN training.

use crate::limits::LimitError;
use crate::nn::NnError;
use core::fmt;

/// What can stop DQN training.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum DqnError {
    /// A configuration field is out of range.
    InvalidConfig {
        /// The field.
        field: &'static str,
        /// What its range is.
        reason: &'static str,
    },
    /// A configuration field is past its limit in [`crate::limits`].
    PastLimit {
        /// The field.
        field: &'static str,
        /// The limit and the value.
        error: LimitError,
    },
    /// The loss, a gradient or a weight became NaN or infinite.
    Diverged {
        /// The episode index at which it happened.
        episode: usize,
        /// The environment step count at which it happened.
        env_step: u64,
        /// What was not finite.
        what: &'static str,
    },
    /// The network library reported an error.
    Nn(NnError),
}

impl fmt::Display for DqnError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DqnError::InvalidConfig { field, reason } => {
                write!(f, "invalid DQN setting {field}: {reason}")
            }
            DqnError::PastLimit { field, error } => {
                write!(f, "invalid DQN setting {field}: {error}")
            }
            DqnError::Diverged {
                episode,
                env_step,
                what,
            } => write!(
                f,
                "training diverged: the {what} became NaN or infinite in episode {episode} (environment step {env_step})"
            ),
            DqnError::Nn(e) => write!(f, "neural network: {e}"),
        }
    }
}

impl core::error::Error for DqnError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            DqnError::Nn(e) => Some(e),
            _ => None,
        }
    }
}

impl From<NnError> for DqnError {
    fn from(e: NnError) -> Self {
        DqnError::Nn(e)
    }
}
