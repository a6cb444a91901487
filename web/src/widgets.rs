//! Controls and canvases every lesson shares: the play controls, the speed slider, the
//! many-seed runs' controls, the learning and lake fields, notices, navigation, the Share panel, and the chart and lake
//! canvases. A widget knows nothing of any one lesson.

pub mod caption;
pub mod chart_canvas;
pub mod code_panel;
pub mod draft;
pub mod hyper_fields;
pub mod lake_canvas;
pub mod lake_fields;
pub mod lesson_text;
pub mod nav;
pub mod notices;
pub mod play_controls;
pub mod prediction;
pub mod run_controls;
pub mod settings_bar;
pub mod share;
pub mod speed_field;
