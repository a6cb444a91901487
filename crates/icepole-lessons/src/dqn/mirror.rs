//! The page's copy of the DQN lesson's run, built from the reports of the worker that trains
//! it: the charts' series, the drawn episodes, the log and status, and a copy of the network
//! (exact, see [`NetworkWeights`](super::report::NetworkWeights)) for the Q bars, the
//! activations and the greedy policy. It never trains, so the page's bundle does not carry
//! the trainer: before the first report the network is the one the trainer starts from, drawn
//! from the seed as the trainer draws it.

use icepole::agents::dqn::DqnConfig;
use icepole::env::cart_pole::Push;
use icepole::nn::Mlp;
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use super::forward::layer_outputs;
use super::params::{Overrides, Recipe};
use super::report::{DqnReport, DrawnEpisode};

/// The page's copy of the run.
pub struct DqnMirror {
    config: DqnConfig,
    network: Mlp,
    lengths: Vec<u32>,
    epsilons: Vec<f64>,
    losses: Vec<f64>,
    fills: Vec<f64>,
    drawn: Option<DrawnEpisode>,
    log: Vec<String>,
    status: Option<String>,
    env_steps: u64,
    finished: bool,
    error: Option<String>,
    /// A network loaded from a file or storage acts instead of the trained one.
    loaded: bool,
}

impl DqnMirror {
    /// The run of `recipe` with `overrides` from `seed` before it trains: its network is the
    /// trainer's first (the trainer draws it from the seed before anything else). A setting
    /// the core rejects is an error that names it.
    pub fn new(recipe: Recipe, overrides: &Overrides, seed: u64) -> Result<Self, String> {
        let config = overrides.apply_to(recipe);
        let network = config
            .validate()
            .map_err(|e| e.to_string())
            .and_then(|()| {
                Mlp::new(&config.layer_sizes(), &mut Pcg64::seed_from_u64(seed))
                    .map_err(|e| e.to_string())
            })
            .map_err(|e| format!("Cannot train with these settings: {e}."))?;
        Ok(DqnMirror {
            config,
            network,
            lengths: Vec::new(),
            epsilons: Vec::new(),
            losses: Vec::new(),
            fills: Vec::new(),
            drawn: None,
            log: Vec::new(),
            status: None,
            env_steps: 0,
            finished: false,
            error: None,
            loaded: false,
        })
    }

    /// Takes in a report. One that does not follow on from the ones before (an episode lost
    /// or repeated), or whose weights do not fit, changes nothing and is an error.
    pub fn apply(&mut self, report: DqnReport) -> Result<(), String> {
        if self.loaded {
            return Ok(());
        }
        if report.first_episode != self.lengths.len() {
            return Err("a report did not follow on from the ones before it".into());
        }
        let network = report.network.as_ref().map(|w| w.to_mlp()).transpose()?;
        if let Some(net) = network {
            if net.sizes() != self.network.sizes() {
                return Err("a report's network has another shape".into());
            }
            self.network = net;
        }
        self.lengths.extend(report.lengths);
        self.epsilons.extend(report.epsilons);
        self.losses.extend(report.losses);
        self.fills.extend(report.fills);
        if report.drawn.is_some() {
            self.drawn = report.drawn;
        }
        self.log = report.log;
        self.status = Some(report.status);
        self.env_steps = report.env_steps;
        self.finished = report.finished;
        self.error = report.error;
        Ok(())
    }

    /// Ends the run with `message` (a worker that stopped): it shows in the status and log.
    pub fn fail(&mut self, message: String) {
        self.log.push(message.clone());
        self.error = Some(message);
        self.finished = true;
    }

    /// Whether the run is over: solved, out of episodes, stopped by an error, or replaced by
    /// a loaded network.
    pub fn finished(&self) -> bool {
        self.finished || self.error.is_some() || self.loaded
    }

    /// Episodes finished.
    pub fn episodes_done(&self) -> usize {
        self.lengths.len()
    }

    /// Environment steps the trainer has taken, as last reported.
    pub fn env_steps(&self) -> u64 {
        self.env_steps
    }

    /// Episodes the run may take at most.
    pub fn max_episodes(&self) -> usize {
        self.config.episodes
    }

    /// The trailing mean survival that counts as solved (195 on CartPole-v0).
    pub fn solve_mean(&self) -> f64 {
        self.config.solve_mean
    }

