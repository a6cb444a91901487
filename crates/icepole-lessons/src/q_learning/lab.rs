//! The Q-learning lesson's state: the run, a table restored from storage or imported (shown
//! until Train starts a run), the fast mode's run as a worker reports it ([`RemoteRun`]), and
//! what one animation frame does to them: so many steps at the chosen speed.

use icepole::agents::{QTable, QUpdate};
use icepole::env::frozen_lake::{Direction, FrozenLake, Map};

use super::optimum::{Optimum, OptimumSearch};
use super::remote::{QRunReport, QRunSpec};
use super::remote_run::RemoteRun;
use super::training::Training;
use crate::animation::{DrawPace, Pacer};
use crate::files::saved_run::SavedRun;
use crate::jobs::request::JobRequest;
use crate::settings::Settings;

/// Most steps one animated frame takes, however fast the speed.
const MAX_STEPS_PER_FRAME: usize = 5000;
/// Milliseconds per frame the page's own run may take to catch up with the fast mode's
/// (leaves room to draw at 60 fps).
pub const CATCH_UP_BUDGET_MS: f64 = 9.0;
/// Steps between two looks at the clock while catching up.
const CATCH_UP_CHUNK: usize = 256;
/// The charts are redrawn about this many times per run, and at its end.
const REDRAWS_PER_RUN: usize = 100;

/// What the training loop is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Waiting for Train.
    Idle,
    /// Stepping at the chosen speed, drawing as [`DrawPace`] says: every step, or every other
    /// frame when a frame takes several.
    Animating,
    /// A worker runs the rest as fast as it can; the page draws its reports.
    Fast,
}

/// A table shown without a run behind it: restored from storage or imported.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// The table.
    pub q: QTable,
    /// The returns that came with it (none for an import).
    pub returns: Vec<f64>,
    /// Where it came from, for the status line.
    pub origin: String,
}

/// The lesson's mutable state.
#[derive(Debug)]
pub struct Lab {
    /// The run (an error when the settings are rejected).
    pub training: Result<Training, String>,
    /// A restored or imported table, shown until Train starts a run.
    pub snapshot: Option<Snapshot>,
    /// Bumped when the charts need redrawing.
    pub chart_version: u64,
    /// The episode count when the charts were last bumped.
    charted_at: usize,
    /// The run the settings name, as a worker is asked for it.
    spec: QRunSpec,
    /// The fast mode's run, while it is ahead of the page's own.
    remote: Option<RemoteRun>,
    /// Value iteration's optimum for the lake and discount, found once, in slices.
    optimum: OptimumSearch,
    /// When the last drawing an animated frame asked for was, and the step count it showed.
    pace: DrawPace,
}

/// What the lesson shows of the run: the page's own, or the fast mode's while it is ahead.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shown<'a> {
    /// The table.
    pub q: &'a QTable,
    /// Each finished episode's discounted return.
    pub returns: &'a [f64],
    /// The last update.
    pub update: Option<QUpdate>,
    /// The agent's state in the episode under way.
    pub agent: Option<usize>,
    /// Finished episodes over planned ones, in `[0, 1]`.
    pub progress: f64,
}

/// What a frame did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrameOutcome {
    /// Every episode has run (the loop should stop and the run be saved).
    pub finished: bool,
    /// The lesson should be drawn again: the run moved on (paced by [`DrawPace`]), the charts
    /// are due, or it finished. A frame that took no step draws nothing.
    pub redraw: bool,
}

impl Lab {
    /// A fresh run on `map` with `settings`, showing the table `restored` (from the saved run
    /// of the same settings, say) until training starts.
    pub fn new(map: Map, settings: &Settings, restored: Option<Snapshot>) -> Lab {
        let lake = FrozenLake::new(map.clone(), settings.slippery);
        Lab {
            spec: QRunSpec::of(&map, settings.slippery, settings.seed, settings),
            training: Training::new(map, settings.slippery, settings.seed, settings),
            snapshot: restored,
            chart_version: 0,
            charted_at: 0,
            remote: None,
            optimum: OptimumSearch::new(&lake, settings.gamma),
            pace: DrawPace::default(),
        }
    }

