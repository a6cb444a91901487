//! Training away from the page's drawing. The page asks a worker for a run with a
//! [`request::JobRequest`], the worker runs it a slice of time at a time ([`job::Job`], driven
//! by [`worker_loop::WorkerLoop`]) and answers with [`report::JobReport`]s; both are plain
//! data, sent as bytes, floats bit for bit ([`wire`]). Where workers are unavailable, the page
//! loads the same code on its main thread and drives the same loop between frames, so a run
//! is the same, report for report, wherever it trains.

pub mod job;
pub mod report;
pub mod request;
pub mod wire;
pub mod worker_loop;
