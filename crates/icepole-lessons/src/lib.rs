//! # icepole-lessons
//!
//! The lessons of icepole's browser app without the browser: each lesson's state machine
//! (the run it drives, what a button press does to it) and view-model (the numbers and
//! sentences the page shows), the settings a link carries with their URL query, and the file
//! formats of exports and imports. Nothing here imports Yew or `web-sys`, so all of it is
//! tested natively; the web crate only draws it and feeds it events.
//!
//! One module per lesson, in teaching order, plus what they share:
//! - [`settings`]: the lesson on screen, the seed, the map and the hyperparameters, and the
//!   URL query they live in;
//! - [`mdp`], [`frozen_lake`], [`planning`], [`q_learning`], [`cliff_walking`], [`cart_pole`],
//!   [`dqn`]: the lessons;
//! - [`grid_picture`]: what a FrozenLake canvas shows;
//! - [`animation`]: turning frame timestamps into simulation steps and time budgets;
//! - [`stats`]: the summaries the charts plot;
//! - [`counted`]: a count and its noun, singular for one;
//! - [`files`]: the formats of saved runs and exported Q-tables;
//! - [`jobs`]: training in a worker: the page's requests, the worker's reports, its loop.
//! - [`python`]: each run as a Python script on Gymnasium and NumPy that prints what the page
//!   printed.

pub mod animation;
pub mod cart_pole;
pub mod cliff_walking;
pub mod counted;
pub mod dqn;
pub mod files;
pub mod frozen_lake;
pub mod grid_picture;
pub mod jobs;
pub mod mdp;
pub mod planning;
pub mod prediction;
pub mod python;
pub mod q_learning;
pub mod settings;
pub mod stats;
