//! "Ten seeds of each recipe", as the page keeps it: `n` seeds of the lesson's recipe and `n`
//! of the improved one, from the lesson's seed on (the seeds `icepole cartpole dqn --seed S
//! --runs N` runs), handed out one at a time to whichever worker is free, each seed's survival
//! filling in as its reports arrive, and the tally in words. The runs themselves are the
//! workers' ([`DqnSeedJob`](super::seed_job::DqnSeedJob)).

use icepole::limits::{PAGE_SEEDS, run_seeds};

use super::params::{Overrides, Recipe};
use super::report::{SeedEnd, SeedReport};
use crate::counted::counted;
use crate::jobs::request::JobRequest;

/// Seeds per recipe unless the learner asks for another number: the lesson's ten.
pub const DEFAULT_SEEDS: u64 = 10;

/// Where one seed's run is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RunState {
    /// Not handed out yet.
    Waiting,
    /// A worker trains it.
    Running,
    /// Over.
    Done(SeedEnd),
    /// Stopped by Cancel before it ended (started or not: see its lengths).
    Cancelled,
}

/// One seed of one recipe.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedRun {
    /// The recipe.
    pub recipe: Recipe,
    /// The seed.
    pub seed: u64,
    /// Each finished episode's survival so far.
    pub lengths: Vec<u32>,
    /// Where the run is.
    pub state: RunState,
}

impl SeedRun {
    /// The run's "solved after", once it solved.
    pub fn solved_after(&self) -> Option<usize> {
        match self.state {
            RunState::Done(SeedEnd::Solved { after, .. }) => Some(after),
            _ => None,
        }
    }

    /// The fewest words on the run, for a small chart's title: "solved after 74", "not
    /// solved", "failed", "episode 12", "waiting".
    pub fn short_verdict(&self) -> String {
        match &self.state {
            RunState::Done(SeedEnd::Unsolved { .. }) => "not solved".into(),
            RunState::Done(SeedEnd::Failed { .. }) => "failed".into(),
            RunState::Cancelled if !self.lengths.is_empty() => {
                format!("cancelled at {}", self.lengths.len())
            }
            _ => self.verdict(),
        }
    }

    /// A few words on the run: "solved after 74", "not solved in 1000 episodes", ...
    pub fn verdict(&self) -> String {
        match &self.state {
            RunState::Waiting => "waiting".into(),
            RunState::Running => format!("episode {}", self.lengths.len()),
            RunState::Done(SeedEnd::Solved { after, .. }) => format!("solved after {after}"),
            RunState::Done(SeedEnd::Unsolved { episodes, .. }) => {
                format!("not solved in {episodes} episodes")
            }
            RunState::Done(SeedEnd::Failed { why }) => format!("failed: {why}"),
            RunState::Cancelled if self.lengths.is_empty() => "cancelled".into(),
            RunState::Cancelled => format!("cancelled at episode {}", self.lengths.len()),
        }
    }
}

/// How one recipe's seeds have done so far.
#[derive(Debug, Clone, PartialEq)]
pub struct Tally {
    /// Seeds in all.
    pub total: usize,
    /// Seeds whose run is over.
    pub finished: usize,
    /// The solved seeds' "solved after", smallest first.
    pub solved_after: Vec<usize>,
    /// Seeds stopped by an error.
    pub failed: usize,
    /// Seeds stopped by Cancel.
    pub cancelled: usize,
}

impl Tally {
    /// The median "solved after" of the solved seeds.
    pub fn median(&self) -> Option<f64> {
        let s = &self.solved_after;
        let n = s.len();
        match n {
            0 => None,
            _ if n % 2 == 1 => Some(s[n / 2] as f64),
            _ => Some((s[n / 2 - 1] + s[n / 2]) as f64 / 2.0),
        }
    }
}

/// Every seed of both recipes.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedRuns {
    overrides: Overrides,
    runs: Vec<SeedRun>,
    /// The order runs are handed out in: the improved recipe's first, interleaved with the
    /// lesson's, so the longer runs start early and the short ones fill the gaps.
    order: Vec<usize>,
    handed_out: usize,
    /// The run that ended last: the code panel lights the seed that has just landed.
    landed: Option<usize>,
    /// Changes to each recipe's runs so far, in [`Recipe::ALL`]'s order (see
    /// [`SeedRuns::changes_of`]).
    changes: [u64; 2],
}

