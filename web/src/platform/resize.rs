//! The window's size, as a Yew hook: components whose canvases are drawn at their displayed
//! size redraw when it changes (a rotated phone, a resized window, a zoom).

use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use yew::prelude::*;

fn inner_size() -> (u32, u32) {
    let read =
        |v: Result<wasm_bindgen::JsValue, _>| v.ok().and_then(|v| v.as_f64()).unwrap_or(0.0) as u32;
    web_sys::window().map_or((0, 0), |w| (read(w.inner_width()), read(w.inner_height())))
}

/// The window's inner size in CSS pixels and its device pixel ratio (in hundredths), updated
/// on every `resize` event; use it as an effect dependency to redraw on a resize.
#[hook]
pub fn use_window_size() -> (u32, u32, u32) {
    let read = || {
        let (w, h) = inner_size();
        let dpr = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio());
        (w, h, (dpr * 100.0).round() as u32)
    };
    let size = use_state(read);
    {
        let size = size.clone();
        use_effect_with((), move |_| {
            let listener = Closure::<dyn Fn()>::new(move || size.set(read()));
            let window = web_sys::window();
            if let Some(w) = &window {
                let _ =
                    w.add_event_listener_with_callback("resize", listener.as_ref().unchecked_ref());
            }
            move || {
                if let Some(w) = &window {
                    let _ = w.remove_event_listener_with_callback(
                        "resize",
                        listener.as_ref().unchecked_ref(),
                    );
                }
            }
        });
    }
    *size
}
