//! Bias add and ReLU, forward and backward side by side.

use crate::nn::lanes::by_pairs;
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

/// dbias += the column sums of dy, row after row.
pub(crate) fn add_bias_backward_bias(grad: &Matrix, grad_bias: &mut Matrix) {
    let sums = grad_bias.as_mut_slice();
    if sums.is_empty() {
        return;
    }
    for row in grad.as_slice().chunks_exact(sums.len()) {
        by_pairs(sums, row, |s, g| s + g, |s, g| s + g);
    }
}

/// y = max(x, 0); NaN stays NaN, as in PyTorch, so divergence cannot hide behind a ReLU.
pub(crate) fn relu_forward(x: &Matrix, out: &mut Matrix) {
    for (o, &xi) in out.as_mut_slice().iter_mut().zip(x.as_slice()) {
        *o = keep_where(xi, passes_relu(xi));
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
        // Adding +0 where the gradient stops: a gradient (a sum that starts at +0) is unchanged
        // by it.
        *gx += keep_where(*g, passes_relu(xi));
    }
}

/// Whether a ReLU lets `x` (and its gradient) through: above 0, or NaN. (`|`, not `||`, which
/// would branch.)
#[inline(always)]
pub(crate) fn passes_relu(x: f64) -> bool {
    (x > 0.0) | x.is_nan()
}

/// `x` where `keep`, else +0, by masking bits: a ReLU's signs are a coin toss that no branch
/// predictor guesses, and the compiler turns an `if` here into exactly such a branch (measured:
/// a quarter of an update's time went on mispredicted ReLU branches).
#[inline(always)]
pub(crate) fn keep_where(x: f64, keep: bool) -> f64 {
    f64::from_bits(x.to_bits() & u64::from(keep).wrapping_neg())
}