    /// How many of the last episodes the solved check averages (100).
    pub fn solve_window(&self) -> usize {
        self.config.solve_window
    }

    /// Each finished episode's length.
    pub fn lengths(&self) -> &[u32] {
        &self.lengths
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
        self.config.replay_capacity
    }

    /// The newest finished drawn episode: its index and its states.
    pub fn last_drawn_episode(&self) -> Option<(usize, &[[f64; 4]])> {
        self.drawn
            .as_ref()
            .map(|d| (d.episode, d.states.as_slice()))
    }

    /// The network that acts: a loaded one, else the trainer's as last reported.
    pub fn network(&self) -> &Mlp {
        &self.network
    }

    /// Every layer's activations (inputs first, ReLU applied to the hidden ones) for `state`,
    /// by the core's forward pass on one state ([`layer_outputs`]).
    pub fn activations(&self, state: [f64; 4]) -> Vec<Vec<f64>> {
        let x = state.map(|v| f64::from(v as f32));
        let mut columns = vec![state.to_vec()];
        columns.extend(layer_outputs(&self.network, &x));
        columns
    }

    /// Q(s, .) of the acting network for the physical state `state` (cast to `f32` first,
    /// as the agent sees it), by the same forward pass as the trainer's.
    pub fn q_values(&self, state: [f64; 4]) -> Vec<f64> {
        let x = state.map(|v| f64::from(v as f32));
        layer_outputs(&self.network, &x).pop().unwrap_or_default()
    }

    /// The greedy push for `observation` (ties go left, as `argmax` picks the first).
    pub fn greedy_action(&self, observation: [f32; 4]) -> Push {
        let q = self.q_values(observation.map(f64::from));
        if q.len() == 2 && q[1] > q[0] {
            Push::Right
        } else {
            Push::Left
        }
    }

    /// The lesson's printed lines: the trailing mean every 100 episodes, then the verdict.
    pub fn log(&self) -> &[String] {
        &self.log
    }

    /// One line on the run: episode, epsilon, replay fill, loss, environment steps.
    pub fn status_line(&self) -> String {
        if self.loaded {
            return "A loaded network acts; press Reset to train a new one.".into();
        }
        match (&self.error, &self.status) {
            (Some(e), _) => e.clone(),
            (None, Some(s)) => s.clone(),
            (None, None) => format!(
                "Ready to train: up to {} episodes, a replay memory of {}.",
                self.config.episodes, self.config.replay_capacity
            ),
        }
    }

    /// The acting network's weights as JSON.
    pub fn network_json(&self) -> String {
        self.network.to_json()
    }

