//! The DQN hyperparameters a learner may edit, as one typed enum: each parameter's URL key,
//! label, allowed range, and how it reads and writes a [`DqnConfig`] sit together in one
//! exhaustive match ([`DqnParam::def`]), so the URL parser, the form and the session cannot
//! disagree about a key, and a new parameter cannot be half added.

use core::fmt;

use icepole::agents::dqn::{DqnConfig, EpsilonSchedule, TargetNetwork};

/// Which recipe the run starts from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Recipe {
    /// The lesson's code to the letter, flaws included.
    #[default]
    Lesson,
    /// The lesson's network with its flaws fixed (see [`DqnConfig::improved`]).
    Improved,
}

impl Recipe {
    /// Both recipes, the lesson's first.
    pub const ALL: [Recipe; 2] = [Recipe::Lesson, Recipe::Improved];

    /// The value of `recipe=` in the URL.
    pub fn id(self) -> &'static str {
        match self {
            Recipe::Lesson => "lesson",
            Recipe::Improved => "improved",
        }
    }

    /// The recipe named by `id`, if any.
    pub fn from_id(id: &str) -> Option<Recipe> {
        Recipe::ALL.into_iter().find(|r| r.id() == id)
    }

    /// The recipe's own configuration, before any override.
    pub fn config(self) -> DqnConfig {
        match self {
            Recipe::Lesson => DqnConfig::lesson(),
            Recipe::Improved => DqnConfig::improved(),
        }
    }
}

/// The most episodes "draw every Nth episode" may skip.
pub const DRAW_EVERY_MAX: u32 = 1000;

/// The values a parameter may take: `low` to `high`, `low` itself excluded when `low_open`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// The smallest allowed value.
    pub low: f64,
    /// Whether `low` itself is excluded (for settings that must be positive).
    pub low_open: bool,
    /// The largest allowed value.
    pub high: f64,
    /// Whether only whole numbers are allowed.
    pub integer: bool,
}

/// Everything about one parameter.
#[derive(Debug, Clone, Copy)]
pub struct ParamDef {
    /// The name in the URL query and the form.
    pub key: &'static str,
    /// What the form calls it.
    pub label: &'static str,
    /// Its allowed values.
    pub range: Range,
    /// Its value in a configuration, `None` where the configuration has no such setting
    /// (the lesson's epsilon decays per episode, the improved one's per step).
    pub get: fn(&DqnConfig) -> Option<f64>,
    /// Writes it into a configuration that has it (does nothing otherwise).
    pub set: fn(&mut DqnConfig, f64),
}

const fn real(low: f64, low_open: bool, high: f64) -> Range {
    Range {
        low,
        low_open,
        high,
        integer: false,
    }
}

const fn whole(low: f64, high: f64) -> Range {
    Range {
        low,
        low_open: false,
        high,
        integer: true,
    }
}

/// One editable DQN hyperparameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DqnParam {
    /// Adam's learning rate.
    LearningRate,
    /// The discount gamma.
    Gamma,
    /// Transitions per training batch.
    BatchSize,
    /// The replay memory's capacity.
    ReplayCapacity,
    /// The most episodes the run may take.
    Episodes,
    /// Epsilon's floor (the lesson's) or end value (the improved recipe's).
    FinalEpsilon,
    /// The lesson's per-episode epsilon decay.
    EpsilonDecay,
    /// The improved recipe's epsilon ramp, in environment steps.
    EpsilonSteps,
    /// The improved recipe's soft target-network rate.
    Tau,
}

impl DqnParam {
    /// Every parameter, in the order the form shows them.
    pub const ALL: [DqnParam; 9] = [
        DqnParam::LearningRate,
        DqnParam::Gamma,
        DqnParam::BatchSize,
        DqnParam::ReplayCapacity,
        DqnParam::Episodes,
        DqnParam::FinalEpsilon,
        DqnParam::EpsilonDecay,
        DqnParam::EpsilonSteps,
        DqnParam::Tau,
    ];

