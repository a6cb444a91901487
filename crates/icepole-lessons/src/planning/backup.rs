//! One state's Bellman backup as the page prints it: for every action, each outcome's
//! `p x (r + gamma x V(s'))` in numbers and their sum `q(s, a)`, then what the next step does
//! with them: value iteration keeps the largest `q`, policy evaluation the policy's own.

use super::session::{Outcome, Session};
use crate::settings::PlanMethod;

/// One outcome of one action.
#[derive(Debug, Clone, PartialEq)]
pub struct TermLine {
    /// The probability, as printed (`0.333`, `1`).
    pub probability: String,
    /// Where it lands.
    pub lands: String,
    /// The reward, as printed.
    pub reward: String,
    /// `V(s')` as printed, or `None` when the outcome ends the episode (its value does not
    /// count).
    pub next_value: Option<String>,
    /// `p x (r + gamma x V(s'))`, or `p x r` when it ends the episode.
    pub contribution: f64,
}

impl TermLine {
    /// The term's arithmetic with the discount `gamma`: `0.333 x (0 + 0.95 x 0.1234)`, or
    /// `0.333 x 1` when the outcome ends the episode.
    pub fn arithmetic(&self, gamma: f64) -> String {
        match &self.next_value {
            Some(v) => format!("{} x ({} + {gamma} x {v})", self.probability, self.reward),
            None => format!("{} x {}", self.probability, self.reward),
        }
    }

    /// Where the outcome lands: `row 1, column 2`, or `row 4, column 4, the end` when it ends
    /// the episode.
    pub fn destination(&self) -> String {
        match self.next_value {
            Some(_) => self.lands.clone(),
            None => format!("{}, the end", self.lands),
        }
    }
}

/// One action's backup.
#[derive(Debug, Clone, PartialEq)]
pub struct ActionLines {
    /// The action's name.
    pub action: String,
    /// Its outcomes in table order.
    pub terms: Vec<TermLine>,
    /// `q(s, a)`, the sum the planner uses.
    pub q: f64,
    /// Whether it has the largest `q` (the lowest action on ties).
    pub best: bool,
    /// Whether it is the policy's action (policy iteration only).
    pub followed: bool,
}

/// The backup of one state.
#[derive(Debug, Clone, PartialEq)]
pub struct BackupView {
    /// Which state, and its value now.
    pub heading: String,
    /// Every action's backup.
    pub actions: Vec<ActionLines>,
    /// What the next step does with it.
    pub result: String,
}

