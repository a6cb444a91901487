//! The DQN lesson's prediction: of `n` seeds of the lesson's recipe, how many solve CartPole?
//! One run shows one draw of the randomness (the network's first weights, the exploration,
//! the replay's batches, the episodes' starts), so a learner who has watched one seed solve,
//! or not, tends to expect the same of every seed. The page's own seeds answer, as each lands
//! ([`SeedRuns`]), set beside the improved recipe on the same seeds.

use super::params::Recipe;
use super::seeds::SeedRuns;
use crate::counted::counted;
use crate::prediction::{Outcome, Question};

/// The answers, as fractions of the seeds that solve. No boundary falls on a half, where the
/// lesson's own PyTorch runs land (5 of 10), and a third and two thirds belong to the middle
/// answer, as its words say. The last answer is what one solved run leads a learner to expect.
const SHARES: [&str; 4] = [
    "Fewer than a third",
    "From a third to two thirds",
    "More than two thirds, but not all",
    "All of them",
];

/// The question, for `seeds` seeds of each recipe from `first_seed` on, each trained for up to
/// `episodes` episodes and solved at a mean survival of `solve_mean` over `window` episodes.
pub fn question(
    first_seed: u64,
    seeds: u64,
    episodes: usize,
    solve_mean: f64,
    window: usize,
) -> Question {
    Question {
        id: "dqn-seeds",
        text: format!(
            "The same network and the lesson's recipe, trained on {} (from seed \
             {first_seed} on) for up to {episodes} episodes each. How many of the seeds solve \
             CartPole, a mean survival of {solve_mean} steps over {window} episodes in a row?",
            counted(seeds, "seed")
        ),
        choices: SHARES.iter().map(|c| c.to_string()).collect(),
        run_label: format!("Run it: train {} of each recipe", counted(seeds, "seed")),
    }
}

/// The answer's index for `solved` of `total` seeds.
fn share(solved: usize, total: usize) -> usize {
    // In whole numbers, so that a third of 3 or 6 seeds is exact.
    match 3 * solved {
        _ if solved >= total => 3,
        thrice if thrice > 2 * total => 2,
        thrice if thrice >= total => 1,
        _ => 0,
    }
}

/// The answer, once every seed of both recipes is over (`None` before).
pub fn outcome(runs: &SeedRuns) -> Option<Outcome> {
    if !runs.is_finished() {
        return None;
    }
    let lesson = runs.tally(Recipe::Lesson);
    let improved = runs.tally(Recipe::Improved);
    let spread = |t: &super::seeds::Tally| match (t.solved_after.first(), t.solved_after.last()) {
        (Some(first), Some(last)) if first != last => {
            format!(", the soonest after {first} trials and the latest after {last}")
        }
        (Some(only), _) => format!(", after {only} trials"),
        _ => String::new(),
    };
    let failed = if lesson.failed + improved.failed > 0 {
        format!(
            " {} seed runs stopped by an error count as not solved.",
            lesson.failed + improved.failed
        )
    } else {
        String::new()
    };
    Some(Outcome {
        answer: share(lesson.solved_after.len(), lesson.total),
        because: format!(
            "The lesson's recipe solved {} of {}{}; on the same seeds the improved recipe \
             solved {} of {}{}. Each seed is one draw of the network's first weights, the \
             exploration and the replay's batches, so one run tells little about a recipe: \
             compare recipes over many seeds.{failed}",
            lesson.solved_after.len(),
            counted(lesson.total as u64, "seed"),
            spread(&lesson),
            improved.solved_after.len(),
            improved.total,
            spread(&improved),
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dqn::params::Overrides;
    use crate::dqn::report::{SeedEnd, SeedReport};

    /// Every run of `runs` ended: the lesson's seeds solved where `lesson_solved` says so
    /// (after 100 + 10 x seed trials), the improved recipe's all after 50 + seed.
    fn ended(first: u64, lesson_solved: &[bool]) -> SeedRuns {
        let n = lesson_solved.len() as u64;
        let mut runs = SeedRuns::new(first, n, &Overrides::default()).unwrap();
        let handed: Vec<usize> =
            core::iter::from_fn(|| runs.next_request().map(|(i, _)| i)).collect();
        for i in handed {
            let (recipe, seed) = (runs.runs()[i].recipe, runs.runs()[i].seed);
            let k = (seed - first) as usize;
            let end = match recipe {
                Recipe::Lesson if !lesson_solved[k] => SeedEnd::Unsolved {
                    episodes: 1000,
                    env_steps: 5,
                },
                Recipe::Lesson => SeedEnd::Solved {
                    after: 100 + 10 * k,
                    episodes: 200,
                    env_steps: 5,
                },
                Recipe::Improved => SeedEnd::Solved {
                    after: 50 + k,
                    episodes: 150,
                    env_steps: 5,
                },
            };
            let report = SeedReport {
                seed,
                first_episode: 0,
                lengths: vec![20],
                end: Some(end),
            };
            runs.apply(i, report).unwrap();
        }
        runs
    }

    #[test]
    fn the_answer_waits_for_every_seed() {
        let mut runs = SeedRuns::new(0, 2, &Overrides::default()).unwrap();
        assert!(outcome(&runs).is_none());
        let _ = runs.next_request();
        assert!(outcome(&runs).is_none());
    }

    #[test]
    fn the_answer_is_the_share_the_lessons_tally_falls_in() {
        // 5 of 10, as in the lesson's own PyTorch runs: the middle answer, well inside it.
        let half = [
            true, false, true, false, true, false, true, false, true, false,
        ];
        let o = outcome(&ended(3, &half)).unwrap();
        assert_eq!(o.answer, 1);
        assert!(
            o.because.starts_with(
                "The lesson's recipe solved 5 of 10 seeds, the soonest after 100 trials and \
                 the latest after 180; on the same seeds the improved recipe solved 10 of 10, \
                 the soonest after 50 trials and the latest after 59."
            ),
            "{}",
            o.because
        );
        // A third and two thirds are the middle answer's; all of them is the last.
        let answer = |solved: &[bool]| outcome(&ended(0, solved)).unwrap().answer;
        assert_eq!(answer(&[false; 4]), 0);
        assert_eq!(answer(&[true, false, false, false]), 0, "a quarter");
        assert_eq!(answer(&[true, false, false]), 1, "a third");
        assert_eq!(answer(&[true, true, false]), 1, "two thirds");
        assert_eq!(answer(&[true, true, true, false]), 2, "three quarters");
        assert_eq!(answer(&[true]), 3);
        assert_eq!(answer(&[true; 4]), 3);
        let one = outcome(&ended(0, &[false, true])).unwrap();
        assert!(
            one.because.contains("1 of 2 seeds, after 110 trials"),
            "{}",
            one.because
        );
    }

    #[test]
    fn the_question_states_the_runs_settings() {
        let q = question(3, 10, 1000, 195.0, 100);
        assert!(
            q.text
                .contains("10 seeds (from seed 3 on) for up to 1000 episodes")
        );
        assert!(q.text.contains("195 steps over 100 episodes"));
        assert_eq!(q.choices.len(), 4);
        assert_eq!(q.run_label, "Run it: train 10 seeds of each recipe");
    }
}
