//! The CartPole lesson's prediction: how long does pushing at random keep the pole up? A
//! hundred episodes of the page's random agent (its seed, its draws) answer.

use super::sim::CartPoleSim;
use crate::prediction::{Outcome, Question};

/// Episodes the answer averages over.
pub const EPISODES: usize = 100;

/// The answers' bounds in steps: under 15, 15 to 29, 30 to 59, 60 or more.
const BOUNDS: [u32; 3] = [15, 30, 60];

/// The question.
pub fn question(seed: u64) -> Question {
    Question {
        id: "cart-random",
        text: format!(
            "A random agent pushes left or right with even odds, 50 times a second (seed {seed}). \
             Averaged over {EPISODES} episodes, how many steps does the pole stay up?"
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

/// The answer, from a fresh random agent with `seed` (the one Run 100 episodes starts with).
pub fn outcome(seed: u64) -> Outcome {
    let mut sim = CartPoleSim::new(seed);
    sim.run_random_episodes(EPISODES);
    let lengths = sim.lengths();
    let mean = lengths.iter().map(|&n| f64::from(n)).sum::<f64>() / lengths.len().max(1) as f64;
    let (shortest, longest) = (
        lengths.iter().min().copied().unwrap_or(0),
        lengths.iter().max().copied().unwrap_or(0),
    );
    let answer = BOUNDS.iter().filter(|&&b| mean >= f64::from(b)).count();
    Outcome {
        answer,
        because: format!(
            "{EPISODES} episodes lasted {mean:.1} steps on average, from {shortest} to {longest}: \
             {:.2} s of balance on average, against the 195 steps (3.9 s) a solved run must \
             average.",
            mean * 0.02
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_answer_is_the_mean_of_the_random_agents_episodes() {
        let o = outcome(0);
        let mut sim = CartPoleSim::new(0);
        sim.run_random_episodes(EPISODES);
        let mean = sim.lengths().iter().sum::<u32>() as f64 / EPISODES as f64;
        assert!(
            o.because
                .starts_with(&format!("100 episodes lasted {mean:.1} steps"))
        );
        // A random agent lasts about 22 steps (Gymnasium's CartPole, many seeds).
        assert!((15.0..30.0).contains(&mean), "{mean}");
        assert_eq!(o.answer, 1);
    }
}
