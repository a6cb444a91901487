//! The Q-network drawn as it learns: one column of nodes per layer (4, 24, 48, 2 for the
//! lesson's network) named underneath, one line per weight, blue for positive and red for
//! negative. Most weights are faint hairlines and only the strongest are drawn at full
//! strength, so the 1,152 lines between the hidden layers show structure, not a solid block.
//! Nodes can be shaded by their activations for the current state.
//!
//! Drawing each line with its own colour would cost a canvas state change per line, so lines
//! are grouped into a few magnitude levels per sign and each level is stroked as one path.

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::chart_style::{ChartStyle, Rgb, Surface, for_theme, rgba};

/// One fully connected layer's weights, row-major `outputs x inputs` as PyTorch stores them.
#[derive(Debug, Clone, Copy)]
pub struct LayerWeights<'a> {
    /// Number of inputs (the previous column's nodes).
    pub inputs: usize,
    /// Number of outputs (the next column's nodes).
    pub outputs: usize,
    /// `weights[o * inputs + i]` joins input `i` to output `o`.
    pub weights: &'a [f64],
}

/// Colour of positive weights.
pub const POSITIVE_RGB: Rgb = (33, 102, 172);
/// Colour of negative weights.
pub const NEGATIVE_RGB: Rgb = (178, 24, 43);
/// How many magnitude levels each sign is drawn in.
pub const LEVELS: usize = 5;

/// The canvas position of every node, column by column, for layer sizes `sizes` on a
/// `width` x `height` canvas (columns evenly spaced, nodes centred in each column).
pub fn node_positions(sizes: &[usize], width: f64, height: f64) -> Vec<Vec<(f64, f64)>> {
    let margin = 16.0;
    let columns = sizes.len().max(2) - 1;
    sizes
        .iter()
        .enumerate()
        .map(|(c, &n)| {
            let x = margin + (width - 2.0 * margin) * c as f64 / columns as f64;
            let gap = (height - 2.0 * margin) / n.max(1) as f64;
            (0..n)
                .map(|k| (x, margin + gap * (k as f64 + 0.5)))
                .collect()
        })
        .collect()
}

/// How many of a layer's strongest weights each level above the faintest holds, strongest
/// first: the 24 strongest at full strength, the next 48 at the level below, and so on; the
/// rest are hairlines. Counts, not shares, so the 1,152 weights between the hidden layers
/// show as many strong lines as the 96 of the outer layers, and their structure shows.
const STRONGEST: [usize; LEVELS - 1] = [24, 48, 96, 192];

/// The magnitudes that start each level above the faintest (level 1 first), for one layer's
/// weights: levels by rank, not by the share of the largest weight, so a dense layer of
/// similar weights still shows which of them matter most.
pub fn thresholds(weights: &[f64]) -> [f64; LEVELS - 1] {
    let mut magnitudes: Vec<f64> = weights
        .iter()
        .map(|w| w.abs())
        .filter(|m| m.is_finite())
        .collect();
    magnitudes.sort_unstable_by(|a, b| b.total_cmp(a));
    let mut out = [f64::INFINITY; LEVELS - 1];
    let mut rank = 0;
    for (level, count) in STRONGEST.iter().enumerate() {
        rank += count;
        // The weakest magnitude among the `rank` strongest; zero weights stay faintest.
        let m = magnitudes[..rank.min(magnitudes.len())]
            .last()
            .copied()
            .unwrap_or(0.0);
        out[LEVELS - 2 - level] = if m > 0.0 { m } else { f64::INFINITY };
    }
    out
}

/// The level (0 = faintest) a weight of magnitude `abs` is drawn at, given its layer's
/// [`thresholds`].
pub fn level(abs: f64, thresholds: &[f64; LEVELS - 1]) -> usize {
    if !abs.is_finite() {
        return 0;
    }
    thresholds.iter().take_while(|&&t| abs >= t).count()
}

/// The names under the columns: inputs, hidden layers, outputs.
fn column_name(column: usize, columns: usize, nodes: usize) -> String {
    match column {
        0 => format!("{nodes} inputs"),
        c if c + 1 == columns => format!("{nodes} Q-values"),
        _ => format!("{nodes} hidden"),
    }
}

/// Where every node sits on a fitted canvas, in canvas pixels: [`node_positions`] in CSS
/// pixels above a row for the column names, scaled to the canvas.
pub fn nodes_on(surface: &Surface, sizes: &[usize]) -> Vec<Vec<(f64, f64)>> {
    let s = surface.scale;
    let names_row = 1.6 * LABEL_EM * surface.font_css;
    node_positions(sizes, surface.width / s, surface.height / s - names_row)
        .into_iter()
        .map(|column| column.into_iter().map(|(x, y)| (x * s, y * s)).collect())
        .collect()
}

