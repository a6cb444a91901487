//! The page's state as it lives in the URL query: which lesson, which seed, which map and the
//! learning settings. Pure logic (no DOM): the browser side hands in decoded `(key, value)`
//! pairs and writes back the pairs [`Settings::to_pairs`] gives, so a link reproduces a run.

use crate::components::dqn_params::{DRAW_EVERY_MAX, Overrides, Recipe, parse_value, spec_of};

/// One lesson of the page, in teaching order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Lesson {
    /// Agent and environment: the three-state MDP.
    Mdp,
    /// FrozenLake, played by hand or by a random agent.
    FrozenLake,
    /// Tabular Q-learning on FrozenLake.
    QLearning,
    /// CartPole (the next part of the app).
    CartPole,
    /// A deep Q-network on CartPole (the next part of the app).
    Dqn,
}

impl Lesson {
    /// Every lesson, in teaching order.
    pub const ALL: [Lesson; 5] = [
        Lesson::Mdp,
        Lesson::FrozenLake,
        Lesson::QLearning,
        Lesson::CartPole,
        Lesson::Dqn,
    ];

    /// The value of `lesson=` in the URL.
    pub fn id(self) -> &'static str {
        match self {
            Lesson::Mdp => "mdp",
            Lesson::FrozenLake => "frozenlake",
            Lesson::QLearning => "qlearning",
            Lesson::CartPole => "cartpole",
            Lesson::Dqn => "dqn",
        }
    }

    /// The lesson's title in the navigation.
    pub fn title(self) -> &'static str {
        match self {
            Lesson::Mdp => "Agent and environment: an MDP",
            Lesson::FrozenLake => "FrozenLake",
            Lesson::QLearning => "Q-learning",
            Lesson::CartPole => "CartPole",
            Lesson::Dqn => "Deep Q-network (DQN)",
        }
    }

    /// The lesson named by `id`, if any.
    pub fn from_id(id: &str) -> Option<Lesson> {
        Lesson::ALL.into_iter().find(|l| l.id() == id)
    }
}

/// Which FrozenLake map to use.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MapChoice {
    /// Gymnasium's 4x4 map.
    FourByFour,
    /// Gymnasium's 8x8 map.
    EightByEight,
    /// A random 8x8 map with a path to the goal, drawn from the run's seed.
    Random,
    /// A map typed in by the learner, rows separated by commas (`SFFF,FHFH,FFFH,HFFG`).
    Rows(String),
}

impl MapChoice {
    /// The value of `map=` in the URL.
    pub fn to_query(&self) -> String {
        match self {
            MapChoice::FourByFour => "4x4".into(),
            MapChoice::EightByEight => "8x8".into(),
            MapChoice::Random => "random".into(),
            MapChoice::Rows(rows) => rows.clone(),
        }
    }

    /// Reads `map=`. Typed rows are checked here only for their characters; the core checks
    /// the rest (rectangular, one start, one goal) when the map is built.
    pub fn from_query(value: &str) -> Option<MapChoice> {
        match value {
            "4x4" => Some(MapChoice::FourByFour),
            "8x8" => Some(MapChoice::EightByEight),
            "random" => Some(MapChoice::Random),
            rows if !rows.is_empty()
                && rows.len() <= 1200
                && rows
                    .chars()
                    .all(|c| matches!(c, 'S' | 'F' | 'H' | 'G' | ',')) =>
            {
                Some(MapChoice::Rows(rows.to_string()))
            }
            _ => None,
        }
    }
}

