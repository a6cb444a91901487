//! The Python beside a widget: the script that does what the widget does, on today's
//! Gymnasium API, with the line the widget has just run lit and the values it touched written
//! out, and a button that downloads the script for the settings on screen. The script's
//! template is fetched from beside the app the first time the panel is opened, so a learner
//! who never opens it never downloads it; so is the part it takes in, if it has one.

use icepole_lessons::python::templates::{Template, take_in};
use icepole_lessons::python::{Script, Tag};
use yew::html::IntoPropValue;
use yew::prelude::*;

use crate::platform::{fetch, files};

/// Where the panel fetches its template: a [`Template`]'s path alone, and its part's key and
/// path. A `template={...}` prop takes a [`Template`] and keeps only these, so that no
/// template's text is linked into the page's bundle (holding the whole `Template` in the props
/// kept its text in the wasm).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TemplatePath(pub &'static str, pub Option<(&'static str, &'static str)>);

impl IntoPropValue<TemplatePath> for Template {
    fn into_prop_value(self) -> TemplatePath {
        TemplatePath(self.path, self.part.map(|(key, part)| (key, part.path)))
    }
}

impl From<Template> for TemplatePath {
    fn from(template: Template) -> Self {
        template.into_prop_value()
    }
}

/// The template's whole text if it and its part have been fetched already.
fn cached(template: TemplatePath) -> Option<String> {
    let text = fetch::cached(template.0)?;
    match template.1 {
        Some((key, path)) => Some(take_in(&text, key, &fetch::cached(path)?)),
        None => Some(text),
    }
}

/// Fetches the template, then its part, and hands `done` the whole text or why it could not.
fn fetch_whole(template: TemplatePath, done: impl FnOnce(Result<String, String>) + 'static) {
    fetch::text(template.0, move |text| match (text, template.1) {
        (Ok(text), Some((key, path))) => {
            fetch::text(path, move |part| {
                done(part.map(|part| take_in(&text, key, &part)))
            });
        }
        (text, _) => done(text),
    });
}

/// Properties of [`CodePanel`].
#[derive(Properties, PartialEq)]
pub struct CodePanelProps {
    /// The script's template, fetched by its path.
    pub template: TemplatePath,
    /// The template's values for the settings on screen.
    pub values: Vec<(&'static str, String)>,
    /// What the widget did last, to light its line.
    #[prop_or_default]
    pub active: Option<Tag>,
    /// The values that line touched, as `(name, value)`.
    #[prop_or_default]
    pub live: Vec<(String, String)>,
    /// What the status line says while no line is lit; by default it asks for a press.
    #[prop_or_default]
    pub idle: Option<AttrValue>,
    /// The download's file name.
    pub file_name: AttrValue,
    /// A stable id (tests find the panel by it).
    pub id: AttrValue,
}

/// A widget's panel. Every widget's goes through this one function, so each costs the bundle a
/// call rather than another copy of the component's props builder.
#[inline(never)]
pub fn code_panel(props: CodePanelProps) -> Html {
    html! { <CodePanel ..props /> }
}

/// The panel, folded until the learner opens it.
#[function_component(CodePanel)]
pub fn code_panel(props: &CodePanelProps) -> Html {
    let template = use_state(|| cached(props.template).map(Ok));
    let on_open = {
        let (template, path) = (template.clone(), props.template);
        Callback::from(move |_: MouseEvent| {
            if template.is_none() {
                let template = template.clone();
                fetch_whole(path, move |text| template.set(Some(text)));
            }
        })
    };
    let script = match &*template {
        Some(Ok(text)) => Some(Script::fill(text, &props.values)),
        Some(Err(why)) => Some(Err(format!("the script could not be loaded ({why})"))),
        None => None,
    };
    let body = match script {
        None => html! { <p class="code-values">{ "Loading the script..." }</p> },
        Some(Err(why)) => html! { <p class="error">{ format!("No code to show: {why}.") }</p> },
        Some(Ok(script)) => code(&script, props),
    };
    html! {
        <details class="code-panel" id={props.id.clone()}>
            <summary onclick={on_open}>{ "Python: the same in Gymnasium" }</summary>
            { body }
        </details>
    }
}

/// The script with its active line lit, the values, and the download button.
fn code(script: &Script, props: &CodePanelProps) -> Html {
    let active = props.active.and_then(|tag| script.line_of(tag));
    let text = script.text();
    let on_download = {
        let name = props.file_name.clone();
        Callback::from(move |_: MouseEvent| {
            let _ = files::download_text(&name, "text/x-python", &text);
        })
    };
    let lines = script.lines.iter().enumerate().map(|(i, line)| {
        let lit = Some(i) == active;
        html! {
            <span class={classes!("code-line", lit.then_some("active"))}
                aria-current={lit.then_some("step")}>{ format!("{}\n", line.text) }</span>
        }
    });
    let live = props
        .live
        .iter()
        .map(|(name, value)| format!("{name} = {value}"))
        .collect::<Vec<_>>()
        .join(", ");
    let status = match active {
        Some(line) if !live.is_empty() => format!("Line {}: {live}", line + 1),
        Some(line) => format!("Line {} just ran.", line + 1),
        None => props.idle.as_ref().map_or_else(
            || "Press a button above to see which line it runs.".to_string(),
            ToString::to_string,
        ),
    };
    html! {
        <>
            <p class="code-values" role="status" aria-live="polite">{ status }</p>
            <pre class="code" tabindex="0" aria-label="The Python script"><code>{ for lines }</code></pre>
            <button type="button" onclick={on_download}>{ "Download as Python" }</button>
        </>
    }
}
