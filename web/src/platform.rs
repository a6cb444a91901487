//! The browser, once: every call into the DOM or a browser service the app makes goes through
//! one of these thin wrappers, and each fails soft (a private window may refuse storage, a
//! download may be blocked; the app still runs).

pub mod build;
pub mod canvas;
pub mod clock;
pub mod fetch;
pub mod files;
pub mod frame_loop;
pub mod media;
pub mod random;
pub mod resize;
pub mod storage;
pub mod url;
pub mod workers;
