//! Deep Q-learning on CartPole, in the lesson's recipe ([`DqnConfig::lesson`]) or an improved
//! one ([`DqnConfig::improved`]), driven a few environment steps at a time by a
//! [`DqnTrainer`] so a browser can interleave training with drawing.
//!
//! ```
//! use icepole::agents::dqn::{DqnConfig, DqnTrainer};
//! use icepole::rng::Pcg64;
//! use rand_core::SeedableRng;
//!
//! let mut trainer = DqnTrainer::new(DqnConfig::lesson(), Pcg64::seed_from_u64(0))?;
//! trainer.advance(500)?; // 500 environment steps, with the updates the recipe makes
//! assert_eq!(trainer.env_steps(), 500);
//! assert!(trainer.episode_lengths().len() > 1);
//! let q = trainer.q_values([0.0, 0.0, 0.0, 0.0]);
//! assert!(q.iter().all(|v| v.is_finite()));
//! # Ok::<(), icepole::agents::dqn::DqnError>(())
//! ```

mod config;
mod error;
mod learn;
mod progress;
mod replay;
mod trainer;

pub use config::{
    DqnConfig, EpsilonSchedule, LossKind, LossScope, Sampling, TargetNetwork, TrainSchedule,
};
pub use error::DqnError;
pub use progress::{Progress, PythonFloat};
pub use replay::{ReplayBuffer, Transition};
pub use trainer::{DqnOutcome, DqnTrainer};
