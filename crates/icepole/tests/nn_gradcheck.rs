//! Every tape operation's backward pass against central finite differences of its forward pass.

use icepole::nn::{Activation, Matrix, NnError, Tape, Var};

/// A reproducible matrix with entries spread over roughly ±2, none exactly 0.
fn matrix(rows: usize, cols: usize, seed: f64) -> Matrix {
    Matrix::from_fn(rows, cols, |r, c| {
        2.0 * (seed + 1.7 * r as f64 + 0.61 * c as f64).sin() + 0.013
    })
}

/// Checks d f / d inputs[k] for every k against central differences. `f` records a scalar loss
/// from the input nodes.
fn check(inputs: &[Matrix], f: impl Fn(&mut Tape, &[Var]) -> Result<Var, NnError>) {
    let eval = |mats: &[Matrix]| -> f64 {
        let mut tape = Tape::new();
        let vars: Vec<Var> = mats.iter().map(|m| tape.parameter(m)).collect();
        let loss = f(&mut tape, &vars).unwrap();
        tape.value(loss).as_slice()[0]
    };
    let mut tape = Tape::new();
    let vars: Vec<Var> = inputs.iter().map(|m| tape.parameter(m)).collect();
    let loss = f(&mut tape, &vars).unwrap();
    tape.backward(loss).unwrap();
    let h = 1e-6;
    let mut nonzero = 0;
    for (k, var) in vars.iter().enumerate() {
        let analytic = tape.grad(*var).unwrap().as_slice().to_vec();
        for (e, &a) in analytic.iter().enumerate() {
            let mut plus = inputs.to_vec();
            plus[k].as_mut_slice()[e] += h;
            let mut minus = inputs.to_vec();
            minus[k].as_mut_slice()[e] -= h;
            let numeric = (eval(&plus) - eval(&minus)) / (2.0 * h);
            let scale = a.abs().max(numeric.abs()).max(1e-3);
            assert!(
                (a - numeric).abs() / scale < 1e-6,
                "input {k}[{e}]: analytic {a} vs numeric {numeric}"
            );
            nonzero += usize::from(a != 0.0);
        }
    }
    assert!(
        nonzero > 0,
        "every gradient was zero: the check proves nothing"
    );
}

#[test]
fn matmul() {
    let t = matrix(3, 2, 9.0);
    check(&[matrix(3, 4, 0.1), matrix(4, 2, 0.7)], |tape, v| {
        let y = tape.matmul(v[0], v[1])?;
        let t = tape.constant(&t);
        tape.mse(y, t)
    });
}

#[test]
fn matmul_nt() {
    let t = matrix(3, 5, 2.0);
    check(&[matrix(3, 4, 0.3), matrix(5, 4, 1.1)], |tape, v| {
        let y = tape.matmul_nt(v[0], v[1])?;
        let t = tape.constant(&t);
        tape.mse(y, t)
    });
}

#[test]
fn matmul_with_itself_accumulates_both_gradients() {
    check(&[matrix(3, 3, 0.5)], |tape, v| {
        let y = tape.matmul(v[0], v[0])?;
        tape.mean(y)
    });
}

#[test]
fn add_bias() {
    let t = matrix(4, 3, 5.0);
    check(&[matrix(4, 3, 0.2), matrix(1, 3, 3.0)], |tape, v| {
        let y = tape.add_bias(v[0], v[1])?;
        let t = tape.constant(&t);
        tape.mse(y, t)
    });
}

#[test]
fn relu() {
    let t = matrix(4, 5, 1.0);
    check(&[matrix(4, 5, 0.4)], |tape, v| {
        let y = tape.relu(v[0])?;
        let t = tape.constant(&t);
        tape.mse(y, t)
    });
}

#[test]
fn layer_with_and_without_relu() {
    for activation in [Activation::Identity, Activation::Relu] {
        let t = matrix(3, 5, 4.0);
        check(
            &[matrix(3, 4, 0.3), matrix(5, 4, 1.1), matrix(1, 5, 2.5)],
            |tape, v| {
                let y = tape.layer(v[0], v[1], v[2], activation)?;
                let t = tape.constant(&t);
                tape.mse(y, t)
            },
        );
    }
}

/// The layer op promises the numbers of matmul_nt, add_bias and relu in turn, to the bit: the
/// values and all three gradients, at the Q-network's batch size, with about half the ReLU
/// inputs negative.
#[test]
fn layer_is_its_three_ops_bit_for_bit() {
    let (x, w, b) = (matrix(64, 24, 0.7), matrix(48, 24, 1.9), matrix(1, 48, 0.2));
    let t = matrix(64, 48, 3.1);
    let run = |fused: bool| {
        let mut tape = Tape::new();
        let vars = [&x, &w, &b].map(|m| tape.parameter(m));
        let y = if fused {
            tape.layer(vars[0], vars[1], vars[2], Activation::Relu)
        } else {
            let y = tape.matmul_nt(vars[0], vars[1]).unwrap();
            let y = tape.add_bias(y, vars[2]).unwrap();
            tape.relu(y)
        }
        .unwrap();
        let t = tape.constant(&t);
        let loss = tape.huber(y, t, 1.0).unwrap();
        tape.backward(loss).unwrap();
        let bits = |m: &Matrix| m.as_slice().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        let grads = vars.map(|v| bits(tape.grad(v).unwrap()));
        (bits(tape.value(y)), grads)
    };
    let (fused, separate) = (run(true), run(false));
    let zeros = fused.0.iter().filter(|&&v| v == 0).count();
    assert!(
        zeros > 64 * 48 / 4,
        "too few ReLU zeros ({zeros}) to test the mask"
    );
    assert_eq!(fused, separate);
}

