//! The hooks that run the Q-learning lesson's training: animated, one slice per animation
//! frame at the chosen speed, drawing every step; fast, in a worker (or on the main thread
//! between frames where there are none) whose reports the page draws. The run is saved when
//! it finishes, if the learner keeps their work. What a frame or a report does to the run is the model's ([`Lab`]).

use std::cell::RefCell;
use std::rc::Rc;

use icepole_lessons::animation::Pacer;
use icepole_lessons::files::saved_run;
use icepole_lessons::jobs::report::{JobReport, q_learning_message};
use icepole_lessons::jobs::request::ToWorker;
use icepole_lessons::q_learning::lab::{Lab, Mode};
use yew::prelude::*;

use crate::platform::clock::now_ms;
use crate::platform::frame_loop::FrameLoop;
use crate::platform::storage;
use crate::platform::workers::backend;
use crate::platform::workers::runner::{JobRunner, RunnerEvent};

/// Keeps the run in `localStorage` under [`saved_run::KEY`], tagged with `key`, if the learner
/// keeps their work in this browser.
pub fn save(lab: &Lab, key: &str) {
    if !storage::keeping() {
        return;
    }
    if let Some(run) = lab.saved_run(key) {
        storage::save(saved_run::KEY, &run.to_json());
    }
}

/// Milliseconds of each frame the optimum's search may take.
const OPTIMUM_BUDGET_MS: f64 = 8.0;

/// Searches for value iteration's optimum a slice per frame until it is found (at once, for
/// the small lakes), redrawing when it is.
#[hook]
pub fn use_optimum_search(lab: Rc<RefCell<Lab>>, key: String, refresh: UseForceUpdateHandle) {
    let frames = use_mut_ref(|| None::<FrameLoop>);
    use_effect_with(key, move |_| {
        *frames.borrow_mut() = None;
        if lab.borrow().optimum().is_none() {
            *frames.borrow_mut() = Some(FrameLoop::start(move |_| {
                let start = now_ms();
                let found = lab
                    .borrow_mut()
                    .work_on_optimum(|| now_ms() - start < OPTIMUM_BUDGET_MS);
                if found {
                    refresh.force_update();
                }
                !found
            }));
        }
        move || drop(frames.borrow_mut().take())
    });
}

/// What runs the training while `mode` is not idle, held for as long as the mode lasts: a
/// frame loop, or the fast mode's runner (a worker, terminated when the mode changes).
enum Driver {
    Frames { _frames: FrameLoop },
    Runner { _runner: JobRunner },
}

/// Runs `lab`'s training while `mode` is not idle, redrawing through `refresh`; sets `mode`
/// back to idle when every episode has run. `workers` is whether the link allows workers.
#[hook]
pub fn use_training_loop(
    lab: Rc<RefCell<Lab>>,
    mode: UseStateHandle<Mode>,
    speed: u32,
    key: String,
    workers: bool,
    refresh: UseForceUpdateHandle,
) {
    let driver = use_mut_ref(|| None::<Driver>);
    let mode_handle = mode.clone();
    use_effect_with((*mode, speed, key.clone()), move |(m, speed, _)| {
        *driver.borrow_mut() = match *m {
            Mode::Idle => None,
            Mode::Animating => {
                let mut pacer = Pacer::new(f64::from(*speed));
                let frames = FrameLoop::start(move |t| {
                    let outcome = lab
                        .borrow_mut()
                        .frame(Mode::Animating, t, &mut pacer, now_ms);
                    if outcome.finished {
                        save(&lab.borrow(), &key);
                        mode_handle.set(Mode::Idle);
                    }
                    if outcome.redraw {
                        refresh.force_update();
                    }
                    !outcome.finished
                });
                Some(Driver::Frames { _frames: frames })
            }
            Mode::Fast => {
                let request = lab.borrow().fast_request();
                let runner = JobRunner::spawn(
                    &backend::choose(workers),
                    q_learning_message,
                    move |event| {
                        let over = match event {
                            RunnerEvent::Report(report) => match *report {
                                JobReport::QLearningFast(report) => {
                                    let last = report.finished;
                                    lab.borrow_mut().apply_fast(report).is_err() || last
                                }
                                _ => true,
                            },
                            RunnerEvent::Failed(_) => true,
                        };
                        if over {
                            save(&lab.borrow(), &key);
                            mode_handle.set(Mode::Idle);
                        }
                        refresh.force_update();
                    },
                );
                runner.send(&ToWorker::Start(request));
                Some(Driver::Runner { _runner: runner })
            }
        };
        move || drop(driver.borrow_mut().take())
    });
}
