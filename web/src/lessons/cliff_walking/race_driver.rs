//! Where the race runs while it plays: its runs handed out to the pool of Web Workers (one
//! per core), or, where there are none (`workers=0`, no Worker in this browser, a worker that
//! failed to start), every run on the page's main thread, a slice per animation frame. Both
//! give the same numbers, to the bit. Dropping the driver stops it: the frame loop ends, or
//! every worker is terminated.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use icepole_lessons::animation::Throttle;
use icepole_lessons::cliff_walking::lab::CliffLab;
use icepole_lessons::jobs::report::{JobReport, q_learning_message};
use icepole_lessons::jobs::request::JobRequest;

use crate::platform::clock::now_ms;
use crate::platform::frame_loop::FrameLoop;
use crate::platform::workers::backend::Backend;
use crate::platform::workers::pool::{Pool, RunList};

/// The least time between two redraws of the page while workers report (ms): their reports
/// come many times a frame, and the canvases redraw at most every tenth of a second anyway.
const REFRESH_MS: f64 = 50.0;

impl RunList for CliffLab {
    fn next_request(&mut self) -> Option<(usize, JobRequest)> {
        CliffLab::next_request(self)
    }

    fn apply(&mut self, index: usize, report: JobReport) -> Result<(), String> {
        match report {
            JobReport::CliffRun(r) => CliffLab::apply(self, index, r),
            _ => Err("a run's worker sent another kind of report".into()),
        }
    }

    fn fail(&mut self, index: usize, why: String) {
        CliffLab::fail(self, index, why);
    }
}

/// A race playing, or paused in workers.
pub enum RaceDriver {
    /// A slice per animation frame on this thread (held only to keep the loop going).
    Frames {
        /// The loop.
        _frames: FrameLoop,
    },
    /// The runs in workers; kept while paused, so that Train goes on where they are.
    Pool(Pool),
}

/// The driver of a race that plays.
pub type DriverSlot = Rc<RefCell<Option<RaceDriver>>>;

/// Plays `lab`'s race where `backend` says, or resumes its paused workers, calling `refresh`
/// as it goes; once every run is over the driver in `slot` is dropped. Nothing happens if the
/// race is over.
pub fn play(
    lab: &Rc<RefCell<CliffLab>>,
    slot: &DriverSlot,
    backend: &Backend,
    refresh: Rc<dyn Fn()>,
) {
    if !lab.borrow_mut().play() {
        return;
    }
    if let Some(RaceDriver::Pool(pool)) = &*slot.borrow() {
        pool.resume();
        return;
    }
    let driver = match backend {
        Backend::MainThread { .. } => {
            let lab = lab.clone();
            let frames = FrameLoop::start(move |_| {
                let playing = lab.borrow_mut().frame(now_ms);
                refresh();
                playing
            });
            RaceDriver::Frames { _frames: frames }
        }
        Backend::Workers { .. } => {
            let (lab_now, slot_now) = (lab.clone(), slot.clone());
            let redraws = Cell::new(Throttle::new(REFRESH_MS));
            let on_change: Rc<dyn Fn()> = Rc::new(move || {
                let (finished, playing) = {
                    let lab = lab_now.borrow();
                    (lab.race().is_finished(), lab.is_playing())
                };
                if finished {
                    // Every worker has ended its last run: let the pool go.
                    *slot_now.borrow_mut() = None;
                }
                // (A paused race's last reports, and its end, always show.)
                let mut throttle = redraws.get();
                if throttle.take(now_ms(), finished || !playing) {
                    redraws.set(throttle);
                    refresh();
                }
            });
            RaceDriver::Pool(Pool::start(
                backend,
                q_learning_message,
                lab.clone(),
                on_change,
            ))
        }
    };
    *slot.borrow_mut() = Some(driver);
}

/// Whether the race's runs are in workers (playing or paused there). Step then waits: the
/// page's own runs would first have to catch up with the workers', on this thread.
pub fn in_workers(slot: &DriverSlot) -> bool {
    matches!(*slot.borrow(), Some(RaceDriver::Pool(_)))
}

/// Pauses `lab`'s race: the frame loop ends, or the workers pause after their slice.
pub fn pause(lab: &Rc<RefCell<CliffLab>>, slot: &DriverSlot) {
    lab.borrow_mut().pause();
    let mut driver = slot.borrow_mut();
    match &*driver {
        Some(RaceDriver::Pool(pool)) => pool.pause(),
        _ => *driver = None,
    }
}
