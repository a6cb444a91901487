//! The lessons of the page, in teaching order, and their names in the URL.

/// One lesson of the page, in teaching order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Lesson {
    /// Agent and environment: the three-state MDP.
    Mdp,
    /// FrozenLake, played by hand or by a random agent.
    FrozenLake,
    /// Planning with a known model: value and policy iteration, one sweep at a time.
    Planning,
    /// Tabular Q-learning on FrozenLake.
    QLearning,
    /// Q-learning, SARSA and Expected SARSA side by side on CliffWalking.
    CliffWalking,
    /// CartPole, pushed by hand or by a random agent.
    CartPole,
    /// A deep Q-network on CartPole.
    Dqn,
}

impl Lesson {
    /// Every lesson, in teaching order.
    pub const ALL: [Lesson; 7] = [
        Lesson::Mdp,
        Lesson::FrozenLake,
        Lesson::Planning,
        Lesson::QLearning,
        Lesson::CliffWalking,
        Lesson::CartPole,
        Lesson::Dqn,
    ];

    /// The value of `lesson=` in the URL.
    pub fn id(self) -> &'static str {
        match self {
            Lesson::Mdp => "mdp",
            Lesson::FrozenLake => "frozenlake",
            Lesson::Planning => "planning",
            Lesson::QLearning => "qlearning",
            Lesson::CliffWalking => "cliffwalking",
            Lesson::CartPole => "cartpole",
            Lesson::Dqn => "dqn",
        }
    }

    /// The lesson's title in the navigation.
    pub fn title(self) -> &'static str {
        match self {
            Lesson::Mdp => "Agent and environment: an MDP",
            Lesson::FrozenLake => "FrozenLake",
            Lesson::Planning => "Planning with a model",
            Lesson::QLearning => "Q-learning",
            Lesson::CliffWalking => "CliffWalking: on- and off-policy",
            Lesson::CartPole => "CartPole",
            Lesson::Dqn => "Deep Q-network (DQN)",
        }
    }

    /// The widgets of the lesson that `widget=` can embed alone, by name.
    pub fn widgets(self) -> &'static [&'static str] {
        match self {
            Lesson::Mdp => &["diagram", "return"],
            Lesson::FrozenLake => &["lake"],
            Lesson::Planning => &["planner"],
            Lesson::QLearning => &["training", "compare"],
            Lesson::CliffWalking => &["race"],
            Lesson::CartPole => &["cart"],
            Lesson::Dqn => &["training"],
        }
    }

    /// Whether the lesson's code comes in the second bundle, loaded when the lesson is first
    /// opened: the first lesson's download holds only the lesson that opens the course.
    pub fn loads_on_demand(self) -> bool {
        self != Lesson::Mdp
    }

    /// The lesson named by `id`, if any.
    pub fn from_id(id: &str) -> Option<Lesson> {
        Lesson::ALL.into_iter().find(|l| l.id() == id)
    }
}
