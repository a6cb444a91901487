//! A canvas a chart function draws on, redrawn when its `version` changes (drawing every
//! frame would cost the animation its frame rate) and when the window is resized (the chart
//! is drawn at its displayed size, see [`chart_style::fit`]).
//!
//! [`chart_style::fit`]: crate::draw::chart_style::fit

use std::rc::Rc;

use web_sys::HtmlCanvasElement;
use yew::prelude::*;

use super::caption::captioned;

use crate::draw::chart_style::ChartResult;
use crate::platform::canvas;
use crate::platform::resize::use_window_size;

/// A chart function: paints the whole chart on the canvas.
pub type DrawChart = Rc<dyn Fn(&HtmlCanvasElement) -> ChartResult>;

/// Properties of [`ChartCanvas`]. Equal when id and version are, whatever the closure.
#[derive(Properties, Clone)]
pub struct ChartCanvasProps {
    /// The canvas id (the PNG export and the tests find it by id).
    pub id: AttrValue,
    /// The accessible name: what the chart shows, in words.
    pub label: AttrValue,
    /// Bumped whenever the data changed.
    pub version: u64,
    /// Draws the chart.
    pub draw: DrawChart,
    /// The chart's shape: its width to its [`height`](Self::height). The chart fills its
    /// column's width; the canvas gets as many pixels as it covers on screen.
    #[prop_or(640)]
    pub width: u32,
    /// The chart's shape: its height to its [`width`](Self::width).
    #[prop_or(400)]
    pub height: u32,
}

impl PartialEq for ChartCanvasProps {
    fn eq(&self, other: &Self) -> bool {
        self.id == other.id
            && self.version == other.version
            && self.label == other.label
            && (self.width, self.height) == (other.width, other.height)
    }
}

/// The chart's canvas.
#[function_component(ChartCanvas)]
pub fn chart_canvas(props: &ChartCanvasProps) -> Html {
    let node = use_node_ref();
    let window = use_window_size();
    {
        let (node, draw) = (node.clone(), props.draw.clone());
        use_effect_with(
            (props.version, props.width, props.height, window),
            move |_| {
                if let Some(canvas) = canvas::canvas(&node) {
                    // A failed draw leaves the canvas as it was; the numbers are in the text too.
                    let _ = draw(&canvas);
                }
            },
        );
    }
    let canvas = html! {
        <canvas ref={node} id={props.id.clone()} class="chart" role="img"
            aria-label={props.label.clone()}
            style={format!("aspect-ratio: {} / {}", props.width, props.height)}
            width={props.width.to_string()} height={props.height.to_string()} />
    };
    captioned(canvas, &props.label)
}
