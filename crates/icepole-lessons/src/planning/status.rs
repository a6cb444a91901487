//! The planning lesson's sentences: how the planning stands after the last step (ready,
//! sweeping, improved, converged, stable, out of budget, refused by the core), and where the
//! policy stopped changing.

use icepole::agents::planning::WORK_BUDGET;

use super::backup::value_text;
use super::problem::Problem;
use super::session::{Outcome, Session};
use crate::counted::counted;
use crate::settings::PlanMethod;

/// `0.0123` from a thousandth up, `1.2e-5` below, `0` for zero.
pub(crate) fn change_text(delta: f64) -> String {
    if delta == 0.0 {
        "0".into()
    } else if delta >= 1e-3 {
        format!("{delta:.4}")
    } else {
        format!("{delta:.1e}")
    }
}

fn start_name(problem: &Problem) -> &'static str {
    match problem {
        Problem::Lake { .. } => "the start",
        Problem::ThreeState => "s0",
    }
}

pub(super) fn status(s: &Session, v_start: f64) -> String {
    let problem = s.problem();
    let start = format!("V({}) = {}", start_name(problem), value_text(v_start));
    let sweeps = s.sweeps();
    let last_delta = s.deltas().last().map_or(0.0, |p| p.delta);
    match s.outcome() {
        Outcome::Refused(why) if sweeps == 0 => {
            format!("The core refuses to plan here: {why}.")
        }
        Outcome::Refused(why) => format!(
            "Policy iteration stops after {sweeps} sweeps, keeping the policy it had: the improved policy's sum of rewards would have no end ({why})."
        ),
        Outcome::Converged => format!(
            "Converged after {sweeps} sweeps: no value changed by {} or more. {start}.",
            change_text(s.tolerance())
        ),
        Outcome::Stable => format!(
            "Stable after {sweeps} sweeps and {} improvements: the last improvement changed nothing, so this policy is optimal. {start}.",
            s.improvements().len()
        ),
        Outcome::OutOfBudget => format!(
            "Out of budget after {sweeps} sweeps (the page stops at {WORK_BUDGET} backups): the last sweep still changed a value by {}, so these values are an estimate, not converged. {start}.",
            change_text(last_delta)
        ),
        Outcome::Running if sweeps == 0 && s.improvements().is_empty() => match s.method() {
            PlanMethod::Value => format!(
                "Ready: value iteration on {}, with gamma {}. V is 0 everywhere; each Step makes one sweep.",
                problem.describe(),
                s.gamma()
            ),
            PlanMethod::Policy => format!(
                "Ready: policy iteration on {}, with gamma {}, starting from the policy {} everywhere. Each Step makes one evaluation sweep, or one improvement once the values have settled.",
                problem.describe(),
                s.gamma(),
                problem.action_name(0)
            ),
        },
        Outcome::Running => {
            let just_improved = s
                .improvements()
                .last()
                .filter(|i| i.after_sweep == sweeps && s.method() == PlanMethod::Policy);
            match just_improved {
                Some(i) => format!(
                    "Improvement {} changed the action in {} (outlined); the next steps evaluate the new policy. {start}.",
                    i.number,
                    counted(i.changed.len() as u64, "state"),
                ),
                None if s.method() == PlanMethod::Policy => format!(
                    "Evaluating policy {}: sweep {sweeps}, largest change {}. {start}.",
                    s.improvements().len() + 1,
                    change_text(last_delta)
                ),
                None => format!(
                    "Sweep {sweeps}: the largest change was {}. {start}.",
                    change_text(last_delta)
                ),
            }
        }
    }
}

pub(super) fn callout(s: &Session) -> Option<String> {
    match s.method() {
        PlanMethod::Value => {
            let at = s.greedy_changed_at()?;
            Some(if *s.outcome() == Outcome::Converged {
                format!(
                    "The greedy policy last changed at sweep {at}; the values went on moving for {} more sweeps without changing it.",
                    s.sweeps() - at
                )
            } else {
                format!("The greedy policy last changed at sweep {at}.")
            })
        }
        PlanMethod::Policy => {
            if *s.outcome() != Outcome::Stable {
                return None;
            }
            let last = s.improvements().last()?;
            Some(match s.last_change() {
                Some(c) => format!(
                    "The policy stopped changing at improvement {} (after sweep {}): the {} evaluation sweeps after it only confirmed its values, and improvement {} changed nothing.",
                    c.number,
                    c.after_sweep,
                    last.after_sweep - c.after_sweep,
                    last.number
                ),
                None => "The first improvement changed nothing: the starting policy was already optimal.".into(),
            })
        }
    }
}
