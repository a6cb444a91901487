//! The controls of a widget that trains many runs at once in the pool of workers (the DQN's
//! seeds, the Q-learning comparison): the count of seeds, with the message that says why a
//! count was refused, then Start, Pause or Resume, and Cancel, and the phase they leave the
//! runs in. A plain function, not a component: a component costs the page another copy of
//! Yew's lifecycle code.

use yew::prelude::*;

use super::draft::Draft;
use crate::platform::workers::pool::Pool;

/// Where a widget's runs are, as its `data-phase` attribute names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RunPhase {
    /// Nothing started yet.
    #[default]
    Idle,
    /// The runs are training.
    Running,
    /// Paused: the workers wait for Resume.
    Paused,
    /// Every run is over.
    Done,
    /// Cancelled: no run trains any more.
    Cancelled,
}

impl RunPhase {
    /// The phase's name in the `data-phase` attribute.
    pub fn id(self) -> &'static str {
        ["idle", "running", "paused", "done", "cancelled"][self as usize]
    }

    /// Whether runs are under way (training or paused): the count and Start wait.
    pub fn busy(self) -> bool {
        matches!(self, RunPhase::Running | RunPhase::Paused)
    }
}

/// Pause pressed in `phase`: a pool training is paused, a paused one resumed; returns the
/// phase that leaves. Anything else (idle, done, cancelled) stays as it is.
pub fn pause_or_resume(phase: RunPhase, pool: Option<&Pool>) -> RunPhase {
    match phase {
        RunPhase::Running => {
            pool.iter().for_each(|p| p.pause());
            RunPhase::Paused
        }
        RunPhase::Paused => {
            pool.iter().for_each(|p| p.resume());
            RunPhase::Running
        }
        other => other,
    }
}

/// What a press of one of the controls asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunAction {
    /// Start the runs.
    Start,
    /// Pause them, or resume them if paused.
    PauseOrResume,
    /// Stop them for good.
    Cancel,
}

/// The count of seeds the runs take.
pub struct CountField<'a> {
    /// The field's id; its message's is this with `-error` after it.
    pub id: &'a str,
    /// The field's label.
    pub label: &'a str,
    /// What was typed and not committed yet.
    pub typed: &'a Draft,
    /// The committed count.
    pub value: u64,
    /// The largest count allowed.
    pub max: u64,
    /// Why the count typed last was refused, if it was.
    pub error: Option<&'a str>,
    /// Commits the count.
    pub onchange: Callback<Event>,
}

/// The row of controls: the count's label and field, then Start (reading `start`), Pause or
/// Resume, and Cancel, each calling `act` with its action; below the row, the count's message
/// if it was refused. Start and Pause are P's (`data-shortcut="toggle"`) in a panel marked
/// `data-own-shortcuts`.
pub fn run_controls(
    count: CountField<'_>,
    start: String,
    phase: RunPhase,
    act: impl Fn(RunAction) -> Callback<MouseEvent>,
) -> Html {
    let busy = phase.busy();
    let error_id = format!("{}-error", count.id);
    html! {
        <>
            <div class="copy-row">
                <label for={count.id.to_string()}>{ count.label }</label>
                <input id={count.id.to_string()} type="number" min="1" max={count.max.to_string()}
                    value={count.typed.shown(count.value)} oninput={count.typed.oninput()}
                    onchange={count.onchange} disabled={busy}
                    aria-invalid={count.error.is_some().then_some("true")}
                    aria-describedby={count.error.is_some().then(|| error_id.clone())} />
                <button type="button" onclick={act(RunAction::Start)} disabled={busy}
                    data-shortcut="toggle" aria-keyshortcuts="p">{ start }</button>
                <button type="button" onclick={act(RunAction::PauseOrResume)} disabled={!busy}
                    data-shortcut="toggle" aria-keyshortcuts="p">
                    { if phase == RunPhase::Paused { "Resume" } else { "Pause" } }</button>
                <button type="button" onclick={act(RunAction::Cancel)} disabled={!busy}>
                    { "Cancel" }</button>
            </div>
            if let Some(message) = count.error {
                <p class="error" id={error_id} role="alert">{ message }</p>
            }
        </>
    }
}