impl SeedRuns {
    /// `per_recipe` seeds of each recipe from `first_seed` on, trained with `overrides`. Too
    /// many seeds, too few, or seeds past `u64::MAX` are errors that state the limit.
    pub fn new(first_seed: u64, per_recipe: u64, overrides: &Overrides) -> Result<Self, String> {
        let n = PAGE_SEEDS.check(per_recipe).map_err(|e| e.to_string())?;
        let seeds = run_seeds(first_seed, n).map_err(|e| e.to_string())?;
        let mut runs = Vec::new();
        for recipe in Recipe::ALL {
            for seed in seeds.clone() {
                runs.push(SeedRun {
                    recipe,
                    seed,
                    lengths: Vec::new(),
                    state: RunState::Waiting,
                });
            }
        }
        // Recipe::ALL is the lesson's recipe, then the improved one.
        let n = n as usize;
        let mut order = Vec::with_capacity(2 * n);
        for k in 0..n {
            order.extend([n + k, k]);
        }
        Ok(SeedRuns {
            overrides: overrides.clone(),
            runs,
            order,
            handed_out: 0,
            landed: None,
            changes: [0; 2],
        })
    }

    /// The next run to start and its request, or `None` when every run is handed out.
    pub fn next_request(&mut self) -> Option<(usize, JobRequest)> {
        let index = *self.order.get(self.handed_out)?;
        self.handed_out += 1;
        let run = &mut self.runs[index];
        run.state = RunState::Running;
        self.changes[run.recipe as usize] += 1;
        Some((
            index,
            JobRequest::DqnSeed {
                recipe: run.recipe,
                overrides: self.overrides.clone(),
                seed: run.seed,
            },
        ))
    }

    /// Takes in a report for run `index`. A report for another seed, or one that does not
    /// follow on from the ones before, changes nothing and is an error; one for a cancelled
    /// run (sent before its worker was stopped) changes nothing.
    pub fn apply(&mut self, index: usize, report: SeedReport) -> Result<(), String> {
        let run = self.runs.get_mut(index).ok_or("there is no such run")?;
        if run.state == RunState::Cancelled {
            return Ok(());
        }
        if report.seed != run.seed || report.first_episode != run.lengths.len() {
            return Err("a report did not fit its seed's run".into());
        }
        run.lengths.extend(report.lengths);
        if let Some(end) = report.end {
            run.state = RunState::Done(end);
            self.landed = Some(index);
        }
        self.changes[run.recipe as usize] += 1;
        Ok(())
    }

    /// Ends run `index` with an error (its worker stopped, say); the others go on.
    pub fn fail(&mut self, index: usize, why: String) {
        if let Some(run) = self
            .runs
            .get_mut(index)
            .filter(|r| r.state != RunState::Cancelled)
        {
            run.state = RunState::Done(SeedEnd::Failed { why });
            self.landed = Some(index);
            self.changes[run.recipe as usize] += 1;
        }
    }

    /// Stops every run not over yet, for good: none is handed out any more, and each says it
    /// was cancelled.
    pub fn cancel(&mut self) {
        self.handed_out = self.order.len();
        for run in &mut self.runs {
            if matches!(run.state, RunState::Waiting | RunState::Running) {
                run.state = RunState::Cancelled;
                self.changes[run.recipe as usize] += 1;
            }
        }
    }

    /// How many times `recipe`'s runs have changed (one started, took in a report, ended):
    /// what it shows needs redrawing only when this moves.
    pub fn changes_of(&self, recipe: Recipe) -> u64 {
        self.changes[recipe as usize]
    }

    /// The run that ended last, if one has.
    pub fn landed(&self) -> Option<&SeedRun> {
        self.runs.get(self.landed?)
    }

    /// Every run, the lesson's recipe's seeds first.
    pub fn runs(&self) -> &[SeedRun] {
        &self.runs
    }

    /// The runs of `recipe`, seed by seed.
    pub fn of(&self, recipe: Recipe) -> Vec<SeedRun> {
        let mut out = Vec::new();
        for run in &self.runs {
            if run.recipe == recipe {
                out.push(run.clone());
            }
        }
        out
    }

