//! The core in a real browser: the same seeds give the same numbers in WebAssembly as natively
//! and as NumPy and Gymnasium do. Run by `wasm-pack test --headless --chrome crates/icepole`.
#![cfg(target_arch = "wasm32")]

use icepole::agents::{NoiseSampler, QLearning, QLearningConfig};
use icepole::env::frozen_lake::FrozenLake;
use icepole::rng::{NumpyZiggurat, Pcg64};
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
        // Exactly, in the browser too: the discount's power is correctly rounded.
        for (ours, theirs) in run.returns().iter().zip(returns) {
            assert_eq!(*ours, theirs, "seed {seed}");
        }
    }
}

#[wasm_bindgen_test]
fn numpy_ziggurat_draws_match_numpy_in_the_browser() {
    let root: Value = serde_json::from_str(include_str!("golden/numpy_generator_normal.json"))
        .expect("golden JSON parses");
    let ziggurat = NumpyZiggurat::new();
    for case in root["cases"].as_array().unwrap() {
        let mut rng = Pcg64::seed_from_u64(case["seed"].as_u64().unwrap());
        let n = case["draws"].as_u64().unwrap();
        // FNV-1a over the draws' bits, as scripts/numpy_normal_golden.py hashes NumPy's.
        let hash = (0..n).fold(0xcbf2_9ce4_8422_2325_u64, |h, _| {
            (h ^ ziggurat.sample(&mut rng).to_bits()).wrapping_mul(0x0000_0100_0000_01b3)
        });
        assert_eq!(
            format!("{hash:016x}"),
            case["fnv1a_bits"].as_str().unwrap(),
            "seed {}",
            case["seed"]
        );
    }
}

#[wasm_bindgen_test]
fn q_learning_with_numpys_ziggurat_matches_gymnasium_in_the_browser() {
    let cases = cases(include_str!("golden/frozenlake_qlearning_generator.json"));
    for case in cases.iter().filter(|case| case["map"] == "4x4") {
        let slippery = case["slippery"].as_bool().unwrap();
        let seed = case["seed"].as_u64().unwrap();
        let env = FrozenLake::four_by_four(slippery).with_time_limit();
        // The lesson's default noise is NumPy's ziggurat, so this is the page's own run.
        let mut run = QLearning::new(env, QLearningConfig::lesson()).unwrap();
        run.run(&mut Pcg64::seed_from_u64(seed));
        assert_eq!(run.env_steps(), case["env_steps"].as_u64().unwrap());
        let q: Vec<f64> = case["q"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|row| row.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
            .collect();
        assert_eq!(run.q_table().values(), q.as_slice(), "seed {seed}");
    }
}
