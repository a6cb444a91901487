//! The second bundle's own small app (the binary `icepole-more`, loaded on demand by
//! [`crate::app::lesson_bundle`]): it shows the lessons that do not open the course, in the
//! element the shell gives it, with the settings the shell hands over as a query string.
//! When one of its controls changes a setting, it writes the address bar and tells the shell.

use icepole_lessons::settings::query::{self, Notice};
use icepole_lessons::settings::{Lesson, Settings};
use yew::prelude::*;

use crate::app::lesson_bundle::SETTINGS_EVENT;
use crate::lessons::cart_pole::CartPoleLesson;
use crate::lessons::cliff_walking::CliffWalkingLesson;
use crate::lessons::dqn::DqnLesson;
use crate::lessons::frozen_lake::FrozenLakeLesson;
use crate::lessons::planning::PlanningLesson;
use crate::lessons::props::LessonProps;
use crate::lessons::q_learning::QLearningLesson;
use crate::platform::url;
use crate::widgets::notices::Notices;

/// Properties of [`BundleApp`].
#[derive(Properties, PartialEq, Clone)]
pub struct BundleAppProps {
    /// The settings, as the shell's query string.
    pub query: AttrValue,
}

/// Reads a query string into settings.
pub fn settings_of(query: &str) -> Settings {
    query::parse(&url::decode_query(query)).settings
}

/// The lessons of the second bundle.
#[function_component(BundleApp)]
pub fn bundle_app(props: &BundleAppProps) -> Html {
    let settings = use_state(|| settings_of(&props.query));
    let notices = use_state(Vec::<Notice>::new);
    {
        // The shell changed the settings (Restore lesson defaults, the navigation).
        let settings = settings.clone();
        use_effect_with(props.query.clone(), move |query| {
            settings.set(settings_of(query));
        });
    }
    let on_change = {
        let settings = settings.clone();
        Callback::from(move |next: Settings| {
            url::write_query(&next);
            if let Some(w) = web_sys::window()
                && let Ok(event) = web_sys::Event::new(SETTINGS_EVENT)
            {
                let _ = w.dispatch_event(&event);
            }
            settings.set(next);
        })
    };
    let on_notice = {
        let notices = notices.clone();
        Callback::from(move |notice: Notice| {
            let mut next = (*notices).clone();
            if !next.contains(&notice) {
                next.push(notice);
            }
            notices.set(next);
        })
    };
    let on_dismiss = {
        let notices = notices.clone();
        Callback::from(move |index: usize| {
            let mut next = (*notices).clone();
            if index < next.len() {
                next.remove(index);
            }
            notices.set(next);
        })
    };
    let props = LessonProps {
        settings: (*settings).clone(),
        on_change,
        on_notice,
    };
    let lesson = match settings.lesson {
        Lesson::FrozenLake => html! { <FrozenLakeLesson ..props /> },
        Lesson::QLearning => html! { <QLearningLesson ..props /> },
        Lesson::Planning => html! { <PlanningLesson ..props /> },
        Lesson::CliffWalking => html! { <CliffWalkingLesson ..props /> },
        Lesson::CartPole => html! { <CartPoleLesson ..props /> },
        Lesson::Dqn => html! { <DqnLesson ..props /> },
        // The shell only mounts this app for its own lessons.
        _ => html! {},
    };
    html! {
        <>
            <Notices notices={(*notices).clone()} {on_dismiss} />
            { lesson }
        </>
    }
}