    /// Works on the optimum while `keep_going()` says so; `true` once it is found (the
    /// charts are then due for a redraw with its line).
    pub fn work_on_optimum(&mut self, keep_going: impl FnMut() -> bool) -> bool {
        let was_found = self.optimum.found().is_some();
        let found = self.optimum.work(keep_going).is_some();
        if found && !was_found {
            self.chart_version += 1;
        }
        found
    }

    /// Value iteration's answer for the lake and discount, once found.
    pub fn optimum(&self) -> Option<&Optimum> {
        self.optimum.found()
    }

    /// Starts the run over from its seed, forgetting any snapshot and the fast mode's run.
    pub fn reset(&mut self, map: Map, settings: &Settings) {
        self.spec = QRunSpec::of(&map, settings.slippery, settings.seed, settings);
        self.training = Training::new(map, settings.slippery, settings.seed, settings);
        self.snapshot = None;
        self.remote = None;
        self.charted_at = 0;
        self.chart_version += 1;
    }

    /// Whether Train (or Fast) can start: there is a run and it has episodes left. Forgets
    /// the snapshot either way, since a press means the learner wants the live run.
    pub fn start(&mut self) -> bool {
        self.snapshot = None;
        let remote_done = self.ahead().is_some_and(|r| r.finished);
        !remote_done && self.training.as_ref().is_ok_and(|t| !t.is_finished())
    }

    /// What a worker is asked for to run the fast mode: the learner's run from its seed.
    pub fn fast_request(&self) -> JobRequest {
        JobRequest::QLearningFast {
            run: self.spec.clone(),
        }
    }

    /// Takes in a report of the fast mode's worker; the charts are redrawn about a hundred
    /// times a run. A report that does not fit changes nothing and is an error.
    pub fn apply_fast(&mut self, report: QRunReport) -> Result<(), String> {
        let Ok(t) = &self.training else {
            return Ok(());
        };
        let (q, every) = (
            t.run.q_table().clone(),
            (t.run.config().episodes / REDRAWS_PER_RUN).max(1),
        );
        let remote = self.remote.get_or_insert_with(|| RemoteRun::new(q));
        remote.apply(report)?;
        let episodes = remote.returns.len();
        if remote.finished || episodes >= self.charted_at + every {
            self.charted_at = episodes;
            self.chart_version += 1;
        }
        Ok(())
    }

    /// The fast mode's run, if it is ahead of the page's own.
    fn ahead(&self) -> Option<&RemoteRun> {
        let local = self.training.as_ref().map_or(0, |t| t.run.env_steps());
        self.remote.as_ref().filter(|r| r.env_steps > local)
    }

    /// Brings the page's own run to where the fast mode's is, in chunks while `keep_going()`
    /// says so; forgets the fast mode's run once there. Returns whether it got there.
    fn catch_up(&mut self, mut keep_going: impl FnMut() -> bool) -> bool {
        let target = self.ahead().map(|r| r.env_steps);
        if let (Some(target), Ok(t)) = (target, &mut self.training) {
            while t.run.env_steps() < target && !t.is_finished() {
                if !keep_going() {
                    return false;
                }
                let left = target - t.run.env_steps();
                t.advance(left.min(CATCH_UP_CHUNK as u64) as usize);
            }
        }
        self.remote = None;
        true
    }

    /// One environment step (the Step button), after catching up with the fast mode's run.
    pub fn step(&mut self) {
        self.snapshot = None;
        self.catch_up(|| true);
        if let Ok(t) = &mut self.training {
            t.advance(1);
        }
        self.chart_version += 1;
    }

    /// Shows an imported table instead of the run.
    pub fn show(&mut self, snapshot: Snapshot) {
        self.snapshot = Some(snapshot);
        self.chart_version += 1;
    }

