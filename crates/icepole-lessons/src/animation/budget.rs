//! How much of a frame training may take. A 60 Hz frame lasts 16.7 ms and the browser needs
//! part of it to lay out and paint; the budget shrinks when a frame came late and grows back
//! slowly while frames are on time, so training takes what the machine can spare.

/// The budget stays between these (ms).
pub const BUDGET_RANGE_MS: (f64, f64) = (3.0, 14.0);
/// A frame interval above this (ms) counts as late.
pub const LATE_FRAME_MS: f64 = 18.5;
/// Training always gets at least this much of a frame, however long drawing took.
pub const MIN_WORK_MS: f64 = 1.0;

/// An adaptive per-frame work budget.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameBudget {
    budget_ms: f64,
    last_frame: Option<f64>,
}

impl Default for FrameBudget {
    fn default() -> Self {
        FrameBudget {
            budget_ms: 10.0,
            last_frame: None,
        }
    }
}

impl FrameBudget {
    /// Notes the frame at `timestamp` (ms): a late one shrinks the budget by a quarter, an
    /// on-time one grows it by 0.1 ms.
    pub fn frame(&mut self, timestamp: f64) {
        if let Some(last) = self.last_frame {
            let next = if timestamp - last > LATE_FRAME_MS {
                self.budget_ms * 0.75
            } else {
                self.budget_ms + 0.1
            };
            self.budget_ms = next.clamp(BUDGET_RANGE_MS.0, BUDGET_RANGE_MS.1);
        }
        self.last_frame = Some(timestamp);
    }

    /// The whole frame's budget now (ms).
    pub fn total_ms(&self) -> f64 {
        self.budget_ms
    }

    /// What is left for work after `spent_ms` of drawing, never less than `MIN_WORK_MS`.
    pub fn left_after(&self, spent_ms: f64) -> f64 {
        (self.budget_ms - spent_ms).max(MIN_WORK_MS)
    }
}

/// Runs `work` repeatedly until it returns `false` or `budget_ms` has passed by `now`, and
/// returns how many times it ran. Each call should be short (one or a few updates), since
/// the budget is only checked between calls.
pub fn run_for(budget_ms: f64, now: impl Fn() -> f64, mut work: impl FnMut() -> bool) -> u32 {
    let deadline = now() + budget_ms;
    let mut runs = 0;
    while now() < deadline {
        runs += 1;
        if !work() {
            break;
        }
    }
    runs
}

#[cfg(test)]
mod tests {
    use core::cell::Cell;

    use super::*;

    #[test]
    fn late_frames_shrink_the_budget_and_on_time_ones_grow_it_back_within_range() {
        let mut b = FrameBudget::default();
        b.frame(0.0);
        b.frame(40.0);
        assert_eq!(b.total_ms(), 7.5);
        for i in 0..1000 {
            b.frame(40.0 + 16.0 * f64::from(i + 1));
        }
        assert_eq!(b.total_ms(), BUDGET_RANGE_MS.1);
        for i in 0..100 {
            b.frame(1e6 + 100.0 * f64::from(i));
        }
        assert_eq!(b.total_ms(), BUDGET_RANGE_MS.0);
        assert_eq!(b.left_after(10.0), MIN_WORK_MS);
    }

    #[test]
    fn run_for_stops_at_the_budget_or_when_work_is_done() {
        let t = Cell::new(0.0);
        let runs = run_for(
            10.0,
            || t.get(),
            || {
                t.set(t.get() + 3.0);
                true
            },
        );
        assert_eq!(runs, 4);
        let mut left = 2;
        assert_eq!(
            run_for(
                10.0,
                || 0.0,
                || {
                    left -= 1;
                    left > 0
                }
            ),
            2
        );
    }
}
