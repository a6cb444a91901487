//! The switch that picks the component of the lesson in the settings: the one place that
//! lists every lesson (those of the second bundle through [`BundledLesson`]).

use icepole_lessons::settings::Lesson;
use yew::prelude::*;

use super::lesson_bundle::BundledLesson;
use crate::lessons::mdp::MdpLesson;
use crate::lessons::props::LessonProps;

/// The current lesson.
#[function_component(LessonSwitch)]
pub fn lesson_switch(props: &LessonProps) -> Html {
    match props.settings.lesson {
        Lesson::Mdp => html! { <MdpLesson ..props.clone() /> },
        // The second bundle's lessons: loaded when first opened.
        Lesson::FrozenLake
        | Lesson::QLearning
        | Lesson::Planning
        | Lesson::CliffWalking
        | Lesson::CartPole
        | Lesson::Dqn => {
            html! { <BundledLesson settings={props.settings.clone()} /> }
        }
    }
}
