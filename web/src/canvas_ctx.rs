//! Getting a 2D context from a canvas a component holds through a `NodeRef`.

use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};
use yew::NodeRef;

/// The canvas behind `node`, once it is mounted.
pub fn canvas(node: &NodeRef) -> Option<HtmlCanvasElement> {
    node.cast::<HtmlCanvasElement>()
}

/// The canvas's 2D context, once it is mounted.
pub fn context_2d(node: &NodeRef) -> Option<CanvasRenderingContext2d> {
    canvas(node)?.get_context("2d").ok()??.dyn_into().ok()
}
