//! The DQN lesson's run where it trains (a worker, or the page's main thread when there are
//! no workers): the core's [`DqnTrainer`] built from a recipe and the learner's overrides,
//! stepped a few environment steps at a time, plus what the page draws beside it: per-episode
//! epsilon, loss and replay fill for the charts, the states of every Nth episode for the
//! replay on the canvas, and the lesson's log lines. The page keeps a copy built from its
//! reports ([`DqnMirror`](super::mirror::DqnMirror)).

use icepole::agents::dqn::DqnTrainer;
use icepole::nn::Mlp;
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use super::params::{Overrides, Recipe};

/// A DQN run with everything the page draws.
pub struct DqnSession {
    trainer: DqnTrainer<Pcg64>,
    draw_every: u32,
    epsilons: Vec<f64>,
    losses: Vec<f64>,
    fills: Vec<f64>,
    episode_epsilon: f64,
    recording: Option<(usize, Vec<[f64; 4]>)>,
    drawn: Option<(usize, Vec<[f64; 4]>)>,
    error: Option<String>,
}

impl DqnSession {
    /// A run of `recipe` with `overrides`, every random draw from `seed`; every
    /// `draw_every`th episode is kept for the canvas. An invalid setting is an error that
    /// names it.
    pub fn new(
        recipe: Recipe,
        overrides: &Overrides,
        seed: u64,
        draw_every: u32,
    ) -> Result<Self, String> {
        let trainer = DqnTrainer::new(overrides.apply_to(recipe), Pcg64::seed_from_u64(seed))
            .map_err(|e| format!("Cannot train with these settings: {e}."))?;
        let episode_epsilon = trainer.epsilon();
        let first = trainer.env().inner().state();
        Ok(DqnSession {
            trainer,
            draw_every: draw_every.max(1),
            epsilons: Vec::new(),
            losses: Vec::new(),
            fills: Vec::new(),
            episode_epsilon,
            recording: Some((0, vec![first])),
            drawn: None,
            error: None,
        })
    }

    /// Draws every `n`th episode from the next one on.
    pub fn set_draw_every(&mut self, n: u32) {
        self.draw_every = n.max(1);
    }

    /// Takes up to `steps` environment steps; `false` once the run is over.
    pub fn advance(&mut self, steps: u32) -> bool {
        for _ in 0..steps {
            if self.finished() {
                return false;
            }
            let before = self.trainer.episode_lengths().len();
            if let Err(e) = self.trainer.step() {
                self.error = Some(format!("Training stopped: {e}."));
                return false;
            }
            let state = self.trainer.env().inner().state();
            let ended = self.trainer.episode_lengths().len() > before;
            if let Some((_, states)) = &mut self.recording
                && !ended
            {
                states.push(state);
            }
            if ended {
                self.end_episode(state);
            }
        }
        !self.finished()
    }

    /// Book-keeping after an episode ended; `first_state` starts the next one.
    fn end_episode(&mut self, first_state: [f64; 4]) {
        self.epsilons.push(self.episode_epsilon);
        self.losses
            .push(self.trainer.latest_loss().unwrap_or(f64::NAN));
        self.fills.push(self.trainer.replay_fill().0 as f64);
        self.episode_epsilon = self.trainer.epsilon();
        if let Some(done) = self.recording.take() {
            self.drawn = Some(done);
        }
        let next = self.trainer.episode_lengths().len();
        if next.is_multiple_of(self.draw_every as usize) && !self.trainer.is_finished() {
            self.recording = Some((next, vec![first_state]));
        }
    }

    /// Whether the run is over: solved, out of episodes, or stopped by an error.
    pub fn finished(&self) -> bool {
        self.trainer.is_finished() || self.error.is_some()
    }

    /// Episodes finished.
    pub fn episodes_done(&self) -> usize {
        self.trainer.episode_lengths().len()
    }

    /// Episodes the run may take at most.
    pub fn max_episodes(&self) -> usize {
        self.trainer.config().episodes
    }

    /// The trailing mean survival that counts as solved (195 on CartPole-v0).
    pub fn solve_mean(&self) -> f64 {
        self.trainer.config().solve_mean
    }

