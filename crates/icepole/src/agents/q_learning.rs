//! Tabular Q-learning as the lesson runs it, steppable a few environment steps at a time, and
//! its on-policy siblings SARSA and Expected SARSA on the same core ([`TdAlgorithm`]).

mod config;
mod discount_power;
mod noise;
mod rewards_line;
mod td_algorithm;
mod update;

pub use config::{Exploration, NoiseSampler, QLearningConfig, QLearningError};
pub use discount_power::discount_power;
pub use rewards_line::{NumpyWholeFloats, RewardsLine};
pub use td_algorithm::TdAlgorithm;
pub use update::QUpdate;

use alloc::vec::Vec;
use core::num::NonZeroU64;

use rand_core::Rng;

use super::q_table::argmax_random_ties;
use super::{QTable, argmax};
use crate::mdp::TabularEnvironment;
use crate::rng::{integers, random_f64};
use noise::Noise;

/// A tabular TD run on a tabular environment: the table, the episode in progress and every
/// finished episode's discounted return. Q-learning by default; SARSA and Expected SARSA share
/// all of it but the bootstrap term ([`QLearningConfig::algorithm`]).
///
/// Q-learning follows the lesson's loop exactly: per step, choose `a` (see [`Exploration`]),
/// step the environment, update `Q[s, a] <- (1 - alpha) Q[s, a] + alpha (r + gamma max Q[s',
/// .])` (with no special case for terminal states, whose rows stay 0), and add `r * gamma^t` to
/// the episode's return. The episode ends when the step is terminated or truncated. SARSA
/// chooses its next action `a'` right after the step, before the update, bootstraps from
/// `Q[s', a']` and then takes `a'`; Expected SARSA bootstraps from the epsilon-greedy mean.
///
/// All draws come from the RNG passed to each call, in this order: the reset's draw, then per
/// step the exploration draws and the environment's draw (SARSA makes the next step's
/// exploration draws right after the environment's, which is the same sequence). With the
/// lesson's noise rule and `Pcg64::seed_from_u64(seed)`, [`NoiseSampler::NumpyZiggurat`] (the
/// default) reproduces Gymnasium with `Generator.standard_normal` and the environment sharing
/// one `PCG64(seed)`, and [`NoiseSampler::LegacyPolar`] the same with NumPy's legacy `randn`
/// (scripts/gymnasium_golden.py checks both; docs/numpy-normal.md shows the Python); with
/// [`Exploration::EpsilonGreedyRandomTies`] it reproduces the three rules on Gymnasium's
/// CliffWalking drawing from one NumPy `Generator` (scripts/gymnasium_cliffwalking_golden.py).
///
/// ```
/// use icepole::agents::{QLearning, QLearningConfig, bucket_goal_counts};
/// use icepole::env::frozen_lake::FrozenLake;
/// use icepole::rng::Pcg64;
/// use rand_core::SeedableRng;
///
/// let env = FrozenLake::four_by_four(false).with_time_limit();
/// let mut run = QLearning::new(env, QLearningConfig::lesson()).unwrap();
/// let mut rng = Pcg64::seed_from_u64(0);
/// let update = run.step(&mut rng).unwrap(); // one environment step
/// assert_eq!((update.episode, update.t, update.state), (0, 0, 0));
/// run.run(&mut rng);
/// assert_eq!(run.returns().len(), 2000);
/// let counts = bucket_goal_counts(run.returns(), 10);
/// assert!(counts[9] > 190); // the deterministic lake is learnt
/// ```
#[derive(Debug, Clone)]
pub struct QLearning<E: TabularEnvironment> {
    env: E,
    config: QLearningConfig,
    q: QTable,
    noise: Noise,
    /// The current episode's index (equals the number of finished episodes).
    episode: usize,
    /// The agent's state, or `None` when the next step must reset first.
    state: Option<usize>,
    t: usize,
    discounted_return: f64,
    returns: Vec<f64>,
    /// The episode's undiscounted sum of rewards so far, and every finished episode's.
    reward_sum: f64,
    reward_sums: Vec<f64>,
    /// SARSA's action for the next step, chosen after the last one.
    next_action: Option<usize>,
    env_steps: u64,
    last_update: Option<QUpdate>,
    scores: Vec<f64>,
    /// `1 / (i / 10 + 1)` for the episode in progress, computed once per episode.
    noise_scale: f64,
}

