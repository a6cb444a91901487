//! The frame every chart draws in, through plotters on the canvas (plotters-canvas's
//! `CanvasBackend`): a caption, a legend row under it, the axes with ticks, tick labels and
//! descriptions, and the plot area, a plotters `Cartesian2d` drawing area where the marks go
//! in data coordinates. The margins are measured from the text itself ([`super::plot_layout`]),
//! so no label is clipped or overlaps another, and the tick count follows the room there is.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::{Circle, PathElement, Polygon, Rectangle, Text};
use plotters::prelude::{Cartesian2d, DrawingArea, IntoDrawingArea};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontTransform, RGBAColor, ShapeStyle};
use plotters_canvas::CanvasBackend;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::axis::Axis;
use super::chart_style::{ChartResult, ChartStyle, Rgb};
pub use super::plot_layout::{Frame, Linear, Mark, Scale};
use super::plot_layout::{Header, legend_rows, wrap, x_axis};

/// The attribute an empty chart's canvas carries its message in (the tests read it; the
/// message itself is drawn on the canvas).
pub const EMPTY_ATTRIBUTE: &str = "data-empty";

/// The opacity of a [`Plot::band`].
const BAND_ALPHA: f64 = 0.22;

/// The whole canvas, in canvas pixels.
type Root = DrawingArea<CanvasBackend, Shift>;
/// The plot area, in data coordinates.
type Data = DrawingArea<CanvasBackend, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A plotters error as the `JsValue` the chart functions report.
fn failed(e: impl core::fmt::Display) -> JsValue {
    JsValue::from_str(&e.to_string())
}

/// The canvas as a plotters drawing area filled with the background, and its 2D context for
/// measuring text in the font plotters will draw it in.
fn surface(
    canvas: &HtmlCanvasElement,
    st: &ChartStyle,
) -> Result<(Root, CanvasRenderingContext2d), JsValue> {
    let ctx = canvas
        .get_context("2d")?
        .ok_or("the canvas has no 2d context")?
        .dyn_into::<CanvasRenderingContext2d>()
        .map_err(|_| "not a 2d context")?;
    // plotters' backend sets colours, widths and fonts but not joins: round ones keep a
    // jagged return curve from sprouting spikes.
    ctx.set_line_join("round");
    let root = CanvasBackend::with_canvas_object(canvas.clone())
        .ok_or("the canvas has no 2d context")?
        .into_drawing_area();
    root.fill(&st.paper()).map_err(failed)?;
    Ok((root, ctx))
}

/// The plot area `area` (left, top, right, bottom, in canvas pixels) as a plotters area in
/// the data coordinates of the axes `x` and `y`, values growing upwards.
fn in_data(root: &Root, x: &Axis, y: &Axis, (l, t, r, b): (f64, f64, f64, f64)) -> Data {
    let upwards = core::ops::Range {
        start: b as i32,
        end: t as i32,
    };
    root.apply_coord_spec(Cartesian2d::<RangedCoordf64, RangedCoordf64>::new(
        x.min..x.max,
        y.min..y.max,
        (l as i32..r as i32, upwards),
    ))
}

/// A canvas pixel position as plotters' integer backend coordinate.
fn at(x: f64, y: f64) -> (i32, i32) {
    (x.round() as i32, y.round() as i32)
}

/// A drawn frame, ready for marks in data coordinates.
pub struct Plot {
    root: Root,
    data: Data,
    ctx: CanvasRenderingContext2d,
    st: ChartStyle,
    /// The x axis as drawn.
    pub x: Axis,
    /// The y axis as drawn.
    pub y: Axis,
    /// The plot area in canvas pixels: left, top, right, bottom.
    pub area: (f64, f64, f64, f64),
}

