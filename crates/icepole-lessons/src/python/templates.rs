//! The scripts' templates, `crates/icepole-lessons/python/*.py`: real Python files with
//! `{{KEY}}` placeholders and `# @tag` line markers ([`Script::fill`](super::Script::fill)).
//! The page fetches them from beside the app when a code panel opens, so they are not in its
//! download: built for the browser (wasm32) a template's `text` is empty, and only the
//! native side (tests, the export check) reads the text from here. A template may take in
//! another whole, a part two scripts share (a lesson's `train`): its placeholder gives way to
//! the part's text before the values are filled ([`Template::source`]).

/// The [`Template`] of the file `$file` in `python/`: its path beside the app, and its text on
/// native builds (nothing on wasm32, where the page fetches the file).
/// `template!("a.py", "KEY" => PART)` takes in the template `PART` where `{{KEY}}` stands.
macro_rules! template {
    ($file:literal) => {
        template!(@ $file, None)
    };
    ($file:literal, $key:literal => $part:expr) => {
        template!(@ $file, Some(($key, &$part)))
    };
    (@ $file:literal, $part:expr) => {
        Template {
            path: concat!("python/", $file),
            text: if cfg!(target_arch = "wasm32") {
                ""
            } else {
                include_str!(concat!("../../python/", $file))
            },
            part: $part,
        }
    };
}

/// A template: its path beside the app and its text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Template {
    /// Where the page fetches it (Trunk copies the folder to `dist/python/`).
    pub path: &'static str,
    /// The text, for native callers (empty on wasm32).
    pub text: &'static str,
    /// The part it takes in: the placeholder's key and the part's template.
    pub part: Option<(&'static str, &'static Template)>,
}

impl Template {
    /// The whole template, its part taken in (native callers; the page composes the texts it
    /// fetched with [`take_in`]).
    pub fn source(&self) -> String {
        match self.part {
            Some((key, part)) => take_in(self.text, key, &part.source()),
            None => self.text.to_string(),
        }
    }
}

/// `text` with the placeholder `{{key}}` given way to the text of the part (its last newline
/// dropped: the placeholder's line keeps its own).
pub fn take_in(text: &str, key: &str, part: &str) -> String {
    text.replace(&format!("{{{{{key}}}}}"), part.trim_end_matches('\n'))
}

/// The FrozenLake lesson's random agent.
pub const FROZEN_LAKE: Template = template!("frozen_lake.py");

/// The Q-learning lesson's training in NumPy: one run of the lesson's Q-learning from a
/// seed, and its goal counts per tenth. The lesson's two scripts take it in.
pub const Q_LEARNING_TRAIN: Template = template!("q_learning_train.py");

/// The Q-learning lesson's run.
pub const Q_LEARNING: Template = template!("q_learning.py", "TRAIN" => Q_LEARNING_TRAIN);

/// The Q-learning lesson's comparison: several seeds, slippery and firm ice side by side.
pub const Q_LEARNING_COMPARE: Template =
    template!("q_learning_compare.py", "TRAIN" => Q_LEARNING_TRAIN);

/// The CartPole lesson's random agent.
pub const CART_POLE: Template = template!("cart_pole.py");

/// The CartPole lesson's episode on screen, its pushes replayed.
pub const CART_POLE_PUSHES: Template = template!("cart_pole_pushes.py");

/// The CartPole lesson's table size: a Q-table's against the network's weights.
pub const CART_POLE_TABLE: Template = template!("cart_pole_table.py");

/// The MDP lesson's random walk.
pub const MDP: Template = template!("mdp.py");

/// The DQN recipe's training in PyTorch: one run of the recipe the settings name, from a
/// seed. The DQN lesson's two scripts take it in.
pub const DQN_TRAIN: Template = template!("dqn_train.py");

/// The DQN lesson's recipe, in PyTorch.
pub const DQN: Template = template!("dqn.py", "TRAIN" => DQN_TRAIN);

/// The DQN lesson's many seeds of each recipe, in PyTorch.
pub const DQN_SEEDS: Template = template!("dqn_seeds.py", "TRAIN" => DQN_TRAIN);

/// The Planning lesson's value iteration and policy iteration.
pub const PLANNING: Template = template!("planning.py");

/// The CliffWalking lesson's race: the three agents on the page's seeds.
pub const CLIFF_WALKING: Template = template!("cliff_walking.py");
