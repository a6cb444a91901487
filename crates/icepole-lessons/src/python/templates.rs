//! The scripts' templates, `crates/icepole-lessons/python/*.py`: real Python files with
//! `{{KEY}}` placeholders and `# @tag` line markers ([`Script::fill`](super::Script::fill)).
//! The page fetches them from beside the app when a code panel opens, so they are not in its
//! download: built for the browser (wasm32) a template's `text` is empty, and only the
//! native side (tests, the export check) reads the text from here.

/// The [`Template`] of the file `$file` in `python/`: its path beside the app, and its text on
/// native builds (nothing on wasm32, where the page fetches the file).
macro_rules! template {
    ($file:literal) => {
        Template {
            path: concat!("python/", $file),
            text: if cfg!(target_arch = "wasm32") {
                ""
            } else {
                include_str!(concat!("../../python/", $file))
            },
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
}

/// The FrozenLake lesson's random agent.
pub const FROZEN_LAKE: Template = template!("frozen_lake.py");

/// The Q-learning lesson's run.
pub const Q_LEARNING: Template = template!("q_learning.py");

/// The Q-learning lesson's comparison: several seeds, slippery and firm ice side by side.
pub const Q_LEARNING_COMPARE: Template = template!("q_learning_compare.py");

/// The CartPole lesson's random agent.
pub const CART_POLE: Template = template!("cart_pole.py");

/// The MDP lesson's random walk.
pub const MDP: Template = template!("mdp.py");

/// The DQN lesson's recipe, in PyTorch.
pub const DQN: Template = template!("dqn.py");

/// The Planning lesson's value iteration and policy iteration.
pub const PLANNING: Template = template!("planning.py");

/// The CliffWalking lesson's race: the three agents on the page's seeds.
pub const CLIFF_WALKING: Template = template!("cliff_walking.py");
