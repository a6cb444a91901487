//! The three-state MDP as an SVG diagram: states as large circles, each state's two actions
//! as small filled nodes, and an arrow from every action to each possible next state with
//! its probability (and its reward, when there is one). The last transition is highlighted
//! and a token moves to the new state (a CSS transition, off under reduced motion). Where
//! everything goes, labels included, is [`icepole_lessons::mdp::diagram`]'s.

use icepole::mdp::Mdp;
use icepole_lessons::mdp::diagram::{self, ACTION_R, Layout, STATE_R, TALL, WIDE};

use crate::platform::resize::use_window_size;

/// Below this window width (CSS pixels) the diagram takes its tall arrangement.
const NARROW: u32 = 600;
use yew::prelude::*;

/// Properties of [`MdpDiagram`].
#[derive(Properties, PartialEq)]
pub struct MdpDiagramProps {
    /// The MDP (the lesson's).
    pub mdp: Mdp,
    /// The current state.
    pub state: usize,
    /// The last transition `(state, action, next_state)`.
    pub last: Option<(usize, usize, usize)>,
    /// Value iteration's values and greedy actions, if shown.
    pub solution: Option<(Vec<f64>, Vec<usize>)>,
}

/// Point on segment `a -> b` at `dist` from `a`.
fn toward(a: (f64, f64), b: (f64, f64), dist: f64) -> (f64, f64) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy).max(1e-9);
    (a.0 + dx / len * dist, a.1 + dy / len * dist)
}

fn n(v: f64) -> String {
    format!("{v:.1}")
}

/// The arrows, each with its label, and the line from each state to its actions.
fn edges(props: &MdpDiagramProps, layout: &Layout) -> Vec<Html> {
    let places = &layout.arrangement;
    let mut edges = Vec::new();
    for (s, actions) in places.actions.iter().enumerate() {
        for (a, &node) in actions.iter().enumerate() {
            let greedy = props
                .solution
                .as_ref()
                .is_some_and(|(_, p)| p.get(s) == Some(&a));
            let (from, to) = (
                toward(places.states[s], node, STATE_R),
                toward(node, places.states[s], ACTION_R),
            );
            edges.push(html! {
                <line class={classes!("choice", greedy.then_some("greedy"))}
                    x1={n(from.0)} y1={n(from.1)} x2={n(to.0)} y2={n(to.1)} />
            });
        }
    }
    for arrow in &layout.arrows {
        let taken = props.last == Some((arrow.from.0, arrow.from.1, arrow.to));
        let head = if taken {
            "url(#head-taken)"
        } else {
            "url(#head)"
        };
        let (x, y) = arrow.label.centre;
        let font = places.font;
        edges.push(html! {
            <g>
                <path class={classes!("edge", taken.then_some("taken"))} d={arrow.path()}
                    marker-end={head} />
                <text class="label" x={n(x)} y={n(y)} text-anchor="middle" dominant-baseline="central"
                    style={format!("font-size: {font}px")}>
                    <tspan class="prob">{ arrow.probability.clone() }</tspan>
                    if let Some(r) = &arrow.reward {
                        <tspan class="reward" dx={n(font * 0.45)}>{ r.clone() }</tspan>
                    }
                </text>
            </g>
        });
    }
    edges
}

/// The diagram.
#[function_component(MdpDiagram)]
pub fn mdp_diagram(props: &MdpDiagramProps) -> Html {
    let (window_width, _, _) = use_window_size();
    let arrangement = if window_width > 0 && window_width < NARROW {
        TALL
    } else {
        WIDE
    };
    let layout = use_memo((props.mdp.clone(), arrangement.view), move |(mdp, _)| {
        diagram::layout(mdp, arrangement)
    });
    let places = &layout.arrangement;
    let actions = places.actions.iter().enumerate().flat_map(|(s, nodes)| {
        nodes.iter().enumerate().map(move |(a, &(x, y))| {
            let chosen = props.last.is_some_and(|(ls, la, _)| ls == s && la == a);
            html! {
                <g class={classes!("action", chosen.then_some("chosen"))}>
                    <circle cx={n(x)} cy={n(y)} r={n(ACTION_R)} />
                    <text x={n(x)} y={n(y)} text-anchor="middle" dominant-baseline="central">{ format!("a{a}") }</text>
                </g>
            }
        })
    });
    // Inside each state's circle: its name, its value when shown, and room for the token.
    let states = places.states.iter().enumerate().map(|(s, &(x, y))| {
        let value = props.solution.as_ref().and_then(|(v, _)| v.get(s).copied());
        html! {
            <g class={classes!("state", (s == props.state).then_some("current"))}>
                <circle cx={n(x)} cy={n(y)} r={n(STATE_R)} />
                <text x={n(x)} y={n(y - 10.0)} text-anchor="middle" dominant-baseline="central">{ format!("s{s}") }</text>
                if let Some(v) = value {
                    <text class="value" x={n(x)} y={n(y + 8.0)} text-anchor="middle" dominant-baseline="central">
                        { format!("V = {v:.2}") }</text>
                }
            </g>
        }
    });
    let (tx, ty) = places.states[props.state.min(2)];
    let describe = format!(
        "Diagram of the three-state MDP. The agent is in s{}.{}",
        props.state,
        props
            .last
            .map(|(s, a, n)| format!(" Last move: from s{s}, action a{a} led to s{n}."))
            .unwrap_or_default()
    );
    let (w, h) = places.view;
    html! {
        <svg class="mdp-diagram" viewBox={format!("0 0 {w} {h}")} role="img" aria-label={describe}>
            <defs>
                // Arrowheads in user units, so a thick (taken) arrow does not get a huge head.
                <marker id="head" viewBox="0 0 10 10" refX="9" refY="5" markerUnits="userSpaceOnUse"
                    markerWidth={n(diagram::HEAD)} markerHeight={n(diagram::HEAD)} orient="auto">
                    <path class="head" d="M 0 0 L 10 5 L 0 10 z" />
                </marker>
                <marker id="head-taken" viewBox="0 0 10 10" refX="9" refY="5" markerUnits="userSpaceOnUse"
                    markerWidth={n(diagram::HEAD)} markerHeight={n(diagram::HEAD)} orient="auto">
                    <path class="head taken" d="M 0 0 L 10 5 L 0 10 z" />
                </marker>
            </defs>
            { for edges(props, &layout) }
            { for states }
            { for actions }
            <circle class="token" r="7" cx="0" cy="0"
                style={format!("transform: translate({tx}px, {}px); transition: transform 0.5s ease-in-out;", ty + 24.0)} />
        </svg>
    }
}
