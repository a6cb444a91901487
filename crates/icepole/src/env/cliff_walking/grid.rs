//! The 4 x 12 grid: its size, the start, the goal and the cliff between them.

/// The number of rows.
pub const ROWS: usize = 4;
/// The number of columns.
pub const COLS: usize = 12;
/// The number of states, `ROWS * COLS`.
pub const N_STATES: usize = ROWS * COLS;
/// The start state (row 3, column 0).
pub const START: usize = 36;
/// The goal state (row 3, column 11), the only terminal one.
pub const GOAL: usize = 47;

/// Whether `state` is on the cliff: row 3, columns 1 to 10 (states 37 to 46).
pub fn is_cliff(state: usize) -> bool {
    state > START && state < GOAL
}
