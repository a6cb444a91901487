//! Keyboard shortcuts for the lesson on screen: P plays or pauses, S steps, R resets, ? lists
//! them. They press the lesson's own buttons (marked `data-shortcut`: the play controls, and
//! the Train and Pause of a panel that trains on its own, pressed from inside it), so
//! they work in every lesson, the second bundle's too, and do nothing a button would not do.
//! A key typed into a field, or pressed with Ctrl, Alt or Meta, is left alone, so text entry
//! and screen readers' own keys keep working; the overlay can turn the single keys off for the
//! tab (WCAG 2.1.4: speech input and some screen readers type letters that must not press
//! buttons), and while it is open only `?` and Escape act.

use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use web_sys::{HtmlElement, KeyboardEvent};
use yew::prelude::*;

use crate::platform::storage;

/// The shortcuts, as the overlay lists them: key, what it does, the button it presses.
pub const SHORTCUTS: [(&str, &str, &str); 3] = [
    (
        "P",
        "Play or pause: Train or Pause in the training lessons (a panel's own, while the focus is in it)",
        "toggle",
    ),
    ("S", "One step", "step"),
    ("R", "Reset the run to its seed", "reset"),
];

/// Set in the tab's `sessionStorage` while the single-key shortcuts are off.
const OFF_KEY: &str = "icepole.shortcuts-off";

/// Whether the learner turned the single-key shortcuts off in this tab.
fn turned_off() -> bool {
    storage::session_flag(OFF_KEY)
}

/// Whether the overlay is open: then it holds the keyboard.
fn overlay_open() -> bool {
    web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.query_selector(".shortcuts").ok().flatten())
        .is_some()
}

/// Whether a key press belongs to a text field (or is a chord for the browser or a screen
/// reader) rather than to the page.
fn belongs_elsewhere(event: &KeyboardEvent) -> bool {
    if event.ctrl_key() || event.alt_key() || event.meta_key() {
        return true;
    }
    let Some(target) = event
        .target()
        .and_then(|t| t.dyn_into::<HtmlElement>().ok())
    else {
        return false;
    };
    matches!(target.tag_name().as_str(), "INPUT" | "TEXTAREA" | "SELECT")
        || target.is_content_editable()
}

/// Presses the first enabled button marked `data-shortcut="{which}"`. A panel marked
/// `data-own-shortcuts` (the DQN seeds' and the Q-learning comparison's, each with its own
/// start and Pause) has its buttons pressed only while the focus is inside it, and then only
/// those of the kinds it has; every other key (S, R there) and every key elsewhere presses the
/// lesson's own.
fn press(which: &str) -> bool {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return false;
    };
    let marked = format!("[data-shortcut=\"{which}\"]");
    let panel = document
        .active_element()
        .and_then(|a| a.closest("#lesson [data-own-shortcuts]").ok().flatten())
        .filter(|panel| panel.query_selector(&marked).ok().flatten().is_some());
    let enabled = format!("{marked}:not([disabled])");
    let button = match panel {
        Some(panel) => panel.query_selector(&enabled),
        None => document.query_selector(&format!("#lesson {enabled}:not([data-own-shortcuts] *)")),
    };
    match button.ok().flatten() {
        Some(button) => button.dyn_into::<HtmlElement>().map(|b| b.click()).is_ok(),
        None => false,
    }
}

/// Listens for the shortcuts while the page is up; `on_help` toggles the overlay.
#[hook]
pub fn use_shortcuts(on_help: Callback<()>) {
    use_effect_with((), move |_| {
        let listener = Closure::<dyn Fn(KeyboardEvent)>::new(move |event: KeyboardEvent| {
            if belongs_elsewhere(&event) || turned_off() {
                return;
            }
            let handled = match event.key().as_str() {
                "?" => {
                    on_help.emit(());
                    true
                }
                _ if overlay_open() => false,
                "p" | "P" => press("toggle"),
                "s" | "S" => press("step"),
                "r" | "R" => press("reset"),
                _ => false,
            };
            if handled {
                event.prevent_default();
            }
        });
        let document = web_sys::window().and_then(|w| w.document());
        if let Some(d) = &document {
            let _ =
                d.add_event_listener_with_callback("keydown", listener.as_ref().unchecked_ref());
        }
        move || {
            if let Some(d) = document {
                let _ = d.remove_event_listener_with_callback(
                    "keydown",
                    listener.as_ref().unchecked_ref(),
                );
            }
        }
    });
}

/// Properties of [`ShortcutsHelp`].
#[derive(Properties, PartialEq)]
pub struct ShortcutsHelpProps {
    /// Closes the overlay.
    pub on_close: Callback<()>,
}

/// The overlay that lists the shortcuts; Escape or the button closes it.
#[function_component(ShortcutsHelp)]
pub fn shortcuts_help(props: &ShortcutsHelpProps) -> Html {
    let close = props.on_close.reform(|_: MouseEvent| ());
    let onkeydown = {
        let on_close = props.on_close.clone();
        Callback::from(move |e: KeyboardEvent| {
            if e.key() == "Escape" {
                on_close.emit(());
            }
        })
    };
    let node = use_node_ref();
    {
        // Focus moves into the overlay, so Escape and Tab work at once.
        let node = node.clone();
        use_effect_with((), move |_| {
            if let Some(button) = node.cast::<HtmlElement>() {
                let _ = button.focus();
            }
        });
    }
    let on = use_state(|| !turned_off());
    let on_switch = {
        let on = on.clone();
        Callback::from(move |e: Event| {
            let checked = e
                .target_unchecked_into::<web_sys::HtmlInputElement>()
                .checked();
            storage::set_session_flag(OFF_KEY, !checked);
            on.set(checked);
        })
    };
    let rows = SHORTCUTS.iter().map(|(key, what, _)| {
        html! { <div><dt><kbd>{ *key }</kbd></dt><dd>{ *what }</dd></div> }
    });
    html! {
        <div class="shortcuts" role="dialog" aria-modal="true" aria-labelledby="shortcuts-title" {onkeydown}>
            <h2 id="shortcuts-title">{ "Keyboard shortcuts" }</h2>
            <dl>
                { for rows }
                <div><dt><kbd>{ "?" }</kbd></dt><dd>{ "Show or hide this list" }</dd></div>
            </dl>
            <p class="note">{ "They do nothing while you type in a field." }</p>
            <p class="shortcuts-switch">
                <input id="shortcuts-on" type="checkbox" checked={*on} onchange={on_switch} />
                <label for="shortcuts-on">{ "Single-key shortcuts on. Off, only the buttons act until \
                    this tab closes; the Keyboard shortcuts button brings this list back." }</label>
            </p>
            <button type="button" ref={node} onclick={close}>{ "Close" }</button>
        </div>
    }
}
