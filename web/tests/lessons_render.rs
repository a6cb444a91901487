//! Browser tests of the part-1 renderers and lessons: what the grid renderer paints at a
//! hole, the goal and the agent; the Q overlay and update outline; the charts; and the
//! lessons mounted from a URL, checked through their DOM text and canvas pixels.
#![cfg(target_arch = "wasm32")]

use std::time::Duration;

use icepole::env::frozen_lake::{Direction, Map};
use icepole_lessons::grid_picture::GridPicture;
use icepole_web::draw::grid::{self, cell_centre, palette};
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

fn document() -> web_sys::Document {
    web_sys::window().unwrap().document().unwrap()
}

fn canvas(size: u32) -> (HtmlCanvasElement, CanvasRenderingContext2d) {
    let c: HtmlCanvasElement = document()
        .create_element("canvas")
        .unwrap()
        .dyn_into()
        .unwrap();
    c.set_width(size);
    c.set_height(size);
    let ctx = c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    (c, ctx)
}

fn pixel(ctx: &CanvasRenderingContext2d, (x, y): (f64, f64)) -> (u8, u8, u8) {
    let d = ctx
        .get_image_data(x.floor(), y.floor(), 1.0, 1.0)
        .unwrap()
        .data();
    (d[0], d[1], d[2])
}

#[wasm_bindgen_test]
fn the_grid_paints_holes_the_goal_and_the_agent() {
    let map = Map::four_by_four();
    let (_c, ctx) = canvas(400);
    let view = GridPicture {
        agent: Some(9),
        intended: Some(Direction::Right),
        executed: Some(Direction::Down),
        ..GridPicture::of(&map)
    };
    grid::paint(&ctx, 400.0, 400.0, &view, false);
    let at = |s| cell_centre(400.0, 400.0, 4, 4, s);
    assert_eq!(pixel(&ctx, at(5)), palette::HOLE);
    assert_eq!(pixel(&ctx, at(9)), palette::AGENT);
    let (gx, gy) = at(15);
    assert_eq!(pixel(&ctx, (gx + 30.0, gy + 30.0)), palette::GOAL);
    let (ix, iy) = at(6);
    assert_eq!(pixel(&ctx, (ix + 30.0, iy + 30.0)), palette::ICE);
    // The executed move (down) is a solid arrow below the agent; the intended one (right)
    // is dashed, so some of its pixels along the shaft carry its colour.
    let (ax, ay) = at(9);
    assert_eq!(pixel(&ctx, (ax, ay + 35.0)), palette::EXECUTED);
    let intended = (22..40)
        .filter(|d| pixel(&ctx, (ax + f64::from(*d), ay)) == palette::INTENDED)
        .count();
    assert!(intended > 3, "the intended arrow is missing");
}

#[wasm_bindgen_test]
fn the_q_overlay_outlines_the_updated_cell_and_writes_values() {
    let map = Map::four_by_four();
    let (_c, ctx) = canvas(400);
    let mut q = vec![0.0; 64];
    q[14 * 4 + 2] = 0.5;
    let view = GridPicture {
        q: Some(q),
        updated: Some((14, 2)),
        ..GridPicture::of(&map)
    };
    grid::paint(&ctx, 400.0, 400.0, &view, false);
    let (x, y) = cell_centre(400.0, 400.0, 4, 4, 14);
    // The outline runs 3 px inside the cell's border.
    assert_eq!(pixel(&ctx, (x - 50.0 + 5.0, y)), palette::UPDATED);
    // Text was drawn in an untouched cell: some pixel near its left value is not ice.
    let (x1, y1) = cell_centre(400.0, 400.0, 4, 4, 1);
    let dark = (0..20)
        .flat_map(|dx| (0..10).map(move |dy| (x1 - 42.0 + f64::from(dx), y1 - 5.0 + f64::from(dy))))
        .filter(|p| pixel(&ctx, *p) != palette::ICE)
        .count();
    assert!(dark > 5, "no Q-value text in cell 1");
}

