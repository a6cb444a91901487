//! The FrozenLake lesson: the lake played by hand or by a random agent.

mod gym_panel;
mod lesson;

pub use lesson::FrozenLakeLesson;
