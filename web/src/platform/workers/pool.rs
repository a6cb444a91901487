//! A pool of runners working through a list of runs (many seeds of a recipe, the two sides
//! of a comparison): each runner takes the list's next run when it is free, a finished
//! runner with nothing left to take is terminated at once, a runner that fails is reported
//! for its run and replaced, and the others go on. Dropping the pool terminates them all.

use std::cell::RefCell;
use std::rc::{Rc, Weak};

use icepole_lessons::jobs::report::{Decoder, JobReport};
use icepole_lessons::jobs::request::{JobRequest, ToWorker};

use super::backend::Backend;
use super::runner::{JobRunner, RunnerEvent};

/// The runs a pool works through.
pub trait RunList {
    /// The next run to start and its request, `None` when every run is handed out.
    fn next_request(&mut self) -> Option<(usize, JobRequest)>;
    /// Takes in a report of run `index`; a report that does not fit is an error.
    fn apply(&mut self, index: usize, report: JobReport) -> Result<(), String>;
    /// Ends run `index` with an error.
    fn fail(&mut self, index: usize, why: String);
}

/// A pool at work.
pub struct Pool {
    inner: Rc<Inner>,
}

struct Inner {
    backend: Backend,
    decode: Decoder,
    list: Rc<RefCell<dyn RunList>>,
    on_change: Rc<dyn Fn()>,
    slots: RefCell<Vec<Slot>>,
    paused: RefCell<bool>,
}

#[derive(Default)]
struct Slot {
    runner: Option<JobRunner>,
    run: Option<usize>,
}

impl Pool {
    /// Starts as many runners as `backend` allows (one on the main thread) on `list`,
    /// reading their messages with `decode`, calling `on_change` after every report.
    pub fn start(
        backend: &Backend,
        decode: Decoder,
        list: Rc<RefCell<dyn RunList>>,
        on_change: Rc<dyn Fn()>,
    ) -> Pool {
        let size = match backend {
            Backend::Workers { count } => (*count).max(1),
            Backend::MainThread { .. } => 1,
        };
        let inner = Rc::new(Inner {
            backend: backend.clone(),
            decode,
            list,
            on_change,
            slots: RefCell::new((0..size).map(|_| Slot::default()).collect()),
            paused: RefCell::new(false),
        });
        for slot in 0..size {
            Inner::hand_out(&inner, slot);
        }
        Pool { inner }
    }

    /// Pauses every runner after its slice.
    pub fn pause(&self) {
        *self.inner.paused.borrow_mut() = true;
        self.inner.broadcast(&ToWorker::Pause);
    }

    /// Resumes every runner.
    pub fn resume(&self) {
        *self.inner.paused.borrow_mut() = false;
        self.inner.broadcast(&ToWorker::Resume);
    }

    /// Runners still alive (workers not yet terminated).
    pub fn live(&self) -> usize {
        let slots = self.inner.slots.borrow();
        slots.iter().filter(|s| s.runner.is_some()).count()
    }
}

impl Inner {
    fn broadcast(&self, message: &ToWorker) {
        for slot in self.slots.borrow().iter() {
            if let Some(r) = &slot.runner {
                r.send(message);
            }
        }
    }

    /// Gives slot `slot` the list's next run, starting a runner for it if it has none; with
    /// nothing left, the slot's runner is terminated.
    fn hand_out(this: &Rc<Inner>, slot: usize) {
        let next = this.list.borrow_mut().next_request();
        let mut slots = this.slots.borrow_mut();
        let Some(s) = slots.get_mut(slot) else {
            return;
        };
        let Some((run, request)) = next else {
            s.run = None;
            s.runner = None;
            return;
        };
        let runner = s.runner.get_or_insert_with(|| {
            let weak: Weak<Inner> = Rc::downgrade(this);
            JobRunner::spawn(&this.backend, this.decode, move |event| {
                if let Some(inner) = weak.upgrade() {
                    Inner::on_event(&inner, slot, event);
                }
            })
        });
        runner.send(&ToWorker::Start(request));
        if *this.paused.borrow() {
            runner.send(&ToWorker::Pause);
        }
        s.run = Some(run);
    }

    fn on_event(this: &Rc<Inner>, slot: usize, event: RunnerEvent) {
        let Some(run) = this.slots.borrow().get(slot).and_then(|s| s.run) else {
            return;
        };
        let next = match event {
            RunnerEvent::Report(report) => {
                let report = *report;
                let last = report.is_final();
                let mut list = this.list.borrow_mut();
                match report {
                    JobReport::Rejected(why) => list.fail(run, why),
                    report => {
                        if let Err(why) = list.apply(run, report) {
                            list.fail(run, why);
                        }
                    }
                }
                last
            }
            RunnerEvent::Failed(why) => {
                this.list.borrow_mut().fail(run, why);
                // The runner is lost: its slot starts a fresh one for the next run.
                if let Some(s) = this.slots.borrow_mut().get_mut(slot) {
                    s.runner = None;
                }
                true
            }
        };
        if next {
            Inner::hand_out(this, slot);
        }
        (this.on_change)();
    }
}