    /// Replaces the acting network with the one in `text`, which must be a network of the
    /// same shape; on any error nothing changes. The run is over from then on.
    pub fn load_network_json(&mut self, text: &str) -> Result<(), String> {
        let mut net = self.network.clone();
        net.load_json(text).map_err(|e| e.to_string())?;
        self.network = net;
        self.loaded = true;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use icepole::agents::dqn::DqnTrainer;

    use super::*;
    use crate::dqn::lesson_job::DqnLessonJob;
    use crate::dqn::params::DqnParam;
    use crate::jobs::wire::Wire;

    fn ticking() -> impl Fn() -> f64 {
        let t = core::cell::Cell::new(0.0);
        move || {
            t.set(t.get() + 0.25);
            t.get()
        }
    }

    #[test]
    fn before_training_the_network_is_the_trainers_first() {
        for recipe in Recipe::ALL {
            let mirror = DqnMirror::new(recipe, &Overrides::default(), 11).unwrap();
            let trainer = DqnTrainer::new(recipe.config(), Pcg64::seed_from_u64(11)).unwrap();
            assert_eq!(mirror.network_json(), trainer.network().to_json());
        }
        let mut o = Overrides::default();
        o.set(DqnParam::ReplayCapacity, 10.0);
        let err = DqnMirror::new(Recipe::Improved, &o, 0).err().unwrap();
        assert!(err.contains("learning_starts"), "{err}");
    }

    #[test]
    fn reports_through_bytes_rebuild_the_run_and_its_network_bit_for_bit() {
        let mut job = DqnLessonJob::new(Recipe::Lesson, &Overrides::default(), 4, 5).unwrap();
        let mut mirror = DqnMirror::new(Recipe::Lesson, &Overrides::default(), 4).unwrap();
        let now = ticking();
        while mirror.episodes_done() < 30 {
            let bytes = job.run_for(3.0, &now).to_bytes();
            mirror
                .apply(DqnReport::from_bytes(&bytes).unwrap())
                .unwrap();
        }
        let paused = job.report(now(), true);
        mirror.apply(paused).unwrap();
        let mut trainer =
            DqnTrainer::new(Recipe::Lesson.config(), Pcg64::seed_from_u64(4)).unwrap();
        while trainer.episode_lengths().len() < mirror.episodes_done() {
            trainer.step().unwrap();
        }
        // The trainer may have gone a few steps into the next episode; step it on to where
        // the job stopped, then the networks must agree to the bit.
        while trainer.env_steps() < mirror.env_steps() {
            trainer.step().unwrap();
        }
        assert_eq!(mirror.lengths(), trainer.episode_lengths());
        let bits = |n: &Mlp| {
            n.layers()
                .iter()
                .flat_map(|l| l.weight().as_slice().iter().chain(l.bias().as_slice()))
                .map(|x| x.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(mirror.network()), bits(trainer.network()));
        for state in [[0.0; 4], [0.1, -0.5, 0.05, 1.0]] {
            let q = mirror.q_values(state);
            let t = trainer.q_values(state.map(|v| v as f32));
            assert_eq!(
                q.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                t.map(f64::to_bits)
            );
        }
        let (e, states) = mirror.last_drawn_episode().unwrap();
        assert_eq!(e % 5, 0);
        assert_eq!(states.len(), mirror.lengths()[e] as usize);
        assert_eq!(mirror.losses().len(), mirror.episodes_done());
    }

    #[test]
    fn a_report_out_of_order_or_of_the_wrong_shape_changes_nothing() {
        let mut job = DqnLessonJob::new(Recipe::Lesson, &Overrides::default(), 1, 1).unwrap();
        let mut mirror = DqnMirror::new(Recipe::Lesson, &Overrides::default(), 1).unwrap();
        let now = ticking();
        let mut first = job.run_for(20.0, &now);
        while first.lengths.is_empty() {
            first = job.run_for(20.0, &now);
        }
        let mut late = first.clone();
        late.first_episode += 1;
        assert!(mirror.apply(late).unwrap_err().contains("follow on"));
        let mut wrong = first.clone();
        let small = Mlp::new(&[4, 2], &mut Pcg64::seed_from_u64(0)).unwrap();
        wrong.network = Some(crate::dqn::report::NetworkWeights::of(&small));
        assert!(mirror.apply(wrong).is_err());
        assert_eq!(mirror.episodes_done(), 0);
        mirror.apply(first).unwrap();
        assert!(mirror.episodes_done() > 0);
    }

    #[test]
    fn a_bad_file_changes_nothing_and_a_saved_one_loads_back() {
        let mut s = DqnMirror::new(Recipe::Lesson, &Overrides::default(), 1).unwrap();
        let before = s.network_json();
        assert!(
            s.load_network_json("{\"sizes\":[4,2],\"layers\":[")
                .is_err()
        );
        let wrong = Mlp::new(&[4, 2], &mut Pcg64::seed_from_u64(0))
            .unwrap()
            .to_json();
        assert!(s.load_network_json(&wrong).unwrap_err().contains("[4, 2]"));
        assert_eq!(s.network_json(), before);
        assert!(!s.finished());
        s.load_network_json(&before).unwrap();
        assert!(s.finished());
        assert!(s.status_line().contains("loaded network"));
        // Without serde_json's float_roundtrip (20 KB of wasm, gzipped) a number may read back
        // one ulp off; the loaded network still acts as the saved one did.
        let original = DqnMirror::new(Recipe::Lesson, &Overrides::default(), 1).unwrap();
        for state in [[0.0; 4], [0.1, -0.5, 0.05, 1.0], [-2.0, 1.5, -0.2, -2.0]] {
            let (a, b) = (s.q_values(state), original.q_values(state));
            assert!(
                a.iter()
                    .zip(&b)
                    .all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs().max(1.0)),
                "{a:?} vs {b:?}"
            );
        }
    }
}
