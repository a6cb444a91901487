//! One animation frame of the DQN lesson. Drawing comes first (the cart replaying the last
//! drawn episode, or the greedy policy; then, when a drawn episode has finished, the charts,
//! the network and the Q bars), and training gets what is left of the frame's time budget,
//! a few environment steps at a time, so the page keeps its frame rate while the network
//! learns at full speed.

use yew::NodeRef;

use crate::browser;
use crate::charts::dqn as charts;
use crate::components::cart_pole::context_2d;
use crate::components::cart_pole_frames::{StepClock, run_for};
use crate::components::cart_pole_sim::{CartPoleSim, Ending};
use crate::components::dqn_session::DqnSession;
use crate::render::{cart_pole, network};

/// The frame's work budget (drawing and training) adapts between these (ms): it shrinks when
/// a frame came late and grows back slowly while frames are on time. A 60 Hz frame lasts
/// 16.7 ms, and the browser needs some of it.
const BUDGET_RANGE_MS: (f64, f64) = (3.0, 14.0);
/// A frame interval above this (ms) counts as late.
const LATE_FRAME_MS: f64 = 18.5;
/// Training always gets at least this much of a frame, however long drawing took.
const MIN_TRAINING_MS: f64 = 1.0;
/// The panels drawn one per frame while training, so no frame pays for all of them.
const PANEL_COUNT: u8 = 5;
/// Environment steps per training call; the budget is checked between calls.
const STEPS_PER_CALL: u32 = 2;
/// The charts are redrawn at most this often while training (ms).
const CHART_INTERVAL_MS: f64 = 250.0;

/// The canvases the frame draws on.
#[derive(Clone, Default, PartialEq)]
pub struct Canvases {
    /// The cart and pole.
    pub scene: NodeRef,
    /// The network's weights.
    pub network: NodeRef,
    /// Survival time per episode.
    pub survival: NodeRef,
    /// Loss per episode.
    pub loss: NodeRef,
    /// Epsilon per episode.
    pub epsilon: NodeRef,
    /// Replay memory fill per episode.
    pub replay: NodeRef,
    /// Q(s, .) for the state shown.
    pub q_bars: NodeRef,
}

/// What the cart canvas shows.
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

/// Everything the lesson's frame loop and controls share.
pub struct DqnStage {
    /// The run.
    pub session: DqnSession,
    /// Whether training is running (not paused, not finished).
    pub training: bool,
    /// What the cart canvas shows.
    pub show: Show,
    /// The 50 Hz clock of the cart canvas.
    pub clock: StepClock,
    /// The episode count when the charts were last drawn.
    pub charted: Option<usize>,
    /// When the charts were last drawn.
    pub charted_at: f64,
    /// Training steps done in the last frame (for the read-out).
    pub steps_last_frame: u32,
    /// When the read-outs were last refreshed for the greedy policy.
    pub greedy_ui_at: f64,
    /// Panels still to redraw (bit `i` for panel `i`), one per frame while training.
    pending_panels: u8,
    /// The current frame work budget (ms).
    budget_ms: f64,
    /// The previous frame's timestamp.
    last_frame: Option<f64>,
}

impl DqnStage {
    /// A stage for `session`, not training yet.
    pub fn new(session: DqnSession) -> Self {
        DqnStage {
            session,
            training: false,
            show: Show::Idle,
            clock: StepClock::default(),
            charted: None,
            charted_at: f64::NEG_INFINITY,
            steps_last_frame: 0,
            greedy_ui_at: f64::NEG_INFINITY,
            pending_panels: 0,
            budget_ms: 10.0,
            last_frame: None,
        }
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
            _ if self.training => format!(
                "{} ({} steps this frame)",
                self.session.status_line(),
                self.steps_last_frame
            ),
            _ => self.session.status_line(),
        }
    }

    /// The state on the cart canvas now, and the one a step before (for interpolation).
    fn shown_states(&self) -> Option<([f64; 4], [f64; 4])> {
        match &self.show {
            Show::Replay { states, at, .. } if !states.is_empty() => {
                let now = (*at).min(states.len() - 1);
                Some((states[now.saturating_sub(1)], states[now]))
            }
            Show::Greedy(sim) => Some((sim.previous(), sim.state())),
            _ => None,
        }
    }
}

/// Advances the cart canvas by `steps` 50 Hz steps: the replay moves on (and jumps to a
/// newer drawn episode when it ends), the greedy policy acts.
fn advance_show(stage: &mut DqnStage, steps: u32) {
    let newest = stage.session.last_drawn_episode();
    match &mut stage.show {
        Show::Replay {
            episode,
            states,
            at,
        } => {
            *at += steps as usize;
            if *at >= states.len() + 25 {
                if let Some((e, s)) = newest.filter(|(e, _)| *e != *episode) {
                    (*episode, *states, *at) = (e, s.to_vec(), 0);
                } else {
                    *at = 0;
                }
            }
        }
        Show::Greedy(sim) => {
            for _ in 0..steps {
                if sim.ending() != Ending::Running {
                    break;
                }
                let push = stage.session.greedy_action(sim.observation());
                sim.push(push);
            }
        }
        Show::Idle => {
            if let Some((e, s)) = newest {
                stage.show = Show::Replay {
                    episode: e,
                    states: s.to_vec(),
                    at: 0,
                };
            }
        }
    }
}