impl<E: TabularEnvironment> QLearning<E> {
    /// A run with a zero table, checked `config`.
    pub fn new(env: E, config: QLearningConfig) -> Result<Self, QLearningError> {
        config.validate()?;
        let (n_states, n_actions) = (env.n_states(), env.n_actions());
        if n_states == 0 || n_actions == 0 {
            return Err(QLearningError::EmptyEnvironment);
        }
        Ok(Self {
            env,
            config,
            q: QTable::zeros(n_states, n_actions),
            noise: Noise::new(config.noise_sampler),
            episode: 0,
            state: None,
            t: 0,
            discounted_return: 0.0,
            returns: Vec::with_capacity(config.episodes),
            reward_sum: 0.0,
            // Grown as episodes end: `episodes` is only checked to be positive.
            reward_sums: Vec::new(),
            next_action: None,
            env_steps: 0,
            last_update: None,
            scores: alloc::vec![0.0; n_actions],
            noise_scale: 1.0,
        })
    }

    /// Takes one environment step (resetting first if an episode has to begin) and returns
    /// the update it made; `None` once every episode has run.
    pub fn step<R: Rng + ?Sized>(&mut self, rng: &mut R) -> Option<QUpdate> {
        if self.is_finished() {
            return None;
        }
        let state = match self.state {
            Some(state) => state,
            None => {
                self.t = 0;
                self.discounted_return = 0.0;
                self.reward_sum = 0.0;
                self.noise_scale = 1.0 / (self.episode as f64 / 10.0 + 1.0);
                self.env.reset(rng)
            }
        };
        let action_index = match self.next_action.take() {
            Some(chosen) => chosen,
            None => self.choose(state, rng),
        };
        let action = self.env.action(action_index)?;
        let step = self.env.step(action, rng);
        let (alpha, gamma) = (self.config.alpha, self.config.gamma);
        let old_q = self.q.get(state, action_index);
        let max_next_q = self.q.max(step.observation);
        let (next_value, next_action) =
            self.bootstrap(step.observation, step.terminated, max_next_q, rng);
        let new_q = (1.0 - alpha) * old_q + alpha * (step.reward + gamma * next_value);
        self.q.set(state, action_index, new_q);
        // `pow` only when it matters: adding `0 * gamma^t` changes nothing, and most steps pay 0.
        if step.reward != 0.0 {
            self.discounted_return += step.reward * discount_power(gamma, self.t as u64);
        }
        self.reward_sum += step.reward;
        let update = QUpdate {
            episode: self.episode,
            t: self.t,
            state,
            action: action_index,
            next_state: step.observation,
            reward: step.reward,
            old_q,
            max_next_q,
            next_value,
            next_action,
            new_q,
            terminated: step.terminated,
            truncated: step.truncated,
        };
        self.t += 1;
        self.env_steps += 1;
        if step.terminated || step.truncated {
            self.returns.push(self.discounted_return);
            self.reward_sums.push(self.reward_sum);
            self.episode += 1;
            self.state = None;
        } else {
            self.state = Some(step.observation);
            self.next_action = next_action;
        }
        self.last_update = Some(update);
        Some(update)
    }

    /// Takes up to `steps` environment steps; returns how many were taken (fewer only when
    /// the run finishes). This is the slice a frame of an animation runs.
    pub fn advance<R: Rng + ?Sized>(&mut self, steps: usize, rng: &mut R) -> usize {
        (0..steps).take_while(|_| self.step(rng).is_some()).count()
    }

    /// Runs until the current episode ends; returns its discounted return, or `None` if the
    /// run had already finished.
    pub fn run_episode<R: Rng + ?Sized>(&mut self, rng: &mut R) -> Option<f64> {
        let episode = self.episode;
        while self.episode == episode {
            self.step(rng)?;
        }
        self.returns.last().copied()
    }

    /// Runs every remaining episode.
    pub fn run<R: Rng + ?Sized>(&mut self, rng: &mut R) {
        while self.step(rng).is_some() {}
    }

