//! CartPole's action type and settings: what Gymnasium passes as constructor keywords, attribute
//! overrides and reset options.

use core::fmt;

/// A CartPole action: which way to push the cart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Push {
    /// Action 0: a force of -10 N.
    Left,
    /// Action 1: a force of +10 N.
    Right,
}

impl Push {
    /// Both actions, in Gymnasium's index order.
    pub const ALL: [Push; 2] = [Push::Left, Push::Right];

    /// Gymnasium's action index (0 = left, 1 = right).
    pub fn index(self) -> usize {
        match self {
            Push::Left => 0,
            Push::Right => 1,
        }
    }

    /// The action for Gymnasium's index, or an error for anything but 0 and 1.
    pub fn from_index(index: usize) -> Result<Self, CartPoleError> {
        match index {
            0 => Ok(Push::Left),
            1 => Ok(Push::Right),
            _ => Err(CartPoleError::InvalidAction { index }),
        }
    }
}

impl TryFrom<usize> for Push {
    type Error = CartPoleError;

    fn try_from(index: usize) -> Result<Self, CartPoleError> {
        Push::from_index(index)
    }
}

impl From<Push> for usize {
    fn from(action: Push) -> usize {
        action.index()
    }
}

/// How the state is advanced over one time step (Gymnasium's `kinematics_integrator`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Integrator {
    /// `"euler"`, the default: positions move with the old velocities.
    #[default]
    Euler,
    /// Any other value in Gymnasium: velocities first, then positions with the new velocities.
    SemiImplicitEuler,
}

/// The interval each component of the starting state is drawn from (Gymnasium's reset options
/// `low` and `high`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResetBounds {
    /// The lower bound, -0.05 by default.
    pub low: f64,
    /// The upper bound, 0.05 by default.
    pub high: f64,
}

impl Default for ResetBounds {
    fn default() -> Self {
        Self {
            low: -0.05,
            high: 0.05,
        }
    }
}

impl ResetBounds {
    /// Bounds `low..high`, checked as Gymnasium checks them (`low <= high`), and finite.
    pub fn new(low: f64, high: f64) -> Result<Self, CartPoleError> {
        if !low.is_finite() || !high.is_finite() || low > high {
            return Err(CartPoleError::InvalidResetBounds { low, high });
        }
        Ok(Self { low, high })
    }
}

/// CartPole's settings. The default is Gymnasium's default environment.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CartPoleConfig {
    /// How the state is integrated; Euler by default.
    pub integrator: Integrator,
    /// Gymnasium's `sutton_barto_reward`: 0 per surviving step and -1 once the episode has
    /// terminated, instead of +1 per step. Off by default.
    pub sutton_barto_reward: bool,
    /// Where reset draws the starting state from; ±0.05 by default.
    pub reset_bounds: ResetBounds,
}

/// What can go wrong when configuring or driving CartPole.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum CartPoleError {
    /// An action index other than 0 (left) or 1 (right).
    InvalidAction {
        /// The index given.
        index: usize,
    },
    /// Reset bounds that are not finite or have `low > high`.
    InvalidResetBounds {
        /// The lower bound given.
        low: f64,
        /// The upper bound given.
        high: f64,
    },
}

impl fmt::Display for CartPoleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CartPoleError::InvalidAction { index } => {
                write!(
                    f,
                    "invalid CartPole action {index}: expected 0 (left) or 1 (right)"
                )
            }
            CartPoleError::InvalidResetBounds { low, high } => write!(
                f,
                "invalid CartPole reset bounds: low {low} and high {high} must be finite with low <= high"
            ),
        }
    }
}

impl core::error::Error for CartPoleError {}
