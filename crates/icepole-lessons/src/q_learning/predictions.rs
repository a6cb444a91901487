//! The Q-learning lesson's predictions, on the lesson's own two runs (its 4 x 4 lake, 2000
//! episodes, alpha 0.1, gamma 0.95, the page's seed): how soon firm ice is mastered, and how
//! often slippery ice is crossed at the end. Each run is computed whole when asked (about
//! 40,000 steps), and its goal counts are the lesson's `Rewards: [...]` line.

use icepole::agents::{RewardsLine, bucket_goal_counts};
use icepole::env::frozen_lake::Map;

use super::training::returns_of;
use crate::prediction::{Outcome, Question};
use crate::settings::Settings;
use crate::settings::lesson_defaults::FROZEN_LAKE;

/// The lesson's run on `slippery` ice applied to the page's settings `s` (its seed, speed and
/// the rest kept): the 4 x 4 lake and the lesson's alpha, gamma and episodes, for the preset
/// buttons that walk the lesson's order, firm ice first.
pub fn lesson_run(s: &Settings, slippery: bool) -> Settings {
    Settings {
        map: crate::settings::MapChoice::FourByFour,
        alpha: FROZEN_LAKE.alpha,
        gamma: FROZEN_LAKE.gamma,
        episodes: FROZEN_LAKE.episodes,
        slippery,
        ..s.clone()
    }
}

/// The lesson's run's goal counts per tenth.
fn lesson_counts(slippery: bool, seed: u64) -> Vec<usize> {
    let s = FROZEN_LAKE.settings(slippery, seed);
    bucket_goal_counts(&returns_of(&Map::four_by_four(), slippery, seed, &s), 10)
}

/// Episodes per tenth of the lesson's run.
const TENTH: usize = FROZEN_LAKE.episodes as usize / 10;

/// Goals in a tenth that count as mastered: 95 in 100.
const MASTERED: usize = TENTH * 95 / 100;

/// On firm ice: in which tenth does the goal count first pass 95 in 100?
pub fn firm_question(seed: u64) -> Question {
    Question {
        id: "lake-firm",
        text: format!(
            "The lesson's first run, on firm ice (seed {seed}): the agent trains for {} episodes. \
             In which tenth of them does it first reach the goal more than {MASTERED} times out of \
             {TENTH}?",
            FROZEN_LAKE.episodes
        ),
        choices: vec![
            "The 1st or 2nd".to_string(),
            "The 3rd or 4th".to_string(),
            "The 5th to 7th".to_string(),
            "The 8th to 10th".to_string(),
            "Never".to_string(),
        ],
        run_label: "Run it: firm ice".to_string(),
    }
}

/// The firm-ice run's answer.
pub fn firm_outcome(seed: u64) -> Outcome {
    let counts = lesson_counts(false, seed);
    let first = counts.iter().position(|&c| c > MASTERED);
    let answer = match first {
        Some(0 | 1) => 0,
        Some(2 | 3) => 1,
        Some(4..=6) => 2,
        Some(_) => 3,
        None => 4,
    };
    let when = match first {
        Some(k) => format!(
            "the count first passed {MASTERED} in tenth {} (episodes {} to {})",
            k + 1,
            k * TENTH + 1,
            (k + 1) * TENTH
        ),
        None => format!("no tenth passed {MASTERED}"),
    };
    Outcome {
        answer,
        because: format!(
            "{}: {when}. Without slips, one path of six moves is all there is to learn, and the \
             shrinking noise soon stops pushing the agent off it.",
            RewardsLine(&counts)
        ),
    }
}

/// On slippery ice: how many of the last tenth's episodes reach the goal?
pub fn slippery_question(seed: u64) -> Question {
    Question {
        id: "lake-slippery",
        text: format!(
            "The same training on slippery ice (seed {seed}). Of the last {TENTH} episodes, how \
             many reach the goal?"
        ),
        choices: vec![
            format!("Fewer than {}", TENTH / 4),
            format!("{} to {}", TENTH / 4, TENTH / 2 - 1),
            format!("{} to {}", TENTH / 2, TENTH * 3 / 4 - 1),
            format!("{} or more", TENTH * 3 / 4),
        ],
        run_label: "Run it: slippery ice".to_string(),
    }
}

/// The slippery run's answer.
pub fn slippery_outcome(seed: u64) -> Outcome {
    let counts = lesson_counts(true, seed);
    let last = counts.last().copied().unwrap_or(0);
    let answer = (last * 4 / TENTH).min(3);
    Outcome {
        answer,
        because: format!(
            "{}: {last} goals in the last {TENTH} episodes. Even the best policy crosses this lake \
             only about three times in four within the 100-step limit (74.0%, about {} of {TENTH}), \
             and learning it from moves that go astray two times in three takes far more episodes \
             than firm ice did.",
            RewardsLine(&counts),
            TENTH * 74 / 100
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_answers_come_from_the_runs_goal_counts() {
        for seed in [0, 1, 2] {
            let counts = lesson_counts(false, seed);
            let o = firm_outcome(seed);
            assert!(o.because.starts_with(&RewardsLine(&counts).to_string()));
            let first = counts.iter().position(|&c| c > MASTERED);
            assert_eq!(o.answer == 4, first.is_none(), "{counts:?}");
            let counts = lesson_counts(true, seed);
            let o = slippery_outcome(seed);
            let last = counts[9];
            let choice = &slippery_question(seed).choices[o.answer];
            assert!(
                o.because.contains(&format!("{last} goals")),
                "{}",
                o.because
            );
            match o.answer {
                0 => assert!(last < 50, "{choice}"),
                1 => assert!((50..100).contains(&last), "{choice}"),
                2 => assert!((100..150).contains(&last), "{choice}"),
                _ => assert!(last >= 150, "{choice}"),
            }
        }
    }

    #[test]
    fn the_presets_set_the_lessons_run_and_keep_the_rest() {
        let page = Settings {
            alpha: 0.5,
            episodes: 50,
            speed: 200,
            seed: 9,
            map: crate::settings::MapChoice::EightByEight,
            ..Settings::default()
        };
        let firm = lesson_run(&page, false);
        assert_eq!(
            (firm.alpha, firm.episodes, firm.slippery),
            (0.1, 2000, false)
        );
        assert_eq!((firm.seed, firm.speed), (9, 200));
        assert_eq!(firm.map, crate::settings::MapChoice::FourByFour);
        assert!(lesson_run(&page, true).slippery);
    }

    #[test]
    fn seed_0_slippery_is_the_lessons_reference_run() {
        // Gymnasium's run of the lesson's code with seed 0 and NumPy's Generator noise, the
        // page's default (the core's golden file `frozenlake_qlearning_generator.json`).
        assert_eq!(
            lesson_counts(true, 0),
            [3, 2, 4, 13, 11, 61, 82, 84, 61, 82]
        );
        assert_eq!(slippery_outcome(0).answer, 1);
    }
}
