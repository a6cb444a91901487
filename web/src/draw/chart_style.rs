//! The one chart style: the theme's background and text colours (the page's own, read from
//! its CSS custom properties), series colours that stay readable in the dark theme, and text
//! in the page's own font at the page's size. Charts draw with these through plotters
//! ([`super::plot`]); the other canvases take the same colours as CSS strings.
//!
//! Canvases are drawn at their displayed size: [`fit`] gives a canvas as many pixels as it
//! covers on screen (its CSS size times `devicePixelRatio`), so lines and text are sharp on a
//! phone and on a projector alike, and text sized in CSS pixels reads like the page's text.

use plotters::style::{FontDesc, FontFamily, FontStyle, RGBAColor, RGBColor};
use wasm_bindgen::JsValue;
use web_sys::HtmlCanvasElement;

/// What a chart function returns; a failed canvas call is passed up with `?`.
pub type ChartResult = Result<(), JsValue>;

/// A colour as red, green and blue.
pub type Rgb = (u8, u8, u8);

/// Tick labels, axis descriptions and legends, as a fraction of the page's font size.
const LABEL_EM: f64 = 0.8;
/// Captions, as a fraction of the page's font size.
const CAPTION_EM: f64 = 0.9;
/// The font size assumed when the page's cannot be read (a canvas outside the document).
const DEFAULT_FONT_CSS: f64 = 16.0;
/// The font stack assumed when the page's cannot be read.
const DEFAULT_FAMILY: &str = "system-ui, sans-serif";
/// The largest side a canvas is given, so a huge zoom cannot ask for a giant bitmap.
const MAX_SIDE: f64 = 4096.0;
/// The light theme's background and text, when the page's cannot be read.
const LIGHT: (Rgb, Rgb) = ((0xff, 0xff, 0xff), (0x1b, 0x27, 0x33));
/// The dark theme's background and text, when the page's cannot be read.
const DARK: (Rgb, Rgb) = ((0x16, 0x1b, 0x22), (0xe6, 0xed, 0xf3));
/// The page's custom properties a chart takes its background and text colours from.
const PANEL_PROPERTY: &str = "--panel";
/// See [`PANEL_PROPERTY`].
const TEXT_PROPERTY: &str = "--text";

/// A canvas fitted to its displayed size, and the page's font there.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// Width in canvas pixels.
    pub width: f64,
    /// Height in canvas pixels.
    pub height: f64,
    /// Canvas pixels per CSS pixel (the device pixel ratio once the canvas is fitted).
    pub scale: f64,
    /// The page's font size at the canvas, in CSS pixels.
    pub font_css: f64,
    /// The page's font family.
    pub family: String,
    /// The page's panel and text colours (`--panel`, `--text`), when it sets them.
    pub theme: Option<(Rgb, Rgb)>,
}

/// A CSS colour written `#rgb` or `#rrggbb` (as the stylesheet's custom properties are), as
/// red, green and blue; `None` for anything else.
pub fn parse_hex(css: &str) -> Option<Rgb> {
    let hex = css.trim().strip_prefix('#')?;
    let digit = |i: usize, n: usize| u8::from_str_radix(hex.get(i..i + n)?, 16).ok();
    match hex.len() {
        3 => Some((digit(0, 1)? * 17, digit(1, 1)? * 17, digit(2, 1)? * 17)),
        6 => Some((digit(0, 2)?, digit(2, 2)?, digit(4, 2)?)),
        _ => None,
    }
}

/// The canvas size in pixels for a canvas displayed `css` CSS pixels large on a screen with
/// `dpr` device pixels per CSS pixel; `None` when it is not displayed.
pub fn backing_size(css: (f64, f64), dpr: f64) -> Option<(u32, u32)> {
    let dpr = if dpr.is_finite() && dpr > 0.0 {
        dpr
    } else {
        1.0
    };
    let side = |v: f64| (v * dpr).round().clamp(1.0, MAX_SIDE) as u32;
    (css.0 >= 1.0 && css.1 >= 1.0).then(|| (side(css.0), side(css.1)))
}

