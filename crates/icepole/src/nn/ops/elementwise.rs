//! Bias add and ReLU, forward and backward side by side.

use crate::nn::{Matrix, NnError};

/// The shape of `x + bias`, where `bias` is one row broadcast over the rows of `x`.
pub(crate) fn bias_shape(x: &Matrix, bias: &Matrix) -> Result<(usize, usize), NnError> {
    if bias.rows() != 1 || bias.cols() != x.cols() {
        return Err(NnError::ShapeMismatch {
            op: "add_bias",
            left: x.shape(),
            right: bias.shape(),
        });
    }
    Ok(x.shape())
}

/// y = x + bias (broadcast over rows).
pub(crate) fn add_bias_forward(x: &Matrix, bias: &Matrix, out: &mut Matrix) {
    let b = bias.as_slice();
    for r in 0..x.rows() {
        for ((o, xi), bi) in out.row_mut(r).iter_mut().zip(x.row(r)).zip(b) {
            *o = xi + bi;
        }
    }
}

/// dx += dy.
pub(crate) fn add_bias_backward_x(grad: &Matrix, grad_x: &mut Matrix) {
    for (gx, g) in grad_x.as_mut_slice().iter_mut().zip(grad.as_slice()) {
        *gx += g;
    }
}

/// dbias += the column sums of dy.
pub(crate) fn add_bias_backward_bias(grad: &Matrix, grad_bias: &mut Matrix) {
    let gb = grad_bias.as_mut_slice();
    for r in 0..grad.rows() {
        for (b, g) in gb.iter_mut().zip(grad.row(r)) {
            *b += g;
        }
    }
}

/// y = max(x, 0); NaN stays NaN, as in PyTorch, so divergence cannot hide behind a ReLU.
pub(crate) fn relu_forward(x: &Matrix, out: &mut Matrix) {
    for (o, &xi) in out.as_mut_slice().iter_mut().zip(x.as_slice()) {
        *o = if xi <= 0.0 { 0.0 } else { xi };
    }
}

/// dx += dy except where x <= 0 (PyTorch's convention: no gradient at exactly 0).
pub(crate) fn relu_backward(x: &Matrix, grad: &Matrix, grad_x: &mut Matrix) {
    let it = grad_x
        .as_mut_slice()
        .iter_mut()
        .zip(grad.as_slice())
        .zip(x.as_slice());
    for ((gx, g), &xi) in it {
        // Adding 0 rather than branching: a ReLU's signs are a coin toss no branch predictor
        // guesses, and a gradient (a sum that starts at +0) is unchanged by adding +0.
        *gx += if xi > 0.0 || xi.is_nan() { *g } else { 0.0 };
    }
}