#[test]
fn gather() {
    let t = matrix(5, 1, 4.0);
    check(&[matrix(5, 3, 0.8)], |tape, v| {
        let y = tape.gather(v[0], &[0, 2, 1, 1, 0])?;
        let t = tape.constant(&t);
        tape.mse(y, t)
    });
}

#[test]
fn mean() {
    check(&[matrix(3, 4, 0.9)], |tape, v| {
        let y = tape.relu(v[0])?;
        tape.mean(y)
    });
}

#[test]
fn mse_into_both_operands() {
    check(&[matrix(4, 2, 0.1), matrix(4, 2, 2.5)], |tape, v| {
        tape.mse(v[0], v[1])
    });
}

#[test]
fn huber_on_both_sides_of_delta() {
    // Differences range over about ±4, so both the quadratic and the linear part are used.
    check(&[matrix(6, 2, 0.1), matrix(6, 2, 2.5)], |tape, v| {
        tape.huber(v[0], v[1], 1.0)
    });
    check(&[matrix(6, 2, 0.3), matrix(6, 2, 1.5)], |tape, v| {
        tape.huber(v[0], v[1], 0.5)
    });
}

#[test]
fn huber_and_mse_values_match_their_formulas() {
    let mut tape = Tape::new();
    let p = tape
        .constant_from_slice(1, 4, &[0.0, 0.5, 3.0, -2.0])
        .unwrap();
    let t = tape
        .constant_from_slice(1, 4, &[0.0, 0.0, 0.0, 0.0])
        .unwrap();
    let h = tape.huber(p, t, 1.0).unwrap();
    let m = tape.mse(p, t).unwrap();
    // h: 0, 0.125, 2.5, 1.5 -> mean 1.03125; mse: (0 + 0.25 + 9 + 4) / 4.
    assert_eq!(tape.value(h).as_slice(), [1.03125]);
    assert_eq!(tape.value(m).as_slice(), [3.3125]);
}

#[test]
fn a_whole_mlp_graph() {
    let t = matrix(5, 2, 3.3);
    check(
        &[
            matrix(5, 4, 0.1),
            matrix(6, 4, 0.2),
            matrix(1, 6, 0.3),
            matrix(2, 6, 0.4),
            matrix(1, 2, 0.5),
        ],
        |tape, v| {
            let h = tape.matmul_nt(v[0], v[1])?;
            let h = tape.add_bias(h, v[2])?;
            let h = tape.relu(h)?;
            let q = tape.matmul_nt(h, v[3])?;
            let q = tape.add_bias(q, v[4])?;
            let g = tape.gather(q, &[1, 0, 0, 1, 1])?;
            let t = tape.constant(&t);
            let tg = tape.gather(t, &[0, 0, 1, 1, 0])?;
            tape.huber(g, tg, 1.0)
        },
    );
}

#[test]
fn bad_shapes_and_stale_variables_are_errors() {
    let mut tape = Tape::new();
    let a = tape.parameter(&Matrix::zeros(2, 3));
    let b = tape.parameter(&Matrix::zeros(2, 3));
    assert!(matches!(
        tape.matmul(a, b),
        Err(NnError::ShapeMismatch { op: "matmul", .. })
    ));
    assert!(tape.matmul_nt(a, b).is_ok());
    assert!(matches!(
        tape.add_bias(a, b),
        Err(NnError::ShapeMismatch { .. })
    ));
    assert!(matches!(
        tape.gather(a, &[0, 3]),
        Err(NnError::IndexOutOfRange {
            row: 1,
            index: 3,
            cols: 3
        })
    ));
    assert!(matches!(
        tape.gather(a, &[0]),
        Err(NnError::ShapeMismatch { .. })
    ));
    assert!(tape.huber(a, b, 0.0).is_err());
    assert!(matches!(
        tape.layer(a, b, b, Activation::Relu),
        Err(NnError::ShapeMismatch {
            op: "layer bias",
            ..
        })
    ));
    assert!(matches!(
        tape.backward(a),
        Err(NnError::ShapeMismatch { op: "backward", .. })
    ));
    assert!(tape.constant_from_slice(2, 2, &[1.0]).is_err());
    tape.clear();
    let c = tape.parameter(&Matrix::zeros(1, 1));
    assert!(matches!(
        tape.relu(b),
        Err(NnError::UnknownVar { index: 1, len: 1 })
    ));
    assert!(tape.mean(c).is_ok());
}
