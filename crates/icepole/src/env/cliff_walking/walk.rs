//! The path a deterministic policy takes on firm ground: what the CliffWalking lesson draws as
//! each agent's greedy path.

use alloc::vec;
use alloc::vec::Vec;

use super::grid::{GOAL, N_STATES, START};
use super::moves::Move;
use super::table::landing;

/// Where a policy walks from the start on firm ground. See [`walk`].
#[derive(Debug, Clone, PartialEq)]
pub struct Walk {
    /// The states visited, from the start (36) on: the goal (47) last if the walk reaches it,
    /// otherwise the first state visited a second time, where the walk would loop forever.
    pub states: Vec<usize>,
    /// The sum of the rewards of the moves made.
    pub total_reward: f64,
    /// Whether the walk ends at the goal.
    pub reaches_goal: bool,
}

impl Walk {
    /// The number of moves made.
    pub fn steps(&self) -> usize {
        self.states.len().saturating_sub(1)
    }

    /// The return of the walk: its total reward if it reaches the goal, `None` if it loops
    /// (a looping walk pays -1 or -100 per move forever).
    pub fn episode_return(&self) -> Option<f64> {
        self.reaches_goal.then_some(self.total_reward)
    }
}

/// Follows `policy` (one action number per state, 48 of them) from the start on firm ground,
/// whatever the slipperiness of the environment that taught it: the path the policy means to
/// take. `None` if `policy` has the wrong length or an action that is not 0..4.
///
/// Firm moves are deterministic, so once the walk comes back to a state it has seen it loops
/// forever: it stops there, or at the goal. Hence it makes at most 48 moves, and needs no step
/// cap.
///
/// ```
/// use icepole::env::cliff_walking::walk;
///
/// // Up from the start, right along row 2 (the cliff's edge), then down onto the goal.
/// let mut policy = vec![0; 48];
/// for state in 24..35 {
///     policy[state] = 1;
/// }
/// policy[35] = 2;
/// let path = walk(&policy).unwrap();
/// assert_eq!((path.steps(), path.episode_return()), (13, Some(-13.0)));
/// // Right from the start falls off the cliff, back to the start: a loop.
/// policy[36] = 1;
/// let path = walk(&policy).unwrap();
/// assert_eq!((path.states.as_slice(), path.reaches_goal), ([36, 36].as_slice(), false));
/// ```
pub fn walk(policy: &[usize]) -> Option<Walk> {
    if policy.len() != N_STATES {
        return None;
    }
    let moves: Vec<Move> = policy
        .iter()
        .map(|&a| Move::try_from(a).ok())
        .collect::<Option<_>>()?;
    let mut seen = [false; N_STATES];
    let mut states = vec![START];
    let mut total_reward = 0.0;
    let mut state = START;
    seen[state] = true;
    loop {
        let (next, reward, terminated) = landing(state, moves[state]);
        total_reward += reward;
        states.push(next);
        if terminated || next == GOAL {
            return Some(Walk {
                states,
                total_reward,
                reaches_goal: true,
            });
        }
        if seen[next] {
            return Some(Walk {
                states,
                total_reward,
                reaches_goal: false,
            });
        }
        seen[next] = true;
        state = next;
    }
}
