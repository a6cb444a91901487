//! The lesson navigation: a numbered list of links, each a full URL (so it opens in a new tab
//! too) that switches lessons in place and keeps the other settings (the learning ones too,
//! unless the lesson opens with its own: see `Settings::switched_to`).

use yew::prelude::*;

use icepole_lessons::settings::{Lesson, Settings};

use crate::platform::url;

/// Properties of [`LessonNav`].
#[derive(Properties, PartialEq)]
pub struct LessonNavProps {
    /// The settings in use; links keep all but the lesson.
    pub settings: Settings,
    /// Called with the settings of the lesson picked.
    pub on_change: Callback<Settings>,
}

/// The list of lessons.
#[function_component(LessonNav)]
pub fn lesson_nav(props: &LessonNavProps) -> Html {
    let items = Lesson::ALL.iter().map(|&lesson| {
        let target = props.settings.switched_to(lesson);
        let href = url::encode_query(&target);
        let current = props.settings.lesson == lesson;
        let onclick = {
            let on_change = props.on_change.clone();
            Callback::from(move |e: MouseEvent| {
                // Let modified clicks open a new tab as usual.
                if e.ctrl_key() || e.meta_key() || e.shift_key() || e.button() != 0 {
                    return;
                }
                e.prevent_default();
                on_change.emit(target.clone());
            })
        };
        html! {
            <li>
                <a {href} {onclick} aria-current={current.then_some("page")}>
                    { lesson.title() }
                </a>
            </li>
        }
    });
    html! {
        <nav class="lesson-nav" aria-label="Lessons">
            <ol>{ for items }</ol>
        </nav>
    }
}
