//! The placeholder for the lessons the next part of the app brings (CartPole and the DQN).

use yew::prelude::*;

use crate::url_state::Lesson;

/// Properties of [`ComingNext`].
#[derive(Properties, PartialEq)]
pub struct ComingNextProps {
    /// The lesson to come.
    pub lesson: Lesson,
}

/// Says what the lesson will hold and that it is on its way.
#[function_component(ComingNext)]
pub fn coming_next(props: &ComingNextProps) -> Html {
    let what = match props.lesson {
        Lesson::CartPole => {
            "A cart on a track with a pole hinged on top. You will push it left and right with \
             the arrow keys, and watch a random agent let the pole fall within a few dozen steps."
        }
        _ => {
            "A small neural network replaces the Q-table and learns to balance the pole, trained \
             here in your browser while you watch its survival time climb towards 200 steps."
        }
    };
    html! {
        <article class="lesson-body">
            <h2>{ props.lesson.title() }</h2>
            <p class="soon-banner"><strong>{ "Coming next. " }</strong>{ what }</p>
            <p>{ "Until then, the Q-learning lesson shows the same idea on a table small enough to read." }</p>
        </article>
    }
}
