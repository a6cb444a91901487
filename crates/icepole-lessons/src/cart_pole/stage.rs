//! The CartPole lesson frame by frame: the random agent takes the 50 Hz steps due, the cart
//! is drawn between its last two states, the chart is redrawn when an episode has finished,
//! and the read-out follows at most ten times a second (it is DOM, and costly to refresh).

use icepole::env::cart_pole::Push;

use super::sim::{CartPoleSim, Ending, MAX_STEPS};
use crate::animation::{StepClock, Throttle};

/// The read-out is refreshed at most this often while the agent plays (ms).
const READOUT_INTERVAL_MS: f64 = 100.0;

/// What the animation loop and the controls share.
#[derive(Debug)]
pub struct CartPoleStage {
    /// The episodes so far.
    pub sim: CartPoleSim,
    /// Whether the random agent is playing.
    pub playing: bool,
    seed: u64,
    clock: StepClock,
    charted: Option<usize>,
    readouts: Throttle,
}

/// What a frame should draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FramePlan {
    /// The cart's state to draw.
    pub scene: [f64; 4],
    /// Whether an episode finished since the chart was drawn.
    pub chart: bool,
    /// Whether the DOM read-out should be refreshed.
    pub refresh: bool,
}

impl CartPoleStage {
    /// A fresh stage whose episodes are drawn from `seed`.
    pub fn new(seed: u64) -> CartPoleStage {
        CartPoleStage {
            sim: CartPoleSim::new(seed),
            playing: false,
            seed,
            clock: StepClock::default(),
            charted: None,
            readouts: Throttle::new(READOUT_INTERVAL_MS),
        }
    }

    /// Back to the first episode of the seed, nothing played.
    pub fn reset(&mut self) {
        *self = CartPoleStage::new(self.seed);
    }

    /// The learner pushes (which stops the random agent).
    pub fn push(&mut self, push: Push) {
        self.playing = false;
        self.sim.push(push);
    }

    /// Starts or pauses the random agent.
    pub fn toggle_playing(&mut self) {
        self.playing = !self.playing;
        self.clock.pause();
    }

    /// One step of the random agent (which stops it playing).
    pub fn step_random(&mut self) {
        self.playing = false;
        self.sim.random_step();
    }

    /// A hundred more random episodes at once.
    pub fn run_hundred(&mut self) {
        self.playing = false;
        self.sim.run_random_episodes(100);
    }

    /// Plans the frame at `timestamp` (ms); with `smooth`, the cart is drawn between its last
    /// two states while the agent plays.
    pub fn plan_frame(&mut self, timestamp: f64, smooth: bool) -> FramePlan {
        let (steps, alpha) = self.clock.tick(timestamp);
        let mut moved = false;
        if self.playing {
            for _ in 0..steps {
                self.sim.random_step();
                moved = true;
            }
        }
        let scene = if smooth && self.playing {
            super::interpolate(self.sim.previous(), self.sim.state(), alpha)
        } else {
            self.sim.state()
        };
        let finished = self.sim.lengths().len();
        let chart = self.charted != Some(finished);
        self.charted = Some(finished);
        let refresh = moved && self.readouts.take(timestamp, false);
        FramePlan {
            scene,
            chart,
            refresh,
        }
    }

    /// The status line under the cart.
    pub fn status(&self) -> String {
        match self.sim.ending() {
            Ending::Running => format!("Step {} of at most {MAX_STEPS}.", self.sim.steps()),
            Ending::Terminated => format!(
                "The episode ended after {} steps: the pole passed 12° or the cart left the \
                 track. Push again to start a new one.",
                self.sim.steps()
            ),
            Ending::Truncated => {
                format!("The pole stayed up for all {MAX_STEPS} steps. A perfect episode.")
            }
        }
    }

    /// The tally under the chart.
    pub fn summary(&self) -> String {
        let lengths = self.sim.lengths();
        let mean = if lengths.is_empty() {
            String::from("none yet")
        } else {
            let total: f64 = lengths.iter().map(|&l| f64::from(l)).sum();
            format!("{:.1} steps", total / lengths.len() as f64)
        };
        format!("Episodes finished: {}. Mean length: {mean}.", lengths.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn playing_steps_at_fifty_hertz_and_the_chart_follows_finished_episodes() {
        let mut st = CartPoleStage::new(3);
        assert!(
            st.plan_frame(0.0, true).chart,
            "the empty chart is drawn once"
        );
        st.toggle_playing();
        let mut charts = 0;
        for frame in 1..=600 {
            let plan = st.plan_frame(f64::from(frame) * 1000.0 / 60.0, true);
            charts += usize::from(plan.chart);
        }
        assert_eq!(
            st.sim.lengths().len(),
            charts,
            "one redraw per finished episode"
        );
        let running = if st.sim.ending() == Ending::Running {
            st.sim.steps()
        } else {
            0
        };
        let steps: u32 = st.sim.lengths().iter().sum::<u32>() + running;
        // 599 frame intervals of a 60 Hz display: ten seconds less one frame, at 50 Hz.
        assert_eq!(steps, 499);
        assert!(
            st.summary()
                .starts_with(&format!("Episodes finished: {charts}."))
        );
    }

    #[test]
    fn a_push_stops_the_agent_and_reset_replays_the_seed() {
        let mut st = CartPoleStage::new(9);
        st.toggle_playing();
        st.push(Push::Right);
        assert!(!st.playing);
        assert_eq!(st.status(), "Step 1 of at most 200.");
        st.run_hundred();
        let lengths = st.sim.lengths().to_vec();
        st.reset();
        st.run_hundred();
        assert_ne!(
            st.sim.lengths(),
            &lengths[..],
            "the push changed the first episode"
        );
        let mut again = CartPoleStage::new(9);
        again.run_hundred();
        assert_eq!(st.sim.lengths(), again.sim.lengths());
    }
}
