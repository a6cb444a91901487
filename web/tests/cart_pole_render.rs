//! Browser tests of the CartPole and network renderers: paint a known state, read the
//! canvas's pixels back and check each part is where Gymnasium's geometry puts it, in
//! Gymnasium's colours.
#![cfg(target_arch = "wasm32")]

use icepole_lessons::cart_pole::interpolate;
use icepole_web::draw::{cart_pole, chart_style, network};
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

fn canvas(width: u32, height: u32) -> (HtmlCanvasElement, CanvasRenderingContext2d) {
    let document = web_sys::window().unwrap().document().unwrap();
    let canvas: HtmlCanvasElement = document
        .create_element("canvas")
        .unwrap()
        .dyn_into()
        .unwrap();
    canvas.set_width(width);
    canvas.set_height(height);
    document.body().unwrap().append_child(&canvas).unwrap();
    let ctx = canvas
        .get_context("2d")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    (canvas, ctx)
}

/// The colour of the pixel that covers the point (x, y).
fn pixel(ctx: &CanvasRenderingContext2d, x: f64, y: f64) -> (u8, u8, u8) {
    let data = ctx
        .get_image_data(x.floor(), y.floor(), 1.0, 1.0)
        .unwrap()
        .data();
    (data[0], data[1], data[2])
}

fn assert_colour(
    ctx: &CanvasRenderingContext2d,
    what: &str,
    (x, y): (f64, f64),
    want: (u8, u8, u8),
) {
    let got = pixel(ctx, x, y);
    let close = |a: u8, b: u8| a.abs_diff(b) <= 2;
    assert!(
        close(got.0, want.0) && close(got.1, want.1) && close(got.2, want.2),
        "{what} at ({x:.1}, {y:.1}): got {got:?}, want {want:?}"
    );
}

/// A point of the pole `v` pixels along its axis from the axle, for the angle `theta`.
fn along_pole(cart_x: f64, theta: f64, v: f64) -> (f64, f64) {
    (cart_x + v * theta.sin(), 292.5 - v * theta.cos())
}

#[wasm_bindgen_test]
fn leaning_pole_cart_and_axle_are_drawn_where_and_how_gymnasium_draws_them() {
    let (_canvas, ctx) = canvas(cart_pole::CANVAS_WIDTH, cart_pole::CANVAS_HEIGHT);
    let state = [0.8, 0.0, 0.15, 0.0];
    cart_pole::draw(&ctx, state, false).unwrap();
    let scene = cart_pole::scene(state);
    // cartx = 0.8 * 125 + 300 = 400, plus the 30 px margin.
    let cart_x = 0.8 * 125.0 + 300.0 + 30.0;
    for v in [20.0, 60.0, 110.0] {
        assert_colour(
            &ctx,
            "pole",
            along_pole(cart_x, 0.15, v),
            cart_pole::POLE_RGB,
        );
    }
    // The upright pole's place is now empty: the pole leans right, away from it.
    assert_colour(&ctx, "background", (cart_x, 292.5 - 110.0), (255, 255, 255));
    assert_colour(&ctx, "cart", (cart_x - 20.0, 310.0), (0, 0, 0));
    assert_colour(&ctx, "cart", (cart_x + 20.0, 288.0), (0, 0, 0));
    assert_colour(&ctx, "axle", scene.axle, cart_pole::AXLE_RGB);
    assert_colour(
        &ctx,
        "outside the cart",
        (cart_x - 30.0, 310.0),
        (255, 255, 255),
    );
    assert_colour(&ctx, "track", (100.0, scene.track_y), (0, 0, 0));
    assert_colour(
        &ctx,
        "below the track",
        (100.0, scene.track_y + 3.0),
        (255, 255, 255),
    );
}

#[wasm_bindgen_test]
fn wheels_hang_under_the_cart_corners_with_hubs() {
    let (_canvas, ctx) = canvas(cart_pole::CANVAS_WIDTH, cart_pole::CANVAS_HEIGHT);
    let state = [0.8, 0.0, 0.15, 0.0];
    cart_pole::draw(&ctx, state, false).unwrap();
    let scene = cart_pole::scene(state);
    for (x, y) in scene.wheels {
        assert_colour(&ctx, "hub", (x, y + 0.5), cart_pole::HUB_RGB);
        let below = (x, y + scene.wheel_radius - 1.5);
        assert_colour(&ctx, "tyre", below, cart_pole::WHEEL_RGB);
        let beside = (x, y + scene.wheel_radius + 2.0);
        assert_colour(&ctx, "under the wheel", beside, (255, 255, 255));
    }
    // Between the wheels, below the cart: background, so the two wheels read as two.
    let (l, r) = (scene.wheels[0].0, scene.wheels[1].0);
    assert_colour(
        &ctx,
        "between the wheels",
        ((l + r) / 2.0, 319.0),
        (255, 255, 255),
    );
}

