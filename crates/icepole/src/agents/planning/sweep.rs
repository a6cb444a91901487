//! What every planner shares: when a sweep has converged, how much work a run may take, and
//! the snapshot each sweep yields.

use alloc::vec::Vec;

/// A sweep has converged when no value moved by this much or more.
pub const TOLERANCE: f64 = 1e-12;

/// The most work a planner does when run to convergence, counted in outcome backups (one
/// `p (r + gamma V(s'))` term): a value-iteration sweep costs every outcome of the table, a
/// policy-evaluation sweep the outcomes of the policy's actions. A backup takes about 2 ns
/// natively, so 5 x 10^7 of them take about a tenth of a second and a huge or slowly mixing
/// MDP cannot hold a page or a command for seconds. Slippery 4x4 FrozenLake (152 outcomes)
/// gets 328,947 sweeps, where `gamma = 1` needs 993; a slippery 2 x 200 lake (3,192 outcomes)
/// gets 15,664, where `gamma = 1` would need millions.
pub const WORK_BUDGET: u64 = 50_000_000;

/// Policy improvement switches to another action only if its `q` beats the current action's
/// by more than `IMPROVEMENT_MARGIN * (1 + |q_current|)`: evaluation stops within rounding of
/// the true values, and that rounding must not flip the policy back and forth forever.
pub const IMPROVEMENT_MARGIN: f64 = 1e-9;

/// How many sweeps of `work_per_sweep` backups fit in [`WORK_BUDGET`] (at least one).
pub fn sweep_budget(work_per_sweep: usize) -> usize {
    let sweeps = WORK_BUDGET / (work_per_sweep.max(1) as u64);
    usize::try_from(sweeps).unwrap_or(usize::MAX).max(1)
}

/// One sweep's result, as the iterators yield it.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// Which sweep this was, from 1.
    pub sweep: usize,
    /// The largest change of any value in this sweep.
    pub delta: f64,
    /// `V(s)` after the sweep.
    pub values: Vec<f64>,
    /// The value of the start distribution after the sweep.
    pub start_value: f64,
    /// The policy of the sweep: for value iteration the greedy action of the backup it made
    /// (the action that gave each new value), for policy evaluation the policy evaluated.
    pub policy: Vec<usize>,
}