/// Every setting a link carries. `Default` gives the lesson's own values.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// The lesson on screen.
    pub lesson: Lesson,
    /// The seed of every random draw of the run.
    pub seed: u64,
    /// The FrozenLake map.
    pub map: MapChoice,
    /// Whether the ice is slippery (a move goes sideways two times in three).
    pub slippery: bool,
    /// Q-learning's learning rate.
    pub alpha: f64,
    /// The discount factor.
    pub gamma: f64,
    /// How many episodes Q-learning trains.
    pub episodes: u32,
    /// Animation speed in environment steps per second.
    pub speed: u32,
    /// Show the lesson's widgets alone, for an iframe.
    pub embed: bool,
    /// The DQN lesson's recipe.
    pub recipe: Recipe,
    /// The DQN hyperparameters the learner changed from the recipe's defaults.
    pub dqn: Overrides,
    /// The DQN lesson draws every this many episodes (the lesson's code used 100).
    pub draw_every: u32,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            lesson: Lesson::Mdp,
            seed: 0,
            map: MapChoice::FourByFour,
            slippery: true,
            alpha: 0.1,
            gamma: 0.95,
            episodes: 2000,
            speed: 20,
            embed: false,
            recipe: Recipe::Lesson,
            dqn: Overrides::default(),
            draw_every: 10,
        }
    }
}

/// Bounds the controls and the URL share.
pub mod limits {
    /// Fewest and most training episodes.
    pub const EPISODES: (u32, u32) = (1, 100_000);
    /// Slowest and fastest animation, in steps per second.
    pub const SPEED: (u32, u32) = (1, 1000);
}

/// A query value that could not be used, and what was used instead.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Notice {
    /// The query name, such as `alpha`.
    pub name: String,
    /// The value as it was in the URL.
    pub value: String,
    /// The value used instead, as it would appear in the URL.
    pub used: String,
}

impl core::fmt::Display for Notice {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{}={:?} is not valid; using {}={}",
            self.name, self.value, self.name, self.used
        )
    }
}

/// What reading a query gives: the settings, whether it named a seed, and what was rejected.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed {
    /// The settings, defaults where the query had none or a bad value.
    pub settings: Settings,
    /// `false` when the query had no usable seed, so the caller should draw one.
    pub has_seed: bool,
    /// One notice per rejected value, in query order.
    pub notices: Vec<Notice>,
}

/// Reads decoded query pairs. Unknown names are ignored (other tools may add their own).
pub fn parse(pairs: &[(String, String)]) -> Parsed {
    let mut s = Settings::default();
    let d = Settings::default();
    let mut notices = Vec::new();
    let mut has_seed = false;
    for (name, value) in pairs {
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
            "recipe" => Recipe::from_id(v).map(|r| s.recipe = r).is_some(),
            "draw_every" => int_in(v, (1, DRAW_EVERY_MAX))
                .map(|n| s.draw_every = n)
                .is_some(),
            key if spec_of(key).is_some() => spec_of(key)
                .and_then(|spec| parse_value(spec, v).ok())
                .map(|x| s.dqn.set(key, x))
                .is_some(),
            _ => true,
        };
        if !ok {
            let used = default_of(name, &d);
            notices.push(Notice {
                name: name.clone(),
                value: value.clone(),
                used,
            });
        }
    }
    Parsed {
        settings: s,
        has_seed,
        notices,
    }
}

fn default_of(name: &str, d: &Settings) -> String {
    d.to_pairs()
        .into_iter()
        .find(|(n, _)| *n == name)
        .map(|(_, v)| v)
        .unwrap_or_else(|| match name {
            "seed" => "a fresh random seed".into(),
            "recipe" => d.recipe.id().into(),
            "draw_every" => d.draw_every.to_string(),
            key if spec_of(key).is_some() => "the recipe's default".into(),
            _ => "0".into(),
        })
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
    /// The query pairs of these settings, in a stable order; `embed` only when set.
    pub fn to_pairs(&self) -> Vec<(&'static str, String)> {
        let mut out = vec![
            ("lesson", self.lesson.id().to_string()),
            ("seed", self.seed.to_string()),
            ("map", self.map.to_query()),
            ("slippery", u8::from(self.slippery).to_string()),
            ("alpha", fmt_float(self.alpha)),
            ("gamma", fmt_float(self.gamma)),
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
        if self.embed {
            out.push(("embed", "1".into()));
        }
        out
    }
}

/// The shortest text that reads back as the same float (Rust's `Display` round-trips).
fn fmt_float(x: f64) -> String {
    x.to_string()
}

#[cfg(test)]
#[path = "url_state_tests.rs"]
mod tests;
