//! icepole's browser app: the lesson shell, its lessons and their widgets.
mod app;

pub use app::App;
