//! CartPole drawn the way Gymnasium draws it (`cartpole.py`, `render_mode="rgb_array"`): a
//! 600 x 400 frame at 125 px per metre, a black 50 x 30 cart on a black track, a
//! (202, 152, 101) pole 10 px wide and 125 px long, and a (129, 132, 203) axle of radius 5.
//!
//! The frame sits between two 30 px margins so the +-2.4 m bounds, which are the frame's
//! edges in Gymnasium, can be marked; the 12 degree limit is marked as a wedge at the axle.
//! Not in Gymnasium's frame, and drawn so as not to cover any of its pixels: two wheels under
//! the cart's bottom corners, on the rail the track line stands for, and a ruler in metres
//! under the track.
//! The geometry is pure (no DOM) so it can be checked natively; [`draw`] paints it.

use core::f64::consts::PI;

use wasm_bindgen::JsValue;
use web_sys::CanvasRenderingContext2d;

use super::chart_style::fit;

/// Gymnasium's frame width in pixels.
pub const FRAME_WIDTH: f64 = 600.0;
/// Gymnasium's frame height in pixels.
pub const FRAME_HEIGHT: f64 = 400.0;
/// Blank space left and right of Gymnasium's frame, where the bounds are marked.
pub const MARGIN: f64 = 30.0;
/// The canvas width this renderer expects (the frame plus both margins).
pub const CANVAS_WIDTH: u32 = (FRAME_WIDTH + 2.0 * MARGIN) as u32;
/// The canvas height this renderer expects.
pub const CANVAS_HEIGHT: u32 = FRAME_HEIGHT as u32;
/// Pixels per metre: the frame spans twice the 2.4 m bound.
pub const SCALE: f64 = FRAME_WIDTH / (2.0 * 2.4);
/// The cart's position bound in metres.
pub const X_BOUND: f64 = 2.4;
/// The pole's angle limit in radians (12 degrees, as the environment ends episodes).
pub const THETA_LIMIT: f64 = 12.0 * 2.0 * PI / 360.0;

/// Gymnasium's pole colour.
pub const POLE_RGB: (u8, u8, u8) = (202, 152, 101);
/// Gymnasium's axle colour.
pub const AXLE_RGB: (u8, u8, u8) = (129, 132, 203);
/// The colour of the bound and angle-limit marks (not in Gymnasium's frame).
pub const LIMIT_RGB: (u8, u8, u8) = (200, 30, 45);
/// The wheels' tyres in the light theme (not in Gymnasium's frame).
pub const WHEEL_RGB: (u8, u8, u8) = (68, 68, 68);
/// The wheels' tyres in the dark theme.
pub const WHEEL_DARK_RGB: (u8, u8, u8) = (139, 148, 158);
/// The wheels' hubs.
pub const HUB_RGB: (u8, u8, u8) = (190, 190, 190);
/// The metre marks under the track.
pub const RULER_RGB: (u8, u8, u8) = (140, 140, 140);

/// Where each part of the scene lies, in canvas pixels (y grows downwards).
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The cart's four corners.
    pub cart: [(f64, f64); 4],
    /// The pole's four corners.
    pub pole: [(f64, f64); 4],
    /// The axle's centre.
    pub axle: (f64, f64),
    /// The axle's radius.
    pub axle_radius: f64,
    /// The track's row (the canvas y of its centre line).
    pub track_y: f64,
    /// The two wheels' centres (not in Gymnasium's frame: they hang from the cart's bottom
    /// corners, on the rail the track line stands for).
    pub wheels: [(f64, f64); 2],
    /// The wheels' radius.
    pub wheel_radius: f64,
}

/// Maps Gymnasium's y-up frame coordinates to canvas pixels (the frame is flipped, as
/// Gymnasium flips its surface, and shifted right by the margin).
fn to_canvas(x: f64, y_up: f64) -> (f64, f64) {
    (x + MARGIN, FRAME_HEIGHT - y_up)
}

/// The cart's vertical centre in Gymnasium's frame ("carty").
const CART_Y: f64 = 100.0;
/// Half the cart's width and height.
const CART_HALF: (f64, f64) = (25.0, 15.0);
/// The axle sits a quarter of the cart's height above the cart's centre.
const AXLE_Y: f64 = CART_Y + 30.0 / 4.0;
/// Half the pole's width, and its length (twice the half-length of 0.5 m, scaled).
const POLE_HALF_WIDTH: f64 = 5.0;
const POLE_LENGTH: f64 = SCALE * 2.0 * 0.5;

