//! Charts drawn with plotters on a canvas, one file per lesson's set of charts.
pub mod cart_pole;
pub mod dqn;
pub mod qlearning;
