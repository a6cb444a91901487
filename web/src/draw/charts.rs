//! The lessons' charts, drawn with plotters on a canvas in the one [`chart_style`]: one
//! linear function per chart that returns a `Result` and uses `?`.
//!
//! [`chart_style`]: super::chart_style

pub mod cart_pole;
pub mod cliff_walking;
pub mod dqn;
pub mod planning;
pub mod q_learning;