    /// Finished runs over all runs, in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        let done = self
            .runs
            .iter()
            .filter(|r| matches!(r.state, RunState::Done(_)));
        done.count() as f64 / self.runs.len().max(1) as f64
    }

    /// Whether every run is over.
    pub fn is_finished(&self) -> bool {
        self.runs
            .iter()
            .all(|r| matches!(r.state, RunState::Done(_)))
    }

    /// How `recipe`'s seeds have done so far.
    pub fn tally(&self, recipe: Recipe) -> Tally {
        let mut t = Tally {
            total: 0,
            finished: 0,
            solved_after: Vec::new(),
            failed: 0,
            cancelled: 0,
        };
        for run in self.runs.iter().filter(|r| r.recipe == recipe) {
            t.total += 1;
            t.cancelled += usize::from(run.state == RunState::Cancelled);
            if let RunState::Done(end) = &run.state {
                t.finished += 1;
                match end {
                    SeedEnd::Solved { after, .. } => t.solved_after.push(*after),
                    SeedEnd::Failed { .. } => t.failed += 1,
                    SeedEnd::Unsolved { .. } => {}
                }
            }
        }
        // At most fifty: an insertion sort is all it takes, and less of the page's wasm than
        // another instance of the standard sort.
        let s = &mut t.solved_after;
        for i in 1..s.len() {
            let mut j = i;
            while j > 0 && s[j - 1] > s[j] {
                s.swap(j - 1, j);
                j -= 1;
            }
        }
        t
    }

    /// The tally in words: "The lesson's recipe solved 5 of 10 seeds (median solved after
    /// 412 trials); the improved recipe solved 10 of 10 (median solved after 78 trials)."
    pub fn tally_sentence(&self) -> String {
        let part = |recipe: Recipe, name: &str| {
            let t = self.tally(recipe);
            let so_far = if t.cancelled > 0 {
                format!(" before Cancel, {} finished", t.finished)
            } else if t.finished < t.total {
                format!(" so far, {} finished", t.finished)
            } else {
                String::new()
            };
            let median = t
                .median()
                .map(|m| format!(" (median solved after {m} trials)"))
                .unwrap_or_default();
            let failed = if t.failed > 0 {
                format!(", {} stopped by an error", t.failed)
            } else {
                String::new()
            };
            let (solved, total) = (t.solved_after.len(), t.total);
            let total = counted(total as u64, "seed");
            format!("{name} solved {solved} of {total}{so_far}{median}{failed}")
        };
        format!(
            "{}; {}.",
            part(Recipe::Lesson, "The lesson's recipe"),
            part(Recipe::Improved, "the improved recipe")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn end_report(seed: u64, end: SeedEnd) -> SeedReport {
        SeedReport {
            seed,
            first_episode: 0,
            lengths: vec![10, 20],
            end: Some(end),
        }
    }

    #[test]
    fn the_seeds_are_the_command_lines_and_the_long_runs_go_first() {
        let mut s = SeedRuns::new(5, 3, &Overrides::default()).unwrap();
        let mut handed = Vec::new();
        while let Some((i, request)) = s.next_request() {
            let JobRequest::DqnSeed { recipe, seed, .. } = request else {
                panic!("{request:?}");
            };
            assert_eq!((s.runs()[i].recipe, s.runs()[i].seed), (recipe, seed));
            handed.push((recipe, seed));
        }
        assert_eq!(handed.len(), 6);
        assert_eq!(handed[0], (Recipe::Improved, 5));
        assert_eq!(handed[1], (Recipe::Lesson, 5));
        assert_eq!(handed[5], (Recipe::Lesson, 7));
        assert!(s.runs().iter().all(|r| r.state == RunState::Running));
    }

    #[test]
    fn each_recipe_counts_only_its_own_runs_changes() {
        let mut s = SeedRuns::new(0, 1, &Overrides::default()).unwrap();
        assert_eq!(s.changes_of(Recipe::Lesson), 0);
        let (improved, _) = s.next_request().unwrap();
        let (lesson, _) = s.next_request().unwrap();
        assert_eq!(s.runs()[lesson].recipe, Recipe::Lesson);
        assert_eq!(
            (s.changes_of(Recipe::Lesson), s.changes_of(Recipe::Improved)),
            (1, 1)
        );
        let report = SeedReport {
            seed: 0,
            first_episode: 0,
            lengths: vec![12],
            end: None,
        };
        s.apply(improved, report.clone()).unwrap();
        s.fail(improved, "stopped".into());
        assert_eq!(
            (s.changes_of(Recipe::Lesson), s.changes_of(Recipe::Improved)),
            (1, 3)
        );
        // A report that does not fit changes nothing.
        assert!(
            s.apply(
                lesson,
                SeedReport {
                    first_episode: 5,
                    ..report
                }
            )
            .is_err()
        );
        assert_eq!(s.changes_of(Recipe::Lesson), 1);
    }

    #[test]
    fn limits_are_stated_and_seeds_stop_at_the_last_u64() {
        let o = Overrides::default();
        assert!(SeedRuns::new(0, 0, &o).unwrap_err().contains("at least 1"));
        assert!(SeedRuns::new(0, 51, &o).unwrap_err().contains("at most 50"));
        assert!(SeedRuns::new(u64::MAX, 2, &o).unwrap_err().contains("past"));
        assert!(SeedRuns::new(u64::MAX, 1, &o).is_ok());
    }

    #[test]
    fn a_failed_seed_is_reported_and_the_others_go_on_to_the_tally() {
        let mut s = SeedRuns::new(0, 2, &Overrides::default()).unwrap();
        let ids: Vec<usize> = core::iter::from_fn(|| s.next_request().map(|(i, _)| i)).collect();
        let lesson = |k: usize| ids.iter().copied().find(|&i| i == k).unwrap();
        // Runs 0 and 1 are the lesson's seeds 0 and 1, 2 and 3 the improved recipe's.
        s.apply(
            lesson(0),
            end_report(
                0,
                SeedEnd::Unsolved {
                    episodes: 1000,
                    env_steps: 9,
                },
            ),
        )
        .unwrap();
        s.fail(lesson(1), "The worker stopped.".into());
        assert!(
            s.apply(
                2,
                end_report(
                    7,
                    SeedEnd::Unsolved {
                        episodes: 1,
                        env_steps: 1
                    }
                )
            )
            .is_err()
        );
        assert_eq!(
            s.runs()[2].lengths,
            Vec::<u32>::new(),
            "a wrong report changes nothing"
        );
        s.apply(
            2,
            end_report(
                0,
                SeedEnd::Solved {
                    after: 80,
                    episodes: 181,
                    env_steps: 9,
                },
            ),
        )
        .unwrap();
        assert!(!s.is_finished());
        assert_eq!(s.progress(), 0.75);
        assert_eq!(
            s.tally_sentence(),
            "The lesson's recipe solved 0 of 2 seeds, 1 stopped by an error; the improved \
             recipe solved 1 of 2 seeds so far, 1 finished (median solved after 80 trials)."
        );
        s.apply(
            3,
            end_report(
                1,
                SeedEnd::Solved {
                    after: 75,
                    episodes: 176,
                    env_steps: 9,
                },
            ),
        )
        .unwrap();
        assert!(s.is_finished());
        assert_eq!(s.tally(Recipe::Improved).median(), Some(77.5));
        assert_eq!(s.runs()[3].verdict(), "solved after 75");
        assert_eq!(s.runs()[1].verdict(), "failed: The worker stopped.");
        assert_eq!(s.runs()[1].short_verdict(), "failed");
        assert_eq!(s.runs()[0].short_verdict(), "not solved");
    }

    #[test]
    fn cancel_stops_the_runs_not_over_and_says_so() {
        let mut s = SeedRuns::new(0, 2, &Overrides::default()).unwrap();
        // The improved recipe's seed 0 (run 2) and the lesson's seed 0 (run 0) are handed out.
        let (first, second) = (s.next_request().unwrap().0, s.next_request().unwrap().0);
        assert_eq!((first, second), (2, 0));
        let partial = SeedReport {
            end: None,
            ..end_report(
                0,
                SeedEnd::Unsolved {
                    episodes: 0,
                    env_steps: 0,
                },
            )
        };
        s.apply(2, partial.clone()).unwrap();
        s.apply(
            0,
            end_report(
                0,
                SeedEnd::Unsolved {
                    episodes: 2,
                    env_steps: 30,
                },
            ),
        )
        .unwrap();
        let before = s.changes_of(Recipe::Improved);
        s.cancel();
        assert!(s.changes_of(Recipe::Improved) > before, "its charts redraw");
        assert!(s.next_request().is_none(), "nothing more is handed out");
        assert!(!s.is_finished(), "no answer is revealed");
        assert_eq!(s.runs()[0].verdict(), "not solved in 2 episodes");
        assert_eq!(s.runs()[2].verdict(), "cancelled at episode 2");
        assert_eq!(s.runs()[2].short_verdict(), "cancelled at 2");
        assert_eq!(s.runs()[3].verdict(), "cancelled");
        assert_eq!(
            s.tally_sentence(),
            "The lesson's recipe solved 0 of 2 seeds before Cancel, 1 finished; the improved \
             recipe solved 0 of 2 seeds before Cancel, 0 finished."
        );
        // A report already on its way when the worker was stopped changes nothing.
        s.apply(
            2,
            SeedReport {
                first_episode: 2,
                ..partial
            },
        )
        .unwrap();
        assert_eq!(s.runs()[2].lengths.len(), 2);
    }
}
