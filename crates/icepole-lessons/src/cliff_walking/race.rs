//! A race's runs and their tally, driven either on this thread or by a pool of workers.
//!
//! On this thread ([`Race::work`]) every run goes round robin, each turn finishing one run's
//! episode in progress, so all runs move through their episodes together and the averaged
//! curves grow from the left. The caller's clock decides when a slice ends (a few
//! milliseconds of each animation frame), checked every [`CHUNK`] steps, so a long episode
//! cannot hold a frame.
//!
//! For workers, the race hands out its unfinished runs one at a time
//! ([`Race::next_request`]) and folds in what they report ([`Race::apply`]); a run that
//! fails ([`Race::fail`]) is left out and the others go on. A run is the same wherever it
//! runs, so the two drivers give the same numbers, and a race stepped here can go on there.

use super::race_config::{RaceConfig, RunSpec};
use super::run::{CliffRun, RunReport};
use super::tally::Tally;
use crate::jobs::request::JobRequest;

/// Steps between two looks at the clock.
pub const CHUNK: usize = 256;

/// A race in progress.
#[derive(Debug, Clone)]
pub struct Race {
    config: RaceConfig,
    runs: Vec<CliffRun>,
    tally: Tally,
    /// The run whose turn it is.
    next: usize,
    /// Why the race cannot run (the core's message for bad settings).
    error: Option<String>,
    steps: u64,
    /// Runs handed out to workers so far, in the order of `runs`.
    handed_out: usize,
    /// The runs that failed in a worker, and why.
    failures: Vec<(RunSpec, String)>,
}

impl Race {
    /// Every run of `config`, none started yet.
    pub fn new(config: RaceConfig) -> Race {
        let mut runs = Vec::new();
        let mut error = None;
        for spec in config.specs() {
            match CliffRun::new(&config, spec) {
                Ok(run) => runs.push(run),
                Err(e) => {
                    error = Some(e);
                    runs.clear();
                    break;
                }
            }
        }
        Race {
            config,
            runs,
            tally: Tally::new(config.seeds, config.slippery),
            next: 0,
            error,
            steps: 0,
            handed_out: 0,
            failures: Vec::new(),
        }
    }

    /// Works while `keep_going()` says so, or until every run is over.
    pub fn work(&mut self, mut keep_going: impl FnMut() -> bool) {
        let n = self.runs.len();
        let mut touched = vec![false; n];
        let mut idle_turns = 0;
        while idle_turns < n && keep_going() {
            let run = &mut self.runs[self.next];
            if run.is_finished() || self.tally.is_run_finished(run.spec()) {
                idle_turns += 1;
                self.next = (self.next + 1) % n;
                continue;
            }
            idle_turns = 0;
            touched[self.next] = true;
            let before = run.episodes();
            self.steps += run.advance_episode(CHUNK) as u64;
            if run.episodes() > before || run.is_finished() {
                self.next = (self.next + 1) % n;
            }
        }
        self.report(&touched);
    }

    /// One more episode of every run (the Step button). A run that workers took further
    /// first catches up here to the episodes they reported.
    pub fn step_episode(&mut self) {
        let mut touched = vec![false; self.runs.len()];
        for (run, touched) in self.runs.iter_mut().zip(&mut touched) {
            if self.tally.is_run_finished(run.spec()) {
                continue;
            }
            *touched = true;
            let target = self.tally.episodes_of(run.spec()).max(run.episodes()) + 1;
            while run.episodes() < target && !run.is_finished() {
                self.steps += run.advance_episode(CHUNK) as u64;
            }
        }
        self.next = 0;
        self.report(&touched);
    }

    fn report(&mut self, touched: &[bool]) {
        for (run, _) in self.runs.iter_mut().zip(touched).filter(|(_, t)| **t) {
            // A run on this thread follows on from what it reported, or repeats episodes a
            // worker reported first: the tally takes both.
            self.tally.absorb(run.report());
        }
    }

    /// The next unfinished run for a worker, by its index, and its request; `None` once
    /// every run is handed out.
    pub fn next_request(&mut self) -> Option<(usize, JobRequest)> {
        while let Some(run) = self.runs.get(self.handed_out) {
            let index = self.handed_out;
            self.handed_out += 1;
            if !self.tally.is_run_finished(run.spec()) {
                let (config, spec) = (self.config, run.spec());
                return Some((index, JobRequest::CliffRun { config, spec }));
            }
        }
        None
    }

    /// Takes in a worker's report of run `index`; a report for another run, or one that
    /// leaves a gap, changes nothing and is an error.
    pub fn apply(&mut self, index: usize, report: RunReport) -> Result<(), String> {
        let run = self.runs.get(index).ok_or("there is no such run")?;
        if report.spec != run.spec() {
            return Err("a report did not fit its run".into());
        }
        if self.tally.absorb(report) {
            Ok(())
        } else {
            Err("a report left a gap after the ones before it".into())
        }
    }

    /// Ends run `index` with an error (a worker that stopped); the others go on without it.
    pub fn fail(&mut self, index: usize, why: String) {
        if let Some(run) = self.runs.get(index) {
            self.tally.fail(run.spec());
            self.failures.push((run.spec(), why));
        }
    }

    /// The runs that failed, and why, in the order they failed.
    pub fn failures(&self) -> &[(RunSpec, String)] {
        &self.failures
    }