/// A probability with at most three decimals and no trailing zeros: `0.333`, `0.5`, `1`.
pub fn probability_text(p: f64) -> String {
    let text = format!("{p:.3}");
    text.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A value with four decimals.
pub fn value_text(v: f64) -> String {
    format!("{v:.4}")
}

/// The backup of `state` from the session's current values; `None` for a state that does not
/// exist or a planner the core refused.
pub fn backup_view(session: &Session, state: usize) -> Option<BackupView> {
    let cell = session.explain(state)?;
    let problem = session.problem();
    let policy = session.policy();
    let followed = match session.method() {
        PlanMethod::Policy => policy.as_ref().and_then(|p| p.get(state).copied()),
        PlanMethod::Value => None,
    };
    let best = cell.best();
    let actions: Vec<ActionLines> = cell
        .actions
        .iter()
        .map(|a| ActionLines {
            action: problem.action_name(a.action),
            terms: a
                .terms
                .iter()
                .map(|t| TermLine {
                    probability: probability_text(t.probability),
                    lands: problem.state_name(t.next_state),
                    reward: format!("{}", t.reward),
                    next_value: (!t.terminated).then(|| value_text(t.next_value)),
                    contribution: t.contribution,
                })
                .collect(),
            q: a.q,
            best: best.is_some_and(|(b, _)| b == a.action),
            followed: followed == Some(a.action),
        })
        .collect();
    let name = problem.state_name(state);
    let now = session.values().get(state).copied().unwrap_or(0.0);
    let heading = format!("V({name}) = {} now", value_text(now));
    let (best_action, best_q) = best.unwrap_or((0, 0.0));
    let best_name = problem.action_name(best_action);
    let result = if *session.outcome() != Outcome::Running {
        format!(
            "Planning has ended; one more backup would give {} ({best_name}).",
            value_text(best_q)
        )
    } else {
        match (session.method(), followed) {
            (PlanMethod::Policy, Some(a)) if session.improves_next() => {
                let own = actions.get(a).map_or(0.0, |l| l.q);
                format!(
                    "This policy's values have settled, so the next step improves it: here the largest q is {} ({best_name}); the policy's {} has {}.",
                    value_text(best_q),
                    problem.action_name(a),
                    value_text(own)
                )
            }
            (PlanMethod::Policy, Some(a)) => format!(
                "Evaluation backs up the policy's action only: the next sweep sets V({name}) to q({name}, {}) = {}.",
                problem.action_name(a),
                value_text(actions.get(a).map_or(0.0, |l| l.q))
            ),
            _ => format!(
                "The next sweep sets V({name}) to the largest q: {} ({best_name}).",
                value_text(best_q)
            ),
        }
    };
    Some(BackupView {
        heading,
        actions,
        result,
    })
}

#[cfg(test)]
mod tests {
    use icepole::env::frozen_lake::Map;

    use super::*;
    use crate::planning::problem::Problem;

    #[test]
    fn probabilities_print_short() {
        assert_eq!(probability_text(0.333_333_333_333_333_37), "0.333");
        assert_eq!(probability_text(1.0), "1");
        assert_eq!(probability_text(0.95), "0.95");
        assert_eq!(probability_text(0.5), "0.5");
    }

    /// What the backup says the next sweep gives is what the next sweep gives.
    #[test]
    fn the_backup_predicts_the_next_sweep() {
        let problem = Problem::Lake {
            map: Map::four_by_four(),
            slippery: true,
        };
        let mut s = Session::new(problem, PlanMethod::Value, 0.95);
        for _ in 0..5 {
            s.step();
        }
        let state = 14; // next to the goal
        let b = backup_view(&s, state).unwrap();
        assert_eq!(b.actions.len(), 4);
        assert_eq!(b.actions[1].terms.len(), 3, "slippery: three outcomes");
        let best = b.actions.iter().find(|a| a.best).unwrap();
        for a in &b.actions {
            let sum: f64 = a.terms.iter().map(|t| t.contribution).sum();
            assert!((sum - a.q).abs() < 1e-15);
        }
        assert!(
            b.result
                .starts_with("The next sweep sets V(row 4, column 3) to the largest q: ")
        );
        s.step();
        assert_eq!(s.values()[state], best.q);
        // Into the goal, the outcome ends the episode: its value does not count.
        let right = &b.actions[2].terms;
        assert!(right.iter().any(|t| t.next_value.is_none()));
        assert_eq!(right[1].arithmetic(0.95), "0.333 x 1");
        assert_eq!(right[1].destination(), "row 4, column 4, the end");
        // Slippery Right from row 4, column 3: down (the wall, so it stays), right, up.
        let v = right[0].next_value.clone().unwrap();
        assert_eq!(
            right[0].arithmetic(0.95),
            format!("0.333 x (0 + 0.95 x {v})")
        );
        assert_eq!(right[0].destination(), "row 4, column 3");
    }

    #[test]
    fn policy_iteration_names_the_action_it_follows() {
        let mut s = Session::new(Problem::ThreeState, PlanMethod::Policy, 0.9);
        s.step();
        let b = backup_view(&s, 1).unwrap();
        assert_eq!(b.actions.iter().filter(|a| a.followed).count(), 1);
        assert!(b.actions[0].followed, "the first policy is a0 everywhere");
        assert!(b.result.starts_with("Evaluation backs up the policy's action only: the next sweep sets V(s1) to q(s1, a0) = "), "{}", b.result);
        while !s.improves_next() {
            s.step();
        }
        let b = backup_view(&s, 2).unwrap();
        assert!(
            b.result.starts_with("This policy's values have settled"),
            "{}",
            b.result
        );
    }
}
