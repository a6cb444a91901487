//! The learning hyperparameters: alpha, gamma and the number of episodes by default, or any
//! of the URL's number keys a lesson names (the CliffWalking lesson adds `seeds`, the planning
//! lesson shows gamma alone). A value out of range is refused with a message next to its field
//! and the old value stays.

use web_sys::HtmlInputElement;
use yew::prelude::*;

use icepole_lessons::settings::query::parse;
use icepole_lessons::settings::{Settings, limits};

/// Properties of [`HyperFields`].
#[derive(Properties, PartialEq)]
pub struct HyperFieldsProps {
    /// The settings in use.
    pub settings: Settings,
    /// Called with accepted changes.
    pub on_change: Callback<Settings>,
    /// Locked while training.
    #[prop_or_default]
    pub disabled: bool,
    /// The URL keys to show, in order (`alpha`, `gamma`, `episodes`, `seeds`).
    #[prop_or(&["alpha", "gamma", "episodes"])]
    pub keys: &'static [&'static str],
    /// The group's legend.
    #[prop_or(AttrValue::Static("Learning"))]
    pub legend: AttrValue,
}

/// Reads one field through the URL parser, so the field and the link accept the same values.
fn apply(settings: &Settings, name: &str, value: &str) -> Result<Settings, String> {
    let mut pairs: Vec<(String, String)> = settings
        .to_pairs()
        .into_iter()
        .filter(|(k, _)| *k != name)
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    pairs.push((name.to_string(), value.to_string()));
    let parsed = parse(&pairs);
    match parsed.notices.first() {
        None => Ok(Settings {
            seed: settings.seed,
            ..parsed.settings
        }),
        Some(_) => Err(match name {
            "alpha" => {
                format!("{value:?} is not a learning rate: use a number above 0 and at most 1.")
            }
            "gamma" => format!("{value:?} is not a discount: use a number from 0 to 1."),
            "seeds" => format!(
                "{value:?} is not a number of seeds: use a whole number from {} to {}.",
                limits::SEEDS.0,
                limits::SEEDS.1
            ),
            _ => format!(
                "{value:?} is not a number of episodes: use a whole number from {} to {}.",
                limits::EPISODES.0,
                limits::EPISODES.1
            ),
        }),
    }
}

/// The label, current value and step of the field for `key`.
fn describe(key: &str, s: &Settings) -> (&'static str, String, &'static str) {
    match key {
        "alpha" => ("Learning rate alpha", s.alpha.to_string(), "0.01"),
        "gamma" => ("Discount gamma", s.gamma.to_string(), "0.01"),
        "seeds" => ("Seeds per agent", s.seeds.to_string(), "1"),
        _ => ("Episodes", s.episodes.to_string(), "100"),
    }
}

/// The fields.
#[function_component(HyperFields)]
pub fn hyper_fields(props: &HyperFieldsProps) -> Html {
    let errors = use_state(|| [None::<String>, None, None, None]);
    let field = |index: usize,
                 name: &'static str,
                 label: &'static str,
                 value: String,
                 step: &'static str| {
        let (s, on_change, errs_handle) = (
            props.settings.clone(),
            props.on_change.clone(),
            errors.clone(),
        );
        let onchange = Callback::from(move |e: Event| {
            let v = e.target_unchecked_into::<HtmlInputElement>().value();
            let mut errs = (*errs_handle).clone();
            match apply(&s, name, v.trim()) {
                Ok(next) => {
                    errs[index] = None;
                    on_change.emit(next);
                }
                Err(msg) => errs[index] = Some(msg),
            }
            errs_handle.set(errs);
        });
        let id = format!("field-{name}");
        let err_id = format!("{id}-error");
        html! {
            <div class="field">
                <label for={id.clone()}>{ label }</label>
                <input id={id} type="number" step={step} {value} {onchange}
                    aria-describedby={err_id.clone()} aria-invalid={errors[index].is_some().to_string()} />
                <p id={err_id} class="error" role="alert">{ errors[index].clone().unwrap_or_default() }</p>
            </div>
        }
    };
    let fields = props.keys.iter().take(4).enumerate().map(|(index, &key)| {
        let (label, value, step) = describe(key, &props.settings);
        field(index, key, label, value, step)
    });
    html! {
        <fieldset class="hyper-fields" disabled={props.disabled}>
            <legend>{ props.legend.clone() }</legend>
            { for fields }
        </fieldset>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_accept_what_links_accept() {
        let s = Settings {
            seed: 77,
            ..Settings::default()
        };
        assert_eq!(apply(&s, "alpha", "0.5").unwrap().alpha, 0.5);
        assert_eq!(apply(&s, "alpha", "0.5").unwrap().seed, 77);
        assert!(
            apply(&s, "alpha", "-1")
                .unwrap_err()
                .contains("learning rate")
        );
        assert!(apply(&s, "gamma", "NaN").is_err());
        assert!(apply(&s, "episodes", "1e9").unwrap_err().contains("100000"));
        assert_eq!(apply(&s, "seeds", "7").unwrap().seeds, 7);
        assert!(
            apply(&s, "seeds", "0")
                .unwrap_err()
                .contains("from 1 to 100")
        );
    }
}