    /// The results so far.
    pub fn tally(&self) -> &Tally {
        &self.tally
    }

    /// The race's settings.
    pub fn config(&self) -> &RaceConfig {
        &self.config
    }

    /// Finished episodes over all episodes of all runs, in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        if self.is_finished() {
            return 1.0;
        }
        let done = self.tally.known_episodes();
        done as f64 / (self.runs.len() * self.config.episodes).max(1) as f64
    }

    /// Whether every run is over (or the race cannot run).
    pub fn is_finished(&self) -> bool {
        self.error.is_some() || self.tally.is_finished()
    }

    /// Whether any run has taken a step here or been handed to a worker.
    pub fn is_started(&self) -> bool {
        self.steps > 0 || self.handed_out > 0
    }

    /// Environment steps taken by all runs together on this thread.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Runs that stopped at the step limit before their last episode.
    pub fn stopped_runs(&self) -> usize {
        self.tally.stopped_runs(self.config.episodes)
    }

    /// Why the race cannot run, if it cannot.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }
}

#[cfg(test)]
mod tests {
    use icepole::agents::TdAlgorithm;

    use super::*;
    use crate::cliff_walking::path_kind::PathKind;
    use crate::settings::{Lesson, Settings};

    fn race(episodes: u32, seeds: u32) -> Race {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        Race::new(RaceConfig::from_settings(&Settings {
            episodes,
            seeds,
            seed: 0,
            ..s
        }))
    }

    #[test]
    fn slices_of_any_size_give_the_same_results() {
        let mut whole = race(30, 2);
        whole.work(|| true);
        let mut sliced = race(30, 2);
        let mut slices = 0;
        while !sliced.is_finished() {
            let mut budget = 5;
            sliced.work(|| {
                budget -= 1;
                budget > 0
            });
            slices += 1;
        }
        assert!(slices > 10, "the work was cut into slices");
        assert_eq!(sliced.tally(), whole.tally());
        assert_eq!(
            (sliced.progress(), sliced.tally().episodes_done()),
            (1.0, 30)
        );
        assert!(sliced.tally().is_finished());
    }

    #[test]
    fn step_moves_every_run_one_episode() {
        let mut r = race(10, 3);
        assert!(!r.is_started());
        r.step_episode();
        r.step_episode();
        assert!(r.is_started());
        assert_eq!(r.tally().episodes_done(), 2);
        assert_eq!(r.tally().means(TdAlgorithm::ExpectedSarsa).len(), 2);
        assert!((r.progress() - 0.2).abs() < 1e-12);
    }

    /// Example 6.6 over 100 seeds, with the figures of docs/cliff-walking.md: Q-learning's
    /// greedy path always runs along the edge while its online rewards settle near -50, and
    /// SARSA goes round by the top row, settling near -25 (here 30 seeds, 500 episodes).
    #[test]
    fn the_books_example_q_learning_keeps_the_edge_and_sarsa_climbs_away() {
        let mut r = race(500, 30);
        r.work(|| true);
        let t = r.tally();
        let q = t.recent_mean(TdAlgorithm::QLearning, 100).unwrap();
        let sarsa = t.recent_mean(TdAlgorithm::Sarsa, 100).unwrap();
        let expected = t.recent_mean(TdAlgorithm::ExpectedSarsa, 100).unwrap();
        assert!((-60.0..-40.0).contains(&q), "Q-learning {q}");
        assert!((-35.0..-18.0).contains(&sarsa), "SARSA {sarsa}");
        assert!(expected > sarsa, "Expected SARSA {expected}, SARSA {sarsa}");
        assert_eq!(t.kind_counts(TdAlgorithm::QLearning), [30, 0, 0, 0]);
        let sarsa_paths = t.kind_counts(TdAlgorithm::Sarsa);
        assert!(sarsa_paths[2] >= 20, "SARSA's paths {sarsa_paths:?}");
        assert_eq!(t.paths(TdAlgorithm::QLearning)[0].kind, PathKind::Edge);
    }

    /// On slippery ground a greedy path is an episode sampled with the run's seed: moves to a
    /// neighbouring cell, or back to the start after a fall, ending on the goal if it gets there.
    #[test]
    fn slippery_paths_are_sampled_episodes() {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        let mut r = Race::new(RaceConfig::from_settings(&Settings {
            slippery: true,
            episodes: 200,
            seeds: 2,
            seed: 3,
            ..s
        }));
        r.work(|| true);
        let mut reached = 0;
        for a in TdAlgorithm::ALL {
            for g in r.tally().paths(a) {
                let states = &g.walk.states;
                for w in states.windows(2) {
                    let (from, to) = (w[0], w[1]);
                    let step = from.abs_diff(to);
                    assert!(
                        matches!(step, 0 | 1 | 12) || to == 36,
                        "{from} -> {to} in {states:?}"
                    );
                }
                assert_eq!(g.walk.reaches_goal, states.last() == Some(&47));
                reached += usize::from(g.walk.reaches_goal) * g.count;
            }
        }
        assert!(
            reached >= 4,
            "{reached} of 6 sampled episodes reach the goal"
        );
    }

    #[test]
    fn bad_settings_end_the_race_with_the_cores_message() {
        let s = Settings {
            alpha: 0.0,
            ..Settings::default()
        };
        let r = Race::new(RaceConfig::from_settings(&s));
        assert!(r.is_finished());
        assert!(r.error().unwrap().contains("alpha"));
    }
}
