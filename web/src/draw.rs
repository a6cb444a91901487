//! Pictures: the canvas renderers (the lake, the cart and pole, the network) and the charts,
//! all in one chart style. Each renderer keeps its geometry pure, so tests can compute where
//! to read a pixel, and paints through a `CanvasRenderingContext2d`.

pub mod cart_pole;
pub mod chart_style;
pub mod charts;
pub mod cliff_grid;
pub mod grid;
pub mod network;
pub mod value_grid;