    /// The parameter's key, label, range, getter and setter.
    pub fn def(self) -> ParamDef {
        use EpsilonSchedule::{LessonLogDecay, LinearPerStep};
        match self {
            DqnParam::LearningRate => ParamDef {
                key: "lr",
                label: "Learning rate",
                range: real(0.0, true, 1.0),
                get: |c| Some(c.learning_rate),
                set: |c, v| c.learning_rate = v,
            },
            DqnParam::Gamma => ParamDef {
                key: "dqn_gamma",
                label: "Discount gamma",
                range: real(0.0, false, 1.0),
                get: |c| Some(c.gamma),
                set: |c, v| c.gamma = v,
            },
            DqnParam::BatchSize => ParamDef {
                key: "batch",
                label: "Batch size",
                range: whole(1.0, 1024.0),
                get: |c| Some(c.batch_size as f64),
                set: |c, v| c.batch_size = v as usize,
            },
            DqnParam::ReplayCapacity => ParamDef {
                key: "memory",
                label: "Replay memory size",
                range: whole(1.0, 1_000_000.0),
                get: |c| Some(c.replay_capacity as f64),
                set: |c, v| c.replay_capacity = v as usize,
            },
            DqnParam::Episodes => ParamDef {
                key: "dqn_episodes",
                label: "Episodes at most",
                range: whole(1.0, 10_000.0),
                get: |c| Some(c.episodes as f64),
                set: |c, v| c.episodes = v as usize,
            },
            DqnParam::FinalEpsilon => ParamDef {
                key: "eps_min",
                label: "Final epsilon",
                range: real(0.0, false, 1.0),
                get: |c| match c.epsilon {
                    LessonLogDecay { min, .. } => Some(min),
                    LinearPerStep { end, .. } => Some(end),
                },
                set: |c, v| match &mut c.epsilon {
                    LessonLogDecay { min, .. } => *min = v,
                    LinearPerStep { end, .. } => *end = v,
                },
            },
            DqnParam::EpsilonDecay => ParamDef {
                key: "eps_decay",
                label: "Epsilon decay",
                range: real(0.0, true, 1.0),
                get: |c| match c.epsilon {
                    LessonLogDecay { decay, .. } => Some(decay),
                    LinearPerStep { .. } => None,
                },
                set: |c, v| {
                    if let LessonLogDecay { decay, .. } = &mut c.epsilon {
                        *decay = v;
                    }
                },
            },
            DqnParam::EpsilonSteps => ParamDef {
                key: "eps_steps",
                label: "Epsilon ramp (steps)",
                range: whole(1.0, 1_000_000.0),
                get: |c| match c.epsilon {
                    LinearPerStep { steps, .. } => Some(steps as f64),
                    LessonLogDecay { .. } => None,
                },
                set: |c, v| {
                    if let LinearPerStep { steps, .. } = &mut c.epsilon {
                        *steps = v as usize;
                    }
                },
            },
            DqnParam::Tau => ParamDef {
                key: "tau",
                label: "Target network tau",
                range: real(0.0, true, 1.0),
                get: |c| match c.target_network {
                    TargetNetwork::Soft { tau } => Some(tau),
                    _ => None,
                },
                set: |c, v| {
                    if let TargetNetwork::Soft { tau } = &mut c.target_network {
                        *tau = v;
                    }
                },
            },
        }
    }

