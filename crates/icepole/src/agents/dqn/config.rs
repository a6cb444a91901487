//! DQN recipes as data: every choice the lesson makes, and every fix, is a field.

use super::error::DqnError;
use crate::limits::{
    BATCH_SIZE, DQN_EPISODES, EPISODE_STEPS, HIDDEN_LAYERS, HIDDEN_UNITS, Limit, REPLAY_CAPACITY,
};
use alloc::vec;
use alloc::vec::Vec;

/// When the network learns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrainSchedule {
    /// The lesson: one update after each episode, on `min(replay length, batch_size)`
    /// transitions.
    AfterEachEpisode,
    /// One update every `every` environment steps, once the replay holds `learning_starts`
    /// transitions.
    EverySteps {
        /// Environment steps between updates.
        every: usize,
        /// Transitions to collect before the first update.
        learning_starts: usize,
    },
}

/// How much the agent explores.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EpsilonSchedule {
    /// The lesson's `get_epsilon(e) = max(min, min(ε, 1 - log10((e + 1)·decay)))`, fixed for
    /// episode `e`. Its ε starts at 1 and is multiplied by `decay` after every update (while
    /// above `min`), but the log term is below it from episode 1 on, so that decay never
    /// binds: ε is 1.0, 0.70, 0.52, 0.40, ... and 0.01 from episode 9 on.
    LessonLogDecay {
        /// The floor, 0.01 in the lesson.
        min: f64,
        /// The decay, 0.995 in the lesson.
        decay: f64,
    },
    /// Linear in environment steps from `start` to `end` over `steps`, then held at `end`.
    LinearPerStep {
        /// ε at step 0.
        start: f64,
        /// ε from step `steps` on.
        end: f64,
        /// The length of the ramp.
        steps: usize,
    },
}

/// The regression loss between Q(s, a) and its target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LossKind {
    /// Mean squared error.
    Mse,
    /// Huber with threshold `delta` (PyTorch's `smooth_l1_loss` for 1.0): quadratic near the
    /// target, linear far from it, so one bad target cannot blow up a step.
    Huber {
        /// The threshold between the quadratic and the linear part.
        delta: f64,
    },
}

/// Which outputs the loss averages over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LossScope {
    /// The lesson: the whole Q row against a copy of itself with the taken action's entry
    /// replaced by the target, so the untaken actions add zeros and the mean is over
    /// `2·batch` numbers (gradients are half those of the next option).
    AllActions,
    /// Q(s, a) of the taken action only (gather by action).
    TakenAction,
}

/// How bootstrap targets are computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TargetNetwork {
    /// The lesson: targets from the online network being trained.
    None,
    /// A copy of the online network, overwritten every `every` environment steps.
    Hard {
        /// Environment steps between copies.
        every: usize,
    },
    /// A lagging average, θ' ← τθ + (1 - τ)θ' after every update.
    Soft {
        /// The averaging weight.
        tau: f64,
    },
}

/// How replay batches are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sampling {
    /// The lesson's `random.sample`: distinct transitions.
    WithoutReplacement,
    /// Independent uniform draws, as SB3 and CleanRL draw.
    WithReplacement,
}

/// A DQN recipe for CartPole. [`DqnConfig::lesson`] is the lesson's; [`DqnConfig::improved`]
/// fixes what holds it back; `Default` is `improved`.
#[derive(Debug, Clone, PartialEq)]
pub struct DqnConfig {
    /// Hidden layer widths between the 4 inputs and 2 outputs ([24, 48] in both recipes).
    pub hidden: Vec<usize>,
    /// Episodes to run at most (1000).
    pub episodes: usize,
    /// The time limit (200: CartPole-v0).
    pub max_episode_steps: usize,
    /// The discount.
    pub gamma: f64,
    /// Adam's learning rate (PyTorch's defaults otherwise).
    pub learning_rate: f64,
    /// Transitions per update.
    pub batch_size: usize,
    /// Replay capacity (100,000: the lesson's `deque(maxlen=100000)`).
    pub replay_capacity: usize,
    /// How batches are drawn.
    pub sampling: Sampling,
    /// When updates happen.
    pub train: TrainSchedule,
    /// Exploration.
    pub epsilon: EpsilonSchedule,
    /// The loss.
    pub loss: LossKind,
    /// Which outputs the loss covers.
    pub loss_scope: LossScope,
    /// Where targets come from.
    pub target_network: TargetNetwork,
    /// Double DQN: the online network picks the next action, the target network values it.
    pub double_dqn: bool,
    /// Whether a time-limit truncation still bootstraps (`true`: only `terminated` stops it).
    /// The lesson's `done` covers both, so it treats the 200th step as a failure.
    pub bootstrap_on_truncation: bool,
    /// Clip gradients to this global norm before each Adam step.
    pub max_grad_norm: Option<f64>,
    /// Solved when the mean length of the last `solve_window` episodes reaches this (195).
    pub solve_mean: f64,
    /// The trailing window (100); also the earliest episode index that can count as solved.
    pub solve_window: usize,
}

