//! The MDP lesson's prediction: with a small discount, is s2's gamble (a1: risk the -1 for a
//! chance at s1, which pays +5) still worth it? Value iteration on the lesson's MDP answers.

use icepole::agents::discounted;
use icepole::mdp::Mdp;

use crate::prediction::{Outcome, Question};

/// The discount the question asks about: low enough that the answer differs from the
/// page's default (the policy changes between 0.2 and 0.3).
pub const QUESTION_GAMMA: f64 = 0.2;

/// The question.
pub fn question() -> Question {
    Question {
        id: "mdp-gamma",
        text: format!(
            "With gamma = {QUESTION_GAMMA}, a reward one step later counts {QUESTION_GAMMA} of its \
             size, two steps later {:.2}. In s2, does the best policy still take a1, risking the -1 \
             for a chance to reach s1 and its +5?",
            QUESTION_GAMMA * QUESTION_GAMMA
        ),
        choices: vec![
            "Yes: a1, the gamble".to_string(),
            "No: a0, the safe move".to_string(),
        ],
        run_label: format!("Run value iteration with gamma = {QUESTION_GAMMA}"),
    }
}

/// Value iteration's answer, with s2's two action values.
pub fn outcome() -> Result<Outcome, String> {
    let mdp = Mdp::lesson();
    let solution = discounted(&mdp, QUESTION_GAMMA).map_err(|e| e.to_string())?;
    let q = |a: usize| -> f64 {
        mdp.outcomes(2, a)
            .iter()
            .map(|t| t.probability * (t.reward + QUESTION_GAMMA * solution.values[t.next_state]))
            .sum()
    };
    let (safe, gamble) = (q(0), q(1));
    let policy = solution.policy.get(2).copied().unwrap_or(0);
    Ok(Outcome {
        answer: if policy == 1 { 0 } else { 1 },
        because: format!(
            "In s2, Q(s2, a0) = {safe:.3} and Q(s2, a1) = {gamble:.3}, so the policy takes a{policy}. \
             The +5 comes one step later at the earliest, and only 0.3 x 0.7 of the time: worth less \
             to an agent this impatient than the 0.3 x -1 it risks now. Raise gamma to 0.3 and the \
             gamble pays again."
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_impatient_agent_plays_safe_in_s2() {
        let o = outcome().unwrap();
        assert_eq!(question().choices[o.answer], "No: a0, the safe move");
        assert!(o.because.contains("Q(s2, a1) = -0.086"), "{}", o.because);
        // At the lesson's gamma the gamble is taken: the question's answer is not a constant.
        let patient = discounted(&Mdp::lesson(), 0.95).unwrap();
        assert_eq!(patient.policy[2], 1);
        let threshold = discounted(&Mdp::lesson(), 0.3).unwrap();
        assert_eq!(threshold.policy[2], 1, "above about 0.3 it pays again");
    }
}
