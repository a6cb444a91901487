//! The few browser services the app needs, each a thin wrapper: the URL query, the browser's
//! randomness for fresh seeds, `localStorage`, and the reduced-motion preference.
//! Every function fails soft (a private window may refuse storage; the app still runs).

use wasm_bindgen::JsValue;

use crate::url_state::Settings;

fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

/// The current query, decoded into `(name, value)` pairs in order.
pub fn read_query() -> Vec<(String, String)> {
    let search = window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    decode_query(&search)
}

/// Splits and percent-decodes a query string such as `?a=1&map=SF%2CFG`.
pub fn decode_query(search: &str) -> Vec<(String, String)> {
    search
        .trim_start_matches('?')
        .split('&')
        .filter(|part| !part.is_empty())
        .map(|part| {
            let (k, v) = part.split_once('=').unwrap_or((part, ""));
            (decode(k), decode(v))
        })
        .collect()
}

fn decode(s: &str) -> String {
    let plus = s.replace('+', " ");
    js_sys::decode_uri_component(&plus)
        .map(String::from)
        .unwrap_or(plus)
}

/// The query string for `settings` (commas kept readable: they are legal in a query).
pub fn encode_query(settings: &Settings) -> String {
    let parts: Vec<String> = settings
        .to_pairs()
        .into_iter()
        .map(|(k, v)| {
            let enc = String::from(js_sys::encode_uri_component(&v)).replace("%2C", ",");
            format!("{k}={enc}")
        })
        .collect();
    format!("?{}", parts.join("&"))
}

/// Replaces the address bar's query with `settings`, without a new history entry.
pub fn write_query(settings: &Settings) {
    if let Some(w) = window() {
        let url = encode_query(settings);
        if let Ok(h) = w.history() {
            let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&url));
        }
    }
}

/// The page's address without its query, for links and the iframe snippet.
pub fn page_base() -> String {
    window()
        .and_then(|w| {
            let l = w.location();
            Some(format!("{}{}", l.origin().ok()?, l.pathname().ok()?))
        })
        .unwrap_or_default()
}

/// A fresh seed from the browser's cryptographic randomness (a short one, easy to read out).
pub fn fresh_seed() -> u64 {
    u64::from(getrandom::u32().unwrap_or_else(|_| js_sys::Math::random().to_bits() as u32))
}

/// `localStorage[key]`, if storage is available and the key is set.
pub fn load(key: &str) -> Option<String> {
    let storage = window()?.local_storage().ok()??;
    storage.get_item(key).ok()?
}

/// Stores `value` under `key`; `false` if the browser refused (quota, private mode).
pub fn save(key: &str, value: &str) -> bool {
    let storage = window().and_then(|w| w.local_storage().ok().flatten());
    storage.is_some_and(|s| s.set_item(key, value).is_ok())
}

/// Removes `key` from storage.
pub fn forget(key: &str) {
    if let Some(s) = window().and_then(|w| w.local_storage().ok().flatten()) {
        let _ = s.remove_item(key);
    }
}

/// Whether the learner asked the system for less motion.
pub fn prefers_reduced_motion() -> bool {
    window()
        .and_then(|w| {
            w.match_media("(prefers-reduced-motion: reduce)")
                .ok()
                .flatten()
        })
        .is_some_and(|m| m.matches())
}

/// Whether the system's theme is dark (canvas colours follow it).
pub fn prefers_dark() -> bool {
    window()
        .and_then(|w| w.match_media("(prefers-color-scheme: dark)").ok().flatten())
        .is_some_and(|m| m.matches())
}

/// Milliseconds since the page loaded.
pub fn now_ms() -> f64 {
    window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// Offers `href` (a data URL) as a download named `filename`.
pub fn download_url(filename: &str, href: &str) {
    use wasm_bindgen::JsCast;
    let Some(doc) = window().and_then(|w| w.document()) else {
        return;
    };
    let Ok(a) = doc.create_element("a") else {
        return;
    };
    let Ok(a) = a.dyn_into::<web_sys::HtmlAnchorElement>() else {
        return;
    };
    a.set_href(href);
    a.set_download(filename);
    a.click();
}

/// Offers `text` as a download named `filename` of type `mime`.
pub fn download_text(filename: &str, mime: &str, text: &str) {
    let encoded = String::from(js_sys::encode_uri_component(text));
    download_url(filename, &format!("data:{mime};charset=utf-8,{encoded}"));
}

/// Reads the first file the input holds as text and hands it to `done` (or the reason it
/// could not be read).
pub fn read_file_text(
    input: &web_sys::HtmlInputElement,
    done: impl FnOnce(Result<String, String>) + 'static,
) {
    use wasm_bindgen::closure::Closure;
    let Some(file) = input.files().and_then(|f| f.get(0)) else {
        done(Err("no file was chosen".into()));
        return;
    };
    let done = std::rc::Rc::new(std::cell::RefCell::new(Some(done)));
    let (ok, err) = (done.clone(), done);
    let on_text = Closure::once(move |text: JsValue| {
        if let Some(f) = ok.borrow_mut().take() {
            f(text
                .as_string()
                .ok_or_else(|| "the file is not text".to_string()));
        }
    });
    let on_error = Closure::once(move |_: JsValue| {
        if let Some(f) = err.borrow_mut().take() {
            f(Err("the browser could not read the file".into()));
        }
    });
    let _ = file.text().then2(&on_text, &on_error);
    on_text.forget();
    on_error.forget();
}
