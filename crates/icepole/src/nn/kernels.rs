//! The inner loops: matrix products on raw row-major slices.
//!
//! The batch products (`matmul_nn_acc`, `matmul_tn_acc`, `matmul_nt_transposed`) fix one rule:
//! every output element is its starting value plus its products added one at a time in index
//! order, each product rounded before it is added (Rust never fuses a multiply and an add on
//! its own). The loops are free to block rows and columns however runs fastest, because the
//! rule fixes every bit of the result: the SIMD width of the machine (SSE2, AVX, AVX-512, wasm's
//! simd128) cannot change it, so a seed trains the same network natively and in the browser.
//!
//! Zero multipliers are skipped where that pays (after a ReLU half or more of them are zero),
//! and computed like any other where it does not. Either way the result is the same: a sum that
//! starts at +0 can never become -0, so adding a ±0 product leaves it as it was. (Only a 0 times
//! an infinite weight would differ, NaN against skipped, and training has failed by then.)
//!
//! The dot product behind `matmul_nt` (single states, for acting) keeps four partial sums, a
//! different order from the batch rule, well inside 1e-12 of PyTorch's results at these sizes.

use super::lanes::{F64x2, by_pairs};
use alloc::vec::Vec;

#[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")))]
mod avx512;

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

/// `c = a · bᵀ`, with `a` m x k, `b` n x k and `c` m x n (a layer's `x · Wᵀ`), one dot product
/// per element: the cheapest form for a single row.
pub(crate) fn matmul_nt(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
    for i in 0..m {
        let a_row = &a[i * k..(i + 1) * k];
        let c_row = &mut c[i * n..(i + 1) * n];
        for (j, cij) in c_row.iter_mut().enumerate() {
            *cij = dot(a_row, &b[j * k..(j + 1) * k]);
        }
    }
}

/// `c = a · bᵀ` as `a · (bᵀ)` through a transposed copy of `b` in `scratch`, by the batch rule.
/// Worth the copy of `b` for a batch, not for one row.
pub(crate) fn matmul_nt_transposed(
    a: &[f64],
    b: &[f64],
    c: &mut [f64],
    (m, k, n): (usize, usize, usize),
    scratch: &mut Vec<f64>,
) {
    transpose_into(b, n, k, scratch);
    c.fill(0.0);
    matmul_nn_acc(a, scratch, c, m, k, n);
}

/// `c = act(a · bᵀ + bias)` (a layer's output, `b` its n x k weights) in one pass, where a
/// kernel for that exists on this processor (AVX-512, for k <= 64 and n > 4, with at least 8
/// rows; two outputs, as a Q-network's last layer has, run faster in steps); `relu` picks the
/// activation. Otherwise it returns false and leaves `c` as it was,
/// for the caller to compute in steps. The bits are those of the steps either way.
pub(crate) fn try_layer(
    a: &[f64],
    b: &[f64],
    bias: &[f64],
    relu: bool,
    c: &mut [f64],
    (m, k, n): (usize, usize, usize),
    scratch: &mut Vec<f64>,
) -> bool {
    #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")))]
    if m >= 8 && k <= 64 && n > 4 && std::is_x86_feature_detected!("avx512f") {
        transpose_into(b, n, k, scratch);
        x86::layer_avx512(a, scratch, (bias, relu), c, (m, k, n));
        return true;
    }
    let _ = (a, b, bias, relu, c, (m, k, n), scratch);
    false
}

/// A layer's gradient before its activation from the output's gradient `g` and the output `y`
/// (m x n): `masked` = g where y passed the ReLU (or all of g, if `!relu`), and `bias_grad` +=
/// the column sums of `masked`, in one pass, where a kernel for that exists on this processor
/// (AVX-512, n a multiple of 8). Otherwise it returns false and writes nothing.
pub(crate) fn try_pre_activation_grads(
    (g, y): (&[f64], &[f64]),
    relu: bool,
    masked: &mut [f64],
    bias_grad: Option<&mut [f64]>,
    (m, n): (usize, usize),
) -> bool {
    #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")))]
    if n % 8 == 0 && std::is_x86_feature_detected!("avx512f") {
        x86::pre_activation_grads_avx512((g, y), relu, masked, bias_grad, (m, n));
        return true;
    }
    let _ = ((g, y), relu, masked, bias_grad, (m, n));
    false
}

