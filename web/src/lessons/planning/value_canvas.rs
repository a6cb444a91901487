//! The value grid (see [`crate::draw::value_grid`]) on a canvas the learner can point at: a
//! click picks the cell whose backup is worked out, and so do the arrow keys while the canvas
//! has focus.

use std::rc::Rc;

use icepole_lessons::planning::picture::ValuePicture;
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

use crate::draw::value_grid;
use crate::platform::{canvas, media};
use crate::widgets::chart_canvas::{ChartCanvas, DrawChart};

/// The canvas size for a map: 420 or 560 pixels wide, as tall as the map's shape asks.
fn size(rows: usize, cols: usize) -> (u32, u32) {
    let width: u32 = if cols > 4 { 560 } else { 420 };
    let height = (f64::from(width) * rows as f64 / cols.max(1) as f64).clamp(120.0, 640.0);
    (width, height as u32)
}

/// The grid of `picture`, redrawn when `version` changes, named `label`; `on_pick` gets the
/// state picked. A plain function, not a component: it keeps no state.
pub fn value_canvas(
    picture: &ValuePicture,
    version: u64,
    label: &str,
    on_pick: &Callback<usize>,
) -> Html {
    let p = picture;
    let (rows, cols) = (p.rows(), p.cols.max(1));
    let (width, height) = size(rows, cols);
    let onclick = {
        let on_pick = on_pick.clone();
        Callback::from(move |e: MouseEvent| {
            let canvas: HtmlCanvasElement = e.target_unchecked_into();
            let rect = canvas.get_bounding_client_rect();
            let scale = f64::from(canvas.width()) / rect.width().max(1.0);
            let (x, y) = (
                f64::from(e.offset_x()) * scale,
                f64::from(e.offset_y()) * scale,
            );
            let (w, h) = (f64::from(canvas.width()), f64::from(canvas.height()));
            if let Some(state) = value_grid::state_at(w, h, rows, cols, x, y) {
                on_pick.emit(state);
            }
        })
    };
    let onkeydown = {
        let (on_pick, selected, n) = (on_pick.clone(), p.selected.unwrap_or(0), p.tiles.len());
        Callback::from(move |e: KeyboardEvent| {
            let next = match e.key().as_str() {
                "ArrowLeft" if selected % cols > 0 => selected - 1,
                "ArrowRight" if selected % cols + 1 < cols => selected + 1,
                "ArrowUp" if selected >= cols => selected - cols,
                "ArrowDown" if selected + cols < n => selected + cols,
                _ => return,
            };
            e.prevent_default();
            on_pick.emit(next);
        })
    };
    let draw: DrawChart = {
        let (picture, dark) = (p.clone(), media::prefers_dark());
        Rc::new(move |c: &HtmlCanvasElement| {
            if let Some(ctx) = canvas::context_of(c) {
                let (w, h) = (f64::from(c.width()), f64::from(c.height()));
                value_grid::paint(&ctx, w, h, &picture, dark);
            }
            Ok(())
        })
    };
    html! {
        <div class="value-canvas" tabindex="0" role="group" {onclick} {onkeydown}
            aria-label="Value grid: click a cell, or use the arrow keys, to see its backup">
            <ChartCanvas id="plan-grid" {version} {draw} label={label.to_string()} {width} {height} />
        </div>
    }
}
