//! The FrozenLake grid on a canvas: ice, holes, the start and the goal, the agent, the last
//! action (intended and executed move when the ice slipped), and optionally a Q-table (four
//! values per cell, the greedy arrow) with the cell last updated outlined.
//!
//! The geometry and colours are pure functions, so tests can compute where to read a pixel.

use icepole::agents::argmax;
use icepole::env::frozen_lake::{Direction, Tile};
use icepole_lessons::grid_picture::GridPicture;
use web_sys::CanvasRenderingContext2d;

/// The colours of the picture (CSS colour strings and their RGB, for pixel tests).
pub mod palette {
    /// Ice, light theme.
    pub const ICE: (u8, u8, u8) = (0xdc, 0xee, 0xfb);
    /// Ice, dark theme.
    pub const ICE_DARK: (u8, u8, u8) = (0x2b, 0x3f, 0x55);
    /// A hole: deep water.
    pub const HOLE: (u8, u8, u8) = (0x0b, 0x2a, 0x4a);
    /// The goal (the frisbee).
    pub const GOAL: (u8, u8, u8) = (0xf2, 0xb1, 0x1b);
    /// The start tile.
    pub const START: (u8, u8, u8) = (0x9f, 0xd8, 0xb0);
    /// The agent.
    pub const AGENT: (u8, u8, u8) = (0xd6, 0x28, 0x28);
    /// The intended move's arrow.
    pub const INTENDED: (u8, u8, u8) = (0x6a, 0x4c, 0x93);
    /// The executed move's arrow.
    pub const EXECUTED: (u8, u8, u8) = (0x11, 0x11, 0x11);
    /// The intended move's arrow on a dark tile (a hole, or ice in the dark theme).
    pub const INTENDED_ON_DARK: (u8, u8, u8) = (0xc9, 0xb3, 0xf2);
    /// The executed move's arrow on a dark tile.
    pub const EXECUTED_ON_DARK: (u8, u8, u8) = (0xf4, 0xf7, 0xfa);
    /// The outline of the cell last updated.
    pub const UPDATED: (u8, u8, u8) = (0xff, 0x7a, 0x00);
    /// The rings on the water where the agent fell into a hole.
    pub const SPLASH: (u8, u8, u8) = (0xe8, 0xf1, 0xfa);
}

