//! Several seeds at once, slippery and firm ice side by side, as the page keeps them: the
//! runs are handed out one at a time to whichever worker is free
//! ([`CompareJob`](super::compare_job::CompareJob) runs each), and for each side the page
//! plots the mean of the runs' 50-episode moving averages inside a one-deviation band.

use icepole::env::frozen_lake::Map;
use icepole::limits::Limit;

use super::remote::{CompareReport, CompareSummary, QRunSpec};
use crate::counted::counted;
use crate::jobs::request::JobRequest;
use crate::settings::Settings;

/// Seeds per side the page compares: the lesson's point shows with five, and twenty a side,
/// forty runs, give a steady band (the page keeps every run's moving average).
pub const SEEDS_PER_SIDE: Limit = Limit {
    name: "the number of seeds per side",
    min: 1,
    max: 20,
};

/// `seeds` brought within [`SEEDS_PER_SIDE`]: what the comparison runs, and its Python
/// export prints, for a count the page has already checked.
pub fn seeds_per_side(seeds: u32) -> u64 {
    u64::from(seeds).clamp(SEEDS_PER_SIDE.min, SEEDS_PER_SIDE.max)
}

/// The sides' names, slippery first, as the page titles their charts.
pub const SIDE_NAMES: [&str; 2] = ["Slippery ice", "Firm ice"];

/// The results of one side (slippery or firm).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Side {
    /// Each run's moving average, in seed order.
    pub averages: Vec<Vec<f64>>,
    /// Each run's goal count in the last tenth.
    pub last_tenth: Vec<usize>,
    /// Value iteration's optimum for this side.
    pub optimum: Option<f64>,
}

impl Side {
    /// The runs' mean goal count in the last tenth, once a run has finished.
    pub fn mean_last_tenth(&self) -> Option<f64> {
        let n = self.last_tenth.len();
        (n > 0).then(|| self.last_tenth.iter().sum::<usize>() as f64 / n as f64)
    }

    /// A sentence on the side's results so far.
    pub fn describe(&self, name: &str) -> String {
        match self.mean_last_tenth() {
            Some(mean) => format!(
                "{name}: {}, on average {mean:.1} goals in the last tenth of each run.",
                counted(self.last_tenth.len() as u64, "run")
            ),
            None => format!("{name}: no run has finished yet."),
        }
    }
}

/// Where one run of the comparison is, for the code panel to light the line running it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunState {
    /// Whether its ice is slippery.
    pub slippery: bool,
    /// Its seed.
    pub seed: u64,
    /// Finished episodes over all episodes, in `[0, 1]`.
    pub progress: f64,
    /// Its goals in the last tenth, once it has finished.
    pub last_tenth: Option<usize>,
}

/// One run of the comparison and where it is.
#[derive(Debug, Clone, PartialEq)]
struct CompareRun {
    spec: QRunSpec,
    progress: f64,
    result: Option<Result<CompareSummary, String>>,
}

/// A comparison in progress.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The slippery runs, then the firm ones, each side in seed order.
    runs: Vec<CompareRun>,
    handed_out: usize,
    /// The run the last report was about: several run at once, the panel follows the newest.
    latest: Option<usize>,
    /// Whether the learner cancelled it: the runs not over by then never will be.
    cancelled: bool,
}

impl Comparison {
    /// `seeds` runs per side (brought within [`SEEDS_PER_SIDE`]) on `map`, with the settings'
    /// hyperparameters, from the settings' seed on.
    pub fn new(map: &Map, settings: &Settings, seeds: u32) -> Comparison {
        let seeds = seeds_per_side(seeds);
        let first = settings.seed;
        let runs = [true, false]
            .into_iter()
            .flat_map(|slip| (0..seeds).map(move |i| (slip, first.wrapping_add(i))))
            .map(|(slip, seed)| CompareRun {
                spec: QRunSpec::of(map, slip, seed, settings),
                progress: 0.0,
                result: None,
            })
            .collect();
        Comparison {
            runs,
            handed_out: 0,
            latest: None,
            cancelled: false,
        }
    }

    /// The next run to start and its request, or `None` when every run is handed out.
    pub fn next_request(&mut self) -> Option<(usize, JobRequest)> {
        let index = self.handed_out;
        let run = self.runs.get(index)?;
        self.handed_out += 1;
        Some((
            index,
            JobRequest::QLearningCompare {
                run: run.spec.clone(),
            },
        ))
    }

    /// Takes in a report for run `index`; one for another run changes nothing and is an
    /// error.
    pub fn apply(&mut self, index: usize, report: CompareReport) -> Result<(), String> {
        let run = self.runs.get_mut(index).ok_or("there is no such run")?;
        if self.cancelled {
            return Ok(());
        }
        if (report.slippery, report.seed) != (run.spec.slippery, run.spec.seed) {
            return Err("a report did not fit its run".into());
        }
        run.progress = report.progress.clamp(0.0, 1.0);
        if let Some(summary) = report.done {
            run.result = Some(Ok(summary));
        }
        self.latest = Some(index);
        Ok(())
    }

    /// Ends run `index` with an error (settings the core rejects, a worker that stopped); the
    /// others go on, and the sides leave it out.
    pub fn fail(&mut self, index: usize, why: String) {
        if self.cancelled {
            return;
        }
        if let Some(run) = self.runs.get_mut(index) {
            run.result = Some(Err(why));
            run.progress = 1.0;
        }
    }

    /// Where the run the last report was about is, if a report has come.
    pub fn latest(&self) -> Option<RunState> {
        let run = self.runs.get(self.latest?)?;
        Some(RunState {
            slippery: run.spec.slippery,
            seed: run.spec.seed,
            progress: run.progress,
            last_tenth: match &run.result {
                Some(Ok(summary)) => Some(summary.last_tenth),
                _ => None,
            },
        })
    }

