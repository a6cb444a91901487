//! What the planning lesson shows: the status line and where the policy stopped changing
//! (their sentences are [`super::status`]'s), the value grid (or the values for the MDP's
//! diagram), the chart's points, and the selected state's backup.

use super::backup::{BackupView, backup_view, value_text};
use super::picture::{MAX_COLS_WITH_NUMBERS, ValuePicture, value_range};
use super::problem::Problem;
use super::session::{Outcome, Session};
use super::status::{callout, change_text, status};
use crate::settings::PlanMethod;

/// The chart's floor: a change of 0 is drawn here, as `log10` has no value for it.
pub const LOG_FLOOR: f64 = -16.0;

/// What the chart of the largest change per sweep draws.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DeltaChart {
    /// `(sweep, log10 of its largest change)`, floored at [`LOG_FLOOR`].
    pub points: Vec<(f64, f64)>,
    /// Policy iteration's improvements: `(after which sweep, whether it changed nothing)`.
    pub improvements: Vec<(f64, bool)>,
    /// `log10` of the convergence threshold.
    pub tolerance: f64,
}

/// Everything the lesson shows.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanningView {
    /// The status line.
    pub status: String,
    /// Where the policy stopped changing, once known.
    pub callout: Option<String>,
    /// The lake's picture (`None` for the MDP).
    pub picture: Option<ValuePicture>,
    /// The MDP diagram's values and policy (no action matches `usize::MAX`, so before the
    /// first sweep the values show alone); `None` for the lake.
    pub diagram: Option<(Vec<f64>, Vec<usize>)>,
    /// The values as printed, row by row, for the text table beside small grids.
    pub value_rows: Option<Vec<Vec<String>>>,
    /// The chart's data.
    pub chart: DeltaChart,
    /// The chart's accessible name.
    pub chart_label: String,
    /// The grid's (or diagram's) accessible name.
    pub picture_label: String,
    /// The selected state's backup.
    pub backup: Option<BackupView>,
    /// Whether the planning has ended.
    pub finished: bool,
}

impl PlanningView {
    /// The view of `session` with `selected` as the state whose backup is worked out.
    pub fn of(session: &Session, selected: usize) -> PlanningView {
        let problem = session.problem();
        let values = session.values();
        let v_start = values.get(problem.start()).copied().unwrap_or(0.0);
        let policy = session.policy();
        let selected = selected.min(problem.n_states().saturating_sub(1));
        let name = problem.state_name(selected);
        let v_selected = values.get(selected).copied().unwrap_or(0.0);
        let step_words = match session.sweeps() {
            0 => "before the first sweep".to_string(),
            n => format!("after sweep {n}"),
        };
        let (picture, diagram, value_rows, picture_label) = match problem {
            Problem::Lake { map, .. } => {
                let arrows = (0..problem.n_states())
                    .map(|s| {
                        let a = policy.as_ref().and_then(|p| p.get(s).copied());
                        a.filter(|_| !problem.is_terminal(s))
                    })
                    .collect();
                let changed = match (session.method(), session.improvements().last()) {
                    (PlanMethod::Policy, Some(i)) if i.after_sweep == session.sweeps() => {
                        i.changed.clone()
                    }
                    _ => Vec::new(),
                };
                let small =
                    map.cols() <= MAX_COLS_WITH_NUMBERS && map.rows() <= 2 * MAX_COLS_WITH_NUMBERS;
                let rows = small.then(|| {
                    values
                        .chunks(map.cols().max(1))
                        .map(|row| row.iter().map(|&v| value_text(v)).collect())
                        .collect()
                });
                let label = format!(
                    "Heat map of V on {} {step_words}: the higher the value, the stronger the colour; arrows show the {}. Selected: {name}, V = {}.",
                    problem.describe(),
                    if session.method() == PlanMethod::Policy {
                        "policy being evaluated"
                    } else {
                        "greedy policy"
                    },
                    value_text(v_selected)
                );
                let picture = ValuePicture {
                    tiles: map.tiles().to_vec(),
                    cols: map.cols(),
                    range: value_range(&values),
                    values: values.clone(),
                    arrows,
                    selected: Some(selected),
                    changed,
                    numbers: small,
                };
                (Some(picture), None, rows, label)
            }
            Problem::ThreeState => {
                let shown = policy.unwrap_or_else(|| vec![usize::MAX; values.len()]);
                let label = format!(
                    "The three-state MDP with V {step_words}: {}.",
                    values
                        .iter()
                        .enumerate()
                        .map(|(s, v)| format!("V(s{s}) = {}", value_text(*v)))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
                (None, Some((values.clone(), shown)), None, label)
            }
        };
        let chart = DeltaChart {
            points: session
                .deltas()
                .iter()
                .map(|p| {
                    let log = if p.delta > 0.0 {
                        libm::log10(p.delta)
                    } else {
                        LOG_FLOOR
                    };
                    (p.sweep as f64, log.max(LOG_FLOOR))
                })
                .collect(),
            improvements: session
                .improvements()
                .iter()
                .map(|i| (i.after_sweep as f64, i.changed.is_empty()))
                .collect(),
            tolerance: libm::log10(session.tolerance()),
        };
        let chart_label = match session.deltas().last() {
            None => {
                "Chart of the largest change of any value per sweep, on a log scale: no sweep yet."
                    .into()
            }
            Some(p) => format!(
                "Chart of the largest change of any value per sweep, on a log scale: {} sweeps, the last changed a value by {}{}.",
                p.sweep,
                change_text(p.delta),
                match session.method() {
                    PlanMethod::Policy =>
                        format!("; {} improvements marked", session.improvements().len()),
                    PlanMethod::Value => String::new(),
                }
            ),
        };
        PlanningView {
            status: status(session, v_start),
            callout: callout(session),
            picture,
            diagram,
            value_rows,
            chart,
            chart_label,
            picture_label,
            backup: backup_view(session, selected),
            finished: *session.outcome() != Outcome::Running,
        }
    }
}

#[cfg(test)]
mod tests {

