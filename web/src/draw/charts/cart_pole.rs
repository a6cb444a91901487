//! The CartPole lesson's chart: how long each of the random agent's episodes lasted, with
//! their running mean, against CartPole-v0's 200-step limit.

use web_sys::HtmlCanvasElement;

use super::dqn::{EPISODE_RGB, MEAN_RGB};
use crate::draw::chart_style::{ChartResult, ChartStyle};
use crate::draw::plot::{Frame, Linear, Mark, Plot, Scale};

/// One bar per finished episode (its length in steps, episodes numbered from 1) and the mean
/// of all of them so far.
pub fn draw_episode_lengths(
    canvas: &HtmlCanvasElement,
    lengths: &[u32],
    limit: u32,
    dark: bool,
) -> ChartResult {
    let st = ChartStyle::fit(canvas, dark);
    let caption = "Random agent: steps per episode";
    if lengths.is_empty() {
        return Plot::empty(canvas, &st, caption, "No episodes finished yet.");
    }
    let plot = Plot::draw(
        canvas,
        &st,
        Frame {
            caption,
            x_desc: "episode",
            y_desc: "steps",
            x: Scale::Linear(Linear::counts(0.0, lengths.len().max(20) as f64)),
            y: Linear::counts(0.0, f64::from(limit)),
            legend: vec![
                ("one episode".into(), EPISODE_RGB, Mark::Bar),
                ("mean so far".into(), MEAN_RGB, Mark::Line),
            ],
        },
    )?;
    plot.bars(
        lengths
            .iter()
            .enumerate()
            .map(|(e, &l)| ((e + 1) as f64, f64::from(l), EPISODE_RGB)),
        0.8,
    )?;
    let mut sum = 0.0;
    let mean: Vec<(f64, f64)> = lengths
        .iter()
        .enumerate()
        .map(|(e, &l)| {
            sum += f64::from(l);
            ((e + 1) as f64, sum / (e + 1) as f64)
        })
        .collect();
    plot.line(&mean, MEAN_RGB, 2.0)?;
    Ok(())
}
