//! What a worker does with the page's messages, without the browser: start a run, pause it,
//! resume it, change how often the DQN lesson draws. Between messages the worker runs its
//! run a slice at a time, posting a report after each; it yields to its event loop between
//! slices, so a pause arrives within one slice. The page's fallback on its main thread drives
//! the same loop between frames.

use super::job::Job;
use super::report::{FromWorker, JobReport};
use super::request::ToWorker;
use super::wire::Wire;

/// A worker's slice of training (ms): a pause waits at most this long, and the page gets
/// about 25 reports a second from each worker.
pub const SLICE_MS: f64 = 40.0;

/// A worker's state between messages.
#[derive(Default)]
pub struct WorkerLoop {
    job: Option<Job>,
    paused: bool,
}

impl WorkerLoop {
    /// An idle worker.
    pub fn new() -> Self {
        WorkerLoop::default()
    }

    /// The message that says the worker listens.
    pub fn ready() -> Vec<u8> {
        FromWorker::Ready.to_bytes()
    }

    /// Handles the page's message `bytes` at time `now_ms`; returns the replies to post.
    pub fn on_message(&mut self, bytes: &[u8], now_ms: f64) -> Vec<Vec<u8>> {
        let reply = |r: JobReport| vec![FromWorker::Report(Box::new(r)).to_bytes()];
        match ToWorker::from_bytes(bytes) {
            Err(why) => reply(JobReport::Rejected(why.to_string())),
            Ok(ToWorker::Start(request)) => {
                self.paused = false;
                match Job::start(&request) {
                    Ok(job) => {
                        self.job = Some(job);
                        Vec::new()
                    }
                    Err(why) => {
                        self.job = None;
                        reply(JobReport::Rejected(why))
                    }
                }
            }
            Ok(ToWorker::Pause) => {
                self.paused = true;
                // A run already over has sent its last report: a report of it now would
                // reach a page that has handed this worker its next run already.
                match &mut self.job {
                    Some(job) if !job.is_finished() => reply(job.pause_report(now_ms)),
                    _ => Vec::new(),
                }
            }
            Ok(ToWorker::Resume) => {
                self.paused = false;
                Vec::new()
            }
            Ok(ToWorker::DrawEvery(n)) => {
                if let Some(job) = &mut self.job {
                    job.set_draw_every(n);
                }
                Vec::new()
            }
        }
    }

    /// Whether a slice should run: there is a run, not paused and not over.
    pub fn wants_slice(&self) -> bool {
        !self.paused && self.job.as_ref().is_some_and(|j| !j.is_finished())
    }

    /// Runs one slice of `budget_ms` by the clock `now` (ms) if one should run; returns the
    /// report to post.
    pub fn slice(&mut self, budget_ms: f64, now: impl Fn() -> f64) -> Option<Vec<u8>> {
        if !self.wants_slice() {
            return None;
        }
        let job = self.job.as_mut()?;
        Some(FromWorker::Report(Box::new(job.run_for(budget_ms, now))).to_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dqn::params::{Overrides, Recipe};
    use crate::jobs::request::JobRequest;

    fn ticking() -> impl Fn() -> f64 {
        let t = core::cell::Cell::new(0.0);
        move || {
            t.set(t.get() + 1.0);
            t.get()
        }
    }

    fn report(bytes: &[u8]) -> JobReport {
        match FromWorker::from_bytes(bytes).unwrap() {
            FromWorker::Report(r) => *r,
            FromWorker::Ready => panic!("not a report"),
        }
    }

    #[test]
    fn start_pause_resume_and_a_rejected_start() {
        let mut w = WorkerLoop::new();
        assert_eq!(
            FromWorker::from_bytes(&WorkerLoop::ready()),
            Ok(FromWorker::Ready)
        );
        assert!(!w.wants_slice(), "idle until a run starts");
        let start = ToWorker::Start(JobRequest::DqnSeed {
            recipe: Recipe::Lesson,
            overrides: Overrides::default(),
            seed: 1,
        });
        assert!(w.on_message(&start.to_bytes(), 0.0).is_empty());
        let now = ticking();
        let first = report(&w.slice(SLICE_MS, &now).unwrap());
        assert!(matches!(first, JobReport::DqnSeed(_)));
        let replies = w.on_message(&ToWorker::Pause.to_bytes(), 100.0);
        assert_eq!(replies.len(), 1, "a pause is answered");
        assert!(!w.wants_slice());
        assert_eq!(w.slice(SLICE_MS, &now), None);
        w.on_message(&ToWorker::Resume.to_bytes(), 200.0);
        let mut last = first;
        while w.wants_slice() {
            last = report(&w.slice(SLICE_MS, &now).unwrap());
        }
        assert!(last.is_final());

        let mut bad = Overrides::default();
        bad.set(crate::dqn::params::DqnParam::ReplayCapacity, 10.0);
        let rejected = ToWorker::Start(JobRequest::DqnSeed {
            recipe: Recipe::Improved,
            overrides: bad,
            seed: 1,
        });
        let replies = w.on_message(&rejected.to_bytes(), 300.0);
        assert!(
            matches!(report(&replies[0]), JobReport::Rejected(why) if why.contains("learning_starts"))
        );
        assert!(!w.wants_slice());
        let garbage = w.on_message(&[0xff], 0.0);
        assert!(matches!(report(&garbage[0]), JobReport::Rejected(_)));
    }

    #[test]
    fn a_pause_after_the_last_report_is_not_answered() {
        // The page's Pause can cross the last report of a run on its way: the worker's answer
        // would then be about a run the page has replaced with the next one.
        let s = crate::settings::Settings {
            episodes: 50,
            ..Default::default()
        };
        let map = icepole::env::frozen_lake::Map::four_by_four();
        let run = crate::q_learning::remote::QRunSpec::of(&map, true, 3, &s);
        let mut w = WorkerLoop::new();
        let start = ToWorker::Start(JobRequest::QLearningCompare { run });
        assert!(w.on_message(&start.to_bytes(), 0.0).is_empty());
        let now = ticking();
        let mut last = None;
        while w.wants_slice() {
            last = Some(report(&w.slice(SLICE_MS, &now).unwrap()));
        }
        assert!(last.is_some_and(|r| r.is_final()));
        assert!(w.on_message(&ToWorker::Pause.to_bytes(), 100.0).is_empty());
    }
}
