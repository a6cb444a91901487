//! The largest inputs icepole accepts, stated once for the core, the command line and the web
//! page alike (`docs/limits.md` says where each is enforced).
//!
//! Every limit is far above what the lesson uses and low enough that the work it allows stays
//! in seconds and the memory in megabytes. Past a limit the error says the limit:
//!
//! ```
//! use icepole::limits::{EPISODES, RUNS, run_seeds};
//!
//! assert_eq!(EPISODES.parse("2000"), Ok(2000));
//! let error = EPISODES.parse("18446744073709551616").unwrap_err();
//! assert_eq!(
//!     error.to_string(),
//!     "the number of episodes may be at most 100000, not 18446744073709551616"
//! );
//! assert_eq!(RUNS.check(0).unwrap_err().to_string(), "the number of runs must be at least 1, not 0");
//! assert_eq!(run_seeds(7, 3), Ok(7..=9));
//! assert!(run_seeds(u64::MAX, 3).is_err());
//! ```

use alloc::string::{String, ToString};
use core::fmt;
use core::ops::RangeInclusive;

/// The most rows of a FrozenLake map. A lake is drawn as a grid on a canvas some 640 pixels
/// wide, so 64 cells a side leaves 10 pixels a cell, about the smallest a learner can still
/// see an agent in; Gymnasium's own maps are 4 and 8 a side.
pub const MAX_MAP_ROWS: usize = 64;

/// The most columns of a FrozenLake map (see [`MAX_MAP_ROWS`]).
pub const MAX_MAP_COLS: usize = 64;

/// The most cells (states) of a FrozenLake map, 4096: a Q-table of 128 KiB, and a value
/// iteration sweep of about 50,000 outcomes on slippery ice.
pub const MAX_MAP_CELLS: usize = MAX_MAP_ROWS * MAX_MAP_COLS;

/// The longest text of a map a form field or a link should take, 4159 characters: the
/// largest map's letters and the commas between its rows. Longer text cannot be a map the
/// parser accepts.
pub const MAX_MAP_TEXT_LEN: usize = MAX_MAP_CELLS + (MAX_MAP_ROWS - 1);

/// The largest file a learner may import (a Q-table or a network's weights), 1 MiB: twice the
/// Q-table file of the largest map (about 0.5 MB), and over 30 times the lesson's network.
pub const MAX_IMPORT_BYTES: usize = 1 << 20;

/// Training episodes of Q-learning, and episodes of the random agent: the lesson runs 2000.
pub const EPISODES: Limit = Limit {
    name: "the number of episodes",
    min: 1,
    max: 100_000,
};

/// Episodes of one DQN run: the lesson runs at most 1000, each up to 200 steps with a network
/// update, so 10,000 episodes are minutes of CPU.
pub const DQN_EPISODES: Limit = Limit {
    name: "the number of DQN episodes",
    min: 1,
    max: 10_000,
};

/// Independent runs of one command (seeds `seed`, `seed + 1`, ...): enough for statistics
/// over many seeds.
pub const RUNS: Limit = Limit {
    name: "the number of runs",
    min: 1,
    max: 1000,
};

/// Seeds of each DQN recipe the web page trains side by side (seeds `seed`, `seed + 1`, ...):
/// the lesson compares ten; fifty of each are some 80 s of CPU for the improved recipe, a few
/// minutes on a two-core machine.
pub const PAGE_SEEDS: Limit = Limit {
    name: "the number of seeds per recipe",
    min: 1,
    max: 50,
};

/// Web workers the page trains in at once: one per core the browser reports, up to eight. Each
/// holds its own copy of the training code and one run (a DQN's replay memory is about 4 MB).
pub const TRAINING_WORKERS: Limit = Limit {
    name: "the number of training workers",
    min: 1,
    max: 8,
};

/// The horizon of finite-horizon value iteration, in steps: Gymnasium's time limits are 100
/// and 200, and one sweep of the largest map is about 50,000 backups.
pub const HORIZON: Limit = Limit {
    name: "the horizon (steps)",
    min: 1,
    max: 10_000,
};

/// An episode's time limit in steps: Gymnasium registers 100, 200 and 500.
pub const EPISODE_STEPS: Limit = Limit {
    name: "the time limit (steps)",
    min: 1,
    max: 100_000,
};

