//! The Gymnasium interface shown live: each Reset and Step of the play widget written as the
//! Python call it stands for and what that call returns, in today's Gymnasium and in the
//! older `gym` the lesson's notebook used (a bare observation from `reset`, four values from
//! `step`), so a learner sees the same step through both interfaces.

use icepole::env::frozen_lake::Direction;

use crate::python::script::{float, python_bool, python_number};

/// How many calls the log keeps: the newest few are what a learner reads.
pub const KEPT_CALLS: usize = 6;

/// One call to the environment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GymCall {
    /// `env.reset(...)`: `seed` on the first reset of a session, none after.
    Reset {
        /// The seed passed, if any.
        seed: Option<u64>,
        /// The start state.
        observation: usize,
    },
    /// `env.step(action)`.
    Step {
        /// The action asked for.
        action: Direction,
        /// The state the step landed in.
        observation: usize,
        /// The step's reward.
        reward: f64,
        /// A hole or the goal ended the episode.
        terminated: bool,
        /// The time limit ended it.
        truncated: bool,
        /// The drawn outcome's probability, Gymnasium's `info["prob"]`.
        probability: f64,
    },
}

/// A call as one API writes it: the line typed and the value it returns.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Printed {
    /// The Python call, with a comment naming the action.
    pub call: String,
    /// Python's repr of the result.
    pub result: String,
}

impl GymCall {
    /// The call in Gymnasium 1.x: `reset` returns `(obs, info)`, `step` five values, the
    /// reward a Python int (as in Gymnasium 1.2.1 and later).
    pub fn gymnasium(&self) -> Printed {
        match *self {
            GymCall::Reset { seed, observation } => Printed {
                call: match seed {
                    Some(seed) => format!("env.reset(seed={seed})"),
                    None => "env.reset()".to_string(),
                },
                result: format!("({observation}, {{'prob': 1}})"),
            },
            GymCall::Step {
                action,
                observation,
                reward,
                terminated,
                truncated,
                probability,
            } => Printed {
                call: step_call(action),
                result: format!(
                    "({observation}, {}, {}, {}, {{'prob': {}}})",
                    python_number(reward),
                    python_bool(terminated),
                    python_bool(truncated),
                    float(probability)
                ),
            },
        }
    }

    /// The same call in gym 0.17 (`FrozenLake-v0`, the lesson's notebook): seeding is a call
    /// of its own, `reset` returns the observation alone, `step` returns
    /// `(obs, reward, done, info)` with a float reward, and gym's time limit sets `done` and
    /// adds `info["TimeLimit.truncated"]` (true unless the episode also ended by itself).
    pub fn old_gym(&self) -> Printed {
        match *self {
            GymCall::Reset { seed, observation } => Printed {
                call: match seed {
                    Some(seed) => format!("env.seed({seed}); env.reset()"),
                    None => "env.reset()".to_string(),
                },
                result: observation.to_string(),
            },
            GymCall::Step {
                action,
                observation,
                reward,
                terminated,
                truncated,
                probability,
            } => {
                let limit = if truncated {
                    format!(", 'TimeLimit.truncated': {}", python_bool(!terminated))
                } else {
                    String::new()
                };
                Printed {
                    call: step_call(action),
                    result: format!(
                        "({observation}, {}, {}, {{'prob': {}{limit}}})",
                        float(reward),
                        python_bool(terminated || truncated),
                        float(old_gym_probability(probability))
                    ),
                }
            }
        }
    }
}

/// The probability as gym 0.17 computed it: every slippery outcome exactly 1/3, where
/// Gymnasium 1.2.1 and later compute each slip as `(1 - 1/3) / 2`, one ulp above.
fn old_gym_probability(probability: f64) -> f64 {
    if probability < 1.0 { 1.0 / 3.0 } else { 1.0 }
}

/// `env.step(2)  # Right`.
fn step_call(action: Direction) -> String {
    format!("env.step({})  # {}", action.index(), action.name())
}

/// The newest calls of a session, oldest first.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct GymLog {
    calls: Vec<GymCall>,
}

impl GymLog {
    /// Adds a call, forgetting the oldest beyond [`KEPT_CALLS`].
    pub fn push(&mut self, call: GymCall) {
        // A handful of calls: shifting them costs nothing, and a Vec is code the page has anyway.
        if self.calls.len() == KEPT_CALLS {
            self.calls.remove(0);
        }
        self.calls.push(call);
    }

    /// The calls kept, oldest first.
    pub fn calls(&self) -> impl Iterator<Item = &GymCall> {
        self.calls.iter()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step(terminated: bool, truncated: bool) -> GymCall {
        GymCall::Step {
            action: Direction::Right,
            observation: 15,
            reward: 1.0,
            terminated,
            truncated,
            probability: 0.33333333333333337,
        }
    }

    #[test]
    fn gymnasium_returns_five_values_and_an_int_reward() {
        let p = step(true, false).gymnasium();
        assert_eq!(p.call, "env.step(2)  # Right");
        assert_eq!(
            p.result,
            "(15, 1, True, False, {'prob': 0.33333333333333337})"
        );
        let reset = GymCall::Reset {
            seed: Some(42),
            observation: 0,
        };
        assert_eq!(reset.gymnasium().call, "env.reset(seed=42)");
        assert_eq!(reset.gymnasium().result, "(0, {'prob': 1})");
    }

    #[test]
    fn old_gym_folds_both_endings_into_done() {
        assert_eq!(
            step(true, false).old_gym().result,
            "(15, 1.0, True, {'prob': 0.3333333333333333})"
        );
        // Cut by the limit alone: the key says so.
        assert_eq!(
            step(false, true).old_gym().result,
            "(15, 1.0, True, {'prob': 0.3333333333333333, 'TimeLimit.truncated': True})"
        );
        // Both at once: done was already true, so gym's wrapper writes False.
        assert!(
            step(true, true)
                .old_gym()
                .result
                .ends_with("'TimeLimit.truncated': False})")
        );
        let reset = GymCall::Reset {
            seed: Some(3),
            observation: 0,
        };
        assert_eq!(reset.old_gym().call, "env.seed(3); env.reset()");
        assert_eq!(reset.old_gym().result, "0");
    }

    #[test]
    fn the_log_keeps_the_newest_calls() {
        let mut log = GymLog::default();
        for k in 0..KEPT_CALLS + 2 {
            log.push(GymCall::Reset {
                seed: None,
                observation: k,
            });
        }
        let kept: Vec<usize> = log
            .calls()
            .map(|c| match c {
                GymCall::Reset { observation, .. } => *observation,
                GymCall::Step { .. } => usize::MAX,
            })
            .collect();
        assert_eq!(kept, (2..KEPT_CALLS + 2).collect::<Vec<_>>());
    }
}
