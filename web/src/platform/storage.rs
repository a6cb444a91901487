//! `localStorage`, failing soft: a private window or a full quota only means nothing is kept.
//! Nothing of a learner's is kept unless they asked ([`keeping`]).

/// Set (to "1") while the learner wants their settings and trained runs kept in this browser.
pub const KEEP_KEY: &str = "icepole.keep-settings";

/// Whether the learner asked this browser to keep their settings and trained runs. Off by
/// default: on a shared lab computer the next student starts from the URL and the lesson's
/// defaults, not from the last student's alpha, gamma and Q-table.
pub fn keeping() -> bool {
    load(KEEP_KEY).as_deref() == Some("1")
}

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok()?
}

/// `localStorage[key]`, if storage is available and the key is set.
pub fn load(key: &str) -> Option<String> {
    storage()?.get_item(key).ok()?
}

/// Stores `value` under `key`; `false` if the browser refused (quota, private mode).
pub fn save(key: &str, value: &str) -> bool {
    storage().is_some_and(|s| s.set_item(key, value).is_ok())
}

/// Removes `key` from storage.
pub fn forget(key: &str) {
    if let Some(s) = storage() {
        let _ = s.remove_item(key);
    }
}

fn session() -> Option<web_sys::Storage> {
    web_sys::window()?.session_storage().ok()?
}

/// Whether `key` is set in the tab's `sessionStorage`, which lasts until the tab closes.
pub fn session_flag(key: &str) -> bool {
    session().is_some_and(|s| s.get_item(key).ok().flatten().is_some())
}

/// Sets (to "1") or clears `key` in the tab's `sessionStorage`.
pub fn set_session_flag(key: &str, on: bool) {
    if let Some(s) = session() {
        let _ = if on {
            s.set_item(key, "1")
        } else {
            s.remove_item(key)
        };
    }
}