    /// One animation frame in `mode`: `pacer` hands out the steps of an animated run, after
    /// the page's own run caught up with the fast mode's (`now`, in ms, bounds a frame's
    /// catching up). A fast frame only reports whether the worker's run is over.
    pub fn frame(
        &mut self,
        mode: Mode,
        timestamp: f64,
        pacer: &mut Pacer,
        now: impl Fn() -> f64,
    ) -> FrameOutcome {
        if mode == Mode::Fast {
            let finished = self.ahead().is_some_and(|r| r.finished);
            return FrameOutcome {
                finished,
                redraw: finished,
            };
        }
        if mode == Mode::Animating {
            let due = pacer.due(timestamp, MAX_STEPS_PER_FRAME);
            let start = now();
            if self.catch_up(|| now() - start < CATCH_UP_BUDGET_MS)
                && let Ok(t) = &mut self.training
            {
                t.advance(due);
            }
        }
        let Ok(training) = &self.training else {
            return FrameOutcome {
                finished: true,
                redraw: true,
            };
        };
        let finished = training.is_finished();
        let every = (training.run.config().episodes / REDRAWS_PER_RUN).max(1);
        let (episodes, steps) = (training.run.episode(), training.run.env_steps());
        let charts_due = finished || episodes >= self.charted_at + every;
        if charts_due {
            self.charted_at = episodes;
            self.chart_version += 1;
        }
        let redraw = self
            .pace
            .due(timestamp, pacer.per_second(), steps, charts_due);
        FrameOutcome { finished, redraw }
    }

    /// The run as it would be stored under `key` (none when the settings were rejected).
    pub fn saved_run(&self, key: &str) -> Option<SavedRun> {
        let shown = self.shown()?;
        Some(SavedRun {
            key: key.to_string(),
            q: shown.q.values().to_vec(),
            returns: shown.returns.to_vec(),
        })
    }

    /// The run on screen: the fast mode's while it is ahead, else the page's own (none when
    /// the settings were rejected).
    pub fn shown(&self) -> Option<Shown<'_>> {
        let t = self.training.as_ref().ok()?;
        Some(match self.ahead() {
            Some(r) => Shown {
                q: &r.q,
                returns: &r.returns,
                update: r.last_update,
                agent: r.agent,
                progress: r.returns.len() as f64 / t.run.config().episodes.max(1) as f64,
            },
            None => Shown {
                q: t.run.q_table(),
                returns: t.run.returns(),
                update: t.run.last_update().copied(),
                agent: t.run.current_state(),
                progress: t.progress(),
            },
        })
    }

    /// The table on screen: the snapshot's, else the run's.
    pub fn table(&self) -> Option<&QTable> {
        match &self.snapshot {
            Some(s) => Some(&s.q),
            None => self.shown().map(|s| s.q),
        }
    }
}

