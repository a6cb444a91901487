//! The CliffWalking grid on a canvas: 4 x 12 cells, the cliff along the bottom row between
//! the start (bottom left) and the goal (bottom right) drawn as a drop with its edge, and one
//! agent's greedy paths over its seeds, each as strong as the share of seeds that walk it.
//!
//! The geometry and colours are pure functions, so tests can compute where to read a pixel.

use icepole::env::cliff_walking::{COLS, GOAL, ROWS, START, is_cliff};
use icepole_lessons::cliff_walking::picture::CliffPicture;
use web_sys::CanvasRenderingContext2d;

use super::grid::{css, layout, palette};

/// The colours of the picture, beside the lake's start and goal colours.
pub mod cliff_palette {
    /// Walkable ground, light theme.
    pub const GROUND: (u8, u8, u8) = (0xe9, 0xf0, 0xdc);
    /// Walkable ground, dark theme.
    pub const GROUND_DARK: (u8, u8, u8) = (0x2e, 0x3a, 0x2a);
    /// The cliff: a dark drop.
    pub const CLIFF: (u8, u8, u8) = (0x3b, 0x2a, 0x1e);
    /// The cliff's edge (the rim the walker must not step over).
    pub const EDGE: (u8, u8, u8) = (0xb4, 0x53, 0x09);
    /// A path that reaches the goal, light theme.
    pub const PATH: (u8, u8, u8) = (0x1f, 0x5f, 0x99);
    /// A path that reaches the goal, dark theme.
    pub const PATH_DARK: (u8, u8, u8) = (0x79, 0xb8, 0xff);
    /// A path that loops short of the goal.
    pub const LOOP: (u8, u8, u8) = (0xa4, 0x16, 0x1a);
}

/// The colour of `state`'s cell.
pub fn cell_colour(state: usize, dark: bool) -> (u8, u8, u8) {
    match state {
        START => palette::START,
        GOAL => palette::GOAL,
        s if is_cliff(s) => cliff_palette::CLIFF,
        _ if dark => cliff_palette::GROUND_DARK,
        _ => cliff_palette::GROUND,
    }
}

/// The centre of `state`'s cell on a `width x height` canvas.
pub fn centre(width: f64, height: f64, state: usize) -> (f64, f64) {
    let (size, x0, y0) = layout(width, height, ROWS, COLS);
    let (r, c) = (state / COLS, state % COLS);
    (x0 + (c as f64 + 0.5) * size, y0 + (r as f64 + 0.5) * size)
}

/// Paints the grid and the paths onto `ctx`, a canvas of `width x height` pixels.
pub fn paint(
    ctx: &CanvasRenderingContext2d,
    width: f64,
    height: f64,
    picture: &CliffPicture,
    dark: bool,
) {
    let (size, x0, y0) = layout(width, height, ROWS, COLS);
    ctx.clear_rect(0.0, 0.0, width, height);
    // The context keeps the last paint's round caps and joins: without this the cliff's rim
    // would look different on a grid drawn before (how often depends on when runs land).
    ctx.set_line_cap("butt");
    ctx.set_line_join("miter");
    for state in 0..ROWS * COLS {
        let (x, y) = (
            x0 + (state % COLS) as f64 * size,
            y0 + (state / COLS) as f64 * size,
        );
        ctx.set_fill_style_str(&css(cell_colour(state, dark)));
        ctx.fill_rect(x, y, size, size);
        ctx.set_stroke_style_str(if dark { "#0d1620" } else { "#ffffff" });
        ctx.set_line_width(1.5);
        ctx.stroke_rect(x + 0.75, y + 0.75, size - 1.5, size - 1.5);
    }
    paint_cliff(ctx, x0, y0, size);
    // Faint paths first, so the most common one is drawn on top.
    for stroke in picture.strokes.iter().rev() {
        let colour = match (stroke.reaches_goal, dark) {
            (false, _) => cliff_palette::LOOP,
            (true, true) => cliff_palette::PATH_DARK,
            (true, false) => cliff_palette::PATH,
        };
        let (r, g, b) = colour;
        let alpha = 0.25 + 0.75 * stroke.share.clamp(0.0, 1.0);
        ctx.set_stroke_style_str(&format!("rgba({r}, {g}, {b}, {alpha:.3})"));
        ctx.set_line_width((size * (0.05 + 0.08 * stroke.share)).max(2.0));
        ctx.set_line_join("round");
        ctx.set_line_cap("round");
        ctx.begin_path();
        for (i, &s) in stroke.states.iter().enumerate() {
            let (cx, cy) = centre(width, height, s);
            if i == 0 {
                ctx.move_to(cx, cy);
            } else {
                ctx.line_to(cx, cy);
            }
        }
        ctx.stroke();
    }
    // The letters last, so no path hides them.
    letter(ctx, START, "S", x0, y0, size);
    letter(ctx, GOAL, "G", x0, y0, size);
}

/// The cliff as a drop: hatching down the cells and a bright rim along their top edge.
fn paint_cliff(ctx: &CanvasRenderingContext2d, x0: f64, y0: f64, size: f64) {
    let top = y0 + (ROWS - 1) as f64 * size;
    let (left, right) = (x0 + size, x0 + (COLS - 1) as f64 * size);
    ctx.set_stroke_style_str("rgba(255, 255, 255, 0.18)");
    ctx.set_line_width(1.0);
    ctx.begin_path();
    let step = (size / 4.0).max(4.0);
    let mut x = left;
    while x < right {
        ctx.move_to(x, top + size);
        ctx.line_to((x + size * 0.5).min(right), top + size * 0.35);
        x += step;
    }
    ctx.stroke();
    ctx.set_stroke_style_str(&css(cliff_palette::EDGE));
    ctx.set_line_width((size / 12.0).max(2.0));
    ctx.begin_path();
    ctx.move_to(left, top + 1.0);
    ctx.line_to(right, top + 1.0);
    ctx.stroke();
    ctx.set_fill_style_str("#f6e7d8");
    ctx.set_font(&format!("600 {:.0}px system-ui, sans-serif", size * 0.32));
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    let _ = ctx.fill_text("the cliff", (left + right) / 2.0, top + size * 0.62);
}

fn letter(ctx: &CanvasRenderingContext2d, state: usize, text: &str, x0: f64, y0: f64, size: f64) {
    let (x, y) = (
        x0 + (state % COLS) as f64 * size,
        y0 + (state / COLS) as f64 * size,
    );
    ctx.set_fill_style_str("#1b2733");
    ctx.set_font(&format!("700 {:.0}px system-ui, sans-serif", size * 0.3));
    ctx.set_text_align("left");
    ctx.set_text_baseline("top");
    let _ = ctx.fill_text(text, x + size * 0.08, y + size * 0.06);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cliff_start_and_goal_have_their_own_colours_and_cells_are_square() {
        assert_eq!(cell_colour(36, false), palette::START);
        assert_eq!(cell_colour(47, true), palette::GOAL);
        assert_eq!(cell_colour(40, false), cliff_palette::CLIFF);
        assert_ne!(cell_colour(35, false), cliff_palette::CLIFF);
        // 720 x 240: 60-pixel cells, no margin.
        assert_eq!(centre(720.0, 240.0, 36), (30.0, 210.0));
        assert_eq!(centre(720.0, 240.0, 11), (690.0, 30.0));
    }
}
