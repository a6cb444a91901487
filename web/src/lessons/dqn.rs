//! The DQN lesson: a network learning CartPole live, with its charts, its drawing and its
//! files.

mod files_panel;
mod form;
mod lesson;
mod paint;
mod seed_charts;
mod seeds_panel;
mod stage_handle;

pub use lesson::DqnLesson;