impl Default for DqnConfig {
    fn default() -> Self {
        Self::improved()
    }
}

impl DqnConfig {
    /// The lesson's recipe to the letter: 4-24-48-2 ReLU, MSE over both outputs, Adam lr 0.01,
    /// γ = 1, replay 100,000 sampled without replacement, one update per episode on
    /// `min(len, 64)` transitions, targets from the online network itself, the lesson's
    /// per-episode log-decay ε, the time limit treated as terminal, CartPole-v0, 1000
    /// episodes, solved at a trailing-100 mean of 195 from episode 100 on.
    ///
    /// Two things differ only in form: the lesson's replay loop runs the network once per
    /// sampled transition, for Q(s) and for the target's max Q(s'), all with the same online
    /// weights before the Adam step; icepole runs the same numbers as two batches. And the
    /// arithmetic is `f64` where PyTorch's was `float32`. Every random draw (initialisation,
    /// exploration, `action_space.sample()`, `random.sample`, resets) comes from one seeded
    /// RNG rather than four, so a seed here is not a seed there; over seeds the recipe solves
    /// as often as the lesson's PyTorch code does (5 of seeds 0-9, 32 of 0-49).
    pub fn lesson() -> Self {
        Self {
            hidden: vec![24, 48],
            episodes: 1000,
            max_episode_steps: 200,
            gamma: 1.0,
            learning_rate: 0.01,
            batch_size: 64,
            replay_capacity: 100_000,
            sampling: Sampling::WithoutReplacement,
            train: TrainSchedule::AfterEachEpisode,
            epsilon: EpsilonSchedule::LessonLogDecay {
                min: 0.01,
                decay: 0.995,
            },
            loss: LossKind::Mse,
            loss_scope: LossScope::AllActions,
            target_network: TargetNetwork::None,
            double_dqn: false,
            bootstrap_on_truncation: false,
            max_grad_norm: None,
            solve_mean: 195.0,
            solve_window: 100,
        }
    }

    /// The same network on the same task, with the lesson's flaws fixed. Each departure and
    /// why; the choices were settled by sweeps over seeds (solved runs of 4 seeds, 400-500
    /// episodes each, in brackets):
    ///
    /// - **Train every step** (after 500 warm-up transitions) instead of once per episode: the
    ///   lesson makes one update per 10-200 steps of experience and learns slowly.
    /// - **Double DQN with a soft target network** (τ = 0.01): the lesson's targets come from
    ///   the network being trained, so every update chases its own estimate; the online
    ///   network picks the next action and the lagging copy values it, which also curbs the
    ///   overestimation of max Q. (Soft target alone 3/4; with double DQN 4/4.)
    /// - **γ = 0.99** instead of 1: with γ = 1 the value of balancing grows with the horizon;
    ///   0.99 keeps Q near 100. (γ = 0.95 and 0.98 did worse: 0/4.)
    /// - **Truncation bootstraps**: the 200th step is not a failure, so its target is
    ///   r + γ Q(s', a*) like any other step instead of the lesson's bare 1.
    /// - **MSE on Q(s, a) only**, no gradient clipping: Huber with clipping (SB3's defaults)
    ///   solved 1 of 4 seeds, since its linear part moves Q towards ~100 far more slowly;
    ///   the lesson's MSE over both outputs halves the gradient for nothing.
    /// - **ε linear per step** from 1 to 0.01 over 5,000 steps: the lesson's ε is 0.01 from
    ///   episode 9 on, before the network knows anything.
    /// - **Adam lr 1e-3**: 0.01 with per-step updates oscillates; 5e-4 was slower.
    /// - **Batch 64 drawn with replacement** (batch 32 also solved 4/4 but later, median 135
    ///   against 118 trials).
    pub fn improved() -> Self {
        Self {
            hidden: vec![24, 48],
            episodes: 1000,
            max_episode_steps: 200,
            gamma: 0.99,
            learning_rate: 1e-3,
            batch_size: 64,
            replay_capacity: 100_000,
            sampling: Sampling::WithReplacement,
            train: TrainSchedule::EverySteps {
                every: 1,
                learning_starts: 500,
            },
            epsilon: EpsilonSchedule::LinearPerStep {
                start: 1.0,
                end: 0.01,
                steps: 5_000,
            },
            loss: LossKind::Mse,
            loss_scope: LossScope::TakenAction,
            target_network: TargetNetwork::Soft { tau: 0.01 },
            double_dqn: true,
            bootstrap_on_truncation: true,
            max_grad_norm: None,
            solve_mean: 195.0,
            solve_window: 100,
        }
    }

