//! The controls over the page itself: back to the lesson's defaults, presenter mode, the
//! keyboard shortcuts, and whether this browser keeps the learner's settings for their next
//! visit (off unless they ask, so a shared computer starts clean).

use yew::prelude::*;

/// Properties of [`SettingsBar`].
#[derive(Properties, PartialEq)]
pub struct SettingsBarProps {
    /// Whether the settings are kept in this browser.
    pub keep: bool,
    /// Called with the new choice.
    pub on_keep: Callback<bool>,
    /// Back to the lesson's defaults.
    pub on_defaults: Callback<()>,
    /// Whether presenter mode is on.
    pub present: bool,
    /// Called with presenter mode's new state.
    pub on_present: Callback<bool>,
    /// Shows the keyboard shortcuts.
    pub on_help: Callback<()>,
}

/// The bar.
#[function_component(SettingsBar)]
pub fn settings_bar(props: &SettingsBarProps) -> Html {
    let on_keep = props.on_keep.reform(|e: Event| {
        e.target_unchecked_into::<web_sys::HtmlInputElement>()
            .checked()
    });
    let on_defaults = props.on_defaults.reform(|_: MouseEvent| ());
    let present = props.present;
    let on_present = props.on_present.reform(move |_: MouseEvent| !present);
    let on_help = props.on_help.reform(|_: MouseEvent| ());
    html! {
        <div class="settings-bar">
            <button type="button" class="ghost" onclick={on_defaults}>{ "Restore lesson defaults" }</button>
            <button type="button" class="ghost" onclick={on_present} aria-pressed={present.to_string()}>
                { "Presenter mode" }</button>
            <button type="button" class="ghost" onclick={on_help} aria-keyshortcuts="?">
                { "Keyboard shortcuts (?)" }</button>
            <div class="field inline">
                <input id="keep-settings" type="checkbox" checked={props.keep} onchange={on_keep} />
                <label for="keep-settings">{ "Keep my settings in this browser" }</label>
            </div>
        </div>
    }
}
