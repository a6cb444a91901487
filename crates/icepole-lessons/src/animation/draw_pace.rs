//! When an animation that steps at a chosen speed is due for a drawing: each step, while a frame
//! at 60 Hz shows at most one, and at most every other frame above that, where each drawing
//! shows several steps anyway. Without a GPU each drawing costs the compositor a redraw of the
//! whole window, so drawing seventeen steps a frame every frame bought nothing a learner sees.

/// Steps per second up to which every step is drawn: one a frame at 60 Hz.
pub const DRAW_EACH_STEP_UP_TO: f64 = 60.0;
/// The least time between two drawings above [`DRAW_EACH_STEP_UP_TO`] (ms): every other frame
/// at 60 Hz.
pub const MANY_STEPS_REDRAW_MS: f64 = 30.0;

/// The time of the last drawing, and the rule for the next.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DrawPace {
    drawn_at: Option<f64>,
}

impl DrawPace {
    /// Whether the frame at `timestamp` (ms) draws, for an animation at `per_second` steps a
    /// second that `moved_on` since its last drawing: at once up to [`DRAW_EACH_STEP_UP_TO`],
    /// else once [`MANY_STEPS_REDRAW_MS`] have passed; always when `forced` (a chart due, the
    /// end). A frame that moved nothing draws nothing.
    pub fn due(&mut self, timestamp: f64, per_second: f64, moved_on: bool, forced: bool) -> bool {
        let waited = self
            .drawn_at
            .is_none_or(|at| timestamp - at >= MANY_STEPS_REDRAW_MS);
        let due = forced || (moved_on && (per_second <= DRAW_EACH_STEP_UP_TO || waited));
        if due {
            self.drawn_at = Some(timestamp);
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
        assert!((0..60).all(|f| slow.due(frame(f), 60.0, true, false)));
        let mut fast = DrawPace::default();
        let drawn = (0..60)
            .filter(|&f| fast.due(frame(f), 1000.0, true, false))
            .count();
        assert_eq!(drawn, 30);
        let mut idle = DrawPace::default();
        assert!(!idle.due(0.0, 10.0, false, false), "nothing moved");
        assert!(idle.due(1.0, 1000.0, false, true), "forced");
        assert!(
            !idle.due(2.0, 1000.0, true, false),
            "too soon after the forced drawing"
        );
    }
}
