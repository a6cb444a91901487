//! When an animation that steps at a chosen speed is due for a drawing: each step, while a frame
//! at 60 Hz shows at most one, and at most every other frame above that, where each drawing
//! shows several steps anyway. Without a GPU each drawing costs the compositor a redraw of the
//! whole window, so drawing seventeen steps a frame every frame bought nothing a learner sees.

use super::Throttle;

/// Steps per second up to which every step is drawn: one a frame at 60 Hz.
pub const DRAW_EACH_STEP_UP_TO: f64 = 60.0;
/// The least time between two drawings above [`DRAW_EACH_STEP_UP_TO`] (ms): every other frame
/// at 60 Hz.
pub const MANY_STEPS_REDRAW_MS: f64 = 30.0;

/// The step count the last drawing showed, when it was drawn, and the rule for the next.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawPace {
    throttle: Throttle,
    /// The step count (of a run, of a random walk) the last drawing showed.
    shown: Option<u64>,
}

impl Default for DrawPace {
    fn default() -> Self {
        DrawPace {
            throttle: Throttle::new(MANY_STEPS_REDRAW_MS),
            shown: None,
        }
    }
}

impl DrawPace {
    /// Whether the frame at `timestamp` (ms) draws an animation at `per_second` steps a second
    /// that has taken `steps` steps so far: when that count moved on since the last drawing, at
    /// once up to [`DRAW_EACH_STEP_UP_TO`], else once [`MANY_STEPS_REDRAW_MS`] have passed; and
    /// always when `forced` (a chart due, the end). A frame that moved nothing draws nothing.
    pub fn due(&mut self, timestamp: f64, per_second: f64, steps: u64, forced: bool) -> bool {
        let moved_on = self.shown != Some(steps);
        let due = forced
            || (moved_on && (per_second <= DRAW_EACH_STEP_UP_TO || self.throttle.ready(timestamp)));
        if due {
            self.throttle.note(timestamp);
            self.shown = Some(steps);
        }
        due
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_step_up_to_sixty_a_second_then_every_other_frame() {
        let frame = |f: u32| f64::from(f) * 1000.0 / 60.0;
        let mut slow = DrawPace::default();
        assert!((0..60).all(|f| slow.due(frame(f), 60.0, f.into(), false)));
        let mut fast = DrawPace::default();
        let drawn = (0..60)
            .filter(|&f| fast.due(frame(f), 1000.0, u64::from(f) * 17, false))
            .count();
        assert_eq!(drawn, 30);
        let mut idle = DrawPace::default();
        assert!(
            idle.due(0.0, 10.0, 0, false),
            "the first frame shows the start"
        );
        assert!(!idle.due(20.0, 10.0, 0, false), "nothing moved");
        assert!(idle.due(21.0, 1000.0, 0, true), "forced");
        assert!(
            !idle.due(22.0, 1000.0, 5, false),
            "too soon after the forced drawing"
        );
        assert!(idle.due(51.0, 1000.0, 5, false), "30 ms later");
    }
}
