//! Iterative policy evaluation, one sweep at a time.

use alloc::vec;
use alloc::vec::Vec;

use super::bellman::{CellBackup, FlatTable};
use super::endless::Actions;
use super::error::{PlanningError, check_gamma, check_policy};
use super::sweep::{Sweep, TOLERANCE, WORK_BUDGET};
use crate::mdp::Mdp;

/// The value of one deterministic policy: each sweep sets
/// `V(s) <- sum p (r + gamma V(s'))` over the outcomes of the policy's action in `s`, for every
/// state at once, from `V = 0` (or the values given to [`Self::with_values`]).
///
/// With `gamma = 1` the constructor checks that the policy's value is finite: it refuses a
/// policy that, from somewhere the start can reach, never ends the episode while rewards keep
/// coming ([`PlanningError::Endless`]; for one policy the check is exact).
#[derive(Debug, Clone)]
pub struct PolicyEvaluation {
    table: FlatTable,
    gamma: f64,
    policy: Vec<usize>,
    values: Vec<f64>,
    scratch: Vec<f64>,
    sweeps: usize,
    delta: Option<f64>,
    work: u64,
}

impl PolicyEvaluation {
    /// Evaluation of `policy` (one action per state) on `mdp` with `gamma` in `[0, 1]`.
    pub fn new(mdp: &Mdp, gamma: f64, policy: Vec<usize>) -> Result<Self, PlanningError> {
        Self::on_table(FlatTable::new(mdp), gamma, policy)
    }

    pub(crate) fn on_table(
        table: FlatTable,
        gamma: f64,
        policy: Vec<usize>,
    ) -> Result<Self, PlanningError> {
        check_policy(&table, &policy)?;
        check_gamma(&table, gamma, Actions::Policy(&policy))?;
        Ok(Self {
            values: vec![0.0; table.n_states],
            scratch: vec![0.0; table.n_states],
            table,
            gamma,
            policy,
            sweeps: 0,
            delta: None,
            work: 0,
        })
    }

    /// Starts from `values` instead of 0 (policy iteration starts each evaluation from the
    /// last one's values). Ignored unless there is one value per state.
    pub fn with_values(mut self, values: &[f64]) -> Self {
        if values.len() == self.values.len() {
            self.values.copy_from_slice(values);
        }
        self
    }

    /// One sweep; returns the largest change.
    pub fn sweep(&mut self) -> f64 {
        let n_actions = self.table.n_actions;
        let mut change: f64 = 0.0;
        for (s, slot) in self.scratch.iter_mut().enumerate() {
            let pair = s * n_actions + self.policy[s];
            self.work += (self.table.starts[pair + 1] - self.table.starts[pair]) as u64;
            *slot = self.table.backup_pair(self.gamma, &self.values, pair);
            change = change.max((*slot - self.values[s]).abs());
        }
        core::mem::swap(&mut self.values, &mut self.scratch);
        self.sweeps += 1;
        self.delta = Some(change);
        change
    }

    /// Sweeps until converged or out of budget; returns whether it converged.
    pub fn run(&mut self) -> bool {
        while !self.is_converged() && !self.is_out_of_budget() {
            self.sweep();
        }
        self.is_converged()
    }

    /// The policy evaluated.
    pub fn policy(&self) -> &[usize] {
        &self.policy
    }

    /// `V(s)` after the last sweep.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The value of the start distribution.
    pub fn start_value(&self) -> f64 {
        self.table.start_value(&self.values)
    }

    /// The backup of every action in `state` from the current values, term by term.
    pub fn explain(&self, state: usize) -> Option<CellBackup> {
        self.table.explain(state, self.gamma, &self.values)
    }

    /// The largest change of the last sweep, `None` before the first.
    pub fn delta(&self) -> Option<f64> {
        self.delta
    }

    /// Sweeps made.
    pub fn sweeps(&self) -> usize {
        self.sweeps
    }

    /// Whether the last sweep changed no value by [`TOLERANCE`] or more.
    pub fn is_converged(&self) -> bool {
        self.delta.is_some_and(|d| d < TOLERANCE)
    }

    /// Whether [`WORK_BUDGET`] outcome backups have been spent.
    pub fn is_out_of_budget(&self) -> bool {
        self.work >= WORK_BUDGET
    }

    /// Outcome backups made so far.
    pub fn work(&self) -> u64 {
        self.work
    }

    /// The discount.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The current state as a [`Sweep`] snapshot.
    pub fn snapshot(&self) -> Sweep {
        Sweep {
            sweep: self.sweeps,
            delta: self.delta.unwrap_or(f64::INFINITY),
            values: self.values.clone(),
            start_value: self.start_value(),
            policy: self.policy.clone(),
        }
    }

    pub(crate) fn table(&self) -> &FlatTable {
        &self.table
    }

    /// Hands the evaluation a new policy to evaluate from the current values (checked by the
    /// caller), counting `work` more backups spent on choosing it.
    pub(crate) fn restart(&mut self, policy: Vec<usize>, work: u64) {
        self.policy = policy;
        self.delta = None;
        self.work += work;
    }
}

impl Iterator for PolicyEvaluation {
    type Item = Sweep;

    /// One sweep and its snapshot; `None` once converged or out of budget.
    fn next(&mut self) -> Option<Sweep> {
        if self.is_converged() || self.is_out_of_budget() {
            return None;
        }
        self.sweep();
        Some(self.snapshot())
    }
}
