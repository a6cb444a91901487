//! One run's runner: a Web Worker running the worker's module, or, where workers are
//! unavailable, the same module on the main thread behind an object that behaves like a
//! worker ([`main_thread`]). The page sends [`ToWorker`] messages and gets [`RunnerEvent`]s,
//! always from a task of their own (never inside the page's own call), so a handler may
//! borrow whatever the sender borrowed. Dropping the runner terminates the worker at once:
//! nothing is left running.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use icepole_lessons::jobs::report::{Decoder, FromWorker, JobReport};
use icepole_lessons::jobs::request::ToWorker;
use icepole_lessons::jobs::wire::Wire;
use js_sys::Uint8Array;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{ErrorEvent, MessageEvent, Worker, WorkerOptions, WorkerType};

use super::backend::{self, Backend};
use super::main_thread;
use crate::platform::build;

/// The worker's entry point next to the page (`web/worker-start.js`).
pub const WORKER_SCRIPT: &str = "worker-start.js";

/// What a runner tells the page.
#[derive(Debug, Clone, PartialEq)]
pub enum RunnerEvent {
    /// A report of the run (boxed, as the worker's message carries it).
    Report(Box<JobReport>),
    /// The worker (or the code on the main thread) stopped; the run is lost.
    Failed(String),
}

type Listeners = (Closure<dyn Fn(MessageEvent)>, Closure<dyn Fn(ErrorEvent)>);

/// A run's runner.
pub struct JobRunner {
    inner: Rc<Inner>,
}

struct Inner {
    on_event: Box<dyn Fn(RunnerEvent)>,
    decode: Decoder,
    /// Messages sent before the worker was ready (it would lose them).
    queued: RefCell<Vec<Vec<u8>>>,
    ready: Cell<bool>,
    /// A real worker, or the main-thread stand-in; `None` once closed.
    worker: RefCell<Option<(Worker, Listeners, bool)>>,
}

impl JobRunner {
    /// A runner where `backend` says, reading the worker's messages with `decode` and calling
    /// `on_event` with what it reports.
    pub fn spawn(
        backend: &Backend,
        decode: Decoder,
        on_event: impl Fn(RunnerEvent) + 'static,
    ) -> JobRunner {
        let inner = Rc::new(Inner {
            on_event: Box::new(on_event),
            decode,
            queued: RefCell::new(Vec::new()),
            ready: Cell::new(false),
            worker: RefCell::new(None),
        });
        let real = matches!(backend, Backend::Workers { .. });
        inner.attach(real);
        JobRunner { inner }
    }

    /// Sends `message` (held until the worker is ready).
    pub fn send(&self, message: &ToWorker) {
        self.inner.send(message.to_bytes());
    }
}

impl Drop for JobRunner {
    fn drop(&mut self) {
        self.inner.detach();
    }
}

impl Inner {
    /// Starts a real worker, or the main-thread stand-in when `real` is false or a worker
    /// cannot be made here.
    fn attach(self: &Rc<Self>, real: bool) {
        let started = if real {
            // A module worker: the script imports the second bundle's module.
            let options = WorkerOptions::new();
            options.set_type(WorkerType::Module);
            // The page's build goes with it: the worker refuses a bundle of another one.
            let script = match build::page_build() {
                Some(version) => format!("{WORKER_SCRIPT}?build={version}"),
                None => WORKER_SCRIPT.to_string(),
            };
            Worker::new_with_options(&script, &options)
                .map_err(|e| e.as_string().unwrap_or_default())
        } else {
            Err(String::new())
        };
        let (worker, is_real) = match started {
            Ok(w) => (w, true),
            Err(why) => {
                if real {
                    backend::workers_failed(format!("a worker could not start ({why})"));
                }
                (main_thread::worker(), false)
            }
        };
        if is_real {
            backend::count_worker(true);
        }
        let weak = Rc::downgrade(self);
        let on_message = Closure::<dyn Fn(MessageEvent)>::new(move |e: MessageEvent| {
            if let Some(inner) = weak.upgrade() {
                inner.on_message(&Uint8Array::new(&e.data()).to_vec());
            }
        });
        let weak = Rc::downgrade(self);
        let on_error = Closure::<dyn Fn(ErrorEvent)>::new(move |e: ErrorEvent| {
            // Handled here: the page reports it, the console need not.
            e.prevent_default();
            if let Some(inner) = weak.upgrade() {
                inner.on_error(e.message());
            }
        });
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        *self.worker.borrow_mut() = Some((worker, (on_message, on_error), is_real));
    }

    fn on_message(&self, bytes: &[u8]) {
        match (self.decode)(bytes) {
            Ok(FromWorker::Ready) => {
                self.ready.set(true);
                let queued = core::mem::take(&mut *self.queued.borrow_mut());
                queued.into_iter().for_each(|m| self.send(m));
            }
            Ok(FromWorker::Report(r)) => self.emit(RunnerEvent::Report(r)),
            Err(why) => self.emit(RunnerEvent::Failed(format!("The worker stopped: {why}."))),
        }
    }

    fn on_error(self: &Rc<Self>, message: String) {
        let real = self.worker.borrow().as_ref().is_some_and(|w| w.2);
        if self.ready.get() || !real {
            self.emit(RunnerEvent::Failed(format!(
                "The worker stopped: {message}."
            )));
        } else {
            // A worker that never started: this page cannot run workers, so from now on
            // training runs on the main thread, this run's included.
            backend::workers_failed(format!("a worker could not start ({message})"));
            self.detach();
            self.attach(false);
        }
    }

    fn send(&self, bytes: Vec<u8>) {
        if !self.ready.get() {
            self.queued.borrow_mut().push(bytes);
        } else if let Some((worker, ..)) = &*self.worker.borrow() {
            // Bytes always clone; a worker that is gone reports itself through `onerror`.
            let _ = worker.post_message(&Uint8Array::from(&bytes[..]));
        }
    }

    fn emit(&self, event: RunnerEvent) {
        if self.worker.borrow().is_some() {
            (self.on_event)(event);
        }
    }

    fn detach(&self) {
        let Some((worker, listeners, real)) = self.worker.borrow_mut().take() else {
            return;
        };
        worker.set_onmessage(None);
        worker.set_onerror(None);
        worker.terminate();
        if real {
            backend::count_worker(false);
        }
        // A listener may be running right now (a handler that drops its runner): release the
        // closures from a later task, never from inside themselves.
        let release = Closure::once_into_js(move || drop(listeners));
        if let Some(w) = web_sys::window() {
            let _ = w.set_timeout_with_callback(release.unchecked_ref());
        }
    }
}
