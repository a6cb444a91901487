//! How long one DQN update takes in the browser, to set beside the native criterion figure
//! `nn/update_batch64_reused_tape` (crates/icepole/benches/nn.rs): the same update on the same
//! batches (batch 64, 4-24-48-2, Huber on the taken action, Adam), timed with `performance.now()` and printed.
//! Run with `--release` for figures that mean anything:
//! `wasm-pack test --headless --chrome --release web --test dqn_update_timing`.
//! It checks that the updates learn (the loss falls); it does not fail on time.
#![cfg(target_arch = "wasm32")]

use icepole::agents::dqn::{DqnConfig, DqnTrainer};
use icepole::nn::{Adam, AdamConfig, Matrix, Mlp, Tape, Var};
use icepole::rng::{Pcg64, random_f64};
use rand_core::SeedableRng;
use wasm_bindgen_test::{console_log, wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

const BATCH: usize = 64;

fn now() -> f64 {
    web_sys::window().unwrap().performance().unwrap().now()
}

/// One batch of states, regression targets and actions.
struct Batch {
    x: Matrix,
    target: Matrix,
    actions: Vec<usize>,
}

/// The native benchmark's 16 batches, drawn the same way from the same seed: random states
/// and moving targets, as in DQN, so that the gradients stay the size they have in training.
fn batches(rng: &mut Pcg64) -> Vec<Batch> {
    let mut uniform = |scale: f64| (random_f64(rng) * 2.0 - 1.0) * scale;
    (0..16)
        .map(|_| Batch {
            x: Matrix::from_fn(BATCH, 4, |_, _| uniform(2.0)),
            target: Matrix::from_fn(BATCH, 1, |_, _| uniform(10.0)),
            actions: (0..BATCH)
                .map(|_| usize::from(uniform(1.0) > 0.0))
                .collect(),
        })
        .collect()
}

#[wasm_bindgen_test]
fn one_batch64_update_in_wasm() {
    let mut rng = Pcg64::seed_from_u64(0);
    let mut net = Mlp::new(&[4, 24, 48, 2], &mut rng).unwrap();
    let mut adam = Adam::new(AdamConfig::with_lr(1e-3)).unwrap();
    let batches = batches(&mut rng);
    let mut next = 0;
    let (mut tape, mut params) = (Tape::new(), Vec::<Var>::new());
    let mut update = || {
        let batch = &batches[next];
        next = (next + 1) % batches.len();
        tape.clear();
        let xv = tape.constant(&batch.x);
        let q = net.record(&mut tape, xv, &mut params).unwrap();
        let q_a = tape.gather(q, &batch.actions).unwrap();
        let y = tape.constant(&batch.target);
        let loss = tape.huber(q_a, y, 1.0).unwrap();
        let value = tape.value(loss).as_slice()[0];
        tape.backward(loss).unwrap();
        net.adam_step(&mut adam, &tape, &params).unwrap();
        value
    };
    let first: f64 = (0..16).map(|_| update()).sum();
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
        "wasm: one batch-64 update (4-24-48-2, Huber, Adam): median {median:.1} us, best {best:.1} us (7 rounds of {n})"
    );
    let last: f64 = (0..16).map(|_| update()).sum();
    assert!(
        last.is_finite() && last < first,
        "the updates should lower the loss over the 16 batches: {first} -> {last}"
    );
}

#[wasm_bindgen_test]
fn one_improved_recipe_training_step_in_wasm() {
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
        "wasm: one improved-recipe step (env step + action + one update): median {median:.1} us, best {best:.1} us"
    );
    assert!(trainer.latest_loss().is_some_and(f64::is_finite));
}

/// The smallest and the median of some timings.
fn best_and_median(mut rounds: Vec<f64>) -> (f64, f64) {
    rounds.sort_by(f64::total_cmp);
    (rounds[0], rounds[rounds.len() / 2])
}
