//! [`Settings`] to and from the URL query. The browser side hands in decoded `(key, value)`
//! pairs and writes back the pairs [`Settings::to_pairs`] gives, so a link reproduces a run.
//! Every value that cannot be used gets a [`Notice`] naming the value actually in use.

use super::lesson::Lesson;
use super::lesson_defaults::LEARNING_KEYS;
use super::map_choice::MapChoice;
use super::plan_choice::{PlanMethod, PlanProblem};
use super::{Settings, limits};
use crate::dqn::params::{DRAW_EVERY_MAX, DqnParam, Recipe};

/// A query value that was not used, and the value that is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Notice {
    /// The query name, such as `alpha`.
    pub name: String,
    /// The value as it was in the URL.
    pub value: String,
    /// The value in use instead, as it would appear in the URL.
    pub used: String,
    /// Why the value was not used.
    pub reason: NoticeReason,
}

/// Why a query value was not used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoticeReason {
    /// The value is not one the setting accepts.
    Invalid,
    /// The name appears again later in the query, and the later value wins.
    Repeated,
}

impl core::fmt::Display for Notice {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let (name, value, used) = (&self.name, &self.value, &self.used);
        match self.reason {
            NoticeReason::Invalid => {
                write!(f, "{name}={value:?} is not valid; using {name}={used}")
            }
            NoticeReason::Repeated => write!(
                f,
                "{name} appears more than once; {name}={value:?} was ignored and {name}={used} is used"
            ),
        }
    }
}

/// What reading a query gives: the settings, whether it named a seed, and what was not used.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed {
    /// The settings, defaults where the query had none or a bad value.
    pub settings: Settings,
    /// `false` when the query had no usable seed, so the caller should draw one.
    pub has_seed: bool,
    /// One notice per value not used, in query order.
    pub notices: Vec<Notice>,
}

/// What the seed notice says is used when the query had no usable seed.
pub const FRESH_SEED: &str = "a fresh random seed";

/// Reads decoded query pairs. Unknown names are ignored (other tools may add their own); when
/// a name appears more than once, the last usable value wins.
pub fn parse(pairs: &[(String, String)]) -> Parsed {
    let mut s = Settings::default();
    let mut has_seed = false;
    // Why each pair's value is not used, if it is not, by the pair's index: named after the
    // loop, once the values in use are known, and in the link's order. (Indexed rather than
    // sorted: no instance of the standard sort in the wasm for this.)
    let mut rejected: Vec<Option<NoticeReason>> = pairs.iter().map(|_| None).collect();
    let mut accepted: Vec<(usize, &str)> = Vec::new();
    let mut widget = None;
    for (index, (name, value)) in pairs.iter().enumerate() {
        let v = value.trim();
        let ok = match name.as_str() {
            "lesson" => Lesson::from_id(v).map(|l| s.lesson = l).is_some(),
            "seed" => v
                .parse::<u64>()
                .ok()
                .map(|x| (s.seed, has_seed) = (x, true))
                .is_some(),
            "map" => MapChoice::from_query(v).map(|m| s.map = m).is_some(),
            "slippery" => parse_bool(v).map(|b| s.slippery = b).is_some(),
            "alpha" => in_range(v, 0.0, 1.0, false).map(|x| s.alpha = x).is_some(),
            "gamma" => in_range(v, 0.0, 1.0, true).map(|x| s.gamma = x).is_some(),
            "episodes" => int_in(v, limits::EPISODES)
                .map(|x| s.episodes = x)
                .is_some(),
            "speed" => int_in(v, limits::SPEED).map(|x| s.speed = x).is_some(),
            "embed" => parse_bool(v).map(|b| s.embed = b).is_some(),
            "workers" => parse_bool(v).map(|b| s.workers = b).is_some(),
            "present" => parse_bool(v).map(|b| s.present = b).is_some(),
            // Checked against the lesson's widgets once the lesson is known.
            "widget" => {
                widget = Some((index, v));
                true
            }
            "recipe" => Recipe::from_id(v).map(|r| s.recipe = r).is_some(),
            "draw_every" => int_in(v, (1, DRAW_EVERY_MAX))
                .map(|n| s.draw_every = n)
                .is_some(),
            "epsilon" => in_range(v, limits::EPSILON.0, limits::EPSILON.1, true)
                .map(|x| s.epsilon = x)
                .is_some(),
            "seeds" => int_in(v, limits::SEEDS).map(|n| s.seeds = n).is_some(),
            "method" => PlanMethod::from_id(v).map(|m| s.method = m).is_some(),
            "problem" => PlanProblem::from_id(v).map(|p| s.problem = p).is_some(),
            key => match DqnParam::from_key(key) {
                Some(param) => param.parse(v).map(|x| s.dqn.set(param, x)).is_ok(),
                None => continue,
            },
        };
        if !ok {
            rejected[index] = Some(NoticeReason::Invalid);
        } else if let Some(slot) = accepted.iter_mut().find(|(_, n)| *n == name.as_str()) {
            rejected[slot.0] = Some(NoticeReason::Repeated);
            slot.0 = index;
        } else {
            accepted.push((index, name.as_str()));
        }
    }
    if let Some((index, name)) = widget {
        match s.lesson.widgets().iter().find(|w| **w == name) {
            Some(w) => s.widget = Some(*w),
            None => rejected[index] = Some(NoticeReason::Invalid),
        }
    }
    // The learning settings the link did not give are the lesson's own.
    let defaults = s.lesson.learning_defaults();
    for key in LEARNING_KEYS {
        if !accepted.iter().any(|(_, name)| *name == key) {
            s.take_default(key, defaults);
        }
    }
    let notices = rejected
        .into_iter()
        .zip(pairs)
        .filter_map(|(reason, (name, value))| {
            Some(Notice {
                name: name.clone(),
                value: value.clone(),
                used: used_value(name, &s, has_seed),
                reason: reason?,
            })
        })
        .collect();
    Parsed {
        settings: s,
        has_seed,
        notices,
    }
}

