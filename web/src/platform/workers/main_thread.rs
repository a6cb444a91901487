//! The worker's code on the page's main thread, for where workers are unavailable: a small
//! script (`main_thread.js`) adds the worker's module to the page on first use and gives each
//! run an object that behaves like a `Worker` (the same messages, replies from a later task,
//! `terminate`), whose slices run between frames. The runner treats it as a worker, so both
//! paths share one transport, and nothing of the trainer is in the page's own bundle.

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
