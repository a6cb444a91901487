//! Policy improvement: the greedy policy with respect to a value function.

use alloc::vec::Vec;

use super::bellman::FlatTable;
use super::error::{PlanningError, check_policy};
use super::sweep::IMPROVEMENT_MARGIN;
use crate::mdp::Mdp;

/// A policy made greedy, and where it changed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Improvement {
    /// The improved policy, one action per state.
    pub policy: Vec<usize>,
    /// The states whose action changed, in increasing order; empty if the policy was
    /// already greedy (then policy iteration has found an optimal policy).
    pub changed: Vec<usize>,
}

/// The greedy policy with respect to `values`: in each state the action with the largest
/// `q(s, a) = sum p (r + gamma V(s'))`, lowest index on ties, except that the current action
/// stays unless the best beats it by more than [`IMPROVEMENT_MARGIN`] (relative).
///
/// ```
/// use icepole::agents::planning::{PolicyEvaluation, improve_policy};
/// use icepole::mdp::Mdp;
///
/// let mdp = Mdp::lesson();
/// let mut evaluation = PolicyEvaluation::new(&mdp, 0.9, vec![0, 0, 0]).unwrap();
/// evaluation.run();
/// // "Always a0" never leaves s0 and s2 and earns nothing there; from s2, a1 reaches s1,
/// // worth its +5 loop. In s0 both actions are still worth 0, so a0 stays.
/// let better = improve_policy(&mdp, 0.9, evaluation.values(), &[0, 0, 0]).unwrap();
/// assert_eq!((better.policy, better.changed), (vec![0, 0, 1], vec![2]));
/// ```
pub fn improve_policy(
    mdp: &Mdp,
    gamma: f64,
    values: &[f64],
    policy: &[usize],
) -> Result<Improvement, PlanningError> {
    let table = FlatTable::new(mdp);
    check_policy(&table, policy)?;
    if values.len() != table.n_states {
        return Err(PlanningError::PolicyLength {
            expected: table.n_states,
            found: values.len(),
        });
    }
    if !(0.0..=1.0).contains(&gamma) {
        return Err(PlanningError::Gamma(gamma));
    }
    Ok(improve(&table, gamma, values, policy))
}

/// [`improve_policy`] on a checked table, policy and values.
pub(super) fn improve(
    table: &FlatTable,
    gamma: f64,
    values: &[f64],
    policy: &[usize],
) -> Improvement {
    let n_actions = table.n_actions;
    let mut improved = Vec::with_capacity(policy.len());
    let mut changed = Vec::new();
    for (s, &current) in policy.iter().enumerate() {
        let q = |a: usize| table.backup_pair(gamma, values, s * n_actions + a);
        let current_q = q(current);
        let (mut best, mut best_q) = (0, q(0));
        for a in 1..n_actions {
            let qa = q(a);
            if qa > best_q {
                (best, best_q) = (a, qa);
            }
        }
        let margin = IMPROVEMENT_MARGIN * (1.0 + current_q.abs());
        if best != current && best_q > current_q + margin {
            improved.push(best);
            changed.push(s);
        } else {
            improved.push(current);
        }
    }
    Improvement {
        policy: improved,
        changed,
    }
}