    /// Finished work over all work, in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        let sum: f64 = self.runs.iter().map(|r| r.progress).sum();
        sum / self.runs.len().max(1) as f64
    }

    /// Whether every run has finished, or the comparison was cancelled.
    pub fn is_finished(&self) -> bool {
        self.cancelled || self.runs.iter().all(|r| r.result.is_some())
    }

    /// Stops the comparison for good: no run is handed out any more, reports still coming
    /// change nothing, and the sides keep the runs that had finished.
    pub fn cancel(&mut self) {
        self.handed_out = self.runs.len();
        self.cancelled = true;
    }

    /// Whether the comparison was cancelled.
    pub fn is_cancelled(&self) -> bool {
        self.cancelled
    }

    /// How many runs have finished (an error ends a run too), and how many there are.
    pub fn finished_runs(&self) -> (usize, usize) {
        let finished = self.runs.iter().filter(|r| r.result.is_some()).count();
        (finished, self.runs.len())
    }

    /// The first error a run stopped with, if any did.
    pub fn error(&self) -> Option<&str> {
        self.runs
            .iter()
            .find_map(|r| r.result.as_ref()?.as_ref().err().map(String::as_str))
    }

    /// The slippery side's results, then the firm side's, each in seed order whatever order
    /// the runs finished in.
    pub fn sides(&self) -> [Side; 2] {
        let mut sides: [Side; 2] = Default::default();
        for run in &self.runs {
            if let Some(Ok(summary)) = &run.result {
                let side = &mut sides[usize::from(!run.spec.slippery)];
                side.averages.push(summary.average.clone());
                side.last_tenth.push(summary.last_tenth);
                side.optimum = summary.optimum;
            }
        }
        sides
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::jobs::job::run_to_end;
    use crate::jobs::report::JobReport;

    /// Runs `request` to its end as a worker would, handing every report to run `index`.
    fn run_in_full(c: &mut Comparison, index: usize, request: &JobRequest) {
        for report in run_to_end(request) {
            let JobReport::QLearningCompare(r) = report else {
                panic!("{report:?}");
            };
            c.apply(index, r).unwrap();
        }
    }

    #[test]
    fn both_sides_run_every_seed_and_firm_ice_is_learnt_better() {
        let s = Settings {
            episodes: 400,
            ..Settings::default()
        };
        let mut c = Comparison::new(&Map::four_by_four(), &s, 2);
        let mut requests: Vec<(usize, JobRequest)> =
            core::iter::from_fn(|| c.next_request()).collect();
        assert_eq!(requests.len(), 4);
        // Finishing out of order changes nothing: the sides are in seed order.
        requests.reverse();
        for (index, request) in requests {
            run_in_full(&mut c, index, &request);
        }
        assert!(c.is_finished());
        assert_eq!(c.progress(), 1.0);
        let [slippery, firm] = c.sides();
        assert_eq!((slippery.averages.len(), firm.averages.len()), (2, 2));
        assert!(firm.last_tenth.iter().sum::<usize>() > slippery.last_tenth.iter().sum());
        assert!(
            firm.describe("Firm ice")
                .starts_with("Firm ice: 2 runs, on average")
        );
        let seed_0 = crate::q_learning::training::returns_of(&Map::four_by_four(), true, 0, &s);
        assert_eq!(
            slippery.averages[0],
            crate::stats::moving_average(&seed_0, crate::stats::WINDOW)
        );
    }

    #[test]
    fn a_failed_run_is_left_out_and_said() {
        let mut c = Comparison::new(&Map::four_by_four(), &Settings::default(), 1);
        let (first, _) = c.next_request().unwrap();
        c.fail(first, "The worker stopped.".into());
        assert!(!c.is_finished());
        assert_eq!(c.error(), Some("The worker stopped."));
        assert_eq!(c.sides()[0].averages.len(), 0);
        assert!(
            c.apply(
                1,
                CompareReport {
                    slippery: true,
                    seed: 0,
                    progress: 0.5,
                    done: None
                }
            )
            .is_err()
        );
    }

    #[test]
    fn a_cancelled_comparison_keeps_what_finished_and_takes_nothing_more() {
        let s = Settings {
            episodes: 200,
            ..Settings::default()
        };
        let mut c = Comparison::new(&Map::four_by_four(), &s, 3);
        let (first, request) = c.next_request().unwrap();
        let (second, _) = c.next_request().unwrap();
        run_in_full(&mut c, first, &request);
        assert_eq!(c.finished_runs(), (1, 6));
        assert!(!c.is_finished());
        c.cancel();
        assert!(c.is_cancelled() && c.is_finished());
        assert!(c.next_request().is_none(), "nothing more is handed out");
        // A report or a failure already on its way when Cancel was pressed changes nothing.
        let late = CompareReport {
            slippery: true,
            seed: 1,
            progress: 0.5,
            done: None,
        };
        let before = c.clone();
        c.apply(second, late).unwrap();
        c.fail(second, "The worker stopped.".into());
        assert_eq!(c, before);
        assert_eq!(c.error(), None, "a cancelled run is no error");
        assert_eq!(c.finished_runs(), (1, 6));
        let [slippery, firm] = c.sides();
        assert_eq!((slippery.averages.len(), firm.averages.len()), (1, 0));
        assert!(
            slippery
                .describe("Slippery ice")
                .starts_with("Slippery ice: 1 run, on average")
        );
        assert_eq!(
            firm.describe("Firm ice"),
            "Firm ice: no run has finished yet."
        );
    }
}
