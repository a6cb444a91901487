//! Sampling an MDP as an environment, the way Gymnasium's toy-text environments do.

use alloc::sync::Arc;
use core::num::NonZeroUsize;

use rand_core::Rng;

use super::error::MdpError;
use super::table::{Mdp, Transition};
use crate::env::space::{Discrete, Space, Spaces};
use crate::env::{Environment, Step};
use crate::rng::random_f64;

/// Gymnasium's `categorical_sample`: the first index whose running sum of probabilities
/// exceeds `u`, or 0 if none does (NumPy's `argmax` of an all-false array).
///
/// ```
/// use icepole::mdp::categorical_sample;
///
/// let third = 1.0 / 3.0;
/// assert_eq!(categorical_sample([third, third, third], 0.5), 1);
/// assert_eq!(categorical_sample([third, third, third], 0.99), 2);
/// ```
pub fn categorical_sample(probabilities: impl IntoIterator<Item = f64>, u: f64) -> usize {
    let mut cumulative = 0.0;
    for (i, p) in probabilities.into_iter().enumerate() {
        cumulative += p;
        if cumulative > u {
            return i;
        }
    }
    0
}

/// Picks one outcome from `outcomes` with one uniform draw.
pub(crate) fn sample_outcome<'a, R: Rng + ?Sized>(
    outcomes: &'a [Transition],
    rng: &mut R,
) -> Option<&'a Transition> {
    let u = random_f64(rng);
    outcomes.get(categorical_sample(
        outcomes.iter().map(|t| t.probability),
        u,
    ))
}

/// An environment with integer states and a fixed number of actions, which tabular agents
/// (Q-learning) can learn.
pub trait TabularEnvironment: Environment<Observation = usize> {
    /// The number of states; observations are below it.
    fn n_states(&self) -> usize;
    /// The number of actions.
    fn n_actions(&self) -> usize;
    /// The typed action for an index, `None` if it is not below [`Self::n_actions`].
    fn action(&self, index: usize) -> Option<Self::Action>;
}

/// An action of an [`MdpEnv`], checked against its number of actions when made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct MdpAction(usize);

impl MdpAction {
    /// The action's index.
    pub fn index(self) -> usize {
        self.0
    }
}

/// An [`Mdp`] played as an environment: `reset` samples the start state and `step` samples
/// an outcome, each with exactly one uniform draw (Gymnasium's `categorical_sample`).
///
/// Its spaces are `Discrete(n_states)` and `Discrete(n_actions)`. Like Gymnasium's toy-text
/// environments it does not refuse a step after a terminating outcome: it samples the
/// outcomes of the state it is in, as the table gives them (the lesson's MDP never
/// terminates). Before the first `reset` it is in the first state with a positive start
/// probability.
///
/// ```
/// use icepole::env::Environment;
/// use icepole::mdp::{Mdp, MdpEnv};
/// use icepole::rng::Pcg64;
/// use rand_core::SeedableRng;
///
/// let mut env = MdpEnv::new(Mdp::lesson());
/// let mut rng = Pcg64::seed_from_u64(0);
/// assert_eq!(env.reset(&mut rng), 0);
/// let a1 = env.checked_action(1).unwrap();
/// // From s0, a1 always leads to s2.
/// assert_eq!(env.step(a1, &mut rng).observation, 2);
/// ```
#[derive(Debug, Clone)]
pub struct MdpEnv {
    mdp: Arc<Mdp>,
    state: usize,
}

impl MdpEnv {
    /// An environment over `mdp`, in its first state with positive start probability.
    pub fn new(mdp: impl Into<Arc<Mdp>>) -> Self {
        let mdp = mdp.into();
        let state = mdp.initial().iter().position(|&p| p > 0.0).unwrap_or(0);
        Self { mdp, state }
    }

    /// The MDP being played.
    pub fn mdp(&self) -> &Mdp {
        &self.mdp
    }

    /// The current state.
    pub fn state(&self) -> usize {
        self.state
    }

    /// The action with this index, or an error if there is no such action.
    pub fn checked_action(&self, index: usize) -> Result<MdpAction, MdpError> {
        self.action(index).ok_or(MdpError::ActionOutOfRange {
            action: index,
            n_actions: self.mdp.n_actions(),
        })
    }
}

impl Environment for MdpEnv {
    type Observation = usize;
    type Action = MdpAction;

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        let u = random_f64(rng);
        self.state = categorical_sample(self.mdp.initial().iter().copied(), u);
        self.state
    }

    /// # Panics
    ///
    /// Only if `action` was made by a different environment with more actions.
    fn step<R: Rng + ?Sized>(&mut self, action: MdpAction, rng: &mut R) -> Step<usize> {
        let outcomes = self.mdp.outcomes(self.state, action.0);
        let outcome = sample_outcome(outcomes, rng).copied();
        let Some(outcome) = outcome else {
            panic!(
                "{}",
                MdpError::ActionOutOfRange {
                    action: action.0,
                    n_actions: self.mdp.n_actions()
                }
            );
        };
        self.state = outcome.next_state;
        Step {
            observation: outcome.next_state,
            reward: outcome.reward,
            terminated: outcome.terminated,
            truncated: false,
        }
    }
}

impl TabularEnvironment for MdpEnv {
    fn n_states(&self) -> usize {
        self.mdp.n_states()
    }

    fn n_actions(&self) -> usize {
        self.mdp.n_actions()
    }

    fn action(&self, index: usize) -> Option<MdpAction> {
        (index < self.mdp.n_actions()).then_some(MdpAction(index))
    }
}

impl Spaces for MdpEnv {
    /// `Discrete(n_actions)`.
    fn action_space(&self) -> Space {
        Space::Discrete(discrete(self.mdp.n_actions()))
    }

    /// `Discrete(n_states)`.
    fn observation_space(&self) -> Space {
        Space::Discrete(discrete(self.mdp.n_states()))
    }
}

/// `Discrete(n)`; an [`Mdp`] has at least one state and one action, so `n >= 1`.
fn discrete(n: usize) -> Discrete {
    Discrete::from_nonzero(NonZeroUsize::new(n).unwrap_or(NonZeroUsize::MIN))
}
