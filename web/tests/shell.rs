//! Browser test: the shell mounts and renders its title and the list of lessons.
#![cfg(target_arch = "wasm32")]

use std::time::Duration;

use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
async fn shell_renders_title_and_every_lesson() {
    let document = web_sys::window().unwrap().document().unwrap();
    let root = document.create_element("div").unwrap();
    document.body().unwrap().append_child(&root).unwrap();

    yew::Renderer::<icepole_web::App>::with_root(root.clone()).render();
    // Yew renders on its scheduler; give it a turn of the event loop.
    yew::platform::time::sleep(Duration::from_millis(50)).await;

    let title = root.query_selector("h1").unwrap().expect("an h1");
    assert!(title.text_content().unwrap().contains("icepole"));
    let lessons = root.query_selector_all("nav a").unwrap();
    let names: Vec<String> = (0..lessons.length())
        .map(|i| lessons.item(i).unwrap().text_content().unwrap())
        .collect();
    for expected in ["MDP", "FrozenLake", "Q-learning", "CartPole", "DQN"] {
        assert!(
            names.iter().any(|name| name.contains(expected)),
            "no lesson named {expected} in {names:?}"
        );
    }
}
