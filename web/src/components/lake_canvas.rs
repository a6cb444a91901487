//! A canvas showing the FrozenLake grid (see [`crate::render::grid`]); repainted on every
//! render from the view it is given. Focusable, so arrow keys can drive the agent.

use yew::prelude::*;

use crate::render::grid::{self, GridView};

/// Owned copy of a [`GridView`], so it can be a component property.
#[derive(Debug, Clone, PartialEq)]
pub struct GridPicture {
    /// Map letters, row-major (`S`, `F`, `H`, `G`).
    pub tiles: Vec<icepole::env::frozen_lake::Tile>,
    /// Columns of the map.
    pub cols: usize,
    /// The agent's cell.
    pub agent: Option<usize>,
    /// The move asked for.
    pub intended: Option<icepole::env::frozen_lake::Direction>,
    /// The move made.
    pub executed: Option<icepole::env::frozen_lake::Direction>,
    /// Q-values to overlay, four per state.
    pub q: Option<Vec<f64>>,
    /// The `(state, action)` last updated.
    pub updated: Option<(usize, usize)>,
}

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
    /// Canvas size in pixels (square).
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
    {
        let node = node.clone();
        let picture = props.picture.clone();
        let size = f64::from(props.size);
        use_effect(move || {
            if let Some(ctx) = crate::canvas_ctx::context_2d(&node) {
                let view = GridView {
                    tiles: &picture.tiles,
                    cols: picture.cols,
                    agent: picture.agent,
                    intended: picture.intended,
                    executed: picture.executed,
                    q: picture.q.as_deref(),
                    updated: picture.updated,
                    dark: crate::browser::prefers_dark(),
                };
                grid::paint(&ctx, size, size, &view);
            }
        });
    }
    let focusable = props.onkeydown.is_some();
    html! {
        <canvas ref={node} class="lake-canvas" id={props.id.clone()}
            width={props.size.to_string()} height={props.size.to_string()}
            role="img" aria-label={props.label.clone()}
            tabindex={focusable.then_some("0")}
            onkeydown={props.onkeydown.clone()} />
    }
}
