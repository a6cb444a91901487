//! The Q-learning lesson: training live on the lake, the update worked out, the charts, files,
//! and several seeds compared.

mod agent_table_view;
mod compare_panel;
mod files_panel;
mod lesson;
mod training_loop;
mod update_panel;

pub use lesson::QLearningLesson;
