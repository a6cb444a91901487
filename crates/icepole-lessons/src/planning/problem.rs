//! What the planning lesson plans on: a FrozenLake map (its exact transition table, as
//! Gymnasium builds `P`) or the first lesson's three-state MDP, and how the page names their
//! states and actions.

use icepole::env::frozen_lake::{Direction, FrozenLake, Map, Tile};
use icepole::mdp::Mdp;

/// The model a planner plans on.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// A FrozenLake map, slippery or not.
    Lake {
        /// The map.
        map: Map,
        /// Whether the ice is slippery.
        slippery: bool,
    },
    /// The three-state MDP: s0, s1, s2 with actions a0, a1, starting in s0, never ending.
    ThreeState,
}

impl Problem {
    /// Gymnasium's 4 x 4 lake, slippery or not: the tests' usual problem.
    #[cfg(test)]
    pub(crate) fn four_by_four(slippery: bool) -> Problem {
        Problem::Lake {
            map: Map::four_by_four(),
            slippery,
        }
    }

    /// The transition table.
    pub fn mdp(&self) -> Mdp {
        match self {
            Problem::Lake { map, slippery } => {
                FrozenLake::new(map.clone(), *slippery).mdp().clone()
            }
            Problem::ThreeState => Mdp::lesson(),
        }
    }

    /// How many states.
    pub fn n_states(&self) -> usize {
        match self {
            Problem::Lake { map, .. } => map.len(),
            Problem::ThreeState => 3,
        }
    }

    /// Where an episode starts.
    pub fn start(&self) -> usize {
        match self {
            Problem::Lake { map, .. } => map.start_state(),
            Problem::ThreeState => 0,
        }
    }

    /// The state's name: `row 2, column 3` on the lake (from 1, as a learner counts), `s1` in
    /// the MDP.
    pub fn state_name(&self, state: usize) -> String {
        match self {
            Problem::Lake { map, .. } => {
                let cols = map.cols().max(1);
                format!("row {}, column {}", state / cols + 1, state % cols + 1)
            }
            Problem::ThreeState => format!("s{state}"),
        }
    }

    /// The action's name: FrozenLake's `Left`, `Down`, `Right`, `Up`, or the MDP's `a0`, `a1`.
    pub fn action_name(&self, action: usize) -> String {
        match self {
            Problem::Lake { .. } => Direction::try_from(action)
                .map_or_else(|_| format!("action {action}"), |d| d.name().to_string()),
            Problem::ThreeState => format!("a{action}"),
        }
    }

    /// Whether the state ends an episode (a hole or the goal); the MDP has none.
    pub fn is_terminal(&self, state: usize) -> bool {
        match self {
            Problem::Lake { map, .. } => map.tiles().get(state).is_some_and(|t| t.is_terminal()),
            Problem::ThreeState => false,
        }
    }

    /// The tiles, for the lake's picture; empty for the MDP.
    pub fn tiles(&self) -> &[Tile] {
        match self {
            Problem::Lake { map, .. } => map.tiles(),
            Problem::ThreeState => &[],
        }
    }

    /// Columns of the lake (1 for the MDP).
    pub fn cols(&self) -> usize {
        match self {
            Problem::Lake { map, .. } => map.cols(),
            Problem::ThreeState => 1,
        }
    }

    /// The policy policy iteration starts from: action 0 everywhere.
    pub fn first_policy(&self) -> Vec<usize> {
        vec![0; self.n_states()]
    }

    /// The problem in a few words: `the 4 x 4 lake, slippery` or `the three-state MDP`.
    pub fn describe(&self) -> String {
        match self {
            Problem::Lake { map, slippery } => format!(
                "the {} x {} lake, {}",
                map.rows(),
                map.cols(),
                if *slippery {
                    "slippery"
                } else {
                    "not slippery"
                }
            ),
            Problem::ThreeState => "the three-state MDP".into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_each_problem() {
        let lake = Problem::Lake {
            map: Map::four_by_four(),
            slippery: true,
        };
        assert_eq!(lake.state_name(6), "row 2, column 3");
        assert_eq!(lake.action_name(1), "Down");
        assert!(lake.is_terminal(5) && !lake.is_terminal(0));
        assert_eq!(lake.mdp().n_states(), 16);
        assert_eq!(lake.describe(), "the 4 x 4 lake, slippery");
        let mdp = Problem::ThreeState;
        assert_eq!(
            (mdp.state_name(2), mdp.action_name(1)),
            ("s2".into(), "a1".into())
        );
        assert_eq!(mdp.first_policy(), [0, 0, 0]);
    }
}
