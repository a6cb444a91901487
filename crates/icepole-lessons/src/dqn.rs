//! The DQN lesson: the hyperparameters a learner may edit ([`params`]), the recipes described
//! from their configurations ([`recipe_text`]), and the run split where it runs:
//! - in a worker: the run with all the page draws beside it ([`session`]), worked a slice at a
//!   time into reports ([`lesson_job`], [`report`]);
//! - in the page: the copy built from those reports ([`mirror`]), its network on one state
//!   ([`forward`]) and the plan of each animation frame ([`stage`]);
//! - many seeds of each recipe side by side: each seed's run ([`seed_job`]) and the page's
//!   tally of them ([`seeds`]), and the question a learner answers before running them
//!   ([`seeds_prediction`]).

pub mod forward;
pub mod lesson_job;
pub mod mirror;
pub mod params;
pub mod recipe_text;
pub mod report;
pub mod seed_job;
pub mod seeds;
pub mod seeds_prediction;
pub mod session;
pub mod stage;
