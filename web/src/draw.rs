//! Pictures: the canvas renderers (the lake, the cart and pole, the network) and the charts,
//! all in one style: [`chart_style`] for colours, fonts and fitting a canvas to its displayed
//! size, [`plot`] for the frame every chart draws in (laid out by [`plot_layout`]), [`axis`]
//! for its ranges and ticks. Charts draw through plotters (plotters-canvas's `CanvasBackend`);
//! the other renderers paint through a `CanvasRenderingContext2d`. Each keeps its geometry
//! pure, so tests can compute where to read a pixel.

pub mod axis;
pub mod cart_pole;
pub mod chart_style;
pub mod charts;
pub mod cliff_grid;
pub mod grid;
pub mod network;
pub mod plot;
pub mod plot_layout;
pub mod value_grid;
