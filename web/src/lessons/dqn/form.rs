//! The DQN lesson's settings: the recipe toggle, the seed, each hyperparameter (checked as
//! typed, with a message naming what is wrong and the value kept unchanged), and how often
//! an episode is drawn. Every accepted change goes to the URL through `on_change`.

use std::collections::BTreeMap;

use web_sys::HtmlInputElement;
use yew::prelude::*;

use icepole_lessons::dqn::params::{DRAW_EVERY_MAX, DqnParam, Recipe};
use icepole_lessons::settings::Settings;

/// Properties of [`DqnForm`].
#[derive(Properties, PartialEq)]
pub struct DqnFormProps {
    /// The settings in use.
    pub settings: Settings,
    /// Called with the settings after an accepted change.
    pub on_change: Callback<Settings>,
}

fn value_of(e: &Event) -> String {
    e.target_unchecked_into::<HtmlInputElement>().value()
}

/// The recipe, seed and hyperparameter controls.
#[function_component(DqnForm)]
pub fn dqn_form(props: &DqnFormProps) -> Html {
    let errors = use_state(BTreeMap::<&'static str, String>::new);
    let s = &props.settings;

    let set_error = {
        let errors = errors.clone();
        move |key: &'static str, message: Option<String>| {
            let mut next = (*errors).clone();
            match message {
                Some(m) => next.insert(key, m),
                None => next.remove(key),
            };
            errors.set(next);
        }
    };
    let on_recipe = |recipe: Recipe| {
        let (s, on_change) = (s.clone(), props.on_change.clone());
        Callback::from(move |_: Event| {
            on_change.emit(Settings {
                recipe,
                ..s.clone()
            })
        })
    };
    let field = |param: DqnParam| {
        let (key, label) = (param.key(), param.label());
        let current = s.dqn.value_for(s.recipe, param).unwrap_or(f64::NAN);
        let (s2, on_change, errors2) = (s.clone(), props.on_change.clone(), errors.clone());
        let onchange = Callback::from(move |e: Event| {
            let mut next_errors = (*errors2).clone();
            match param.parse(&value_of(&e)) {
                Ok(v) => {
                    next_errors.remove(key);
                    let mut next = s2.clone();
                    next.dqn.set(param, v);
                    on_change.emit(next);
                }
                Err(err) => {
                    next_errors.insert(key, format!("{err}. Still using {current}."));
                }
            }
            errors2.set(next_errors);
        });
        let error = errors.get(key).cloned();
        let id = format!("dqn-{key}");
        html! {
            <div class="field">
                <label for={id.clone()}>{ label }</label>
                <input id={id.clone()} name={key} type="text" inputmode="decimal"
                    value={current.to_string()} {onchange}
                    aria-invalid={error.is_some().to_string()}
                    aria-describedby={error.as_ref().map(|_| format!("{id}-error"))} />
                if let Some(message) = error {
                    <p class="error" id={format!("{id}-error")} role="alert">{ message }</p>
                }
            </div>
        }
    };
    let on_seed = {
        let (s, on_change) = (s.clone(), props.on_change.clone());
        let set_error = set_error.clone();
        Callback::from(move |e: Event| match value_of(&e).trim().parse::<u64>() {
            Ok(seed) => {
                set_error("seed", None);
                on_change.emit(Settings { seed, ..s.clone() });
            }
            Err(_) => set_error(
                "seed",
                Some(format!(
                    "Seed: {:?} is not a whole number from 0 to 2^64 - 1. Still using {}.",
                    value_of(&e).trim(),
                    s.seed
                )),
            ),
        })
    };
    let on_draw = {
        let (s, on_change) = (s.clone(), props.on_change.clone());
        let set_error = set_error.clone();
        Callback::from(move |e: Event| match value_of(&e).trim().parse::<u32>() {
            Ok(n) if (1..=DRAW_EVERY_MAX).contains(&n) => {
                set_error("draw_every", None);
                on_change.emit(Settings {
                    draw_every: n,
                    ..s.clone()
                });
            }
            _ => set_error(
                "draw_every",
                Some(format!(
                    "Draw every: {:?} is not a whole number from 1 to {DRAW_EVERY_MAX}. Still using {}.",
                    value_of(&e).trim(),
                    s.draw_every
                )),
            ),
        })
    };
    let on_defaults = {
        let (s, on_change, errors) = (s.clone(), props.on_change.clone(), errors.clone());
        Callback::from(move |_: MouseEvent| {
            let mut next = s.clone();
            next.dqn.clear();
            errors.set(BTreeMap::new());
            on_change.emit(next);
        })
    };
    let small_error = |key: &str| {
        errors
            .get(key)
            .map(|m| html! { <p class="error" role="alert">{ m.clone() }</p> })
    };
    html! {
        <form class="dqn-form" onsubmit={Callback::from(|e: SubmitEvent| e.prevent_default())}>
            <fieldset class="recipe">
                <legend>{ "Recipe" }</legend>
                <label><input type="radio" name="recipe" value="lesson" checked={s.recipe == Recipe::Lesson}
                    onchange={on_recipe(Recipe::Lesson)} />{ " The lesson's" }</label>
                <label><input type="radio" name="recipe" value="improved" checked={s.recipe == Recipe::Improved}
                    onchange={on_recipe(Recipe::Improved)} />{ " Improved" }</label>
            </fieldset>
            <fieldset class="hyperparameters">
                <legend>{ "Settings (press Enter or leave a field to apply)" }</legend>
                <div class="field">
                    <label for="dqn-seed">{ "Seed" }</label>
                    <input id="dqn-seed" name="seed" type="text" inputmode="numeric"
                        value={s.seed.to_string()} onchange={on_seed} />
                    { small_error("seed") }
                </div>
                { for DqnParam::ALL.into_iter().filter(|p| p.applies(s.recipe)).map(field) }
                <div class="field">
                    <label for="dqn-draw-every">{ "Draw every Nth episode" }</label>
                    <input id="dqn-draw-every" name="draw_every" type="text" inputmode="numeric"
                        value={s.draw_every.to_string()} onchange={on_draw} />
                    { small_error("draw_every") }
                </div>
                <button type="button" onclick={on_defaults}>{ "Use the recipe's defaults" }</button>
            </fieldset>
        </form>
    }
}
