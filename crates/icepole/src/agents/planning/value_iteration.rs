//! Value iteration, one sweep at a time.

use alloc::vec;
use alloc::vec::Vec;

use super::bellman::{CellBackup, FlatTable};
use super::endless::Actions;
use super::error::{PlanningError, check_gamma};
use super::sweep::{Sweep, TOLERANCE, sweep_budget};
use crate::agents::argmax;
use crate::mdp::Mdp;

/// Value iteration on a tabular MDP: each sweep sets `V(s) <- max_a sum p (r + gamma V(s'))`
/// for every state at once, from `V = 0`.
///
/// After a sweep, [`values`](Self::values) are the new values, [`delta`](Self::delta) the
/// largest change and [`policy`](Self::policy) the action that gave each new value (greedy
/// with respect to the values before the sweep, lowest index on ties). With `gamma = 1` and a
/// finite horizon of `k` sweeps, `V` is the best expected reward within `k` steps.
#[derive(Debug, Clone)]
pub struct ValueIteration {
    table: FlatTable,
    gamma: f64,
    values: Vec<f64>,
    q: Vec<f64>,
    sweeps: usize,
    delta: Option<f64>,
    max_sweeps: usize,
}

impl ValueIteration {
    /// Value iteration on `mdp` with discount `gamma` in `[0, 1]`, before its first sweep.
    ///
    /// With `gamma = 1` it first checks that the start cannot reach a never-ending part of
    /// the MDP that keeps paying ([`PlanningError::Endless`]).
    pub fn new(mdp: &Mdp, gamma: f64) -> Result<Self, PlanningError> {
        let table = FlatTable::new(mdp);
        check_gamma(&table, gamma, Actions::All)?;
        Ok(Self::unchecked(table, gamma))
    }

    /// Value iteration on a table already checked (the finite-horizon solver's).
    pub(crate) fn unchecked(table: FlatTable, gamma: f64) -> Self {
        let max_sweeps = sweep_budget(table.outcome_count());
        Self {
            values: vec![0.0; table.n_states],
            q: vec![0.0; table.n_states * table.n_actions],
            table,
            gamma,
            sweeps: 0,
            delta: None,
            max_sweeps,
        }
    }

    /// One sweep: backs up every state-action pair from the current values, then sets each
    /// value to its best `q`. Returns the largest change.
    pub fn sweep(&mut self) -> f64 {
        self.table.backup(self.gamma, &self.values, &mut self.q);
        let mut change: f64 = 0.0;
        for (value, row) in self
            .values
            .iter_mut()
            .zip(self.q.chunks(self.table.n_actions))
        {
            let best = row[argmax(row)];
            change = change.max((best - *value).abs());
            *value = best;
        }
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

    /// `V(s)` after the last sweep (all 0 before the first).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The value of the start distribution, `sum_s initial(s) V(s)`.
    pub fn start_value(&self) -> f64 {
        self.table.start_value(&self.values)
    }

    /// The last sweep's `q(s, a)`, row-major (`[s * n_actions + a]`).
    pub fn q_values(&self) -> &[f64] {
        &self.q
    }

    /// The last sweep's greedy action in every state (all 0 before the first sweep).
    pub fn policy(&self) -> Vec<usize> {
        self.q.chunks(self.table.n_actions).map(argmax).collect()
    }

    /// The greedy policy with respect to the current values, by one more backup (what a
    /// solver reports once the values have converged). Leaves [`Self::q_values`] as that
    /// backup.
    pub fn greedy_policy(&mut self) -> Vec<usize> {
        self.table.backup(self.gamma, &self.values, &mut self.q);
        self.policy()
    }

    /// The backup the next sweep would make in `state`, term by term; `None` for a state
    /// that does not exist.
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

    /// The most sweeps [`Self::run`] and the iterator make: [`super::WORK_BUDGET`] over the
    /// table's number of outcomes.
    pub fn max_sweeps(&self) -> usize {
        self.max_sweeps
    }

    /// Whether the budget of sweeps is spent.
    pub fn is_out_of_budget(&self) -> bool {
        self.sweeps >= self.max_sweeps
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
            policy: self.policy(),
        }
    }
}

impl Iterator for ValueIteration {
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