/// `#rrggbb` for an RGB triple.
pub fn css((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// The square cell size in pixels and the grid's top-left offset, centring the map.
pub fn layout(width: f64, height: f64, rows: usize, cols: usize) -> (f64, f64, f64) {
    let size = (width / cols.max(1) as f64)
        .min(height / rows.max(1) as f64)
        .floor();
    let x0 = ((width - size * cols as f64) / 2.0).floor();
    let y0 = ((height - size * rows as f64) / 2.0).floor();
    (size, x0, y0)
}

/// The centre of `state`'s cell.
pub fn cell_centre(width: f64, height: f64, rows: usize, cols: usize, state: usize) -> (f64, f64) {
    let (size, x0, y0) = layout(width, height, rows, cols);
    let (r, c) = (state / cols, state % cols);
    (x0 + (c as f64 + 0.5) * size, y0 + (r as f64 + 0.5) * size)
}

/// The tile's colour.
pub fn tile_colour(tile: Tile, dark: bool) -> (u8, u8, u8) {
    match tile {
        Tile::Frozen if dark => palette::ICE_DARK,
        Tile::Frozen => palette::ICE,
        Tile::Hole => palette::HOLE,
        Tile::Goal => palette::GOAL,
        Tile::Start => palette::START,
    }
}

/// Unit vector of a move on screen (y grows downwards).
pub fn unit(direction: Direction) -> (f64, f64) {
    match direction {
        Direction::Left => (-1.0, 0.0),
        Direction::Down => (0.0, 1.0),
        Direction::Right => (1.0, 0.0),
        Direction::Up => (0.0, -1.0),
    }
}

/// Paints the whole grid onto `ctx`, `width x height` CSS pixels (the caller scales the
/// context to the canvas's pixel ratio), in the light or dark theme.
pub fn paint(
    ctx: &CanvasRenderingContext2d,
    width: f64,
    height: f64,
    view: &GridPicture,
    dark: bool,
) {
    let cols = view.cols.max(1);
    let rows = view.rows();
    let (size, x0, y0) = layout(width, height, rows, cols);
    ctx.clear_rect(0.0, 0.0, width, height);
    for (state, &tile) in view.tiles.iter().enumerate() {
        let (x, y) = (
            x0 + (state % cols) as f64 * size,
            y0 + (state / cols) as f64 * size,
        );
        ctx.set_fill_style_str(&css(tile_colour(tile, dark)));
        ctx.fill_rect(x, y, size, size);
        ctx.set_stroke_style_str(if dark { "#0d1620" } else { "#ffffff" });
        ctx.set_line_width(2.0);
        ctx.stroke_rect(x + 1.0, y + 1.0, size - 2.0, size - 2.0);
        if let Some(q) = view
            .q
            .as_ref()
            .and_then(|q| q.get(state * 4..state * 4 + 4))
            && !tile.is_terminal()
        {
            let updated = view.updated.filter(|u| u.0 == state).map(|u| u.1);
            // Light text only on the dark theme's dark ice; the start tile stays light.
            let light_text = dark && tile == Tile::Frozen;
            paint_q(ctx, x, y, size, (q, updated), light_text);
        }
        paint_letter(ctx, x, y, size, tile, dark, view.q.is_some());
    }
    if let Some((state, _)) = view.updated {
        let (x, y) = (
            x0 + (state % cols) as f64 * size,
            y0 + (state / cols) as f64 * size,
        );
        ctx.set_stroke_style_str(&css(palette::UPDATED));
        // A band from 2 px inside the cell's border, narrow enough to clear the values.
        let band = (size / 25.0).max(3.0);
        ctx.set_line_width(band);
        let inset = 2.0 + band / 2.0;
        ctx.stroke_rect(x + inset, y + inset, size - 2.0 * inset, size - 2.0 * inset);
    }
    if let Some(agent) = view.agent.filter(|&a| a < view.tiles.len()) {
        let (cx, cy) = cell_centre(width, height, rows, cols, agent);
        let tile = view.tiles.get(agent).copied();
        let on_dark = tile == Some(Tile::Hole) || (dark && tile == Some(Tile::Frozen));
        let (intended, executed) = if on_dark {
            (palette::INTENDED_ON_DARK, palette::EXECUTED_ON_DARK)
        } else {
            (palette::INTENDED, palette::EXECUTED)
        };
        if let Some(d) = view.intended.filter(|i| Some(*i) != view.executed) {
            arrow(ctx, cx, cy, size, d, &css(intended), true);
        }
        if let Some(d) = view.executed {
            arrow(ctx, cx, cy, size, d, &css(executed), false);
        }
        if tile == Some(Tile::Hole) {
            paint_sunk_agent(ctx, cx, cy, size);
        } else {
            ctx.set_fill_style_str(&css(palette::AGENT));
            ctx.begin_path();
            let _ = ctx.arc(cx, cy, size * 0.15, 0.0, std::f64::consts::TAU);
            ctx.fill();
        }
    }
}

/// The agent that fell through the ice: rings spreading on the water around it and only its
/// top half above the water line, so the learner sees where the episode ended and why.
fn paint_sunk_agent(ctx: &CanvasRenderingContext2d, cx: f64, cy: f64, size: f64) {
    let r = size * 0.15;
    ctx.set_stroke_style_str(&css(palette::SPLASH));
    ctx.set_line_width((size / 40.0).max(1.5));
    for (k, ring) in [1.9, 2.7].into_iter().enumerate() {
        ctx.set_global_alpha(if k == 0 { 0.9 } else { 0.5 });
        ctx.begin_path();
        let _ = ctx.ellipse(
            cx,
            cy + r * 0.2,
            r * ring,
            r * ring * 0.45,
            0.0,
            0.0,
            std::f64::consts::TAU,
        );
        ctx.stroke();
    }
    ctx.set_global_alpha(1.0);
    ctx.set_fill_style_str(&css(palette::AGENT));
    ctx.begin_path();
    let _ = ctx.arc(cx, cy, r, std::f64::consts::PI, std::f64::consts::TAU);
    ctx.close_path();
    ctx.fill();
    // The water line across the agent.
    ctx.begin_path();
    ctx.move_to(cx - r * 1.4, cy);
    ctx.line_to(cx + r * 1.4, cy);
    ctx.stroke();
}

fn paint_letter(
    ctx: &CanvasRenderingContext2d,
    x: f64,
    y: f64,
    size: f64,
    tile: Tile,
    dark: bool,
    small: bool,
) {
    let light_text = tile == Tile::Hole || (dark && tile == Tile::Frozen);
    ctx.set_fill_style_str(if light_text { "#e8f1fa" } else { "#1b2733" });
    let font = if small { size * 0.18 } else { size * 0.3 };
    ctx.set_font(&format!("600 {font:.0}px system-ui, sans-serif"));
    ctx.set_text_align("left");
    ctx.set_text_baseline("top");
    let _ = ctx.fill_text(&tile.letter().to_string(), x + size * 0.07, y + size * 0.05);
}

/// The Q-values' font size, as a share of the cell.
const Q_FONT: f64 = 0.14;
/// How far the left and right values sit from the cell's centre, as a share of the cell.
const Q_ACROSS: f64 = 0.32;
/// How far the up and down values sit from the cell's centre.
const Q_ALONG: f64 = 0.34;
/// The smallest Q-value text drawn, in CSS pixels; below it only the arrows are.
const MIN_Q_FONT: f64 = 9.0;
/// The greedy arrow's size, as a share of the cell (its shaft is 0.45 of this long).
const GREEDY_ARROW: f64 = 0.31;

/// Four values at the cell's edges (left, down, right, up) and the greedy arrow: a short arrow
/// in the middle of the cell, inside the four values so it covers none of them, the greedy
/// value in bold, the value just updated (if it is one of these) on an orange mark.
fn paint_q(
    ctx: &CanvasRenderingContext2d,
    x: f64,
    y: f64,
    size: f64,
    (q, updated): (&[f64], Option<usize>),
    light_text: bool,
) {
    let (cx, cy) = (x + size / 2.0, y + size / 2.0);
    let best = argmax(q);
    let learned = q.iter().any(|&v| v != 0.0);
    let font = size * Q_FONT;
    // Too small to read (an 8 x 8 map on a phone): only the greedy arrows, drawn larger.
    let readable = font >= MIN_Q_FONT;
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    for (a, d) in Direction::ALL.into_iter().enumerate().filter(|_| readable) {
        let (ux, uy) = unit(d);
        let weight = if learned && a == best { "700 " } else { "" };
        ctx.set_font(&format!("{weight}{font:.0}px system-ui, sans-serif"));
        let text = q_text(q[a]);
        let (tx, ty) = (cx + ux * size * Q_ACROSS, cy + uy * size * Q_ALONG);
        if updated == Some(a) {
            let half = ctx.measure_text(&text).map_or(font, |m| m.width()) / 2.0 + font * 0.15;
            ctx.set_fill_style_str(&css(palette::UPDATED));
            ctx.fill_rect(tx - half, ty - font * 0.6, 2.0 * half, font * 1.2);
        }
        ctx.set_fill_style_str(if light_text && updated != Some(a) {
            "#e8f1fa"
        } else {
            "#1b2733"
        });
        let _ = ctx.fill_text(&text, tx, ty);
    }
    if learned && let Ok(d) = Direction::try_from(best) {
        arrow(
            ctx,
            cx,
            cy,
            size * if readable { GREEDY_ARROW } else { 0.8 },
            d,
            if light_text { "#9fd8ff" } else { "#1f5f99" },
            false,
        );
    }
}

/// A Q-value in at most three characters, so four fit in a cell around the arrow: ".42",
/// "1.0" (the most a FrozenLake return can be), "-.3".
pub fn q_text(v: f64) -> String {
    if v >= 0.995 {
        format!("{v:.1}")
    } else if v <= -0.005 {
        format!("{v:.1}").replacen("-0.", "-.", 1)
    } else {
        format!("{:.2}", v.abs()).replacen("0.", ".", 1)
    }
}

/// An arrow from the cell centre towards `d`; dashed for the intended move.
fn arrow(
    ctx: &CanvasRenderingContext2d,
    cx: f64,
    cy: f64,
    size: f64,
    d: Direction,
    colour: &str,
    dashed: bool,
) {
    let (ux, uy) = unit(d);
    let (len, head) = (size * 0.45, size * 0.12);
    let (tx, ty) = (cx + ux * len, cy + uy * len);
    ctx.set_stroke_style_str(colour);
    ctx.set_fill_style_str(colour);
    ctx.set_line_width((size / 20.0).max(2.0));
    let dash = js_sys::Array::new();
    if dashed {
        dash.push(&(size / 14.0).into());
        dash.push(&(size / 20.0).into());
    }
    let _ = ctx.set_line_dash(&dash);
    ctx.begin_path();
    ctx.move_to(cx, cy);
    ctx.line_to(tx - ux * head, ty - uy * head);
    ctx.stroke();
    let _ = ctx.set_line_dash(&js_sys::Array::new());
    ctx.begin_path();
    ctx.move_to(tx, ty);
    ctx.line_to(
        tx - ux * head - uy * head * 0.7,
        ty - uy * head + ux * head * 0.7,
    );
    ctx.line_to(
        tx - ux * head + uy * head * 0.7,
        ty - uy * head - ux * head * 0.7,
    );
    ctx.close_path();
    ctx.fill();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_square_and_centred() {
        let (size, x0, y0) = layout(400.0, 300.0, 4, 4);
        assert_eq!((size, x0, y0), (75.0, 50.0, 0.0));
        assert_eq!(
            cell_centre(400.0, 300.0, 4, 4, 5),
            (50.0 + 1.5 * 75.0, 1.5 * 75.0)
        );
    }

    #[test]
    fn the_greedy_arrow_stops_short_of_every_value() {
        // A value of three characters, each at most 0.62 of the font wide, around its centre.
        let half_width = 3.0 * 0.62 * Q_FONT / 2.0;
        let half_height = 0.6 * Q_FONT;
        // The arrow's tip and the half-width of its head, from `arrow`'s proportions.
        let (reach, head) = (0.45 * GREEDY_ARROW, 0.12 * GREEDY_ARROW * 0.7);
        assert!(Q_ACROSS - half_width > reach, "left and right values");
        assert!(Q_ALONG - half_height > reach, "up and down values");
        assert!(head < Q_ALONG - half_height && head < Q_ACROSS - half_width);
        assert!(
            Q_ACROSS + half_width < 0.5 && Q_ALONG + half_height < 0.5,
            "inside the cell"
        );
    }

    #[test]
    fn q_values_take_three_characters() {
        assert_eq!(q_text(0.0), ".00");
        assert_eq!(q_text(0.4213), ".42");
        assert_eq!(q_text(0.999), "1.0");
        assert_eq!(q_text(-0.3), "-.3");
        assert_eq!(q_text(-0.001), ".00");
        assert!(
            q_text(-0.05).starts_with('-'),
            "a negative value keeps its sign"
        );
        for v in [0.0, 0.05, 0.5, 0.994, 1.0, -0.05, -0.5] {
            assert!(q_text(v).chars().count() <= 3, "{v}: {}", q_text(v));
        }
    }

    #[test]
    fn holes_and_goal_have_their_own_colours() {
        assert_ne!(
            tile_colour(Tile::Hole, false),
            tile_colour(Tile::Frozen, false)
        );
        assert_ne!(
            tile_colour(Tile::Goal, true),
            tile_colour(Tile::Frozen, true)
        );
        assert_eq!(css(palette::GOAL), "#f2b11b");
    }
}