impl Plot {
    /// Clears the canvas to the background and draws the frame.
    pub fn draw(
        canvas: &HtmlCanvasElement,
        st: &ChartStyle,
        frame: Frame<'_>,
    ) -> Result<Plot, JsValue> {
        let (root, ctx) = surface(canvas, st)?;
        canvas.remove_attribute(EMPTY_ATTRIBUTE)?;
        let (w, h) = (st.surface.width, st.surface.height);
        let f = st.label_px();
        let pad = (0.6 * f).round();
        let tick = (0.35 * f).round();
        let measure = |text: &str| text_width(&ctx, text);
        ctx.set_font(&st.css_font_at(st.caption_px(), true));
        let caption = wrap(&measure, frame.caption, w - 2.0 * pad);
        let caption_height = caption.len() as f64 * st.caption_px() * 1.25;
        ctx.set_font(&st.css_font_at(f, false));
        let header = legend_rows(&measure, &frame.legend, w - 2.0 * pad, f);
        // Half a label of room under the legend: the top tick's label is centred on the top.
        let top = pad + caption_height + 0.3 * pad + header.height + 0.5 * f;
        let desc = |d: &str| if d.is_empty() { 0.0 } else { 1.3 * f };
        let bottom = h - (tick + 0.3 * f + 1.2 * f + desc(frame.x_desc) + 0.5 * pad);
        let y_ticks = ((bottom - top) / (2.4 * f)).floor() as usize + 1;
        let mut y = Axis::fit(frame.y.lo, frame.y.hi, y_ticks.clamp(3, 11), frame.y.whole);
        if frame.y.log10 {
            // Decades past the data's would be empty: a log axis ends where its data does,
            // between ticks if need be (1e-16 with ticks every five decades).
            (y.min, y.max) = (y.min.max(frame.y.lo), y.max.min(frame.y.hi));
        }
        let y_labels: Vec<(f64, String)> = y
            .ticks()
            .into_iter()
            .map(|v| (v, frame.y.label(&y, v)))
            .collect();
        let widest_y = y_labels
            .iter()
            .map(|(_, t)| text_width(&ctx, t))
            .fold(0.0, f64::max);
        let left = (0.5 * pad + desc(frame.y_desc) + widest_y + 0.3 * f + tick).round();
        let (x, x_labels, right) = x_axis(&measure, &frame.x, left, w, pad, f);
        let area = (left, top.round(), right, bottom.round());
        let data = in_data(&root, &x, &y, area);
        let plot = Plot {
            root,
            data,
            ctx,
            st: st.clone(),
            x,
            y,
            area,
        };
        plot.caption(&caption, pad)?;
        plot.legend(&header, pad + caption_height + 0.3 * pad, f)?;
        plot.axes(&y_labels, &x_labels, tick, f)?;
        plot.descriptions(frame.x_desc, frame.y_desc, pad)?;
        Ok(plot)
    }

    /// A chart with nothing to show yet: the caption, an empty frame and `message` in it, no
    /// ticks (ticks on an axis without data would only repeat one number).
    pub fn empty(
        canvas: &HtmlCanvasElement,
        st: &ChartStyle,
        caption: &str,
        message: &str,
    ) -> ChartResult {
        let (root, ctx) = surface(canvas, st)?;
        canvas.set_attribute(EMPTY_ATTRIBUTE, message)?;
        let (w, h) = (st.surface.width, st.surface.height);
        let f = st.label_px();
        let pad = (0.6 * f).round();
        ctx.set_font(&st.css_font_at(st.caption_px(), true));
        let lines = wrap(&|text: &str| text_width(&ctx, text), caption, w - 2.0 * pad);
        let top = pad + lines.len() as f64 * st.caption_px() * 1.25 + pad;
        let area = (2.0 * f, top, w - pad, h - 2.0 * f);
        let (x, y) = (Axis::categories(1), Axis::categories(1));
        let plot = Plot {
            data: in_data(&root, &x, &y, area),
            root,
            ctx,
            st: st.clone(),
            x,
            y,
            area,
        };
        plot.caption(&lines, pad)?;
        let (l, t, r, b) = area;
        let frame = vec![at(l, t), at(l, b), at(r, b)];
        plot.stroke(frame, st.pen(0.5), 1.0)?;
        let muted = st.pen(0.75);
        plot.text(
            message,
            ((l + r) / 2.0, (t + b) / 2.0),
            r - l - 2.0 * f,
            muted,
        )
        .centred()
        .draw(&plot)
    }

    /// The canvas x of the data value `v`.
    pub fn px_x(&self, v: f64) -> f64 {
        let (l, _, r, _) = self.area;
        l + self.x.fraction(v) * (r - l)
    }

    /// The canvas y of the data value `v`.
    pub fn px_y(&self, v: f64) -> f64 {
        let (_, t, _, b) = self.area;
        b - self.y.fraction(v) * (b - t)
    }

    /// `(x, y)` moved onto the plot area's edge if it lies beyond it: plotters does not clip,
    /// and a mark past the axes would be drawn over the labels.
    fn inside(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (
            x.clamp(self.x.min, self.x.max),
            y.clamp(self.y.min, self.y.max),
        )
    }

    /// A line `width` CSS pixels wide and `colour`, as plotters draws it.
    fn style(&self, colour: impl Color, width: f64) -> ShapeStyle {
        colour.stroke_width(self.st.px(width).round().max(1.0) as u32)
    }