#[wasm_bindgen_test]
fn the_dark_theme_keeps_gymnasiums_colours_on_a_dark_ground() {
    let (_canvas, ctx) = canvas(cart_pole::CANVAS_WIDTH, cart_pole::CANVAS_HEIGHT);
    let state = [0.0, 0.0, 0.1, 0.0];
    cart_pole::draw(&ctx, state, true).unwrap();
    let scene = cart_pole::scene(state);
    assert_colour(&ctx, "background", (100.0, 100.0), (0x16, 0x1b, 0x22));
    assert_colour(&ctx, "axle", scene.axle, cart_pole::AXLE_RGB);
    assert_colour(&ctx, "cart", (330.0 - 20.0, 310.0), (0xe6, 0xed, 0xf3));
    let (x, y) = scene.wheels[0];
    assert_colour(
        &ctx,
        "tyre",
        (x, y + scene.wheel_radius - 1.5),
        cart_pole::WHEEL_DARK_RGB,
    );
}

#[wasm_bindgen_test]
fn bounds_and_angle_limit_are_marked() {
    let (_canvas, ctx) = canvas(cart_pole::CANVAS_WIDTH, cart_pole::CANVAS_HEIGHT);
    cart_pole::draw(&ctx, [0.0; 4], false).unwrap();
    let scene = cart_pole::scene([0.0; 4]);
    // The -2.4 m line is dashed (6 on, 4 off) from y = 40; 2 px wide, centred on x = 30.
    assert_colour(&ctx, "left bound", (30.0, 42.0), cart_pole::LIMIT_RGB);
    assert_colour(&ctx, "right bound", (630.0, 42.0), cart_pole::LIMIT_RGB);
    // The wedge's right edge, 60 px out from the axle at +12 degrees.
    let limit = cart_pole::THETA_LIMIT;
    let (x, y) = (
        scene.axle.0 + 60.0 * limit.sin(),
        scene.axle.1 - 60.0 * limit.cos(),
    );
    let got = pixel(&ctx, x, y);
    assert!(
        got.0 > got.1 + 60,
        "the 12 degree mark should be red-ish at ({x}, {y}): {got:?}"
    );
}

#[wasm_bindgen_test]
fn interpolated_state_moves_the_cart_half_way() {
    let (_canvas, ctx) = canvas(cart_pole::CANVAS_WIDTH, cart_pole::CANVAS_HEIGHT);
    let mid = interpolate([-1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], 0.5);
    cart_pole::draw(&ctx, mid, false).unwrap();
    assert_colour(&ctx, "cart at the centre", (330.0 - 20.0, 310.0), (0, 0, 0));
}

#[wasm_bindgen_test]
fn network_lines_take_the_sign_colours_and_nodes_are_drawn() {
    let (canvas, ctx) = canvas(200, 100);
    // Two inputs, one output: a strong positive and a strong negative weight.
    let weights = [1.0, -1.0];
    let layers = [network::LayerWeights {
        inputs: 2,
        outputs: 1,
        weights: &weights,
    }];
    network::draw(&canvas, &layers, None, false).unwrap();
    let nodes = network::nodes_on(&chart_style::fit(&canvas), &[2, 1]);
    let midpoint = |a: (f64, f64), b: (f64, f64)| ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
    let positive = pixel(
        &ctx,
        midpoint(nodes[0][0], nodes[1][0]).0,
        midpoint(nodes[0][0], nodes[1][0]).1,
    );
    let negative = pixel(
        &ctx,
        midpoint(nodes[0][1], nodes[1][0]).0,
        midpoint(nodes[0][1], nodes[1][0]).1,
    );
    assert!(
        positive.2 > positive.0 + 80,
        "positive weight should be blue: {positive:?}"
    );
    assert!(
        negative.0 > negative.2 + 80,
        "negative weight should be red: {negative:?}"
    );
    // Nodes have a dark outline and a white centre when no activations are given.
    let data = ctx
        .get_image_data(nodes[1][0].0.floor(), nodes[1][0].1.floor(), 1.0, 1.0)
        .unwrap()
        .data();
    assert_eq!((data[0], data[1], data[2], data[3]), (255, 255, 255, 255));
}
