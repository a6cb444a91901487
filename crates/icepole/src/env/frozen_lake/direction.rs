//! FrozenLake's four actions.

use core::fmt;

/// A move on the FrozenLake grid. The discriminants are Gymnasium's action numbers.
///
/// ```
/// use icepole::env::frozen_lake::Direction;
///
/// assert_eq!(Direction::try_from(2), Ok(Direction::Right));
/// assert!(Direction::try_from(4).is_err());
/// assert_eq!(Direction::Up as usize, 3);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Direction {
    /// Action 0: one column left.
    Left = 0,
    /// Action 1: one row down.
    Down = 1,
    /// Action 2: one column right.
    Right = 2,
    /// Action 3: one row up.
    Up = 3,
}

impl Direction {
    /// All four, in action-number order.
    pub const ALL: [Direction; 4] = [Self::Left, Self::Down, Self::Right, Self::Up];

    /// The name Gymnasium's render prints: `Left`, `Down`, `Right` or `Up`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Left => "Left",
            Self::Down => "Down",
            Self::Right => "Right",
            Self::Up => "Up",
        }
    }

    /// The action number, `0..4`.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The direction a quarter turn clockwise seen from above, `(a + 1) mod 4`.
    pub fn clockwise(self) -> Self {
        Self::ALL[(self.index() + 1) % 4]
    }

    /// The direction a quarter turn anticlockwise, `(a - 1) mod 4`.
    pub fn anticlockwise(self) -> Self {
        Self::ALL[(self.index() + 3) % 4]
    }

    /// The cell reached from `(row, col)` on a `rows x cols` grid; moves off the grid stay put.
    pub fn apply(self, row: usize, col: usize, rows: usize, cols: usize) -> (usize, usize) {
        match self {
            Self::Left => (row, col.saturating_sub(1)),
            Self::Down => ((row + 1).min(rows - 1), col),
            Self::Right => (row, (col + 1).min(cols - 1)),
            Self::Up => (row.saturating_sub(1), col),
        }
    }
}

impl fmt::Display for Direction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error for an action number that is not 0, 1, 2 or 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct InvalidDirection(pub usize);

impl fmt::Display for InvalidDirection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "FrozenLake action {} does not exist (0 Left, 1 Down, 2 Right, 3 Up)",
            self.0
        )
    }
}

impl core::error::Error for InvalidDirection {}

impl TryFrom<usize> for Direction {
    type Error = InvalidDirection;

    fn try_from(value: usize) -> Result<Self, Self::Error> {
        Self::ALL.get(value).copied().ok_or(InvalidDirection(value))
    }
}
