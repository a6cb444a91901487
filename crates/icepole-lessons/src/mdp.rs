//! The MDP lesson: a walk through the lesson's three-state MDP ([`walk`]), what the page
//! prints of it ([`view`]) where its diagram's parts go ([`diagram`]), and its
//! prediction ([`prediction`]).

pub mod diagram;
pub mod prediction;
pub mod view;
pub mod walk;
