//! icepole's browser app: the entry point Trunk builds.
#[cfg(target_arch = "wasm32")]
fn main() {
    icepole_web::app::crash::install();
    icepole_web::app::focus_keeper::keep_focus();
    yew::Renderer::<icepole_web::App>::new().render();
}

/// The app only runs in a browser; natively this binary just says so.
#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("icepole-web runs in the browser: use `trunk serve` (see README.md)");
}
