//! The planning lesson's chart: the largest change of any value in each sweep, on a log
//! scale (drawn as `log10` on a plain axis labelled in powers of ten), the convergence
//! threshold, and policy iteration's improvements as vertical marks, the last one (the policy
//! stable) in its own colour.

use icepole_lessons::planning::view::DeltaChart;
use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::draw::chart_style::{ChartResult, ChartStyle, area};

/// The line of largest changes, light and dark theme.
pub const DELTA_RGB: (RGBColor, RGBColor) =
    (RGBColor(0x1f, 0x5f, 0x99), RGBColor(0x79, 0xb8, 0xff));
/// An improvement that changed the policy.
pub const IMPROVED_RGB: RGBColor = RGBColor(0xb4, 0x53, 0x09);
/// The improvement that changed nothing: the policy is stable.
pub const STABLE_RGB: RGBColor = RGBColor(0x15, 0x80, 0x3d);

/// The most points the line draws; longer histories are thinned evenly.
const MAX_POINTS: usize = 1000;

/// The chart of `data`.
pub fn draw_deltas(canvas: &HtmlCanvasElement, data: &DeltaChart, dark: bool) -> ChartResult {
    let st = ChartStyle::new(dark, canvas.width());
    let (bg, fg) = (st.bg, st.fg);
    let root = area(canvas, &st)?;
    let last = data.points.last().map_or(0.0, |p| p.0);
    // Two fifths more room than the sweeps so far: the line never reaches the legend's corner.
    let x_max = (last * 1.4).max(10.0);
    let lows = data
        .points
        .iter()
        .map(|p| p.1)
        .fold(data.tolerance, f64::min);
    let highs = data.points.iter().map(|p| p.1).fold(0.0, f64::max);
    let (y_min, y_max) = (lows.floor() - 0.5, highs.ceil() + 0.5);
    let mut chart = ChartBuilder::on(&root)
        .margin(10)
        .x_label_area_size(st.x_label_area())
        // Room for labels such as 1e-12 beside the axis name.
        .y_label_area_size(st.y_label_area() + st.font_px)
        .caption("Largest change of any value, per sweep", st.font())
        .build_cartesian_2d(0.0..x_max, y_min..y_max)?;
    chart
        .configure_mesh()
        .x_desc("sweep")
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_desc("largest change (log scale)")
        .y_label_formatter(&|y| format!("1e{y:.0}"))
        .label_style(st.font())
        .axis_style(fg)
        .light_line_style(fg.mix(0.08))
        .bold_line_style(fg.mix(0.2))
        .draw()?;
    let threshold = vec![(0.0, data.tolerance), (x_max, data.tolerance)];
    chart
        .draw_series(std::iter::once(PathElement::new(
            threshold,
            fg.mix(0.5).stroke_width(1),
        )))?
        .label("threshold")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], fg.mix(0.5).stroke_width(1)));
    for &(x, stable) in &data.improvements {
        let colour = if stable { STABLE_RGB } else { IMPROVED_RGB };
        let mark = vec![(x, y_min), (x, y_max)];
        chart.draw_series(std::iter::once(PathElement::new(
            mark,
            colour.stroke_width(2),
        )))?;
    }
    let stride = data.points.len().div_ceil(MAX_POINTS).max(1);
    let mut line: Vec<(f64, f64)> = data.points.iter().step_by(stride).copied().collect();
    if let Some(&end) = data.points.last()
        && line.last() != Some(&end)
    {
        line.push(end);
    }
    let colour = if dark { DELTA_RGB.1 } else { DELTA_RGB.0 };
    chart
        .draw_series(std::iter::once(PathElement::new(
            line,
            colour.stroke_width(2),
        )))?
        .label("largest change")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2)));
    if !data.improvements.is_empty() {
        // Legend entries for the marks, drawn off the plot.
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
            .label("policy improved")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 16, y)], IMPROVED_RGB.stroke_width(2)));
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
            .label("policy stable")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 16, y)], STABLE_RGB.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font(st.font())
        .background_style(bg.mix(0.85))
        .border_style(fg.mix(0.3))
        .draw()?;
    root.present()?;
    Ok(())
}
