//! Axis ranges and ticks as plotting libraries choose them (d3's `ticks`, matplotlib's
//! `MaxNLocator`): a step of 1, 2, 2.5 or 5 times a power of ten, a range that starts and ends
//! on a tick, whole-number ticks on an axis that counts something, and labels with only the
//! decimals the step needs. Pure, so it is tested natively.

/// The multiples of a power of ten a tick step may be, smallest first.
const NICE: [f64; 4] = [1.0, 2.0, 2.5, 5.0];

/// One axis: its range, from tick to tick, and the step between ticks.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The lowest value shown (a tick).
    pub min: f64,
    /// The highest value shown (a tick).
    pub max: f64,
    /// The distance between ticks.
    pub step: f64,
}

/// The smallest nice step that splits `span` into at most `max_ticks - 1` intervals; whole
/// numbers only (1, 2, 5, 10, 20, 25, ...) when `whole`.
pub fn nice_step(span: f64, max_ticks: usize, whole: bool) -> f64 {
    let intervals = max_ticks.max(2) - 1;
    let span = if span.is_finite() && span > 0.0 {
        span
    } else {
        1.0
    };
    let raw = span / intervals as f64;
    let mut power = libm::pow(10.0, libm::log10(raw).floor());
    loop {
        for m in NICE {
            let step = m * power;
            let is_whole = (step - step.round()).abs() < 1e-9 && step >= 1.0;
            if step >= raw * (1.0 - 1e-9) && (!whole || is_whole) {
                return step;
            }
        }
        power *= 10.0;
    }
}

impl Axis {
    /// A range from tick to tick that covers `lo..hi` with at most `max_ticks` ticks (at
    /// least 2); whole-number ticks when `whole`. An empty or bad range becomes `lo..lo + 1`.
    pub fn fit(lo: f64, hi: f64, max_ticks: usize, whole: bool) -> Axis {
        let lo = if lo.is_finite() { lo } else { 0.0 };
        let hi = if hi.is_finite() && hi > lo {
            hi
        } else {
            lo + 1.0
        };
        let mut step = nice_step(hi - lo, max_ticks, whole);
        loop {
            let min = (lo / step + 1e-9).floor() * step;
            let max = (hi / step - 1e-9).ceil() * step;
            let axis = Axis { min, max, step };
            // Rounding both ends outwards can add a tick at each end; then take the next step.
            if axis.ticks().len() <= max_ticks.max(2) {
                return axis;
            }
            step = nice_step(step * (1.0 + 1e-6), 2, whole);
        }
    }

    /// Categories `0..n` as an axis: one tick at the centre of each, half a step of room at
    /// both ends (for bar charts whose bars sit on the ticks).
    pub fn categories(n: usize) -> Axis {
        Axis {
            min: -0.5,
            max: n.max(1) as f64 - 0.5,
            step: 1.0,
        }
    }

    /// The tick values, from the first tick at or above `min` to `max`.
    pub fn ticks(&self) -> Vec<f64> {
        let first = (self.min / self.step - 1e-9).ceil();
        let last = (self.max / self.step + 1e-9).floor();
        let n = (last - first).max(-1.0) as i64 + 1;
        (0..n.clamp(0, 1000))
            .map(|i| (first + i as f64) * self.step)
            .collect()
    }

    /// Where `v` falls between `min` (0) and `max` (1).
    pub fn fraction(&self, v: f64) -> f64 {
        (v - self.min) / (self.max - self.min).max(1e-12)
    }

    /// A tick's label: as many decimals as the step needs, "20k" for thousands once the axis
    /// reaches ten thousand, never "-0".
    pub fn label(&self, v: f64) -> String {
        let v = if v.abs() < self.step * 1e-6 { 0.0 } else { v };
        let thousands = self.step >= 1000.0 && (self.step / 1000.0).fract() == 0.0;
        if thousands && self.max.abs().max(self.min.abs()) >= 10_000.0 && v != 0.0 {
            return format!("{}k", (v / 1000.0).round());
        }
        format!("{v:.*}", decimals(self.step))
    }
}

