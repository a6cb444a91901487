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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cliff_walking::race::Race;
    use crate::jobs::job::run_to_end;
    use crate::jobs::report::JobReport;
    use crate::settings::{Lesson, Settings};

    /// The race in workers, each run's reports in slices, gives the race on this thread to
    /// the bit, whatever order the runs finish in.
    #[test]
    fn runs_handed_to_workers_give_the_race_of_this_thread() {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        let config = RaceConfig::from_settings(&Settings {
            episodes: 80,
            seeds: 3,
            seed: 11,
            slippery: true,
            ..s
        });
        let mut here = Race::new(config);
        here.work(|| true);
        let mut there = Race::new(config);
        // Two episodes stepped here first: the workers' runs repeat them, and the tally skips them.
        there.step_episode();
        there.step_episode();
        let mut requests = Vec::new();
        while let Some(r) = there.next_request() {
            requests.push(r);
        }
        assert_eq!(requests.len(), 9);
        for (index, request) in requests.into_iter().rev() {
            for report in run_to_end(&request) {
                let JobReport::CliffRun(report) = report else {
                    panic!("another kind of report: {report:?}");
                };
                there.apply(index, report).unwrap();
            }
        }
        assert!(there.is_finished());
        assert_eq!(there.tally(), here.tally());
        assert_eq!(there.progress(), 1.0);
    }

    #[test]
    fn a_failed_run_is_reported_and_a_wrong_report_refused() {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        let config = RaceConfig::from_settings(&Settings {
            episodes: 20,
            seeds: 2,
            ..s
        });
        let mut race = Race::new(config);
        let (first, _) = race.next_request().unwrap();
        let (second, request) = race.next_request().unwrap();
        for report in run_to_end(&request) {
            let JobReport::CliffRun(report) = report else {
                panic!("another kind of report");
            };
            assert!(race.apply(first, report.clone()).is_err(), "not its run");
            race.apply(second, report).unwrap();
        }
        race.fail(first, "The worker stopped: out of memory.".into());
        assert_eq!(race.failures().len(), 1);
        while let Some((index, request)) = race.next_request() {
            for report in run_to_end(&request) {
                if let JobReport::CliffRun(r) = report {
                    race.apply(index, r).unwrap();
                }
            }
        }
        assert!(race.is_finished());
        assert_eq!(
            race.tally()
                .means(icepole::agents::TdAlgorithm::QLearning)
                .len(),
            20
        );
        let bad = RaceConfig {
            alpha: 0.0,
            ..config
        };
        assert!(CliffRunJob::new(&bad, config.specs()[0]).is_err());
    }
}
