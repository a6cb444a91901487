//! The lesson shell: title, lesson navigation, and the current lesson.
use yew::prelude::*;

/// The lessons, in teaching order.
pub const LESSONS: [(&str, &str); 5] = [
    ("mdp", "Agent and environment: the MDP"),
    ("frozenlake", "FrozenLake"),
    ("qlearning", "Q-learning"),
    ("cartpole", "CartPole"),
    ("dqn", "Deep Q-network (DQN)"),
];

/// The whole page.
#[function_component(App)]
pub fn app() -> Html {
    html! {
        <main class="shell" data-app-ready="true">
            <header><h1>{ "icepole" }</h1><p>{ "Reinforcement learning, live in your browser." }</p></header>
            <nav aria-label="Lessons">
                <ol class="lesson-list">
                    { for LESSONS.iter().map(|(id, title)| html! {
                        <li><a href={format!("?lesson={id}")}>{ *title }</a></li>
                    }) }
                </ol>
            </nav>
        </main>
    }
}
