//! The inner loops: matrix products on raw row-major slices.
//!
//! Each loop runs along contiguous memory so the compiler can vectorise it. The dot product
//! keeps four partial sums (a different summation order from a naive loop, well inside 1e-12 of
//! PyTorch's results for these sizes). Zero multipliers are skipped: after a ReLU about half of
//! them are zero, and skipping them changes no result.

/// `a · b` over equal-length slices, with four partial sums.
#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ar, br) = (a4.remainder(), b4.remainder());
    for (x, y) in a4.zip(b4) {
        acc[0] += x[0] * y[0];
        acc[1] += x[1] * y[1];
        acc[2] += x[2] * y[2];
        acc[3] += x[3] * y[3];
    }
    let mut tail = 0.0;
    for (x, y) in ar.iter().zip(br) {
        tail += x * y;
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// `y += s * x` over equal-length slices.
#[inline]
pub(crate) fn axpy(y: &mut [f64], s: f64, x: &[f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += s * xi;
    }
}

/// `c = a · bᵀ`, with `a` m x k, `b` n x k and `c` m x n (a layer's `x · Wᵀ`).
pub(crate) fn matmul_nt(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
    for i in 0..m {
        let a_row = &a[i * k..(i + 1) * k];
        let c_row = &mut c[i * n..(i + 1) * n];
        for (j, cij) in c_row.iter_mut().enumerate() {
            *cij = dot(a_row, &b[j * k..(j + 1) * k]);
        }
    }
}

/// `c = a · bᵀ` as `a · (bᵀ)` through a transposed copy of `b` in `scratch`: the row-by-row
/// form, which skips the zeros a ReLU leaves in `a` (about half of them). Worth the copy of
/// `b` for a batch, not for one row.
pub(crate) fn matmul_nt_transposed(
    a: &[f64],
    b: &[f64],
    c: &mut [f64],
    (m, k, n): (usize, usize, usize),
    scratch: &mut alloc::vec::Vec<f64>,
) {
    scratch.clear();
    scratch.resize(k * n, 0.0);
    for j in 0..n {
        for p in 0..k {
            scratch[p * n + j] = b[j * k + p];
        }
    }
    c.fill(0.0);
    matmul_nn_acc(a, scratch, c, m, k, n);
}

/// `c += a · b`, with `a` m x k, `b` k x n and `c` m x n.
pub(crate) fn matmul_nn_acc(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
    for i in 0..m {
        let c_row = &mut c[i * n..(i + 1) * n];
        for (p, &s) in a[i * k..(i + 1) * k].iter().enumerate() {
            if s != 0.0 {
                axpy(c_row, s, &b[p * n..(p + 1) * n]);
            }
        }
    }
}

/// `c += aᵀ · b`, with `a` m x k, `b` m x n and `c` k x n (a weight gradient `dYᵀ · X`).
pub(crate) fn matmul_tn_acc(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
    for i in 0..m {
        let b_row = &b[i * n..(i + 1) * n];
        for (p, &s) in a[i * k..(i + 1) * k].iter().enumerate() {
            if s != 0.0 {
                axpy(&mut c[p * n..(p + 1) * n], s, b_row);
            }
        }
    }
}

/// `c += a · bᵀ`, with `a` m x k, `b` n x k and `c` m x n.
pub(crate) fn matmul_nt_acc(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
    for i in 0..m {
        let a_row = &a[i * k..(i + 1) * k];
        let c_row = &mut c[i * n..(i + 1) * n];
        for (j, cij) in c_row.iter_mut().enumerate() {
            *cij += dot(a_row, &b[j * k..(j + 1) * k]);
        }
    }
}
