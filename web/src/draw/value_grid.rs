//! The planning lesson's FrozenLake grid on a canvas: V as a heat map with each cell's
//! number, holes and the goal as on the lake, the policy as arrows, the state whose backup is
//! worked out outlined, and the states the last improvement changed marked.
//!
//! The geometry and colours are pure functions, so tests can compute where to read a pixel.

use icepole::env::frozen_lake::{Direction, Tile};
use icepole_lessons::planning::picture::ValuePicture;
use web_sys::CanvasRenderingContext2d;

use super::grid::{css, layout, palette, tile_colour, unit};

/// The heat map's ends, low and high values in the light and dark theme: a teal ramp, a hue of
/// its own beside the lake's navy holes and amber goal.
pub mod heat {
    /// The lowest value, light theme.
    pub const LOW: (u8, u8, u8) = (0xf4, 0xf7, 0xf6);
    /// The lowest value, dark theme.
    pub const LOW_DARK: (u8, u8, u8) = (0x1c, 0x26, 0x26);
    /// The highest value, light theme.
    pub const HIGH: (u8, u8, u8) = (0x0f, 0x76, 0x6e);
    /// The highest value, dark theme.
    pub const HIGH_DARK: (u8, u8, u8) = (0x5e, 0xea, 0xd4);
}

/// The heat colour at `shade` in `[0, 1]`.
pub fn heat_colour(shade: f64, dark: bool) -> (u8, u8, u8) {
    let (low, high) = if dark {
        (heat::LOW_DARK, heat::HIGH_DARK)
    } else {
        (heat::LOW, heat::HIGH)
    };
    let mix = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * shade).round() as u8;
    (mix(low.0, high.0), mix(low.1, high.1), mix(low.2, high.2))
}

/// Dark or light text, whichever reads on `background`.
pub fn text_on(background: (u8, u8, u8)) -> &'static str {
    let (r, g, b) = background;
    let luma = 0.299 * f64::from(r) + 0.587 * f64::from(g) + 0.114 * f64::from(b);
    if luma > 140.0 { "#111a24" } else { "#f4f8fc" }
}

/// The state under the point `(x, y)` of a `width x height` canvas, if any.
pub fn state_at(
    width: f64,
    height: f64,
    rows: usize,
    cols: usize,
    x: f64,
    y: f64,
) -> Option<usize> {
    let (size, x0, y0) = layout(width, height, rows, cols);
    if size <= 0.0 || x < x0 || y < y0 {
        return None;
    }
    let (c, r) = (((x - x0) / size) as usize, ((y - y0) / size) as usize);
    (r < rows && c < cols).then_some(r * cols + c)
}

/// Paints the picture onto `ctx`, a canvas of `width x height` pixels.
pub fn paint(
    ctx: &CanvasRenderingContext2d,
    width: f64,
    height: f64,
    picture: &ValuePicture,
    dark: bool,
) {
    let (rows, cols) = (picture.rows(), picture.cols.max(1));
    let (size, x0, y0) = layout(width, height, rows, cols);
    ctx.clear_rect(0.0, 0.0, width, height);
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    for (state, &tile) in picture.tiles.iter().enumerate() {
        let (x, y) = (
            x0 + (state % cols) as f64 * size,
            y0 + (state / cols) as f64 * size,
        );
        let v = picture.values.get(state).copied().unwrap_or(0.0);
        let fill = match tile {
            Tile::Hole | Tile::Goal => tile_colour(tile, dark),
            _ => heat_colour(picture.shade(v), dark),
        };
        ctx.set_fill_style_str(&css(fill));
        ctx.fill_rect(x, y, size, size);
        if tile == Tile::Hole {
            hatch(ctx, x, y, size);
        }
        ctx.set_stroke_style_str(if dark { "#0d1620" } else { "#ffffff" });
        ctx.set_line_width(1.5);
        ctx.stroke_rect(x + 0.75, y + 0.75, size - 1.5, size - 1.5);
        let ink = text_on(fill);
        ctx.set_fill_style_str(ink);
        if matches!(tile, Tile::Start | Tile::Hole | Tile::Goal) {
            ctx.set_font(&format!("600 {:.0}px system-ui, sans-serif", size * 0.2));
            let _ = ctx.fill_text(&tile.letter().to_string(), x + size * 0.15, y + size * 0.16);
        }
        if picture.numbers {
            ctx.set_font(&format!(
                "{:.0}px system-ui, sans-serif",
                (size * 0.2).max(9.0)
            ));
            let _ = ctx.fill_text(&format!("{v:.3}"), x + size / 2.0, y + size * 0.78);
        }
        if let Some(d) = picture
            .arrows
            .get(state)
            .copied()
            .flatten()
            .and_then(|a| Direction::try_from(a).ok())
        {
            arrow(ctx, x + size / 2.0, y + size * 0.42, size, d, ink);
        }
    }
    for &state in &picture.changed {
        outline(
            ctx,
            picture,
            state,
            x0,
            y0,
            size,
            &css(palette::UPDATED),
            0.08,
        );
    }
    if let Some(state) = picture.selected {
        outline(
            ctx,
            picture,
            state,
            x0,
            y0,
            size,
            if dark { "#ffb86b" } else { "#c2410c" },
            0.05,
        );
    }
}