/// A layer's input and weight gradients, `grad_x += dz · w` and `grad_w += dzᵀ · x` (`dz` m x
/// n, `w` n x k, `x` m x k), computed together where that pays (at least 8 rows and k > 4;
/// on x86-64 only with AVX-512, for n <= 64 and k <= 24): the same bits as the two products
/// one after the other. Otherwise it returns false and writes nothing.
pub(crate) fn try_layer_grads(
    dz: &[f64],
    (w, x): (&[f64], &[f64]),
    (grad_x, grad_w): (&mut [f64], &mut [f64]),
    (m, n, k): (usize, usize, usize),
) -> bool {
    if m < 8 || k <= 4 {
        return false;
    }
    #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")))]
    {
        if n <= 64 && k <= 24 && std::is_x86_feature_detected!("avx512f") {
            x86::layer_grads_avx512(dz, (w, x), (grad_x, grad_w), (m, n, k));
            return true;
        }
        // The AVX and SSE2 loops, tuned one product at a time, stay as they are.
        let _ = (dz, (w, x), (grad_x, grad_w));
        false
    }
    #[cfg(not(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx"))))]
    {
        layer_grads_blocked::<WIDEST_PAIRS>(dz, (w, x), (grad_x, grad_w), (m, n, k));
        true
    }
}

/// [`try_layer_grads`] in two lanes (wasm's simd128 among them): each row's nonzero entries of
/// `dz` are gathered once, for the row's input gradient (as [`matmul_nn_acc`] adds them) and
/// for the rows of `grad_w` they touch, into which the row of `x` is added. That reads `dz`
/// by rows, where [`matmul_tn_acc`] gathers its columns.
// On x86-64 with std only the tests call it (the processor there gets its own kernels).
#[cfg_attr(
    all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")),
    allow(dead_code)
)]
#[inline(always)]
fn layer_grads_blocked<const WIDEST: usize>(
    dz: &[f64],
    (w, x): (&[f64], &[f64]),
    (grad_x, grad_w): (&mut [f64], &mut [f64]),
    (m, n, k): (usize, usize, usize),
) {
    let (dz, w, x) = (&dz[..m * n], &w[..n * k], &x[..m * k]);
    let (grad_x, grad_w) = (&mut grad_x[..m * k], &mut grad_w[..n * k]);
    if n == 0 || k == 0 {
        return;
    }
    let mut terms = [(0.0, 0); GATHER];
    let rows = dz.chunks_exact(n).zip(x.chunks_exact(k));
    for ((dz_row, x_row), grad_x_row) in rows.zip(grad_x.chunks_exact_mut(k)) {
        for (chunk, part) in dz_row.chunks(GATHER).enumerate() {
            let terms = gather_nonzero(part, chunk * GATHER, k, &mut terms);
            accumulate_row::<WIDEST>(terms, w, grad_x_row);
            for &(s, offset) in terms {
                let pair = F64x2::splat(s);
                let (add_pair, add_one) = (|g: F64x2, x| g.add_product(pair, x), |g, x| g + s * x);
                by_pairs(&mut grad_w[offset..offset + k], x_row, add_pair, add_one);
            }
        }
    }
}

/// `c += aᵀ · b`, with `a` m x k, `b` m x n and `c` k x n (a weight gradient `dYᵀ · X`), by the
/// batch rule. Row p of `c` gathers the nonzero entries of column p of `a` where they lie, so
/// `a` needs no transposed copy.
pub(crate) fn matmul_tn_acc(a: &[f64], b: &[f64], c: &mut [f64], (m, k, n): (usize, usize, usize)) {
    #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")))]
    if std::is_x86_feature_detected!("avx512f") {
        return x86::matmul_tn_acc_avx512(a, b, c, (m, k, n));
    } else if std::is_x86_feature_detected!("avx") {
        return x86::matmul_tn_acc_avx(a, b, c, (m, k, n));
    }
    matmul_tn_acc_blocked::<WIDEST_PAIRS>(a, b, c, (m, k, n));
}

/// [`matmul_tn_acc`] with column blocks of up to `WIDEST` pairs, all inlined (as
/// [`matmul_nn_acc_blocked`]).
#[inline(always)]
fn matmul_tn_acc_blocked<const WIDEST: usize>(
    a: &[f64],
    b: &[f64],
    c: &mut [f64],
    (m, k, n): (usize, usize, usize),
) {
    let (a, b, c) = (&a[..m * k], &b[..m * n], &mut c[..k * n]);
    if m == 0 || n == 0 {
        return;
    }
    let mut terms = [(0.0, 0); GATHER];
    for (p, c_row) in c.chunks_exact_mut(n).enumerate() {
        for (chunk, a_rows) in a.chunks(GATHER * k).enumerate() {
            let mut len = 0;
            for (q, a_row) in a_rows.chunks_exact(k).enumerate() {
                let s = a_row[p];
                terms[len] = (s, (chunk * GATHER + q) * n);
                len += usize::from(s != 0.0);
            }
            accumulate_row::<WIDEST>(&terms[..len], b, c_row);
        }
    }
}

