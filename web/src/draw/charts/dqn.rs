//! The DQN lesson's charts: survival time per episode with its trailing-100 mean and the
//! 195-step line that counts as solved, the training loss, epsilon, the replay memory's fill,
//! and the bars of Q(s, .) for the state on screen. One linear function per chart; each
//! returns a `Result` so a failed draw is reported, not swallowed.

use icepole_lessons::stats::trailing_mean;
use web_sys::HtmlCanvasElement;

use crate::draw::chart_style::{ChartResult, ChartStyle, Rgb};
use crate::draw::plot::{Frame, Linear, Mark, Plot, Scale};

/// Survival time per episode, in grey.
pub const EPISODE_RGB: Rgb = (150, 150, 150);
/// The trailing-100 mean, in blue.
pub const MEAN_RGB: Rgb = (33, 102, 172);
/// The solved line (195 steps), in green.
pub const SOLVED_RGB: Rgb = (27, 120, 55);
/// The other series (loss, epsilon, replay fill), in purple.
pub const SERIES_RGB: Rgb = (118, 42, 131);

/// CartPole-v0 ends an episode after 200 steps, so survival is charted up to there at least.
const STEP_LIMIT: f64 = 200.0;

/// An axis of episodes `0..n` (one value per episode).
fn episodes(n: usize) -> Scale {
    Scale::Linear(Linear::counts(0.0, n.saturating_sub(1).max(1) as f64))
}

/// Survival time (steps) per episode, the trailing-100 mean and the `solved_at` line.
pub fn draw_survival(
    canvas: &HtmlCanvasElement,
    lengths: &[u32],
    solved_at: f64,
    dark: bool,
) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let caption = "Survival time per episode";
    if lengths.is_empty() {
        return Plot::empty(canvas, &st, caption, "No episodes yet: press Train.");
    }
    let top = f64::from(lengths.iter().copied().max().unwrap_or(0)).max(STEP_LIMIT);
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption,
            x_desc: "episode",
            y_desc: "steps",
            x: episodes(lengths.len()),
            y: Linear::counts(0.0, top),
            legend: vec![
                ("each episode".into(), EPISODE_RGB, Mark::Line),
                ("mean of the last 100".into(), MEAN_RGB, Mark::Line),
                (format!("solved: mean {solved_at}"), SOLVED_RGB, Mark::Line),
            ],
        },
    )?;
    let points: Vec<(f64, f64)> = lengths
        .iter()
        .enumerate()
        .map(|(e, &l)| (e as f64, f64::from(l)))
        .collect();
    plot.line(&points, EPISODE_RGB, 1.0)?;
    plot.hline(solved_at, SOLVED_RGB, 2.0)?;
    let mean: Vec<(f64, f64)> = trailing_mean(lengths, 100)
        .into_iter()
        .enumerate()
        .map(|(e, m)| (e as f64, m))
        .collect();
    plot.line(&mean, MEAN_RGB, 2.0)?;
    Ok(())
}

/// One value per episode as a line from 0 to `top` (or to the largest value when `None`);
/// an empty frame with `empty` written in it while no value is a number yet.
struct LineChart<'a> {
    caption: &'a str,
    y_desc: &'a str,
    top: Option<f64>,
    whole: bool,
    empty: &'a str,
}

fn draw_line(
    canvas: &HtmlCanvasElement,
    chart: &LineChart<'_>,
    values: &[f64],
    dark: bool,
) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let largest = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .reduce(f64::max);
    let Some(largest) = largest else {
        return Plot::empty(canvas, &st, chart.caption, chart.empty);
    };
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption: chart.caption,
            x_desc: "episode",
            y_desc: chart.y_desc,
            x: episodes(values.len()),
            y: Linear {
                whole: chart.whole,
                ..Linear::values(0.0, chart.top.unwrap_or(largest.max(1e-6)))
            },
            legend: Vec::new(),
        },
    )?;
    let points: Vec<(f64, f64)> = values
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .map(|(i, &v)| (i as f64, v))
        .collect();
    plot.line(&points, SERIES_RGB, 2.0)?;
    Ok(())
}

/// The mean training loss of each episode's updates.
pub fn draw_loss(canvas: &HtmlCanvasElement, losses: &[f64], dark: bool) -> ChartResult {
    let chart = LineChart {
        caption: "Loss (mean per episode)",
        y_desc: "loss",
        top: None,
        whole: false,
        empty: "No updates yet: training starts after the warm-up.",
    };
    draw_line(canvas, &chart, losses, dark)
}

/// Epsilon, the chance of a random action, at the start of each episode.
pub fn draw_epsilon(canvas: &HtmlCanvasElement, epsilons: &[f64], dark: bool) -> ChartResult {
    let chart = LineChart {
        caption: "Epsilon (exploration)",
        y_desc: "epsilon",
        top: Some(1.0),
        whole: false,
        empty: "No episodes yet.",
    };
    draw_line(canvas, &chart, epsilons, dark)
}

/// The replay memory's fill (transitions stored) at the end of each episode.
pub fn draw_replay_fill(
    canvas: &HtmlCanvasElement,
    fills: &[f64],
    capacity: f64,
    dark: bool,
) -> ChartResult {
    let chart = LineChart {
        caption: "Replay memory fill",
        y_desc: "transitions",
        top: Some(capacity.max(1.0)),
        whole: true,
        empty: "No episodes yet.",
    };
    draw_line(canvas, &chart, fills, dark)
}

/// One bar per action: the network's Q-values for the state on screen, the greedy action's
/// bar in the mean colour and the other in grey.
pub fn draw_q_bars(canvas: &HtmlCanvasElement, q: &[f64], dark: bool) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let finite = || q.iter().copied().filter(|v| v.is_finite());
    let high = finite().fold(0.0, f64::max);
    let low = finite().fold(0.0, f64::min);
    let best = finite().fold(f64::NEG_INFINITY, f64::max);
    // Short enough that both fit under a phone-width chart: a bar nobody can name teaches nothing.
    let names = ["left (0)", "right (1)"];
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption: "Q(s, a) for the state shown",
            x_desc: "",
            y_desc: "",
            x: Scale::Categories(
                (0..q.len())
                    .map(|a| names.get(a).map_or(format!("action {a}"), |n| (*n).into()))
                    .collect(),
            ),
            y: Linear::values(low, if high > low { high } else { low + 1.0 }),
            legend: Vec::new(),
        },
    )?;
    plot.bars(
        q.iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(a, &v)| {
                let colour = if v == best { MEAN_RGB } else { EPISODE_RGB };
                (a as f64, v, colour)
            }),
        0.6,
    )?;
    Ok(())
}
