//! Which build of the app this page is: the version `scripts/trunk-post-build.sh` stamps into
//! the page (its `icepole-build` meta tag), into the second bundle's module (`ICEPOLE_BUILD`) and
//! hands to each training worker (`worker-start.js?build=`). A tab left open across a deploy
//! would otherwise fetch the new build's code into the old page; with the versions compared,
//! it says so and offers a reload instead.

use js_sys::Reflect;
use wasm_bindgen::JsValue;

/// What the page says when code it fetches belongs to a newer build.
pub const NEWER_BUILD: &str = "a newer version of icepole was published since this page loaded";

/// The page's build, `None` where nothing stamped it (a build without Trunk's hook).
pub fn page_build() -> Option<String> {
    web_sys::window()?
        .document()?
        .query_selector("meta[name=icepole-build]")
        .ok()??
        .get_attribute("content")
        .filter(|version| !version.is_empty())
}

/// Whether `module` (the second bundle's) comes from another build than this page. Where
/// either is not stamped nothing can tell, and they are taken to match.
pub fn from_another_build(module: &JsValue) -> bool {
    let bundle = Reflect::get(module, &JsValue::from_str("ICEPOLE_BUILD"))
        .ok()
        .and_then(|v| v.as_string());
    matches!((page_build(), bundle), (Some(page), Some(bundle)) if page != bundle)
}
