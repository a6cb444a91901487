//! The CliffWalking lesson's state machine: a race, the learner's guesses, and whether the
//! race is playing. Train plays the race until every run is over, in workers (which take the
//! runs the lab hands out and report back) or a slice per frame on this thread; Step runs one
//! more episode of every run, here; new settings start a new race. Training of any kind
//! freezes the guesses; a new race lets the learner guess again.

use super::path_kind::PathKind;
use super::prompt::Prompt;
use super::race::Race;
use super::race_config::RaceConfig;
use super::run::RunReport;
use crate::jobs::request::JobRequest;

/// Milliseconds of racing per animation frame: half a 60 Hz frame. Fixed rather than adaptive
/// (as the Q-learning lesson's budget is): the page redraws its canvases only every tenth of a
/// second while racing, so most frames paint little, and on a loaded machine, where every
/// frame is late anyway, a shrinking budget would only stretch the race.
pub const WORK_MS: f64 = 8.0;

/// The lesson's state.
#[derive(Debug, Clone)]
pub struct CliffLab {
    race: Race,
    prompt: Prompt,
    playing: bool,
}

impl CliffLab {
    /// A lab with a fresh race of `config`, not playing.
    pub fn new(config: RaceConfig) -> CliffLab {
        CliffLab {
            race: Race::new(config),
            prompt: Prompt::default(),
            playing: false,
        }
    }

    /// A fresh race of `config`: stops playing, keeps the guesses and lets them change.
    pub fn reset(&mut self, config: RaceConfig) {
        self.race = Race::new(config);
        self.prompt.unlock();
        self.playing = false;
    }

    /// Starts playing; false (and nothing changes) when the race is over.
    pub fn play(&mut self) -> bool {
        if self.race.is_finished() {
            return false;
        }
        self.prompt.lock();
        self.playing = true;
        true
    }

    /// Stops playing; the race keeps where it got to.
    pub fn pause(&mut self) {
        self.playing = false;
    }

    /// One more episode of every run, not playing.
    pub fn step(&mut self) {
        if self.race.is_finished() {
            return;
        }
        self.prompt.lock();
        self.playing = false;
        self.race.step_episode();
    }

    /// One animation frame: works the race for [`WORK_MS`] by the clock `now`; returns
    /// whether it is still playing.
    pub fn frame(&mut self, now: impl Fn() -> f64) -> bool {
        if !self.playing {
            return false;
        }
        let start = now();
        self.race.work(|| now() - start < WORK_MS);
        self.stop_if_finished();
        self.playing
    }

    /// The next run for a worker and its request ([`Race::next_request`]).
    pub fn next_request(&mut self) -> Option<(usize, JobRequest)> {
        self.race.next_request()
    }

    /// Takes in a worker's report of run `index` ([`Race::apply`]); stops playing once every
    /// run is over.
    pub fn apply(&mut self, index: usize, report: RunReport) -> Result<(), String> {
        let taken = self.race.apply(index, report);
        self.stop_if_finished();
        taken
    }

    /// Ends run `index` with an error ([`Race::fail`]); stops playing once every run is over.
    pub fn fail(&mut self, index: usize, why: String) {
        self.race.fail(index, why);
        self.stop_if_finished();
    }

    fn stop_if_finished(&mut self) {
        if self.race.is_finished() {
            self.playing = false;
        }
    }

    /// Records a guess; false once the guesses are frozen.
    pub fn guess(&mut self, index: usize, kind: PathKind) -> bool {
        self.prompt.guess(index, kind)
    }

    /// Whether the race is playing.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// The race.
    pub fn race(&self) -> &Race {
        &self.race
    }

    /// The guesses.
    pub fn prompt(&self) -> &Prompt {
        &self.prompt
    }
}

#[cfg(test)]
mod tests {
    use std::cell::Cell;

    use super::*;
    use crate::settings::{Lesson, Settings};

    fn config() -> RaceConfig {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        RaceConfig::from_settings(&Settings {
            seeds: 2,
            episodes: 40,
            ..s
        })
    }

    #[test]
    fn training_plays_to_the_end_within_each_frames_budget() {
        let mut lab = CliffLab::new(config());
        assert!(lab.guess(0, PathKind::Edge));
        assert!(!lab.frame(|| 0.0), "not playing before Train");
        assert!(lab.play());
        assert!(!lab.guess(0, PathKind::Top));
        // A clock that moves 1 ms per look: each frame does a few episodes, then yields.
        let clock = Cell::new(0.0);
        let now = || {
            clock.set(clock.get() + 1.0);
            clock.get()
        };
        let mut frames = 0;
        while lab.frame(now) {
            frames += 1;
        }
        assert!(frames > 3, "{frames} frames");
        assert!(lab.race().is_finished() && !lab.is_playing());
        assert!(!lab.play(), "a finished race does not play again");
        lab.reset(config());
        assert!(lab.guess(0, PathKind::Top), "a new race takes new guesses");
        lab.step();
        assert_eq!(lab.race().tally().episodes_done(), 1);
    }

    /// Played in workers: the lab hands out every run and stops playing once the last one
    /// has reported, a failed one included.
    #[test]
    fn played_in_workers_it_stops_when_the_last_run_reports() {
        let mut lab = CliffLab::new(config());
        assert!(lab.play());
        let mut requests = Vec::new();
        while let Some(r) = lab.next_request() {
            requests.push(r);
        }
        let (failed, _) = requests.remove(0);
        lab.fail(failed, "The worker stopped.".into());
        for (index, request) in requests {
            assert!(lab.is_playing());
            for report in crate::jobs::job::run_to_end(&request) {
                if let crate::jobs::report::JobReport::CliffRun(r) = report {
                    lab.apply(index, r).unwrap();
                }
            }
        }
        assert!(lab.race().is_finished() && !lab.is_playing());
        assert_eq!(lab.race().failures().len(), 1);
    }
}
