//! The lesson shell: reads the settings from the URL (drawing a seed when there is none),
//! keeps the URL and `localStorage` in step with every change, and lays out the title, the
//! lesson navigation, notices, the current lesson and the Share panel. With `embed=1` only
//! the lesson's widgets remain.

pub mod crash;
pub mod focus_keeper;
pub mod lesson_bundle;
pub mod lesson_switch;
pub mod shortcuts;

use icepole_lessons::files::saved_run;
use icepole_lessons::settings::Settings;
use icepole_lessons::settings::query::{self, Notice};
use lesson_bundle::SETTINGS_EVENT;
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use yew::prelude::*;

use crate::platform::{random, storage, url};
use crate::widgets::lesson_text::LessonText;
use crate::widgets::{nav::LessonNav, notices::Notices, settings_bar::SettingsBar, share::Share};
use lesson_switch::LessonSwitch;
use shortcuts::{ShortcutsHelp, use_shortcuts};
use storage::{KEEP_KEY, keeping};

/// Where the last settings are kept when the learner asked to keep them.
const SETTINGS_KEY: &str = "icepole.settings";

/// The page's state: the settings, the notices, and whether the learner keeps their settings
/// in this browser.
#[derive(Clone, PartialEq)]
struct PageState {
    settings: Settings,
    notices: Vec<Notice>,
    keep: bool,
}

/// Reads the URL (or, for a bare URL and kept settings, the stored ones) and draws a seed if
/// none is named. Returns whether the stored settings had values that could not be used.
fn initial_state() -> (PageState, bool) {
    let keep = keeping();
    let mut pairs = url::read_query();
    let mut from_storage = false;
    if pairs.is_empty()
        && keep
        && let Some(stored) = storage::load(SETTINGS_KEY)
    {
        pairs = url::decode_query(&stored);
        from_storage = true;
    }
    let parsed = query::parse(&pairs);
    let mut settings = parsed.settings;
    if !parsed.has_seed {
        settings.seed = random::fresh_seed();
    }
    let damaged = from_storage && !parsed.notices.is_empty();
    let state = PageState {
        settings,
        notices: parsed.notices,
        keep,
    };
    (state, damaged)
}

/// Puts `settings` in the address bar and, if the learner keeps them, in storage.
fn remember(settings: &Settings, keep: bool) {
    url::write_query(settings);
    if keep {
        // Never remember the layout: a course page's iframe must not change the full app's.
        let stored = Settings {
            embed: false,
            widget: None,
            present: false,
            ..settings.clone()
        };
        storage::save(SETTINGS_KEY, &url::encode_query(&stored));
    }
}

/// The whole page.
#[function_component(App)]
pub fn app() -> Html {
    let start = use_memo((), |_| initial_state());
    let state = use_state(|| start.0.clone());
    let PageState {
        settings,
        notices,
        keep,
    } = (*state).clone();

    // Write the seed just drawn (and any defaults) into the URL once, on mount; damaged
    // stored settings stay as they are until the learner changes something.
    {
        let (settings, damaged) = (settings.clone(), start.1);
        use_effect_with((), move |_| remember(&settings, keep && !damaged));
    }

    // The second bundle's lessons change the address bar themselves and say so.
    {
        let state = state.clone();
        use_effect_with((), move |_| {
            let on_settings = Closure::<dyn Fn()>::new(move || {
                let settings = query::parse(&url::read_query()).settings;
                remember(&settings, keeping());
                state.set(PageState {
                    settings,
                    ..(*state).clone()
                });
            });
            let window = web_sys::window();
            if let Some(w) = &window {
                let _ = w.add_event_listener_with_callback(
                    SETTINGS_EVENT,
                    on_settings.as_ref().unchecked_ref(),
                );
            }
            move || {
                if let Some(w) = window {
                    let _ = w.remove_event_listener_with_callback(
                        SETTINGS_EVENT,
                        on_settings.as_ref().unchecked_ref(),
                    );
                }
            }
        });
    }

    let on_change = {
        let state = state.clone();
        Callback::from(move |next: Settings| {
            remember(&next, state.keep);
            state.set(PageState {
                settings: next,
                ..(*state).clone()
            });
        })
    };
    let on_dismiss = {
        let state = state.clone();
        Callback::from(move |index: usize| {
            let mut next = (*state).clone();
            if index < next.notices.len() {
                next.notices.remove(index);
            }
            state.set(next);
        })
    };
    let on_notice = {
        let state = state.clone();
        Callback::from(move |notice: Notice| {
            let mut next = (*state).clone();
            if !next.notices.contains(&notice) {
                next.notices.push(notice);
            }
            state.set(next);
        })
    };
    let on_keep = {
        let state = state.clone();
        Callback::from(move |keep: bool| {
            if keep {
                storage::save(KEEP_KEY, "1");
                remember(&state.settings, true);
            } else {
                storage::forget(KEEP_KEY);
                storage::forget(SETTINGS_KEY);
                storage::forget(saved_run::KEY);
            }
            state.set(PageState {
                keep,
                ..(*state).clone()
            });
        })
    };
    let help = use_state(|| false);
    let on_help = {
        let help = help.clone();
        Callback::from(move |()| help.set(!*help))
    };
    use_shortcuts(on_help.clone());
    let on_present = {
        let (on_change, s) = (on_change.clone(), settings.clone());
        Callback::from(move |present: bool| {
            on_change.emit(Settings {
                present,
                ..s.clone()
            })
        })
    };
    let on_defaults = {
        let on_change = on_change.clone();
        let s = settings.clone();
        Callback::from(move |()| on_change.emit(s.lesson_defaults()))
    };

    let lesson = html! {
        <LessonSwitch settings={settings.clone()} on_change={on_change.clone()}
            on_notice={on_notice.clone()} />
    };
    let present = settings.present.then_some("present");
    if settings.is_embedded() {
        return html! {
            <div class={classes!("app", "embed", present)} data-app-ready="true">
                <Notices notices={notices} on_dismiss={on_dismiss} />
                <main id="lesson" class="lesson">{ lesson }</main>
            </div>
        };
    }
    html! {
        <div class={classes!("app", present)} data-app-ready="true">
            <a class="skip-link" href="#lesson">{ "Skip to the lesson" }</a>
            <header class="masthead">
                <h1>{ "icepole" }</h1>
                <p class="tagline">{ "Reinforcement learning you can poke at, live in your browser." }</p>
            </header>
            <LessonNav settings={settings.clone()} on_change={on_change.clone()} />
            <SettingsBar {keep} {on_keep} {on_defaults} present={settings.present} {on_present}
                on_help={on_help.clone()} />
            if *help { <ShortcutsHelp on_close={on_help} /> }
            <Notices notices={notices} on_dismiss={on_dismiss} />
            <main id="lesson" class="lesson" tabindex="-1">{ lesson }</main>
            // Terms in the lessons' text link here; a link to a term opens the details.
            <details class="glossary" id="glossary">
                <summary>{ "Glossary and further reading" }</summary>
                <LessonText part="glossary" />
            </details>
            <Share settings={settings} />
        </div>
    }
}
