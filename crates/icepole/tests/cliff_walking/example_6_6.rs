//! Sutton and Barto's Example 6.6 (*Reinforcement Learning: An Introduction*, 2nd ed., 2018,
//! Figure 6.4 and, for Expected SARSA, Figure 6.6): on firm CliffWalking with epsilon-greedy
//! 0.1, alpha 0.5, gamma 1 and 500 episodes, the sum of rewards per episode settles near -25
//! for SARSA and near -50 for Q-learning, whose greedy path runs along the cliff's edge while
//! its exploration keeps falling off; Expected SARSA does better than both.
//!
//! Measured here over seeds 0..100 (the mean over episodes 400..500 of each run, then over
//! runs; standard deviation between runs in brackets): Q-learning -50.3 (7.5), SARSA -26.6
//! (6.4), Expected SARSA -20.9 (2.3). The book's values are read off a figure, so each mean
//! must be within four standard errors of the book's value plus 2 for the reading
//! ([`BOOK_READING`]); Expected SARSA must beat SARSA by more than four standard errors of the
//! difference, and SARSA must beat Q-learning likewise. The test shows the verdict failing on
//! wrong rules too: a SARSA or an Expected SARSA whose target is Q-learning's settles where
//! Q-learning does, some 20 units outside SARSA's band and below SARSA.

use icepole::agents::{QLearning, QLearningConfig, TdAlgorithm};
use icepole::env::cliff_walking::{CliffWalking, Walk, walk};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

const RUNS: u64 = 100;
/// How far the book's "near -25" and "near -50" may be from the curve it draws.
const BOOK_READING: f64 = 2.0;

/// One run of Example 6.6: every episode's sum of rewards, and the greedy policy's firm walk.
fn run(algorithm: TdAlgorithm, seed: u64) -> (Vec<f64>, Walk) {
    let config = QLearningConfig::cliff_walking(algorithm);
    let mut run = QLearning::new(CliffWalking::new(false), config).unwrap();
    run.run(&mut Pcg64::seed_from_u64(seed));
    let path = walk(&run.q_table().greedy_policy()).unwrap();
    (run.reward_sums().to_vec(), path)
}

/// Over the runs: the mean of each run's last-100-episode mean, and its standard error.
fn settled(algorithm: TdAlgorithm) -> (f64, f64, Vec<Walk>) {
    let (lasts, walks): (Vec<f64>, Vec<Walk>) = (0..RUNS)
        .map(|seed| {
            let (sums, path) = run(algorithm, seed);
            (sums[400..].iter().sum::<f64>() / 100.0, path)
        })
        .unzip();
    let n = RUNS as f64;
    let mean = lasts.iter().sum::<f64>() / n;
    let variance = lasts.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt(), walks)
}

/// The cells beside the cliff, row 2 between columns 1 and 10.
fn on_the_edge(state: usize) -> bool {
    (25..=34).contains(&state)
}

/// A rule's settled mean over the runs and its standard error.
#[derive(Clone, Copy)]
struct Settled {
    mean: f64,
    se: f64,
}

/// The book's verdict on three rules' settled means: each where the book puts it, in its
/// order (Expected SARSA above SARSA above Q-learning); the first claim that fails, if any.
fn books_verdict(q: Settled, sarsa: Settled, expected: Settled) -> Result<(), String> {
    let apart =
        |a: Settled, b: Settled| a.mean - b.mean > 4.0 * (a.se.powi(2) + b.se.powi(2)).sqrt();
    let near = |s: Settled, book: f64| (s.mean - book).abs() <= 4.0 * s.se + BOOK_READING;
    let all = format!(
        "Q-learning {:.2} (SE {:.2}), SARSA {:.2} (SE {:.2}), Expected SARSA {:.2} (SE {:.2})",
        q.mean, q.se, sarsa.mean, sarsa.se, expected.mean, expected.se
    );
    let claims = [
        (near(q, -50.0), "Q-learning settles near -50"),
        (near(sarsa, -25.0), "SARSA settles near -25"),
        (apart(expected, sarsa), "Expected SARSA beats SARSA"),
        (apart(sarsa, q), "SARSA beats Q-learning"),
    ];
    match claims.iter().find(|(holds, _)| !holds) {
        Some((_, claim)) => Err(format!("not so: {claim}; {all}")),
        None => Ok(()),
    }
}

#[test]
fn the_rules_settle_where_the_book_says_and_walk_its_paths() {
    let (q_mean, q_se, q_walks) = settled(TdAlgorithm::QLearning);
    let (sarsa_mean, sarsa_se, sarsa_walks) = settled(TdAlgorithm::Sarsa);
    let (expected_mean, expected_se, _) = settled(TdAlgorithm::ExpectedSarsa);
    let q = Settled {
        mean: q_mean,
        se: q_se,
    };
    let sarsa = Settled {
        mean: sarsa_mean,
        se: sarsa_se,
    };
    let expected = Settled {
        mean: expected_mean,
        se: expected_se,
    };
    books_verdict(q, sarsa, expected).unwrap();

    // The verdict can fail, and does on a wrong rule. SARSA or Expected SARSA with its target
    // replaced by Q-learning's (the greedy value instead of the next action's, or instead of
    // the epsilon-greedy mean) is Q-learning: its figures stand in for the wrong rule's.
    let wrong_sarsa = books_verdict(q, q, expected).unwrap_err();
    assert!(
        wrong_sarsa.contains("SARSA settles near -25"),
        "{wrong_sarsa}"
    );
    let wrong_expected = books_verdict(q, sarsa, q).unwrap_err();
    assert!(
        wrong_expected.contains("Expected SARSA beats SARSA"),
        "{wrong_expected}"
    );
    // And the rules swapped, Q-learning's figures for SARSA's and back.
    assert!(books_verdict(sarsa, q, expected).is_err());

    // Q-learning learns the optimal path, along the edge: 13 moves, return -13.
    let optimal = q_walks
        .iter()
        .filter(|w| w.episode_return() == Some(-13.0) && w.steps() == 13)
        .count();
    assert!(
        optimal >= 95,
        "{optimal} of {RUNS} Q-learning paths are optimal"
    );
    let edge_walks = q_walks
        .iter()
        .filter(|w| w.states.iter().filter(|&&s| on_the_edge(s)).count() == 10);
    assert_eq!(edge_walks.count(), optimal);
    // SARSA learns a safer one: the paths that reach the goal climb to the top row, and touch
    // at most two of the ten edge cells (coming down at the end). Its greedy policy does not
    // always reach the goal: with alpha 0.5 its table keeps moving.
    let reaching: Vec<&Walk> = sarsa_walks.iter().filter(|w| w.reaches_goal).collect();
    assert!(
        reaching.len() >= 80,
        "{} SARSA paths reach the goal",
        reaching.len()
    );
    // Measured: all of them climb to the top row, and 75 of 86 never touch the edge.
    for path in reaching {
        let edge_cells = path.states.iter().filter(|&&s| on_the_edge(s)).count();
        let top_row = path.states.iter().any(|&s| s < 12);
        assert!(top_row && edge_cells <= 2, "{:?}", path.states);
    }
}