/// `c += a · bᵀ`, with `a` m x k, `b` n x k and `c` m x n, one dot product per element.
pub(crate) fn matmul_nt_acc(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
    for i in 0..m {
        let a_row = &a[i * k..(i + 1) * k];
        let c_row = &mut c[i * n..(i + 1) * n];
        for (j, cij) in c_row.iter_mut().enumerate() {
            *cij += dot(a_row, &b[j * k..(j + 1) * k]);
        }
    }
}

/// `c += a · b`, with `a` m x k, `b` k x n and `c` m x n, by the batch rule.
///
/// Wide outputs go a row at a time: the row's nonzero multipliers are gathered once, then each
/// block of columns stays in registers while they are added in. Outputs two or four columns
/// wide (the Q-values, a 4-input layer's weight gradient) go several rows at a time instead, so
/// that the additions of different rows overlap rather than wait on each other.
///
/// On an x86-64 processor with AVX or AVX-512 (checked at run time, when `std` is on) the loops
/// run compiled for it, the same bits faster (see [`x86`]).
pub(crate) fn matmul_nn_acc(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
    #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")))]
    if std::is_x86_feature_detected!("avx512f") {
        return x86::matmul_nn_acc_avx512(a, b, c, m, k, n);
    } else if std::is_x86_feature_detected!("avx") {
        return x86::matmul_nn_acc_avx(a, b, c, m, k, n);
    }
    matmul_nn_acc_blocked::<WIDEST_PAIRS>(a, b, c, m, k, n);
}

/// The kernels compiled for AVX or AVX-512, for [`matmul_nn_acc`] and [`matmul_tn_acc`] to call
/// when the processor has them.
#[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")))]
mod x86 {
    use super::{Multipliers, dense};

    /// [`super::matmul_nn_acc`] with AVX's sixteen four-lane registers: 48-column blocks.
    #[allow(unsafe_code)]
    pub(super) fn matmul_nn_acc_avx(
        a: &[f64],
        b: &[f64],
        c: &mut [f64],
        m: usize,
        k: usize,
        n: usize,
    ) {
        #[target_feature(enable = "avx")]
        fn compiled(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
            super::matmul_nn_acc_blocked::<24>(a, b, c, m, k, n);
        }
        // SAFETY: only called once `is_x86_feature_detected!("avx")` has said yes.
        unsafe { compiled(a, b, c, m, k, n) }
    }

    /// [`super::matmul_tn_acc`] with AVX's registers, as above.
    #[allow(unsafe_code)]
    pub(super) fn matmul_tn_acc_avx(
        a: &[f64],
        b: &[f64],
        c: &mut [f64],
        shape: (usize, usize, usize),
    ) {
        #[target_feature(enable = "avx")]
        fn compiled(a: &[f64], b: &[f64], c: &mut [f64], shape: (usize, usize, usize)) {
            super::matmul_tn_acc_blocked::<24>(a, b, c, shape);
        }
        // SAFETY: only called once `is_x86_feature_detected!("avx")` has said yes.
        unsafe { compiled(a, b, c, shape) }
    }

    /// [`super::matmul_nn_acc`] with AVX-512's thirty-two eight-lane registers. Where a row has
    /// at most four multipliers or four columns (a 4-input layer, the two Q-values and their
    /// gradients), gathering its nonzero terms cannot pay, and eight lanes make a row too narrow
    /// to keep the adders busy: every product is computed, zeros too, for two to eight rows at a
    /// time, 2 to 4 times faster there. Measured on the 4-24-48-2 update: 35 -> 31 us against
    /// the AVX loops (best of 30 rounds); computing the wide, sparse products densely as well
    /// made the update slower. Those go to [`super::avx512`], which gathers as the AVX loops do.
    #[allow(unsafe_code)]
    pub(super) fn matmul_nn_acc_avx512(
        a: &[f64],
        b: &[f64],
        c: &mut [f64],
        m: usize,
        k: usize,
        n: usize,
    ) {
        #[target_feature(enable = "avx512f")]
        fn compiled(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
            if k <= 4 || n <= 4 {
                let (a, b, c) = (&a[..m * k], &b[..k * n], &mut c[..m * n]);
                dense::<8>(a, Multipliers::rows_of(k), b, c, (m, n));
            } else {
                super::avx512::matmul_nn_acc(a, b, c, m, k, n);
            }
        }
        // SAFETY: only called once `is_x86_feature_detected!("avx512f")` has said yes.
        unsafe { compiled(a, b, c, m, k, n) }
    }

