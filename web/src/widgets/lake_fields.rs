//! The settings FrozenLake and Q-learning share: the seed, the map (named, random or typed in)
//! and whether the ice is slippery. Typed maps are checked by the core before they are used.

use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

use icepole_lessons::settings::query::{Notice, NoticeReason};
use icepole_lessons::settings::{MapChoice, Settings};

use crate::platform::random::fresh_seed;

/// Reports a typed map from the URL that the core rejected, once per bad map.
#[hook]
pub fn use_map_notice(settings: &Settings, error: Option<String>, on_notice: Callback<Notice>) {
    let value = settings.map.to_query();
    use_effect_with((value, error), move |(value, error)| {
        if error.is_some() {
            on_notice.emit(Notice {
                name: "map".into(),
                value: value.clone(),
                used: "4x4".into(),
                reason: NoticeReason::Invalid,
            });
        }
    });
}

/// Properties of [`LakeFields`].
#[derive(Properties, PartialEq)]
pub struct LakeFieldsProps {
    /// The settings in use.
    pub settings: Settings,
    /// Called with changed settings.
    pub on_change: Callback<Settings>,
    /// Whether the controls are locked (while training).
    #[prop_or_default]
    pub disabled: bool,
    /// Whether to offer the map (the CliffWalking lesson has one grid only).
    #[prop_or(true)]
    pub show_map: bool,
    /// The fieldset's legend.
    #[prop_or(AttrValue::Static("The lake"))]
    pub legend: AttrValue,
    /// The slippery checkbox's label.
    #[prop_or(AttrValue::Static("Slippery ice (a move goes sideways two times in three)"))]
    pub slippery_label: AttrValue,
}

/// Seed, map and slippery controls.
#[function_component(LakeFields)]
pub fn lake_fields(props: &LakeFieldsProps) -> Html {
    let s = props.settings.clone();
    let typed = use_state(|| match &s.map {
        MapChoice::Rows(r) => r.clone(),
        other => other
            .build(s.seed)
            .map(|m| m.to_string())
            .unwrap_or_default(),
    });
    let typed_error = use_state(|| None::<String>);
    let show_typed = use_state(|| matches!(s.map, MapChoice::Rows(_)));

    let change = |f: fn(&mut Settings, String)| {
        let (s, on_change) = (s.clone(), props.on_change.clone());
        move |value: String| {
            let mut next = s.clone();
            f(&mut next, value);
            on_change.emit(next);
        }
    };
    let on_seed = {
        let set = change(|n, v| {
            if let Ok(x) = v.trim().parse() {
                n.seed = x
            }
        });
        Callback::from(move |e: Event| set(e.target_unchecked_into::<HtmlInputElement>().value()))
    };
    let on_new_seed = {
        let set = change(|n, _| n.seed = fresh_seed());
        Callback::from(move |_: MouseEvent| set(String::new()))
    };
    let on_slippery = {
        let set = change(|n, v| n.slippery = v == "true");
        Callback::from(move |e: Event| {
            let checked = e.target_unchecked_into::<HtmlInputElement>().checked();
            set(checked.to_string())
        })
    };
    let on_map = {
        let set = change(|n, v| n.map = MapChoice::from_query(&v).unwrap_or(MapChoice::FourByFour));
        let show_typed = show_typed.clone();
        Callback::from(move |e: Event| {
            let v = e.target_unchecked_into::<HtmlSelectElement>().value();
            if v == "typed" {
                show_typed.set(true);
            } else {
                show_typed.set(false);
                set(v);
            }
        })
    };
    let on_typed_input = {
        let typed = typed.clone();
        Callback::from(move |e: InputEvent| {
            typed.set(e.target_unchecked_into::<HtmlInputElement>().value())
        })
    };
    let on_apply = {
        let (typed, typed_error) = (typed.clone(), typed_error.clone());
        let set = change(|n, v| n.map = MapChoice::Rows(v));
        let seed = s.seed;
        Callback::from(move |e: SubmitEvent| {
            e.prevent_default();
            let rows: String = typed.split_whitespace().collect::<Vec<_>>().join(",");
            let rows = rows.to_ascii_uppercase();
            match MapChoice::Rows(rows.clone()).build(seed) {
                Ok(_) => {
                    typed_error.set(None);
                    set(rows);
                }
                Err(msg) => typed_error.set(Some(format!("This map cannot be used: {msg}."))),
            }
        })
    };
    let selected = if *show_typed {
        "typed"
    } else {
        match s.map {
            MapChoice::FourByFour => "4x4",
            MapChoice::EightByEight => "8x8",
            MapChoice::Random => "random",
            MapChoice::Rows(_) => "typed",
        }
    };
    let option = |value: &'static str, label: &'static str| {
        html! { <option {value} selected={selected == value}>{ label }</option> }
    };
    html! {
        <fieldset class="run-fields" disabled={props.disabled}>
            <legend>{ props.legend.clone() }</legend>
            if props.show_map {
            <div class="field">
                <label for="field-map">{ "Map" }</label>
                <select id="field-map" onchange={on_map}>
                    { option("4x4", "4 x 4 (the lesson's)") }
                    { option("8x8", "8 x 8") }
                    { option("random", "Random 8 x 8 (from the seed)") }
                    { option("typed", "Type your own") }
                </select>
            </div>
            if *show_typed {
                <form class="field typed-map" onsubmit={on_apply}>
                    <label for="field-rows">{ "Rows, separated by commas or spaces (S start, F ice, H hole, G goal)" }</label>
                    <div class="copy-row">
                        <input id="field-rows" type="text" spellcheck="false" autocomplete="off"
                            value={(*typed).clone()} oninput={on_typed_input}
                            aria-describedby="typed-map-error" />
                        <button type="submit">{ "Use map" }</button>
                    </div>
                    <p id="typed-map-error" class="error" role="alert">
                        { (*typed_error).clone().unwrap_or_default() }
                    </p>
                </form>
            }
            }
            <div class="field inline">
                <input id="field-slippery" type="checkbox" checked={s.slippery} onchange={on_slippery} />
                <label for="field-slippery">{ props.slippery_label.clone() }</label>
            </div>
            <div class="field">
                <label for="field-seed">{ "Seed" }</label>
                <div class="copy-row">
                    <input id="field-seed" type="number" min="0" step="1" inputmode="numeric"
                        value={s.seed.to_string()} onchange={on_seed} />
                    <button type="button" onclick={on_new_seed}>{ "New seed" }</button>
                </div>
            </div>
        </fieldset>
    }
}
