//! The lesson's "try this": before training, the learner guesses which way each agent's
//! greedy path will go; once every run is over, the run's own paths answer. Nothing here is
//! written in advance: the answer is whatever the runs' greedy policies walk.

use icepole::agents::TdAlgorithm;

use super::path_kind::PathKind;
use super::tally::Tally;

/// The learner's guesses, one per agent in [`TdAlgorithm::ALL`]'s order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Prompt {
    guesses: [Option<PathKind>; 3],
    locked: bool,
}

/// How a guess fared.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The way most runs went.
    Right,
    /// Some runs went that way, but more went another.
    Partly,
    /// No run went that way.
    Wrong,
    /// No guess was made.
    NoGuess,
}

/// One agent's answer, from the finished runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Answer {
    /// The agent.
    pub algorithm: TdAlgorithm,
    /// The learner's guess.
    pub guess: Option<PathKind>,
    /// The way most of its runs' greedy paths go (the first in [`PathKind::ALL`] on ties).
    pub most: PathKind,
    /// How many runs went that way.
    pub count: usize,
    /// How many runs went the guessed way.
    pub guessed_count: usize,
    /// Runs in all.
    pub seeds: usize,
    /// How the guess fared.
    pub verdict: Verdict,
}

impl Answer {
    /// The answer in a sentence.
    pub fn sentence(&self) -> String {
        let (name, n) = (self.algorithm.name(), self.seeds);
        let found = format!(
            "{name}: the greedy path goes {} in {} of {n} runs.",
            self.most.describe(),
            self.count
        );
        let verdict = match (self.verdict, self.guess) {
            (Verdict::Right, _) => " You guessed that: right.".to_string(),
            (Verdict::Partly, Some(g)) => format!(
                " You guessed {}: {} of {n} runs went that way.",
                g.describe(),
                self.guessed_count
            ),
            (Verdict::Wrong, Some(g)) => {
                format!(" You guessed {}: no run went that way.", g.describe())
            }
            _ => " You did not guess for this agent.".to_string(),
        };
        found + &verdict
    }
}

impl Prompt {
    /// Records a guess for the agent at `index`; refused (false) once training has started.
    pub fn guess(&mut self, index: usize, kind: PathKind) -> bool {
        match self.guesses.get_mut(index) {
            Some(slot) if !self.locked => {
                *slot = Some(kind);
                true
            }
            _ => false,
        }
    }

    /// The guess for the agent at `index`.
    pub fn guess_for(&self, index: usize) -> Option<PathKind> {
        self.guesses.get(index).copied().flatten()
    }

    /// Freezes the guesses (training has started).
    pub fn lock(&mut self) {
        self.locked = true;
    }

    /// Lets the learner guess again (a new race), keeping the guesses made.
    pub fn unlock(&mut self) {
        self.locked = false;
    }

    /// Whether the guesses are frozen.
    pub fn is_locked(&self) -> bool {
        self.locked
    }

    /// Each agent's answer, once every run is over; `None` before.
    pub fn answers(&self, tally: &Tally) -> Option<Vec<Answer>> {
        if !tally.is_finished() {
            return None;
        }
        let answers = TdAlgorithm::ALL
            .into_iter()
            .zip(self.guesses)
            .map(|(algorithm, guess)| {
                let counts = tally.kind_counts(algorithm);
                let mut best = 0;
                for (i, &c) in counts.iter().enumerate() {
                    if c > counts[best] {
                        best = i;
                    }
                }
                let guessed_count = guess
                    .and_then(|g| PathKind::ALL.iter().position(|&k| k == g))
                    .map_or(0, |i| counts[i]);
                let most = PathKind::ALL[best];
                let verdict = match guess {
                    None => Verdict::NoGuess,
                    Some(g) if g == most => Verdict::Right,
                    Some(_) if guessed_count > 0 => Verdict::Partly,
                    Some(_) => Verdict::Wrong,
                };
                Answer {
                    algorithm,
                    guess,
                    most,
                    count: counts[best],
                    guessed_count,
                    seeds: tally.seeds(),
                    verdict,
                }
            })
            .collect();
        Some(answers)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cliff_walking::race::Race;
    use crate::cliff_walking::race_config::RaceConfig;
    use crate::settings::{Lesson, Settings};

    #[test]
    fn guesses_freeze_at_training_and_the_runs_answer() {
        let mut p = Prompt::default();
        assert!(p.guess(0, PathKind::Top));
        assert!(p.guess(1, PathKind::Top));
        assert!(!p.guess(5, PathKind::Top));
        p.lock();
        assert!(!p.guess(0, PathKind::Edge), "locked while training");
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        let mut race = Race::new(RaceConfig::from_settings(&Settings {
            seeds: 4,
            seed: 0,
            ..s
        }));
        assert_eq!(p.answers(race.tally()), None, "nothing before the end");
        race.work(|| true);
        let answers = p.answers(race.tally()).unwrap();
        let t = race.tally();
        for a in &answers {
            // The answer is the runs' own: the most common kind of their greedy paths.
            let counts = t.kind_counts(a.algorithm);
            assert_eq!(a.count, *counts.iter().max().unwrap());
            assert_eq!(a.seeds, 4);
        }
        assert_eq!(
            answers[0].most,
            PathKind::Edge,
            "Q-learning keeps to the edge"
        );
        assert_eq!(answers[0].verdict, Verdict::Wrong);
        assert!(
            answers[0].sentence().ends_with(
                "You guessed along the top row, far from the cliff: no run went that way."
            ),
            "{}",
            answers[0].sentence()
        );
        assert_eq!(answers[2].verdict, Verdict::NoGuess);
        p.unlock();
        assert!(p.guess(2, PathKind::Middle));
        assert_eq!(p.guess_for(0), Some(PathKind::Top), "guesses are kept");
    }
}
