//! The small multiples of "ten seeds of each recipe": one small chart per seed, in rows of
//! five (two on a phone, where five would leave each chart too narrow for its title), each with
//! the survival of every episode so far (grey), its trailing-100 mean (blue) and the line that
//! counts as solved (green), titled with the seed and how its run ended. Every chart has the
//! same scales, the recipe's most episodes across and its episode limit up, so that seeds
//! compare at a glance; the panel's key says them once ([`key`]).
//! Drawn with a few plain canvas calls in the chart style's colours and font and the DQN
//! charts' series colours: twenty charts with axes and labels from the charting library
//! would cost the page's first download about 2 KB, gzipped, for labels too small to read.

use icepole_lessons::dqn::seeds::SeedRun;
use icepole_lessons::stats::trailing_mean;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};
use yew::{Html, html};

use crate::draw::chart_style::{ChartStyle, Rgb, for_theme, rgba};
use crate::draw::charts::dqn::{EPISODE_RGB, MEAN_RGB, SOLVED_RGB};
use crate::platform::canvas::context_of;

/// The width the grid is laid out in; the canvas is scaled from it to its displayed size.
pub const LAYOUT_WIDTH: u32 = 640;
/// Small charts per row on a wide screen.
pub const COLUMNS: usize = 5;
/// Below this window width (CSS px) a row holds two small charts.
const NARROW_WINDOW: u32 = 600;

/// Small charts per row in a window `window_width` CSS pixels wide.
pub fn columns_for(window_width: u32) -> usize {
    if window_width < NARROW_WINDOW {
        2
    } else {
        COLUMNS
    }
}
/// Height of one small chart (px).
pub const PANEL_HEIGHT: u32 = 104;
/// The least room above each chart for its title (layout px).
const TITLE: f64 = 18.0;
/// Space around each chart (px).
const PAD: f64 = 6.0;

/// The canvas height for `seeds` small charts in rows of `columns`, laid out
/// [`LAYOUT_WIDTH`] wide (a narrow layout's charts keep their shape, so they are taller).
pub fn canvas_height(seeds: usize, columns: usize) -> u32 {
    let cell_height = PANEL_HEIGHT * COLUMNS as u32 / columns.max(1) as u32;
    seeds.div_ceil(columns.max(1)).max(1) as u32 * cell_height
}

/// The points of a line through `points` (left to right, in layout pixels) that draw the
/// same pixels on a canvas `zoom` device pixels per layout pixel: in each device pixel column
/// its first, lowest, highest and last point, in the order the line passes them (the "M4"
/// reduction), a point the same as the one before it left out. A run of a thousand episodes in
/// a chart a hundred pixels wide thus strokes some four hundred segments rather than a
/// thousand: the page rasterises twenty such charts a few times a second while the workers
/// train, and the full paths cost its frames their time.
fn thinned(points: impl IntoIterator<Item = (f64, f64)>, zoom: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut keep = |[first, low, high, last]: [(f64, f64); 4]| {
        // The lowest and the highest in the order the line passes them.
        let (a, b) = if low.0 <= high.0 {
            (low, high)
        } else {
            (high, low)
        };
        for point in [first, a, b, last] {
            if out.last() != Some(&point) {
                out.push(point);
            }
        }
    };
    // The column being gathered: its index and its first, lowest, highest and last points.
    let mut column: Option<(f64, [(f64, f64); 4])> = None;
    for point in points {
        let index = (point.0 * zoom).floor();
        match &mut column {
            Some((i, [_, low, high, last])) if *i == index => {
                // Canvas y grows downwards: the lowest value has the largest y.
                if point.1 > low.1 {
                    *low = point;
                }
                if point.1 < high.1 {
                    *high = point;
                }
                *last = point;
            }
            _ => {
                if let Some((_, gathered)) = column.take() {
                    keep(gathered);
                }
                column = Some((index, [point; 4]));
            }
        }
    }
    if let Some((_, gathered)) = column {
        keep(gathered);
    }
    out
}

