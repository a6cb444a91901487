//! Static text files fetched once: lesson prose lives beside the app, not in its wasm, so a
//! learner downloads only the text of the lessons they open. Each file is fetched at most
//! once per page; the answer is kept in memory.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::Response;

thread_local! {
    // A few dozen files at most: a list is smaller code than a map, and as fast.
    static CACHE: RefCell<Vec<(String, String)>> = const { RefCell::new(Vec::new()) };
}

/// The file at `path` (relative to the page) as text, if it has been fetched already.
pub fn cached(path: &str) -> Option<String> {
    CACHE.with(|c| {
        c.borrow()
            .iter()
            .find(|(p, _)| p == path)
            .map(|(_, text)| text.clone())
    })
}

type Done = Rc<RefCell<Option<Box<dyn FnOnce(Result<String, String>)>>>>;

fn finish(done: &Done, result: Result<String, String>) {
    if let Some(f) = done.borrow_mut().take() {
        f(result);
    }
}

/// Fetches the file at `path` (relative to the page) as text and hands it to `done`, or the
/// reason it could not, in words. Promise callbacks rather than futures: the app needs no
/// async executor for this one request.
pub fn text(path: &str, done: impl FnOnce(Result<String, String>) + 'static) {
    text_boxed(path, Box::new(done));
}

/// [`text`]'s work, one copy for every caller: a generic body would be copied into the bundle
/// once for each closure handed to it.
fn text_boxed(path: &str, done: Box<dyn FnOnce(Result<String, String>)>) {
    if let Some(text) = cached(path) {
        done(Ok(text));
        return;
    }
    let Some(window) = web_sys::window() else {
        done(Err("there is no window".into()));
        return;
    };
    let done: Done = Rc::new(RefCell::new(Some(done)));
    let key = path.to_string();
    let (on_text_done, on_response_done, on_error_done) = (done.clone(), done.clone(), done);
    let on_text = Closure::once(move |text: JsValue| match text.as_string() {
        Some(text) => {
            CACHE.with(|c| c.borrow_mut().push((key, text.clone())));
            finish(&on_text_done, Ok(text));
        }
        None => finish(&on_text_done, Err("the answer has no text".into())),
    });
    let on_response = Closure::once(move |response: JsValue| {
        let Ok(response) = response.dyn_into::<Response>() else {
            finish(
                &on_response_done,
                Err("the answer was not a response".into()),
            );
            return;
        };
        if !response.ok() {
            let why = format!("the server answered {}", response.status());
            finish(&on_response_done, Err(why));
            return;
        }
        match response.text() {
            Ok(promise) => {
                let _ = promise.then(&on_text);
            }
            Err(_) => finish(&on_response_done, Err("the answer has no text".into())),
        }
        // Runs once, when the text arrives; it must outlive this callback.
        on_text.forget();
    });
    let on_error = Closure::once(move |_: JsValue| {
        finish(&on_error_done, Err("the network request failed".into()));
    });
    let _ = window.fetch_with_str(path).then2(&on_response, &on_error);
    // Each runs at most once, when the request settles; they must outlive this call.
    on_response.forget();
    on_error.forget();
}
