//! Canvas renderers, one per picture. Each keeps its geometry pure (checked natively) and
//! paints through a `CanvasRenderingContext2d`.
pub mod cart_pole;
pub mod grid;
pub mod network;
