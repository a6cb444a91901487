//! The DQN hyperparameters a learner may edit, without Yew: which recipe they start from,
//! each setting's name in the URL, its label, its allowed range, and the check that turns
//! typed text into a number or a message that says exactly what is wrong with it.

use core::fmt;

/// Which recipe the run starts from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Recipe {
    /// The lesson's code to the letter, flaws included.
    #[default]
    Lesson,
    /// The lesson's network with its flaws fixed (a target network, a replay update every
    /// step, time limits not treated as failures).
    Improved,
}

impl Recipe {
    /// The value of `recipe=` in the URL.
    pub fn id(self) -> &'static str {
        match self {
            Recipe::Lesson => "lesson",
            Recipe::Improved => "improved",
        }
    }

    /// The recipe named by `id`, if any.
    pub fn from_id(id: &str) -> Option<Recipe> {
        match id {
            "lesson" => Some(Recipe::Lesson),
            "improved" => Some(Recipe::Improved),
            _ => None,
        }
    }
}

/// The most episodes "draw every Nth episode" may skip.
pub const DRAW_EVERY_MAX: u32 = 1000;

/// One editable setting: its URL name, its label, and the closed range it must lie in
/// (`low_open` makes the lower end exclusive, for settings that must be positive).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// The name in the URL query and the form.
    pub key: &'static str,
    /// What the form calls it.
    pub label: &'static str,
    /// The smallest allowed value.
    pub low: f64,
    /// Whether `low` itself is excluded.
    pub low_open: bool,
    /// The largest allowed value.
    pub high: f64,
    /// Whether only whole numbers are allowed.
    pub integer: bool,
}

const fn spec(
    key: &'static str,
    label: &'static str,
    low: f64,
    low_open: bool,
    high: f64,
    integer: bool,
) -> ParamSpec {
    ParamSpec {
        key,
        label,
        low,
        low_open,
        high,
        integer,
    }
}

/// Every editable setting, in the order the form shows them. Not every one applies to both
/// recipes (the lesson's epsilon decays per episode, the improved one's per step).
pub static PARAMS: [ParamSpec; 9] = [
    spec("lr", "Learning rate", 0.0, true, 1.0, false),
    spec("dqn_gamma", "Discount gamma", 0.0, false, 1.0, false),
    spec("batch", "Batch size", 1.0, false, 1024.0, true),
    spec(
        "memory",
        "Replay memory size",
        1.0,
        false,
        1_000_000.0,
        true,
    ),
    spec(
        "dqn_episodes",
        "Episodes at most",
        1.0,
        false,
        10_000.0,
        true,
    ),
    spec("eps_min", "Final epsilon", 0.0, false, 1.0, false),
    spec("eps_decay", "Epsilon decay", 0.0, true, 1.0, false),
    spec(
        "eps_steps",
        "Epsilon ramp (steps)",
        1.0,
        false,
        1_000_000.0,
        true,
    ),
    spec("tau", "Target network tau", 0.0, true, 1.0, false),
];

/// The setting called `key`, if there is one.
pub fn spec_of(key: &str) -> Option<&'static ParamSpec> {
    PARAMS.iter().find(|p| p.key == key)
}

/// Why typed text is not a usable value.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ParamError {
    /// The text is not a number at all (or is NaN).
    NotANumber {
        /// The setting's label.
        label: &'static str,
        /// The text as typed.
        text: String,
    },
    /// A number outside the allowed range (infinities included).
    OutOfRange {
        /// The setting.
        spec: ParamSpec,
        /// The number typed.
        value: f64,
    },
    /// A fraction where only whole numbers make sense.
    NotWhole {
        /// The setting's label.
        label: &'static str,
        /// The number typed.
        value: f64,
    },
}

/// A number as a person would type it: `1e308`, not 309 digits.
fn readable(x: f64) -> String {
    if x.is_finite() && x != 0.0 && !(1e-4..1e7).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::NotANumber { label, text } => {
                write!(f, "{label}: {text:?} is not a number")
            }
            ParamError::OutOfRange { spec, value } => {
                let low = if spec.low_open {
                    "more than"
                } else {
                    "at least"
                };
                let kind = if value.is_infinite() {
                    "infinite"
                } else if *value <= spec.low {
                    "too small"
                } else {
                    "too large"
                };
                write!(
                    f,
                    "{}: {} is {kind}; it must be {low} {} and at most {}",
                    spec.label,
                    readable(*value),
                    spec.low,
                    spec.high
                )
            }
            ParamError::NotWhole { label, value } => {
                write!(f, "{label}: {} is not a whole number", readable(*value))
            }
        }
    }
}

