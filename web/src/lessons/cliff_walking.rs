//! The CliffWalking lesson: Q-learning, SARSA and Expected SARSA raced on the same seeds, the
//! book's figure growing live, each agent's greedy paths on its own grid, and the learner's
//! guesses answered by the run.

mod guesses;
mod lesson;
mod race_driver;

pub use lesson::CliffWalkingLesson;
