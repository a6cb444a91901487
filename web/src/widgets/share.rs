//! The Share panel: the link that reproduces the run and a ready iframe snippet of the lesson's
//! widgets alone, each with a Copy button.

use yew::prelude::*;

use icepole_lessons::settings::Settings;

use crate::platform::url;

/// Properties of [`Share`].
#[derive(Properties, PartialEq)]
pub struct ShareProps {
    /// The settings to share.
    pub settings: Settings,
}

/// The iframe snippet that embeds `embed_link`'s lesson, with the few lines of script that
/// keep the iframe as tall as the lesson (the app posts its height to the course page), so
/// nothing scrolls inside it.
pub fn iframe_snippet(embed_link: &str, title: &str) -> String {
    format!(
        "<iframe src=\"{embed_link}\" title=\"icepole: {title}\" width=\"100%\" height=\"900\" \
         style=\"border:0;max-width:100%\" loading=\"lazy\"></iframe>\n\
         <script>addEventListener(\"message\", (e) => {{ if (e.data && e.data.type === \"icepole:height\") \
         for (const f of document.querySelectorAll(\"iframe\")) if (f.contentWindow === e.source) \
         f.style.height = e.data.height + \"px\"; }});</script>"
    )
}

fn copy(text: String) -> Callback<MouseEvent> {
    Callback::from(move |_| {
        if let Some(w) = web_sys::window() {
            // Fire and forget: if the clipboard is refused, the text is still selectable.
            let _ = w.navigator().clipboard().write_text(&text);
        }
    })
}

/// A disclosure that opens to show the link and the iframe snippet.
#[function_component(Share)]
pub fn share(props: &ShareProps) -> Html {
    let part = use_state(|| None::<&'static str>);
    let lesson = props.settings.lesson;
    let on_part = {
        let part = part.clone();
        Callback::from(move |e: Event| {
            let v = e
                .target_unchecked_into::<web_sys::HtmlSelectElement>()
                .value();
            part.set(lesson.widgets().iter().find(|w| **w == v).copied());
        })
    };
    let base = url::page_base();
    let link = format!("{base}{}", url::encode_query(&props.settings));
    let embed = Settings {
        embed: true,
        widget: *part,
        present: false,
        ..props.settings.clone()
    };
    let embed_link = format!("{base}{}", url::encode_query(&embed));
    let snippet = iframe_snippet(&embed_link, props.settings.lesson.title());
    html! {
        <details class="share">
            <summary>{ "Share this run" }</summary>
            <p>{ "The link carries the lesson, the seed and every setting: whoever opens it sees the same run." }</p>
            <label for="share-link">{ "Link" }</label>
            <div class="copy-row">
                <input id="share-link" type="text" readonly=true value={link.clone()} />
                <button type="button" onclick={copy(link)} aria-label="Copy the link">{ "Copy" }</button>
            </div>
            <div class="field">
                <label for="share-part">{ "Embed" }</label>
                <select id="share-part" onchange={on_part}>
                    <option value="" selected={part.is_none()}>{ "The whole lesson's widgets" }</option>
                    { for lesson.widgets().iter().map(|w| html! {
                        <option value={*w} selected={*part == Some(*w)}>{ format!("One widget: {w}") }</option>
                    }) }
                </select>
            </div>
            <label for="share-iframe">{ "Embed in a course page" }</label>
            <div class="copy-row">
                <textarea id="share-iframe" readonly=true rows="5" value={snippet.clone()} />
                <button type="button" onclick={copy(snippet)} aria-label="Copy the iframe snippet">{ "Copy" }</button>
            </div>
        </details>
    }
}
