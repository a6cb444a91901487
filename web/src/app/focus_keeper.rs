//! Keeps the keyboard's place when the focused control is disabled under it: Train that
//! disables itself while its seeds run, Compare while it compares, "Run to the end" once the
//! run is over. The browser then drops the focus to the page's body without an event, and a
//! screen reader's user is left at the top of the page; here focus moves instead to the
//! nearest control still enabled and visible, in the same row first (Pause, after Train), then
//! in the same section: the first after the lost one, else the last before it. Where none is
//! (Compare, whose field is disabled with it), the section itself holds the focus until the
//! control is enabled again, and then the control has it back. Only focus the page lost this
//! way is moved: once the learner has moved it, or clicked elsewhere, nothing happens.
//!
//! A few lines of JavaScript (`focus_keeper.js`): a mutation observer and two focus listeners
//! written with web-sys cost the first download some 1.5 KB gzipped of bindings and closures.

use wasm_bindgen::prelude::wasm_bindgen;

#[wasm_bindgen(module = "/src/app/focus_keeper.js")]
extern "C" {
    /// Starts watching the page, for as long as it is open.
    #[wasm_bindgen(js_name = keepFocus)]
    pub fn keep_focus();
}