    /// [`super::try_layer`] with AVX-512, `b` already transposed (k x n).
    #[allow(unsafe_code)]
    pub(super) fn layer_avx512(
        a: &[f64],
        b: &[f64],
        activation: (&[f64], bool),
        c: &mut [f64],
        shape: (usize, usize, usize),
    ) {
        // SAFETY: only called once `is_x86_feature_detected!("avx512f")` has said yes.
        unsafe { super::avx512::layer(a, b, activation, c, shape) }
    }

    /// [`super::try_layer_grads`] with AVX-512.
    #[allow(unsafe_code)]
    pub(super) fn layer_grads_avx512(
        dz: &[f64],
        inputs: (&[f64], &[f64]),
        grads: (&mut [f64], &mut [f64]),
        shape: (usize, usize, usize),
    ) {
        // SAFETY: only called once `is_x86_feature_detected!("avx512f")` has said yes.
        unsafe { super::avx512::layer_grads(dz, inputs, grads, shape) }
    }

    /// [`super::try_pre_activation_grads`] with AVX-512.
    #[allow(unsafe_code)]
    pub(super) fn pre_activation_grads_avx512(
        (g, y): (&[f64], &[f64]),
        relu: bool,
        masked: &mut [f64],
        bias_grad: Option<&mut [f64]>,
        shape: (usize, usize),
    ) {
        // SAFETY: only called once `is_x86_feature_detected!("avx512f")` has said yes.
        unsafe { super::avx512::pre_activation_grads((g, y), relu, masked, bias_grad, shape) }
    }

    /// [`super::matmul_tn_acc`] with AVX-512's registers, dense or gathered as above.
    #[allow(unsafe_code)]
    pub(super) fn matmul_tn_acc_avx512(
        a: &[f64],
        b: &[f64],
        c: &mut [f64],
        (m, k, n): (usize, usize, usize),
    ) {
        #[target_feature(enable = "avx512f")]
        fn compiled(a: &[f64], b: &[f64], c: &mut [f64], (m, k, n): (usize, usize, usize)) {
            if k <= 4 || n <= 4 {
                let (a, b, c) = (&a[..m * k], &b[..m * n], &mut c[..k * n]);
                dense::<8>(a, Multipliers::columns_of(m, k), b, c, (k, n));
            } else {
                super::avx512::matmul_tn_acc(a, b, c, (m, k, n));
            }
        }
        // SAFETY: only called once `is_x86_feature_detected!("avx512f")` has said yes.
        unsafe { compiled(a, b, c, (m, k, n)) }
    }
}

/// [`matmul_nn_acc`] with column blocks of up to `WIDEST` pairs. Everything below it is inlined,
/// so that a caller compiled for AVX gets all of it compiled for AVX.
#[inline(always)]
fn matmul_nn_acc_blocked<const WIDEST: usize>(
    a: &[f64],
    b: &[f64],
    c: &mut [f64],
    m: usize,
    k: usize,
    n: usize,
) {
    let (a, b, c) = (&a[..m * k], &b[..k * n], &mut c[..m * n]);
    if k == 0 || n == 0 {
        return;
    }
    match n {
        2 | 4 => dense::<2>(a, Multipliers::rows_of(k), b, c, (m, n)),
        _ => {
            let mut terms = [(0.0, 0); GATHER];
            for (a_row, c_row) in a.chunks_exact(k).zip(c.chunks_exact_mut(n)) {
                wide_row::<WIDEST>(a_row, b, c_row, &mut terms);
            }
        }
    }
}

/// The widest block of output columns kept in registers, in pairs: as many independent sums as
/// fit beside the operands, so that the adds need not wait on each other and a multiplier's
/// bookkeeping is paid once for many columns. Measured on the 4-24-48-2 update: 16 columns
/// (eight two-lane registers) for SSE2 and wasm simd128, 48 (twelve four-lane registers) with
/// AVX.
#[cfg(target_feature = "avx")]
const WIDEST_PAIRS: usize = 24;
#[cfg(not(target_feature = "avx"))]
const WIDEST_PAIRS: usize = 8;

/// How many multipliers of a row are gathered at a time, in a buffer on the stack.
const GATHER: usize = 64;

/// `c_row += a_row · b` for one row, skipping zero multipliers. `terms` is scratch space.
#[inline(always)]
fn wide_row<const WIDEST: usize>(
    a_row: &[f64],
    b: &[f64],
    c_row: &mut [f64],
    terms: &mut [(f64, usize); GATHER],
) {
    let n = c_row.len();
    for (chunk, a_part) in a_row.chunks(GATHER).enumerate() {
        let terms = gather_nonzero(a_part, chunk * GATHER, n, terms);
        accumulate_row::<WIDEST>(terms, b, c_row);
    }
}

