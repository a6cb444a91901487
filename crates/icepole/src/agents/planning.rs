//! Planning with a known model, one sweep at a time: policy evaluation, policy improvement,
//! policy iteration and value iteration for any [`Mdp`](crate::mdp::Mdp) (FrozenLake,
//! CliffWalking, the lesson's three-state MDP).
//!
//! Every planner here is a value you step: each [`sweep`](ValueIteration::sweep) backs up every
//! state once, synchronously (all new values from the old ones, as two arrays), and leaves the
//! sweep's values, greedy policy and largest change readable, so a lesson can show them one
//! press at a time. As iterators they yield a [`Sweep`] snapshot per sweep and stop once the
//! largest change falls below [`TOLERANCE`] or the work budget ([`WORK_BUDGET`]) runs out.
//!
//! A backup is `q(s, a) = sum over outcomes p (r + gamma V(s'))` in table order, with no
//! bootstrap past a terminating outcome; ties between actions go to the lowest index
//! (NumPy's `argmax`), except in policy improvement, which keeps the current action unless
//! another is better by more than [`IMPROVEMENT_MARGIN`].
//!
//! `gamma = 1` is allowed: it converges on episodic MDPs whose episodes can end from
//! everywhere (FrozenLake, CliffWalking). Where the start can reach a part of the MDP that
//! never ends and keeps paying rewards, the constructors refuse with
//! [`PlanningError::Endless`] instead of sweeping forever (the lesson's MDP has no end at all).
//!
//! ```
//! use icepole::agents::planning::{PolicyIteration, PolicyStep, ValueIteration};
//! use icepole::env::cliff_walking::CliffWalking;
//!
//! let env = CliffWalking::new(false);
//! let mut planner = ValueIteration::new(env.mdp(), 1.0).unwrap();
//! let first = planner.next().unwrap();
//! assert_eq!((first.sweep, first.delta), (1, 1.0)); // every value becomes -1 (or -100)
//! assert!(planner.run());
//! assert_eq!(planner.start_value(), -13.0); // the path along the edge
//!
//! // Policy iteration from "always right" (which walks off the cliff and back, but ends).
//! let mut planner = PolicyIteration::new(env.mdp(), 0.9, vec![1; 48]).unwrap();
//! let steps: Vec<PolicyStep> = planner.by_ref().collect();
//! assert_eq!(steps.last(), Some(&PolicyStep::Stable));
//! assert!(planner.is_stable());
//! ```

mod bellman;
mod endless;
mod error;
mod policy_evaluation;
mod policy_improvement;
mod policy_iteration;
mod sweep;
mod value_iteration;

pub use bellman::{ActionBackup, BackupTerm, CellBackup};
pub use endless::EndlessRewards;
pub use error::PlanningError;
pub use policy_evaluation::PolicyEvaluation;
pub use policy_improvement::{Improvement, improve_policy};
pub use policy_iteration::{PolicyIteration, PolicyStep};
pub use sweep::{IMPROVEMENT_MARGIN, Sweep, TOLERANCE, WORK_BUDGET, sweep_budget};
pub use value_iteration::ValueIteration;

pub(crate) use bellman::FlatTable;
