//! What a CliffWalking canvas shows: one agent's greedy paths over all its seeds, each
//! distinct path drawn as strongly as the share of seeds that walk it.

use super::tally::PathGroup;

/// One path on the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct PathStroke {
    /// The states, from the start.
    pub states: Vec<usize>,
    /// The share of seeds that walk it, in `(0, 1]`.
    pub share: f64,
    /// Whether it reaches the goal (a loop ends where it would come round again).
    pub reaches_goal: bool,
}

/// What one agent's grid shows.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CliffPicture {
    /// The distinct greedy paths, the most common first.
    pub strokes: Vec<PathStroke>,
}

impl CliffPicture {
    /// The picture of `groups` out of `seeds` runs.
    pub fn of(groups: &[PathGroup], seeds: usize) -> CliffPicture {
        let strokes = groups
            .iter()
            .map(|g| PathStroke {
                states: g.walk.states.clone(),
                share: g.count as f64 / seeds.max(1) as f64,
                reaches_goal: g.walk.reaches_goal,
            })
            .collect();
        CliffPicture { strokes }
    }
}
