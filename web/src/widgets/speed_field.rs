//! The animation speed slider, in environment steps per second. A lesson that caps its pace
//! (the MDP walk moves at most a few times a second, so each move can be followed) passes
//! `max`: the slider then ends there and says so, instead of offering speeds it ignores.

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
    /// The fastest this lesson goes, if it caps the shared speed setting.
    #[prop_or_default]
    pub max: Option<u32>,
    /// What one step is called in this lesson ("steps", "moves").
    #[prop_or(AttrValue::Static("steps"))]
    pub unit: AttrValue,
}

/// The slider's range, and the speed it shows: the setting, capped by the lesson's `max`.
pub fn range_and_value(speed: u32, max: Option<u32>) -> ((u32, u32), u32) {
    let (lo, hi) = limits::SPEED;
    let hi = max.map_or(hi, |m| m.clamp(lo, hi));
    ((lo, hi), speed.clamp(lo, hi))
}

/// A labelled range input; the URL keeps the value.
#[function_component(SpeedField)]
pub fn speed_field(props: &SpeedFieldProps) -> Html {
    let ((lo, hi), shown) = range_and_value(props.settings.speed, props.max);
    let oninput = {
        let (s, on_change) = (props.settings.clone(), props.on_change.clone());
        Callback::from(move |e: InputEvent| {
            let v = e.target_unchecked_into::<HtmlInputElement>().value();
            if let Ok(speed) = v.parse::<u32>() {
                on_change.emit(Settings {
                    speed: speed.clamp(lo, hi),
                    ..s.clone()
                });
            }
        })
    };
    let cap = props
        .max
        .map(|_| format!(" (at most {hi} in this lesson)"))
        .unwrap_or_default();
    html! {
        <div class="field">
            <label for="field-speed">{ format!("Speed: {shown} {} per second{cap}", props.unit) }</label>
            <input id="field-speed" type="range" min={lo.to_string()} max={hi.to_string()}
                value={shown.to_string()} {oninput} />
        </div>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_capped_lesson_shows_its_cap_not_the_shared_setting() {
        assert_eq!(range_and_value(20, Some(4)), ((1, 4), 4));
        assert_eq!(range_and_value(3, Some(4)), ((1, 4), 3));
        assert_eq!(range_and_value(20, None), (limits::SPEED, 20));
        assert_eq!(range_and_value(20, Some(0)), ((1, 1), 1));
    }
}