/// One line through `values` (one per episode) in the box `(x, y, w, h)` whose x axis spans
/// `episodes` and y axis `top`, [`thinned`] for a canvas drawn `zoom` device pixels per layout
/// pixel.
fn line(
    ctx: &CanvasRenderingContext2d,
    values: impl IntoIterator<Item = f64>,
    (x, y, w, h): (f64, f64, f64, f64),
    (episodes, top): (f64, f64),
    zoom: f64,
) {
    let points = values
        .into_iter()
        .enumerate()
        .map(|(e, v)| (x + w * e as f64 / episodes, y + h - h * v.min(top) / top));
    ctx.begin_path();
    for (i, (px, py)) in thinned(points, zoom).into_iter().enumerate() {
        if i == 0 {
            ctx.move_to(px, py);
        } else {
            ctx.line_to(px, py);
        }
    }
    ctx.stroke();
}

/// The scales every small chart shares, both recipes' alike, so that seeds and recipes compare at
/// a glance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeedScales {
    /// The x axis: episodes 1 to this.
    pub episodes: usize,
    /// The y axis: steps the pole stayed up, 0 to this (an episode's limit).
    pub max_steps: usize,
    /// The mean survival that counts as solved, drawn as a line.
    pub solved_at: f64,
}

/// The top of every small chart's y axis for episodes of at most `max_steps` steps: a little
/// above the limit, so that a run at the limit is not drawn on the frame.
fn steps_axis_top(max_steps: usize) -> f64 {
    max_steps.max(10) as f64 * 1.05
}

/// The key to the small multiples, once for both recipes: the scales they share and what each
/// line is, in the lines' own colours.
pub fn key(scales: SeedScales, dark: bool) -> Html {
    let SeedScales {
        episodes,
        max_steps,
        solved_at,
    } = scales;
    let swatch = |rgb: Rgb, what: &str| {
        let style = format!("border-color:{}", rgba(for_theme(rgb, dark), 1.0));
        html! { <span><span class="key-line" {style}></span>{ what }</span> }
    };
    html! {
        <p class="seed-key">
            { format!("Every small chart has episodes 1 to {episodes} across and the steps the pole \
                stayed up, 0 to {max_steps}, upwards:") }
            { swatch(EPISODE_RGB, "each episode") }
            { swatch(MEAN_RGB, "mean of the last 100") }
            { swatch(SOLVED_RGB, &format!("solved: mean {solved_at}")) }
        </p>
    }
}

