//! The animation speed slider, in environment steps per second.

use web_sys::HtmlInputElement;
use yew::prelude::*;

use icepole_lessons::settings::{Settings, limits};

/// Properties of [`SpeedField`].
#[derive(Properties, PartialEq)]
pub struct SpeedFieldProps {
    /// The settings in use.
    pub settings: Settings,
    /// Called with the new speed.
    pub on_change: Callback<Settings>,
    /// What is counted per second (`steps`; the planning lesson plays `sweeps`).
    #[prop_or(AttrValue::Static("steps"))]
    pub unit: AttrValue,
}

/// A labelled range input; the URL keeps the value.
#[function_component(SpeedField)]
pub fn speed_field(props: &SpeedFieldProps) -> Html {
    let oninput = {
        let (s, on_change) = (props.settings.clone(), props.on_change.clone());
        Callback::from(move |e: InputEvent| {
            let v = e.target_unchecked_into::<HtmlInputElement>().value();
            if let Ok(speed) = v.parse::<u32>() {
                let (lo, hi) = limits::SPEED;
                on_change.emit(Settings {
                    speed: speed.clamp(lo, hi),
                    ..s.clone()
                });
            }
        })
    };
    let (lo, hi) = limits::SPEED;
    html! {
        <div class="field">
            <label for="field-speed">{ format!("Speed: {} {} per second", props.settings.speed, props.unit) }</label>
            <input id="field-speed" type="range" min={lo.to_string()} max={hi.to_string()}
                value={props.settings.speed.to_string()} {oninput} />
        </div>
    }
}
