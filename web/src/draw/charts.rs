//! The lessons' charts, drawn on a canvas in the one [`chart_style`] inside a [`plot`] frame:
//! one linear function per chart that returns a `Result` and uses `?`.
//!
//! [`chart_style`]: super::chart_style
//! [`plot`]: super::plot

pub mod cart_pole;
pub mod cliff_walking;
pub mod dqn;
pub mod planning;
pub mod q_learning;
