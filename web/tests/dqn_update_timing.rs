//! How long one DQN update takes in the browser, to set beside the native criterion figure
//! `nn/update_batch64_reused_tape` (crates/icepole/benches/nn.rs): the same update on the same
//! batches, from the file both include (batch 64, 4-24-48-2, Huber on the taken action, Adam),
//! timed with `performance.now()` and printed.
//! Run with `--release` for figures that mean anything:
//! `wasm-pack test --headless --chrome --release web --test dqn_update_timing`.
//! It checks that the updates learn (the loss falls); it does not fail on time.
//! `scripts/wasm-vs-native.sh` times it and the native benchmark one right after the other, for
//! a ratio of figures from the same minute.
#![cfg(target_arch = "wasm32")]

use icepole::agents::dqn::{DqnConfig, DqnTrainer, TrainSchedule};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;
use wasm_bindgen_test::{console_log, wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

#[path = "../../crates/icepole/benches/common/update_workload.rs"]
mod update_workload;

use update_workload::{BATCHES, UpdateWorkload};

/// Work per timing, divided in a debug build: there the figures mean nothing (the test command
/// builds the core unoptimised for the browser), the test only checks that the updates learn,
/// and a full run blocks the page long enough for the test runner's WebDriver calls to time out.
const WORK_DIVISOR: usize = if cfg!(debug_assertions) { 100 } else { 1 };

fn now() -> f64 {
    web_sys::window().unwrap().performance().unwrap().now()
}

#[wasm_bindgen_test]
fn one_batch64_update_in_wasm() {
    let mut workload = UpdateWorkload::new();
    let mut update = || workload.update();
    let first: f64 = (0..BATCHES).map(|_| update()).sum();
    // Warm up past V8's tier-up to optimised code, as criterion warms up natively.
    for _ in 0..3000 / WORK_DIVISOR {
        update();
    }
    let n = 1000 / WORK_DIVISOR as u32;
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
        "wasm: one batch-64 update (4-24-48-2, Huber, Adam): median {median:.1} us, best {best:.1} us (7 rounds of {n})"
    );
    let last: f64 = (0..BATCHES).map(|_| update()).sum();
    assert!(
        last.is_finite() && last < first,
        "the updates should lower the loss over the 16 batches: {first} -> {last}"
    );
}

#[wasm_bindgen_test]
fn one_improved_recipe_training_step_in_wasm() {
    let mut trainer = DqnTrainer::new(DqnConfig::improved(), Pcg64::seed_from_u64(0)).unwrap();
    // Past the warm-up (`learning_starts`), every step makes one update.
    let warm_up = match DqnConfig::improved().train {
        TrainSchedule::EverySteps {
            learning_starts, ..
        } => learning_starts,
        TrainSchedule::AfterEachEpisode => 0,
    };
    trainer.advance(warm_up + 2_000 / WORK_DIVISOR).unwrap();
    let n = 1000 / WORK_DIVISOR;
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
        "wasm: one improved-recipe step (env step + action + one update): median {median:.1} us, best {best:.1} us"
    );
    assert!(trainer.latest_loss().is_some_and(f64::is_finite));
}

/// The smallest and the median of some timings.
fn best_and_median(mut rounds: Vec<f64>) -> (f64, f64) {
    rounds.sort_by(f64::total_cmp);
    (rounds[0], rounds[rounds.len() / 2])
}
