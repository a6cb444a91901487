//! Mlp initialisation, inference, target updates, clipping and JSON weights.

use icepole::nn::{Activations, Adam, AdamConfig, Matrix, Mlp, NnError, Tape, clip_grad_norm};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

fn lesson_net(seed: u64) -> Mlp {
    Mlp::new(&[4, 24, 48, 2], &mut Pcg64::seed_from_u64(seed)).unwrap()
}

#[test]
fn init_is_uniform_within_pytorch_bounds() {
    let net = lesson_net(1);
    assert_eq!(net.sizes(), [4, 24, 48, 2]);
    assert_eq!(
        net.parameter_count(),
        4 * 24 + 24 + 24 * 48 + 48 + 48 * 2 + 2
    );
    for layer in net.layers() {
        let bound = 1.0 / (layer.inputs() as f64).sqrt();
        let all: Vec<f64> = layer
            .weight()
            .as_slice()
            .iter()
            .chain(layer.bias().as_slice())
            .copied()
            .collect();
        assert!(all.iter().all(|w| w.abs() <= bound));
        // Spread over the interval, not bunched: the extremes come close to the bounds.
        let max = all.iter().copied().fold(f64::MIN, f64::max);
        let min = all.iter().copied().fold(f64::MAX, f64::min);
        assert!(
            max > 0.7 * bound && min < -0.7 * bound,
            "{min} {max} {bound}"
        );
    }
    assert_ne!(lesson_net(1), lesson_net(2));
    assert_eq!(lesson_net(3), lesson_net(3));
}

#[test]
fn predict_matches_the_tape() {
    let net = lesson_net(4);
    let x = Matrix::from_fn(7, 4, |r, c| (r as f64 * 0.3 - c as f64 * 0.2).sin());
    let mut buffers = Activations::default();
    let fast = net.predict(&x, &mut buffers).unwrap().clone();
    let (mut tape, mut params) = (Tape::new(), Vec::new());
    let input = tape.constant(&x);
    let out = net.record(&mut tape, input, &mut params).unwrap();
    assert_eq!(tape.value(out), &fast);
    assert!(net.predict(&Matrix::zeros(1, 3), &mut buffers).is_err());
}

#[test]
fn soft_and_hard_updates() {
    let source = lesson_net(5);
    let mut target = lesson_net(6);
    let before = target.layers()[1].weight().as_slice()[7];
    target.soft_update_from(&source, 0.25).unwrap();
    let want = 0.25 * source.layers()[1].weight().as_slice()[7] + 0.75 * before;
    assert!((target.layers()[1].weight().as_slice()[7] - want).abs() < 1e-15);
    target.copy_params_from(&source).unwrap();
    assert_eq!(target, source);
    let mut other = Mlp::new(&[4, 8, 2], &mut Pcg64::seed_from_u64(0)).unwrap();
    assert!(other.copy_params_from(&source).is_err());
}

#[test]
fn clipping_scales_to_the_global_norm() {
    let net = lesson_net(7);
    let (mut tape, mut params) = (Tape::new(), Vec::new());
    let input = tape.constant(&Matrix::from_fn(4, 4, |r, c| (r * 4 + c) as f64));
    let out = net.record(&mut tape, input, &mut params).unwrap();
    let target = tape.constant(&Matrix::from_fn(4, 2, |_, _| 100.0));
    let loss = tape.mse(out, target).unwrap();
    tape.backward(loss).unwrap();
    let norm = clip_grad_norm(&mut tape, &params, 1.0).unwrap();
    assert!(norm > 10.0, "{norm}");
    let after: f64 = params
        .iter()
        .map(|&p| {
            tape.grad(p)
                .unwrap()
                .as_slice()
                .iter()
                .map(|g| g * g)
                .sum::<f64>()
        })
        .sum();
    assert!((after.sqrt() - 1.0).abs() < 1e-5, "{}", after.sqrt());
    // Below the limit nothing changes.
    assert!((clip_grad_norm(&mut tape, &params, 10.0).unwrap() - after.sqrt()).abs() < 1e-12);
    assert!(clip_grad_norm(&mut tape, &params, 0.0).is_err());
}

#[test]
fn weights_round_trip_through_json_exactly() {
    let net = lesson_net(8);
    let json = net.to_json();
    assert!(
        json.starts_with(r#"{"sizes":[4,24,48,2],"layers":[{"weight":[["#),
        "{}",
        &json[..60]
    );
    assert_eq!(Mlp::from_json(&json).unwrap(), net);
    let mut other = lesson_net(9);
    other.load_json(&json).unwrap();
    assert_eq!(other, net);
}

#[test]
fn bad_weights_json_is_an_error() {
    let bad = |text: &str| match Mlp::from_json(text) {
        Err(NnError::BadWeights(reason)) => reason,
        other => panic!("{text}: {other:?}"),
    };
    assert!(bad("not json").contains("expected"));
    bad(r#"{"sizes":[2,1],"layers":[]}"#);
    bad(r#"{"sizes":[2,1],"layers":[{"weight":[[1.0]],"bias":[0.0]}]}"#);
    bad(r#"{"sizes":[2,1],"layers":[{"weight":[[1.0,2.0]],"bias":[0.0,1.0]}]}"#);
    bad(r#"{"sizes":[2,1],"layers":[{"weight":[[1.0,2.0]],"bias":[0.0]}],"extra":1}"#);
    bad(r#"{"sizes":[2,1],"layers":[{"weight":[[1e999,2.0]],"bias":[0.0]}]}"#);
    assert!(
        Mlp::from_json(r#"{"sizes":[2,1],"layers":[{"weight":[[1.0,2.0]],"bias":[0.5]}]}"#).is_ok()
    );
    let mut net = lesson_net(10);
    let small = Mlp::from_json(r#"{"sizes":[2,1],"layers":[{"weight":[[1.0,2.0]],"bias":[0.5]}]}"#)
        .unwrap();
    assert!(matches!(
        net.load_json(&small.to_json()),
        Err(NnError::BadWeights(_))
    ));
    assert_eq!(
        net,
        lesson_net(10),
        "a failed load leaves the network as it was"
    );
}

#[test]
fn adam_rejects_bad_hyperparameters_and_non_finite_gradients() {
    assert!(Adam::new(AdamConfig::with_lr(-1.0)).is_err());
    assert!(
        Adam::new(AdamConfig {
            beta1: 1.0,
            ..AdamConfig::default()
        })
        .is_err()
    );
    let mut net = lesson_net(11);
    let mut adam = Adam::new(AdamConfig::default()).unwrap();
    let (mut tape, mut params) = (Tape::new(), Vec::new());
    let input = tape.constant(&Matrix::from_fn(1, 4, |_, _| f64::NAN));
    let out = net.record(&mut tape, input, &mut params).unwrap();
    let target = tape.constant(&Matrix::zeros(1, 2));
    let loss = tape.mse(out, target).unwrap();
    tape.backward(loss).unwrap();
    let before = net.clone();
    assert!(matches!(
        net.adam_step(&mut adam, &tape, &params),
        Err(NnError::NonFinite { .. })
    ));
    assert_eq!(net, before);
    assert_eq!(
        Mlp::new(&[4], &mut Pcg64::seed_from_u64(0)),
        Err(NnError::BadLayerSizes)
    );
    assert_eq!(
        Mlp::new(&[4, 0, 2], &mut Pcg64::seed_from_u64(0)),
        Err(NnError::BadLayerSizes)
    );
}