/// Actions given by hand in one go (the command line's `cartpole trace --actions`): as many as
/// the longest time limit allows.
pub const ACTIONS: Limit = Limit {
    name: "the number of actions",
    min: 1,
    max: EPISODE_STEPS.max,
};

/// DQN's replay memory in transitions: the lesson keeps 100,000; a million is 48 MB.
pub const REPLAY_CAPACITY: Limit = Limit {
    name: "the replay memory size",
    min: 1,
    max: 1_000_000,
};

/// Transitions per DQN update: the lesson samples 64.
pub const BATCH_SIZE: Limit = Limit {
    name: "the batch size",
    min: 1,
    max: 1024,
};

/// Units of one hidden layer of the DQN network: the lesson's are 24 and 48.
pub const HIDDEN_UNITS: Limit = Limit {
    name: "the units of a hidden layer",
    min: 1,
    max: 128,
};

/// Hidden layers of the DQN network: the lesson has 2. With [`HIDDEN_UNITS`] the largest
/// network has about 33,500 weights, whose JSON still fits in [`MAX_IMPORT_BYTES`].
pub const HIDDEN_LAYERS: Limit = Limit {
    name: "the number of hidden layers",
    min: 0,
    max: 3,
};

/// The size of a file to import, in bytes ([`MAX_IMPORT_BYTES`]).
pub const IMPORT_BYTES: Limit = Limit {
    name: "the file size (bytes)",
    min: 0,
    max: MAX_IMPORT_BYTES as u64,
};

// What the documentation above promises, checked when the crate compiles.
const _: () = assert!(MAX_MAP_TEXT_LEN == 4159, "64 x 64 letters and 63 commas");
const _: () = assert!(MAX_MAP_CELLS * 4 * 8 == 128 * 1024, "a Q-table of 128 KiB");

/// A bounded whole number: what it counts, as messages name it, and its smallest and largest
/// allowed values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Limit {
    /// What is counted, as a message names it: `"the number of episodes"`.
    pub name: &'static str,
    /// The smallest allowed value.
    pub min: u64,
    /// The largest allowed value.
    pub max: u64,
}

impl Limit {
    /// The allowed values.
    pub fn range(&self) -> RangeInclusive<u64> {
        self.min..=self.max
    }

    /// `value` if it is allowed, else an error that states the limit.
    pub fn check(&self, value: u64) -> Result<u64, LimitError> {
        if value < self.min {
            Err(LimitError::Below {
                limit: *self,
                value,
            })
        } else if value > self.max {
            Err(LimitError::Above {
                limit: *self,
                value: value.to_string(),
            })
        } else {
            Ok(value)
        }
    }

    /// [`check`](Self::check) for a `usize`.
    pub fn check_usize(&self, value: usize) -> Result<usize, LimitError> {
        // Every limit fits in 32 bits, so an allowed value is a `usize` on every target.
        self.check(value as u64).map(|v| v as usize)
    }

    /// Reads a whole number written in decimal digits (surrounding whitespace allowed) and
    /// checks it. A number too large for `u64` is reported as above the limit, as written.
    pub fn parse(&self, text: &str) -> Result<u64, LimitError> {
        let digits = text.trim();
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(LimitError::NotWhole {
                limit: *self,
                text: text.into(),
            });
        }
        match digits.parse::<u64>() {
            Ok(value) => self.check(value),
            // All digits, so the only way to fail is overflow.
            Err(_) => Err(LimitError::Above {
                limit: *self,
                value: digits.trim_start_matches('0').into(),
            }),
        }
    }

    /// [`parse`](Self::parse) for a `usize`.
    pub fn parse_usize(&self, text: &str) -> Result<usize, LimitError> {
        self.parse(text).map(|v| v as usize)
    }
}

/// The seeds of `runs` runs from `first` (run k uses `first + k`), or an error if `runs` is
/// outside [`RUNS`] or the last seed would pass `u64::MAX`.
pub fn run_seeds(first: u64, runs: u64) -> Result<RangeInclusive<u64>, LimitError> {
    let runs = RUNS.check(runs)?;
    match first.checked_add(runs - 1) {
        Some(last) => Ok(first..=last),
        None => Err(LimitError::SeedOverflow { first, runs }),
    }
}

