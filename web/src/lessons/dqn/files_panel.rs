//! Saving and loading the trained network: a JSON download, a JSON file picked by the learner,
//! and a copy in this browser's `localStorage`. A file that is not a network of the right shape
//! gives a message and leaves the network as it was (the core checks the whole file before it
//! replaces anything).

use icepole_lessons::files::MAX_IMPORT_BYTES;
use web_sys::HtmlInputElement;
use yew::prelude::*;

use super::stage_handle::StageHandle;
use crate::platform::{files, storage};

/// Where the network is kept in `localStorage`.
pub const STORAGE_KEY: &str = "icepole.dqn.network";
/// The download's file name.
pub const FILE_NAME: &str = "icepole-dqn-network.json";

/// Properties of [`DqnFiles`].
#[derive(Properties, PartialEq)]
pub struct DqnFilesProps {
    /// The run whose network is saved or replaced.
    pub stage: StageHandle,
    /// Called after a network was loaded, so the drawings can be refreshed.
    pub on_loaded: Callback<()>,
}

/// Loads `text` into the run's network, and says what happened.
fn load_into(stage: &StageHandle, text: &str, from: &str) -> Result<String, String> {
    let outcome = {
        let mut guard = stage.stage.borrow_mut();
        let st = guard.as_mut().ok_or("there is no run to load it into")?;
        st.run
            .load_network_json(text)
            .map(|()| format!("Loaded the network from {from}."))
            .map_err(|e| format!("Could not load {from}: {e}. The network was not changed."))
    };
    if outcome.is_ok() {
        // The loaded network acts from now on: the run it replaced stops training.
        stage.stop();
        if let Some(st) = stage.stage.borrow_mut().as_mut() {
            st.training = false;
        }
    }
    outcome
}

/// The save and load controls with their message.
#[function_component(DqnFiles)]
pub fn dqn_files(props: &DqnFilesProps) -> Html {
    let message = use_state(|| None::<Result<String, String>>);
    let network_json = {
        let stage = props.stage.clone();
        move || {
            stage
                .stage
                .borrow()
                .as_ref()
                .map(|st| st.run.network_json())
        }
    };
    let on_download = {
        let (json, message) = (network_json.clone(), message.clone());
        Callback::from(move |_: MouseEvent| {
            let outcome = match json() {
                Some(text) => files::download_text(FILE_NAME, "application/json", &text)
                    .map(|()| format!("Saved the network as {FILE_NAME}."))
                    .map_err(|_| "The browser refused the download.".to_string()),
                None => Err("There is no network to save yet.".into()),
            };
            message.set(Some(outcome));
        })
    };
    let on_store = {
        let (json, message) = (network_json, message.clone());
        Callback::from(move |_: MouseEvent| {
            let outcome = match json() {
                Some(text) if storage::save(STORAGE_KEY, &text) => {
                    Ok("Saved the network in this browser.".into())
                }
                Some(_) => Err(
                    "This browser refused to store the network (private mode or full storage)."
                        .into(),
                ),
                None => Err("There is no network to save yet.".into()),
            };
            message.set(Some(outcome));
        })
    };
    let on_restore = {
        let (stage, message, on_loaded) = (
            props.stage.clone(),
            message.clone(),
            props.on_loaded.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            let outcome = match storage::load(STORAGE_KEY) {
                Some(text) => load_into(&stage, &text, "this browser's storage"),
                None => Err("No network is saved in this browser yet.".into()),
            };
            if outcome.is_ok() {
                on_loaded.emit(());
            }
            message.set(Some(outcome));
        })
    };
    let on_file = {
        let (stage, message, on_loaded) = (
            props.stage.clone(),
            message.clone(),
            props.on_loaded.clone(),
        );
        Callback::from(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let name = input
                .files()
                .and_then(|f| f.get(0))
                .map(|f| f.name())
                .unwrap_or_default();
            let (stage, message, on_loaded) = (stage.clone(), message.clone(), on_loaded.clone());
            files::read_file_text(&input, MAX_IMPORT_BYTES, move |text| {
                let outcome = match text {
                    Ok(text) => load_into(&stage, &text, &format!("{name:?}")),
                    Err(why) => Err(format!(
                        "Could not load {name:?}: {why}. The network was not changed."
                    )),
                };
                if outcome.is_ok() {
                    on_loaded.emit(());
                }
                message.set(Some(outcome));
            });
            input.set_value("");
        })
    };
    let (class, text) = match (*message).clone() {
        Some(Ok(m)) => ("file-message ok", m),
        Some(Err(m)) => ("file-message error", m),
        None => ("file-message", String::new()),
    };
    html! {
        <section class="dqn-files" aria-label="Save and load the network">
            <h3>{ "Save and load the network" }</h3>
            <div class="controls button-row">
                <button type="button" onclick={on_download}>{ "Download network (JSON)" }</button>
                <label class="file-button">{ "Load network from a file" }
                    <input type="file" accept=".json,application/json" onchange={on_file} />
                </label>
                <button type="button" onclick={on_store}>{ "Save in this browser" }</button>
                <button type="button" onclick={on_restore}>{ "Load from this browser" }</button>
            </div>
            <p {class} role="status">{ text }</p>
        </section>
    }
}
