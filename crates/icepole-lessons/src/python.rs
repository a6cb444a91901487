//! The page's runs as Python: self-contained scripts on today's Gymnasium API and NumPy that do
//! what a widget does, for the settings on screen. icepole's environments are Gymnasium's step
//! for step and its random numbers NumPy's draw for draw, so a script for a seeded run prints
//! what the page printed; each script says so, and the test command checks it on Gymnasium.
//!
//! Each script is a template, a real Python file in `crates/icepole-lessons/python/`
//! ([`templates`]), filled with the settings' values by [`Script::fill`]. A [`Script`] keeps its
//! lines tagged by what they do ([`Tag`]), so the page's code panel can light the line being
//! executed and show the values it touches.

pub mod cart_pole;
pub mod cart_pole_pushes;
pub mod cart_pole_table;
pub mod cliff_walking;
pub mod dqn;
pub mod dqn_seeds;
pub mod frozen_lake;
pub mod mdp;
pub mod planning;
pub mod q_learning;
pub mod q_learning_compare;
pub mod script;
pub mod seeds;
pub mod templates;

pub use script::{Line, Script, Tag};