/// Gives `canvas` as many pixels as it covers on screen and reads the page's font there. The
/// first call pins the canvas's shape to its `width` / `height` attributes in CSS
/// (`aspect-ratio`), so resizing the bitmap never changes the size it is shown at. A canvas
/// that is not displayed keeps its size and gets the default font.
pub fn fit(canvas: &HtmlCanvasElement) -> Surface {
    let window = web_sys::window();
    let style = canvas.style();
    if style
        .get_property_value("aspect-ratio")
        .is_ok_and(|v| v.is_empty())
    {
        let ratio = format!("{} / {}", canvas.width().max(1), canvas.height().max(1));
        let _ = style.set_property("aspect-ratio", &ratio);
    }
    // The content box (borders excluded), which is what the bitmap is stretched over.
    let css = (
        f64::from(canvas.client_width()),
        f64::from(canvas.client_height()),
    );
    let dpr = window
        .as_ref()
        .map_or(1.0, web_sys::Window::device_pixel_ratio);
    if let Some((w, h)) = backing_size(css, dpr) {
        if canvas.width() != w {
            canvas.set_width(w);
        }
        if canvas.height() != h {
            canvas.set_height(h);
        }
    }
    let (width, height) = (f64::from(canvas.width()), f64::from(canvas.height()));
    let scale = if css.0 >= 1.0 { width / css.0 } else { 1.0 };
    let computed = window.and_then(|w| w.get_computed_style(canvas).ok().flatten());
    let read = |name: &str| {
        computed
            .as_ref()
            .and_then(|c| c.get_property_value(name).ok())
    };
    let font_css = read("font-size")
        .and_then(|v| v.trim_end_matches("px").parse::<f64>().ok())
        .filter(|v| v.is_finite() && *v > 0.0)
        .unwrap_or(DEFAULT_FONT_CSS);
    let family = read("font-family")
        .filter(|v| !v.is_empty())
        .unwrap_or_else(|| DEFAULT_FAMILY.to_string());
    // The stylesheet's colours, so a chart sits on the page's panel in either theme.
    let colour = |name: &str| read(name).as_deref().and_then(parse_hex);
    let theme = colour(PANEL_PROPERTY).zip(colour(TEXT_PROPERTY));
    Surface {
        width,
        height,
        scale,
        font_css,
        family,
        theme,
    }
}

/// Whether `canvas` is displayed at a size its bitmap no longer matches (the window was
/// resized or zoomed since it was drawn): a canvas drawn only when its data changes checks
/// this once a frame and redraws.
pub fn needs_fit(canvas: &HtmlCanvasElement) -> bool {
    let css = (
        f64::from(canvas.client_width()),
        f64::from(canvas.client_height()),
    );
    let dpr = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio());
    backing_size(css, dpr).is_some_and(|size| size != (canvas.width(), canvas.height()))
}

/// A colour for the dark theme: a dark one (a series in a strong blue or purple) lifted
/// towards white so it stays visible on the dark background, a light one (the grey or pale
/// marks of single episodes, context behind a mean) dimmed, so what is emphasised on white
/// is still emphasised on black.
pub fn for_theme((r, g, b): Rgb, dark: bool) -> Rgb {
    if !dark {
        return (r, g, b);
    }
    let lightness = (f64::from(r.max(g).max(b)) + f64::from(r.min(g).min(b))) / 510.0;
    let shift = |c: u8| {
        let c = f64::from(c);
        let moved = if lightness < 0.5 {
            c + (255.0 - c) * 0.4
        } else {
            c * 0.7
        };
        moved.round() as u8
    };
    (shift(r), shift(g), shift(b))
}

/// A colour for plotters.
pub fn plotters_rgb((r, g, b): Rgb) -> RGBColor {
    RGBColor(r, g, b)
}

/// `rgba(...)` for a colour and an opacity.
pub fn rgba((r, g, b): Rgb, alpha: f64) -> String {
    format!("rgba({r},{g},{b},{alpha:.3})")
}

/// Colours and text sizes of one chart on one fitted canvas.
#[derive(Debug, Clone)]
pub struct ChartStyle {
    /// The background.
    pub bg: Rgb,
    /// Text, axes and grid lines.
    pub fg: Rgb,
    /// Whether the theme is dark.
    pub dark: bool,
    /// The canvas, fitted to its displayed size.
    pub surface: Surface,
}

impl ChartStyle {
    /// Fits `canvas` to its displayed size and takes the light or dark theme's colours.
    pub fn fit(canvas: &HtmlCanvasElement, dark: bool) -> ChartStyle {
        ChartStyle::on(fit(canvas), dark)
    }

    /// The style for an already fitted surface.
    pub fn on(surface: Surface, dark: bool) -> ChartStyle {
        let fallback = if dark { DARK } else { LIGHT };
        let (bg, fg) = surface.theme.unwrap_or(fallback);
        ChartStyle {
            bg,
            fg,
            dark,
            surface,
        }
    }

    /// `css` CSS pixels in canvas pixels.
    pub fn px(&self, css: f64) -> f64 {
        css * self.surface.scale
    }

    /// The size of tick labels, axis descriptions and legends, in canvas pixels.
    pub fn label_px(&self) -> f64 {
        self.px(LABEL_EM * self.surface.font_css).round()
    }

    /// The caption's size, in canvas pixels.
    pub fn caption_px(&self) -> f64 {
        self.px(CAPTION_EM * self.surface.font_css).round()
    }

    /// The label font.
    pub fn font(&self) -> String {
        format!("{}px {}", self.label_px(), self.surface.family)
    }