    /// The name in the URL query and the form.
    pub fn key(self) -> &'static str {
        self.def().key
    }

    /// What the form calls it.
    pub fn label(self) -> &'static str {
        self.def().label
    }

    /// The parameter whose key is `key`, if any.
    pub fn from_key(key: &str) -> Option<DqnParam> {
        DqnParam::ALL.into_iter().find(|p| p.key() == key)
    }

    /// The recipe's own value, `None` where the recipe has no such setting.
    pub fn default_for(self, recipe: Recipe) -> Option<f64> {
        (self.def().get)(&recipe.config())
    }

    /// Whether the parameter means anything for `recipe` (the form hides the others).
    pub fn applies(self, recipe: Recipe) -> bool {
        self.default_for(recipe).is_some()
    }

    /// Reads typed text as a value of this parameter, or says exactly what is wrong with it.
    pub fn parse(self, text: &str) -> Result<f64, ParamError> {
        let def = self.def();
        let trimmed = text.trim();
        let value = trimmed
            .parse::<f64>()
            .ok()
            .filter(|v| !v.is_nan())
            .ok_or_else(|| ParamError::NotANumber {
                param: self,
                text: trimmed.to_string(),
            })?;
        let r = def.range;
        let above = if r.low_open {
            value > r.low
        } else {
            value >= r.low
        };
        if !above || value > r.high || value.is_infinite() {
            return Err(ParamError::OutOfRange { param: self, value });
        }
        if r.integer && value.fract() != 0.0 {
            return Err(ParamError::NotWhole { param: self, value });
        }
        Ok(value)
    }
}

/// Why typed text is not a usable value.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ParamError {
    /// The text is not a number at all (or is NaN).
    NotANumber {
        /// The parameter.
        param: DqnParam,
        /// The text as typed.
        text: String,
    },
    /// A number outside the allowed range (infinities included).
    OutOfRange {
        /// The parameter.
        param: DqnParam,
        /// The number typed.
        value: f64,
    },
    /// A fraction where only whole numbers make sense.
    NotWhole {
        /// The parameter.
        param: DqnParam,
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
            ParamError::NotANumber { param, text } => {
                write!(f, "{}: {text:?} is not a number", param.label())
            }
            ParamError::OutOfRange { param, value } => {
                let r = param.def().range;
                let low = if r.low_open { "more than" } else { "at least" };
                let kind = if value.is_infinite() {
                    "infinite"
                } else if *value <= r.low {
                    "too small"
                } else {
                    "too large"
                };
                write!(
                    f,
                    "{}: {} is {kind}; it must be {low} {} and at most {}",
                    param.label(),
                    readable(*value),
                    r.low,
                    r.high
                )
            }
            ParamError::NotWhole { param, value } => {
                write!(
                    f,
                    "{}: {} is not a whole number",
                    param.label(),
                    readable(*value)
                )
            }
        }
    }
}

impl core::error::Error for ParamError {}

/// The parameters a link changed from its recipe's defaults, kept in [`DqnParam::ALL`] order.
#[derive(Debug, Clone, PartialEq, Default, Hash)]
pub struct Overrides {
    // Bits, so the overrides can be a hook key (f64 is not `Hash`).
    values: Vec<(DqnParam, u64)>,
}

impl Overrides {
    /// The value set for `param`, if any.
    pub fn get(&self, param: DqnParam) -> Option<f64> {
        self.values
            .iter()
            .find(|(p, _)| *p == param)
            .map(|&(_, v)| f64::from_bits(v))
    }

    /// Sets `param`.
    pub fn set(&mut self, param: DqnParam, value: f64) {
        self.values.retain(|(p, _)| *p != param);
        // Kept in order by inserting in place: no instance of the standard sort for this.
        let at = self.values.partition_point(|(p, _)| *p < param);
        self.values.insert(at, (param, value.to_bits()));
    }

    /// Forgets every override (back to the recipe's defaults).
    pub fn clear(&mut self) {
        self.values.clear();
    }

    /// Whether nothing is overridden.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The overrides as URL query pairs.
    pub fn to_pairs(&self) -> Vec<(&'static str, String)> {
        self.values
            .iter()
            .map(|&(p, v)| (p.key(), f64::from_bits(v).to_string()))
            .collect()
    }

    /// The value `param` has in a run of `recipe` with these overrides (`None` where the
    /// recipe has no such setting).
    pub fn value_for(&self, recipe: Recipe, param: DqnParam) -> Option<f64> {
        let default = param.default_for(recipe)?;
        Some(self.get(param).unwrap_or(default))
    }

