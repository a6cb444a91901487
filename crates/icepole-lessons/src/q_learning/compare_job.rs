//! One run of the slippery-versus-firm comparison as a worker runs it: the run to its end, a
//! slice of time at a time, then what the comparison keeps of it: its moving average of the
//! return, its goals in the last tenth, and value iteration's optimum for its lake.

use icepole::agents::bucket_goal_counts;

use super::remote::{CompareReport, CompareSummary, QRunSpec};
use super::training::Training;
use crate::stats::{WINDOW, moving_average};

/// Steps between two looks at the clock.
const CHUNK: usize = 256;

/// One comparison run.
pub struct CompareJob {
    training: Training,
    slippery: bool,
    seed: u64,
}

impl CompareJob {
    /// The run `spec` names; a map or a setting the core rejects is an error that says why.
    pub fn new(spec: &QRunSpec) -> Result<Self, String> {
        Ok(CompareJob {
            training: spec.training()?,
            slippery: spec.slippery,
            seed: spec.seed,
        })
    }

    /// Whether every episode has run.
    pub fn is_finished(&self) -> bool {
        self.training.is_finished()
    }

    /// Trains for `budget_ms` by the clock `now` (ms), then reports.
    pub fn run_for(&mut self, budget_ms: f64, now: impl Fn() -> f64) -> CompareReport {
        let deadline = now() + budget_ms;
        self.training.advance_while(CHUNK, || now() < deadline);
        self.report()
    }

    /// How far the run is, with its result once it is over.
    pub fn report(&self) -> CompareReport {
        let t = &self.training;
        let done = t.is_finished().then(|| {
            let returns = t.run.returns();
            CompareSummary {
                average: moving_average(returns, WINDOW),
                last_tenth: bucket_goal_counts(returns, 10).last().copied().unwrap_or(0),
                optimum: t.optimum,
            }
        });
        CompareReport {
            slippery: self.slippery,
            seed: self.seed,
            progress: t.progress(),
            done,
        }
    }
}
