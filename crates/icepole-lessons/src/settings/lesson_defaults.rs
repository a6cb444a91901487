//! The learning settings each lesson opens with. The FrozenLake lessons (Q-learning among
//! them) share the first lesson's alpha 0.1, gamma 0.95, 2000 episodes and slippery ice; the
//! CliffWalking lesson opens with Sutton and Barto's Example 6.6 instead (alpha 0.5, gamma 1,
//! 500 episodes, firm ground). A link that names a value keeps it; a link that does not gets
//! the lesson's own; and moving between two lessons with different defaults takes the new
//! lesson's, so neither lesson opens with settings meant for the other.

use super::{Lesson, Settings};

/// The learning settings a lesson opens with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LearningDefaults {
    /// The learning rate.
    pub alpha: f64,
    /// The discount.
    pub gamma: f64,
    /// Training episodes.
    pub episodes: u32,
    /// Whether the ground is slippery.
    pub slippery: bool,
}

impl LearningDefaults {
    /// The default settings with these learning settings, on `slippery` ground and with
    /// `seed`: the run a lesson's own examples and predictions make.
    pub fn settings(&self, slippery: bool, seed: u64) -> Settings {
        Settings {
            alpha: self.alpha,
            gamma: self.gamma,
            episodes: self.episodes,
            slippery,
            seed,
            ..Settings::default()
        }
    }
}

/// The FrozenLake lessons' settings (the first lesson's code).
pub const FROZEN_LAKE: LearningDefaults = LearningDefaults {
    alpha: 0.1,
    gamma: 0.95,
    episodes: 2000,
    slippery: true,
};

/// Sutton and Barto's Example 6.6 (Reinforcement Learning: An Introduction, 2nd edition,
/// 2018): alpha 0.5, no discount, 500 episodes, firm ground.
pub const CLIFF_WALKING: LearningDefaults = LearningDefaults {
    alpha: 0.5,
    gamma: 1.0,
    episodes: 500,
    slippery: false,
};

/// The URL keys the defaults cover.
pub const LEARNING_KEYS: [&str; 4] = ["alpha", "gamma", "episodes", "slippery"];

impl Lesson {
    /// The learning settings this lesson opens with.
    pub fn learning_defaults(self) -> LearningDefaults {
        match self {
            Lesson::CliffWalking => CLIFF_WALKING,
            _ => FROZEN_LAKE,
        }
    }
}

impl Settings {
    /// Sets the learning key `key` (one of [`LEARNING_KEYS`]) to its value in `defaults`.
    pub(crate) fn take_default(&mut self, key: &str, defaults: LearningDefaults) {
        match key {
            "alpha" => self.alpha = defaults.alpha,
            "gamma" => self.gamma = defaults.gamma,
            "episodes" => self.episodes = defaults.episodes,
            "slippery" => self.slippery = defaults.slippery,
            _ => {}
        }
    }

    /// These settings on `lesson`: everything kept, except that the learning settings become
    /// the new lesson's defaults when its defaults differ from the current lesson's.
    pub fn switched_to(&self, lesson: Lesson) -> Settings {
        let mut next = Settings {
            lesson,
            ..self.clone()
        };
        let defaults = lesson.learning_defaults();
        if defaults != self.lesson.learning_defaults() {
            for key in LEARNING_KEYS {
                next.take_default(key, defaults);
            }
        }
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lessons_own_run_has_its_learning_settings() {
        let s = CLIFF_WALKING.settings(true, 12);
        assert_eq!((s.alpha, s.gamma, s.episodes), (0.5, 1.0, 500));
        assert_eq!((s.slippery, s.seed), (true, 12));
        assert_eq!(s.lesson, Settings::default().lesson);
    }

    #[test]
    fn lessons_with_the_same_defaults_keep_the_learners_values() {
        let s = Settings {
            lesson: Lesson::FrozenLake,
            alpha: 0.3,
            slippery: false,
            ..Settings::default()
        };
        let q = s.switched_to(Lesson::QLearning);
        assert_eq!(
            (q.lesson, q.alpha, q.slippery),
            (Lesson::QLearning, 0.3, false)
        );
        assert_eq!(s.switched_to(Lesson::Planning).alpha, 0.3);
    }

    #[test]
    fn the_cliff_lesson_opens_with_example_6_6_and_leaving_it_restores_the_lakes() {
        let s = Settings {
            lesson: Lesson::QLearning,
            alpha: 0.3,
            seed: 9,
            ..Settings::default()
        };
        let cliff = s.switched_to(Lesson::CliffWalking);
        assert_eq!(
            (cliff.alpha, cliff.gamma, cliff.episodes, cliff.slippery),
            (0.5, 1.0, 500, false)
        );
        assert_eq!(cliff.seed, 9);
        let back = cliff.switched_to(Lesson::QLearning);
        assert_eq!(
            (back.alpha, back.gamma, back.episodes, back.slippery),
            (0.1, 0.95, 2000, true)
        );
    }

    #[test]
    fn the_settings_default_is_the_frozen_lake_lessons() {
        let d = Settings::default();
        assert_eq!(
            LearningDefaults {
                alpha: d.alpha,
                gamma: d.gamma,
                episodes: d.episodes,
                slippery: d.slippery
            },
            FROZEN_LAKE
        );
    }
}
