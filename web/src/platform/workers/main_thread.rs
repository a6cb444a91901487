//! The worker's code on the page's main thread, for where workers are unavailable: a small
//! script (`main_thread.js`) imports the second bundle on first use (`icepole-more.js`, whose
//! wasm carries the training loop; the same module instance the shell mounts lessons from)
//! and gives each run an object that behaves like a `Worker` to the runner: `postMessage`
//! hands the message to a `JobLoop` of the run's own, whose replies arrive from a later task
//! as a worker's would (never inside the sender's call); once per animation frame the loop
//! runs a slice within the frame budget it keeps itself and posts the report; `terminate`
//! frees the loop; a failure to load arrives as an `error` event. Both paths share one
//! transport, and nothing of the trainer is in the page's own bundle. The script is kept
//! short, since it is part of the first download.

use wasm_bindgen::prelude::*;
use web_sys::Worker;

/// The module with the training loop, next to the page (Trunk builds it unhashed).
pub const MODULE: &str = "icepole-more.js";

#[wasm_bindgen(module = "/src/platform/workers/main_thread.js")]
extern "C" {
    #[wasm_bindgen(js_name = mainThreadWorker)]
    fn main_thread_worker(module: &str) -> Worker;
}

/// A worker-like object running the worker's module on the main thread.
pub fn worker() -> Worker {
    main_thread_worker(MODULE)
}
