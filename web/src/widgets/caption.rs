//! A canvas with its caption: the canvas's accessible name printed under it, shown only in
//! presenter mode (and in print), where a room cannot hover or ask a screen reader. Hidden from
//! assistive technology, which already reads the same words as the canvas's name.

use yew::prelude::*;

/// `canvas` in a figure captioned with `label`.
pub fn captioned(canvas: Html, label: &str) -> Html {
    html! {
        <figure class="canvas-figure">
            { canvas }
            <figcaption class="canvas-caption" aria-hidden="true">{ label.to_string() }</figcaption>
        </figure>
    }
}
