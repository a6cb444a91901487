//! Picks the component of the lesson in the settings.

use yew::prelude::*;

use crate::components::cart_pole::CartPoleLesson;
use crate::components::dqn::DqnLesson;
use crate::components::frozen_lake::FrozenLakeLesson;
use crate::components::mdp::MdpLesson;
use crate::components::q_learning::QLearningLesson;
use crate::url_state::{Lesson, Notice, Settings};

/// Properties every lesson component takes.
#[derive(Properties, PartialEq, Clone)]
pub struct LessonProps {
    /// The settings in use (the URL's).
    pub settings: Settings,
    /// Called when a control changes a setting.
    pub on_change: Callback<Settings>,
    /// Called to show a notice (for example a typed map the core rejected).
    pub on_notice: Callback<Notice>,
}

/// The current lesson.
#[function_component(LessonView)]
pub fn lesson_view(props: &LessonProps) -> Html {
    match props.settings.lesson {
        Lesson::FrozenLake => html! { <FrozenLakeLesson ..props.clone() /> },
        Lesson::QLearning => html! { <QLearningLesson ..props.clone() /> },
        Lesson::Mdp => html! { <MdpLesson ..props.clone() /> },
        Lesson::CartPole => html! { <CartPoleLesson ..props.clone() /> },
        Lesson::Dqn => html! { <DqnLesson ..props.clone() /> },
    }
}
