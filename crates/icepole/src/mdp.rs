//! Tabular Markov decision processes: a finite set of states and actions and, for every
//! state-action pair, a list of outcomes `(probability, next state, reward, terminated)`.
//!
//! This is Gymnasium's `P[s][a]` table in a type. FrozenLake builds one
//! ([`FrozenLake::mdp`](crate::env::frozen_lake::FrozenLake::mdp)) and the lesson's three-state
//! MDP is one ([`Mdp::lesson`]), so value iteration and Q-learning serve both.
//!
//! ```
//! use icepole::mdp::Mdp;
//!
//! let mdp = Mdp::lesson();
//! assert_eq!((mdp.n_states(), mdp.n_actions()), (3, 2));
//! // From s1, action a0 reaches s0 with probability 0.7 and pays +5.
//! let first = mdp.outcomes(1, 0)[0];
//! assert_eq!((first.probability, first.next_state, first.reward), (0.7, 0, 5.0));
//! ```

mod environment;
mod error;
mod lesson;
mod table;

pub use environment::{MdpAction, MdpEnv, TabularEnvironment, categorical_sample};
pub use error::MdpError;
pub use table::{Mdp, Transition};