impl Snapshot {
    /// A stored run shown again, for a lake of `cells` cells with FrozenLake's four actions.
    pub fn restored(run: SavedRun, cells: usize) -> Option<Snapshot> {
        let actions = Direction::ALL.len();
        if run.q.len() != cells * actions {
            return None;
        }
        let mut q = QTable::zeros(cells, actions);
        for (state, row) in run.q.chunks_exact(actions).enumerate() {
            for (action, &v) in row.iter().enumerate() {
                q.set(state, action, v);
            }
        }
        Some(Snapshot {
            q,
            returns: run.returns,
            origin: "restored from your last visit".into(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::q_learning::fast_job::FastJob;

    fn l_settings(episodes: u32) -> Settings {
        Settings {
            episodes,
            slippery: false,
            ..Settings::default()
        }
    }

    fn lab(episodes: u32) -> Lab {
        Lab::new(Map::four_by_four(), &l_settings(episodes), None)
    }

    #[test]
    fn the_fast_runs_reports_show_and_the_own_run_catches_up_to_the_same_step() {
        let mut l = lab(300);
        let mut pacer = Pacer::new(20.0);
        l.frame(Mode::Animating, 0.0, &mut pacer, || 0.0);
        l.frame(Mode::Animating, 500.0, &mut pacer, || 0.0);
        let own_steps = l.training.as_ref().unwrap().run.env_steps();
        assert!(own_steps > 0, "the page animated a few steps first");
        let JobRequest::QLearningFast { run } = l.fast_request() else {
            panic!("not a fast request");
        };
        let mut job = FastJob::new(&run).unwrap();
        let t = core::cell::Cell::new(0.0);
        let now = || {
            t.set(t.get() + 1.0);
            t.get()
        };
        let before = l.chart_version;
        // Halfway: the worker is ahead, and the page shows its run.
        while job_steps(&l) < 600 {
            l.apply_fast(job.run_for(2.0, now)).unwrap();
        }
        assert!(l.chart_version > before);
        let shown = l.shown().unwrap();
        assert!(shown.returns.len() > 10 && shown.progress > 0.0);
        assert!(!l.frame(Mode::Fast, 600.0, &mut pacer, || 0.0).finished);
        // Paused there, Step first catches up to the worker's step, then steps once.
        let worker_steps = job_steps(&l);
        l.step();
        let own = l.training.as_ref().unwrap();
        assert_eq!(own.run.env_steps(), worker_steps + 1);
        let mut whole = Training::new(Map::four_by_four(), false, 0, &l_settings(300)).unwrap();
        whole.advance(worker_steps as usize + 1);
        assert_eq!(own.run.q_table(), whole.run.q_table());
        // Fast again to the end: the worker's finished run is what the lesson shows and saves.
        let mut job = FastJob::new(&run).unwrap();
        while !job.is_finished() {
            l.apply_fast(job.run_for(2.0, now)).unwrap();
        }
        assert!(l.frame(Mode::Fast, 700.0, &mut pacer, || 0.0).finished);
        assert!(!l.start(), "a finished run does not start again");
        whole.advance_while(1024, || true);
        assert_eq!(l.saved_run("k").unwrap().returns, whole.run.returns());
        assert_eq!(l.table(), Some(whole.run.q_table()));
    }

    fn job_steps(l: &Lab) -> u64 {
        l.remote.as_ref().map_or(0, |r| r.env_steps)
    }

    #[test]
    fn the_charts_are_redrawn_about_a_hundred_times_per_run() {
        let mut l = lab(300);
        let mut pacer = Pacer::new(60.0);
        let (mut frame, start) = (0u32, l.chart_version);
        while !l
            .frame(
                Mode::Animating,
                f64::from(frame) * 1000.0 / 60.0,
                &mut pacer,
                || 0.0,
            )
            .finished
        {
            frame += 1;
        }
        let bumps = l.chart_version - start;
        assert!((95..=101).contains(&bumps), "{bumps} redraws");
    }

    /// Of one second's frames at 60 Hz at `speed` steps a second: how many ask for a drawing,
    /// and how many take a step.
    fn drawings_in_a_second(speed: f64) -> (usize, usize) {
        let mut l = lab(10_000);
        let mut pacer = Pacer::new(speed);
        let (mut drawings, mut stepping) = (0, 0);
        for f in 0..60 {
            let before = l.training.as_ref().unwrap().run.env_steps();
            let t = f64::from(f) * 1000.0 / 60.0;
            drawings += usize::from(l.frame(Mode::Animating, t, &mut pacer, || 0.0).redraw);
            stepping += usize::from(l.training.as_ref().unwrap().run.env_steps() > before);
        }
        (drawings, stepping)
    }

    #[test]
    fn each_step_is_drawn_until_a_drawing_would_show_several_then_every_other_frame() {
        // Up to a step a frame, every frame that takes a step is drawn, and no other.
        for speed in [1.0, 10.0, 60.0] {
            let (drawings, stepping) = drawings_in_a_second(speed);
            assert_eq!(drawings, stepping, "at {speed} steps a second");
            assert!(
                stepping >= speed as usize * 7 / 10,
                "at {speed}: {stepping}"
            );
        }
        // Some seventeen steps a frame: every other frame (a chart's redraw may add one).
        let (fast, stepping) = drawings_in_a_second(1000.0);
        assert!(
            (30..=32).contains(&fast) && stepping == 60,
            "{fast} drawings"
        );
        // The frame that finishes the run draws it, however soon after the last drawing.
        let mut l = lab(3);
        let mut pacer = Pacer::new(1000.0);
        let mut t = 0.0;
        let last = loop {
            let outcome = l.frame(Mode::Animating, t, &mut pacer, || 0.0);
            if outcome.finished {
                break outcome;
            }
            t += 1.0;
        };
        assert!(last.redraw && t > 0.0);
    }

    #[test]
    fn animated_frames_take_the_pacers_steps_and_a_saved_run_restores() {
        let mut l = lab(50);
        let mut pacer = Pacer::new(1000.0);
        l.frame(Mode::Animating, 0.0, &mut pacer, || 0.0);
        l.frame(Mode::Animating, 100.0, &mut pacer, || 0.0);
        let steps = l.training.as_ref().unwrap().run.env_steps();
        assert_eq!(steps, 101);
        let saved = l.saved_run("key").unwrap();
        let back = Snapshot::restored(saved.clone(), 16).unwrap();
        assert_eq!(back.q.values(), &saved.q[..]);
        assert!(Snapshot::restored(saved, 64).is_none());
    }
}