    /// The rule's bootstrap term from `next_state`, and SARSA's next action (drawn here,
    /// before the update, unless the step terminated).
    #[inline]
    fn bootstrap<R: Rng + ?Sized>(
        &mut self,
        next_state: usize,
        terminated: bool,
        max_next_q: f64,
        rng: &mut R,
    ) -> (f64, Option<usize>) {
        match self.config.algorithm {
            TdAlgorithm::QLearning => (max_next_q, None),
            TdAlgorithm::Sarsa if terminated => (0.0, None),
            TdAlgorithm::Sarsa => {
                let next_action = self.choose(next_state, rng);
                (self.q.get(next_state, next_action), Some(next_action))
            }
            TdAlgorithm::ExpectedSarsa => {
                let epsilon = self.config.exploration.epsilon().unwrap_or(0.0);
                let row = self.q.row(next_state);
                (td_algorithm::epsilon_greedy_mean(row, epsilon), None)
            }
        }
    }

    /// The action for `state`: the lesson's noisy argmax or epsilon-greedy.
    fn choose<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> usize {
        let row = self.q.row(state);
        match self.config.exploration {
            Exploration::LessonNoise => {
                self.noise
                    .perturb(row, self.noise_scale, &mut self.scores, rng);
                argmax(&self.scores)
            }
            Exploration::EpsilonGreedy { epsilon } => {
                if random_f64(rng) < epsilon {
                    let n = NonZeroU64::new(row.len() as u64).unwrap_or(NonZeroU64::MIN);
                    integers(rng, n) as usize
                } else {
                    argmax(row)
                }
            }
            Exploration::EpsilonGreedyRandomTies { epsilon } => {
                if random_f64(rng) < epsilon {
                    let n = NonZeroU64::new(row.len() as u64).unwrap_or(NonZeroU64::MIN);
                    integers(rng, n) as usize
                } else {
                    argmax_random_ties(row, rng)
                }
            }
        }
    }

    /// Whether every episode has run.
    pub fn is_finished(&self) -> bool {
        self.episode >= self.config.episodes
    }

    /// The settings.
    pub fn config(&self) -> &QLearningConfig {
        &self.config
    }

    /// The table learnt so far.
    pub fn q_table(&self) -> &QTable {
        &self.q
    }

    /// The environment.
    pub fn env(&self) -> &E {
        &self.env
    }

    /// Finished episodes' returns `sum_t r_t gamma^t`, in order (the lesson's `rs`).
    pub fn returns(&self) -> &[f64] {
        &self.returns
    }

    /// Finished episodes' undiscounted sums of rewards `sum_t r_t`, in order (Sutton and
    /// Barto's "sum of rewards during episode"; the same as [`Self::returns`] for `gamma` 1).
    pub fn reward_sums(&self) -> &[f64] {
        &self.reward_sums
    }

    /// The index of the episode in progress (the number finished so far).
    pub fn episode(&self) -> usize {
        self.episode
    }

    /// The agent's state in the episode in progress, `None` between episodes.
    pub fn current_state(&self) -> Option<usize> {
        self.state
    }

    /// Environment steps taken in all.
    pub fn env_steps(&self) -> u64 {
        self.env_steps
    }

    /// The update of the last step, if any.
    pub fn last_update(&self) -> Option<&QUpdate> {
        self.last_update.as_ref()
    }
}

/// The lesson's goal counts: the returns cut into `buckets` equal runs of
/// `returns.len() / buckets` episodes (any remainder is left out, as in the lesson), and in
/// each, the number of episodes with a positive return.
///
/// ```
/// let returns = [0.0, 0.9, 0.0, 0.0, 0.5, 0.7];
/// assert_eq!(icepole::agents::bucket_goal_counts(&returns, 3), vec![1, 0, 2]);
/// ```
pub fn bucket_goal_counts(returns: &[f64], buckets: usize) -> Vec<usize> {
    let size = returns.len().checked_div(buckets).unwrap_or(0);
    (0..buckets)
        .map(|k| {
            returns[k * size..(k + 1) * size]
                .iter()
                .filter(|&&r| r > 0.0)
                .count()
        })
        .collect()
}
