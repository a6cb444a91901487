//! The MDP lesson: labels against rewards on the lake, the three-state diagram, a walk through
//! it and its discounted return.

mod diagram;
mod labels_view;
mod lesson;

pub use diagram::MdpDiagram;
pub use lesson::MdpLesson;