/// The nonzero entries of `part` (at most [`GATHER`]) as (multiplier, offset), entry q with
/// offset `(first + q) · stride`, in order.
#[inline(always)]
fn gather_nonzero<'a>(
    part: &[f64],
    first: usize,
    stride: usize,
    terms: &'a mut [(f64, usize); GATHER],
) -> &'a [(f64, usize)] {
    // Branch-free: a ReLU's zeros fall at random, which no branch predicts.
    let mut len = 0;
    for (q, &s) in part.iter().enumerate() {
        terms[len] = (s, (first + q) * stride);
        len += usize::from(s != 0.0);
    }
    &terms[..len]
}

/// For each `PAIRS => call` in turn, `call` on as many blocks of 2·PAIRS columns as still fit
/// from column `j` on, `j` being each block's first column and ending past the last one. (A
/// macro, because const generic arguments cannot be looped over.)
macro_rules! column_blocks {
    ($j:ident < $n:expr, $($pairs:expr => $call:expr),+ $(,)?) => {
        $(
            while $j + 2 * $pairs <= $n {
                $call;
                $j += 2 * $pairs;
            }
        )+
    };
}

/// `c_row += Σ s · b[p, ..]` over `terms` = (s, offset of row p in `b`), block by block of
/// columns: the widest blocks that fit first, then narrower ones for what is left.
#[inline(always)]
fn accumulate_row<const WIDEST: usize>(terms: &[(f64, usize)], b: &[f64], c_row: &mut [f64]) {
    let n = c_row.len();
    let mut j = 0;
    column_blocks!(j < n, WIDEST => column_block::<WIDEST>(terms, b, j, c_row));
    if WIDEST > 12 {
        column_blocks!(j < n, 12 => column_block::<12>(terms, b, j, c_row));
    }
    column_blocks!(j < n,
        8 => column_block::<8>(terms, b, j, c_row),
        4 => column_block::<4>(terms, b, j, c_row),
        2 => column_block::<2>(terms, b, j, c_row),
        1 => column_block::<1>(terms, b, j, c_row),
    );
    if j < n {
        let mut sum = c_row[j];
        for &(s, offset) in terms {
            sum += s * b[offset + j];
        }
        c_row[j] = sum;
    }
}

/// Columns `j..j + 2·PAIRS` of one output row: `c[j..] += Σ s · b[p, j..]` over the `terms`
/// (s, offset of row p).
#[inline(always)]
fn column_block<const PAIRS: usize>(
    terms: &[(f64, usize)],
    b: &[f64],
    j: usize,
    c_row: &mut [f64],
) {
    let out = &mut c_row[j..j + 2 * PAIRS];
    let mut acc = [F64x2::splat(0.0); PAIRS];
    for (sum, pair) in acc.iter_mut().zip(out.chunks_exact(2)) {
        *sum = F64x2::load(pair);
    }
    for &(s, offset) in terms {
        let s = F64x2::splat(s);
        let row = &b[offset + j..offset + j + 2 * PAIRS];
        for (sum, pair) in acc.iter_mut().zip(row.chunks_exact(2)) {
            *sum = sum.add_product(s, F64x2::load(pair));
        }
    }
    for (sum, pair) in acc.iter().zip(out.chunks_exact_mut(2)) {
        sum.store(pair);
    }
}

/// Where a dense product's multipliers lie: the multiplier of output row r at step p is
/// `a[r · row_stride + p · step_stride]`. For `a · b` that is row r of `a` (strides k, 1); for
/// `aᵀ · b` it is column r of `a` (strides 1, k).
#[derive(Clone, Copy)]
struct Multipliers {
    row_stride: usize,
    step_stride: usize,
    steps: usize,
}

impl Multipliers {
    /// The rows of an m x k `a`, for `a · b`.
    fn rows_of(k: usize) -> Self {
        Self {
            row_stride: k,
            step_stride: 1,
            steps: k,
        }
    }

    /// The columns of an m x k `a`, for `aᵀ · b`.
    // Only the AVX-512 kernels (and the tests) go through columns densely.
    #[cfg_attr(
        not(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx"))),
        allow(dead_code)
    )]
    fn columns_of(m: usize, k: usize) -> Self {
        Self {
            row_stride: 1,
            step_stride: k,
            steps: m,
        }
    }
}

