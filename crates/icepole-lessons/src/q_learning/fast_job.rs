//! Q-learning's fast mode as a worker runs it: the learner's run from its seed to its last
//! episode, a slice of time at a time, reporting the episodes finished since the last report
//! and, a few times a second and at the end, the table. The run is the same from its seed
//! wherever it runs, so the page can show the worker's run as its own.

use super::remote::{QRunReport, QRunSpec, QValues, UpdateData};
use super::training::Training;
use crate::animation::Throttle;

/// Steps between two looks at the clock.
const CHUNK: usize = 256;
/// The table goes at most this often while the run goes on (ms).
pub const TABLE_EVERY_MS: f64 = 200.0;

/// The fast mode's run and what its reports have carried so far.
pub struct FastJob {
    training: Training,
    episodes_sent: usize,
    tables: Throttle,
}

impl FastJob {
    /// The run `spec` names, from its first step; a map or a setting the core rejects is an
    /// error that says why.
    pub fn new(spec: &QRunSpec) -> Result<Self, String> {
        Ok(FastJob {
            training: spec.training()?,
            episodes_sent: 0,
            tables: Throttle::new(TABLE_EVERY_MS),
        })
    }

    /// Whether every episode has run.
    pub fn is_finished(&self) -> bool {
        self.training.is_finished()
    }

    /// Trains for `budget_ms` by the clock `now` (ms), then reports.
    pub fn run_for(&mut self, budget_ms: f64, now: impl Fn() -> f64) -> QRunReport {
        let deadline = now() + budget_ms;
        self.training.advance_while(CHUNK, || now() < deadline);
        self.report(now(), false)
    }

    /// What changed since the last report, at `now_ms`; the table when it is due, at the end,
    /// or when `with_table` asks for it (a pause).
    pub fn report(&mut self, now_ms: f64, with_table: bool) -> QRunReport {
        let run = &self.training.run;
        let returns = run.returns();
        let from = self.episodes_sent.min(returns.len());
        self.episodes_sent = returns.len();
        let finished = run.is_finished();
        let due = self.tables.take(now_ms, with_table || finished);
        QRunReport {
            first_episode: from,
            returns: returns[from..].to_vec(),
            q: due.then(|| QValues::of(run.q_table())),
            last_update: run.last_update().map(UpdateData::from),
            agent: run.current_state(),
            env_steps: run.env_steps(),
            finished,
        }
    }
}

#[cfg(test)]
mod tests {
    use icepole::env::frozen_lake::Map;

    use super::*;
    use crate::settings::Settings;

    #[test]
    fn the_reports_make_the_whole_run_with_its_final_table() {
        let s = Settings {
            episodes: 300,
            ..Settings::default()
        };
        let spec = QRunSpec::of(&Map::four_by_four(), true, 5, &s);
        let mut job = FastJob::new(&spec).unwrap();
        let t = core::cell::Cell::new(0.0);
        let now = || {
            t.set(t.get() + 1.0);
            t.get()
        };
        let (mut returns, mut last) = (Vec::new(), None);
        while !job.is_finished() {
            let r = job.run_for(3.0, now);
            assert_eq!(r.first_episode, returns.len());
            returns.extend(r.returns.iter().copied());
            last = Some(r);
        }
        let last = last.unwrap();
        assert!(last.finished);
        let mut whole = Training::new(Map::four_by_four(), true, 5, &s).unwrap();
        whole.advance_while(4096, || true);
        assert_eq!(returns, whole.run.returns());
        assert_eq!(&last.q.unwrap().to_table(), whole.run.q_table());
        assert_eq!(last.env_steps, whole.run.env_steps());
    }
}
