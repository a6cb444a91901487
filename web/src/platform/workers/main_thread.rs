//! The worker's code on the page's main thread, for where workers are unavailable: a small
//! script (`main_thread.js`) adds the worker's module to the page on first use (its
//! `icepole-worker.js`, wasm-bindgen's no-modules build, whose `wasm_bindgen` is a global
//! `let`) and gives each run an object that behaves like a `Worker` to the runner:
//! `postMessage` hands the message to a `JobLoop` of the run's own, whose replies arrive from a
//! later task as a worker's would (never inside the sender's call); once per animation frame
//! the loop runs a slice within the frame budget it keeps itself and posts the report;
//! `terminate` frees the loop; a failure to load arrives as an `error` event. Both paths share
//! one transport, and nothing of the trainer is in the page's own bundle. The script is kept
//! short, since it is part of the first download.

use wasm_bindgen::prelude::*;
use web_sys::Worker;

/// The worker's script, next to the page (Trunk's worker output is not hashed).
pub const SCRIPT: &str = "icepole-worker.js";
/// The worker's wasm.
pub const WASM: &str = "icepole-worker_bg.wasm";

#[wasm_bindgen(module = "/src/platform/workers/main_thread.js")]
extern "C" {
    #[wasm_bindgen(js_name = mainThreadWorker)]
    fn main_thread_worker(script: &str, wasm: &str) -> Worker;
}

/// A worker-like object running the worker's module on the main thread.
pub fn worker() -> Worker {
    main_thread_worker(SCRIPT, WASM)
}