impl core::error::Error for ParamError {}

/// Reads `text` as a value of `spec`: a finite number in range, whole if it must be.
pub fn parse_value(spec: &ParamSpec, text: &str) -> Result<f64, ParamError> {
    let trimmed = text.trim();
    let value: f64 = trimmed
        .parse()
        .ok()
        .filter(|v: &f64| !v.is_nan())
        .ok_or_else(|| ParamError::NotANumber {
            label: spec.label,
            text: trimmed.to_string(),
        })?;
    let above = if spec.low_open {
        value > spec.low
    } else {
        value >= spec.low
    };
    if !above || value > spec.high || value.is_infinite() {
        return Err(ParamError::OutOfRange { spec: *spec, value });
    }
    if spec.integer && value.fract() != 0.0 {
        return Err(ParamError::NotWhole {
            label: spec.label,
            value,
        });
    }
    Ok(value)
}

/// The settings a link changed from its recipe's defaults, in [`PARAMS`] order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Overrides {
    values: Vec<(&'static str, f64)>,
}

impl Overrides {
    /// The value set for `key`, if any.
    pub fn get(&self, key: &str) -> Option<f64> {
        self.values.iter().find(|(k, _)| *k == key).map(|&(_, v)| v)
    }

    /// Sets `key` (ignored if no such setting exists) and keeps [`PARAMS`] order.
    pub fn set(&mut self, key: &str, value: f64) {
        let Some(spec) = spec_of(key) else { return };
        self.values.retain(|(k, _)| *k != key);
        self.values.push((spec.key, value));
        self.values
            .sort_by_key(|(k, _)| PARAMS.iter().position(|p| p.key == *k));
    }

    /// Forgets every override (back to the recipe's defaults).
    pub fn clear(&mut self) {
        self.values.clear();
    }

    /// The overrides as URL query pairs.
    pub fn to_pairs(&self) -> Vec<(&'static str, String)> {
        self.values
            .iter()
            .map(|&(k, v)| (k, v.to_string()))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lr() -> &'static ParamSpec {
        spec_of("lr").unwrap()
    }

    #[test]
    fn nan_negative_huge_and_fractions_get_messages_that_name_the_setting() {
        let msg = |spec: &ParamSpec, t: &str| parse_value(spec, t).unwrap_err().to_string();
        assert_eq!(msg(lr(), "NaN"), "Learning rate: \"NaN\" is not a number");
        assert_eq!(msg(lr(), "fast"), "Learning rate: \"fast\" is not a number");
        assert_eq!(
            msg(lr(), "-0.1"),
            "Learning rate: -0.1 is too small; it must be more than 0 and at most 1"
        );
        assert_eq!(
            msg(lr(), "0"),
            "Learning rate: 0 is too small; it must be more than 0 and at most 1"
        );
        assert_eq!(
            msg(lr(), "1e300"),
            "Learning rate: 1e300 is too large; it must be more than 0 and at most 1"
        );
        assert!(msg(lr(), "inf").contains("is infinite"));
        let batch = spec_of("batch").unwrap();
        assert_eq!(msg(batch, "2.5"), "Batch size: 2.5 is not a whole number");
        assert_eq!(parse_value(batch, " 64 "), Ok(64.0));
        assert_eq!(parse_value(spec_of("dqn_gamma").unwrap(), "0"), Ok(0.0));
    }

    #[test]
    fn overrides_keep_form_order_and_ignore_unknown_keys() {
        let mut o = Overrides::default();
        o.set("batch", 32.0);
        o.set("lr", 0.001);
        o.set("nonsense", 1.0);
        o.set("batch", 16.0);
        assert_eq!(
            o.to_pairs(),
            [("lr", "0.001".to_string()), ("batch", "16".to_string())]
        );
        assert_eq!(o.get("batch"), Some(16.0));
        o.clear();
        assert_eq!(o.get("lr"), None);
    }

    #[test]
    fn recipes_round_trip_through_their_ids() {
        for r in [Recipe::Lesson, Recipe::Improved] {
            assert_eq!(Recipe::from_id(r.id()), Some(r));
        }
        assert_eq!(Recipe::from_id("best"), None);
    }
}
