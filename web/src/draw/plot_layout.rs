//! How a chart's frame is laid out, from the text it holds: what the axes show, the
//! caption's lines, the legend's rows, and the x axis's ticks thinned until their labels fit.
//! Text is measured by the caller (in the canvas's font), so the layout is pure and tested
//! natively; [`super::plot`] draws it.

use super::axis::{Axis, label_stride};
use super::chart_style::Rgb;

/// How wide a text is, in canvas pixels, in the font the caller has set.
pub type Measure<'a> = &'a dyn Fn(&str) -> f64;

/// Numbers from `lo` to `hi` on an axis; whole-number ticks when `whole` (the axis counts
/// something: episodes, steps, goals).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linear {
    /// The lowest value to show.
    pub lo: f64,
    /// The highest value to show.
    pub hi: f64,
    /// Whether ticks must be whole numbers.
    pub whole: bool,
    /// Whether the values are base-10 logarithms, labelled as the powers of ten they stand
    /// for (a log scale drawn on a plain axis).
    pub log10: bool,
}

impl Linear {
    /// Values from `lo` to `hi`, ticks wherever they read best.
    pub const fn values(lo: f64, hi: f64) -> Linear {
        Linear {
            lo,
            hi,
            whole: false,
            log10: false,
        }
    }

    /// Counts from `lo` to `hi`: whole-number ticks only.
    pub const fn counts(lo: f64, hi: f64) -> Linear {
        Linear {
            whole: true,
            ..Linear::values(lo, hi)
        }
    }

    /// The base-10 logarithms of values from `10^lo` to `10^hi`: a tick at each power of ten
    /// (or every second, fifth, ... when there are many), labelled `1e-3`.
    pub const fn log10(lo: f64, hi: f64) -> Linear {
        Linear {
            log10: true,
            ..Linear::counts(lo, hi)
        }
    }

    /// The label of the tick at `v` on `axis`, fitted to this range.
    pub fn label(&self, axis: &Axis, v: f64) -> String {
        match (self.log10, v.round()) {
            (false, _) => axis.label(v),
            (true, 0.0) => "1".into(),
            (true, 1.0) => "10".into(),
            (true, p) => format!("1e{p}"),
        }
    }
}

/// What the x axis shows.
#[derive(Debug, Clone)]
pub enum Scale {
    /// Numbers.
    Linear(Linear),
    /// One named slot per category, labelled at its centre.
    Categories(Vec<String>),
}

/// How a legend entry shows its series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mark {
    /// A short line.
    Line,
    /// A dot.
    Dot,
    /// A filled square.
    Bar,
    /// A filled square, as faint as a band of the plot.
    Area,
}

/// A chart's frame: its words and its axes.
#[derive(Debug, Clone)]
pub struct Frame<'a> {
    /// The caption above the chart.
    pub caption: &'a str,
    /// What the x axis measures.
    pub x_desc: &'a str,
    /// What the y axis measures.
    pub y_desc: &'a str,
    /// The x axis.
    pub x: Scale,
    /// The y axis.
    pub y: Linear,
    /// The legend: one entry per series.
    pub legend: Vec<(String, Rgb, Mark)>,
}

/// The room above the plot: the caption and the legend's rows.
pub struct Header {
    /// The legend's rows: label, colour, mark and the entry's width.
    pub rows: Vec<Vec<(String, Rgb, Mark, f64)>>,
    /// The rows' height.
    pub height: f64,
}