/// `c += A · b` without skipping zeros, for `rows` output rows n columns wide, with A's
/// multipliers where `multipliers` says: column blocks, each computed R rows at a time, R chosen
/// per block width so that R rows of it fill about twelve registers of `LANES` lanes.
#[inline(always)]
fn dense<const LANES: usize>(
    a: &[f64],
    multipliers: Multipliers,
    b: &[f64],
    c: &mut [f64],
    (rows, n): (usize, usize),
) {
    let (mut j, shape) = (0, (rows, n));
    if LANES >= 8 {
        column_blocks!(j < n,
            24 => dense_columns::<2, 24>(a, multipliers, b, c, shape, j),
            12 => dense_columns::<4, 12>(a, multipliers, b, c, shape, j),
            8 => dense_columns::<4, 8>(a, multipliers, b, c, shape, j),
        );
    }
    column_blocks!(j < n,
        4 => dense_columns::<4, 4>(a, multipliers, b, c, shape, j),
        2 => dense_columns::<4, 2>(a, multipliers, b, c, shape, j),
        1 => dense_columns::<8, 1>(a, multipliers, b, c, shape, j),
    );
    if j < n {
        let Multipliers {
            row_stride,
            step_stride,
            steps,
        } = multipliers;
        for (r, c_row) in c.chunks_exact_mut(n).enumerate().take(rows) {
            let mut sum = c_row[j];
            for p in 0..steps {
                sum += a[r * row_stride + p * step_stride] * b[p * n + j];
            }
            c_row[j] = sum;
        }
    }
}

/// Columns `j..j + 2·PAIRS` of every output row, R rows at a time (then one at a time).
#[inline(always)]
fn dense_columns<const R: usize, const PAIRS: usize>(
    a: &[f64],
    multipliers: Multipliers,
    b: &[f64],
    c: &mut [f64],
    (rows, n): (usize, usize),
    j: usize,
) {
    let mut r = 0;
    while r + R <= rows {
        let a_block = &a[r * multipliers.row_stride..];
        dense_block::<R, PAIRS>(a_block, multipliers, b, &mut c[r * n..], n, j);
        r += R;
    }
    while r < rows {
        let a_row = &a[r * multipliers.row_stride..];
        dense_block::<1, PAIRS>(a_row, multipliers, b, &mut c[r * n..], n, j);
        r += 1;
    }
}

/// R output rows (from the start of `c`, rows n apart) times columns `j..j + 2·PAIRS`, all in
/// registers while every step's products are added in.
#[inline(always)]
fn dense_block<const R: usize, const PAIRS: usize>(
    a: &[f64],
    multipliers: Multipliers,
    b: &[f64],
    c: &mut [f64],
    n: usize,
    j: usize,
) {
    let Multipliers {
        row_stride,
        step_stride,
        steps,
    } = multipliers;
    let mut acc = [[F64x2::splat(0.0); PAIRS]; R];
    for (r, acc_row) in acc.iter_mut().enumerate() {
        let out = &c[r * n + j..r * n + j + 2 * PAIRS];
        for (sum, pair) in acc_row.iter_mut().zip(out.chunks_exact(2)) {
            *sum = F64x2::load(pair);
        }
    }
    for p in 0..steps {
        let b_row = &b[p * n + j..p * n + j + 2 * PAIRS];
        for (r, acc_row) in acc.iter_mut().enumerate() {
            let s = F64x2::splat(a[r * row_stride + p * step_stride]);
            for (sum, pair) in acc_row.iter_mut().zip(b_row.chunks_exact(2)) {
                *sum = sum.add_product(s, F64x2::load(pair));
            }
        }
    }
    for (r, acc_row) in acc.iter().enumerate() {
        let out = &mut c[r * n + j..r * n + j + 2 * PAIRS];
        for (sum, pair) in acc_row.iter().zip(out.chunks_exact_mut(2)) {
            sum.store(pair);
        }
    }
}

/// `out` = the transpose of `x` (rows x cols), cols x rows.
fn transpose_into(x: &[f64], rows: usize, cols: usize, out: &mut Vec<f64>) {
    // Every element is written below, so what the buffer held needs no clearing.
    out.resize(rows * cols, 0.0);
    for (r, x_row) in x.chunks_exact(cols).enumerate().take(rows) {
        for (c, &v) in x_row.iter().enumerate() {
            out[c * rows + r] = v;
        }
    }
}

#[cfg(test)]
mod tests {
    //! The batch kernels against the plainest loops that follow the batch rule, bit for bit.
    use super::*;
    use crate::rng::{Pcg64, random_f64};
    use rand_core::SeedableRng;

    /// A rows x cols matrix with about `zero_share` of its entries exactly zero.
    fn sample(rng: &mut Pcg64, rows: usize, cols: usize, zero_share: f64) -> Vec<f64> {
        (0..rows * cols)
            .map(|_| {
                let keep = random_f64(rng) >= zero_share;
                let v = random_f64(rng) * 2.0 - 1.0;
                if keep { v } else { 0.0 }
            })
            .collect()
    }

    /// c += a · b with every product added in index order: the rule, written plainly.
    fn plain_nn_acc(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
        for i in 0..m {
            for j in 0..n {
                let mut sum = c[i * n + j];
                for p in 0..k {
                    sum += a[i * k + p] * b[p * n + j];
                }
                c[i * n + j] = sum;
            }
        }
    }

