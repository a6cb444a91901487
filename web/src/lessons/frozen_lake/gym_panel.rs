//! The play widget's steps as Python calls: what `reset` and `step` return, in today's
//! Gymnasium or in the older gym the lesson's notebook used, newest at the bottom.

use icepole::env::frozen_lake::Map;
use icepole_lessons::frozen_lake::gym_calls::{GymLog, Printed};
use icepole_lessons::python::frozen_lake::make_env;
use yew::prelude::*;

/// The panel for `calls` on `map`, in old gym's form if `old`; `on_old` switches the form.
/// (A plain function, not a component: the lesson keeps the switch, and the bundle is spared
/// another component's lifecycle code.)
pub fn gym_panel(
    calls: &GymLog,
    map: &Map,
    slippery: bool,
    old: bool,
    on_old: &Callback<bool>,
) -> Html {
    let make = make_env(map, slippery);
    let make = if old {
        make.replace("-v1\"", "-v0\"")
    } else {
        make
    };
    let printed: Vec<Printed> = calls
        .calls()
        .map(|c| if old { c.old_gym() } else { c.gymnasium() })
        .collect();
    let choose = |value: bool| on_old.reform(move |_: Event| value);
    let setup = format!(
        ">>> env = {make}\n>>> env.observation_space\nDiscrete({})\n>>> env.action_space\nDiscrete(4)\n",
        map.len()
    );
    html! {
        <section class="widget gym-calls" aria-labelledby="gym-calls-title">
            <h3 id="gym-calls-title">{ "The same steps through Gymnasium's interface" }</h3>
            <fieldset class="field inline">
                <legend>{ "Interface" }</legend>
                <span class="choice">
                    <input type="radio" id="gym-new" name="gym-version" checked={!old} onchange={choose(false)} />
                    <label for="gym-new">{ "Gymnasium 1.x (today)" }</label>
                </span>
                <span class="choice">
                    <input type="radio" id="gym-old" name="gym-version" checked={old} onchange={choose(true)} />
                    <label for="gym-old">{ "gym 0.17 (the lesson's notebook)" }</label>
                </span>
            </fieldset>
            <pre class="gym-log" id="gym-log" tabindex="0" aria-label="The newest calls and what they returned">
                <span class="gym-setup">{ setup }</span>
                { for printed.iter().map(|p| html! {
                    <span class="gym-call">{ format!(">>> {}\n{}\n", p.call, p.result) }</span>
                }) }
            </pre>
        </section>
    }
}