    /// `recipe`'s configuration with these overrides applied (the ones that apply to it);
    /// the core validates the result when a trainer is built.
    pub fn apply_to(&self, recipe: Recipe) -> DqnConfig {
        let mut config = recipe.config();
        for &(param, bits) in &self.values {
            if param.applies(recipe) {
                (param.def().set)(&mut config, f64::from_bits(bits));
            }
        }
        config
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_negative_huge_and_fractions_get_messages_that_name_the_setting() {
        let msg = |p: DqnParam, t: &str| p.parse(t).unwrap_err().to_string();
        let lr = DqnParam::LearningRate;
        assert_eq!(msg(lr, "NaN"), "Learning rate: \"NaN\" is not a number");
        assert_eq!(msg(lr, "fast"), "Learning rate: \"fast\" is not a number");
        assert_eq!(
            msg(lr, "-0.1"),
            "Learning rate: -0.1 is too small; it must be more than 0 and at most 1"
        );
        assert_eq!(
            msg(lr, "0"),
            "Learning rate: 0 is too small; it must be more than 0 and at most 1"
        );
        assert_eq!(
            msg(lr, "1e300"),
            "Learning rate: 1e300 is too large; it must be more than 0 and at most 1"
        );
        assert!(msg(lr, "inf").contains("is infinite"));
        let batch = DqnParam::BatchSize;
        assert_eq!(msg(batch, "2.5"), "Batch size: 2.5 is not a whole number");
        assert_eq!(batch.parse(" 64 "), Ok(64.0));
        assert_eq!(DqnParam::Gamma.parse("0"), Ok(0.0));
    }

    #[test]
    fn keys_are_unique_and_read_back() {
        for p in DqnParam::ALL {
            assert_eq!(DqnParam::from_key(p.key()), Some(p));
        }
        assert_eq!(DqnParam::from_key("nonsense"), None);
    }

    #[test]
    fn every_setter_writes_what_its_getter_reads() {
        for recipe in Recipe::ALL {
            for p in DqnParam::ALL {
                let mut c = recipe.config();
                let def = p.def();
                let value = if def.range.integer { 7.0 } else { 0.125 };
                (def.set)(&mut c, value);
                let expected = p.applies(recipe).then_some(value);
                assert_eq!((def.get)(&c), expected, "{p:?} in {recipe:?}");
            }
        }
    }

    #[test]
    fn overrides_keep_form_order_and_reach_the_config() {
        let mut o = Overrides::default();
        o.set(DqnParam::BatchSize, 32.0);
        o.set(DqnParam::LearningRate, 0.001);
        o.set(DqnParam::BatchSize, 16.0);
        assert_eq!(
            o.to_pairs(),
            [("lr", "0.001".to_string()), ("batch", "16".to_string())]
        );
        assert_eq!(o.get(DqnParam::BatchSize), Some(16.0));
        o.set(DqnParam::EpsilonDecay, 0.9);
        let lesson = o.apply_to(Recipe::Lesson);
        assert_eq!(lesson.learning_rate, 0.001);
        assert_eq!(
            lesson.epsilon,
            EpsilonSchedule::LessonLogDecay {
                min: 0.01,
                decay: 0.9
            }
        );
        // eps_decay is the lesson's; the improved recipe ignores it.
        assert_eq!(
            o.apply_to(Recipe::Improved).epsilon,
            DqnConfig::improved().epsilon
        );
        o.clear();
        assert!(o.is_empty());
    }

    #[test]
    fn defaults_are_the_recipes_own() {
        assert_eq!(
            DqnParam::LearningRate.default_for(Recipe::Lesson),
            Some(0.01)
        );
        assert_eq!(DqnParam::Gamma.default_for(Recipe::Lesson), Some(1.0));
        assert_eq!(
            DqnParam::LearningRate.default_for(Recipe::Improved),
            Some(1e-3)
        );
        assert_eq!(DqnParam::Tau.default_for(Recipe::Lesson), None);
        assert!(DqnParam::Tau.applies(Recipe::Improved));
    }

    #[test]
    fn recipes_round_trip_through_their_ids() {
        for r in Recipe::ALL {
            assert_eq!(Recipe::from_id(r.id()), Some(r));
        }
        assert_eq!(Recipe::from_id("best"), None);
    }
}
