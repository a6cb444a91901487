//! The numbers of the last Q-update, written out as the update rule with them filled in.

use icepole::agents::QUpdate;
use icepole::env::frozen_lake::Map;
use icepole_lessons::animation::Throttle;
use icepole_lessons::q_learning::view::describe_update;
use yew::prelude::*;

use crate::platform::clock::now_ms;

/// The least time between two updates the panel shows while training plays fast (ms): at a
/// thousand steps a second, numbers that change every frame cannot be read, and writing them
/// out sixty times a second took a quarter of the page's time per frame. The grid draws every
/// step, or every other frame when a frame takes several (`Lab::frame`).
const READABLE_MS: f64 = 100.0;

/// Steps per second above which the panel shows an update at most every [`READABLE_MS`].
const READABLE_SPEED: u32 = 10;

/// The update the panel shows: the latest, except while training plays faster than
/// [`READABLE_SPEED`] steps a second (`playing_at`), when it moves on at most every
/// [`READABLE_MS`]. Once training stops, the latest update shows at once.
#[hook]
pub fn use_readable_update(update: Option<QUpdate>, playing_at: Option<u32>) -> Option<QUpdate> {
    let shown = use_mut_ref(|| (None, Throttle::new(READABLE_MS)));
    let mut shown = shown.borrow_mut();
    let fast = playing_at.is_some_and(|speed| speed > READABLE_SPEED);
    if shown.1.take(now_ms(), !fast) {
        shown.0 = update;
    }
    shown.0
}

/// Properties of [`QUpdatePanel`].
#[derive(Properties, PartialEq)]
pub struct QUpdatePanelProps {
    /// The update, if there has been one.
    pub update: Option<QUpdate>,
    /// The map, to name the cells and what the agent landed on.
    pub map: Map,
    /// The learning rate.
    pub alpha: f64,
    /// The discount.
    pub gamma: f64,
}

/// The update as a small table and one line of arithmetic.
#[function_component(QUpdatePanel)]
pub fn q_update_panel(props: &QUpdatePanelProps) -> Html {
    let Some(u) = props.update else {
        return html! {
            <p class="q-update" id="q-update">{ "No update yet: press Train or Step." }</p>
        };
    };
    let (a, g) = (props.alpha, props.gamma);
    html! {
        <div class="q-update" id="q-update" aria-live="off">
            <p>{ describe_update(&u, &props.map) }</p>
            <dl class="numbers">
                <div><dt>{ "old Q" }</dt><dd data-field="old-q">{ format!("{:.4}", u.old_q) }</dd></div>
                <div><dt>{ "reward" }</dt><dd data-field="reward">{ format!("{}", u.reward) }</dd></div>
                <div><dt>{ "max next Q" }</dt><dd data-field="max-next-q">{ format!("{:.4}", u.max_next_q) }</dd></div>
                <div><dt>{ "new Q" }</dt><dd data-field="new-q">{ format!("{:.4}", u.new_q) }</dd></div>
            </dl>
            <p class="formula">
                { format!("new Q = (1 - {a}) x {:.4} + {a} x ({} + {g} x {:.4}) = {:.4}",
                    u.old_q, u.reward, u.max_next_q, u.new_q) }
            </p>
        </div>
    }
}
