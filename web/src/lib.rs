//! icepole's browser app: the shell, the lessons' views and their widgets. The lessons'
//! models live in the `icepole-lessons` crate, tested natively; this crate draws them and
//! feeds them the learner's input.
//!
//! - [`app`]: the shell (settings in the URL, navigation, notices, Share) and the lesson
//!   switch;
//! - [`lessons`]: one folder of views per lesson;
//! - [`widgets`]: the controls and canvases lessons share;
//! - [`draw`]: canvas renderers and charts;
//! - [`platform`]: the browser, once (frame loop, canvas, storage, files, URL, clock);
//! - [`bundle`]: the second bundle's app, for the lessons loaded on demand.

pub mod app;
pub mod bundle;
pub mod draw;
pub mod lessons;
pub mod platform;
pub mod widgets;

pub use app::App;
