//! ## Description
//!
//! The cart-pole problem of Barto, Sutton and Anderson, *"Neuronlike Adaptive Elements That Can
//! Solve Difficult Learning Control Problems"*, exactly as Gymnasium's `CartPoleEnv`
//! (`gymnasium/envs/classic_control/cartpole.py`). A pole is attached by an un-actuated joint to
//! a cart that moves along a frictionless track. The pole starts upright and the goal is to
//! balance it by pushing the cart left or right.
//!
//! ## Action space
//!
//! [`Push`]: `Push::Left` (action 0) pushes the cart with a force of -10 N, `Push::Right`
//! (action 1) with +10 N. The velocity the force takes away or adds is not fixed: it depends on
//! the angle of the pole, whose centre of gravity changes the energy needed to move the cart.
//!
//! ## Observation space
//!
//! `[f32; 4]`, the state cast to `f32` (the state itself stays `f64` and is never rounded):
//!
//! | index | observation           | min                 | max               |
//! |-------|-----------------------|---------------------|-------------------|
//! | 0     | cart position         | -4.8                | 4.8               |
//! | 1     | cart velocity         | -inf                | inf               |
//! | 2     | pole angle            | ~ -0.418 rad (-24°) | ~ 0.418 rad (24°) |
//! | 3     | pole angular velocity | -inf                | inf               |
//!
//! These are the bounds of the observation space ([`OBSERVATION_HIGH`]); an episode ends well
//! inside them: at a cart position outside (-2.4, 2.4) or a pole angle outside (-12°, 12°).
//!
//! ## Rewards
//!
//! +1 for every step taken, the terminating step included, since the goal is to keep the pole up
//! as long as possible. Steps after termination give 0 (Gymnasium warns; icepole keeps
//! integrating, as Gymnasium does). With [`CartPoleConfig::sutton_barto_reward`], every
//! non-terminating step gives 0 and the terminating step and every later one give -1.
//!
//! ## Starting state
//!
//! Each of x, ẋ, θ, θ̇ is drawn, in that order, uniformly from (-0.05, 0.05) (or the bounds of
//! [`ResetBounds`]) with NumPy's `uniform` rule, `low + (high - low) * ((u64 >> 11) * 2^-53)`.
//! With a NumPy-exact PCG64 this gives Gymnasium's starting states seed for seed.
//!
//! ## Episode end
//!
//! 1. Termination: the pole angle leaves (-12°, 12°).
//! 2. Termination: the cart position leaves (-2.4, 2.4) (the centre of the cart reaches the edge
//!    of the display).
//! 3. Truncation: the episode length exceeds 200 (v0) or 500 (v1); that is the time-limit
//!    wrapper's job, not this type's.
//!
//! # Example
//!
//! ```
//! use icepole::env::Environment;
//! use icepole::env::cart_pole::{CartPole, Push};
//! use icepole::rng::Pcg64;
//! use rand_core::SeedableRng;
//!
//! let mut env = CartPole::v1();
//! let mut rng = Pcg64::seed_from_u64(123);
//! let obs = env.reset(&mut rng);
//! // Gymnasium: gym.make("CartPole-v1").reset(seed=123)[0][0] == 0.01823519
//! assert_eq!(obs[0], 0.018235186_f32);
//! let step = env.step(Push::Right, &mut rng);
//! assert_eq!(step.reward, 1.0);
//! assert!(step.observation[1] > obs[1]); // pushed right, the cart speeds up to the right
//! ```

mod config;

pub use config::{CartPoleConfig, CartPoleError, Integrator, Push, ResetBounds};

use super::space::{BoxSpace, Discrete, Space, Spaces};
use super::time_limit::TimeLimit;
use super::{Environment, Step};
use crate::rng::uniform;
use alloc::vec::Vec;
use core::num::NonZeroUsize;
use rand_core::Rng;

