//! The DQN lesson's run as its components share it: the stage (the page's copy of the run and
//! its frame plan) and the runner that trains it, a worker or the main-thread fallback. Two
//! handles are equal when they hold the same stage.

use std::cell::RefCell;
use std::rc::Rc;

use icepole_lessons::dqn::mirror::DqnMirror;
use icepole_lessons::dqn::stage::DqnStage;
use icepole_lessons::jobs::report::{JobReport, dqn_message};
use icepole_lessons::jobs::request::{JobRequest, ToWorker};
use icepole_lessons::settings::Settings;

use crate::platform::workers::backend::Backend;
use crate::platform::workers::runner::{JobRunner, RunnerEvent};

/// The stage and its runner.
#[derive(Clone, Default)]
pub struct StageHandle {
    /// The stage the frame loop, the controls and the file panel share.
    pub stage: Rc<RefCell<Option<DqnStage>>>,
    runner: Rc<RefCell<Option<JobRunner>>>,
}

impl PartialEq for StageHandle {
    fn eq(&self, other: &Self) -> bool {
        Rc::ptr_eq(&self.stage, &other.stage)
    }
}

impl StageHandle {
    /// A fresh, untrained run of the settings' recipe and seed (nothing runs until Train);
    /// settings the core rejects are an error that says why.
    pub fn reset(&self, s: &Settings) -> Result<(), String> {
        self.stop();
        let built = DqnMirror::new(s.recipe, &s.dqn, s.seed).map(DqnStage::new);
        let outcome = built.as_ref().map(|_| ()).map_err(Clone::clone);
        *self.stage.borrow_mut() = built.ok();
        outcome
    }

    /// Terminates the runner, if one runs: nothing is left training.
    pub fn stop(&self) {
        // Taken out first, so the runner is dropped with no borrow held.
        let runner = self.runner.borrow_mut().take();
        drop(runner);
    }

    /// Starts, pauses or resumes training; the first start spawns the runner on `backend`
    /// and asks it for the settings' run. `refresh` redraws the page when the run ends.
    pub fn toggle(&self, s: &Settings, backend: &Backend, refresh: Rc<dyn Fn()>) {
        let training = match self.stage.borrow_mut().as_mut() {
            Some(st) => st.toggle_training(),
            None => return,
        };
        let has_runner = self.runner.borrow().is_some();
        match (training, has_runner) {
            (true, false) => self.spawn(s, backend, refresh),
            (true, true) => self.send(&ToWorker::Resume),
            (false, _) => self.send(&ToWorker::Pause),
        }
    }

    /// Stops training (if it ran) and lets the greedy policy act from a start drawn from
    /// `seed`.
    pub fn watch_greedy(&self, seed: u64) {
        let was_training = self
            .stage
            .borrow_mut()
            .as_mut()
            .is_some_and(|st| st.watch_greedy(seed));
        if was_training {
            self.send(&ToWorker::Pause);
        }
    }

    /// Sends `message` to the runner, if one runs.
    pub fn send(&self, message: &ToWorker) {
        if let Some(r) = self.runner.borrow().as_ref() {
            r.send(message);
        }
    }

    fn spawn(&self, s: &Settings, backend: &Backend, refresh: Rc<dyn Fn()>) {
        let (stage, runner_cell) = (Rc::downgrade(&self.stage), Rc::downgrade(&self.runner));
        let runner = JobRunner::spawn(backend, dqn_message, move |event| {
            let Some(stage) = stage.upgrade() else {
                return;
            };
            let over = match stage.borrow_mut().as_mut() {
                Some(st) => take_in(st, event),
                None => true,
            };
            if over {
                // The run is over: its worker is terminated, and the page shows the verdict.
                if let Some(cell) = runner_cell.upgrade() {
                    let finished = cell.borrow_mut().take();
                    drop(finished);
                }
                refresh();
            }
        });
        runner.send(&ToWorker::Start(JobRequest::DqnLesson {
            recipe: s.recipe,
            overrides: s.dqn.clone(),
            seed: s.seed,
            draw_every: s.draw_every,
        }));
        *self.runner.borrow_mut() = Some(runner);
    }
}

/// Takes a runner's event into the stage; returns whether the run is over.
fn take_in(st: &mut DqnStage, event: RunnerEvent) -> bool {
    let report = match event {
        RunnerEvent::Report(report) => *report,
        RunnerEvent::Failed(why) => {
            st.fail(why);
            return true;
        }
    };
    match report {
        JobReport::Dqn(report) => {
            let last = report.finished;
            match st.apply(report) {
                Ok(()) => last,
                Err(why) => {
                    st.fail(format!("Training stopped: {why}."));
                    true
                }
            }
        }
        JobReport::Rejected(why) => {
            st.fail(why);
            true
        }
        _ => {
            st.fail("Training stopped: the worker sent another kind of report.".into());
            true
        }
    }
}