    const SHAPES: [(usize, usize, usize); 12] = [
        (64, 4, 24),
        (64, 24, 48),
        (64, 48, 2),
        (64, 2, 48),
        (64, 48, 24),
        (24, 64, 4),
        (48, 64, 24),
        (2, 64, 48),
        (3, 5, 7),
        (9, 70, 1),
        (13, 130, 21),
        (1, 1, 3),
    ];

    fn same_bits(x: &[f64], y: &[f64]) -> bool {
        x.len() == y.len() && x.iter().zip(y).all(|(a, b)| a.to_bits() == b.to_bits())
    }

    #[test]
    fn batch_product_follows_the_rule_bit_for_bit() {
        let mut rng = Pcg64::seed_from_u64(7);
        for (m, k, n) in SHAPES {
            for zero_share in [0.0, 0.5, 0.95] {
                let a = sample(&mut rng, m, k, zero_share);
                let b = sample(&mut rng, k, n, 0.1);
                let start = sample(&mut rng, m, n, 0.3);
                let (mut fast, mut portable) = (start.clone(), start.clone());
                let portable_start = start.clone();
                let mut plain = start;
                matmul_nn_acc(&a, &b, &mut fast, m, k, n);
                matmul_nn_acc_blocked::<8>(&a, &b, &mut portable, m, k, n);
                let mut wide = portable_start.clone();
                dense::<8>(&a, Multipliers::rows_of(k), &b, &mut wide, (m, n));
                plain_nn_acc(&a, &b, &mut plain, m, k, n);
                assert!(
                    same_bits(&wide, &plain),
                    "dense {m}x{k}x{n}, zeros {zero_share}"
                );
                assert!(same_bits(&fast, &plain), "{m}x{k}x{n}, zeros {zero_share}");
                assert!(
                    same_bits(&portable, &plain),
                    "{m}x{k}x{n}, zeros {zero_share}"
                );
            }
        }
    }

    #[test]
    fn transposed_products_follow_the_rule_bit_for_bit() {
        let mut rng = Pcg64::seed_from_u64(8);
        let mut scratch = Vec::new();
        for (m, k, n) in SHAPES {
            // c = a · bᵀ with b stored n x k.
            let a = sample(&mut rng, m, k, 0.5);
            let b = sample(&mut rng, n, k, 0.0);
            let mut bt = Vec::new();
            transpose_into(&b, n, k, &mut bt);
            let (mut fast, mut plain) = (sample(&mut rng, m, n, 0.0), alloc::vec![0.0; m * n]);
            matmul_nt_transposed(&a, &b, &mut fast, (m, k, n), &mut scratch);
            plain_nn_acc(&a, &bt, &mut plain, m, k, n);
            assert!(same_bits(&fast, &plain), "nt {m}x{k}x{n}");
            // c += aᵀ · b with a stored m x k, b m x n.
            let b = sample(&mut rng, m, n, 0.5);
            let mut at = Vec::new();
            transpose_into(&a, m, k, &mut at);
            let start = sample(&mut rng, k, n, 0.0);
            let (mut fast, mut portable) = (start.clone(), start.clone());
            let mut plain = start.clone();
            matmul_tn_acc(&a, &b, &mut fast, (m, k, n));
            matmul_tn_acc_blocked::<8>(&a, &b, &mut portable, (m, k, n));
            let mut wide = start.clone();
            dense::<8>(&a, Multipliers::columns_of(m, k), &b, &mut wide, (k, n));
            plain_nn_acc(&at, &b, &mut plain, k, m, n);
            assert!(same_bits(&wide, &plain), "tn dense {m}x{k}x{n}");
            assert!(same_bits(&fast, &plain), "tn {m}x{k}x{n}");
            assert!(same_bits(&portable, &plain), "tn portable {m}x{k}x{n}");
        }
    }

    #[test]
    fn skipped_zeros_keep_the_sign_of_a_zero_sum() {
        // +0 start, a -0 multiplier and a negative weight: the sum stays +0, as unskipped.
        let (a, b) = ([-0.0, 0.0], [-1.0; 2 * 16]);
        let mut c = [0.0; 16];
        matmul_nn_acc(&a, &b, &mut c, 1, 2, 16);
        assert!(c.iter().all(|v| v.to_bits() == 0));
    }

    /// A kernel tried only where the processor has it must have run where it does, or the test
    /// that tries it checked nothing.
    fn assert_ran_where_available(ran: bool) {
        #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx")))]
        assert_eq!(ran, std::is_x86_feature_detected!("avx512f"));
        let _ = ran;
    }

