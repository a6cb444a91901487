//! A Q-learning run the page drives in slices: the core's [`QLearning`] on FrozenLake with
//! Gymnasium's time limit, its seeded RNG, and value iteration's optimum for the same lake
//! and discount as the yardstick. Pure logic; the component decides how much to run per frame.

use icepole::agents::{QLearning, QLearningConfig};
use icepole::env::frozen_lake::{FrozenLake, Map};
use icepole::env::time_limit::TimeLimit;
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use super::optimum;
use crate::settings::Settings;

/// The learner's run.
pub type Run = QLearning<TimeLimit<FrozenLake>>;

/// One training run and the numbers around it.
#[derive(Debug, Clone)]
pub struct Training {
    /// The core's run.
    pub run: Run,
    rng: Pcg64,
    /// The map's text (comma-separated rows), for files and keys.
    pub map_text: String,
    /// Value iteration's optimal expected discounted return from the start (no time limit),
    /// when it is known or quick to find ([`optimum::at_once`]); `None` when it does not
    /// apply (gamma 0) or takes longer (the lesson then searches for it in slices).
    pub optimum: Option<f64>,
}

/// The lesson's Q-learning settings with the learner's alpha, gamma and episodes.
pub fn config(settings: &Settings) -> QLearningConfig {
    QLearningConfig {
        alpha: settings.alpha,
        gamma: settings.gamma,
        episodes: settings.episodes as usize,
        ..QLearningConfig::lesson()
    }
}

impl Training {
    /// A fresh run on `map`, with `seed` and the settings' hyperparameters.
    pub fn new(map: Map, slippery: bool, seed: u64, settings: &Settings) -> Result<Self, String> {
        let map_text = map.to_string();
        let env = FrozenLake::new(map, slippery);
        let optimum = optimum::at_once(&env, settings.gamma).and_then(|o| o.value());
        let run =
            QLearning::new(env.with_time_limit(), config(settings)).map_err(|e| e.to_string())?;
        Ok(Training {
            run,
            rng: Pcg64::seed_from_u64(seed),
            map_text,
            optimum,
        })
    }

    /// Takes up to `steps` environment steps; returns how many were taken.
    pub fn advance(&mut self, steps: usize) -> usize {
        self.run.advance(steps, &mut self.rng)
    }

    /// Runs in chunks of `chunk` steps while `keep_going()` says so; returns the steps taken.
    /// The caller's closure checks the clock, so one frame never overruns its budget.
    pub fn advance_while(&mut self, chunk: usize, mut keep_going: impl FnMut() -> bool) -> usize {
        let mut total = 0;
        while !self.run.is_finished() && keep_going() {
            total += self.advance(chunk);
        }
        total
    }

    /// Finished episodes over all episodes, in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        self.run.episode() as f64 / self.run.config().episodes.max(1) as f64
    }

    /// Whether every episode has run.
    pub fn is_finished(&self) -> bool {
        self.run.is_finished()
    }
}

/// The returns of a whole run, computed at once (for the several-seed comparisons).
pub fn returns_of(map: &Map, slippery: bool, seed: u64, settings: &Settings) -> Vec<f64> {
    match Training::new(map.clone(), slippery, seed, settings) {
        Ok(mut t) => {
            t.advance_while(4096, || true);
            t.run.returns().to_vec()
        }
        Err(_) => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use icepole::agents::bucket_goal_counts;

    #[test]
    fn a_seed_gives_the_same_run_and_slices_do_not_change_it() {
        let s = Settings {
            episodes: 300,
            ..Settings::default()
        };
        let whole = returns_of(&Map::four_by_four(), true, 5, &s);
        let mut sliced = Training::new(Map::four_by_four(), true, 5, &s).unwrap();
        while !sliced.is_finished() {
            sliced.advance(7);
        }
        assert_eq!(whole.len(), 300);
        assert_eq!(sliced.run.returns(), &whole[..]);
        assert_eq!(sliced.progress(), 1.0);
    }

    #[test]
    fn the_deterministic_lake_is_learnt_and_the_optimum_is_its_discounted_path() {
        let s = Settings::default();
        let t = Training::new(Map::four_by_four(), false, 0, &s).unwrap();
        // Six moves to the goal: the reward 1 arrives at t = 5, worth 0.95^5.
        assert!((t.optimum.unwrap() - 0.95f64.powi(5)).abs() < 1e-9);
        let counts = bucket_goal_counts(&returns_of(&Map::four_by_four(), false, 0, &s), 10);
        assert!(counts[9] > 190, "{counts:?}");
    }

    #[test]
    fn bad_hyperparameters_get_the_cores_message() {
        let s = Settings {
            alpha: 0.0,
            ..Settings::default()
        };
        assert!(Training::new(Map::four_by_four(), true, 0, &s).is_err());
    }
}
