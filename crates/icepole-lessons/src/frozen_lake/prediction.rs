//! The FrozenLake lesson's prediction: how often does walking at random find the frisbee? The
//! page's own random agent (the lake, the ice and the seed on screen) plays the episodes.

use icepole::env::frozen_lake::Map;

use super::play::LakePlay;
use crate::prediction::{Outcome, Question};

/// Episodes the answer counts over.
pub const EPISODES: u32 = 1000;

/// The answers' bounds in goals: under 10, 10 to 49, 50 to 199, 200 or more.
const BOUNDS: [u32; 3] = [10, 50, 200];

/// The question for the lake on screen.
pub fn question(map: &Map, slippery: bool, seed: u64) -> Question {
    let ice = if slippery { "slippery" } else { "firm" };
    Question {
        id: "lake-random",
        text: format!(
            "The random agent picks each move blindly. On this {} by {} lake with {ice} ice \
             (seed {seed}), how many of {EPISODES} episodes reach the goal?",
            map.rows(),
            map.cols()
        ),
        choices: vec![
            format!("Fewer than {}", BOUNDS[0]),
            format!("{} to {}", BOUNDS[0], BOUNDS[1] - 1),
            format!("{} to {}", BOUNDS[1], BOUNDS[2] - 1),
            format!("{} or more", BOUNDS[2]),
        ],
        run_label: format!("Run it: {EPISODES} random episodes"),
    }
}

/// The answer: the random agent of a fresh session with `seed`, as Play runs it.
pub fn outcome(map: &Map, slippery: bool, seed: u64) -> Outcome {
    let mut play = LakePlay::new(map.clone(), slippery, seed);
    while play.episodes < EPISODES {
        play.step_random();
    }
    let goals = play.goals;
    let answer = BOUNDS.iter().filter(|&&b| goals >= b).count();
    let odds = if goals == 0 {
        "not once".to_string()
    } else {
        format!(
            "about one episode in {:.0}",
            f64::from(EPISODES) / f64::from(goals)
        )
    };
    Outcome {
        answer,
        because: format!(
            "The random agent reached the goal in {goals} of {EPISODES} episodes, {odds}. Most \
             walks end in a hole within a few steps; this is the baseline any learning has to \
             beat."
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_count_is_the_sessions_own() {
        let map = Map::four_by_four();
        let o = outcome(&map, true, 0);
        let mut play = LakePlay::new(map.clone(), true, 0);
        while play.episodes < EPISODES {
            play.step_random();
        }
        assert!(o.because.starts_with(&format!(
            "The random agent reached the goal in {} of 1000",
            play.goals
        )));
        // About one in seventy on the slippery 4 x 4 lake (1.4%): 10 to 49 goals.
        assert_eq!(o.answer, 1, "{}", o.because);
        assert!(
            question(&map, true, 0)
                .text
                .contains("4 by 4 lake with slippery ice")
        );
    }
}