    /// Each finished episode's length.
    pub fn lengths(&self) -> &[u32] {
        self.trainer.episode_lengths()
    }

    /// The latest update's loss at each episode's end (NaN before the first update).
    pub fn losses(&self) -> &[f64] {
        &self.losses
    }

    /// Epsilon at the start of each episode.
    pub fn epsilons(&self) -> &[f64] {
        &self.epsilons
    }

    /// The replay memory's length at each episode's end.
    pub fn replay_fills(&self) -> &[f64] {
        &self.fills
    }

    /// The replay memory's capacity.
    pub fn replay_capacity(&self) -> usize {
        self.trainer.replay_fill().1
    }

    /// The newest finished drawn episode: its index and its states.
    pub fn last_drawn_episode(&self) -> Option<(usize, &[[f64; 4]])> {
        self.drawn.as_ref().map(|(e, s)| (*e, s.as_slice()))
    }

    /// The network being trained.
    pub fn network(&self) -> &Mlp {
        self.trainer.network()
    }

    /// Environment steps taken.
    pub fn env_steps(&self) -> u64 {
        self.trainer.env_steps()
    }

    /// Why training stopped early, if it did.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// The lesson's printed lines: the trailing mean every 100 episodes, then the verdict.
    pub fn log(&self) -> Vec<String> {
        let mut lines: Vec<String> = self
            .trainer
            .progress()
            .iter()
            .map(ToString::to_string)
            .collect();
        if let Some(after) = self.trainer.solved_after() {
            let window = self.trainer.config().solve_window;
            lines.push(format!(
                "Ran {} episodes. Solved after {after} trials ✔",
                after + window
            ));
        } else if self.trainer.is_finished() {
            lines.push(format!(
                "Did not solve after {} episodes 😞",
                self.episodes_done().saturating_sub(1)
            ));
        }
        lines.extend(self.error.clone());
        lines
    }

    /// One line on the run: episode, epsilon, replay fill, loss, environment steps.
    pub fn status_line(&self) -> String {
        if let Some(e) = &self.error {
            return e.clone();
        }
        let (fill, capacity) = self.trainer.replay_fill();
        let loss = self
            .trainer
            .latest_loss()
            .map_or("none yet".to_string(), |l| format!("{l:.4}"));
        format!(
            "Episode {}, epsilon {:.3}, replay {fill} of {capacity}, loss {loss}, {} steps, trailing mean {:.1}",
            self.trainer.episode().0,
            self.trainer.epsilon(),
            self.trainer.env_steps(),
            self.trainer.trailing_mean()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dqn::params::DqnParam;
    use icepole::agents::dqn::PythonFloat;

    #[test]
    fn the_core_rejects_what_it_cannot_run_and_says_why() {
        let mut o = Overrides::default();
        o.set(DqnParam::ReplayCapacity, 10.0);
        let err = DqnSession::new(Recipe::Improved, &o, 0, 10).err().unwrap();
        assert!(err.contains("learning_starts"), "{err}");
    }

    #[test]
    fn a_seed_reproduces_the_run_and_every_nth_episode_is_kept() {
        let run = |seed| {
            let mut s = DqnSession::new(Recipe::Lesson, &Overrides::default(), seed, 5).unwrap();
            while s.episodes_done() < 12 {
                s.advance(7);
            }
            s
        };
        let (a, b) = (run(3), run(3));
        assert_eq!(a.lengths(), b.lengths());
        assert_eq!(a.network().to_json(), b.network().to_json());
        let (e, states) = a.last_drawn_episode().unwrap();
        assert_eq!(e % 5, 0);
        assert_eq!(states.len(), a.lengths()[e] as usize);
        assert_eq!(a.epsilons()[0], 1.0);
        assert_eq!(a.losses().len(), a.episodes_done());
    }

    #[test]
    fn log_lines_print_means_as_python_does() {
        let python_float = |x: f64| PythonFloat(x).to_string();
        assert_eq!(python_float(33.0), "33.0");
        assert_eq!(python_float(22.06), "22.06");
    }
}