    /// The caption font: a little larger, semi-bold.
    pub fn caption_font(&self) -> String {
        format!("600 {}px {}", self.caption_px(), self.surface.family)
    }

    /// A series colour in this theme, as CSS.
    pub fn colour(&self, rgb: Rgb) -> String {
        rgba(for_theme(rgb, self.dark), 1.0)
    }

    /// The background, as CSS.
    pub fn background(&self) -> String {
        rgba(self.bg, 1.0)
    }

    /// The text colour at an opacity (grid lines, frames, muted text).
    pub fn ink(&self, alpha: f64) -> String {
        rgba(self.fg, alpha)
    }

    /// A series colour in this theme, for plotters.
    pub fn series(&self, rgb: Rgb) -> RGBColor {
        plotters_rgb(for_theme(rgb, self.dark))
    }

    /// The background, for plotters.
    pub fn paper(&self) -> RGBColor {
        plotters_rgb(self.bg)
    }

    /// The text colour at an opacity, for plotters.
    pub fn pen(&self, alpha: f64) -> RGBAColor {
        let (r, g, b) = self.fg;
        RGBAColor(r, g, b, alpha)
    }

    /// The page's font at `px` canvas pixels, bold or not, for plotters.
    pub fn font_at(&self, px: f64, bold: bool) -> FontDesc<'_> {
        let style = if bold {
            FontStyle::Bold
        } else {
            FontStyle::Normal
        };
        FontDesc::new(FontFamily::Name(&self.surface.family), px, style)
    }

    /// [`font_at`](Self::font_at) as CSS, exactly as plotters' canvas backend writes it, so
    /// text measured in it is as wide as the text drawn.
    pub fn css_font_at(&self, px: f64, bold: bool) -> String {
        let weight = if bold { "bold" } else { "normal" };
        format!("{weight} {px}px {}", self.surface.family)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bitmap_follows_the_displayed_size_times_the_pixel_ratio() {
        assert_eq!(backing_size((320.0, 150.0), 1.0), Some((320, 150)));
        assert_eq!(backing_size((320.0, 150.0), 3.0), Some((960, 450)));
        assert_eq!(backing_size((333.4, 150.2), 1.5), Some((500, 225)));
        assert_eq!(backing_size((0.0, 0.0), 2.0), None, "not displayed");
        assert_eq!(backing_size((100.0, 50.0), f64::NAN), Some((100, 50)));
        assert_eq!(backing_size((9000.0, 50.0), 2.0), Some((4096, 100)));
    }

    #[test]
    fn dark_colours_are_lifted_and_light_ones_kept() {
        assert_eq!(for_theme((33, 102, 172), false), (33, 102, 172));
        let lifted = for_theme((33, 102, 172), true);
        assert!(lifted.0 > 100 && lifted.2 > 200, "{lifted:?}");
        assert_eq!(rgba((1, 2, 3), 0.5), "rgba(1,2,3,0.500)");
        // Single episodes in light grey behind a blue mean: on black the grey is dimmed, so
        // the mean stays the brighter of the two.
        let grey = for_theme((150, 150, 150), true);
        assert_eq!(grey, (105, 105, 105));
        assert!(
            grey.2 < lifted.2 && grey.1 < lifted.1,
            "{grey:?} {lifted:?}"
        );
    }

    #[test]
    fn text_follows_the_page_font_and_the_pixel_ratio() {
        let surface = Surface {
            width: 960.0,
            height: 450.0,
            scale: 3.0,
            font_css: 16.0,
            family: "serif".into(),
            theme: None,
        };
        let st = ChartStyle::on(surface, false);
        assert_eq!(st.label_px(), 38.0);
        assert_eq!(st.font(), "38px serif");
        assert_eq!(st.css_font_at(38.0, true), "bold 38px serif");
        assert!(st.caption_px() > st.label_px());
    }

    #[test]
    fn the_page_colours_are_read_from_its_custom_properties() {
        assert_eq!(parse_hex(" #161b22"), Some((0x16, 0x1b, 0x22)));
        assert_eq!(parse_hex("#fff"), Some((255, 255, 255)));
        assert_eq!(parse_hex("rgb(1, 2, 3)"), None);
        assert_eq!(parse_hex("#12345"), None);
        let surface = |theme| Surface {
            width: 10.0,
            height: 10.0,
            scale: 1.0,
            font_css: 16.0,
            family: "serif".into(),
            theme,
        };
        let page = ChartStyle::on(surface(Some(((1, 2, 3), (4, 5, 6)))), true);
        assert_eq!((page.bg, page.fg), ((1, 2, 3), (4, 5, 6)));
        let fallback = ChartStyle::on(surface(None), true);
        assert_eq!(
            fallback.bg, DARK.0,
            "a canvas outside the page keeps the theme"
        );
    }
}