/// Gravity, m/s².
pub const GRAVITY: f64 = 9.8;
/// Mass of the cart, kg.
pub const MASS_CART: f64 = 1.0;
/// Mass of the pole, kg.
pub const MASS_POLE: f64 = 0.1;
/// Cart plus pole, kg.
pub const TOTAL_MASS: f64 = MASS_POLE + MASS_CART;
/// Half the pole's length, m (Gymnasium's `length`).
pub const HALF_LENGTH: f64 = 0.5;
/// Mass of the pole times its half-length (`masspole * length`, not `+`).
pub const POLE_MASS_LENGTH: f64 = MASS_POLE * HALF_LENGTH;
/// The magnitude of a push, N.
pub const FORCE_MAG: f64 = 10.0;
/// Seconds between state updates.
pub const TAU: f64 = 0.02;
/// The pole angle beyond which an episode terminates: 12° in radians, computed as Gymnasium does.
pub const THETA_THRESHOLD_RADIANS: f64 = 12.0 * 2.0 * core::f64::consts::PI / 360.0;
/// The cart position beyond which an episode terminates, m.
pub const X_THRESHOLD: f64 = 2.4;
/// The upper bounds of the observation space (the lower bounds are their negatives).
pub const OBSERVATION_HIGH: [f32; 4] = [
    (X_THRESHOLD * 2.0) as f32,
    f32::INFINITY,
    (THETA_THRESHOLD_RADIANS * 2.0) as f32,
    f32::INFINITY,
];
/// The number of discrete actions.
pub const ACTION_COUNT: usize = 2;
/// Frames per second of Gymnasium's renderer (one step is [`TAU`] seconds).
pub const RENDER_FPS: u32 = 50;
/// CartPole-v0's time limit.
pub const V0_MAX_EPISODE_STEPS: usize = 200;
/// CartPole-v0's reward threshold (its registration; the docstring's 200 is not what it uses).
pub const V0_REWARD_THRESHOLD: f64 = 195.0;
/// CartPole-v1's time limit.
pub const V1_MAX_EPISODE_STEPS: usize = 500;
/// CartPole-v1's reward threshold.
pub const V1_REWARD_THRESHOLD: f64 = 475.0;

/// Gymnasium's CartPole (see the [module documentation](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct CartPole {
    config: CartPoleConfig,
    state: [f64; 4],
    /// `None` until the first terminating step, then the number of steps taken after it.
    steps_beyond_terminated: Option<u32>,
}

impl Default for CartPole {
    fn default() -> Self {
        Self::new(CartPoleConfig::default())
    }
}

impl CartPole {
    /// A CartPole with `config`, its state all zeros until the first [`Environment::reset`].
    pub fn new(config: CartPoleConfig) -> Self {
        Self {
            config,
            state: [0.0; 4],
            steps_beyond_terminated: None,
        }
    }

    /// `gym.make("CartPole-v0")`: the default CartPole under a 200-step time limit.
    pub fn v0() -> TimeLimit<CartPole> {
        Self::with_time_limit(CartPoleConfig::default(), V0_MAX_EPISODE_STEPS)
    }

    /// `gym.make("CartPole-v1")`: the default CartPole under a 500-step time limit.
    pub fn v1() -> TimeLimit<CartPole> {
        Self::with_time_limit(CartPoleConfig::default(), V1_MAX_EPISODE_STEPS)
    }

    /// A CartPole with `config` under a time limit of `max_episode_steps` (at least 1; 0 is
    /// taken as 1).
    pub fn with_time_limit(
        config: CartPoleConfig,
        max_episode_steps: usize,
    ) -> TimeLimit<CartPole> {
        let limit = NonZeroUsize::new(max_episode_steps).unwrap_or(NonZeroUsize::MIN);
        TimeLimit::new(Self::new(config), limit)
    }

    /// The settings this environment runs with.
    pub fn config(&self) -> &CartPoleConfig {
        &self.config
    }

    /// The full-precision state `[x, x_dot, theta, theta_dot]`.
    pub fn state(&self) -> [f64; 4] {
        self.state
    }

    /// Puts the system in `state` (as Gymnasium's `env.unwrapped.state = ...`) and starts
    /// counting steps beyond termination afresh.
    pub fn set_state(&mut self, state: [f64; 4]) {
        self.state = state;
        self.steps_beyond_terminated = None;
    }

    /// The observation of the current state: the state cast to `f32`.
    pub fn observation(&self) -> [f32; 4] {
        self.state.map(|v| v as f32)
    }

    /// How many steps were taken after the terminating one (`None` before termination).
    pub fn steps_beyond_terminated(&self) -> Option<u32> {
        self.steps_beyond_terminated
    }