/// A value past its limit.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum LimitError {
    /// Below the smallest allowed value.
    Below {
        /// The limit.
        limit: Limit,
        /// The value given.
        value: u64,
    },
    /// Above the largest allowed value.
    Above {
        /// The limit.
        limit: Limit,
        /// The value given, in decimal (it may be too large for any integer type).
        value: String,
    },
    /// Not a whole number written in digits.
    NotWhole {
        /// The limit.
        limit: Limit,
        /// The text given.
        text: String,
    },
    /// Runs whose seeds would pass `u64::MAX`.
    SeedOverflow {
        /// The first seed.
        first: u64,
        /// The number of runs.
        runs: u64,
    },
}

impl fmt::Display for LimitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Below { limit, value } => {
                write!(
                    f,
                    "{} must be at least {}, not {value}",
                    limit.name, limit.min
                )
            }
            Self::Above { limit, value } => {
                write!(
                    f,
                    "{} may be at most {}, not {value}",
                    limit.name, limit.max
                )
            }
            Self::NotWhole { limit, text } => write!(
                f,
                "{} must be a whole number from {} to {}, not {text:?}",
                limit.name, limit.min, limit.max
            ),
            Self::SeedOverflow { first, runs } => write!(
                f,
                "{runs} runs from seed {first} need seeds past {}: with {runs} runs the first seed may be at most {}",
                u64::MAX,
                u64::MAX - (runs - 1)
            ),
        }
    }
}

impl core::error::Error for LimitError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_at_the_limits_pass_and_beyond_them_say_the_limit() {
        assert_eq!(EPISODES.check(1), Ok(1));
        assert_eq!(EPISODES.check(100_000), Ok(100_000));
        assert_eq!(
            EPISODES.check(100_001).unwrap_err().to_string(),
            "the number of episodes may be at most 100000, not 100001"
        );
        assert_eq!(
            HORIZON.check(0).unwrap_err().to_string(),
            "the horizon (steps) must be at least 1, not 0"
        );
        assert_eq!(HIDDEN_LAYERS.check(0), Ok(0));
        assert_eq!(
            IMPORT_BYTES.check_usize(MAX_IMPORT_BYTES),
            Ok(MAX_IMPORT_BYTES)
        );
        assert!(IMPORT_BYTES.check_usize(MAX_IMPORT_BYTES + 1).is_err());
    }

    #[test]
    fn parsing_takes_digits_only_and_reports_huge_numbers_as_written() {
        assert_eq!(RUNS.parse(" 12 "), Ok(12));
        assert_eq!(RUNS.parse("0012"), Ok(12));
        for bad in ["", " ", "-1", "+3", "1e3", "1.0", "x", "１"] {
            let error = RUNS.parse(bad).unwrap_err();
            assert!(matches!(error, LimitError::NotWhole { .. }), "{bad:?}");
            assert!(error.to_string().contains("from 1 to 1000"), "{error}");
        }
        let huge = "000123456789012345678901234567890";
        assert_eq!(
            RUNS.parse(huge).unwrap_err().to_string(),
            "the number of runs may be at most 1000, not 123456789012345678901234567890"
        );
        assert_eq!(
            RUNS.parse("18446744073709551615").unwrap_err().to_string(),
            "the number of runs may be at most 1000, not 18446744073709551615"
        );
    }

    #[test]
    fn seeds_of_runs_stop_at_the_last_u64() {
        assert_eq!(run_seeds(u64::MAX, 1), Ok(u64::MAX..=u64::MAX));
        assert_eq!(run_seeds(u64::MAX - 2, 3), Ok(u64::MAX - 2..=u64::MAX));
        let error = run_seeds(u64::MAX, 3).unwrap_err();
        assert_eq!(
            error,
            LimitError::SeedOverflow {
                first: u64::MAX,
                runs: 3
            }
        );
        assert!(
            error
                .to_string()
                .ends_with("the first seed may be at most 18446744073709551613"),
            "{error}"
        );
        assert!(matches!(run_seeds(0, 0), Err(LimitError::Below { .. })));
        assert!(matches!(run_seeds(0, 1001), Err(LimitError::Above { .. })));
    }
}
