//! Value iteration: the optimal values and a greedy policy of a tabular MDP, the yardstick
//! Q-learning is measured against.
//!
//! Two objectives:
//! - [`finite_horizon`]: the best chance of reward within `H` steps, undiscounted. With `H`
//!   the time limit this is what Gymnasium's registration comments call the optimum (0.74 for
//!   4x4 FrozenLake in 100 steps, 0.91 for 8x8 in 200).
//! - [`discounted`]: `E[sum gamma^t r_t]` with no time limit, iterated to a fixed point.
//!
//! Both back up `Q(s, a) = sum p (r + gamma V(s'))` over the table's outcomes in order, with
//! no bootstrap past a terminal outcome, and break ties between actions toward the lowest
//! index (NumPy's `argmax`).
//!
//! ```
//! use icepole::agents::{discounted, finite_horizon};
//! use icepole::env::frozen_lake::FrozenLake;
//!
//! let env = FrozenLake::four_by_four(true);
//! let best = finite_horizon(env.mdp(), 100);
//! assert!((best.start_value(env.mdp()) - 0.744190).abs() < 5e-7);
//! let best = discounted(env.mdp(), 0.99).unwrap();
//! assert!((best.start_value(env.mdp()) - 0.542026).abs() < 5e-7);
//! assert_eq!(best.policy, [0, 3, 3, 3, 0, 0, 0, 0, 3, 1, 0, 0, 0, 2, 1, 0]);
//! ```

use alloc::vec;
use alloc::vec::Vec;
use core::fmt;

use super::argmax;
use crate::mdp::Mdp;

/// When [`discounted`] stops: the largest change of any value in one sweep is below this.
pub const TOLERANCE: f64 = 1e-12;

/// The most sweeps [`discounted`] makes before reporting [`ValueIterationError::NotConverged`].
pub const MAX_SWEEPS: usize = 10_000_000;

/// Optimal values and a greedy policy.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// `V(s)` for every state.
    pub values: Vec<f64>,
    /// The greedy action in every state (for a finite horizon: with the whole horizon left).
    pub policy: Vec<usize>,
    /// Sweeps made.
    pub sweeps: usize,
}

impl Solution {
    /// The value of the start distribution, `sum_s initial(s) V(s)`.
    pub fn start_value(&self, mdp: &Mdp) -> f64 {
        mdp.initial()
            .iter()
            .zip(&self.values)
            .map(|(p, v)| p * v)
            .sum()
    }
}

/// Why value iteration gave no answer.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum ValueIterationError {
    /// `gamma` is not in `(0, 1]`.
    Gamma(f64),
    /// The values were still changing after [`MAX_SWEEPS`] sweeps (with `gamma = 1`, some
    /// policy never ends and collects reward forever).
    NotConverged {
        /// The largest change in the last sweep.
        last_change: f64,
    },
}

impl fmt::Display for ValueIterationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Gamma(gamma) => write!(f, "gamma must be in (0, 1], not {gamma}"),
            Self::NotConverged { last_change } => write!(
                f,
                "value iteration did not converge in {MAX_SWEEPS} sweeps (last change {last_change:e})"
            ),
        }
    }
}

impl core::error::Error for ValueIterationError {}

/// The table flattened for fast sweeps: outcome `k` of pair `pair` is at
/// `starts[pair] + k`. `continues` is 0 for a terminal outcome and 1 otherwise, so
/// `reward + continues * (gamma * V)` is bit for bit `reward + (terminated ? 0 : gamma * V)`.
struct FlatTable {
    starts: Vec<usize>,
    probability: Vec<f64>,
    next_state: Vec<usize>,
    reward: Vec<f64>,
    continues: Vec<f64>,
}

impl FlatTable {
    fn new(mdp: &Mdp) -> Self {
        let mut table = Self {
            starts: Vec::with_capacity(mdp.all_outcomes().len() + 1),
            probability: Vec::new(),
            next_state: Vec::new(),
            reward: Vec::new(),
            continues: Vec::new(),
        };
        table.starts.push(0);
        for outcomes in mdp.all_outcomes() {
            for t in outcomes {
                table.probability.push(t.probability);
                table.next_state.push(t.next_state);
                table.reward.push(t.reward);
                table.continues.push(if t.terminated { 0.0 } else { 1.0 });
            }
            table.starts.push(table.probability.len());
        }
        table
    }

    /// One Bellman backup of every state-action pair into `q` (row-major), from `values`:
    /// `q(s, a) = sum p (r + gamma V(s'))`, summed in table order.
    fn backup(&self, gamma: f64, values: &[f64], q: &mut [f64]) {
        for (slot, bounds) in q.iter_mut().zip(self.starts.windows(2)) {
            let mut total = 0.0;
            for k in bounds[0]..bounds[1] {
                let future = self.continues[k] * (gamma * values[self.next_state[k]]);
                total += self.probability[k] * (self.reward[k] + future);
            }
            *slot = total;
        }
    }
}

/// Writes `max_a q[s, a]` into `values` and returns the largest change.
fn maximise(q: &[f64], n_actions: usize, values: &mut [f64]) -> f64 {
    let mut change: f64 = 0.0;
    for (value, row) in values.iter_mut().zip(q.chunks(n_actions)) {
        let best = row[argmax(row)];
        change = change.max((best - *value).abs());
        *value = best;
    }
    change
}

fn greedy(q: &[f64], n_actions: usize) -> Vec<usize> {
    q.chunks(n_actions).map(argmax).collect()
}

/// Backward induction over `horizon` steps, undiscounted: `V_k(s)` is the best expected
/// reward within `k` steps, `V_0 = 0`. The policy is greedy for the first step, with
/// `horizon` steps to go (all zeros for `horizon == 0`).
pub fn finite_horizon(mdp: &Mdp, horizon: usize) -> Solution {
    let n_actions = mdp.n_actions();
    let mut values = vec![0.0; mdp.n_states()];
    let mut q = vec![0.0; mdp.n_states() * n_actions];
    let table = FlatTable::new(mdp);
    for _ in 0..horizon {
        table.backup(1.0, &values, &mut q);
        maximise(&q, n_actions, &mut values);
    }
    Solution {
        values,
        policy: greedy(&q, n_actions),
        sweeps: horizon,
    }
}

/// Discounted value iteration from `V = 0` until no value moves by [`TOLERANCE`] in a sweep;
/// the policy is greedy with respect to the final values. `gamma = 1` is allowed and
/// converges when every optimal policy ends (FrozenLake: 14/17 on 4x4).
pub fn discounted(mdp: &Mdp, gamma: f64) -> Result<Solution, ValueIterationError> {
    if !(gamma > 0.0 && gamma <= 1.0) {
        return Err(ValueIterationError::Gamma(gamma));
    }
    let n_actions = mdp.n_actions();
    let mut values = vec![0.0; mdp.n_states()];
    let mut q = vec![0.0; mdp.n_states() * n_actions];
    let mut last_change = f64::INFINITY;
    let table = FlatTable::new(mdp);
    for sweep in 1..=MAX_SWEEPS {
        table.backup(gamma, &values, &mut q);
        last_change = maximise(&q, n_actions, &mut values);
        if last_change < TOLERANCE {
            table.backup(gamma, &values, &mut q);
            return Ok(Solution {
                values,
                policy: greedy(&q, n_actions),
                sweeps: sweep,
            });
        }
    }
    Err(ValueIterationError::NotConverged { last_change })
}
