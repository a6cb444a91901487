//! Agents that act in environments: a random one, tabular Q-learning with its siblings SARSA
//! and Expected SARSA, value iteration (the optimum Q-learning is compared against), planning
//! one sweep at a time, and DQN.

pub mod dqn;
pub mod planning;
pub mod q_learning;
mod q_table;
pub mod random;
mod rollout;
pub mod value_iteration;

pub use q_learning::{
    Exploration, NoiseSampler, NumpyWholeFloats, QLearning, QLearningConfig, QLearningError,
    QUpdate, RewardsLine, TdAlgorithm, bucket_goal_counts,
};
pub use q_table::{QTable, argmax};
pub use random::RandomAgent;
pub use rollout::{Rollout, rollout};
pub use value_iteration::{Solution, ValueIterationError, discounted, finite_horizon};
