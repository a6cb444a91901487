//! One animation frame of the DQN lesson, planned without a browser: the cart replays the
//! last drawn training episode (or the greedy policy acts), then, when the run moved on, the
//! charts, the network and the Q bars are redrawn, one panel per frame while training so no
//! frame pays for all of them. Training runs elsewhere (a worker) and arrives as reports
//! ([`DqnStage::apply`]), so a frame never waits on it.

use crate::animation::{StepClock, Throttle};
use crate::cart_pole::sim::{CartPoleSim, Ending};

use super::mirror::DqnMirror;
use super::report::DqnReport;

/// The charts are redrawn at most this often while training (ms).
const CHART_INTERVAL_MS: f64 = 250.0;
/// The read-outs follow the greedy policy at most this often (ms).
const GREEDY_READOUT_MS: f64 = 100.0;
/// A replay pauses this many 50 Hz steps on its last state before it starts again.
const REPLAY_PAUSE_STEPS: usize = 25;

/// One of the lesson's drawings besides the cart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// Survival time per episode.
    Survival,
    /// The loss per episode.
    Loss,
    /// Epsilon per episode.
    Epsilon,
    /// The replay memory's fill per episode.
    ReplayFill,
    /// The network's weights and activations, and the Q bars, for the state shown.
    NetworkAndQ,
}

impl Panel {
    /// Every panel, in the order they are redrawn.
    pub const ALL: [Panel; 5] = [
        Panel::Survival,
        Panel::Loss,
        Panel::Epsilon,
        Panel::ReplayFill,
        Panel::NetworkAndQ,
    ];
}

/// What the cart canvas shows.
#[derive(Debug)]
pub enum Show {
    /// The most recent drawn training episode, replayed at 50 Hz from step `at`.
    Replay {
        /// The episode's index.
        episode: usize,
        /// Its states, one per step.
        states: Vec<[f64; 4]>,
        /// The step on screen.
        at: usize,
    },
    /// The greedy policy acting live.
    Greedy(Box<CartPoleSim>),
    /// Nothing yet.
    Idle,
}

/// What a frame should draw.
#[derive(Debug, Clone, PartialEq)]
pub struct FramePlan {
    /// The cart's state to draw, if there is one to show.
    pub scene: Option<[f64; 4]>,
    /// The panels to redraw this frame.
    pub panels: Vec<Panel>,
    /// Whether the DOM read-outs (status, progress, log) changed.
    pub refresh: bool,
}

/// Everything the lesson's frame loop and controls share.
pub struct DqnStage {
    /// The page's copy of the run.
    pub run: DqnMirror,
    /// Whether training is running (not paused, not finished).
    pub training: bool,
    /// What the cart canvas shows.
    pub show: Show,
    /// Training was paused and the network as it stands has not arrived yet: the greedy
    /// policy waits for it, so it acts with the network training stopped at.
    awaiting_network: bool,
    clock: StepClock,
    /// The episode count the charts last showed, and the pace of their redraws.
    charted: Option<usize>,
    charts: Throttle,
    greedy_readouts: Throttle,
    /// Panels still to redraw, one per frame while training.
    pending: Vec<Panel>,
}

impl DqnStage {
    /// A stage for `run`, not training yet.
    pub fn new(run: DqnMirror) -> Self {
        DqnStage {
            run,
            training: false,
            show: Show::Idle,
            awaiting_network: false,
            clock: StepClock::default(),
            charted: None,
            charts: Throttle::new(CHART_INTERVAL_MS),
            greedy_readouts: Throttle::new(GREEDY_READOUT_MS),
            pending: Vec::new(),
        }
    }

    /// Starts or pauses training (a finished run stays finished); returns whether it trains
    /// now, for the caller to tell the worker.
    pub fn toggle_training(&mut self) -> bool {
        let was = self.training;
        self.training = !self.training && !self.run.finished();
        self.awaiting_network = was && !self.training;
        self.clock.pause();
        self.training
    }

    /// Takes in a report of the worker's: the run moves on, and a finished run stops
    /// training. A report that does not fit is an error and changes nothing.
    pub fn apply(&mut self, report: DqnReport) -> Result<(), String> {
        let paused = report.paused;
        self.run.apply(report)?;
        if paused || self.run.finished() {
            self.awaiting_network = false;
        }
        if self.run.finished() {
            self.training = false;
        }
        Ok(())
    }