/// Where the scene lies for the physical state `[x, x_dot, theta, theta_dot]`.
pub fn scene(state: [f64; 4]) -> Scene {
    let cart_x = state[0] * SCALE + FRAME_WIDTH / 2.0;
    let (l, r) = (cart_x - CART_HALF.0, cart_x + CART_HALF.0);
    let (b, t) = (CART_Y - CART_HALF.1, CART_Y + CART_HALF.1);
    let cart = [
        to_canvas(l, b),
        to_canvas(l, t),
        to_canvas(r, t),
        to_canvas(r, b),
    ];
    // Gymnasium rotates the pole's local rectangle by -theta, so a positive angle leans right.
    let (s, c) = libm::sincos(state[2]);
    let rotate = |u: f64, v: f64| to_canvas(cart_x + u * c + v * s, AXLE_Y - u * s + v * c);
    let (w, v_low, v_high) = (
        POLE_HALF_WIDTH,
        -POLE_HALF_WIDTH,
        POLE_LENGTH - POLE_HALF_WIDTH,
    );
    let pole = [
        rotate(-w, v_low),
        rotate(-w, v_high),
        rotate(w, v_high),
        rotate(w, v_low),
    ];
    // pygame's filled circle takes integer centres: int(cartx), int(axle y).
    let axle = to_canvas(cart_x.trunc() + 0.5, AXLE_Y.trunc() + 0.5);
    let wheel_y = CART_Y - CART_HALF.1;
    Scene {
        cart,
        pole,
        axle,
        axle_radius: 5.0,
        track_y: FRAME_HEIGHT - CART_Y - 0.5,
        wheels: [
            to_canvas(cart_x - WHEEL_INSET, wheel_y),
            to_canvas(cart_x + WHEEL_INSET, wheel_y),
        ],
        wheel_radius: WHEEL_RADIUS,
    }
}

/// How far each wheel's centre sits from the cart's centre, and its radius.
const WHEEL_INSET: f64 = 15.0;
const WHEEL_RADIUS: f64 = 7.0;

fn rgb((r, g, b): (u8, u8, u8)) -> String {
    format!("rgb({r},{g},{b})")
}

fn fill_polygon(ctx: &CanvasRenderingContext2d, corners: &[(f64, f64)], colour: &str) {
    ctx.begin_path();
    for (i, &(x, y)) in corners.iter().enumerate() {
        if i == 0 {
            ctx.move_to(x, y)
        } else {
            ctx.line_to(x, y)
        }
    }
    ctx.close_path();
    ctx.set_fill_style_str(colour);
    ctx.fill();
}

/// Paints the scene for `state`: a white background (dark in the dark theme), the bounds and
/// the angle limit in [`LIMIT_RGB`], metre marks under the track, then Gymnasium's track,
/// cart, pole and axle, with two wheels under the cart.
///
/// The canvas is first given as many pixels as it covers on screen (its CSS size times the
/// device pixel ratio) and the scene is scaled to it, so it stays sharp; labels are in the
/// page's font at the page's size whatever the canvas's width. A canvas that is not displayed
/// keeps its size: at [`CANVAS_WIDTH`] x [`CANVAS_HEIGHT`] one unit is one pixel.
pub fn draw(ctx: &CanvasRenderingContext2d, state: [f64; 4], dark: bool) -> Result<(), JsValue> {
    let surface = ctx.canvas().map(|c| fit(&c));
    let (w, h) = (f64::from(CANVAS_WIDTH), f64::from(CANVAS_HEIGHT));
    let zoom = surface.as_ref().map_or(1.0, |s| s.width / w);
    ctx.set_transform(zoom, 0.0, 0.0, zoom, 0.0, 0.0)?;
    // One label size in scene units: the page's label size in CSS pixels, whatever the zoom.
    let label = surface
        .as_ref()
        .map_or(13.0, |s| (0.8 * s.font_css * s.scale / zoom).round());
    let family = surface.map_or_else(|| "sans-serif".to_string(), |s| s.family);
    let font = format!("{label}px {family}");
    // Gymnasium draws black on white; the dark theme swaps the two and keeps the colours.
    let (background, ink, tyre) = if dark {
        ("#161b22", "#e6edf3", WHEEL_DARK_RGB)
    } else {
        ("#fff", "#000", WHEEL_RGB)
    };
    ctx.set_fill_style_str(background);
    ctx.fill_rect(0.0, 0.0, w, h);
    let scene = scene(state);
    draw_limits(ctx, &scene, &font, label)?;
    draw_ruler(ctx, &scene, &font, label)?;
    ctx.set_fill_style_str(ink);
    ctx.fill_rect(0.0, scene.track_y - 0.5, w, 1.0);
    for &(x, y) in &scene.wheels {
        disc(ctx, (x, y), scene.wheel_radius, &rgb(tyre))?;
        disc(ctx, (x, y), scene.wheel_radius * 0.4, &rgb(HUB_RGB))?;
    }
    fill_polygon(ctx, &scene.cart, ink);
    fill_polygon(ctx, &scene.pole, &rgb(POLE_RGB));
    disc(ctx, scene.axle, scene.axle_radius, &rgb(AXLE_RGB))?;
    ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)?;
    Ok(())
}

fn disc(
    ctx: &CanvasRenderingContext2d,
    (x, y): (f64, f64),
    r: f64,
    colour: &str,
) -> Result<(), JsValue> {
    ctx.begin_path();
    ctx.arc(x, y, r, 0.0, 2.0 * PI)?;
    ctx.set_fill_style_str(colour);
    ctx.fill();
    Ok(())
}

