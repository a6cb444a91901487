//! The scripts' templates, `crates/icepole-lessons/python/*.py`: real Python files with
//! `{{KEY}}` placeholders and `# @tag` line markers ([`Script::fill`](super::Script::fill)).
//! The page fetches them from beside the app when a code panel opens, so they are not in its
//! download: built for the browser (wasm32) a template's `text` is empty, and only the
//! native side (tests, the export check) reads the text from here.

/// A template's text on native builds; nothing on wasm32, where the page fetches the file.
macro_rules! native_text {
    ($file:literal) => {
        if cfg!(target_arch = "wasm32") {
            ""
        } else {
            include_str!($file)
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
pub const FROZEN_LAKE: Template = Template {
    path: "python/frozen_lake.py",
    text: native_text!("../../python/frozen_lake.py"),
};

/// The Q-learning lesson's run.
pub const Q_LEARNING: Template = Template {
    path: "python/q_learning.py",
    text: native_text!("../../python/q_learning.py"),
};

/// The CartPole lesson's random agent.
pub const CART_POLE: Template = Template {
    path: "python/cart_pole.py",
    text: native_text!("../../python/cart_pole.py"),
};

/// The MDP lesson's random walk.
pub const MDP: Template = Template {
    path: "python/mdp.py",
    text: native_text!("../../python/mdp.py"),
};

/// The DQN lesson's recipe, in PyTorch.
pub const DQN: Template = Template {
    path: "python/dqn.py",
    text: native_text!("../../python/dqn.py"),
};

/// The Planning lesson's value iteration and policy iteration.
pub const PLANNING: Template = Template {
    path: "python/planning.py",
    text: native_text!("../../python/planning.py"),
};

/// The CliffWalking lesson's race: the three agents on the page's seeds.
pub const CLIFF_WALKING: Template = Template {
    path: "python/cliff_walking.py",
    text: native_text!("../../python/cliff_walking.py"),
};