    #[test]
    fn both_gradients_at_once_give_the_bits_of_each_alone() {
        let mut rng = Pcg64::seed_from_u64(10);
        let mut fused_any = false;
        for (m, n, k) in [
            (64, 48, 24),
            (64, 48, 8),
            (9, 64, 5),
            (16, 2, 17),
            (8, 7, 23),
        ] {
            let dz = sample(&mut rng, m, n, 0.5);
            let (w, x) = (sample(&mut rng, n, k, 0.0), sample(&mut rng, m, k, 0.4));
            let (start_x, start_w) = (sample(&mut rng, m, k, 0.0), sample(&mut rng, n, k, 0.0));
            let (mut plain_x, mut plain_w) = (start_x.clone(), start_w.clone());
            plain_nn_acc(&dz, &w, &mut plain_x, m, n, k);
            let mut dz_t = Vec::new();
            transpose_into(&dz, m, n, &mut dz_t);
            plain_nn_acc(&dz_t, &x, &mut plain_w, n, m, k);
            let (mut portable_x, mut portable_w) = (start_x.clone(), start_w.clone());
            let grads = (portable_x.as_mut_slice(), portable_w.as_mut_slice());
            layer_grads_blocked::<8>(&dz, (&w, &x), grads, (m, n, k));
            assert!(same_bits(&portable_x, &plain_x), "portable dx {m}x{n}x{k}");
            assert!(same_bits(&portable_w, &plain_w), "portable dw {m}x{n}x{k}");
            let (mut grad_x, mut grad_w) = (start_x, start_w);
            let grads = (grad_x.as_mut_slice(), grad_w.as_mut_slice());
            if try_layer_grads(&dz, (&w, &x), grads, (m, n, k)) {
                assert!(same_bits(&grad_x, &plain_x), "dx {m}x{n}x{k}");
                assert!(same_bits(&grad_w, &plain_w), "dw {m}x{n}x{k}");
                fused_any = true;
            }
        }
        assert_ran_where_available(fused_any);
    }

    #[test]
    fn the_masked_gradient_and_its_bias_sums_come_from_one_pass() {
        let mut rng = Pcg64::seed_from_u64(11);
        let mut fused_any = false;
        for (m, n, relu) in [
            (64, 48, true),
            (64, 24, true),
            (5, 8, true),
            (64, 16, false),
        ] {
            let g = sample(&mut rng, m, n, 0.1);
            let mut y = sample(&mut rng, m, n, 0.2);
            y[3] = f64::NAN;
            y[4] = -0.0;
            let start = sample(&mut rng, 1, n, 0.0);
            let mut plain = alloc::vec![0.0; m * n];
            let mut plain_sums = start.clone();
            for (at, value) in plain.iter_mut().enumerate() {
                *value = if relu && y[at] <= 0.0 { 0.0 } else { g[at] };
                plain_sums[at % n] += *value;
            }
            let (mut masked, mut sums) = (sample(&mut rng, m, n, 0.0), start);
            let bias = Some(sums.as_mut_slice());
            if try_pre_activation_grads((&g, &y), relu, &mut masked, bias, (m, n)) {
                assert!(same_bits(&masked, &plain), "{m}x{n}");
                assert!(same_bits(&sums, &plain_sums), "sums {m}x{n}");
                fused_any = true;
            }
        }
        assert_ran_where_available(fused_any);
    }

    #[test]
    fn a_layer_in_one_pass_gives_the_bits_of_its_steps() {
        let mut rng = Pcg64::seed_from_u64(9);
        let mut scratch = Vec::new();
        let mut fused_any = false;
        for (m, k, n) in [
            (64, 24, 48),
            (64, 48, 2),
            (64, 4, 24),
            (9, 5, 5),
            (13, 64, 21),
            (8, 33, 50),
        ] {
            for relu in [false, true] {
                let mut a = sample(&mut rng, m, k, 0.5);
                a[k + 1] = f64::NAN;
                let w = sample(&mut rng, n, k, 0.0);
                let bias = sample(&mut rng, 1, n, 0.2);
                let mut steps = alloc::vec![0.0; m * n];
                matmul_nt_transposed(&a, &w, &mut steps, (m, k, n), &mut scratch);
                for row in steps.chunks_exact_mut(n) {
                    for (y, b) in row.iter_mut().zip(&bias) {
                        let pre = *y + b;
                        *y = if relu && pre <= 0.0 { 0.0 } else { pre };
                    }
                }
                let mut fused = sample(&mut rng, m, n, 0.0);
                let shape = (m, k, n);
                if try_layer(&a, &w, &bias, relu, &mut fused, shape, &mut scratch) {
                    assert!(same_bits(&fused, &steps), "{m}x{k}x{n} relu {relu}");
                    fused_any = true;
                }
            }
        }
        assert_ran_where_available(fused_any);
    }
}
