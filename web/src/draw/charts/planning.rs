//! The planning lesson's chart: the largest change of any value in each sweep, on a log
//! scale (drawn as `log10` on a plain axis labelled in powers of ten), the convergence
//! threshold, and policy iteration's improvements as vertical marks, the last one (the policy
//! stable) in its own colour.

use icepole_lessons::planning::view::DeltaChart;
use web_sys::HtmlCanvasElement;

use crate::draw::chart_style::{ChartResult, ChartStyle, Rgb};
use crate::draw::plot::{Frame, Linear, Mark, Plot, Scale};

/// The line of largest changes.
pub const DELTA_RGB: Rgb = (0x1f, 0x5f, 0x99);
/// The convergence threshold.
pub const THRESHOLD_RGB: Rgb = (0x70, 0x70, 0x70);
/// An improvement that changed the policy.
pub const IMPROVED_RGB: Rgb = (0xb4, 0x53, 0x09);
/// The improvement that changed nothing: the policy is stable.
pub const STABLE_RGB: Rgb = (0x15, 0x80, 0x3d);

/// The most points the line draws; longer histories are thinned evenly.
const MAX_POINTS: usize = 1000;

/// The chart of `data`.
pub fn draw_deltas(canvas: &HtmlCanvasElement, data: &DeltaChart, dark: bool) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let caption = "Largest change of any value, per sweep";
    if data.points.is_empty() {
        return Plot::empty(canvas, &st, caption, "No sweeps yet.");
    }
    let last = data.points.last().map_or(0.0, |p| p.0);
    let lows = data
        .points
        .iter()
        .map(|p| p.1)
        .fold(data.tolerance, f64::min);
    let highs = data.points.iter().map(|p| p.1).fold(lows + 1.0, f64::max);
    let mut legend = vec![
        ("largest change".to_string(), DELTA_RGB, Mark::Line),
        ("threshold".to_string(), THRESHOLD_RGB, Mark::Line),
    ];
    if !data.improvements.is_empty() {
        legend.push(("policy improved".to_string(), IMPROVED_RGB, Mark::Line));
        legend.push(("policy stable".to_string(), STABLE_RGB, Mark::Line));
    }
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption,
            x_desc: "sweep",
            y_desc: "largest change (log scale)",
            x: Scale::Linear(Linear::counts(0.0, last.max(1.0))),
            y: Linear::log10(lows.floor(), highs.ceil()),
            legend,
        },
    )?;
    plot.hline(data.tolerance, THRESHOLD_RGB, 1.0)?;
    for &(x, stable) in &data.improvements {
        let colour = if stable { STABLE_RGB } else { IMPROVED_RGB };
        plot.line(&[(x, plot.y.min), (x, plot.y.max)], colour, 2.0)?;
    }
    let stride = data.points.len().div_ceil(MAX_POINTS).max(1);
    let mut line: Vec<(f64, f64)> = data.points.iter().step_by(stride).copied().collect();
    if let Some(&end) = data.points.last()
        && line.last() != Some(&end)
    {
        line.push(end);
    }
    plot.line(&line, DELTA_RGB, 2.0)
}