    /// Ends the run with `message` (the worker stopped).
    pub fn fail(&mut self, message: String) {
        self.run.fail(message);
        self.training = false;
        self.awaiting_network = false;
    }

    /// Stops training and lets the greedy policy act on a fresh episode whose start is drawn
    /// from `seed`; returns whether training was running, for the caller to pause the worker.
    pub fn watch_greedy(&mut self, seed: u64) -> bool {
        let was = self.training;
        if was {
            self.toggle_training();
        }
        self.show = Show::Greedy(Box::new(CartPoleSim::new(seed)));
        was
    }

    /// One line on what is happening: the greedy policy's episode, or the training's state.
    pub fn status(&self) -> String {
        match &self.show {
            Show::Greedy(sim) => match sim.ending() {
                Ending::Running => format!("Greedy policy: step {} of at most 200.", sim.steps()),
                Ending::Terminated => {
                    format!("Greedy policy: the pole fell after {} steps.", sim.steps())
                }
                Ending::Truncated => {
                    "Greedy policy: step 200 of 200, balanced to the time limit.".to_string()
                }
            },
            _ => self.run.status_line(),
        }
    }

    /// The state on the cart canvas now, and the one a step before (to draw between them).
    pub fn shown_states(&self) -> Option<([f64; 4], [f64; 4])> {
        match &self.show {
            Show::Replay { states, at, .. } if !states.is_empty() => {
                let now = (*at).min(states.len() - 1);
                Some((states[now.saturating_sub(1)], states[now]))
            }
            Show::Greedy(sim) => Some((sim.previous(), sim.state())),
            _ => None,
        }
    }

    /// Advances the cart canvas by `steps` 50 Hz steps: the replay moves on (and jumps to a
    /// newer drawn episode when it ends), the greedy policy acts.
    fn advance_show(&mut self, steps: u32) {
        let newest = self.run.last_drawn_episode();
        match &mut self.show {
            Show::Replay {
                episode,
                states,
                at,
            } => {
                *at += steps as usize;
                if *at >= states.len() + REPLAY_PAUSE_STEPS {
                    if let Some((e, s)) = newest.filter(|(e, _)| *e != *episode) {
                        (*episode, *states, *at) = (e, s.to_vec(), 0);
                    } else {
                        *at = 0;
                    }
                }
            }
            Show::Greedy(_) if self.awaiting_network => {}
            Show::Greedy(sim) => {
                for _ in 0..steps {
                    if sim.ending() != Ending::Running {
                        break;
                    }
                    let push = self.run.greedy_action(sim.observation());
                    sim.push(push);
                }
            }
            Show::Idle => {
                if let Some((e, s)) = newest {
                    self.show = Show::Replay {
                        episode: e,
                        states: s.to_vec(),
                        at: 0,
                    };
                }
            }
        }
    }

    /// Plans the frame at `timestamp` (ms): moves the cart on, and picks the panels to redraw.
    /// With `smooth`, the cart is drawn between its last two states (off when the learner
    /// asked for less motion).
    pub fn plan_frame(&mut self, timestamp: f64, smooth: bool) -> FramePlan {
        let (steps, alpha) = self.clock.tick(timestamp);
        let shown_before = self.shown_states().map(|(_, now)| now);
        self.advance_show(steps);
        let shown = self.shown_states();
        let scene = shown.map(|(before, now)| {
            if smooth {
                crate::cart_pole::interpolate(before, now, alpha)
            } else {
                now
            }
        });
        let mut refresh = false;
        if matches!(self.show, Show::Greedy(_))
            && steps > 0
            && self.greedy_readouts.take(timestamp, false)
        {
            refresh = true;
        }
        let episodes = self.run.episodes_done();
        if self.charted != Some(episodes) && self.charts.take(timestamp, !self.training) {
            self.pending = Panel::ALL.to_vec();
            self.charted = Some(episodes);
            refresh = true;
        }
        let panels = if self.pending.is_empty() {
            // The greedy policy is acting: keep its Q bars and activations live.
            let moved = shown_before != shown.map(|(_, now)| now);
            if !self.training && moved {
                vec![Panel::NetworkAndQ]
            } else {
                Vec::new()
            }
        } else if self.training {
            vec![self.pending.remove(0)]
        } else {
            core::mem::take(&mut self.pending)
        };
        FramePlan {
            scene,
            panels,
            refresh,
        }
    }

