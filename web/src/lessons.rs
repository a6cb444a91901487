//! The lessons' views, one folder per lesson in teaching order; each takes [`LessonProps`] and
//! draws a model from the `icepole-lessons` crate. The shell's switch
//! ([`crate::app::lesson_switch`]) picks one.
//!
//! [`LessonProps`]: props::LessonProps

pub mod cart_pole;
pub mod cliff_walking;
pub mod dqn;
pub mod frozen_lake;
pub mod mdp;
pub mod planning;
pub mod props;
pub mod q_learning;
