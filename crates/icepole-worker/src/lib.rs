//! # icepole-worker
//!
//! The lessons' training in a Web Worker, without Yew. The page starts `worker-start.js`
//! (`web/`) as a module worker, which loads the second bundle (`icepole-more`, whose wasm
//! links this crate and exports its entry points) and calls [`listen`]; from then on the
//! worker says [`Ready`](icepole_lessons::jobs::report::FromWorker::Ready) and runs the page's
//! requests a slice at a time ([`WorkerLoop`]), yielding to its event loop between slices
//! through a message channel so that a pause arrives within a slice.
//!
//! Where workers are unavailable the page loads the same module on its main thread and drives
//! a [`JobLoop`] once per frame: the same loop, the same runs, the same reports.
//!
//! The worker shares the second bundle's wasm rather than having one of its own: a wasm of
//! its own, even built for size, was 81 KB gzipped (the core, the float formatting and the
//! allocator a second time), more than the whole app's 600 KB budget left. The second bundle
//! is not part of the first lesson's download and builds the core for speed
//! (`[profile.web-more]`).

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use icepole_lessons::animation::FrameBudget;
use icepole_lessons::jobs::worker_loop::{SLICE_MS, WorkerLoop};
use js_sys::Uint8Array;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{DedicatedWorkerGlobalScope, MessageChannel, MessageEvent, MessagePort};

/// Starts the worker's loop when called in a dedicated worker (it is `false` anywhere else):
/// it listens to the page's messages and says it is ready.
pub fn listen() -> bool {
    let Ok(scope) = js_sys::global().dyn_into::<DedicatedWorkerGlobalScope>() else {
        return false;
    };
    console_error_panic_hook::set_once();
    listen_in(scope);
    true
}

/// The worker's loop, its clock and the channel it yields through.
struct Worker {
    state: RefCell<WorkerLoop>,
    scope: DedicatedWorkerGlobalScope,
    /// Posting on this port wakes the worker for its next slice.
    wake: MessagePort,
    scheduled: Cell<bool>,
}

impl Worker {
    fn now(&self) -> f64 {
        self.scope.performance().map_or(0.0, |p| p.now())
    }

    fn post(&self, bytes: Vec<u8>) {
        // Posting bytes to the page cannot fail but for a closed page, and then nobody
        // listens for the answer.
        let _ = self.scope.post_message(&Uint8Array::from(&bytes[..]));
    }

    /// Schedules the next slice unless one is scheduled or none should run.
    fn schedule(&self) {
        if !self.scheduled.get() && self.state.borrow().wants_slice() {
            self.scheduled.set(true);
            let _ = self.wake.post_message(&JsValue::NULL);
        }
    }

    fn on_message(&self, event: MessageEvent) {
        let bytes = Uint8Array::new(&event.data()).to_vec();
        let replies = self.state.borrow_mut().on_message(&bytes, self.now());
        replies.into_iter().for_each(|r| self.post(r));
        self.schedule();
    }

    fn on_wake(&self) {
        self.scheduled.set(false);
        let report = self.state.borrow_mut().slice(SLICE_MS, || self.now());
        if let Some(report) = report {
            self.post(report);
        }
        self.schedule();
    }
}

fn listen_in(scope: DedicatedWorkerGlobalScope) {
    let Ok(channel) = MessageChannel::new() else {
        return;
    };
    let worker = Rc::new(Worker {
        state: RefCell::new(WorkerLoop::new()),
        scope: scope.clone(),
        wake: channel.port2(),
        scheduled: Cell::new(false),
    });
    // The closures live as long as the worker: forgetting them is the worker's lifetime.
    let w = worker.clone();
    let on_wake = Closure::<dyn Fn(MessageEvent)>::new(move |_| w.on_wake());
    channel
        .port1()
        .set_onmessage(Some(on_wake.as_ref().unchecked_ref()));
    on_wake.forget();
    let w = worker.clone();
    let on_message = Closure::<dyn Fn(MessageEvent)>::new(move |e| w.on_message(e));
    scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    on_message.forget();
    worker.post(WorkerLoop::ready());
}

/// What a frame's drawing is assumed to take on the main thread (ms), before training.
const DRAWING_MS: f64 = 3.0;

/// The message that says the loop listens (the main-thread fallback sends it as a worker
/// would once loaded).
pub fn ready_message() -> Vec<u8> {
    WorkerLoop::ready()
}

/// The worker's loop for the page's main thread, where workers are unavailable: the page
/// hands it its messages and, once per animation frame, lets it run a slice within the
/// frame's adaptive budget.
#[derive(Default)]
pub struct JobLoop {
    state: WorkerLoop,
    budget: FrameBudget,
}

impl JobLoop {
    /// Handles the page's message `bytes` at `now_ms`; returns the replies.
    pub fn message(&mut self, bytes: &[u8], now_ms: f64) -> Vec<Vec<u8>> {
        self.state.on_message(bytes, now_ms)
    }

    /// The animation frame at `timestamp` (ms): runs a slice in what the frame's budget
    /// leaves after drawing, reading the clock through `performance.now()`; returns the
    /// report, if a slice ran.
    pub fn frame(&mut self, timestamp: f64) -> Option<Vec<u8>> {
        self.budget.frame(timestamp);
        if !self.state.wants_slice() {
            return None;
        }
        let performance = web_sys::window().and_then(|w| w.performance());
        let now = || performance.as_ref().map_or(0.0, |p| p.now());
        self.state.slice(self.budget.left_after(DRAWING_MS), now)
    }
}
