//! Everything a link carries: the lesson on screen, the seed, the map and the learning
//! settings. [`query`] reads and writes them as the URL query, so a link reproduces a run.

pub mod lesson;
pub mod lesson_defaults;
pub mod map_choice;
pub mod plan_choice;
pub mod query;

pub use lesson::Lesson;
pub use map_choice::MapChoice;
pub use plan_choice::{PlanMethod, PlanProblem};

use crate::dqn::params::{Overrides, Recipe};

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
    /// One widget of the lesson alone (one of [`Lesson::widgets`]), for an iframe.
    pub widget: Option<&'static str>,
    /// Presenter mode: larger text, canvases and chart labels, for a room.
    pub present: bool,
    /// The DQN lesson's recipe.
    pub recipe: Recipe,
    /// The DQN hyperparameters the learner changed from the recipe's defaults.
    pub dqn: Overrides,
    /// The DQN lesson draws every this many episodes (the lesson's code used 100).
    pub draw_every: u32,
    /// The CliffWalking lesson's chance of a random action.
    pub epsilon: f64,
    /// How many seeds the CliffWalking lesson runs for each of its three agents.
    pub seeds: u32,
    /// The planning lesson's planner.
    pub method: PlanMethod,
    /// What the planning lesson plans on.
    pub problem: PlanProblem,
    /// Whether training may run in Web Workers; `workers=0` makes it run on the page's main
    /// thread, as it must where workers are unavailable.
    pub workers: bool,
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
            widget: None,
            present: false,
            recipe: Recipe::Lesson,
            dqn: Overrides::default(),
            draw_every: 10,
            epsilon: 0.1,
            seeds: 20,
            method: PlanMethod::Value,
            problem: PlanProblem::Lake,
            workers: true,
        }
    }
}

impl Settings {
    /// Whether the page shows widgets only, without its header, navigation and prose: with
    /// `embed=1`, or when one widget is embedded alone.
    pub fn is_embedded(&self) -> bool {
        self.embed || self.widget.is_some()
    }

    /// Whether the part of the lesson called `name` is shown: every part, unless one widget
    /// is embedded alone.
    pub fn shows(&self, name: &str) -> bool {
        self.widget.is_none_or(|w| w == name)
    }

    /// The lesson's own values for everything but the lesson, the seed and the layout
    /// (`embed`, `widget`, `present`) and whether workers may train: what "Restore lesson
    /// defaults" gives.
    pub fn lesson_defaults(&self) -> Settings {
        Settings {
            lesson: self.lesson,
            seed: self.seed,
            embed: self.embed,
            widget: self.widget,
            present: self.present,
            workers: self.workers,
            ..Settings::default()
        }
    }
}

/// Bounds the controls and the URL share.
pub mod limits {
    use icepole::limits;

    /// Fewest and most training episodes: the core's limit, the same as the command line's.
    pub const EPISODES: (u32, u32) = (limits::EPISODES.min as u32, limits::EPISODES.max as u32);
    /// Slowest and fastest animation, in steps per second.
    pub const SPEED: (u32, u32) = (1, 1000);
    /// The CliffWalking lesson's epsilon. Above 0.5 the walk is close to random and one run of
    /// 500 episodes takes seconds (at 1, some 0.2 s natively), so the page stops there.
    pub const EPSILON: (f64, f64) = (0.0, 0.5);
    /// Fewest and most seeds per agent in the CliffWalking lesson.
    pub const SEEDS: (u32, u32) = (1, 100);
}

#[cfg(test)]
mod tests;
