//! FrozenLake as text, exactly as Gymnasium's `render_mode="ansi"` prints it.

use alloc::string::String;
use core::fmt::Write;

use super::FrozenLake;

/// ANSI red background (red 31 + 10 for highlight), as Gymnasium's `colorize(.., "red",
/// highlight=True)`.
const HIGHLIGHT: &str = "\x1b[41m";
const RESET: &str = "\x1b[0m";

impl FrozenLake {
    /// Gymnasium's ANSI render: a first line `"  (Right)\n"` naming the last action (just
    /// `"\n"` after a reset), then the map rows, each followed by `"\n"`, with the agent's
    /// cell wrapped in a red highlight.
    ///
    /// ```
    /// use icepole::env::Environment;
    /// use icepole::env::frozen_lake::{Direction, FrozenLake};
    /// use icepole::rng::Pcg64;
    /// use rand_core::SeedableRng;
    ///
    /// let mut env = FrozenLake::four_by_four(false);
    /// let mut rng = Pcg64::seed_from_u64(0);
    /// env.reset(&mut rng);
    /// env.step(Direction::Right, &mut rng);
    /// assert_eq!(env.render_ansi(), "  (Right)\nS\x1b[41mF\x1b[0mFF\nFHFH\nFFFH\nHFFG\n");
    /// ```
    pub fn render_ansi(&self) -> String {
        let mut out = String::new();
        match self.last_action() {
            Some(direction) => {
                let _ = writeln!(out, "  ({})", direction.name());
            }
            None => out.push('\n'),
        }
        let cols = self.map().cols();
        for (state, tile) in self.map().tiles().iter().enumerate() {
            if state == self.state() {
                out.push_str(HIGHLIGHT);
                out.push(tile.letter());
                out.push_str(RESET);
            } else {
                out.push(tile.letter());
            }
            if (state + 1) % cols == 0 {
                out.push('\n');
            }
        }
        out
    }
}
