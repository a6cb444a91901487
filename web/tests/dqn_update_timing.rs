//! How long one DQN update takes in the browser, to set beside the native criterion figure
//! `nn/update_batch64_reused_tape` (crates/icepole/benches/nn.rs): the same update (batch 64,
//! 4-24-48-2, Huber on the taken action, Adam), timed with `performance.now()` and printed.
//! Run with `--release` for figures that mean anything:
//! `wasm-pack test --headless --chrome --release web --test dqn_update_timing`.
//! It checks that the updates learn (the loss falls); it does not fail on time.
#![cfg(target_arch = "wasm32")]

use icepole::agents::dqn::{DqnConfig, DqnTrainer};
use icepole::nn::{Adam, AdamConfig, Matrix, Mlp, Tape, Var};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;
use wasm_bindgen_test::{console_log, wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

const BATCH: usize = 64;

fn now() -> f64 {
    web_sys::window().unwrap().performance().unwrap().now()
}

#[wasm_bindgen_test]
fn one_batch64_update_in_wasm() {
    let mut rng = Pcg64::seed_from_u64(0);
    let mut net = Mlp::new(&[4, 24, 48, 2], &mut rng).unwrap();
    let mut adam = Adam::new(AdamConfig::with_lr(1e-3)).unwrap();
    let x = Matrix::from_fn(BATCH, 4, |r, c| ((r * 4 + c) as f64 * 0.37).sin());
    let target = Matrix::from_fn(BATCH, 1, |r, _| (r as f64 * 0.1).cos());
    let actions: Vec<usize> = (0..BATCH).map(|r| r % 2).collect();
    let (mut tape, mut params) = (Tape::new(), Vec::<Var>::new());
    let mut update = || {
        tape.clear();
        let xv = tape.constant(&x);
        let q = net.record(&mut tape, xv, &mut params).unwrap();
        let q_a = tape.gather(q, &actions).unwrap();
        let y = tape.constant(&target);
        let loss = tape.huber(q_a, y, 1.0).unwrap();
        let value = tape.value(loss).as_slice()[0];
        tape.backward(loss).unwrap();
        net.adam_step(&mut adam, &tape, &params).unwrap();
        value
    };
    let first = update();
    for _ in 0..200 {
        update();
    }
    let n = 2000;
    let start = now();
    let mut last = 0.0;
    for _ in 0..n {
        last = update();
    }
    let per_update_us = (now() - start) * 1000.0 / f64::from(n);
    console_log!(
        "wasm: one batch-64 update (4-24-48-2, Huber, Adam): {per_update_us:.1} us ({n} updates)"
    );
    assert!(
        last.is_finite() && last < first,
        "the updates should lower the loss: {first} -> {last}"
    );
}

#[wasm_bindgen_test]
fn one_improved_recipe_training_step_in_wasm() {
    let mut trainer = DqnTrainer::new(DqnConfig::improved(), Pcg64::seed_from_u64(0)).unwrap();
    // Past the 1,000-step warm-up, every step makes one update.
    trainer.advance(1_200).unwrap();
    let n = 2000;
    let start = now();
    let taken = trainer.advance(n).unwrap();
    let per_step_us = (now() - start) * 1000.0 / taken as f64;
    console_log!(
        "wasm: one improved-recipe step (env step + action + one update): {per_step_us:.1} us"
    );
    assert_eq!(taken, n);
    assert!(trainer.latest_loss().is_some_and(f64::is_finite));
}