    use super::*;

    #[test]
    fn value_iteration_reads_from_ready_to_converged() {
        let mut s = Session::new(Problem::four_by_four(false), PlanMethod::Value, 0.95);
        let v = PlanningView::of(&s, 0);
        assert_eq!(
            v.status,
            "Ready: value iteration on the 4 x 4 lake, not slippery, with gamma 0.95. V is 0 everywhere; each Step makes one sweep."
        );
        assert!(
            v.picture
                .as_ref()
                .unwrap()
                .arrows
                .iter()
                .all(Option::is_none)
        );
        s.step();
        let v = PlanningView::of(&s, 14);
        assert_eq!(
            v.status,
            "Sweep 1: the largest change was 1.0000. V(the start) = 0.0000."
        );
        assert_eq!(v.chart.points, [(1.0, 0.0)]);
        assert_eq!(
            v.value_rows.as_ref().unwrap()[3][2],
            "1.0000",
            "the move into the goal pays 1"
        );
        s.run(|| true);
        let v = PlanningView::of(&s, 0);
        assert!(v.status.starts_with("Converged after "), "{}", v.status);
        // Six moves on firm ice: the reward arrives at t = 5.
        assert!(
            v.status
                .ends_with(&format!("V(the start) = {:.4}.", 0.95f64.powi(5))),
            "{}",
            v.status
        );
        assert!(
            v.callout
                .unwrap()
                .starts_with("The greedy policy last changed at sweep 6;")
        );
        assert!(v.finished && v.backup.unwrap().result.starts_with("Planning has ended"));
    }

    #[test]
    fn policy_iteration_calls_out_where_the_policy_stopped_changing() {
        let mut s = Session::new(Problem::four_by_four(false), PlanMethod::Policy, 0.9);
        assert!(
            PlanningView::of(&s, 0)
                .status
                .contains("starting from the policy Left everywhere")
        );
        while s.improvements().is_empty() {
            s.step();
        }
        let v = PlanningView::of(&s, 0);
        assert!(
            v.status.starts_with("Improvement 1 changed the action in "),
            "{}",
            v.status
        );
        assert!(!v.picture.unwrap().changed.is_empty());
        s.run(|| true);
        let v = PlanningView::of(&s, 0);
        let c = s.last_change().unwrap();
        assert_eq!(
            v.callout.unwrap(),
            format!(
                "The policy stopped changing at improvement {} (after sweep {}): the {} evaluation sweeps after it only confirmed its values, and improvement {} changed nothing.",
                c.number,
                c.after_sweep,
                s.sweeps() - c.after_sweep,
                c.number + 1
            )
        );
        assert_eq!(
            v.chart.improvements.last(),
            Some(&(s.sweeps() as f64, true))
        );
    }

    #[test]
    fn the_mdp_shows_its_values_on_the_diagram_and_gamma_one_is_refused() {
        let mut s = Session::new(Problem::ThreeState, PlanMethod::Value, 0.9);
        let (values, policy) = PlanningView::of(&s, 1).diagram.unwrap();
        assert_eq!((values, policy), (vec![0.0; 3], vec![usize::MAX; 3]));
        s.step();
        let v = PlanningView::of(&s, 1);
        assert!(v.picture.is_none() && v.value_rows.is_none());
        assert!(
            v.picture_label.contains("V(s1) = 3.5000"),
            "{}",
            v.picture_label
        );
        let refused = PlanningView::of(
            &Session::new(Problem::ThreeState, PlanMethod::Value, 1.0),
            0,
        );
        assert!(
            refused
                .status
                .starts_with("The core refuses to plan here: with gamma = 1"),
            "{}",
            refused.status
        );
        assert!(refused.backup.is_none());
    }
}
