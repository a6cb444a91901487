//! The training loop, one environment step at a time, following the lesson's `run()`.

use super::config::{DqnConfig, EpsilonSchedule, TargetNetwork, TrainSchedule};
use super::error::DqnError;
use super::learn::Learner;
use super::progress::Progress;
use super::replay::{ReplayBuffer, Transition};
use crate::agents::argmax;
use crate::env::Environment;
use crate::env::cart_pole::{CartPole, CartPoleConfig, Push};
use crate::env::time_limit::TimeLimit;
use crate::nn::{Activations, Adam, AdamConfig, Matrix, Mlp, NnError};
use crate::rng::{integers, random_f64};
use alloc::collections::VecDeque;
use alloc::vec::Vec;
use core::num::NonZeroU64;
use rand_core::Rng;

/// How a finished run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct DqnOutcome {
    /// The lesson's "solved after": the solving episode's index minus the window (100).
    pub solved_after: Option<usize>,
    /// The episodes played.
    pub episodes_run: usize,
    /// The environment steps taken.
    pub env_steps: u64,
    /// The progress lines, as the lesson prints them.
    pub progress: Vec<Progress>,
}

/// DQN on CartPole with a time limit, advanced a step at a time. All randomness (network
/// initialisation, exploration, replay sampling, environment resets) comes from its RNG.
#[derive(Debug, Clone)]
pub struct DqnTrainer<R> {
    config: DqnConfig,
    rng: R,
    env: TimeLimit<CartPole>,
    online: Mlp,
    target: Option<Mlp>,
    adam: Adam,
    replay: ReplayBuffer<Transition>,
    learner: Learner,
    input: Matrix,
    activations: Activations,
    observation: [f32; 4],
    episode: usize,
    episode_length: usize,
    env_steps: u64,
    /// The lesson's `self.epsilon`, multiplied by the decay after each update.
    lesson_epsilon: f64,
    latest_loss: Option<f64>,
    lengths: Vec<u32>,
    window: VecDeque<u32>,
    progress: Vec<Progress>,
    solved_after: Option<usize>,
    finished: bool,
}

impl<R: Rng> DqnTrainer<R> {
    /// A trainer for `config` (validated), its network initialised from `rng`, the first
    /// episode reset.
    pub fn new(config: DqnConfig, mut rng: R) -> Result<Self, DqnError> {
        config.validate()?;
        let online = Mlp::new(&config.layer_sizes(), &mut rng)?;
        let target = (config.target_network != TargetNetwork::None).then(|| online.clone());
        let adam = Adam::new(AdamConfig::with_lr(config.learning_rate))?;
        let mut env =
            CartPole::with_time_limit(CartPoleConfig::default(), config.max_episode_steps);
        let observation = env.reset(&mut rng);
        Ok(Self {
            replay: ReplayBuffer::new(config.replay_capacity),
            window: VecDeque::with_capacity(config.solve_window),
            lengths: Vec::with_capacity(config.episodes),
            config,
            rng,
            env,
            online,
            target,
            adam,
            learner: Learner::default(),
            input: Matrix::zeros(1, 4),
            activations: Activations::default(),
            observation,
            episode: 0,
            episode_length: 0,
            env_steps: 0,
            lesson_epsilon: 1.0,
            latest_loss: None,
            progress: Vec::new(),
            solved_after: None,
            finished: false,
        })
    }

    /// Takes up to `steps` environment steps (fewer if the run finishes) and returns how many
    /// were taken. Divergence stops training with [`DqnError::Diverged`].
    pub fn advance(&mut self, steps: usize) -> Result<usize, DqnError> {
        for taken in 0..steps {
            if self.finished {
                return Ok(taken);
            }
            self.step()?;
        }
        Ok(steps)
    }

    /// Runs to the end: solved, or out of episodes.
    pub fn run(&mut self) -> Result<DqnOutcome, DqnError> {
        while !self.finished {
            self.step()?;
        }
        Ok(self.outcome())
    }

    /// The outcome so far.
    pub fn outcome(&self) -> DqnOutcome {
        DqnOutcome {
            solved_after: self.solved_after,
            episodes_run: self.lengths.len(),
            env_steps: self.env_steps,
            progress: self.progress.clone(),
        }
    }

    /// One environment step, with whatever learning the recipe does at this point.
    pub fn step(&mut self) -> Result<(), DqnError> {
        if self.finished {
            return Ok(());
        }
        let epsilon = self.epsilon();
        // The lesson: `np.random.random() <= epsilon` explores with `action_space.sample()`.
        let action = if random_f64(&mut self.rng) <= epsilon {
            integers(&mut self.rng, NonZeroU64::MIN.saturating_add(1)) as usize
        } else {
            argmax(&self.q_values(self.observation))
        };
        let push = if action == 1 { Push::Right } else { Push::Left };
        let step = self.env.step(push, &mut self.rng);
        let episode_over = step.terminated || step.truncated;
        let done = step.terminated || (step.truncated && !self.config.bootstrap_on_truncation);
        self.replay.push(Transition {
            state: self.observation,
            action: action as u8,
            reward: step.reward,
            next_state: step.observation,
            done,
        });
        self.observation = step.observation;
        self.env_steps += 1;
        self.episode_length += 1;
        if let TrainSchedule::EverySteps {
            every,
            learning_starts,
        } = self.config.train
            && self.replay.len() >= learning_starts.max(1)
            && self.env_steps.is_multiple_of(every as u64)
        {
            self.learn()?;
        }
        if let (TargetNetwork::Hard { every }, Some(target)) =
            (self.config.target_network, &mut self.target)
            && self.env_steps.is_multiple_of(every as u64)
        {
            target.copy_params_from(&self.online)?;
        }
        if episode_over {
            self.end_episode()?;
        }
        Ok(())
    }

