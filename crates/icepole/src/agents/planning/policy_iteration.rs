//! Policy iteration, one step at a time: evaluation sweeps until the values settle, then one
//! improvement, until the policy stops changing.

use alloc::vec::Vec;

use super::bellman::{CellBackup, FlatTable};
use super::endless::{Actions, EndlessRewards, endless_rewards};
use super::error::PlanningError;
use super::policy_evaluation::PolicyEvaluation;
use super::policy_improvement::improve;
use super::sweep::Sweep;
use crate::mdp::Mdp;

/// What one [`PolicyIteration::step`] did.
#[derive(Debug, Clone, PartialEq)]
pub enum PolicyStep {
    /// One sweep of evaluating the current policy.
    Evaluated {
        /// Which sweep, counting every evaluation sweep so far, from 1.
        sweep: usize,
        /// Its largest change.
        delta: f64,
    },
    /// The evaluation had converged and the policy was made greedy with respect to its values.
    Improved {
        /// The states whose action changed (never empty: no change is [`Self::Stable`]).
        changed: Vec<usize>,
    },
    /// The greedy policy is the current one: it is optimal, and policy iteration has ended.
    Stable,
    /// With `gamma = 1` the improved policy would collect rewards forever without ending, so
    /// its value is infinite or undefined, and policy iteration stops with the policy before.
    Endless(EndlessRewards),
}

/// Policy iteration from a given policy: [`step`](Self::step) makes one evaluation sweep
/// while the current policy's values are still moving, then one improvement; it stops when an
/// improvement changes nothing ([`PolicyStep::Stable`]). Each evaluation starts from the
/// previous one's values. The work budget ([`super::WORK_BUDGET`]) covers all of it.
#[derive(Debug, Clone)]
pub struct PolicyIteration {
    evaluation: PolicyEvaluation,
    improvements: usize,
    finished: bool,
    endless: Option<EndlessRewards>,
}

impl PolicyIteration {
    /// Policy iteration on `mdp` with `gamma` in `[0, 1]`, starting from `policy`. With
    /// `gamma = 1` the starting policy must have a finite value (see [`PolicyEvaluation`]).
    pub fn new(mdp: &Mdp, gamma: f64, policy: Vec<usize>) -> Result<Self, PlanningError> {
        Ok(Self {
            evaluation: PolicyEvaluation::new(mdp, gamma, policy)?,
            improvements: 0,
            finished: false,
            endless: None,
        })
    }

    /// One evaluation sweep or one improvement; `None` once stable, stopped, or out of budget.
    pub fn step(&mut self) -> Option<PolicyStep> {
        if self.finished || self.evaluation.is_out_of_budget() {
            return None;
        }
        if !self.evaluation.is_converged() {
            let delta = self.evaluation.sweep();
            let sweep = self.evaluation.sweeps();
            return Some(PolicyStep::Evaluated { sweep, delta });
        }
        let table: &FlatTable = self.evaluation.table();
        let gamma = self.evaluation.gamma();
        let improvement = improve(
            table,
            gamma,
            self.evaluation.values(),
            self.evaluation.policy(),
        );
        if improvement.changed.is_empty() {
            self.finished = true;
            return Some(PolicyStep::Stable);
        }
        if gamma == 1.0
            && let Some(found) = endless_rewards(table, Actions::Policy(&improvement.policy))
        {
            self.finished = true;
            self.endless = Some(found);
            return Some(PolicyStep::Endless(found));
        }
        let work = table.outcome_count() as u64;
        self.evaluation.restart(improvement.policy, work);
        self.improvements += 1;
        Some(PolicyStep::Improved {
            changed: improvement.changed,
        })
    }

    /// Steps until stable, stopped or out of budget; returns whether it reached a stable
    /// (optimal) policy.
    pub fn run(&mut self) -> bool {
        while self.step().is_some() {}
        self.is_stable()
    }

    /// Whether the last improvement changed nothing: the policy is optimal and its values
    /// are the optimal values (to within the evaluation's tolerance).
    pub fn is_stable(&self) -> bool {
        self.finished && self.endless.is_none()
    }

    /// The current policy.
    pub fn policy(&self) -> &[usize] {
        self.evaluation.policy()
    }

    /// The current policy's values as evaluated so far.
    pub fn values(&self) -> &[f64] {
        self.evaluation.values()
    }

    /// The value of the start distribution.
    pub fn start_value(&self) -> f64 {
        self.evaluation.start_value()
    }

    /// The largest change of the last evaluation sweep, `None` right after an improvement.
    pub fn delta(&self) -> Option<f64> {
        self.evaluation.delta()
    }

    /// Whether the current policy's evaluation has converged (the next step improves).
    pub fn is_evaluated(&self) -> bool {
        self.evaluation.is_converged()
    }

    /// Evaluation sweeps made in all.
    pub fn sweeps(&self) -> usize {
        self.evaluation.sweeps()
    }

    /// Improvements that changed the policy.
    pub fn improvements(&self) -> usize {
        self.improvements
    }

    /// Why policy iteration stopped early with `gamma = 1`, if it did.
    pub fn endless(&self) -> Option<EndlessRewards> {
        self.endless
    }

    /// Whether the work budget is spent.
    pub fn is_out_of_budget(&self) -> bool {
        self.evaluation.is_out_of_budget()
    }

    /// The backup of every action in `state` from the current values, term by term.
    pub fn explain(&self, state: usize) -> Option<CellBackup> {
        self.evaluation.explain(state)
    }

    /// The current state as a [`Sweep`] snapshot (the policy is the one being evaluated).
    pub fn snapshot(&self) -> Sweep {
        self.evaluation.snapshot()
    }
}

impl Iterator for PolicyIteration {
    type Item = PolicyStep;

    fn next(&mut self) -> Option<PolicyStep> {
        self.step()
    }
}