/// The decimals a step needs to be written exactly (0.25 needs 2, 20 needs none).
pub fn decimals(step: f64) -> usize {
    (0..6)
        .find(|&d| {
            let scaled = step * libm::pow(10.0, d as f64);
            (scaled - scaled.round()).abs() < 1e-6 * scaled.abs().max(1.0)
        })
        .unwrap_or(6)
}

/// Every how many categories a label fits: labels `widest` pixels wide, categories `spacing`
/// pixels apart, and a gap of `gap` pixels between neighbouring labels.
pub fn label_stride(widest: f64, spacing: f64, gap: f64) -> usize {
    if spacing <= 0.0 {
        return 1;
    }
    ((widest + gap) / spacing).ceil().max(1.0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(axis: &Axis) -> Vec<String> {
        axis.ticks().iter().map(|&v| axis.label(v)).collect()
    }

    #[test]
    fn steps_are_one_two_two_and_a_half_or_five_times_a_power_of_ten() {
        assert_eq!(nice_step(2000.0, 6, true), 500.0);
        assert_eq!(nice_step(1.0, 6, false), 0.2);
        assert_eq!(nice_step(1.0, 5, false), 0.25);
        assert_eq!(nice_step(100_000.0, 6, false), 20_000.0);
        assert_eq!(nice_step(0.003, 4, false), 0.001);
    }

    #[test]
    fn counting_axes_get_whole_number_ticks() {
        // Two episodes on a wide chart would want 0.25 steps; a count never does.
        assert_eq!(nice_step(2.0, 10, true), 1.0);
        assert_eq!(labels(&Axis::fit(0.0, 2.0, 10, true)), ["0", "1", "2"]);
        assert_eq!(
            labels(&Axis::fit(0.0, 100.0, 6, true)),
            ["0", "20", "40", "60", "80", "100"]
        );
    }

    #[test]
    fn the_range_ends_on_ticks_just_above_the_data() {
        // The goal chart's bars of 58 get an axis to 60, not to the bucket's 200.
        let goals = Axis::fit(0.0, 58.0, 6, true);
        assert_eq!((goals.min, goals.max), (0.0, 60.0));
        assert_eq!(goals.ticks().len(), 4);
        let returns = Axis::fit(0.0, 1.0, 6, false);
        assert_eq!(labels(&returns), ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
    }

    #[test]
    fn never_more_ticks_than_asked_for() {
        for hi in [1.0, 7.0, 9.0, 13.0, 58.0, 199.0, 1234.0, 0.37, 5e4] {
            for max in 2..12 {
                let axis = Axis::fit(0.0, hi, max, false);
                assert!(axis.ticks().len() <= max, "{hi} {max}: {axis:?}");
                assert!(axis.max >= hi && axis.min <= 0.0, "{hi} {max}: {axis:?}");
            }
        }
        let bad = Axis::fit(f64::NAN, f64::INFINITY, 5, false);
        assert_eq!((bad.min, bad.max), (0.0, 1.0));
    }

    #[test]
    fn large_axes_read_in_thousands_and_small_ones_keep_their_decimals() {
        let replay = Axis::fit(0.0, 100_000.0, 6, true);
        assert_eq!(labels(&replay), ["0", "20k", "40k", "60k", "80k", "100k"]);
        let loss = Axis::fit(0.0, 0.03, 4, false);
        assert_eq!(labels(&loss), ["0.00", "0.01", "0.02", "0.03"]);
        let below = Axis::fit(-0.5, 0.5, 3, false);
        assert_eq!(labels(&below), ["-0.5", "0.0", "0.5"]);
        assert_eq!(decimals(0.25), 2);
        assert_eq!(decimals(50.0), 0);
    }

    #[test]
    fn categories_put_ticks_at_the_centre_of_each_bar() {
        let tenths = Axis::categories(10);
        assert_eq!(tenths.ticks(), (0..10).map(f64::from).collect::<Vec<_>>());
        assert_eq!(tenths.fraction(-0.5), 0.0);
        assert_eq!(tenths.fraction(9.5), 1.0);
        assert_eq!(label_stride(20.0, 30.0, 8.0), 1);
        assert_eq!(label_stride(40.0, 30.0, 8.0), 2);
    }
}