#[wasm_bindgen_test]
fn the_return_chart_draws_the_average_and_the_optimum() {
    let (c, ctx) = canvas(600);
    let returns: Vec<f64> = (0..400)
        .map(|i| if i % 3 == 0 { 0.8 } else { 0.0 })
        .collect();
    icepole_web::draw::charts::q_learning::draw_returns(
        &c,
        &returns,
        400,
        Some((0.5, "optimum, expected discounted return 0.500")),
        false,
    )
    .unwrap();
    let data = ctx.get_image_data(0.0, 0.0, 600.0, 600.0).unwrap().data();
    let near = |a: u8, b: u8| a.abs_diff(b) < 40;
    let count = |rgb: (u8, u8, u8)| {
        data.chunks(4)
            .filter(|p| near(p[0], rgb.0) && near(p[1], rgb.1) && near(p[2], rgb.2))
            .count()
    };
    let o = icepole_web::draw::charts::q_learning::OPTIMUM_RGB;
    let a = icepole_web::draw::charts::q_learning::AVERAGE_RGB;
    assert!(count((o.0, o.1, o.2)) > 300, "no optimum line");
    assert!(count((a.0, a.1, a.2)) > 300, "no moving average");
}

async fn mount(query: &str) -> web_sys::Element {
    let w = web_sys::window().unwrap();
    w.history()
        .unwrap()
        .replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(query))
        .unwrap();
    let root = document().create_element("div").unwrap();
    document().body().unwrap().append_child(&root).unwrap();
    yew::Renderer::<icepole_web::App>::with_root(root.clone()).render();
    yew::platform::time::sleep(Duration::from_millis(80)).await;
    root
}

#[wasm_bindgen_test]
async fn the_mdp_lesson_mounts_from_a_url_with_its_diagram_and_values() {
    let root = mount("?lesson=mdp&seed=3&gamma=0.9").await;
    assert_eq!(
        root.query_selector_all(".mdp-diagram .state")
            .unwrap()
            .length(),
        3
    );
    assert_eq!(
        root.query_selector_all(".mdp-diagram .edge")
            .unwrap()
            .length(),
        13
    );
    let values = root
        .query_selector("#mdp-values")
        .unwrap()
        .unwrap()
        .text_content()
        .unwrap();
    assert!(values.contains("gamma 0.9: V(s0) = "), "{values}");
    root.remove();
}

/// Mounts the second bundle's app, whose lessons the shell loads on demand, with `query`.
async fn mount_bundled(query: &str) -> web_sys::Element {
    let root = document().create_element("div").unwrap();
    document().body().unwrap().append_child(&root).unwrap();
    let props = icepole_web::bundle::BundleAppProps {
        query: query.to_string().into(),
    };
    yew::Renderer::<icepole_web::bundle::BundleApp>::with_root_and_props(root.clone(), props)
        .render();
    yew::platform::time::sleep(Duration::from_millis(80)).await;
    root
}

#[wasm_bindgen_test]
async fn the_frozenlake_lesson_draws_the_8x8_map_from_the_url() {
    let root = mount_bundled("?lesson=frozenlake&seed=3&map=8x8&slippery=0").await;
    let c: HtmlCanvasElement = root
        .query_selector("#lake-canvas")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    let ctx: CanvasRenderingContext2d = c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    let size = f64::from(c.width());
    // Gymnasium's 8x8 map has a hole at row 2, column 3 (state 19) and the goal at 63.
    assert_eq!(
        pixel(&ctx, cell_centre(size, size, 8, 8, 19)),
        palette::HOLE
    );
    assert_eq!(
        pixel(&ctx, cell_centre(size, size, 8, 8, 0)),
        palette::AGENT
    );
    let label = c.get_attribute("aria-label").unwrap();
    assert!(label.contains("8 by 8"), "{label}");
    root.remove();
}

#[wasm_bindgen_test]
async fn a_bad_url_value_shows_a_notice() {
    let root = mount("?lesson=qlearning&seed=1&alpha=7").await;
    let text = root
        .query_selector(".notices")
        .unwrap()
        .unwrap()
        .text_content()
        .unwrap();
    assert!(
        text.contains("alpha=\"7\" is not valid; using alpha=0.1"),
        "{text}"
    );
    root.remove();
}