/// `text` broken into lines no wider than `room` (a long caption on a phone), at spaces; a
/// single word wider than `room` gets a line of its own.
pub fn wrap(measure: Measure<'_>, text: &str, room: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if measure(&format!("{line} {word}")) <= room => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// The legend's entries flowed into centred rows no wider than `room`.
pub fn legend_rows(
    measure: Measure<'_>,
    legend: &[(String, Rgb, Mark)],
    room: f64,
    f: f64,
) -> Header {
    let mut rows: Vec<Vec<(String, Rgb, Mark, f64)>> = Vec::new();
    let mut used = f64::INFINITY;
    for (label, rgb, mark) in legend {
        let width = 1.8 * f + measure(label) + f;
        if used + width > room {
            rows.push(Vec::new());
            used = 0.0;
        }
        used += width;
        if let Some(row) = rows.last_mut() {
            row.push((label.clone(), *rgb, *mark, width));
        }
    }
    let height = rows.len() as f64 * 1.5 * f;
    Header { rows, height }
}

/// The x axis fitted to a plot from `left` to near `w` (`f` is the label size): its labels (every `stride`-th category when
/// category names would collide) and the plot's right edge, leaving room for half the last
/// label so it is not clipped.
pub fn x_axis(
    measure: Measure<'_>,
    scale: &Scale,
    left: f64,
    w: f64,
    pad: f64,
    f: f64,
) -> (Axis, Vec<(f64, String)>, f64) {
    match scale {
        Scale::Categories(names) => {
            let right = w - pad;
            let axis = Axis::categories(names.len());
            let widest = names.iter().map(|n| measure(n)).fold(0.0, f64::max);
            let spacing = (right - left) / names.len().max(1) as f64;
            let stride = label_stride(widest, spacing, f);
            let labels = names
                .iter()
                .enumerate()
                .filter(|(i, _)| i % stride == 0)
                .map(|(i, n)| (i as f64, n.clone()))
                .collect();
            (axis, labels, right)
        }
        Scale::Linear(range) => {
            let mut max_ticks = 11;
            loop {
                let axis = Axis::fit(range.lo, range.hi, max_ticks, range.whole);
                let labels: Vec<(f64, String)> = axis
                    .ticks()
                    .into_iter()
                    .map(|v| (v, range.label(&axis, v)))
                    .collect();
                let widths: Vec<f64> = labels.iter().map(|(_, t)| measure(t)).collect();
                let last = widths.last().copied().unwrap_or(0.0);
                let right = (w - pad.max(last / 2.0 + 0.3 * f)).round();
                let spacing = (right - left) / (labels.len().max(2) - 1) as f64;
                let widest = widths.iter().copied().fold(0.0, f64::max);
                if max_ticks == 2 || widest + 1.2 * f <= spacing {
                    return (axis, labels, right);
                }
                max_ticks = (labels.len() - 1).clamp(2, max_ticks - 1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Text 0.6 of a 16 px font per character, as a stand-in for the canvas's measure.
    fn measure(text: &str) -> f64 {
        text.chars().count() as f64 * 9.6
    }

    #[test]
    fn a_long_caption_wraps_at_spaces() {
        let lines = wrap(
            &measure,
            "Return per episode and its 50-episode moving average",
            300.0,
        );
        assert_eq!(
            lines,
            ["Return per episode and its", "50-episode moving average"]
        );
        assert!(lines.iter().all(|l| measure(l) <= 300.0));
        assert_eq!(wrap(&measure, "short", 300.0), ["short"]);
    }

    #[test]
    fn episode_labels_never_collide_and_the_last_is_not_clipped() {
        let scale = Scale::Linear(Linear::counts(0.0, 2000.0));
        for width in [300.0, 500.0, 900.0, 2000.0] {
            let (axis, labels, right) = x_axis(&measure, &scale, 50.0, width, 8.0, 16.0);
            let last = labels.last().unwrap();
            assert_eq!(last.1, "2000", "{width}: the axis ends at 2000");
            // Half of "2000" fits between the last tick and the canvas's edge.
            assert!(right + measure(&last.1) / 2.0 <= width, "{width}: {right}");
            let spacing = (right - 50.0) / (labels.len() - 1) as f64;
            assert!(spacing >= measure("2000") + 16.0, "{width}: {labels:?}");
            assert!(
                labels
                    .iter()
                    .all(|(v, t)| t == &axis.label(*v) && v.fract() == 0.0)
            );
        }
        let (_, narrow, _) = x_axis(&measure, &scale, 50.0, 300.0, 8.0, 16.0);
        let (_, wide, _) = x_axis(&measure, &scale, 50.0, 2000.0, 8.0, 16.0);
        assert!(
            narrow.len() < wide.len(),
            "fewer ticks where there is less room"
        );
    }

    #[test]
    fn a_log_axis_reads_in_powers_of_ten() {
        let range = Linear::log10(-12.0, 0.0);
        let axis = Axis::fit(range.lo, range.hi, 9, range.whole);
        let labels: Vec<String> = axis
            .ticks()
            .iter()
            .map(|&v| range.label(&axis, v))
            .collect();
        assert_eq!(
            labels,
            ["1e-12", "1e-10", "1e-8", "1e-6", "1e-4", "1e-2", "1"]
        );
        let one = Axis::fit(-1.0, 1.0, 3, true);
        assert_eq!(range.label(&one, 1.0), "10");
        let halves = Axis::fit(0.0, 1.0, 3, false);
        assert_eq!(Linear::values(0.0, 1.0).label(&halves, 0.5), "0.5");
    }

    #[test]
    fn crowded_category_names_show_every_other_one() {
        let tenths = Scale::Categories((1..=10).map(|i| i.to_string()).collect());
        let (_, roomy, _) = x_axis(&measure, &tenths, 40.0, 800.0, 8.0, 16.0);
        assert_eq!(roomy.len(), 10);
        let (_, tight, _) = x_axis(&measure, &tenths, 40.0, 300.0, 8.0, 16.0);
        let shown: Vec<&str> = tight.iter().map(|(_, t)| t.as_str()).collect();
        assert_eq!(shown, ["1", "3", "5", "7", "9"]);
        assert!(
            tight.iter().all(|(v, _)| v.fract() == 0.0),
            "labels centred on the bars"
        );
    }

    #[test]
    fn legend_entries_flow_into_rows() {
        let legend: Vec<(String, Rgb, Mark)> = ["each episode", "mean of the last 100", "solved"]
            .into_iter()
            .map(|l| (l.to_string(), (0, 0, 0), Mark::Line))
            .collect();
        assert_eq!(legend_rows(&measure, &legend, 1000.0, 16.0).rows.len(), 1);
        let narrow = legend_rows(&measure, &legend, 400.0, 16.0);
        assert_eq!(narrow.rows.len(), 2);
        assert_eq!(narrow.height, 2.0 * 1.5 * 16.0);
        assert_eq!(legend_rows(&measure, &[], 400.0, 16.0).height, 0.0);
    }
}
