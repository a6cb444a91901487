//! The planning lesson: value iteration and policy iteration on FrozenLake (any map the
//! lesson's controls give) and on the first lesson's three-state MDP, one sweep at a time.
//! The page shows V as a heat map with numbers (or on the MDP's diagram), the greedy policy
//! as arrows, one state's Bellman backup worked out in numbers, the largest change of every
//! sweep, and where the policy stopped changing.
//!
//! - [`problem`]: what is planned on, with its state and action names;
//! - [`session`]: the planner stepped sweep by sweep, with its history and how it ended;
//! - [`backup`]: one state's backup as the page prints it;
//! - [`status`]: the sentences on how the planning stands;
//! - [`prediction`]: the lesson's "predict, then run" question, answered by both planners;
//! - [`picture`] and [`view`]: what the grid, the chart and the sentences show.

pub mod backup;
pub mod picture;
pub mod prediction;
pub mod problem;
pub mod session;
pub mod status;
pub mod view;

pub use problem::Problem;
pub use session::Session;