/// Diagonal stripes across a hole, so it cannot be read as a value.
fn hatch(ctx: &CanvasRenderingContext2d, x: f64, y: f64, size: f64) {
    ctx.save();
    ctx.begin_path();
    ctx.rect(x, y, size, size);
    ctx.clip();
    ctx.set_stroke_style_str("rgba(255, 255, 255, 0.22)");
    ctx.set_line_width((size / 18.0).max(1.0));
    ctx.begin_path();
    let step = size / 4.0;
    for k in 0..8 {
        let offset = f64::from(k) * step;
        ctx.move_to(x + offset - size, y + size);
        ctx.line_to(x + offset, y);
    }
    ctx.stroke();
    ctx.restore();
}

#[allow(clippy::too_many_arguments)]
fn outline(
    ctx: &CanvasRenderingContext2d,
    picture: &ValuePicture,
    state: usize,
    x0: f64,
    y0: f64,
    size: f64,
    colour: &str,
    inset: f64,
) {
    let cols = picture.cols.max(1);
    if state >= picture.tiles.len() {
        return;
    }
    let (x, y) = (
        x0 + (state % cols) as f64 * size,
        y0 + (state / cols) as f64 * size,
    );
    ctx.set_stroke_style_str(colour);
    ctx.set_line_width((size / 14.0).max(2.5));
    let pad = size * inset;
    ctx.stroke_rect(x + pad, y + pad, size - 2.0 * pad, size - 2.0 * pad);
}

/// An arrow from `(cx, cy)` towards `d`, about a third of a cell long.
fn arrow(ctx: &CanvasRenderingContext2d, cx: f64, cy: f64, size: f64, d: Direction, colour: &str) {
    let (ux, uy) = unit(d);
    let (half, head) = (size * 0.2, size * 0.1);
    let (tx, ty) = (cx + ux * half, cy + uy * half);
    ctx.set_stroke_style_str(colour);
    ctx.set_fill_style_str(colour);
    ctx.set_line_width((size / 22.0).max(1.5));
    ctx.begin_path();
    ctx.move_to(cx - ux * half, cy - uy * half);
    ctx.line_to(tx - ux * head, ty - uy * head);
    ctx.stroke();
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
    fn the_heat_runs_from_light_to_strong_and_text_stays_readable() {
        assert_eq!(heat_colour(0.0, false), heat::LOW);
        assert_eq!(heat_colour(1.0, true), heat::HIGH_DARK);
        assert_eq!(text_on(heat::LOW), "#111a24");
        assert_eq!(text_on(heat::HIGH), "#f4f8fc");
    }

    #[test]
    fn a_click_finds_its_cell() {
        // 400 x 400, 4 x 4: 100-pixel cells.
        assert_eq!(state_at(400.0, 400.0, 4, 4, 150.0, 250.0), Some(9));
        assert_eq!(state_at(400.0, 400.0, 4, 4, 401.0, 10.0), None);
        // A 2 x 8 map on 400 x 400 is centred vertically: cells of 50 pixels from y = 150.
        assert_eq!(state_at(400.0, 400.0, 2, 8, 10.0, 140.0), None);
        assert_eq!(state_at(400.0, 400.0, 2, 8, 10.0, 210.0), Some(8));
    }
}
