//! One run of a race as a worker runs it: the agent on its seed, a slice of time at a time,
//! each slice ending with the episodes finished since the last report and the greedy policy.

use super::race::CHUNK;
use super::race_config::{MAX_RACE_EPISODES, RaceConfig, RunSpec};
use super::run::{CliffRun, RunReport};

/// A race's run under way in a worker.
pub struct CliffRunJob {
    run: CliffRun,
}

impl CliffRunJob {
    /// The run `spec` of the race `config` (at most [`MAX_RACE_EPISODES`] episodes, as the
    /// page runs); settings the core rejects are an error that says why.
    pub fn new(config: &RaceConfig, spec: RunSpec) -> Result<Self, String> {
        let config = RaceConfig {
            episodes: config.episodes.min(MAX_RACE_EPISODES as usize),
            ..*config
        };
        Ok(CliffRunJob {
            run: CliffRun::new(&config, spec)?,
        })
    }

    /// Whether the run is over.
    pub fn is_finished(&self) -> bool {
        self.run.is_finished()
    }

    /// Trains for `budget_ms` by the clock `now` (ms), then reports.
    pub fn run_for(&mut self, budget_ms: f64, now: impl Fn() -> f64) -> RunReport {
        let deadline = now() + budget_ms;
        while !self.run.is_finished() && now() < deadline {
            self.run.advance_episode(CHUNK);
        }
        self.run.report()
    }

    /// The episodes since the last report and the greedy policy now.
    pub fn report(&mut self) -> RunReport {
        self.run.report()
    }
}
