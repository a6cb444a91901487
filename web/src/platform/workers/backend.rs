//! Where training runs: in Web Workers, as many as the browser reports cores (within
//! [`TRAINING_WORKERS`]), or on the page's main thread, between frames, when the link says
//! `workers=0`, when the browser has no workers, or once a worker failed to start. Also the
//! test hook: the number of live workers, as a data attribute of the page's root element.

use std::cell::{Cell, RefCell};

use icepole::limits::TRAINING_WORKERS;
use wasm_bindgen::JsValue;

/// Where training runs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Backend {
    /// In Web Workers, at most this many at once.
    Workers {
        /// How many workers a pool may use.
        count: usize,
    },
    /// On the page's main thread, between frames.
    MainThread {
        /// Why not in workers, in words ("the link says workers=0").
        why: String,
    },
}

impl Backend {
    /// A sentence for the page on where training runs.
    pub fn describe(&self) -> String {
        match self {
            Backend::Workers { .. } => {
                "Training runs in Web Workers (one per core), so drawing never waits for it.".into()
            }
            Backend::MainThread { why } => {
                format!("Training runs on the page's main thread, between frames, because {why}.")
            }
        }
    }
}

thread_local! {
    /// Set once a worker failed to start: from then on every run trains on the main thread.
    static WORKERS_FAILED: RefCell<Option<String>> = const { RefCell::new(None) };
    /// Workers started and not yet terminated.
    static LIVE_WORKERS: Cell<usize> = const { Cell::new(0) };
}

/// Where training runs, given whether the link allows workers.
pub fn choose(workers_allowed: bool) -> Backend {
    if !workers_allowed {
        return Backend::MainThread {
            why: "the link says workers=0".into(),
        };
    }
    if let Some(why) = WORKERS_FAILED.with(|f| f.borrow().clone()) {
        return Backend::MainThread { why };
    }
    let has_workers =
        js_sys::Reflect::has(&js_sys::global(), &JsValue::from_str("Worker")).unwrap_or(false);
    if !has_workers {
        return Backend::MainThread {
            why: "this browser has no Web Workers".into(),
        };
    }
    let cores = web_sys::window().map_or(1.0, |w| w.navigator().hardware_concurrency());
    let count = TRAINING_WORKERS
        .check(cores.max(1.0) as u64)
        .unwrap_or(TRAINING_WORKERS.max);
    Backend::Workers {
        count: count as usize,
    }
}

/// Notes that a worker could not start (`why`): later runs train on the main thread.
pub fn workers_failed(why: String) {
    WORKERS_FAILED.with(|f| *f.borrow_mut() = Some(why));
}

/// Counts a worker started (`+1`) or terminated (`-1`), and shows the count as
/// `data-training-workers` on the page's root element, where end-to-end tests read it.
pub fn count_worker(started: bool) {
    let live = LIVE_WORKERS.with(|n| {
        let next = if started {
            n.get() + 1
        } else {
            n.get().saturating_sub(1)
        };
        n.set(next);
        next
    });
    if let Some(root) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.document_element())
    {
        let _ = root.set_attribute("data-training-workers", &live.to_string());
    }
}
