//! The Q-learning lesson's charts: each episode's return with the 50-episode moving average
//! and value iteration's optimum; the 10-bucket goal counts as bars; and, over several seeds,
//! the mean moving average inside a one-deviation band.

use icepole_lessons::stats::{WINDOW, mean_band, moving_average};
use web_sys::HtmlCanvasElement;

use crate::draw::chart_style::{ChartResult, ChartStyle, Rgb};
use crate::draw::plot::{Frame, Linear, Mark, Plot, Scale};

/// Colour of single returns (dots).
pub const RETURN_RGB: Rgb = (0x7f, 0xa7, 0xd1);
/// Colour of the moving average and of the mean over seeds.
pub const AVERAGE_RGB: Rgb = (0x1f, 0x5f, 0x99);
/// Colour of value iteration's optimum.
pub const OPTIMUM_RGB: Rgb = (0xc2, 0x41, 0x0c);
/// Colour of the goal-count bars.
pub const BAR_RGB: Rgb = (0x2a, 0x9d, 0x8f);

/// The most points a series of the return chart draws; longer runs are thinned evenly.
const MAX_POINTS: usize = 1000;

/// A discounted return of FrozenLake lies between 0 and 1.
const RETURN_AXIS: Linear = Linear::values(0.0, 1.0);

/// An episode axis from 0 to `episodes`.
fn episode_axis(episodes: usize) -> Scale {
    Scale::Linear(Linear::counts(0.0, episodes.max(WINDOW) as f64))
}

/// Returns per episode (dots), their moving average, and the optimum as a horizontal line with
/// its legend (which says what the value is, and when it is only an estimate).
pub fn draw_returns(
    canvas: &HtmlCanvasElement,
    returns: &[f64],
    episodes: usize,
    optimum: Option<(f64, &str)>,
    dark: bool,
) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let caption = "Return per episode and its 50-episode moving average";
    if returns.is_empty() {
        return Plot::empty(canvas, &st, caption, "No episodes yet.");
    }
    let mut legend = vec![
        ("one episode".to_string(), RETURN_RGB, Mark::Dot),
        ("moving average (50)".to_string(), AVERAGE_RGB, Mark::Line),
    ];
    if let Some((_, text)) = optimum {
        legend.push((text.to_string(), OPTIMUM_RGB, Mark::Line));
    }
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption,
            x_desc: "episode",
            y_desc: "discounted return",
            x: episode_axis(episodes),
            y: RETURN_AXIS,
            legend,
        },
    )?;
    // At most about a thousand dots and line points, so long runs stay cheap to redraw.
    let stride = returns.len().div_ceil(MAX_POINTS).max(1);
    plot.dots(
        returns
            .iter()
            .enumerate()
            .step_by(stride)
            .filter(|(_, r)| **r > 0.0)
            .map(|(i, &r)| (i as f64, r)),
        RETURN_RGB,
        1.5,
    )?;
    if let Some((best, _)) = optimum {
        plot.hline(best, OPTIMUM_RGB, 2.0)?;
    }
    let line: Vec<(f64, f64)> = moving_average(returns, WINDOW)
        .iter()
        .enumerate()
        .step_by(stride)
        .map(|(i, &v)| ((i + WINDOW - 1) as f64, v))
        .collect();
    plot.line(&line, AVERAGE_RGB, 2.0)?;
    Ok(())
}

/// How many episodes of each tenth of the run reached the goal, as bars labelled 1 to 10,
/// on an axis fitted to the largest count (and never above the `bucket` size).
pub fn draw_goal_counts(
    canvas: &HtmlCanvasElement,
    counts: &[usize],
    bucket: usize,
    dark: bool,
) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let caption = format!("Goals reached per {bucket} episodes");
    if counts.is_empty() {
        return Plot::empty(canvas, &st, &caption, "No episodes yet.");
    }
    let most = counts.iter().copied().max().unwrap_or(0).max(1) as f64;
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption: &caption,
            x_desc: "tenth of the run",
            y_desc: "goals",
            x: Scale::Categories((1..=counts.len()).map(|i| i.to_string()).collect()),
            y: Linear::counts(0.0, most.min(bucket.max(1) as f64)),
            legend: Vec::new(),
        },
    )?;
    plot.bars(
        counts
            .iter()
            .enumerate()
            .map(|(i, &c)| (i as f64, c as f64, BAR_RGB)),
        0.7,
    )?;
    Ok(())
}

/// The mean of several seeds' moving averages (`averages`) inside a mean -/+ one deviation
/// band; with no seeds, the message `empty` in the dark or light theme.
pub fn draw_band(
    canvas: &HtmlCanvasElement,
    caption: &str,
    averages: &[Vec<f64>],
    optimum: Option<f64>,
    episodes: usize,
    dark: bool,
    empty: &str,
) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let len = averages.iter().map(Vec::len).min().unwrap_or(0);
    if len == 0 {
        return Plot::empty(canvas, &st, caption, empty);
    }
    // Thinned evenly before the band is worked out, as the return chart is: the charts redraw
    // as each run lands, and 100,000 episodes' points would cost a frame each time.
    let stride = len.div_ceil(MAX_POINTS).max(1);
    let thinned: Vec<Vec<f64>> = averages
        .iter()
        .map(|a| a[..len].iter().step_by(stride).copied().collect())
        .collect();
    let (mean, low, high) = mean_band(&thinned);
    let mut legend = vec![
        ("mean".to_string(), AVERAGE_RGB, Mark::Line),
        ("± one deviation".to_string(), AVERAGE_RGB, Mark::Area),
    ];
    if let Some(best) = optimum {
        legend.push((format!("optimum {best:.3}"), OPTIMUM_RGB, Mark::Line));
    }
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption,
            x_desc: "episode",
            y_desc: "moving average of return",
            x: episode_axis(episodes),
            y: RETURN_AXIS,
            legend,
        },
    )?;
    let points = |series: &[f64]| -> Vec<(f64, f64)> {
        let x = |i: usize| (i * stride + WINDOW - 1) as f64;
        series.iter().enumerate().map(|(i, &v)| (x(i), v)).collect()
    };
    plot.band(&points(&high), &points(&low), AVERAGE_RGB)?;
    if let Some(best) = optimum {
        plot.hline(best, OPTIMUM_RGB, 2.0)?;
    }
    let line = points(&mean);
    plot.line(&line, AVERAGE_RGB, 2.0)?;
    Ok(())
}
