//! The Planning lesson's prediction: on the slippery 4 x 4 lake, how many improvements does
//! policy iteration make? Both planners, run to their end on the lesson's opening settings,
//! answer, and the reveal sets the improvements beside the sweeps each planner needed.

use icepole::env::frozen_lake::Map;

use super::problem::Problem;
use super::session::{Outcome as PlanOutcome, Session};
use crate::prediction::{Outcome, Question};
use crate::settings::PlanMethod;

/// The discount the question asks about: the lesson's opening one.
pub const QUESTION_GAMMA: f64 = 0.95;

/// The answers' bounds in improvements: fewer than 10, 10 to 99, 100 or more.
const BOUNDS: [usize; 2] = [10, 100];

/// The lake the question is about: the 4 x 4 map, slippery, as the lesson opens.
pub fn problem() -> Problem {
    Problem::Lake {
        map: Map::four_by_four(),
        slippery: true,
    }
}

/// The question.
pub fn question() -> Question {
    Question {
        id: "plan-improvements",
        text: format!(
            "On the slippery 4 x 4 lake with gamma {QUESTION_GAMMA}, policy iteration starts \
             from Left everywhere. How many improvements does it make before one of them \
             changes nothing (the last one included)?"
        ),
        choices: vec![
            format!("Fewer than {}", BOUNDS[0]),
            format!("{} to {}", BOUNDS[0], BOUNDS[1] - 1),
            format!("{} or more", BOUNDS[1]),
        ],
        run_label: "Run both planners to the end".into(),
    }
}

/// A session of `method` on the question's lake, run to its end.
fn finished(method: PlanMethod) -> Session {
    let mut s = Session::new(problem(), method, QUESTION_GAMMA);
    // Plain steps rather than `run` with a closure of its own: one copy less in the bundle.
    while s.step() {}
    s
}

/// The answer: policy iteration's improvements, beside value iteration's sweeps.
pub fn outcome() -> Result<Outcome, String> {
    let policy = finished(PlanMethod::Policy);
    let value = finished(PlanMethod::Value);
    // Both end on this lake; anything else would be a fault worth saying, not an answer.
    if *policy.outcome() != PlanOutcome::Stable || *value.outcome() != PlanOutcome::Converged {
        return Err("a planner did not reach its end on the 4 x 4 lake".into());
    }
    let improvements = policy.improvements().len();
    let changes = policy
        .improvements()
        .iter()
        .filter(|i| !i.changed.is_empty())
        .count();
    let answer = BOUNDS.iter().filter(|&&b| improvements >= b).count();
    Ok(Outcome {
        answer,
        because: format!(
            "Policy iteration made {improvements} improvements: {changes} changed the policy, \
             and improvement {improvements} changed nothing. Few improvements, but each waits \
             for an evaluation run down to the threshold: {} evaluation sweeps in all, {} than \
             the {} sweeps value iteration needs on the same lake (whose greedy policy last \
             changed at sweep {}).",
            policy.sweeps(),
            if policy.sweeps() > value.sweeps() {
                "more"
            } else {
                "no more"
            },
            value.sweeps(),
            value.greedy_changed_at().unwrap_or(0)
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_handful_of_improvements_against_hundreds_of_sweeps() {
        let o = outcome().unwrap();
        let policy = finished(PlanMethod::Policy);
        let n = policy.improvements().len();
        assert_eq!(o.answer, usize::from(n >= 10) + usize::from(n >= 100));
        assert_eq!(question().choices[o.answer], "Fewer than 10");
        assert!(
            o.because.starts_with(&format!(
                "Policy iteration made {n} improvements: {} changed",
                n - 1
            )),
            "{}",
            o.because
        );
        let value = finished(PlanMethod::Value);
        assert!(value.sweeps() >= 100, "value iteration counts hundreds");
        assert!(
            o.because.contains(&format!(
                "{} evaluation sweeps in all, more than the {} sweeps value iteration needs on the same lake (whose greedy policy last changed at sweep {})",
                policy.sweeps(),
                value.sweeps(),
                value.greedy_changed_at().unwrap()
            )),
            "{}",
            o.because
        );
    }
}
