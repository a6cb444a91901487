//! The row of buttons every lesson drives its run with: Play (or Train) and Pause in one
//! toggle, Step, whatever the lesson adds (Fast, Run 100 episodes, ...), and Reset.

use yew::prelude::*;

/// Properties of [`PlayControls`].
#[derive(Properties, PartialEq)]
pub struct PlayControlsProps {
    /// The group's accessible name ("Random agent", "Training").
    pub label: AttrValue,
    /// Whether the run is playing (the toggle then reads as its pause label).
    pub playing: bool,
    /// The toggle's text while stopped.
    #[prop_or(AttrValue::Static("Play"))]
    pub play_label: AttrValue,
    /// The toggle's text while playing.
    #[prop_or(AttrValue::Static("Pause"))]
    pub pause_label: AttrValue,
    /// Starts or pauses the run.
    pub on_toggle: Callback<MouseEvent>,
    /// Whether the toggle is disabled (a finished run, say).
    #[prop_or_default]
    pub toggle_disabled: bool,
    /// One step, if the lesson has steps.
    #[prop_or_default]
    pub on_step: Option<Callback<MouseEvent>>,
    /// Whether Step is disabled.
    #[prop_or_default]
    pub step_disabled: bool,
    /// Back to the start of the seed.
    pub on_reset: Callback<MouseEvent>,
    /// The lesson's own buttons, placed before Reset.
    #[prop_or_default]
    pub children: Html,
}

/// The controls.
#[function_component(PlayControls)]
pub fn play_controls(props: &PlayControlsProps) -> Html {
    let text = if props.playing {
        props.pause_label.clone()
    } else {
        props.play_label.clone()
    };
    html! {
        <div class="controls button-row" role="group" aria-label={props.label.clone()}>
            // data-shortcut: the page's keyboard shortcuts press these (app/shortcuts.rs).
            <button type="button" onclick={props.on_toggle.clone()} data-shortcut="toggle"
                aria-keyshortcuts="p" disabled={props.toggle_disabled}>{ text }</button>
            if let Some(on_step) = props.on_step.clone() {
                <button type="button" onclick={on_step} data-shortcut="step" aria-keyshortcuts="s"
                    disabled={props.step_disabled}>{ "Step" }</button>
            }
            { props.children.clone() }
            <button type="button" onclick={props.on_reset.clone()} data-shortcut="reset"
                aria-keyshortcuts="r">{ "Reset" }</button>
        </div>
    }
}