/// The value of `name` in use, as the URL would show it.
fn used_value(name: &str, s: &Settings, has_seed: bool) -> String {
    match name {
        "seed" if !has_seed => FRESH_SEED.into(),
        "recipe" => s.recipe.id().into(),
        "draw_every" => s.draw_every.to_string(),
        "embed" => u8::from(s.embed).to_string(),
        "workers" => u8::from(s.workers).to_string(),
        "present" => u8::from(s.present).to_string(),
        "widget" => "none: the whole lesson".into(),
        "epsilon" => s.epsilon.to_string(),
        "seeds" => s.seeds.to_string(),
        "method" => s.method.id().into(),
        "problem" => s.problem.id().into(),
        key => match DqnParam::from_key(key) {
            Some(param) => s
                .dqn
                .value_for(s.recipe, param)
                .map_or_else(|| "the recipe's default".into(), |v| v.to_string()),
            None => s
                .to_pairs()
                .into_iter()
                .find(|(n, _)| *n == key)
                .map(|(_, v)| v)
                .unwrap_or_default(),
        },
    }
}

fn parse_bool(v: &str) -> Option<bool> {
    match v {
        "0" | "false" => Some(false),
        "1" | "true" => Some(true),
        _ => None,
    }
}

/// A float in `(low, high]` (or `[low, high]` when `low_inclusive`), finite.
fn in_range(v: &str, low: f64, high: f64, low_inclusive: bool) -> Option<f64> {
    let x: f64 = v.parse().ok()?;
    let above = if low_inclusive { x >= low } else { x > low };
    (x.is_finite() && above && x <= high).then_some(x)
}

fn int_in(v: &str, (low, high): (u32, u32)) -> Option<u32> {
    v.parse::<u32>().ok().filter(|x| (low..=high).contains(x))
}

impl Settings {
    /// The query pairs of these settings, in a stable order; `embed` only when set, `workers`
    /// only when off.
    pub fn to_pairs(&self) -> Vec<(&'static str, String)> {
        let mut out = vec![
            ("lesson", self.lesson.id().to_string()),
            ("seed", self.seed.to_string()),
            ("map", self.map.to_query()),
            ("slippery", u8::from(self.slippery).to_string()),
            // Rust's `Display` is the shortest text that reads back as the same float.
            ("alpha", self.alpha.to_string()),
            ("gamma", self.gamma.to_string()),
            ("episodes", self.episodes.to_string()),
            ("speed", self.speed.to_string()),
        ];
        // The DQN settings only when they matter, so other lessons' links stay short.
        if self.lesson == Lesson::Dqn || self.recipe != Recipe::Lesson {
            out.push(("recipe", self.recipe.id().to_string()));
        }
        if self.lesson == Lesson::Dqn || self.draw_every != Settings::default().draw_every {
            out.push(("draw_every", self.draw_every.to_string()));
        }
        out.extend(self.dqn.to_pairs());
        // Likewise the CliffWalking and planning lessons' own keys.
        let default = Settings::default();
        let cliff = self.lesson == Lesson::CliffWalking;
        if cliff || self.epsilon != default.epsilon {
            out.push(("epsilon", self.epsilon.to_string()));
        }
        if cliff || self.seeds != default.seeds {
            out.push(("seeds", self.seeds.to_string()));
        }
        let planning = self.lesson == Lesson::Planning;
        if planning || self.method != default.method {
            out.push(("method", self.method.id().to_string()));
        }
        if planning || self.problem != default.problem {
            out.push(("problem", self.problem.id().to_string()));
        }
        if self.embed {
            out.push(("embed", "1".into()));
        }
        if !self.workers {
            out.push(("workers", "0".into()));
        }
        if let Some(widget) = self.widget {
            out.push(("widget", widget.into()));
        }
        if self.present {
            out.push(("present", "1".into()));
        }
        out
    }
}
