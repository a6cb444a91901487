//! The Q-learning lesson's state and its training loop: the run, a restored or imported
//! table, and a hook that advances the run one slice per animation frame (at the chosen speed,
//! or as fast as a frame's budget allows) and saves it when it finishes.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::agents::QTable;
use yew::prelude::*;

use crate::browser;
use crate::frame_loop::FrameLoop;
use crate::saved_run::{self, SavedRun};
use crate::training::Training;

/// What the training loop is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Waiting for Train.
    Idle,
    /// Stepping at the chosen speed, drawing every step.
    Animating,
    /// Running the rest as fast as frames allow, drawing once per frame.
    Fast,
}

/// Milliseconds of training per frame in fast mode (leaves room to draw at 60 fps).
const FAST_BUDGET_MS: f64 = 9.0;

/// A table shown without a run behind it: restored from storage or imported.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// The table.
    pub q: QTable,
    /// The returns that came with it (none for an import).
    pub returns: Vec<f64>,
    /// Where it came from, for the status line.
    pub origin: String,
}

/// The lesson's mutable state, shared with the frame loop.
pub struct Lab {
    /// The run (none when the settings are rejected).
    pub training: Result<Training, String>,
    /// A restored or imported table, shown until Train starts a run.
    pub snapshot: Option<Snapshot>,
    /// Bumped when the charts need redrawing.
    pub chart_version: u64,
}

/// Keeps the run in `localStorage` under [`saved_run::KEY`], tagged with `key`.
pub fn save(lab: &Lab, key: &str) {
    if let Ok(t) = &lab.training {
        let run = SavedRun {
            key: key.to_string(),
            q: t.run.q_table().values().to_vec(),
            returns: t.run.returns().to_vec(),
        };
        browser::save(saved_run::KEY, &run.to_json());
    }
}

/// Runs `lab`'s training while `mode` is not idle, redrawing through `refresh`; sets `mode`
/// back to idle when every episode has run.
#[hook]
pub fn use_training_loop(
    lab: Rc<RefCell<Lab>>,
    mode: UseStateHandle<Mode>,
    speed: u32,
    key: String,
    refresh: UseForceUpdateHandle,
) {
    let frames = use_mut_ref(|| None::<FrameLoop>);
    {
        let mode_handle = mode.clone();
        use_effect_with((*mode, speed, key.clone()), move |(m, speed, _)| {
            *frames.borrow_mut() = None;
            if *m != Mode::Idle {
                let (m, speed) = (*m, f64::from(*speed));
                let (mut last, mut owed, mut drawn_at) = (None::<f64>, 0.0, 0usize);
                *frames.borrow_mut() = Some(FrameLoop::start(move |t| {
                    let mut l = lab.borrow_mut();
                    let Lab {
                        training,
                        chart_version,
                        ..
                    } = &mut *l;
                    let Ok(training) = training else { return false };
                    match m {
                        Mode::Animating => {
                            let dt = last.map_or(0.0, |p| (t - p).min(250.0));
                            owed += dt * speed / 1000.0;
                            let steps = (owed.floor() as usize).min(5000);
                            owed -= steps as f64;
                            training.advance(steps);
                        }
                        Mode::Fast | Mode::Idle => {
                            let start = browser::now_ms();
                            training
                                .advance_while(256, || browser::now_ms() - start < FAST_BUDGET_MS);
                        }
                    }
                    last = Some(t);
                    let done = training.is_finished();
                    // Redraw the charts about a hundred times per run, and at the end.
                    let every = (training.run.config().episodes / 100).max(1);
                    let episodes = training.run.episode();
                    if done || episodes >= drawn_at + every {
                        drawn_at = episodes;
                        *chart_version += 1;
                    }
                    if done {
                        save(&l, &key);
                    }
                    drop(l);
                    if done {
                        mode_handle.set(Mode::Idle);
                    }
                    refresh.force_update();
                    !done
                }));
            }
            move || drop(frames.borrow_mut().take())
        });
    }
}
