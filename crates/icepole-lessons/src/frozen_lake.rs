//! The FrozenLake lesson: the lake played by hand or by a random agent.

pub mod agent_view;
pub mod gym_calls;
pub mod play;
pub mod prediction;

pub use play::{Ending, LakePlay};
