//! Painting the DQN lesson's canvases from the model's frame plan: the cart, then whichever
//! panels the plan names (the charts, the network and the Q bars). What to draw when is the
//! model's ([`DqnStage::plan_frame`]); training runs elsewhere and never shares a frame.

use icepole_lessons::dqn::stage::{DqnStage, FramePlan, Panel};
use yew::NodeRef;

use crate::draw::chart_style::needs_fit;
use crate::draw::charts::dqn as charts;
use crate::draw::{cart_pole, network};
use crate::platform::canvas::context_2d;
use crate::platform::media;

/// The canvases the lesson draws on.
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

/// Draws one panel.
pub fn draw_panel(stage: &mut DqnStage, canvases: &Canvases, panel: Panel, dark: bool) {
    let s = &stage.run;
    let canvas = |node: &NodeRef| context_2d(node).map(|(c, _)| c);
    // A failed draw leaves the canvas as it was; the numbers are in the status and log too.
    let _ = match panel {
        Panel::Survival => canvas(&canvases.survival)
            .map(|c| charts::draw_survival(&c, s.lengths(), s.solve_mean(), dark)),
        Panel::Loss => canvas(&canvases.loss).map(|c| charts::draw_loss(&c, s.losses(), dark)),
        Panel::Epsilon => {
            canvas(&canvases.epsilon).map(|c| charts::draw_epsilon(&c, s.epsilons(), dark))
        }
        Panel::ReplayFill => canvas(&canvases.replay).map(|c| {
            charts::draw_replay_fill(&c, s.replay_fills(), s.replay_capacity() as f64, dark)
        }),
        Panel::NetworkAndQ => {
            draw_network_and_q(stage, canvases, dark);
            None
        }
    };
}

fn draw_network_and_q(stage: &mut DqnStage, canvases: &Canvases, dark: bool) {
    let state = stage.shown_states().map_or([0.0; 4], |(_, now)| now);
    let activations = stage.run.activations(state);
    let q = stage.run.q_values(state);
    let net = stage.run.network();
    if let Some((c, _)) = context_2d(&canvases.network) {
        let layers: Vec<network::LayerWeights<'_>> = net
            .layers()
            .iter()
            .map(|l| network::LayerWeights {
                inputs: l.inputs(),
                outputs: l.outputs(),
                weights: l.weight().as_slice(),
            })
            .collect();
        let _ = network::draw(&c, &layers, Some(&activations), dark);
    }
    if let Some((c, _)) = context_2d(&canvases.q_bars) {
        let _ = charts::draw_q_bars(&c, &q, dark);
    }
}

/// Draws what `plan` names.
fn paint(stage: &mut DqnStage, canvases: &Canvases, plan: &FramePlan) {
    let dark = media::prefers_dark();
    if let (Some(state), Some((_, ctx))) = (plan.scene, context_2d(&canvases.scene)) {
        let _ = cart_pole::draw(&ctx, state, dark);
    }
    for panel in plan.panels.iter().copied().chain(resized(canvases)) {
        draw_panel(stage, canvases, panel, dark);
    }
}

/// The panels whose canvas no longer matches its displayed size (a resize, a zoom).
fn resized(canvases: &Canvases) -> Vec<Panel> {
    let c = canvases;
    [
        (Panel::Survival, &c.survival),
        (Panel::Loss, &c.loss),
        (Panel::Epsilon, &c.epsilon),
        (Panel::ReplayFill, &c.replay),
        (Panel::NetworkAndQ, &c.network),
        (Panel::NetworkAndQ, &c.q_bars),
    ]
    .into_iter()
    .filter(|(_, node)| context_2d(node).is_some_and(|(canvas, _)| needs_fit(&canvas)))
    .map(|(panel, _)| panel)
    .collect()
}

/// One animation frame at `timestamp`: plan and paint. Returns whether the DOM read-outs
/// (status, progress, log) changed.
pub fn frame(stage: &mut DqnStage, timestamp: f64, canvases: &Canvases) -> bool {
    let plan = stage.plan_frame(timestamp, !media::prefers_reduced_motion());
    paint(stage, canvases, &plan);
    plan.refresh
}