/// Draws panel `index`: 0 survival, 1 loss, 2 epsilon, 3 replay fill, 4 network and Q bars.
fn draw_panel(stage: &mut DqnStage, canvases: &Canvases, index: u8) {
    let s = &stage.session;
    let canvas = |node: &NodeRef| context_2d(node).map(|(c, _)| c);
    let _ = match index {
        0 => canvas(&canvases.survival).map(|c| charts::draw_survival(&c, s.lengths(), 195.0)),
        1 => canvas(&canvases.loss).map(|c| charts::draw_loss(&c, s.losses())),
        2 => canvas(&canvases.epsilon).map(|c| charts::draw_epsilon(&c, s.epsilons())),
        3 => canvas(&canvases.replay)
            .map(|c| charts::draw_replay_fill(&c, s.replay_fills(), s.replay_capacity() as f64)),
        _ => {
            draw_network_and_q(stage, canvases);
            None
        }
    };
}

/// Draws the charts, the network and the Q bars for the state shown, all at once.
pub fn draw_panels(stage: &mut DqnStage, canvases: &Canvases) {
    for index in 0..PANEL_COUNT {
        draw_panel(stage, canvases, index);
    }
    stage.pending_panels = 0;
}

fn draw_network_and_q(stage: &mut DqnStage, canvases: &Canvases) {
    let state = stage.shown_states().map_or([0.0; 4], |(_, now)| now);
    let activations = stage.session.activations(state);
    let q = stage.session.q_values(state);
    let net = stage.session.network();
    if let Some((c, ctx)) = context_2d(&canvases.network) {
        let layers: Vec<network::LayerWeights<'_>> = net
            .layers()
            .iter()
            .map(|l| network::LayerWeights {
                inputs: l.inputs(),
                outputs: l.outputs(),
                weights: l.weight().as_slice(),
            })
            .collect();
        let _ = network::draw(
            &ctx,
            f64::from(c.width()),
            f64::from(c.height()),
            &layers,
            Some(&activations),
        );
    }
    if let Some((c, _)) = context_2d(&canvases.q_bars) {
        let _ = charts::draw_q_bars(&c, &q);
    }
}

/// One frame at `timestamp`. Returns whether the DOM read-outs (progress, log) changed.
pub fn frame(stage: &mut DqnStage, timestamp: f64, canvases: &Canvases) -> bool {
    let start = browser::now_ms();
    let (steps, alpha) = stage.clock.tick(timestamp);
    let shown_before = stage.shown_states().map(|(_, s)| s);
    advance_show(stage, steps);
    if let (Some((before, now)), Some((_, ctx))) =
        (stage.shown_states(), context_2d(&canvases.scene))
    {
        let smooth = !browser::prefers_reduced_motion();
        let _ = cart_pole::draw(
            &ctx,
            if smooth {
                cart_pole::interpolate(before, now, alpha)
            } else {
                now
            },
        );
    }
    let episodes = stage.session.episodes_done();
    let mut changed = false;
    if matches!(stage.show, Show::Greedy(_)) && steps > 0 && timestamp - stage.greedy_ui_at > 100.0
    {
        stage.greedy_ui_at = timestamp;
        changed = true;
    }
    let due = stage.charted != Some(episodes)
        && (timestamp - stage.charted_at >= CHART_INTERVAL_MS || !stage.training);
    if due {
        stage.pending_panels = (1 << PANEL_COUNT) - 1;
        stage.charted = Some(episodes);
        stage.charted_at = timestamp;
        changed = true;
    }
    if stage.pending_panels != 0 {
        if stage.training {
            let next = stage.pending_panels.trailing_zeros() as u8;
            draw_panel(stage, canvases, next);
            stage.pending_panels &= !(1 << next);
        } else {
            draw_panels(stage, canvases);
        }
    } else if !stage.training && shown_before != stage.shown_states().map(|(_, s)| s) {
        // The greedy policy is acting: keep its Q bars and activations live.
        draw_network_and_q(stage, canvases);
    }
    if let Some(last) = stage.last_frame {
        let late = timestamp - last > LATE_FRAME_MS;
        let next = if late {
            stage.budget_ms * 0.75
        } else {
            stage.budget_ms + 0.1
        };
        stage.budget_ms = next.clamp(BUDGET_RANGE_MS.0, BUDGET_RANGE_MS.1);
    }
    stage.last_frame = Some(timestamp);
    stage.steps_last_frame = 0;
    if stage.training {
        let budget = (stage.budget_ms - (browser::now_ms() - start)).max(MIN_TRAINING_MS);
        let session = &mut stage.session;
        let mut done = 0;
        run_for(budget, browser::now_ms, || {
            done += STEPS_PER_CALL;
            session.advance(STEPS_PER_CALL)
        });
        stage.steps_last_frame = done;
        if stage.session.finished() {
            stage.training = false;
            changed = true;
        }
    }
    changed
}

/// Starts the greedy policy on a fresh episode (its starting state drawn from `seed`).
pub fn watch_greedy(stage: &mut DqnStage, seed: u64) {
    stage.training = false;
    stage.clock.pause();
    stage.show = Show::Greedy(Box::new(CartPoleSim::new(seed)));
}