/// Marks every half metre along the track, numbered every metre, so the cart position in the
/// read-out can be found on the picture.
fn draw_ruler(
    ctx: &CanvasRenderingContext2d,
    scene: &Scene,
    font: &str,
    label: f64,
) -> Result<(), JsValue> {
    let top = scene.track_y + 28.0;
    ctx.set_fill_style_str(&rgb(RULER_RGB));
    ctx.set_font(font);
    ctx.set_text_align("center");
    ctx.set_text_baseline("top");
    for half_metres in -4..=4 {
        let metres = f64::from(half_metres) / 2.0;
        let x = MARGIN + FRAME_WIDTH / 2.0 + metres * SCALE;
        let whole = half_metres % 2 == 0;
        ctx.fill_rect(x - 0.5, top, 1.0, if whole { 8.0 } else { 5.0 });
        if whole {
            let text = if metres == 0.0 {
                "0 m".to_string()
            } else {
                format!("{metres:+}")
            };
            ctx.fill_text(&text, x, top + 8.0 + label * 0.2)?;
        }
    }
    Ok(())
}

/// The dashed +-2.4 m lines with their labels, and the +-12 degree wedge above the axle.
fn draw_limits(
    ctx: &CanvasRenderingContext2d,
    scene: &Scene,
    font: &str,
    label: f64,
) -> Result<(), JsValue> {
    let colour = rgb(LIMIT_RGB);
    ctx.save();
    ctx.set_stroke_style_str(&colour);
    ctx.set_fill_style_str(&colour);
    ctx.set_line_width(2.0);
    let dash = js_sys::Array::of2(&JsValue::from(6.0), &JsValue::from(4.0));
    ctx.set_line_dash(&dash)?;
    ctx.set_font(font);
    ctx.set_text_baseline("alphabetic");
    for (x, text, align) in [
        (MARGIN, "-2.4 m", "left"),
        (MARGIN + FRAME_WIDTH, "+2.4 m", "right"),
    ] {
        ctx.begin_path();
        ctx.move_to(x, 40.0);
        ctx.line_to(x, scene.track_y + 40.0);
        ctx.stroke();
        ctx.set_text_align(align);
        let text_x = if align == "left" { x + 4.0 } else { x - 4.0 };
        ctx.fill_text(text, text_x, 34.0)?;
    }
    ctx.set_line_width(1.5);
    ctx.set_line_dash(&js_sys::Array::new())?;
    let (ax, ay) = scene.axle;
    let reach = POLE_LENGTH + 10.0;
    for sign in [-1.0, 1.0] {
        ctx.begin_path();
        ctx.move_to(ax, ay);
        ctx.line_to(
            ax + sign * reach * libm::sin(THETA_LIMIT),
            ay - reach * libm::cos(THETA_LIMIT),
        );
        ctx.stroke();
    }
    ctx.set_text_align("center");
    ctx.fill_text("12°", ax, ay - reach - 0.4 * label)?;
    ctx.restore();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn upright_cart_at_the_centre_matches_gymnasiums_pixels() {
        let s = scene([0.0, 0.0, 0.0, 0.0]);
        // cartx = 300; corners (275..325, 85..115) in the y-up frame, flipped and shifted.
        assert_eq!(
            s.cart,
            [
                (305.0, 315.0),
                (305.0, 285.0),
                (355.0, 285.0),
                (355.0, 315.0)
            ]
        );
        // The pole rises from 5 px below the axle (y-up 107.5) to 120 px above it.
        assert_eq!(s.pole[0], (325.0, 297.5));
        assert_eq!(s.pole[2], (335.0, 172.5));
        assert_eq!(s.axle, (330.5, 292.5));
        assert_eq!(s.track_y, 299.5);
    }

    #[test]
    fn wheels_hang_from_the_cart_corners_and_move_with_it() {
        let s = scene([0.0; 4]);
        // The cart's bottom edge is canvas y 315; the wheels straddle it, clear of the track.
        assert_eq!(s.wheels, [(315.0, 315.0), (345.0, 315.0)]);
        assert!(s.wheels[0].1 - s.wheel_radius > s.track_y + 1.0);
        let moved = scene([1.0, 0.0, 0.0, 0.0]);
        assert_eq!(moved.wheels[0].0 - s.wheels[0].0, SCALE);
    }

    #[test]
    fn positive_angle_leans_the_pole_right_and_x_moves_the_cart_125_px_per_metre() {
        let s = scene([1.0, 0.0, 0.2, 0.0]);
        assert_eq!(s.cart[0].0, 275.0 + 125.0 + MARGIN);
        let tip_mid_x = (s.pole[1].0 + s.pole[2].0) / 2.0;
        let expected = 425.0 + MARGIN + 120.0 * 0.2f64.sin();
        assert!(
            (tip_mid_x - expected).abs() < 1e-9,
            "{tip_mid_x} vs {expected}"
        );
    }
}
