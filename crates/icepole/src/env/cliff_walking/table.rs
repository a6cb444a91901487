//! CliffWalking's transition table `P`, built exactly as Gymnasium's
//! `CliffWalkingEnv._calculate_transition_prob` builds it.

use alloc::vec;
use alloc::vec::Vec;

use super::grid::{COLS, GOAL, N_STATES, ROWS, START, is_cliff};
use super::moves::Move;
use crate::mdp::{Mdp, Transition};

/// The reward for every move that does not fall off the cliff.
pub const STEP_REWARD: f64 = -1.0;

/// The reward for a move onto the cliff (which also sends the agent back to the start).
pub const CLIFF_REWARD: f64 = -100.0;

/// Where one move from `state` lands, what it pays and whether it ends the episode: a cliff
/// cell sends the agent back to [`START`] with [`CLIFF_REWARD`] and does not end the episode;
/// any other cell pays [`STEP_REWARD`] and ends the episode only if it is [`GOAL`].
///
/// `state` may be any of the 48 cells, the cliff and the goal included, as in Gymnasium.
pub(super) fn landing(state: usize, direction: Move) -> (usize, f64, bool) {
    let (row, col) = direction.apply(state / COLS, state % COLS, ROWS, COLS);
    let cell = row * COLS + col;
    if is_cliff(cell) {
        (START, CLIFF_REWARD, false)
    } else {
        (cell, STEP_REWARD, cell == GOAL)
    }
}

/// Gymnasium's `P` as an [`Mdp`]: for every one of the 48 states and each action `a`, on firm
/// ground the single entry `(1.0, ..)` for the move `a`; on slippery ground three entries of
/// probability `1 / 3` for the moves `(a - 1) mod 4`, `a`, `(a + 1) mod 4`, in that order,
/// never merged. The start distribution puts all mass on state 36.
pub(super) fn transition_table(slippery: bool) -> Mdp {
    // Gymnasium writes `1 / len(deltas)`: 1/3 = 0.3333333333333333, not FrozenLake's
    // (1 - 1/3) / 2 = 0.33333333333333337.
    let outcome = |state: usize, direction: Move, probability: f64| {
        let (next_state, reward, terminated) = landing(state, direction);
        Transition {
            probability,
            next_state,
            reward,
            terminated,
        }
    };
    let mut outcomes = Vec::with_capacity(N_STATES * 4);
    for state in 0..N_STATES {
        for action in Move::ALL {
            outcomes.push(if slippery {
                let third = 1.0 / 3.0;
                vec![
                    outcome(state, action.anticlockwise(), third),
                    outcome(state, action, third),
                    outcome(state, action.clockwise(), third),
                ]
            } else {
                vec![outcome(state, action, 1.0)]
            });
        }
    }
    let mut initial = vec![0.0; N_STATES];
    initial[START] = 1.0;
    Mdp::from_parts(N_STATES, 4, initial, outcomes)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The examples of Gymnasium's table that its source makes plain (the full table is
    /// compared in tests/cliff_walking_golden.rs).
    #[test]
    fn the_tables_corners_are_gymnasiums() {
        let firm = transition_table(false);
        let t = firm.outcomes(START, Move::Right.index())[0];
        assert_eq!(
            (t.probability, t.next_state, t.reward, t.terminated),
            (1.0, 36, -100.0, false)
        );
        let t = firm.outcomes(GOAL, Move::Up.index())[0];
        assert_eq!((t.next_state, t.reward, t.terminated), (35, -1.0, false));
        let t = firm.outcomes(35, Move::Down.index())[0];
        assert_eq!((t.next_state, t.reward, t.terminated), (47, -1.0, true));
        let slippery = transition_table(true);
        let right: Vec<_> = slippery
            .outcomes(START, Move::Right.index())
            .iter()
            .map(|t| (t.next_state, t.reward))
            .collect();
        assert_eq!(right, [(24, -1.0), (36, -100.0), (36, -1.0)]);
        let rebuilt = Mdp::new(
            48,
            4,
            slippery.initial().to_vec(),
            slippery.all_outcomes().to_vec(),
        );
        assert_eq!(rebuilt.as_ref(), Ok(&slippery));
    }
}
