//! Matrix products, forward and backward side by side.
//!
//! `matmul`: C = A·B, so dA += dC·Bᵀ and dB += Aᵀ·dC.
//! `matmul_nt`: C = A·Bᵀ (a layer's `x · Wᵀ` with PyTorch's out x in weights), so dA += dC·B and
//! dB += dCᵀ·A.

use crate::nn::kernels::{
    matmul_nn_acc, matmul_nt, matmul_nt_acc, matmul_nt_transposed, matmul_tn_acc,
};
use crate::nn::{Matrix, NnError};
use alloc::vec::Vec;

/// The shape of A·B.
pub(crate) fn shape(a: &Matrix, b: &Matrix) -> Result<(usize, usize), NnError> {
    if a.cols() != b.rows() {
        return Err(mismatch("matmul", a, b));
    }
    Ok((a.rows(), b.cols()))
}

/// C = A·B into `out`, already at the right shape.
pub(crate) fn forward(a: &Matrix, b: &Matrix, out: &mut Matrix) {
    let (m, k, n) = (a.rows(), a.cols(), b.cols());
    out.as_mut_slice().fill(0.0);
    matmul_nn_acc(a.as_slice(), b.as_slice(), out.as_mut_slice(), m, k, n);
}

/// dA += dC·Bᵀ.
pub(crate) fn backward_left(grad: &Matrix, b: &Matrix, grad_a: &mut Matrix) {
    let (m, n, k) = (grad.rows(), grad.cols(), b.rows());
    matmul_nt_acc(
        grad.as_slice(),
        b.as_slice(),
        grad_a.as_mut_slice(),
        m,
        n,
        k,
    );
}

/// dB += Aᵀ·dC.
pub(crate) fn backward_right(grad: &Matrix, a: &Matrix, grad_b: &mut Matrix) {
    let shape = (a.rows(), a.cols(), grad.cols());
    matmul_tn_acc(a.as_slice(), grad.as_slice(), grad_b.as_mut_slice(), shape);
}

/// The shape of A·Bᵀ.
pub(crate) fn shape_nt(a: &Matrix, b: &Matrix) -> Result<(usize, usize), NnError> {
    if a.cols() != b.cols() {
        return Err(mismatch("matmul_nt", a, b));
    }
    Ok((a.rows(), b.rows()))
}

/// Batches at least this tall go through a transposed copy of B (see `matmul_nt_transposed`).
const TRANSPOSE_FROM_ROWS: usize = 8;

/// C = A·Bᵀ into `out` (overwritten), already at the right shape; `scratch` holds Bᵀ for tall
/// batches.
pub(crate) fn forward_nt(a: &Matrix, b: &Matrix, out: &mut Matrix, scratch: &mut Vec<f64>) {
    let (m, k, n) = (a.rows(), a.cols(), b.rows());
    if m >= TRANSPOSE_FROM_ROWS {
        matmul_nt_transposed(
            a.as_slice(),
            b.as_slice(),
            out.as_mut_slice(),
            (m, k, n),
            scratch,
        );
    } else {
        matmul_nt(a.as_slice(), b.as_slice(), out.as_mut_slice(), m, k, n);
    }
}

/// dA += dC·B.
pub(crate) fn backward_nt_left(grad: &Matrix, b: &Matrix, grad_a: &mut Matrix) {
    let (m, n, k) = (grad.rows(), grad.cols(), b.cols());
    matmul_nn_acc(
        grad.as_slice(),
        b.as_slice(),
        grad_a.as_mut_slice(),
        m,
        n,
        k,
    );
}

/// dB += dCᵀ·A.
pub(crate) fn backward_nt_right(grad: &Matrix, a: &Matrix, grad_b: &mut Matrix) {
    let shape = (grad.rows(), grad.cols(), a.cols());
    matmul_tn_acc(grad.as_slice(), a.as_slice(), grad_b.as_mut_slice(), shape);
}

fn mismatch(op: &'static str, a: &Matrix, b: &Matrix) -> NnError {
    NnError::ShapeMismatch {
        op,
        left: a.shape(),
        right: b.shape(),
    }
}