    /// Forgets which panels are drawn, so the next frame redraws every one (after a network
    /// was loaded, say).
    pub fn redraw_all(&mut self) {
        self.charted = None;
        self.charts = Throttle::new(CHART_INTERVAL_MS);
    }
}

#[cfg(test)]
mod tests {
    use core::cell::Cell;

    use super::*;
    use crate::dqn::lesson_job::DqnLessonJob;
    use crate::dqn::params::{Overrides, Recipe};

    fn stage_and_job() -> (DqnStage, DqnLessonJob) {
        let o = Overrides::default();
        (
            DqnStage::new(DqnMirror::new(Recipe::Improved, &o, 5).unwrap()),
            DqnLessonJob::new(Recipe::Improved, &o, 5, 1).unwrap(),
        )
    }

    /// A clock that moves on by `step` ms each time it is read.
    fn ticking(step: f64) -> impl Fn() -> f64 {
        let t = Cell::new(0.0);
        move || {
            t.set(t.get() + step);
            t.get()
        }
    }

    #[test]
    fn paused_the_panels_are_drawn_at_once_and_training_spreads_them_over_frames() {
        let (mut st, mut job) = stage_and_job();
        let plan = st.plan_frame(0.0, true);
        assert_eq!(plan.panels, Panel::ALL);
        assert!(plan.refresh);
        assert!(
            st.plan_frame(16.0, true).panels.is_empty(),
            "nothing changed"
        );
        assert!(st.toggle_training());
        // Reports arrive; the next chart is due 250 ms after the last.
        let now = ticking(0.5);
        while st.run.episodes_done() == 0 {
            st.plan_frame(32.0, true);
            st.apply(job.run_for(5.0, &now)).unwrap();
        }
        let frames: Vec<Vec<Panel>> = (0..6)
            .map(|i| st.plan_frame(300.0 + 16.0 * f64::from(i), true).panels)
            .collect();
        assert_eq!(
            frames.concat(),
            Panel::ALL,
            "one panel per frame, each once: {frames:?}"
        );
        assert!(frames.iter().all(|f| f.len() <= 1));
    }

    #[test]
    fn a_finished_or_failed_run_stops_training_and_cannot_start_again() {
        let (mut st, _) = stage_and_job();
        assert!(st.toggle_training());
        st.fail("The worker stopped.".into());
        assert!(!st.training);
        assert!(!st.toggle_training(), "a failed run stays stopped");
        assert_eq!(st.status(), "The worker stopped.");
        assert_eq!(
            st.run.log().last().map(String::as_str),
            Some("The worker stopped.")
        );
    }

    #[test]
    fn the_replay_shows_a_drawn_episode_and_the_greedy_policy_waits_for_the_paused_network() {
        let (mut st, mut job) = stage_and_job();
        st.toggle_training();
        let now = ticking(0.5);
        while st.run.last_drawn_episode().is_none() {
            st.apply(job.run_for(5.0, &now)).unwrap();
        }
        st.plan_frame(0.0, false);
        let (_, first) = st.shown_states().unwrap();
        let (_, states) = st.run.last_drawn_episode().unwrap();
        assert_eq!(first, states[0]);
        assert!(st.watch_greedy(7), "training was running");
        assert!(!st.training);
        st.plan_frame(1000.0, false);
        st.plan_frame(1100.0, false);
        assert!(st.status().contains("step 0 of"), "{}", st.status());
        // The worker's answer to the pause carries the network; then the policy acts.
        st.apply(job.report(now(), true)).unwrap();
        st.plan_frame(1200.0, false);
        st.plan_frame(1300.0, false);
        assert!(st.status().starts_with("Greedy policy"), "{}", st.status());
        assert!(!st.status().contains("step 0 of"), "{}", st.status());
    }
}
