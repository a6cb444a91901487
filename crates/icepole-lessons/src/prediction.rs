//! "Predict, then run": a question with a few answers that the learner picks from before a
//! run, and the run's own numbers to settle it. Nothing here knows the answers: each lesson
//! computes its [`Outcome`] with the core, and [`Outcome::verdict`] compares it with the guess.

/// A question and the answers on offer.
#[derive(Debug, Clone, PartialEq)]
pub struct Question {
    /// A name for the page's ids: `mdp-gamma`, `lake-firm`.
    pub id: &'static str,
    /// The question.
    pub text: String,
    /// The answers, one of which the run will pick.
    pub choices: Vec<String>,
    /// What the run button says.
    pub run_label: String,
}

/// What the run found.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The choice that came true.
    pub answer: usize,
    /// The numbers behind it, in a sentence.
    pub because: String,
}

impl Outcome {
    /// The reveal for `guess` (an index into `question.choices`, or none).
    pub fn verdict(&self, question: &Question, guess: Option<usize>) -> String {
        let answer = question
            .choices
            .get(self.answer)
            .map_or("?", String::as_str);
        let opening = match guess {
            Some(g) if g == self.answer => {
                format!("You predicted \u{201c}{answer}\u{201d}: right.")
            }
            Some(g) => format!(
                "You predicted \u{201c}{}\u{201d}; the run says \u{201c}{answer}\u{201d}.",
                question.choices.get(g).map_or("?", String::as_str)
            ),
            None => format!("The run says \u{201c}{answer}\u{201d}."),
        };
        format!("{opening} {}", self.because)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn question() -> Question {
        Question {
            id: "q",
            text: "Which?".into(),
            choices: vec!["left".into(), "right".into()],
            run_label: "Run".into(),
        }
    }

    #[test]
    fn the_verdict_names_the_guess_and_the_answer() {
        let o = Outcome {
            answer: 1,
            because: "Q(right) = 2 > Q(left) = 1.".into(),
        };
        let q = question();
        assert_eq!(
            o.verdict(&q, Some(1)),
            "You predicted \u{201c}right\u{201d}: right. Q(right) = 2 > Q(left) = 1."
        );
        assert!(o.verdict(&q, Some(0)).starts_with(
            "You predicted \u{201c}left\u{201d}; the run says \u{201c}right\u{201d}."
        ));
        assert!(o.verdict(&q, None).starts_with("The run says"));
    }
}
