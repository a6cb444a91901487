//! Random valid maps by Gymnasium's rule (`generate_random_map`), draw for draw.

use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;
use core::fmt;

use rand_core::Rng;

use super::{Map, Tile};
use crate::rng::random_f64;

/// How many boards [`Map::random`] tries before giving up. Gymnasium tries forever; with
/// sensible `p` a valid board comes within a handful of tries.
pub const MAX_RANDOM_MAP_ATTEMPTS: usize = 100_000;

/// Why no random map was made.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum RandomMapError {
    /// The side is below 2, where start and goal would share a cell.
    TooSmall(usize),
    /// `p` is not a number in `(0, 1]` (Gymnasium caps larger values at 1, so do we).
    BadProbability(f64),
    /// No board with a path from start to goal came up in [`MAX_RANDOM_MAP_ATTEMPTS`] tries.
    NoValidMap {
        /// The side.
        size: usize,
        /// The chance that a tile is frozen.
        p: f64,
    },
}

impl fmt::Display for RandomMapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TooSmall(size) => {
                write!(f, "a random map needs a side of at least 2, not {size}")
            }
            Self::BadProbability(p) => {
                write!(f, "the frozen-tile probability must be in (0, 1], not {p}")
            }
            Self::NoValidMap { size, p } => write!(
                f,
                "no {size}x{size} map with p = {p} had a path to the goal in {MAX_RANDOM_MAP_ATTEMPTS} tries"
            ),
        }
    }
}

impl core::error::Error for RandomMapError {}

impl Map {
    /// A random `size x size` map with a path from start to goal, drawn exactly as
    /// Gymnasium's `generate_random_map(size, p, seed)` when `rng` is
    /// `Pcg64::seed_from_u64(seed)`.
    ///
    /// Each try fills the board row by row, one [`random_f64`] per cell: frozen if
    /// `u < p / (p + (1 - p))` (NumPy's `choice(["F", "H"], p=[p, 1 - p])`, which normalises
    /// the cumulative sum), else a hole; then S goes top left and G bottom right. A board is
    /// kept if the goal can be reached without crossing a hole.
    ///
    /// ```
    /// use icepole::env::frozen_lake::Map;
    /// use icepole::rng::Pcg64;
    /// use rand_core::SeedableRng;
    ///
    /// let mut rng = Pcg64::seed_from_u64(0);
    /// // gymnasium.envs.toy_text.frozen_lake.generate_random_map(4, 0.8, seed=0)
    /// let map = Map::random(4, 0.8, &mut rng).unwrap();
    /// assert_eq!(map.to_string(), "SFFF,HHFF,FHHF,HFFG");
    /// ```
    pub fn random<R: Rng + ?Sized>(
        size: usize,
        p: f64,
        rng: &mut R,
    ) -> Result<Self, RandomMapError> {
        if size < 2 {
            return Err(RandomMapError::TooSmall(size));
        }
        if p.is_nan() || p <= 0.0 {
            return Err(RandomMapError::BadProbability(p));
        }
        let p = p.min(1.0);
        let frozen_below = p / (p + (1.0 - p));
        let mut board = vec![Tile::Frozen; size * size];
        for _ in 0..MAX_RANDOM_MAP_ATTEMPTS {
            for tile in board.iter_mut() {
                *tile = if random_f64(rng) < frozen_below {
                    Tile::Frozen
                } else {
                    Tile::Hole
                };
            }
            board[0] = Tile::Start;
            board[size * size - 1] = Tile::Goal;
            if goal_reachable(&board, size) {
                let rows: Vec<String> = board
                    .chunks(size)
                    .map(|row| row.iter().map(|t| t.letter()).collect())
                    .collect();
                // A board with S, G and a path between them is a valid map.
                return Map::from_rows(&rows).map_err(|_| RandomMapError::NoValidMap { size, p });
            }
        }
        Err(RandomMapError::NoValidMap { size, p })
    }
}

/// Gymnasium's `is_valid`: a depth-first search from the top-left cell that never enters a
/// hole and succeeds on seeing a goal.
fn goal_reachable(board: &[Tile], size: usize) -> bool {
    let mut frontier = vec![(0usize, 0usize)];
    let mut discovered = vec![false; board.len()];
    while let Some((row, col)) = frontier.pop() {
        if core::mem::replace(&mut discovered[row * size + col], true) {
            continue;
        }
        let neighbours = [
            (row + 1 < size).then(|| (row + 1, col)),
            (col + 1 < size).then(|| (row, col + 1)),
            row.checked_sub(1).map(|r| (r, col)),
            col.checked_sub(1).map(|c| (row, c)),
        ];
        for (r, c) in neighbours.into_iter().flatten() {
            match board[r * size + c] {
                Tile::Goal => return true,
                Tile::Hole => {}
                _ => frontier.push((r, c)),
            }
        }
    }
    false
}
