//! The agent that ignores what it sees.

use core::num::NonZeroU64;

use rand_core::Rng;

use crate::mdp::TabularEnvironment;
use crate::rng::integers;

/// Picks each action uniformly at random, as Gymnasium's `env.action_space.sample()`
/// (`integers(n)` on the RNG passed in).
///
/// ```
/// use icepole::agents::RandomAgent;
/// use icepole::env::Environment;
/// use icepole::env::frozen_lake::FrozenLake;
/// use icepole::rng::Pcg64;
/// use rand_core::SeedableRng;
///
/// let mut env = FrozenLake::four_by_four(true).with_time_limit();
/// let mut rng = Pcg64::seed_from_u64(3);
/// env.reset(&mut rng);
/// let (length, total) = RandomAgent.run_episode(&mut env, &mut rng);
/// assert!((1..=100).contains(&length) && (total == 0.0 || total == 1.0));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RandomAgent;

impl RandomAgent {
    /// A uniformly random action of `env`; `None` only if it has no actions.
    pub fn act<E: TabularEnvironment, R: Rng + ?Sized>(
        &self,
        env: &E,
        rng: &mut R,
    ) -> Option<E::Action> {
        let n = NonZeroU64::new(env.n_actions() as u64)?;
        env.action(integers(rng, n) as usize)
    }

    /// Plays from the current state until the episode ends (reset `env` first), returning
    /// the number of steps and the undiscounted sum of rewards.
    pub fn run_episode<E: TabularEnvironment, R: Rng + ?Sized>(
        &self,
        env: &mut E,
        rng: &mut R,
    ) -> (usize, f64) {
        let (mut length, mut total) = (0, 0.0);
        while let Some(action) = self.act(env, rng) {
            let step = env.step(action, rng);
            length += 1;
            total += step.reward;
            if step.terminated || step.truncated {
                break;
            }
        }
        (length, total)
    }
}
