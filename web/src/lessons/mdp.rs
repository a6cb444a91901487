//! The MDP lesson: the three-state diagram, a walk through it and its discounted return.

mod diagram;
mod lesson;

pub use diagram::MdpDiagram;
pub use lesson::MdpLesson;