    /// A polyline in canvas pixels.
    fn stroke(&self, points: Vec<(i32, i32)>, colour: RGBAColor, width: f64) -> ChartResult {
        let style = self.style(colour, width);
        self.root
            .draw(&PathElement::new(points, style))
            .map_err(failed)
    }

    /// A line through `points` (data coordinates), `width` CSS pixels wide.
    pub fn line(&self, points: &[(f64, f64)], rgb: Rgb, width: f64) -> ChartResult {
        let points: Vec<(f64, f64)> = points.iter().map(|&p| self.inside(p)).collect();
        let style = self.style(self.st.series(rgb), width);
        self.data
            .draw(&PathElement::new(points, style))
            .map_err(failed)
    }

    /// A horizontal line across the plot at `y`.
    pub fn hline(&self, y: f64, rgb: Rgb, width: f64) -> ChartResult {
        self.line(&[(self.x.min, y), (self.x.max, y)], rgb, width)
    }

    /// A dot of `radius` CSS pixels at every point.
    pub fn dots(
        &self,
        points: impl Iterator<Item = (f64, f64)>,
        rgb: Rgb,
        radius: f64,
    ) -> ChartResult {
        let style = self.st.series(rgb).filled();
        let r = self.st.px(radius).round().max(1.0) as i32;
        for p in points {
            self.data
                .draw(&Circle::new(self.inside(p), r, style))
                .map_err(failed)?;
        }
        Ok(())
    }

    /// Bars from zero to each value, centred on their x and `width` data units wide (and at
    /// least a pixel, so a thousand episodes still show).
    pub fn bars(&self, bars: impl Iterator<Item = (f64, f64, Rgb)>, width: f64) -> ChartResult {
        let (l, _, r, _) = self.area;
        let pixel = (self.x.max - self.x.min) / (r - l).max(1.0);
        let half = width.max(pixel) / 2.0;
        for (x, v, rgb) in bars {
            let corners = [self.inside((x - half, 0.0)), self.inside((x + half, v))];
            self.data
                .draw(&Rectangle::new(corners, self.st.series(rgb).filled()))
                .map_err(failed)?;
        }
        Ok(())
    }

    /// The area between `upper` and `lower` (same x values), filled faintly.
    pub fn band(&self, upper: &[(f64, f64)], lower: &[(f64, f64)], rgb: Rgb) -> ChartResult {
        if upper.len() < 2 {
            return Ok(());
        }
        let outline: Vec<(f64, f64)> = upper
            .iter()
            .chain(lower.iter().rev())
            .map(|&p| self.inside(p))
            .collect();
        let fill = self.st.series(rgb).mix(BAND_ALPHA).filled();
        self.data.draw(&Polygon::new(outline, fill)).map_err(failed)
    }

