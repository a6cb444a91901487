//! The second bundle, `icepole-more`: the lessons after the MDP lesson that opens the course,
//! loaded by the shell when one of them is first opened and mounted where it says; and the
//! training workers' code, which runs this same wasm (`web/worker-start.js`), so that it
//! is downloaded once and never with the first lesson.

#[cfg(target_arch = "wasm32")]
mod exports {
    use std::cell::RefCell;

    use icepole_web::bundle::{BundleApp, BundleAppProps};
    use wasm_bindgen::prelude::wasm_bindgen;
    use yew::AppHandle;

    thread_local! {
        static APP: RefCell<Option<AppHandle<BundleApp>>> = const { RefCell::new(None) };
        static IDS_MOVED_ON: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    }

    /// How many event-subtree ids the bundle skips before its first app.
    const SKIPPED_TREE_IDS: usize = 64;

    /// Yew brands every element with the id of the app (the "subtree") that handles its events,
    /// and numbers apps from 1 in each wasm instance. The shell, a separate instance, is app 1
    /// too, so without this it would take the bundle's elements for its own and run its own
    /// handlers on clicks inside the bundle (the lesson navigation, say). Rendering and dropping
    /// a few empty apps once moves the bundle's numbering past any the shell will use.
    fn move_tree_ids_on() {
        if IDS_MOVED_ON.with(|m| m.replace(true)) {
            return;
        }
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        for _ in 0..SKIPPED_TREE_IDS {
            if let Ok(scratch) = document.create_element("div") {
                yew::Renderer::<Empty>::with_root(scratch)
                    .render()
                    .destroy();
            }
        }
    }

    #[yew::function_component(Empty)]
    fn empty() -> yew::Html {
        yew::Html::default()
    }

    /// Shows the bundle's lesson for the settings in `query` inside `root`.
    #[wasm_bindgen]
    pub fn mount(root: web_sys::Element, query: String) {
        icepole_web::app::crash::install();
        move_tree_ids_on();
        unmount();
        let props = BundleAppProps {
            query: query.into(),
        };
        let app = yew::Renderer::<BundleApp>::with_root_and_props(root, props).render();
        APP.with(|a| *a.borrow_mut() = Some(app));
    }

    /// Hands the bundle new settings (the shell changed them).
    #[wasm_bindgen]
    pub fn update(query: String) {
        APP.with(|a| {
            if let Some(app) = a.borrow_mut().as_mut() {
                app.update(BundleAppProps {
                    query: query.into(),
                });
            }
        });
    }

    /// Takes the lesson down (the learner left it).
    #[wasm_bindgen]
    pub fn unmount() {
        if let Some(app) = APP.with(|a| a.borrow_mut().take()) {
            app.destroy();
        }
    }
}

/// The training worker's entry points, the `icepole-worker` crate's loop behind wasm-bindgen.
#[cfg(target_arch = "wasm32")]
mod training {
    use js_sys::Uint8Array;
    use wasm_bindgen::prelude::wasm_bindgen;

    /// Starts the training loop in this dedicated worker; `false` anywhere else.
    #[wasm_bindgen]
    pub fn train_in_this_worker() -> bool {
        icepole_worker::listen()
    }

    /// The message that says the loop listens, for the main-thread fallback to send.
    #[wasm_bindgen]
    pub fn ready_message() -> Vec<u8> {
        icepole_worker::ready_message()
    }

    /// The worker's loop on the page's main thread, where workers are unavailable
    /// (`web/src/platform/workers/main_thread.js` drives it).
    #[wasm_bindgen]
    #[derive(Default)]
    pub struct JobLoop(icepole_worker::JobLoop);

    #[wasm_bindgen]
    impl JobLoop {
        /// An idle loop.
        #[wasm_bindgen(constructor)]
        pub fn new() -> JobLoop {
            JobLoop::default()
        }

        /// Handles the page's message `bytes` at `now_ms`; returns the replies.
        pub fn message(&mut self, bytes: &[u8], now_ms: f64) -> Vec<Uint8Array> {
            let replies = self.0.message(bytes, now_ms);
            replies.iter().map(|r| Uint8Array::from(&r[..])).collect()
        }

        /// The animation frame at `timestamp` (ms): a slice in what the frame leaves after
        /// drawing; returns its report, if a slice ran.
        pub fn frame(&mut self, timestamp: f64) -> Option<Vec<u8>> {
            self.0.frame(timestamp)
        }
    }
}

/// Nothing runs at load: the shell calls `mount`, a worker `train_in_this_worker`.
fn main() {}