    /// The layer sizes: 4 observations, the hidden widths, 2 actions.
    pub fn layer_sizes(&self) -> Vec<usize> {
        let mut sizes = vec![4];
        sizes.extend(&self.hidden);
        sizes.push(2);
        sizes
    }

    /// Checks every field's range; the error names the field. Every size the trainer
    /// reserves memory or time for is bounded by [`crate::limits`]: the hidden layers
    /// ([`HIDDEN_LAYERS`], [`HIDDEN_UNITS`]), [`DQN_EPISODES`], the time limit
    /// ([`EPISODE_STEPS`]), [`BATCH_SIZE`], [`REPLAY_CAPACITY`] and the solve window (at most
    /// [`DQN_EPISODES`]).
    pub fn validate(&self) -> Result<(), DqnError> {
        self.validate_ranges()?;
        let within = |field: &'static str, limit: Limit, value: usize| {
            limit
                .check_usize(value)
                .map(drop)
                .map_err(|error| DqnError::PastLimit { field, error })
        };
        within("hidden", HIDDEN_LAYERS, self.hidden.len())?;
        for &units in &self.hidden {
            within("hidden", HIDDEN_UNITS, units)?;
        }
        within("episodes", DQN_EPISODES, self.episodes)?;
        within("max_episode_steps", EPISODE_STEPS, self.max_episode_steps)?;
        within("batch_size", BATCH_SIZE, self.batch_size)?;
        within("replay_capacity", REPLAY_CAPACITY, self.replay_capacity)?;
        let window = Limit {
            name: "the solve window (episodes)",
            ..DQN_EPISODES
        };
        within("solve_window", window, self.solve_window)
    }

    /// The checks of every field's range that come before the limits (the lesson's messages).
    fn validate_ranges(&self) -> Result<(), DqnError> {
        let bad = |field: &'static str, reason: &'static str| {
            Err(DqnError::InvalidConfig { field, reason })
        };
        let unit = |x: f64| (0.0..=1.0).contains(&x);
        if self.hidden.contains(&0) {
            return bad("hidden", "every hidden layer needs at least one unit");
        }
        if self.episodes == 0 {
            return bad("episodes", "must be at least 1");
        }
        if self.max_episode_steps == 0 {
            return bad("max_episode_steps", "must be at least 1");
        }
        if !unit(self.gamma) {
            return bad("gamma", "must be in [0, 1]");
        }
        if !(self.learning_rate > 0.0 && self.learning_rate.is_finite()) {
            return bad("learning_rate", "must be positive and finite");
        }
        if self.batch_size == 0 {
            return bad("batch_size", "must be at least 1");
        }
        if self.replay_capacity == 0 {
            return bad("replay_capacity", "must be at least 1");
        }
        if let TrainSchedule::EverySteps {
            every,
            learning_starts,
        } = self.train
        {
            if every == 0 {
                return bad("train.every", "must be at least 1");
            }
            if learning_starts > self.replay_capacity {
                return bad("train.learning_starts", "cannot exceed the replay capacity");
            }
        }
        match self.epsilon {
            EpsilonSchedule::LessonLogDecay { min, decay } => {
                if !(unit(min) && decay > 0.0 && decay <= 1.0) {
                    return bad("epsilon", "needs min in [0, 1] and decay in (0, 1]");
                }
            }
            EpsilonSchedule::LinearPerStep { start, end, .. } => {
                if !unit(start) || !unit(end) {
                    return bad("epsilon", "start and end must be in [0, 1]");
                }
            }
        }
        if let LossKind::Huber { delta } = self.loss
            && !(delta > 0.0 && delta.is_finite())
        {
            return bad("loss.delta", "must be positive and finite");
        }
        match self.target_network {
            TargetNetwork::Hard { every: 0 } => {
                return bad("target_network.every", "must be at least 1");
            }
            TargetNetwork::Soft { tau } if !(tau > 0.0 && tau <= 1.0) => {
                return bad("target_network.tau", "must be in (0, 1]");
            }
            _ => {}
        }
        if self.double_dqn && self.target_network == TargetNetwork::None {
            return bad("double_dqn", "needs a target network");
        }
        if let Some(norm) = self.max_grad_norm
            && !(norm > 0.0 && norm.is_finite())
        {
            return bad("max_grad_norm", "must be positive and finite");
        }
        if self.solve_window == 0 || !self.solve_mean.is_finite() {
            return bad(
                "solve_window",
                "needs a window of at least 1 and a finite mean",
            );
        }
        Ok(())
    }
}