    /// Whether `state` lies outside the 12° / 2.4 m limits (strict comparisons, as Gymnasium).
    // Gymnasium's four comparisons, not a range check: a NaN state does not terminate there.
    #[allow(clippy::manual_range_contains)]
    pub fn is_terminal(state: &[f64; 4]) -> bool {
        let [x, _, theta, _] = *state;
        x < -X_THRESHOLD
            || x > X_THRESHOLD
            || theta < -THETA_THRESHOLD_RADIANS
            || theta > THETA_THRESHOLD_RADIANS
    }

    /// Advances the physics by one step of [`TAU`] under `action`, in Gymnasium's exact order of
    /// floating-point operations.
    fn integrate(&mut self, action: Push) {
        let [x, x_dot, theta, theta_dot] = self.state;
        let force = match action {
            Push::Right => FORCE_MAG,
            Push::Left => -FORCE_MAG,
        };
        // One argument reduction for both; the same kernels as `libm::sin` and `libm::cos`.
        let (sin_theta, cos_theta) = libm::sincos(theta);
        let temp = (force + POLE_MASS_LENGTH * (theta_dot * theta_dot) * sin_theta) / TOTAL_MASS;
        let theta_acc = (GRAVITY * sin_theta - cos_theta * temp)
            / (HALF_LENGTH * (4.0 / 3.0 - MASS_POLE * (cos_theta * cos_theta) / TOTAL_MASS));
        let x_acc = temp - POLE_MASS_LENGTH * theta_acc * cos_theta / TOTAL_MASS;
        self.state = match self.config.integrator {
            Integrator::Euler => [
                x + TAU * x_dot,
                x_dot + TAU * x_acc,
                theta + TAU * theta_dot,
                theta_dot + TAU * theta_acc,
            ],
            Integrator::SemiImplicitEuler => {
                let x_dot = x_dot + TAU * x_acc;
                let theta_dot = theta_dot + TAU * theta_acc;
                [x + TAU * x_dot, x_dot, theta + TAU * theta_dot, theta_dot]
            }
        };
    }

    /// Gymnasium's reward rule, which also counts the steps taken after termination.
    fn reward(&mut self, terminated: bool) -> f64 {
        let sutton_barto = self.config.sutton_barto_reward;
        if !terminated {
            return if sutton_barto { 0.0 } else { 1.0 };
        }
        match &mut self.steps_beyond_terminated {
            None => {
                self.steps_beyond_terminated = Some(0);
                if sutton_barto { -1.0 } else { 1.0 }
            }
            Some(beyond) => {
                *beyond = beyond.saturating_add(1);
                if sutton_barto { -1.0 } else { 0.0 }
            }
        }
    }
}

impl Environment for CartPole {
    type Observation = [f32; 4];
    type Action = Push;

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> [f32; 4] {
        let ResetBounds { low, high } = self.config.reset_bounds;
        // NumPy's `uniform(low, high, size=4)`: one double per element, in order.
        self.state = core::array::from_fn(|_| uniform(rng, low, high));
        self.steps_beyond_terminated = None;
        self.observation()
    }

    fn step<R: Rng + ?Sized>(&mut self, action: Push, _rng: &mut R) -> Step<[f32; 4]> {
        self.integrate(action);
        let terminated = Self::is_terminal(&self.state);
        let reward = self.reward(terminated);
        Step {
            observation: self.observation(),
            reward,
            terminated,
            truncated: false,
        }
    }
}

impl Spaces for CartPole {
    /// `Discrete(2)`.
    fn action_space(&self) -> Space {
        Space::Discrete(
            Discrete::new(ACTION_COUNT).unwrap_or(Discrete::from_nonzero(NonZeroUsize::MIN)),
        )
    }

    /// `Box(-high, high, (4,), float32)` with high = [4.8, inf, 24° in radians, inf].
    fn observation_space(&self) -> Space {
        let high: Vec<f64> = OBSERVATION_HIGH.iter().map(|&h| f64::from(h)).collect();
        let low = high.iter().map(|h| -h).collect();
        match BoxSpace::new(low, high) {
            Some(space) => Space::Box(space),
            None => unreachable!("the bounds are ordered"),
        }
    }
}
