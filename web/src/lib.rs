//! icepole's browser app: the lesson shell, its lessons and their widgets.
//!
//! Pure logic lives in files without Yew (`url_state`, `qtable_file`, `stats`, the renderers'
//! geometry); `components` holds one Yew component per file; `browser` wraps the DOM services.
mod app;
pub mod browser;
pub mod canvas_ctx;
pub mod charts;
pub mod components;
pub mod frame_loop;
pub mod lake_play;
pub mod mdp_walk;
pub mod qtable_file;
pub mod render;
pub mod saved_run;
pub mod stats;
pub mod training;
pub mod url_state;

pub use app::App;