/// Every run of one recipe on `canvas`, one small chart each in rows of `columns`, laid out
/// [`LAYOUT_WIDTH`] wide, drawn at the canvas's displayed size to the shared `scales`.
pub fn draw_seed_grid(
    canvas: &HtmlCanvasElement,
    runs: &[SeedRun],
    scales: SeedScales,
    columns: usize,
    dark: bool,
) {
    let SeedScales {
        episodes,
        max_steps,
        solved_at,
    } = scales;
    let columns = columns.max(1);
    let top = steps_axis_top(max_steps);
    let st = ChartStyle::fit(canvas, dark);
    let Some(ctx) = context_of(canvas) else {
        return;
    };
    let ctx: &CanvasRenderingContext2d = &ctx;
    let width = f64::from(LAYOUT_WIDTH);
    let zoom = st.surface.width / width;
    let _ = ctx.set_transform(zoom, 0.0, 0.0, zoom, 0.0, 0.0);
    let cell_w = width / columns as f64;
    let cell_h = f64::from(canvas_height(1, columns));
    ctx.set_fill_style_str(&st.background());
    ctx.fill_rect(
        0.0,
        0.0,
        width,
        cell_h * runs.len().div_ceil(columns).max(1) as f64,
    );
    // The canvas keeps its text state between draws (an empty chart's centred message).
    ctx.set_text_align("left");
    ctx.set_text_baseline("alphabetic");
    // The page's font, a little under the charts' label size, in layout pixels, made smaller
    // where the longest title would not fit its chart's width (five columns on a projector).
    let titles: Vec<String> = runs
        .iter()
        .map(|run| format!("seed {}: {}", run.seed, run.short_verdict()))
        .collect();
    let mut font = (st.label_px() / zoom * 0.85).max(10.0);
    ctx.set_font(&st.css_font_at(font, false));
    let widest = titles
        .iter()
        .filter_map(|t| ctx.measure_text(t).ok())
        .map(|m| m.width())
        .fold(0.0, f64::max);
    let room = cell_w - 2.0 * PAD;
    if widest > room {
        font = (font * room / widest).max(8.0);
        ctx.set_font(&st.css_font_at(font, false));
    }
    // The title's band grows with a large font, so that its letters are not cut off above.
    let title = TITLE.max(font * 1.35);
    for (i, (run, name)) in runs.iter().zip(&titles).enumerate() {
        let (x0, y0) = ((i % columns) as f64 * cell_w, (i / columns) as f64 * cell_h);
        let area = (
            x0 + PAD,
            y0 + title,
            cell_w - 2.0 * PAD,
            cell_h - title - PAD,
        );
        let span = episodes.max(run.lengths.len()).max(10) as f64;
        ctx.set_fill_style_str(&st.ink(1.0));
        let _ = ctx.fill_text(name, x0 + PAD, y0 + title - 0.25 * font - 2.0);
        ctx.set_line_width(1.0);
        ctx.set_stroke_style_str(&st.ink(0.5));
        ctx.stroke_rect(area.0, area.1, area.2, area.3);
        ctx.set_stroke_style_str(&st.colour(EPISODE_RGB));
        let lengths = run.lengths.iter().map(|&l| f64::from(l));
        line(ctx, lengths, area, (span, top), zoom);
        ctx.set_stroke_style_str(&st.colour(SOLVED_RGB));
        line(ctx, [solved_at, solved_at], area, (1.0, top), zoom);
        ctx.set_line_width(2.0);
        ctx.set_stroke_style_str(&st.colour(MEAN_RGB));
        line(
            ctx,
            trailing_mean(&run.lengths, 100),
            area,
            (span, top),
            zoom,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::thinned;

    #[test]
    fn a_long_line_keeps_each_pixel_columns_first_lowest_highest_and_last_point() {
        // 1000 jagged points over 100 pixels at zoom 2: 200 columns of 5 points each.
        let points: Vec<(f64, f64)> = (0..1000)
            .map(|i| (f64::from(i) * 0.1, f64::from((i * 37) % 101)))
            .collect();
        let kept = thinned(points.iter().copied(), 2.0);
        assert!(kept.len() <= 4 * 200, "{} points kept", kept.len());
        assert!(kept.len() < points.len());
        assert_eq!(kept.first(), points.first());
        assert_eq!(kept.last(), points.last());
        for column in 0..200 {
            let of = |p: &&(f64, f64)| (p.0 * 2.0).floor() as usize == column;
            let ys = |set: &[(f64, f64)]| {
                let ys: Vec<f64> = set.iter().filter(of).map(|p| p.1).collect();
                (
                    ys.iter().copied().fold(f64::INFINITY, f64::min),
                    ys.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                )
            };
            assert_eq!(ys(&kept), ys(&points), "column {column}");
        }
        // Left to right, as the line is stroked.
        assert!(kept.windows(2).all(|w| w[0].0 <= w[1].0));
    }

    #[test]
    fn a_line_with_room_for_every_point_keeps_them_all() {
        let points = [(0.0, 5.0), (3.0, 1.0), (6.0, 1.0), (9.0, 8.0)];
        assert_eq!(thinned(points, 1.0), points);
        assert_eq!(thinned([], 1.0), []);
    }
}