    /// The lesson's bookkeeping at the end of an episode: score, solved check, progress
    /// line, then (lesson recipe) the one replay of the episode.
    fn end_episode(&mut self) -> Result<(), DqnError> {
        let length = self.episode_length as u32;
        self.lengths.push(length);
        if self.window.len() == self.config.solve_window {
            self.window.pop_front();
        }
        self.window.push_back(length);
        let mean = self.trailing_mean();
        let e = self.episode;
        if mean >= self.config.solve_mean && e >= self.config.solve_window {
            self.solved_after = Some(e - self.config.solve_window);
            self.finished = true;
            return Ok(());
        }
        if e.is_multiple_of(100) {
            self.progress.push(Progress { episode: e, mean });
        }
        if self.config.train == TrainSchedule::AfterEachEpisode {
            self.learn()?;
        }
        self.episode += 1;
        self.episode_length = 0;
        if self.episode == self.config.episodes {
            self.finished = true;
        } else {
            self.observation = self.env.reset(&mut self.rng);
        }
        Ok(())
    }

    fn learn(&mut self) -> Result<(), DqnError> {
        let loss = self
            .learner
            .update(
                &self.config,
                &self.replay,
                &mut self.online,
                self.target.as_ref(),
                &mut self.adam,
                &mut self.rng,
            )
            .map_err(|e| self.diverged(e))?;
        self.latest_loss = Some(loss);
        if !self.online.is_finite() {
            return Err(self.diverged(NnError::NonFinite { what: "weights" }));
        }
        if let (TargetNetwork::Soft { tau }, Some(target)) =
            (self.config.target_network, &mut self.target)
        {
            target.soft_update_from(&self.online, tau)?;
        }
        if let EpsilonSchedule::LessonLogDecay { min, decay } = self.config.epsilon
            && self.lesson_epsilon > min
        {
            self.lesson_epsilon *= decay;
        }
        Ok(())
    }

    fn diverged(&self, e: NnError) -> DqnError {
        match e {
            NnError::NonFinite { what } => DqnError::Diverged {
                episode: self.episode,
                env_step: self.env_steps,
                what,
            },
            other => DqnError::Nn(other),
        }
    }

    /// Q(s, ·) of the online network for an observation.
    pub fn q_values(&mut self, observation: [f32; 4]) -> [f64; 2] {
        for (x, o) in self.input.as_mut_slice().iter_mut().zip(observation) {
            *x = f64::from(o);
        }
        match self.online.predict(&self.input, &mut self.activations) {
            Ok(q) => [q.as_slice()[0], q.as_slice()[1]],
            Err(_) => [f64::NAN; 2],
        }
    }

    /// The exploration rate the next step uses.
    pub fn epsilon(&self) -> f64 {
        match self.config.epsilon {
            EpsilonSchedule::LessonLogDecay { min, decay } => {
                let log_term = 1.0 - libm::log10((self.episode as f64 + 1.0) * decay);
                min.max(self.lesson_epsilon.min(log_term))
            }
            EpsilonSchedule::LinearPerStep { start, end, steps } => {
                if self.env_steps >= steps as u64 {
                    return end;
                }
                start + (self.env_steps as f64 / steps as f64) * (end - start)
            }
        }
    }

    /// The mean length of the last (up to) `solve_window` episodes; 0 before the first ends.
    pub fn trailing_mean(&self) -> f64 {
        if self.window.is_empty() {
            return 0.0;
        }
        self.window.iter().map(|&l| f64::from(l)).sum::<f64>() / self.window.len() as f64
    }

    /// The recipe.
    pub fn config(&self) -> &DqnConfig {
        &self.config
    }

    /// The loss of the latest update.
    pub fn latest_loss(&self) -> Option<f64> {
        self.latest_loss
    }

    /// How many transitions the replay holds, and its capacity.
    pub fn replay_fill(&self) -> (usize, usize) {
        (self.replay.len(), self.replay.capacity())
    }

    /// The length of every finished episode.
    pub fn episode_lengths(&self) -> &[u32] {
        &self.lengths
    }

    /// The lesson's progress lines so far.
    pub fn progress(&self) -> &[Progress] {
        &self.progress
    }

    /// The current episode's index and its steps so far.
    pub fn episode(&self) -> (usize, usize) {
        (self.episode, self.episode_length)
    }

    /// Environment steps taken.
    pub fn env_steps(&self) -> u64 {
        self.env_steps
    }

    /// Whether the run is over (solved, or out of episodes).
    pub fn is_finished(&self) -> bool {
        self.finished
    }

    /// The lesson's "solved after", once solved.
    pub fn solved_after(&self) -> Option<usize> {
        self.solved_after
    }

    /// The environment, for drawing the cart and pole.
    pub fn env(&self) -> &TimeLimit<CartPole> {
        &self.env
    }

    /// The current observation.
    pub fn observation(&self) -> [f32; 4] {
        self.observation
    }

    /// The online network.
    pub fn network(&self) -> &Mlp {
        &self.online
    }
}
