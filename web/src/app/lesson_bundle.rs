//! The lessons that come in the second bundle (all but the MDP lesson, which opens the
//! course: see `Lesson::loads_on_demand`). The first lesson's download is capped at 300 KB, so the page
//! starts with the shell and the opening lesson, and fetches the second bundle (its own small
//! Yew app, `icepole-more`) when one of its lessons is first opened, then mounts it here.
//!
//! The two apps share the address bar: this side hands the settings to the bundle as a query
//! string; the bundle writes the URL when a control changes and says so with a
//! [`SETTINGS_EVENT`] on `window`, which the shell listens for.

use std::cell::RefCell;

use icepole_lessons::settings::Settings;
use js_sys::{Function, Promise, Reflect};
use wasm_bindgen::closure::Closure;
use wasm_bindgen::prelude::wasm_bindgen;
use wasm_bindgen::{JsCast, JsValue};
use yew::prelude::*;

use crate::platform::{build, url};

/// The event the bundle dispatches on `window` after it changed the URL's settings.
pub const SETTINGS_EVENT: &str = "icepole-settings";
/// The bundle's module, beside the app (Trunk builds it unhashed, as a worker-type asset).
const BUNDLE: &str = "icepole-more.js";

#[wasm_bindgen(inline_js = "export function import_module(url) { return import(url); }")]
extern "C" {
    /// `import(url)`, the browser's module loader (no `eval`, so strict pages allow it).
    fn import_module(url: &str) -> Promise;
}

thread_local! {
    /// The bundle's module once it is loaded and initialised.
    static MODULE: RefCell<Option<JsValue>> = const { RefCell::new(None) };
}

/// The bundle's URL, relative to the page (the app lives under any sub-path).
fn bundle_url() -> Option<String> {
    let document = web_sys::window()?.document()?;
    let base = document.base_uri().ok()??;
    web_sys::Url::new_with_base(BUNDLE, &base)
        .ok()
        .map(|u| u.href())
}

/// Calls the module's function `name` with `args`.
fn call(module: &JsValue, name: &str, args: &[JsValue]) -> Result<JsValue, JsValue> {
    let f: Function = Reflect::get(module, &JsValue::from_str(name))?.dyn_into()?;
    match args {
        [] => f.call0(&JsValue::NULL),
        [a] => f.call1(&JsValue::NULL, a),
        [a, b] => f.call2(&JsValue::NULL, a, b),
        _ => Err(JsValue::from_str("too many arguments")),
    }
}

/// Loads and initialises the bundle once, then hands its module to `done`.
fn load(done: impl FnOnce(Result<JsValue, String>) + 'static) {
    if let Some(module) = MODULE.with(|m| m.borrow().clone()) {
        done(Ok(module));
        return;
    }
    let Some(url) = bundle_url() else {
        done(Err("the page has no address".into()));
        return;
    };
    let done = std::rc::Rc::new(RefCell::new(Some(done)));
    let (ok, err) = (done.clone(), done);
    let on_module = Closure::once(move |module: JsValue| {
        if build::from_another_build(&module) {
            if let Some(f) = ok.borrow_mut().take() {
                f(Err(build::NEWER_BUILD.into()));
            }
            return;
        }
        // The module's default export fetches and instantiates its wasm, next to its js.
        let init: Result<Promise, JsValue> =
            call(&module, "default", &[]).and_then(|p| p.dyn_into());
        let finish = ok.clone();
        let on_ready = Closure::once(move |_: JsValue| {
            MODULE.with(|m| *m.borrow_mut() = Some(module.clone()));
            if let Some(f) = finish.borrow_mut().take() {
                f(Ok(module));
            }
        });
        let failed = ok.clone();
        let on_fail = Closure::once(move |_: JsValue| {
            if let Some(f) = failed.borrow_mut().take() {
                f(Err("its code could not be started".into()));
            }
        });
        if let Ok(init) = init {
            let _ = init.then2(&on_ready, &on_fail);
        }
        on_ready.forget();
        on_fail.forget();
    });
    let on_error = Closure::once(move |_: JsValue| {
        if let Some(f) = err.borrow_mut().take() {
            f(Err(
                "its code could not be loaded (is the network down?)".into()
            ));
        }
    });
    let _ = import_module(&url).then2(&on_module, &on_error);
    // Each runs once, when the import settles.
    on_module.forget();
    on_error.forget();
}

/// Properties of [`BundledLesson`].
#[derive(Properties, PartialEq)]
pub struct BundledLessonProps {
    /// The settings in use.
    pub settings: Settings,
}

/// A lesson of the second bundle, mounted in this element once the bundle has loaded.
#[function_component(BundledLesson)]
pub fn bundled_lesson(props: &BundledLessonProps) -> Html {
    let node = use_node_ref();
    let state = use_state(|| None::<Result<(), String>>);
    let query = url::encode_query(&props.settings);
    {
        let (node, state, first) = (node.clone(), state.clone(), query.clone());
        use_effect_with((), move |_| {
            load(move |module| match module {
                Ok(module) => {
                    let mounted = node.cast::<web_sys::Element>().map(|root| {
                        call(&module, "mount", &[root.into(), JsValue::from_str(&first)])
                    });
                    state.set(Some(match mounted {
                        Some(Ok(_)) => Ok(()),
                        _ => Err("it could not be shown".to_string()),
                    }));
                }
                Err(why) => state.set(Some(Err(why))),
            });
            || {
                if let Some(module) = MODULE.with(|m| m.borrow().clone()) {
                    let _ = call(&module, "unmount", &[]);
                }
            }
        });
    }
    {
        // Settings changed on this side (Restore lesson defaults, the nav): pass them on.
        let ready = matches!(*state, Some(Ok(())));
        use_effect_with((query, ready), move |(query, ready)| {
            if *ready && let Some(module) = MODULE.with(|m| m.borrow().clone()) {
                let _ = call(&module, "update", &[JsValue::from_str(query)]);
            }
        });
    }
    html! {
        <>
            if let Some(Err(why)) = &*state {
                <div class="error" role="alert">
                    <p>{ format!("This lesson could not be opened: {why}. Reloading keeps the settings, which are in the address.") }</p>
                    <button type="button" onclick={Callback::from(|_| reload())}>{ "Reload the page" }</button>
                </div>
            } else if state.is_none() {
                <p class="note" aria-busy="true">{ "Loading the lesson..." }</p>
            }
            <div class="lesson-bundle" ref={node} />
        </>
    }
}

/// Reloads the page (its settings are in the address, so nothing of them is lost).
fn reload() {
    if let Some(window) = web_sys::window() {
        let _ = window.location().reload();
    }
}
