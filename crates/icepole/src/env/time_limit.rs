//! Gymnasium's `TimeLimit` wrapper: ends an episode from outside after a number of steps.

use core::num::NonZeroUsize;

use rand_core::Rng;

use super::space::{Space, Spaces};
use super::{Environment, Step};
use crate::mdp::TabularEnvironment;

/// Wraps an environment and sets `truncated` on the step that reaches `max_episode_steps`.
///
/// As in Gymnasium (not old gym), `terminated` is passed through untouched, so a step that
/// ends in a terminal state exactly at the limit reports **both** as true. `reset` sets the
/// step count back to zero. The wrapper does not stop you stepping past the limit; it keeps
/// reporting `truncated`, as Gymnasium's does.
///
/// ```
/// use core::num::NonZeroUsize;
/// use icepole::env::Environment;
/// use icepole::env::frozen_lake::{Direction, FrozenLake};
/// use icepole::env::time_limit::TimeLimit;
/// use icepole::rng::Pcg64;
/// use rand_core::SeedableRng;
///
/// let limit = NonZeroUsize::new(2).unwrap();
/// let mut env = TimeLimit::new(FrozenLake::four_by_four(false), limit);
/// let mut rng = Pcg64::seed_from_u64(0);
/// env.reset(&mut rng);
/// assert!(!env.step(Direction::Left, &mut rng).truncated);
/// assert!(env.step(Direction::Left, &mut rng).truncated);
/// ```
#[derive(Debug, Clone)]
pub struct TimeLimit<E> {
    env: E,
    max_episode_steps: NonZeroUsize,
    elapsed_steps: usize,
}

impl<E> TimeLimit<E> {
    /// Wraps `env` with a limit of `max_episode_steps` steps per episode.
    pub fn new(env: E, max_episode_steps: NonZeroUsize) -> Self {
        Self {
            env,
            max_episode_steps,
            elapsed_steps: 0,
        }
    }

    /// The limit.
    pub fn max_episode_steps(&self) -> usize {
        self.max_episode_steps.get()
    }

    /// Steps taken since the last reset.
    pub fn elapsed_steps(&self) -> usize {
        self.elapsed_steps
    }

    /// The wrapped environment.
    pub fn inner(&self) -> &E {
        &self.env
    }

    /// The wrapped environment, mutably.
    pub fn inner_mut(&mut self) -> &mut E {
        &mut self.env
    }

    /// Unwraps the environment.
    pub fn into_inner(self) -> E {
        self.env
    }
}

impl<E: Environment> Environment for TimeLimit<E> {
    type Observation = E::Observation;
    type Action = E::Action;

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> Self::Observation {
        self.elapsed_steps = 0;
        self.env.reset(rng)
    }

    fn step<R: Rng + ?Sized>(
        &mut self,
        action: Self::Action,
        rng: &mut R,
    ) -> Step<Self::Observation> {
        let mut step = self.env.step(action, rng);
        self.elapsed_steps += 1;
        if self.elapsed_steps >= self.max_episode_steps.get() {
            step.truncated = true;
        }
        step
    }
}

impl<E: TabularEnvironment> TabularEnvironment for TimeLimit<E> {
    fn n_states(&self) -> usize {
        self.env.n_states()
    }

    fn n_actions(&self) -> usize {
        self.env.n_actions()
    }

    fn action(&self, index: usize) -> Option<Self::Action> {
        self.env.action(index)
    }
}

impl<E: Spaces> Spaces for TimeLimit<E> {
    fn action_space(&self) -> Space {
        self.env.action_space()
    }

    fn observation_space(&self) -> Space {
        self.env.observation_space()
    }
}
