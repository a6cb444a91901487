//! The 4-24-48-2 ReLU MLP against PyTorch 2.15 in float64 (tests/fixtures/mlp_adam_mse.json):
//! outputs, MSE loss, gradients, and the parameters after each of three Adam steps (lr 0.01).
//! The same tests run in the browser (`wasm-pack test`), where the kernels compute in wasm
//! SIMD lanes.

use icepole::nn::{Adam, AdamConfig, Linear, Matrix, Mlp, Tape};
use serde_json::Value;

#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn fixture() -> Value {
    serde_json::from_str(include_str!("fixtures/mlp_adam_mse.json")).unwrap()
}

/// The fixture's closed-form weights: w[L][i][j] = 0.5 sin(1.3i + 0.7j + L)/√in, b[L][i] = 0.1 cos(0.9i + L).
fn fixture_net(sizes: &[usize]) -> Mlp {
    let layers = sizes
        .windows(2)
        .enumerate()
        .map(|(l, w)| {
            let (inputs, outputs, l) = (w[0], w[1], l as f64);
            let weight = Matrix::from_fn(outputs, inputs, |i, j| {
                0.5 * (1.3 * i as f64 + 0.7 * j as f64 + l).sin() / (inputs as f64).sqrt()
            });
            let bias = Matrix::from_fn(1, outputs, |_, i| 0.1 * (0.9 * i as f64 + l).cos());
            Linear::from_parts(weight, bias).unwrap()
        })
        .collect();
    Mlp::from_layers(layers).unwrap()
}

fn assert_close(got: &[f64], want: &Value, what: &str) {
    let want: Vec<f64> = flatten(want);
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        assert!((g - w).abs() <= 1e-9, "{what}[{i}]: {g} vs PyTorch {w}");
    }
}

fn flatten(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(flatten).collect(),
        other => vec![other.as_f64().unwrap()],
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn forward_loss_gradients_and_three_adam_steps_match_pytorch() {
    let fx = fixture();
    let sizes: Vec<usize> = fx["sizes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    let batch = fx["batch"].as_u64().unwrap() as usize;
    let mut net = fixture_net(&sizes);
    let x = Matrix::from_fn(batch, sizes[0], |b, k| {
        (0.37 * b as f64 + 1.1 * k as f64).sin() * (1.0 + k as f64)
    });
    let y = Matrix::from_fn(batch, sizes[3], |b, q| (0.5 * b as f64 + q as f64).cos());
    let betas = &fx["adam"]["betas"];
    let config = AdamConfig {
        lr: fx["lr"].as_f64().unwrap(),
        beta1: betas[0].as_f64().unwrap(),
        beta2: betas[1].as_f64().unwrap(),
        eps: fx["adam"]["eps"].as_f64().unwrap(),
    };
    let mut adam = Adam::new(config).unwrap();
    let (mut tape, mut params) = (Tape::new(), Vec::new());
    let steps = fx["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 3);
    for (k, step) in steps.iter().enumerate() {
        tape.clear();
        let input = tape.constant(&x);
        let out = net.record(&mut tape, input, &mut params).unwrap();
        let target = tape.constant(&y);
        let loss = tape.mse(out, target).unwrap();
        tape.backward(loss).unwrap();
        assert_close(
            tape.value(out).as_slice(),
            &step["output"],
            &format!("step {k} output"),
        );
        assert_close(
            tape.value(loss).as_slice(),
            &step["loss"],
            &format!("step {k} loss"),
        );
        if let Some(grads) = step.get("grads") {
            for (l, layer) in grads.as_array().unwrap().iter().enumerate() {
                let (w, b) = (params[2 * l], params[2 * l + 1]);
                assert_close(
                    tape.grad(w).unwrap().as_slice(),
                    &layer[0],
                    &format!("grad weight {l}"),
                );
                assert_close(
                    tape.grad(b).unwrap().as_slice(),
                    &layer[1],
                    &format!("grad bias {l}"),
                );
            }
        }
        net.adam_step(&mut adam, &tape, &params).unwrap();
        for (l, layer) in step["params_after"].as_array().unwrap().iter().enumerate() {
            let lin = &net.layers()[l];
            assert_close(
                lin.weight().as_slice(),
                &layer[0],
                &format!("step {k} weight {l}"),
            );
            assert_close(
                lin.bias().as_slice(),
                &layer[1],
                &format!("step {k} bias {l}"),
            );
        }
    }
    assert_eq!(adam.steps(), 3);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn the_fixture_is_not_trivially_satisfied() {
    // Guards the test above: a wrong eps placement or bias correction moves the first step's
    // parameters by far more than 1e-9.
    let fx = fixture();
    let before = fixture_net(&[4, 24, 48, 2]);
    let after = flatten(&fx["steps"][0]["params_after"][0][0]);
    let moved = before.layers()[0]
        .weight()
        .as_slice()
        .iter()
        .zip(&after)
        .filter(|(a, b)| (*a - *b).abs() > 1e-4)
        .count();
    assert!(moved > 50, "only {moved} weights moved in step 1");
}
