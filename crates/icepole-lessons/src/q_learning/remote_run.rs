//! The page's copy of the fast mode's run, built from the worker's reports: the returns so
//! far, the table, the last update and where the agent is. The worker trains the learner's
//! run from its seed, so while its copy is ahead of the page's own run the page shows the
//! copy, and when the page needs its own run again (to animate or to step) it catches up to
//! the same step: the same run, wherever it trained.

use icepole::agents::{QTable, QUpdate};

use super::remote::QRunReport;

/// A run the worker is ahead with.
#[derive(Debug, Clone, PartialEq)]
pub struct RemoteRun {
    /// Each finished episode's discounted return.
    pub returns: Vec<f64>,
    /// The table as last reported.
    pub q: QTable,
    /// The last update.
    pub last_update: Option<QUpdate>,
    /// The agent's state in the episode under way.
    pub agent: Option<usize>,
    /// Environment steps the worker has taken.
    pub env_steps: u64,
    /// Whether every episode has run.
    pub finished: bool,
}

impl RemoteRun {
    /// A copy with nothing reported yet, its table like `q` (all zeros at the start).
    pub fn new(q: QTable) -> RemoteRun {
        RemoteRun {
            returns: Vec::new(),
            q,
            last_update: None,
            agent: None,
            env_steps: 0,
            finished: false,
        }
    }

    /// Takes in a report. A run started over (the learner pressed Fast again) reports from
    /// its first episode: what is known already is skipped, and nothing goes backwards. A
    /// report that leaves a gap, or whose table has another size, changes nothing and is an
    /// error.
    pub fn apply(&mut self, report: QRunReport) -> Result<(), String> {
        let known = self.returns.len();
        if report.first_episode > known {
            return Err("a report left a gap after the ones before it".into());
        }
        let table = report.q.map(|q| q.to_table());
        if let Some(q) = &table
            && (q.n_states(), q.n_actions()) != (self.q.n_states(), self.q.n_actions())
        {
            return Err("a report's table has another size".into());
        }
        let skip = known - report.first_episode;
        self.returns.extend(report.returns.iter().skip(skip));
        if report.env_steps >= self.env_steps {
            if let Some(q) = table {
                self.q = q;
            }
            self.last_update = report.last_update.map(QUpdate::from);
            self.agent = report.agent;
            self.env_steps = report.env_steps;
            self.finished = report.finished;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use icepole::env::frozen_lake::Map;

    use super::*;
    use crate::q_learning::fast_job::FastJob;
    use crate::q_learning::remote::QRunSpec;
    use crate::settings::Settings;

    fn reports(spec: &QRunSpec, slices: usize) -> Vec<QRunReport> {
        let mut job = FastJob::new(spec).unwrap();
        let t = core::cell::Cell::new(0.0);
        let now = || {
            t.set(t.get() + 1.0);
            t.get()
        };
        (0..slices).map(|_| job.run_for(2.0, now)).collect()
    }

    #[test]
    fn a_restarted_run_fills_in_without_going_back_and_a_gap_is_refused() {
        let s = Settings {
            episodes: 200,
            ..Settings::default()
        };
        let spec = QRunSpec::of(&Map::four_by_four(), true, 2, &s);
        let mut remote = RemoteRun::new(QTable::zeros(16, 4));
        let first = reports(&spec, 6);
        for r in first.iter().take(4).cloned() {
            remote.apply(r).unwrap();
        }
        let (known, steps) = (remote.returns.len(), remote.env_steps);
        // Fast again: the worker starts over and reports the same episodes from the first.
        for r in reports(&spec, 2) {
            remote.apply(r).unwrap();
            assert!(remote.env_steps >= steps, "never backwards");
        }
        assert_eq!(remote.returns.len(), known);
        let mut gap = first[5].clone();
        gap.first_episode = known + 3;
        assert!(remote.apply(gap).is_err());
        assert_eq!(remote.returns.len(), known);
        for r in reports(&spec, 400) {
            remote.apply(r).unwrap();
        }
        assert!(remote.finished);
        assert_eq!(
            remote.returns,
            crate::q_learning::training::returns_of(&Map::four_by_four(), true, 2, &s)
        );
    }
}
