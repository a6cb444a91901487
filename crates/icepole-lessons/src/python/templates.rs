//! The scripts' templates, `crates/icepole-lessons/python/*.py`: real Python files with
//! `{{KEY}}` placeholders and `# @tag` line markers ([`Script::fill`](super::Script::fill)).
//! The page fetches them from beside the app when a code panel opens, so they are not in its
//! download; the native side (tests, the export check) reads them from here.

/// A template: its path beside the app and its text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Template {
    /// Where the page fetches it (Trunk copies the folder to `dist/python/`).
    pub path: &'static str,
    /// The text, for native callers.
    pub text: &'static str,
}

/// The FrozenLake lesson's random agent.
pub const FROZEN_LAKE: Template = Template {
    path: "python/frozen_lake.py",
    text: include_str!("../../python/frozen_lake.py"),
};

/// The Q-learning lesson's run.
pub const Q_LEARNING: Template = Template {
    path: "python/q_learning.py",
    text: include_str!("../../python/q_learning.py"),
};

/// The CartPole lesson's random agent.
pub const CART_POLE: Template = Template {
    path: "python/cart_pole.py",
    text: include_str!("../../python/cart_pole.py"),
};

/// The MDP lesson's random walk.
pub const MDP: Template = Template {
    path: "python/mdp.py",
    text: include_str!("../../python/mdp.py"),
};

/// The DQN lesson's recipe, in PyTorch.
pub const DQN: Template = Template {
    path: "python/dqn.py",
    text: include_str!("../../python/dqn.py"),
};

/// The CliffWalking lesson's race: the three agents on the page's seeds.
pub const CLIFF_WALKING: Template = Template {
    path: "python/cliff_walking.py",
    text: include_str!("../../python/cliff_walking.py"),
};