/// The opacity and width (in CSS pixels) of a weight's line at `level`: most weights are
/// faint hairlines and only the strongest are drawn at full strength.
pub fn line_look(level: usize) -> (f64, f64) {
    const LOOKS: [(f64, f64); LEVELS] = [
        (0.02, 0.4),
        (0.06, 0.5),
        (0.18, 0.7),
        (0.45, 1.0),
        (1.0, 1.6),
    ];
    LOOKS[level.min(LEVELS - 1)]
}

/// The label size, as a fraction of the page's font size (the charts' tick labels' size).
const LABEL_EM: f64 = 0.8;

/// Draws the network on `canvas`, fitted to its displayed size, in the light or dark theme.
/// `activations`, when given, has one slice per column (inputs first) and shades each node by
/// its value relative to its column's largest magnitude.
pub fn draw(
    canvas: &HtmlCanvasElement,
    layers: &[LayerWeights<'_>],
    activations: Option<&[Vec<f64>]>,
    dark: bool,
) -> Result<(), JsValue> {
    let st = ChartStyle::fit(canvas, dark);
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")?
        .ok_or("the canvas has no 2d context")?
        .dyn_into()
        .map_err(|_| "not a 2d context")?;
    let (width, height) = (st.surface.width, st.surface.height);
    ctx.set_fill_style_str(&st.background());
    ctx.fill_rect(0.0, 0.0, width, height);
    let mut sizes: Vec<usize> = layers.iter().map(|l| l.inputs).collect();
    sizes.extend(layers.last().map(|l| l.outputs));
    let nodes = nodes_on(&st.surface, &sizes);
    // Faint levels first, so the strongest weights are drawn over the rest.
    let levels: Vec<[f64; LEVELS - 1]> = layers.iter().map(|l| thresholds(l.weights)).collect();
    for lvl in 0..LEVELS {
        for (c, layer) in layers.iter().enumerate() {
            for (sign, colour) in [(1.0, POSITIVE_RGB), (-1.0, NEGATIVE_RGB)] {
                let bucket = Bucket {
                    sign,
                    lvl,
                    thresholds: levels[c],
                    colour: for_theme(colour, dark),
                };
                stroke_bucket(&ctx, &st, layer, (&nodes[c], &nodes[c + 1]), &bucket);
            }
        }
    }
    draw_nodes(&ctx, &st, &nodes, activations)?;
    ctx.set_font(&st.font());
    ctx.set_fill_style_str(&st.ink(0.8));
    ctx.set_text_baseline("bottom");
    let last = nodes.len().saturating_sub(1);
    for (c, column) in nodes.iter().enumerate() {
        if let Some(&(x, _)) = column.first() {
            // The outer names line up with the canvas's edges so they are never cut off.
            let (align, x) = match c {
                0 => ("left", st.px(4.0)),
                c if c == last => ("right", width - st.px(4.0)),
                _ => ("center", x),
            };
            ctx.set_text_align(align);
            ctx.fill_text(
                &column_name(c, nodes.len(), column.len()),
                x,
                height - st.px(4.0),
            )?;
        }
    }
    Ok(())
}

/// A node's centre on the canvas.
type Node = (f64, f64);

/// The weights of one sign and one magnitude level, stroked as one path.
struct Bucket {
    sign: f64,
    lvl: usize,
    thresholds: [f64; LEVELS - 1],
    colour: Rgb,
}

fn stroke_bucket(
    ctx: &CanvasRenderingContext2d,
    st: &ChartStyle,
    layer: &LayerWeights<'_>,
    (from, to): (&[Node], &[Node]),
    bucket: &Bucket,
) {
    ctx.begin_path();
    let mut any = false;
    for (o, &(to_x, to_y)) in to.iter().enumerate().take(layer.outputs) {
        for (i, &(from_x, from_y)) in from.iter().enumerate().take(layer.inputs) {
            let w = layer
                .weights
                .get(o * layer.inputs + i)
                .copied()
                .unwrap_or(0.0);
            if w * bucket.sign > 0.0 && level(w.abs(), &bucket.thresholds) == bucket.lvl {
                ctx.move_to(from_x, from_y);
                ctx.line_to(to_x, to_y);
                any = true;
            }
        }
    }
    if any {
        let (alpha, width) = line_look(bucket.lvl);
        ctx.set_stroke_style_str(&rgba(bucket.colour, alpha));
        ctx.set_line_width(st.px(width));
        ctx.stroke();
    }
}

fn draw_nodes(
    ctx: &CanvasRenderingContext2d,
    st: &ChartStyle,
    nodes: &[Vec<(f64, f64)>],
    activations: Option<&[Vec<f64>]>,
) -> Result<(), JsValue> {
    // An idle node has the background's colour, a fully active one the text's.
    let mix = |shade: f64| {
        let channel = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * shade) as u8;
        let (bg, fg) = if st.dark {
            (st.bg, st.fg)
        } else {
            ((255, 255, 255), (0, 0, 0))
        };
        (
            channel(bg.0, fg.0),
            channel(bg.1, fg.1),
            channel(bg.2, fg.2),
        )
    };
    for (c, column) in nodes.iter().enumerate() {
        let values = activations.and_then(|a| a.get(c));
        let max_abs = values.map_or(0.0, |v| v.iter().fold(0.0f64, |m, x| m.max(x.abs())));
        // 5 CSS pixels, or less where the column is crowded (48 nodes on a phone), so nodes
        // never overlap.
        let gap = match column.as_slice() {
            [a, b, ..] => (b.1 - a.1).abs(),
            _ => f64::INFINITY,
        };
        let radius = st.px(5.0).min(0.42 * gap).max(st.px(1.5));
        for (k, &(x, y)) in column.iter().enumerate() {
            let shade = match values.and_then(|v| v.get(k)) {
                Some(v) if max_abs > 0.0 => (v.abs() / max_abs).min(1.0),
                _ => 0.0,
            };
            ctx.begin_path();
            ctx.arc(x, y, radius, 0.0, core::f64::consts::TAU)?;
            ctx.set_fill_style_str(&rgba(mix(shade), 1.0));
            ctx.fill();
            ctx.set_stroke_style_str(if st.dark { "#9aa5b1" } else { "#555" });
            ctx.set_line_width(st.px(1.0));
            ctx.stroke();
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_span_the_canvas_and_nodes_are_centred() {
        let nodes = node_positions(&[4, 24, 48, 2], 400.0, 300.0);
        assert_eq!(
            nodes.iter().map(Vec::len).collect::<Vec<_>>(),
            [4, 24, 48, 2]
        );
        assert_eq!(nodes[0][0].0, 16.0);
        assert_eq!(nodes[3][0].0, 384.0);
        let mid = (nodes[3][0].1 + nodes[3][1].1) / 2.0;
        assert!((mid - 150.0).abs() < 1e-9);
    }

    #[test]
    fn most_lines_are_faint_and_only_the_strongest_full() {
        let looks: Vec<(f64, f64)> = (0..LEVELS).map(line_look).collect();
        assert!(looks.windows(2).all(|w| w[0].0 < w[1].0 && w[0].1 < w[1].1));
        assert!(
            looks[0].0 < 0.05,
            "the weakest weights are hairlines: {looks:?}"
        );
        assert_eq!(line_look(99), line_look(LEVELS - 1));
        assert_eq!(looks[LEVELS - 1].0, 1.0);
    }

    #[test]
    fn nodes_leave_a_row_for_the_column_names_and_scale_with_the_canvas() {
        let surface = |scale: f64| Surface {
            width: 400.0 * scale,
            height: 300.0 * scale,
            scale,
            font_css: 16.0,
            family: "serif".into(),
            theme: None,
        };
        let one = nodes_on(&surface(1.0), &[4, 24, 48, 2]);
        let two = nodes_on(&surface(2.0), &[4, 24, 48, 2]);
        assert_eq!(two[2][7], (one[2][7].0 * 2.0, one[2][7].1 * 2.0));
        let lowest = one.iter().flatten().map(|p| p.1).fold(0.0, f64::max);
        assert!(lowest < 300.0 - 16.0 - 1.6 * 0.8 * 16.0 + 1e-9, "{lowest}");
    }

    #[test]
    fn levels_grow_with_magnitude_and_survive_bad_numbers() {
        // 1,000 distinct weights from -1 to 1: the 24 strongest at the top level, the next 48
        // one level down, ..., and the 640 weakest faintest.
        let weights: Vec<f64> = (0..1000)
            .map(|i| (f64::from(i) + 0.5) / 500.0 - 1.0)
            .collect();
        let t = thresholds(&weights);
        assert_eq!(level(0.0, &t), 0);
        assert_eq!(level(1.0, &t), LEVELS - 1);
        assert!(level(0.99, &t) > level(0.3, &t));
        let count = |l: usize| weights.iter().filter(|w| level(w.abs(), &t) == l).count();
        assert_eq!(
            (0..LEVELS).map(count).collect::<Vec<_>>(),
            [640, 192, 96, 48, 24]
        );
        assert_eq!(level(f64::NAN, &t), 0);
        let zero = thresholds(&[0.0; 10]);
        assert_eq!(level(0.0, &zero), 0, "an all-zero layer is all faint");
        assert_eq!(level(1.0, &thresholds(&[])), 0);
    }
}
