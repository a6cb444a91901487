//! CliffWalking as text, exactly as Gymnasium's `render_mode="ansi"` prints it.

use alloc::string::String;

use super::environment::CliffWalking;
use super::grid::{COLS, GOAL, N_STATES, is_cliff};

impl CliffWalking {
    /// Gymnasium's ANSI render (`_render_text`): one line per row, `x` for the agent, `T` for
    /// the goal, `C` for the cliff and `o` for the rest, cells two spaces apart (Gymnasium
    /// writes `" o "` per cell and strips the outer spaces of each row), then one empty line.
    /// No colours, and unlike FrozenLake no line for the last action. The agent's `x` hides
    /// the `T` once it stands on the goal.
    ///
    /// ```
    /// use icepole::env::Environment;
    /// use icepole::env::cliff_walking::{CliffWalking, Move};
    /// use icepole::rng::Pcg64;
    /// use rand_core::SeedableRng;
    ///
    /// let mut env = CliffWalking::new(false);
    /// let mut rng = Pcg64::seed_from_u64(0);
    /// env.reset(&mut rng);
    /// env.step(Move::Up, &mut rng);
    /// let text = env.render_ansi();
    /// let rows: Vec<&str> = text.lines().collect();
    /// assert_eq!(rows[2], "x  o  o  o  o  o  o  o  o  o  o  o");
    /// assert_eq!(rows[3], "o  C  C  C  C  C  C  C  C  C  C  T");
    /// assert!(text.ends_with("T\n\n"));
    /// ```
    pub fn render_ansi(&self) -> String {
        let mut out = String::with_capacity(N_STATES * 3 + 1);
        for state in 0..N_STATES {
            let symbol = if state == self.state() {
                'x'
            } else if state == GOAL {
                'T'
            } else if is_cliff(state) {
                'C'
            } else {
                'o'
            };
            if state % COLS != 0 {
                out.push_str("  ");
            }
            out.push(symbol);
            if state % COLS == COLS - 1 {
                out.push('\n');
            }
        }
        out.push('\n');
        out
    }
}
