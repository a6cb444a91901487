//! The CliffWalking lesson's chart, after Sutton and Barto's Figure 6.4: the sum of rewards
//! per episode of each agent, averaged over its seeds and smoothed, as it grows.

use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::draw::chart_style::{ChartResult, ChartStyle, area};

/// Each agent's colour in the light and the dark theme: Q-learning, SARSA, Expected SARSA.
pub const AGENT_RGB: [(RGBColor, RGBColor); 3] = [
    (RGBColor(0xc2, 0x41, 0x0c), RGBColor(0xff, 0x8a, 0x5c)),
    (RGBColor(0x1f, 0x5f, 0x99), RGBColor(0x79, 0xb8, 0xff)),
    (RGBColor(0x6a, 0x4c, 0x93), RGBColor(0xc3, 0xa6, 0xff)),
];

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
    let st = ChartStyle::new(dark, canvas.width());
    let (bg, fg) = (st.bg, st.fg);
    let root = area(canvas, &st)?;
    let mut chart = ChartBuilder::on(&root)
        .margin(10)
        .x_label_area_size(st.x_label_area())
        .y_label_area_size(st.y_label_area())
        .caption("Sum of rewards per episode, mean over the seeds", st.font())
        .build_cartesian_2d(0.0..episodes.max(smoothing) as f64, FLOOR..0.0)?;
    chart
        .configure_mesh()
        .x_desc("episode")
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_desc("sum of rewards")
        .y_label_formatter(&|y| format!("{y:.0}"))
        .label_style(st.font())
        .axis_style(fg)
        .light_line_style(fg.mix(0.08))
        .bold_line_style(fg.mix(0.2))
        .draw()?;
    for ((name, points), (light, dark_rgb)) in curves.iter().zip(AGENT_RGB) {
        let colour = if dark { dark_rgb } else { light };
        let line: Vec<(f64, f64)> = points
            .iter()
            .enumerate()
            .map(|(i, &v)| ((i + smoothing) as f64, v.max(FLOOR)))
            .collect();
        chart
            .draw_series(std::iter::once(PathElement::new(
                line,
                colour.stroke_width(2),
            )))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerMiddle)
        .label_font(st.font())
        .background_style(bg.mix(0.85))
        .border_style(fg.mix(0.3))
        .draw()?;
    root.present()?;
    Ok(())
}
