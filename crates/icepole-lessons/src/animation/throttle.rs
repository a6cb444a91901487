//! At most one event per interval: how the lessons whose runs move on faster than a learner can
//! follow (a planner sweeping to the end, a race or seeds reporting from workers many times a
//! frame) redraw a few times a second instead of whenever something changed, and how a
//! worker's job sends its bulky parts (a Q-table, a network's weights) a few times a second.

/// When the event last happened, and the least time between two.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Throttle {
    interval_ms: f64,
    last_at: Option<f64>,
}

impl Throttle {
    /// A throttle that lets an event through once `interval_ms` have passed since the last.
    pub const fn new(interval_ms: f64) -> Throttle {
        Throttle {
            interval_ms,
            last_at: None,
        }
    }

    /// Whether an event at `now` (ms) would come `interval_ms` or more after the last one, or
    /// be the first.
    pub fn ready(&self, now: f64) -> bool {
        self.last_at.is_none_or(|at| now - at >= self.interval_ms)
    }

    /// Notes an event at `now` (ms).
    pub fn note(&mut self, now: f64) {
        self.last_at = Some(now);
    }

    /// Whether the event happens at `now`: when [`ready`](Self::ready), or always when
    /// `forced` (the run stopped, say). An event let through is noted.
    pub fn take(&mut self, now: f64, forced: bool) -> bool {
        let due = forced || self.ready(now);
        if due {
            self.note(now);
        }
        due
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_drawing_passes_then_one_per_interval_unless_forced() {
        let mut t = Throttle::new(100.0);
        assert!(t.take(5.0, false), "the first");
        assert!(!t.take(50.0, false));
        assert!(!t.ready(104.9));
        assert!(t.ready(105.0), "ready notes nothing");
        assert!(t.take(105.0, false));
        assert!(t.take(106.0, true), "forced");
        assert!(
            !t.take(205.0, false),
            "the interval counts from the forced event"
        );
        let per_second = (0..60).filter(|&f| t.take(1000.0 + f64::from(f) * 16.7, false));
        assert_eq!(per_second.count(), 10, "ten a second at 60 Hz");
    }
}
