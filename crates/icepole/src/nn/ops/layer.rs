//! A whole fully connected layer as one operation, `y = act(x · Wᵀ + b)`, forward and backward
//! side by side.
//!
//! It computes exactly what `matmul_nt`, `add_bias` and `relu` compute one after another, bit
//! for bit, in fewer passes over the batch and with no nodes in between: a layer's update was
//! spending as long on those passes and on zeroing their gradients as on its products.

use crate::nn::ops::elementwise::{keep_where, passes_relu};
use crate::nn::ops::matmul;
use crate::nn::{Matrix, NnError};
use alloc::vec::Vec;

/// What a layer applies to `x · Wᵀ + b`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Activation {
    /// Nothing: the output layer of a Q-network.
    Identity,
    /// `max(·, 0)`, with NaN kept as NaN.
    Relu,
}

/// The shape of `act(x · Wᵀ + b)` for `w` out x in and `b` 1 x out.
pub(crate) fn shape(x: &Matrix, w: &Matrix, b: &Matrix) -> Result<(usize, usize), NnError> {
    let shape = matmul::shape_nt(x, w)?;
    if b.shape() != (1, w.rows()) {
        return Err(NnError::ShapeMismatch {
            op: "layer bias",
            left: w.shape(),
            right: b.shape(),
        });
    }
    Ok(shape)
}

/// `out = act(x · Wᵀ + b)`, `out` already at the right shape; `scratch` as for
/// [`matmul::forward_nt`].
pub(crate) fn forward(
    x: &Matrix,
    w: &Matrix,
    b: &Matrix,
    activation: Activation,
    out: &mut Matrix,
    scratch: &mut Vec<f64>,
) {
    matmul::forward_nt(x, w, out, scratch);
    let bias = b.as_slice();
    let rows = out.as_mut_slice().chunks_exact_mut(bias.len());
    match activation {
        Activation::Identity => rows.for_each(|row| {
            row.iter_mut().zip(bias).for_each(|(y, b)| *y += b);
        }),
        Activation::Relu => rows.for_each(|row| {
            row.iter_mut().zip(bias).for_each(|(y, b)| {
                let pre = *y + b;
                *y = keep_where(pre, passes_relu(pre));
            });
        }),
    }
}

/// The gradient with respect to `x · Wᵀ + b`, given the output's gradient `grad` and the
/// output `out`: `grad` itself, or after a ReLU the part that passed (where `out` > 0 or NaN,
/// exactly where the input did), written into `masked`.
pub(crate) fn pre_activation_grad<'a>(
    grad: &'a Matrix,
    out: &Matrix,
    activation: Activation,
    masked: &'a mut Matrix,
) -> &'a Matrix {
    match activation {
        Activation::Identity => grad,
        Activation::Relu => {
            masked.reshape_for_overwrite(grad.rows(), grad.cols());
            let it = masked.as_mut_slice().iter_mut().zip(grad.as_slice());
            for ((m, &g), &y) in it.zip(out.as_slice()) {
                *m = keep_where(g, passes_relu(y));
            }
            masked
        }
    }
}

/// dx += dpre · W.
pub(crate) fn backward_x(dpre: &Matrix, w: &Matrix, grad_x: &mut Matrix) {
    matmul::backward_nt_left(dpre, w, grad_x);
}

/// dW += dpreᵀ · x.
pub(crate) fn backward_w(dpre: &Matrix, x: &Matrix, grad_w: &mut Matrix) {
    matmul::backward_nt_right(dpre, x, grad_w);
}

/// db += the column sums of dpre.
pub(crate) fn backward_b(dpre: &Matrix, grad_b: &mut Matrix) {
    super::elementwise::add_bias_backward_bias(dpre, grad_b);
}