    /// Text in the label font at `pos` (canvas pixels), shrunk to `max` pixels if it is
    /// wider (a long axis description on a phone).
    fn text<'a>(
        &'a self,
        text: &'a str,
        pos: (f64, f64),
        max: f64,
        colour: RGBAColor,
    ) -> Label<'a> {
        Label {
            text,
            pos,
            max,
            colour,
            px: self.st.label_px(),
            bold: false,
            anchor: Pos::new(HPos::Center, VPos::Top),
            rotated: false,
        }
    }

    fn caption(&self, lines: &[String], pad: f64) -> ChartResult {
        let w = self.st.surface.width;
        for (i, line) in lines.iter().enumerate() {
            let y = pad + i as f64 * self.st.caption_px() * 1.25;
            let mut label = self.text(line, (w / 2.0, y), w - 2.0 * pad, self.st.pen(1.0));
            label.px = self.st.caption_px();
            label.bold = true;
            label.draw(self)?;
        }
        Ok(())
    }

    fn legend(&self, header: &Header, top: f64, f: f64) -> ChartResult {
        for (row, entries) in header.rows.iter().enumerate() {
            let y = top + (row as f64 + 0.5) * 1.5 * f;
            let width: f64 = entries.iter().map(|e| e.3).sum::<f64>() - f;
            let mut x = (self.st.surface.width - width) / 2.0;
            for (label, rgb, mark, entry_width) in entries {
                let colour = self.st.series(*rgb);
                let square = |side: f64| {
                    [
                        at(x + 0.65 * f - side, y - side),
                        at(x + 0.65 * f + side, y + side),
                    ]
                };
                let drawn = match mark {
                    Mark::Line => {
                        let style = self.style(colour, 2.0);
                        self.root
                            .draw(&PathElement::new([at(x, y), at(x + 1.4 * f, y)], style))
                    }
                    Mark::Dot => self.root.draw(&Circle::new(
                        at(x + 0.65 * f, y),
                        (0.2 * f).round() as i32,
                        colour.filled(),
                    )),
                    Mark::Bar => self
                        .root
                        .draw(&Rectangle::new(square(0.4 * f), colour.filled())),
                    Mark::Area => self.root.draw(&Rectangle::new(
                        square(0.4 * f),
                        colour.mix(BAND_ALPHA).filled(),
                    )),
                };
                drawn.map_err(failed)?;
                let mut text = self.text(label, (x + 1.8 * f, y), f64::INFINITY, self.st.pen(1.0));
                text.anchor = Pos::new(HPos::Left, VPos::Center);
                text.draw(self)?;
                x += entry_width;
            }
        }
        Ok(())
    }

    fn axes(
        &self,
        y_labels: &[(f64, String)],
        x_labels: &[(f64, String)],
        tick: f64,
        f: f64,
    ) -> ChartResult {
        let st = &self.st;
        let (l, t, r, b) = self.area;
        // Grid lines first, faint, then the axes and ticks on top.
        let grid = st.pen(if st.dark { 0.16 } else { 0.1 });
        for (v, _) in y_labels {
            let y = self.px_y(*v);
            self.stroke(vec![at(l, y), at(r, y)], grid, 1.0)?;
        }
        let axis = st.pen(0.6);
        self.stroke(vec![at(l, t), at(l, b), at(r, b)], axis, 1.0)?;
        for (v, _) in y_labels {
            let y = self.px_y(*v);
            self.stroke(vec![at(l - tick, y), at(l, y)], axis, 1.0)?;
        }
        for (v, _) in x_labels {
            let x = self.px_x(*v);
            self.stroke(vec![at(x, b), at(x, b + tick)], axis, 1.0)?;
        }
        for (v, text) in y_labels {
            let mut label = self.text(
                text,
                (l - tick - 0.3 * f, self.px_y(*v)),
                f64::INFINITY,
                st.pen(1.0),
            );
            label.anchor = Pos::new(HPos::Right, VPos::Center);
            label.draw(self)?;
        }
        for (v, text) in x_labels {
            self.text(
                text,
                (self.px_x(*v), b + tick + 0.3 * f),
                f64::INFINITY,
                st.pen(1.0),
            )
            .draw(self)?;
        }
        Ok(())
    }

    fn descriptions(&self, x_desc: &str, y_desc: &str, pad: f64) -> ChartResult {
        let st = &self.st;
        let (l, t, r, b) = self.area;
        let muted = st.pen(0.8);
        let mut x = self.text(
            x_desc,
            ((l + r) / 2.0, st.surface.height - 0.5 * pad),
            r - l,
            muted,
        );
        x.anchor = Pos::new(HPos::Center, VPos::Bottom);
        x.draw(self)?;
        if !y_desc.is_empty() {
            let mut y = self.text(y_desc, (0.5 * pad, (t + b) / 2.0), b - t, muted);
            y.rotated = true;
            y.draw(self)?;
        }
        Ok(())
    }
}

/// One piece of text to draw: where, how large, and how it is anchored.
struct Label<'a> {
    text: &'a str,
    pos: (f64, f64),
    max: f64,
    colour: RGBAColor,
    px: f64,
    bold: bool,
    anchor: Pos,
    rotated: bool,
}

impl Label<'_> {
    /// Centred on its position, both ways.
    fn centred(mut self) -> Self {
        self.anchor = Pos::new(HPos::Center, VPos::Center);
        self
    }

    /// Draws it through plotters, read upwards when rotated (a y-axis description).
    fn draw(&self, plot: &Plot) -> ChartResult {
        if self.text.is_empty() {
            return Ok(());
        }
        let st = &plot.st;
        plot.ctx.set_font(&st.css_font_at(self.px, self.bold));
        let width = text_width(&plot.ctx, self.text);
        let px = if width > self.max && self.max > 0.0 {
            (self.px * self.max / width).floor()
        } else {
            self.px
        };
        let mut style = st
            .font_at(px, self.bold)
            .color(&self.colour)
            .pos(self.anchor);
        if self.rotated {
            style = style.transform(FontTransform::Rotate270);
        }
        let (x, y) = at(self.pos.0, self.pos.1);
        plot.root
            .draw(&Text::new(self.text, (x, y), style))
            .map_err(failed)
    }
}

/// The width of `text` in the context's current font.
fn text_width(ctx: &CanvasRenderingContext2d, text: &str) -> f64 {
    ctx.measure_text(text).map_or(0.0, |m| m.width())
}
