//! The network on one state, as plain loops: what the page needs for the Q bars, the
//! activations and the greedy policy, without the core's batch kernels (some 12 KB of the
//! page's wasm). The numbers are the core's to the bit: for fewer than 8 rows the core computes
//! each output as one dot product by its dot rule (`icepole::nn`'s reference: product p into
//! partial sum p mod 4 for each whole group of four, the rest into a fifth, added as
//! `(s0 + s1) + (s2 + s3) + rest`), then adds the bias, then (between layers) keeps what is
//! above 0 or NaN. A test holds this to `Mlp::predict`.

use icepole::nn::Mlp;

/// The dot rule.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let whole = a.len() / 4 * 4;
    let mut sums = [0.0; 4];
    for p in 0..whole {
        sums[p % 4] += a[p] * b[p];
    }
    let mut rest = 0.0;
    for p in whole..a.len() {
        rest += a[p] * b[p];
    }
    (sums[0] + sums[1]) + (sums[2] + sums[3]) + rest
}

/// Every layer's output for the input `x` (the hidden layers' after their ReLU), the last
/// layer's (the Q-values) last.
pub fn layer_outputs(net: &Mlp, x: &[f64]) -> Vec<Vec<f64>> {
    let layers = net.layers();
    let mut outputs: Vec<Vec<f64>> = Vec::with_capacity(layers.len());
    for (i, layer) in layers.iter().enumerate() {
        let input = outputs.last().map_or(x, Vec::as_slice);
        let hidden = i + 1 < layers.len();
        let (w, b, k) = (
            layer.weight().as_slice(),
            layer.bias().as_slice(),
            layer.inputs(),
        );
        let out = (0..layer.outputs())
            .map(|j| {
                let y = dot(input, &w[j * k..(j + 1) * k]) + b[j];
                if !hidden || y > 0.0 || y.is_nan() {
                    y
                } else {
                    0.0
                }
            })
            .collect();
        outputs.push(out);
    }
    outputs
}

#[cfg(test)]
mod tests {
    use icepole::nn::{Activations, Matrix};
    use icepole::rng::{Pcg64, random_f64};
    use rand_core::SeedableRng;

    use super::*;

    #[test]
    fn one_state_gives_the_cores_forward_pass_to_the_bit() {
        let mut rng = Pcg64::seed_from_u64(9);
        for sizes in [
            vec![4, 24, 48, 2],
            vec![4, 3, 2],
            vec![4, 2],
            vec![4, 128, 1, 2],
        ] {
            let net = Mlp::new(&sizes, &mut rng).unwrap();
            let mut buffers = Activations::default();
            for _ in 0..300 {
                let x: Vec<f64> = (0..4).map(|_| (random_f64(&mut rng) - 0.5) * 8.0).collect();
                let mine = layer_outputs(&net, &x);
                let input = Matrix::from_vec(1, 4, x).unwrap();
                let theirs = net
                    .predict(&input, &mut buffers)
                    .unwrap()
                    .as_slice()
                    .to_vec();
                let bits = |v: &[f64]| v.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(mine.last().unwrap()), bits(&theirs), "{sizes:?}");
            }
        }
    }

    #[test]
    fn hidden_layers_pass_what_is_above_zero_or_nan() {
        let mut rng = Pcg64::seed_from_u64(0);
        let net = Mlp::new(&[4, 8, 2], &mut rng).unwrap();
        let outputs = layer_outputs(&net, &[f64::NAN, 0.0, 0.0, 0.0]);
        assert!(
            outputs[0].iter().all(|y| y.is_nan()),
            "NaN goes through, as in PyTorch"
        );
        let outputs = layer_outputs(&net, &[1.0, -2.0, 0.5, 3.0]);
        assert!(outputs[0].iter().all(|&y| y >= 0.0));
        assert!(outputs[0].contains(&0.0) && outputs[0].iter().any(|&y| y > 0.0));
    }
}
