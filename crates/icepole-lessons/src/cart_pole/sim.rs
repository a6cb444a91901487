//! The CartPole lesson's simulation, without Yew: the core's CartPole-v0 (a 200-step time
//! limit), the learner's pushes or a random agent's, the last two states for smooth drawing,
//! and the length of every finished episode. Seeded, so a link replays the same episodes.

use core::num::NonZeroU64;

use icepole::env::Environment;
use icepole::env::cart_pole::{CartPole, Push};
use icepole::rng::{Pcg64, integers};
use rand_core::SeedableRng;

/// CartPole-v0's time limit: an episode is cut short after this many steps.
pub const MAX_STEPS: u32 = 200;
/// The random agent picks one of two actions.
const ACTIONS: NonZeroU64 = NonZeroU64::new(2).unwrap();

/// How the last episode ended, if it has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ending {
    /// Still running.
    Running,
    /// The pole passed 12 degrees or the cart left the track.
    Terminated,
    /// The pole stayed up for the whole time limit.
    Truncated,
}

/// One CartPole episode after another, with their lengths.
#[derive(Debug, Clone)]
pub struct CartPoleSim {
    env: CartPole,
    env_rng: Pcg64,
    agent_rng: Pcg64,
    previous: [f64; 4],
    steps: u32,
    ending: Ending,
    last_push: Option<Push>,
    lengths: Vec<u32>,
    /// Resets so far, the first included: the episode under way is number `resets - 1`.
    resets: usize,
    /// This episode's pushes, the learner's and the random agent's, in order.
    pushes: Vec<Push>,
}

impl CartPoleSim {
    /// A fresh simulation whose resets draw from `seed` and whose random agent draws from a
    /// second stream derived from it.
    pub fn new(seed: u64) -> Self {
        let mut sim = CartPoleSim {
            env: CartPole::default(),
            env_rng: Pcg64::seed_from_u64(seed),
            agent_rng: Pcg64::seed_from_u64(seed.wrapping_add(1)),
            previous: [0.0; 4],
            steps: 0,
            ending: Ending::Running,
            last_push: None,
            lengths: Vec::new(),
            resets: 0,
            pushes: Vec::new(),
        };
        sim.reset();
        sim
    }

    /// Starts a new episode (the finished one's length is already recorded).
    pub fn reset(&mut self) {
        self.env.reset(&mut self.env_rng);
        self.previous = self.env.state();
        self.steps = 0;
        self.ending = Ending::Running;
        self.last_push = None;
        self.resets += 1;
        self.pushes.clear();
    }

    /// Pushes the cart for one 20 ms step; a push after the episode ended starts a new one.
    pub fn push(&mut self, push: Push) -> Ending {
        if self.ending != Ending::Running {
            self.reset();
        }
        self.previous = self.env.state();
        let step = self.env.step(push, &mut self.env_rng);
        self.steps += 1;
        self.last_push = Some(push);
        self.pushes.push(push);
        self.ending = if step.terminated {
            Ending::Terminated
        } else if step.truncated || self.steps >= MAX_STEPS {
            Ending::Truncated
        } else {
            Ending::Running
        };
        if self.ending != Ending::Running {
            self.lengths.push(self.steps);
        }
        self.ending
    }

    /// One step of the random agent: left or right with equal chance, as
    /// `env.action_space.sample()` would pick.
    pub fn random_step(&mut self) -> Ending {
        let pick = integers(&mut self.agent_rng, ACTIONS);
        self.push(if pick == 1 { Push::Right } else { Push::Left })
    }

    /// Runs the random agent until `episodes` more episodes have finished.
    pub fn run_random_episodes(&mut self, episodes: usize) {
        let target = self.lengths.len() + episodes;
        while self.lengths.len() < target {
            self.random_step();
        }
    }

    /// The state now, `[x, x_dot, theta, theta_dot]`.
    pub fn state(&self) -> [f64; 4] {
        self.env.state()
    }

    /// What the agent sees now: the state cast to `f32`, as Gymnasium returns it.
    pub fn observation(&self) -> [f32; 4] {
        self.env.observation()
    }

    /// The state one step ago (for drawing between the two).
    pub fn previous(&self) -> [f64; 4] {
        self.previous
    }

    /// Steps taken in this episode.
    pub fn steps(&self) -> u32 {
        self.steps
    }

    /// How this episode stands.
    pub fn ending(&self) -> Ending {
        self.ending
    }

    /// The last push, if any in this episode.
    pub fn last_push(&self) -> Option<Push> {
        self.last_push
    }

    /// The episode under way (or just ended), counted from 0: how many starting states the
    /// seed's generator gave before this one's.
    pub fn episode(&self) -> usize {
        self.resets.saturating_sub(1)
    }

    /// This episode's pushes so far, in order.
    pub fn pushes(&self) -> &[Push] {
        &self.pushes
    }

    /// The length of every finished episode, oldest first.
    pub fn lengths(&self) -> &[u32] {
        &self.lengths
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_random_episodes() {
        let (mut a, mut b) = (CartPoleSim::new(7), CartPoleSim::new(7));
        a.run_random_episodes(20);
        b.run_random_episodes(20);
        assert_eq!(a.lengths(), b.lengths());
        let mut c = CartPoleSim::new(8);
        c.run_random_episodes(20);
        assert_ne!(a.lengths(), c.lengths());
    }

    #[test]
    fn a_random_agent_drops_the_pole_within_a_few_dozen_steps() {
        let mut sim = CartPoleSim::new(0);
        sim.run_random_episodes(200);
        let mean = sim.lengths().iter().sum::<u32>() as f64 / 200.0;
        // Gymnasium's random agent averages about 22 steps on CartPole.
        assert!((15.0..30.0).contains(&mean), "mean length {mean}");
        assert!(sim.lengths().iter().all(|&l| (1..=MAX_STEPS).contains(&l)));
    }

    #[test]
    fn always_pushing_right_tips_the_pole_left_and_a_push_after_the_end_restarts() {
        let mut sim = CartPoleSim::new(1);
        while sim.push(Push::Right) == Ending::Running {}
        assert_eq!(sim.ending(), Ending::Terminated);
        assert!(sim.state()[2] < 0.0, "pushing right leans the pole left");
        assert_eq!(sim.lengths().len(), 1);
        sim.push(Push::Left);
        assert_eq!((sim.steps(), sim.ending()), (1, Ending::Running));
    }
}
