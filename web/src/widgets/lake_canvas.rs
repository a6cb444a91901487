//! A canvas showing the FrozenLake grid (see [`crate::draw::grid`]); repainted on every
//! render from the picture it is given, at its displayed size. Focusable, so arrow keys can
//! drive the agent.

use icepole_lessons::grid_picture::GridPicture;
use yew::prelude::*;

use super::caption::captioned;

use crate::draw::{chart_style, grid};
use crate::platform::resize::use_window_size;
use crate::platform::{canvas, media};

/// Properties of [`LakeCanvas`].
#[derive(Properties, PartialEq)]
pub struct LakeCanvasProps {
    /// What to draw.
    pub picture: GridPicture,
    /// The accessible name of the canvas (what it shows and how to use it).
    pub label: AttrValue,
    /// Called on a key press while the canvas has focus.
    #[prop_or_default]
    pub onkeydown: Option<Callback<KeyboardEvent>>,
    /// The square's side at the page's base font size, in CSS pixels; it grows with the
    /// page's font (a projector) and shrinks to its column (a phone).
    #[prop_or(480)]
    pub size: u32,
    /// A stable id, so tests and the PNG export can find the canvas.
    #[prop_or_default]
    pub id: Option<AttrValue>,
}

/// The grid canvas.
#[function_component(LakeCanvas)]
pub fn lake_canvas(props: &LakeCanvasProps) -> Html {
    let node = use_node_ref();
    // A resize re-renders, and every render repaints at the new size.
    let _window = use_window_size();
    {
        let node = node.clone();
        let picture = props.picture.clone();
        use_effect(move || {
            if let Some((canvas, ctx)) = canvas::context_2d(&node) {
                // Painted in CSS pixels, so text sizes are what a reader sees.
                let surface = chart_style::fit(&canvas);
                let s = surface.scale;
                let _ = ctx.set_transform(s, 0.0, 0.0, s, 0.0, 0.0);
                let (w, h) = (surface.width / s, surface.height / s);
                grid::paint(&ctx, w, h, &picture, media::prefers_dark());
                let _ = ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0);
            }
        });
    }
    let focusable = props.onkeydown.is_some();
    let canvas = html! {
        <canvas ref={node} class="lake-canvas" id={props.id.clone()}
            width={props.size.to_string()} height={props.size.to_string()}
            style={format!("width: {}rem; aspect-ratio: 1 / 1", f64::from(props.size) / 16.0)}
            role="img" aria-label={props.label.clone()}
            tabindex={focusable.then_some("0")}
            onkeydown={props.onkeydown.clone()} />
    };
    captioned(canvas, &props.label)
}
