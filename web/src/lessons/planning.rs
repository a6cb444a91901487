//! The planning lesson: value and policy iteration stepped sweep by sweep on FrozenLake or the
//! three-state MDP, V as a heat map (or on the diagram), one state's backup in numbers, and
//! the chart of each sweep's largest change.

mod backup_panel;
mod lesson;
mod value_canvas;

pub use lesson::PlanningLesson;
