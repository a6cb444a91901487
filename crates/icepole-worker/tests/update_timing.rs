//! How long one DQN update and one improved-recipe training step take in a Web Worker, built
//! as the workers' wasm (the second bundle's) is built (opt-level z, the core at 2), to set beside the native criterion
//! figure `nn/update_batch64_reused_tape` (crates/icepole/benches/nn.rs): the same update on
//! the same batches, from the file both include. Runs in a dedicated worker, timed with the
//! worker's `performance.now()`:
//! `CARGO_PROFILE_RELEASE_OPT_LEVEL=z wasm-pack test --headless --chrome --release
//! crates/icepole-worker --test update_timing --config 'profile.release.package.icepole.opt-level=2'`
//! (`scripts/wasm-vs-native.sh` runs it beside the
//! native benchmark, in the same minute). It checks that the updates learn; it does not fail
//! on time.
#![cfg(target_arch = "wasm32")]

use icepole::agents::dqn::{DqnConfig, DqnTrainer};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{console_log, wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_dedicated_worker);

#[path = "../../icepole/benches/common/update_workload.rs"]
mod update_workload;

use update_workload::{BATCHES, UpdateWorkload};

fn now() -> f64 {
    js_sys::global()
        .unchecked_into::<web_sys::WorkerGlobalScope>()
        .performance()
        .map_or(0.0, |p| p.now())
}

/// The smallest and the median of some timings.
fn best_and_median(mut rounds: Vec<f64>) -> (f64, f64) {
    rounds.sort_by(f64::total_cmp);
    (rounds[0], rounds[rounds.len() / 2])
}

#[wasm_bindgen_test]
fn one_batch64_update_in_the_worker() {
    let mut workload = UpdateWorkload::new();
    let mut update = || workload.update();
    let first: f64 = (0..BATCHES).map(|_| update()).sum();
    // Warm up past V8's tier-up to optimised code, as criterion warms up natively.
    for _ in 0..3000 {
        update();
    }
    let n = 1000;
    let rounds: Vec<f64> = (0..7)
        .map(|_| {
            let start = now();
            for _ in 0..n {
                update();
            }
            (now() - start) * 1000.0 / f64::from(n)
        })
        .collect();
    let (best, median) = best_and_median(rounds);
    console_log!(
        "worker: one batch-64 update (4-24-48-2, Huber, Adam): median {median:.1} us, best {best:.1} us (7 rounds of {n})"
    );
    let last: f64 = (0..BATCHES).map(|_| update()).sum();
    assert!(
        last.is_finite() && last < first,
        "the updates should lower the loss over the 16 batches: {first} -> {last}"
    );
}

#[wasm_bindgen_test]
fn one_improved_recipe_training_step_in_the_worker() {
    let mut trainer = DqnTrainer::new(DqnConfig::improved(), Pcg64::seed_from_u64(0)).unwrap();
    // Past the 1,000-step warm-up, every step makes one update.
    trainer.advance(3_000).unwrap();
    let n = 1000;
    let rounds: Vec<f64> = (0..5)
        .map(|_| {
            let start = now();
            let taken = trainer.advance(n).unwrap();
            assert_eq!(taken, n);
            (now() - start) * 1000.0 / taken as f64
        })
        .collect();
    let (best, median) = best_and_median(rounds);
    console_log!(
        "worker: one improved-recipe step (env step + action + one update): median {median:.1} us, best {best:.1} us"
    );
    assert!(trainer.latest_loss().is_some_and(f64::is_finite));
}
