//! The animation clock of the CartPole and DQN lessons: a `requestAnimationFrame` loop, the
//! 50 Hz simulation clock it drives (with the fraction of a step for smooth drawing), and
//! the per-frame time budget that lets training share the main thread without dropping
//! frames.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;

/// Milliseconds per environment step: CartPole's `tau` of 0.02 s (50 Hz).
pub const STEP_MS: f64 = 20.0;
/// Most steps one frame may catch up on, so a tab coming back from the background does not
/// replay seconds of simulation at once.
const MAX_CATCH_UP: u32 = 5;

type FrameCallback = Closure<dyn FnMut(f64)>;

/// A running `requestAnimationFrame` loop; dropping it cancels the next frame.
pub struct FrameLoop {
    callback: Rc<RefCell<Option<FrameCallback>>>,
    pending: Rc<Cell<Option<i32>>>,
}

fn request(callback: &FrameCallback) -> Option<i32> {
    web_sys::window()?
        .request_animation_frame(callback.as_ref().unchecked_ref())
        .ok()
}

impl FrameLoop {
    /// Calls `on_frame(timestamp_ms)` once per displayed frame until it returns `false`.
    pub fn start(mut on_frame: impl FnMut(f64) -> bool + 'static) -> FrameLoop {
        let callback: Rc<RefCell<Option<FrameCallback>>> = Rc::new(RefCell::new(None));
        let pending = Rc::new(Cell::new(None));
        let (again, pending_inner) = (Rc::downgrade(&callback), pending.clone());
        *callback.borrow_mut() = Some(Closure::new(move |timestamp: f64| {
            pending_inner.set(None);
            if on_frame(timestamp)
                && let Some(cb) = again.upgrade()
            {
                pending_inner.set(cb.borrow().as_ref().and_then(request));
            }
        }));
        pending.set(callback.borrow().as_ref().and_then(request));
        FrameLoop { callback, pending }
    }
}

impl Drop for FrameLoop {
    fn drop(&mut self) {
        if let (Some(id), Some(w)) = (self.pending.take(), web_sys::window()) {
            let _ = w.cancel_animation_frame(id);
        }
        self.callback.borrow_mut().take();
    }
}

/// Turns frame timestamps into whole 50 Hz simulation steps plus the fraction of the next
/// one, so a 60 or 144 Hz display shows the 50 Hz motion without judder.
#[derive(Debug, Default, Clone)]
pub struct StepClock {
    last: Option<f64>,
    carried_ms: f64,
}

impl StepClock {
    /// The steps due at `timestamp` (ms) and how far (0..1) the display is into the next one.
    pub fn tick(&mut self, timestamp: f64) -> (u32, f64) {
        let elapsed = self.last.map_or(0.0, |last| (timestamp - last).max(0.0));
        self.last = Some(timestamp);
        self.carried_ms += elapsed;
        let due = (self.carried_ms / STEP_MS).floor();
        self.carried_ms -= due * STEP_MS;
        let steps = (due as u32).min(MAX_CATCH_UP);
        if due as u32 > MAX_CATCH_UP {
            self.carried_ms = 0.0;
        }
        (steps, self.carried_ms / STEP_MS)
    }

    /// Forgets the last timestamp (after a pause, so the pause is not caught up on).
    pub fn pause(&mut self) {
        self.last = None;
        self.carried_ms = 0.0;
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
    use super::*;

    #[test]
    fn a_60_hz_display_gets_50_steps_a_second_and_a_growing_fraction() {
        let mut clock = StepClock::default();
        assert_eq!(clock.tick(0.0), (0, 0.0));
        let mut steps = 0;
        for frame in 1..=60 {
            steps += clock.tick(frame as f64 * 1000.0 / 60.0).0;
        }
        assert_eq!(steps, 50);
        let (s, alpha) = clock.tick(1000.0 + 10.0);
        assert_eq!(s, 0);
        assert!((alpha - 0.5).abs() < 1e-9);
    }

    #[test]
    fn a_long_gap_is_capped_and_a_pause_is_not_caught_up() {
        let mut clock = StepClock::default();
        clock.tick(0.0);
        assert_eq!(clock.tick(5000.0).0, MAX_CATCH_UP);
        clock.pause();
        assert_eq!(clock.tick(9000.0), (0, 0.0));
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
