//! The MDP lesson: a walk through the lesson's three-state MDP ([`walk`]), what the page
//! prints of it ([`view`]) where its diagram's parts go ([`diagram`]), and its
//! prediction ([`prediction`]); beside them, what a supervised learner would be given on the
//! lake against what an agent gets ([`labels`]).

pub mod diagram;
pub mod labels;
pub mod prediction;
pub mod view;
pub mod walk;
