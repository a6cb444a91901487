//! The CliffWalking lesson's chart, after Sutton and Barto's Figure 6.4: the sum of rewards
//! per episode of each agent, averaged over its seeds and smoothed, as it grows.

use web_sys::HtmlCanvasElement;

use crate::draw::chart_style::{ChartResult, ChartStyle, Rgb};
use crate::draw::plot::{Frame, Linear, Mark, Plot, Scale};

/// Each agent's colour: Q-learning, SARSA, Expected SARSA (lifted for the dark theme).
pub const AGENT_RGB: [Rgb; 3] = [(0xc2, 0x41, 0x0c), (0x1f, 0x5f, 0x99), (0x6a, 0x4c, 0x93)];

/// The lowest sum drawn: the book's figure stops at -100, and early episodes (thousands of
/// steps of a learner that knows nothing) are drawn there.
pub const FLOOR: f64 = -100.0;

/// One line per agent: `(name, smoothed means)`, point `i` at episode `i + smoothing`.
pub fn draw_reward_sums(
    canvas: &HtmlCanvasElement,
    curves: &[(&'static str, Vec<f64>)],
    episodes: usize,
    smoothing: usize,
    dark: bool,
) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let caption = "Sum of rewards per episode, mean over the seeds";
    if curves.iter().all(|(_, points)| points.is_empty()) {
        return Plot::empty(canvas, &st, caption, "No episodes yet.");
    }
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption,
            x_desc: "episode",
            y_desc: "sum of rewards",
            x: Scale::Linear(Linear::counts(0.0, episodes.max(smoothing) as f64)),
            y: Linear::counts(FLOOR, 0.0),
            legend: curves
                .iter()
                .zip(AGENT_RGB)
                .map(|((name, _), rgb)| ((*name).to_string(), rgb, Mark::Line))
                .collect(),
        },
    )?;
    for ((_, points), rgb) in curves.iter().zip(AGENT_RGB) {
        let line: Vec<(f64, f64)> = points
            .iter()
            .enumerate()
            .map(|(i, &v)| ((i + smoothing) as f64, v.max(FLOOR)))
            .collect();
        plot.line(&line, rgb, 2.0)?;
    }
    Ok(())
}
