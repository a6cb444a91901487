//! The CliffWalking lesson: Q-learning, SARSA and Expected SARSA learn side by side on the same
//! seeds (Sutton and Barto's Example 6.6), the sum of rewards per episode averaged over the
//! seeds grows as they learn (the book's Figure 6.4), and each agent's greedy path is drawn on
//! its own grid. Before training, the learner guesses which way each agent's path will go;
//! the run's own paths give the answer.
//!
//! The work is split so that a pool of Web Workers takes it over: a [`RunSpec`] (an agent and
//! a seed) and the race's settings are all a worker needs to build a [`CliffRun`], which
//! reports its new episodes and its greedy policy as a [`RunReport`]; the [`Tally`] folds
//! reports in, in any order, and is all the page reads. [`Race`] hands its runs out to the
//! workers, or, where there are none, works every run on this thread, a slice per animation
//! frame: the same numbers either way.
//!
//! - [`race_config`]: the settings every run shares, and the list of runs;
//! - [`run`]: one agent on one seed, stepped an episode at a time;
//! - [`tally`]: the mean curves and the greedy paths, from the runs' reports;
//! - [`race`]: every run on this thread, round robin, within a time budget, or handed out to
//!   workers;
//! - [`run_job`] and [`remote`]: one run in a worker, and its messages as bytes;
//! - [`path_kind`]: which way a greedy path goes (the cliff's edge, the middle row, the top row);
//! - [`prompt`]: the learner's guesses and the run's answer;
//! - [`lab`]: the lesson's state machine (idle, training, finished);
//! - [`picture`] and [`view`]: what the grids, the chart and the sentences show.

pub mod lab;
pub mod path_kind;
pub mod picture;
pub mod prompt;
pub mod race;
pub mod race_config;
pub mod remote;
pub mod run;
pub mod run_job;
pub mod tally;
pub mod view;

pub use race::Race;
pub use race_config::{RaceConfig, RunSpec};
pub use run::{CliffRun, RunReport};
pub use tally::Tally;
