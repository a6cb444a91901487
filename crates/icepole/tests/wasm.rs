//! The core in a real browser: the same seeds give the same numbers in WebAssembly as natively
//! and as NumPy and Gymnasium do. Run by `wasm-pack test --headless --chrome crates/icepole`.
#![cfg(target_arch = "wasm32")]

use icepole::agents::{NoiseSampler, QLearning, QLearningConfig};
use icepole::env::frozen_lake::FrozenLake;
use icepole::rng::Pcg64;
use rand_core::{Rng, SeedableRng};
use serde_json::Value;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

fn cases(text: &str) -> Vec<Value> {
    let root: Value = serde_json::from_str(text).expect("golden JSON parses");
    root["cases"].as_array().expect("cases").clone()
}

#[wasm_bindgen_test]
fn pcg64_draws_match_numpy_in_the_browser() {
    let cases = cases(include_str!("golden/numpy_pcg64.json"));
    assert!(!cases.is_empty());
    for case in cases {
        let mut rng = Pcg64::seed_from_u64(case["seed"].as_u64().unwrap());
        let ours: Vec<u64> = (0..8).map(|_| rng.next_u64()).collect();
        let numpy: Vec<u64> = case["raw"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap())
            .collect();
        assert_eq!(ours, numpy, "seed {}", case["seed"]);
    }
}

#[wasm_bindgen_test]
fn q_learning_runs_match_gymnasium_in_the_browser() {
    let cases = cases(include_str!("golden/frozenlake_qlearning.json"));
    assert!(!cases.is_empty());
    for case in cases {
        let slippery = case["slippery"].as_bool().unwrap();
        let seed = case["seed"].as_u64().unwrap();
        let env = FrozenLake::four_by_four(slippery).with_time_limit();
        // The polar sampler draws NumPy's legacy `randn` numbers, so the run is Python's own.
        let config = QLearningConfig {
            noise_sampler: NoiseSampler::LegacyPolar,
            ..QLearningConfig::lesson()
        };
        let mut run = QLearning::new(env, config).unwrap();
        run.run(&mut Pcg64::seed_from_u64(seed));
        assert_eq!(run.env_steps(), case["env_steps"].as_u64().unwrap());
        let returns: Vec<f64> = case["returns"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert_eq!(run.returns().len(), returns.len());
        for (ours, theirs) in run.returns().iter().zip(returns) {
            assert!(
                (ours - theirs).abs() <= 1e-15,
                "seed {seed}: {ours} vs {theirs}"
            );
        }
    }
}
