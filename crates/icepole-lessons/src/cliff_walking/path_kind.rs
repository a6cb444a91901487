//! Which way a greedy path goes. From the start every path must climb out of the bottom row
//! (a step right falls off the cliff), so a path that reaches the goal is told apart by the
//! highest row it climbs to: row 2 runs along the cliff's edge, row 1 is the middle row, one
//! further away, and row 0 the top of the grid. The short and the long words share their
//! phrases, so the guesses and the counts under the grids read alike.

use icepole::env::cliff_walking::{COLS, Walk};

/// Which way a greedy path goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PathKind {
    /// Up one row and along the cliff's edge: the shortest path, 13 moves.
    Edge,
    /// One row further from the cliff (15 moves the straight way).
    Middle,
    /// Up to the top row, as far from the cliff as the grid allows (17 moves the straight way).
    Top,
    /// The path does not reach the goal: the greedy policy loops somewhere (or, on slippery
    /// ground, its sampled episode ran out of moves).
    NoGoal,
}

impl PathKind {
    /// All four, in the order the guesses list them.
    pub const ALL: [PathKind; 4] = [
        PathKind::Edge,
        PathKind::Middle,
        PathKind::Top,
        PathKind::NoGoal,
    ];

    /// Which way `walk` goes.
    pub fn of(walk: &Walk) -> PathKind {
        if !walk.reaches_goal {
            return PathKind::NoGoal;
        }
        match walk.states.iter().map(|s| s / COLS).min() {
            Some(0) => PathKind::Top,
            Some(1) => PathKind::Middle,
            _ => PathKind::Edge,
        }
    }

    /// A short id, for form values and tests.
    pub fn id(self) -> &'static str {
        match self {
            PathKind::Edge => "edge",
            PathKind::Middle => "middle",
            PathKind::Top => "top",
            PathKind::NoGoal => "no-goal",
        }
    }

    /// The kind named by `id`, if any.
    pub fn from_id(id: &str) -> Option<PathKind> {
        PathKind::ALL.into_iter().find(|k| k.id() == id)
    }

    /// The way in a few words, for counts ("19 by the top row").
    pub fn short(self) -> &'static str {
        match self {
            PathKind::Edge => "along the edge",
            PathKind::Middle => "by the middle row",
            PathKind::Top => "by the top row",
            PathKind::NoGoal => "never reaching the goal",
        }
    }

    /// The way, in words that finish "the greedy path goes ...".
    pub fn describe(self) -> &'static str {
        match self {
            PathKind::Edge => "along the cliff's edge",
            PathKind::Middle => "by the middle row, one row further from the cliff",
            PathKind::Top => "along the top row, far from the cliff",
            PathKind::NoGoal => "round in circles, never reaching the goal",
        }
    }
}

#[cfg(test)]
mod tests {
    use icepole::env::cliff_walking::walk;

    use super::*;

    /// Up to `row`, right to the last column, down to the goal.
    fn by_row(row: usize) -> Vec<usize> {
        let mut policy = vec![0; 48];
        for col in 0..11 {
            policy[row * 12 + col] = 1;
        }
        for r in row..3 {
            policy[r * 12 + 11] = 2;
        }
        policy
    }

    #[test]
    fn paths_are_told_apart_by_the_highest_row_they_reach() {
        let kinds: Vec<PathKind> = (0..3)
            .map(|row| PathKind::of(&walk(&by_row(row)).unwrap()))
            .collect();
        assert_eq!(kinds, [PathKind::Top, PathKind::Middle, PathKind::Edge]);
        assert_eq!(walk(&by_row(2)).unwrap().steps(), 13);
        let mut looping = by_row(2);
        looping[36] = 1; // off the cliff and back to the start
        assert_eq!(PathKind::of(&walk(&looping).unwrap()), PathKind::NoGoal);
        for k in PathKind::ALL {
            assert_eq!(PathKind::from_id(k.id()), Some(k));
        }
    }
}
