//! Training away from drawing: where it runs ([`backend`]: Web Workers, or the page's main
//! thread where workers are unavailable), one run's runner ([`runner`]), the same code loaded
//! on the main thread behind a worker's face and driven between frames ([`main_thread`]), and
//! a pool of runners that
//! works through a list of runs ([`pool`]). The worker's code (`crates/icepole-worker`) is
//! in the second bundle's wasm, loaded on first use, so it is no part of the first lesson's
//! download.

pub mod backend;
pub mod main_thread;
pub mod pool;
pub mod runner;
