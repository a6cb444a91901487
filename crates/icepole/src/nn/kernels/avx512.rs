//! The wide, sparse batch products in AVX-512 intrinsics, by the batch rule of
//! [`super`]: the same bits as every other path, faster.
//!
//! A layer's input after a ReLU, and the gradient a ReLU lets through, are about half zeros, so
//! these products add only the nonzero multipliers of a row. Gathering them one by one cost as
//! much as the arithmetic; here `vcompresspd` packs the nonzero ones of eight at a time, with
//! their offsets, in a few instructions. The arithmetic then keeps up to 48 output columns in
//! six registers. Each product is rounded before it is added, as the rule wants: `mul` then
//! `add`, never a fused multiply-add.
//!
//! The only `unsafe` here are the loads and stores, each on bounds checked where it says.
// The intrinsics that touch memory take raw pointers; their bounds are argued at each call.
#![allow(unsafe_code)]

use core::arch::x86_64::{
    __m512d, __m512i, __mmask8, _CMP_NEQ_UQ, _CMP_NLE_UQ, _mm512_add_epi64, _mm512_add_pd,
    _mm512_cmp_pd_mask, _mm512_loadu_pd, _mm512_mask_storeu_pd, _mm512_maskz_compress_epi64,
    _mm512_maskz_compress_pd, _mm512_maskz_loadu_pd, _mm512_maskz_mov_pd, _mm512_mul_pd,
    _mm512_set1_epi64, _mm512_set1_pd, _mm512_setr_epi64, _mm512_setzero_pd, _mm512_storeu_epi64,
    _mm512_storeu_pd,
};

/// How many multipliers of a row are gathered at a time.
const GATHER: usize = 64;

/// Lanes in a register.
const LANES: usize = 8;

/// The most registers a block of output columns keeps (48 columns): enough independent sums to
/// hide the adder's latency, with room left for the operands.
const BLOCK: usize = 6;

/// `$call` with the const `$v` = `$registers` (1 to 6, the registers a block of columns
/// takes): one match, so that every kernel is compiled for each block size it can meet.
macro_rules! for_registers {
    ($registers:expr, $v:ident => $call:expr) => {
        match $registers {
            6 => {
                const $v: usize = 6;
                $call
            }
            5 => {
                const $v: usize = 5;
                $call
            }
            4 => {
                const $v: usize = 4;
                $call
            }
            3 => {
                const $v: usize = 3;
                $call
            }
            2 => {
                const $v: usize = 2;
                $call
            }
            _ => {
                const $v: usize = 1;
                $call
            }
        }
    };
}

/// A part of a row's nonzero multipliers, in order, each with the offset (in `f64`s) of the row
/// it multiplies. The arrays have a register's worth of room past [`GATHER`], because each
/// packed register is stored whole.
struct Terms {
    values: [f64; GATHER + LANES],
    offsets: [i64; GATHER + LANES],
    len: usize,
}

impl Terms {
    fn new() -> Self {
        Self {
            values: [0.0; GATHER + LANES],
            offsets: [0; GATHER + LANES],
            len: 0,
        }
    }

    /// The nonzero entries (NaN included) of `part`, at most [`GATHER`] long; entry q goes with
    /// offset `(first + q) · stride`.
    #[target_feature(enable = "avx512f")]
    fn gather(&mut self, part: &[f64], first: usize, stride: usize) {
        assert!(part.len() <= GATHER);
        let (first, stride) = (first as i64, stride as i64);
        let mut offsets = _mm512_setr_epi64(
            first * stride,
            (first + 1) * stride,
            (first + 2) * stride,
            (first + 3) * stride,
            (first + 4) * stride,
            (first + 5) * stride,
            (first + 6) * stride,
            (first + 7) * stride,
        );
        let step = _mm512_set1_epi64(LANES as i64 * stride);
        self.len = 0;
        for chunk in part.chunks(LANES) {
            let valid = lanes_mask(chunk.len());
            // SAFETY: the mask covers only `chunk`'s elements, and masked-off lanes are not read.
            let v = unsafe { _mm512_maskz_loadu_pd(valid, chunk.as_ptr()) };
            // (`& valid` changes nothing, as the lanes past the chunk were loaded as zeros, but
            // without it an unoptimised build, such as a release doctest's LTO, fails in LLVM:
            // "Cannot emit physreg copy instruction" for the mask's count.)
            let keep = _mm512_cmp_pd_mask::<_CMP_NEQ_UQ>(v, _mm512_setzero_pd()) & valid;
            let packed: __m512d = _mm512_maskz_compress_pd(keep, v);
            let packed_offsets: __m512i = _mm512_maskz_compress_epi64(keep, offsets);
            // SAFETY: fewer than GATHER entries precede this chunk's, so the 8 stored at `len`
            // end within the GATHER + 8 of each array.
            unsafe {
                _mm512_storeu_pd(self.values.as_mut_ptr().add(self.len), packed);
                _mm512_storeu_epi64(self.offsets.as_mut_ptr().add(self.len), packed_offsets);
            }
            self.len += keep.count_ones() as usize;
            offsets = _mm512_add_epi64(offsets, step);
        }
    }

    fn iter(&self) -> impl Iterator<Item = (f64, usize)> + '_ {
        let (values, offsets) = (&self.values[..self.len], &self.offsets[..self.len]);
        values.iter().zip(offsets).map(|(&s, &o)| (s, o as usize))
    }
}

/// The first `lanes` (at most 8) lanes.
fn lanes_mask(lanes: usize) -> __mmask8 {
    (0xffu16 >> (LANES - lanes)) as __mmask8
}

/// What a row's sums start from, and what is done to them before they are stored.
#[derive(Clone, Copy)]
enum Ends<'a> {
    /// From the row of `c`, stored as they are: `c += a · b`.
    Accumulate,
    /// From zero, stored as act(sum + bias): a layer's output, in one pass.
    Layer { bias: &'a [f64], relu: bool },
}

/// `c += a · b`, with `a` m x k, `b` k x n and `c` m x n: row by row, the row's nonzero
/// multipliers gathered, then each block of columns summed in registers.
#[target_feature(enable = "avx512f")]
pub(super) fn matmul_nn_acc(a: &[f64], b: &[f64], c: &mut [f64], m: usize, k: usize, n: usize) {
    let (a, b, c) = (&a[..m * k], &b[..k * n], &mut c[..m * n]);
    if k == 0 || n == 0 {
        return;
    }
    rows_times(a, b, c, (m, k, n), Ends::Accumulate);
}

/// `c = act(a · b + bias)`, the whole output of a layer (`b` = Wᵀ, k x n): the same bits as the
/// product into zeros, then the bias and the activation in a pass of their own, with the
/// sums never leaving the registers in between. `relu` picks max(·, 0) (NaN kept) as the
/// activation, else none. `k` must be at most 64, so that each row is one gathering.
#[target_feature(enable = "avx512f")]
pub(super) fn layer(
    a: &[f64],
    b: &[f64],
    (bias, relu): (&[f64], bool),
    c: &mut [f64],
    (m, k, n): Shape,
) {
    let (a, b, c, bias) = (&a[..m * k], &b[..k * n], &mut c[..m * n], &bias[..n]);
    assert!(k <= GATHER);
    if n == 0 {
        return;
    }
    rows_times(a, b, c, (m, k, n), Ends::Layer { bias, relu });
}

/// The rows of `a · b` into `c` as `ends` says. Outputs up to 48 wide go two rows at a time:
/// twice as many sums are in flight (three registers of sums, each waiting on its last add,
/// would keep the adders idle), and each row's fixed costs (its gathering, the end of its
/// loop) overlap the other row's work. Measured on the 24 -> 48 layer: 23.8 -> 22.4 us per
/// update (median of 12 interleaved A/B runs).
#[target_feature(enable = "avx512f")]
fn rows_times(a: &[f64], b: &[f64], c: &mut [f64], (m, k, n): Shape, ends: Ends<'_>) {
    let mut terms = Terms::new();
    let mut paired = 0;
    if n <= BLOCK * LANES && k <= GATHER {
        paired = m / 2 * 2;
        let mut other = Terms::new();
        let c_pairs = c[..paired * n].chunks_exact_mut(2 * n);
        for (a_pair, c_pair) in a[..paired * k].chunks_exact(2 * k).zip(c_pairs) {
            let (a0, a1) = a_pair.split_at(k);
            let (c0, c1) = c_pair.split_at_mut(n);
            terms.gather(a0, 0, n);
            other.gather(a1, 0, n);
            let rows = ([&terms, &other], [c0, c1]);
            for_registers!(n.div_ceil(LANES), V => sum_pair::<V>(rows.0, b, rows.1, ends));
        }
    }
    let c_rows = c[paired * n..].chunks_exact_mut(n);
    for (a_row, c_row) in a[paired * k..].chunks_exact(k).zip(c_rows) {
        // (Ends::Layer comes only with k <= 64: one gathering, whose sums are the whole row's.)
        for (chunk, part) in a_row.chunks(GATHER).enumerate() {
            terms.gather(part, chunk * GATHER, n);
            for_column_blocks(n, |j, width| sum_into_row(&terms, b, c_row, j, width, ends));
        }
    }
}

/// `m`, `k`, `n` of a product.
type Shape = (usize, usize, usize);

/// The starting sums of register v of a block of columns from `j`.
#[target_feature(enable = "avx512f")]
fn start(out: &[f64], v: usize, ends: Ends<'_>) -> __m512d {
    match ends {
        Ends::Accumulate => load(out, v),
        Ends::Layer { .. } => _mm512_setzero_pd(),
    }
}

/// Stores register v of sums of the block of columns from `j`, as `ends` says.
#[target_feature(enable = "avx512f")]
fn finish(out: &mut [f64], j: usize, v: usize, sum: __m512d, ends: Ends<'_>) {
    let value = match ends {
        Ends::Accumulate => sum,
        Ends::Layer { bias, relu } => {
            let y = _mm512_add_pd(sum, load(&bias[j..j + out.len()], v));
            if relu {
                // Kept where y > 0 or NaN (not y <= 0), else +0, as `keep_where` does.
                let passes = _mm512_cmp_pd_mask::<_CMP_NLE_UQ>(y, _mm512_setzero_pd());
                _mm512_maskz_mov_pd(passes, y)
            } else {
                y
            }
        }
    };
    store(out, v, value);
}

/// Two rows at once: their sums in flight side by side.
#[target_feature(enable = "avx512f")]
fn sum_pair<const V: usize>(terms: [&Terms; 2], b: &[f64], c: [&mut [f64]; 2], ends: Ends<'_>) {
    let width = c[0].len();
    let mut acc = [[_mm512_setzero_pd(); V]; 2];
    for (sums, row) in acc.iter_mut().zip(&c) {
        for (v, sum) in sums.iter_mut().enumerate() {
            *sum = start(row, v, ends);
        }
    }
    let common = terms[0].len.min(terms[1].len);
    for t in 0..common {
        let (s0, o0) = (terms[0].values[t], terms[0].offsets[t] as usize);
        let (s1, o1) = (terms[1].values[t], terms[1].offsets[t] as usize);
        let (s0, r0) = (_mm512_set1_pd(s0), &b[o0..o0 + width]);
        let (s1, r1) = (_mm512_set1_pd(s1), &b[o1..o1 + width]);
        let [sums0, sums1] = &mut acc;
        for (v, (sum0, sum1)) in sums0.iter_mut().zip(sums1.iter_mut()).enumerate() {
            *sum0 = _mm512_add_pd(*sum0, _mm512_mul_pd(s0, load(r0, v)));
            *sum1 = _mm512_add_pd(*sum1, _mm512_mul_pd(s1, load(r1, v)));
        }
    }
    for (row_terms, sums) in terms.iter().zip(acc.iter_mut()) {
        for (s, offset) in row_terms.iter().skip(common) {
            let (s, row) = (_mm512_set1_pd(s), &b[offset..offset + width]);
            for (v, sum) in sums.iter_mut().enumerate() {
                *sum = _mm512_add_pd(*sum, _mm512_mul_pd(s, load(row, v)));
            }
        }
    }
    for (sums, row) in acc.iter().zip(c) {
        for (v, sum) in sums.iter().enumerate() {
            finish(row, 0, v, *sum, ends);
        }
    }
}

/// `c += aᵀ · b`, with `a` m x k, `b` m x n and `c` k x n: for each row q of `a` and `b` in
/// turn, `c[p, ..] += a[q, p] · b[q, ..]` for every nonzero `a[q, p]`, so every element of `c`
/// still adds its products in the order of q. The row of `b` stays in registers while it is
/// added into the rows of `c` (in L1 cache: at most 64 x 64 here).
#[target_feature(enable = "avx512f")]
pub(super) fn matmul_tn_acc(a: &[f64], b: &[f64], c: &mut [f64], (m, k, n): (usize, usize, usize)) {
    let (a, b, c) = (&a[..m * k], &b[..m * n], &mut c[..k * n]);
    if k == 0 || n == 0 {
        return;
    }
    let mut terms = Terms::new();
    for (a_row, b_row) in a.chunks_exact(k).zip(b.chunks_exact(n)) {
        for (chunk, part) in a_row.chunks(GATHER).enumerate() {
            terms.gather(part, chunk * GATHER, n);
            for_column_blocks(n, |j, width| add_into_rows(&terms, b_row, c, j, width));
        }
    }
}

/// A layer's input and weight gradients together, `grad_x += dz · w` and `grad_w += dzᵀ · x`,
/// with `dz` m x n (n at most 64), `w` n x k, `x` and `grad_x` m x k (k at most 24) and
/// `grad_w` n x k: the nonzero entries of each row of `dz` are gathered once, and each is used
/// twice, its row of `w` added into the row's input gradient (in registers) and the row of `x`
/// (in registers) added into its row of `grad_w`. Every sum adds its products in the order of
/// [`matmul_nn_acc`] and [`matmul_tn_acc`], so the bits are theirs.
#[target_feature(enable = "avx512f")]
pub(super) fn layer_grads(
    dz: &[f64],
    (w, x): (&[f64], &[f64]),
    (grad_x, grad_w): (&mut [f64], &mut [f64]),
    (m, n, k): Shape,
) {
    assert!(n <= GATHER && k <= 3 * LANES);
    if k > 0 {
        let (inputs, grads) = ((w, x), (grad_x, grad_w));
        for_registers!(k.div_ceil(LANES), V => grads_block::<V>(dz, inputs, grads, (m, n, k)));
    }
}

/// [`layer_grads`] with rows of k <= 8V.
#[target_feature(enable = "avx512f")]
fn grads_block<const V: usize>(
    dz: &[f64],
    (w, x): (&[f64], &[f64]),
    (grad_x, grad_w): (&mut [f64], &mut [f64]),
    (m, n, k): Shape,
) {
    let (dz, w, x) = (&dz[..m * n], &w[..n * k], &x[..m * k]);
    let (grad_x, grad_w) = (&mut grad_x[..m * k], &mut grad_w[..n * k]);
    let mut terms = Terms::new();
    let rows = dz.chunks_exact(n).zip(x.chunks_exact(k));
    for ((dz_row, x_row), grad_x_row) in rows.zip(grad_x.chunks_exact_mut(k)) {
        terms.gather(dz_row, 0, k);
        let mut sums = [_mm512_setzero_pd(); V];
        let mut inputs = [_mm512_setzero_pd(); V];
        for v in 0..V {
            sums[v] = load(grad_x_row, v);
            inputs[v] = load(x_row, v);
        }
        for (s, offset) in terms.iter() {
            let (s, w_row) = (_mm512_set1_pd(s), &w[offset..offset + k]);
            let grad_w_row = &mut grad_w[offset..offset + k];
            for (v, (sum, input)) in sums.iter_mut().zip(&inputs).enumerate() {
                *sum = _mm512_add_pd(*sum, _mm512_mul_pd(s, load(w_row, v)));
                let updated = _mm512_add_pd(load(grad_w_row, v), _mm512_mul_pd(s, *input));
                store(grad_w_row, v, updated);
            }
        }
        for (v, sum) in sums.iter().enumerate() {
            store(grad_x_row, v, *sum);
        }
    }
}

/// Calls `block(j, width)` for consecutive blocks of columns of `n`, each at most 48 wide.
#[inline(always)]
fn for_column_blocks(n: usize, mut block: impl FnMut(usize, usize)) {
    let mut j = 0;
    while j < n {
        let width = (n - j).min(BLOCK * LANES);
        block(j, width);
        j += width;
    }
}

/// `c_row[j..j + width] += Σ s · b[offset + j..]` over the terms, in registers.
#[target_feature(enable = "avx512f")]
fn sum_into_row(
    terms: &Terms,
    b: &[f64],
    c_row: &mut [f64],
    j: usize,
    width: usize,
    ends: Ends<'_>,
) {
    for_registers!(width.div_ceil(LANES), V => sum_block::<V>(terms, b, c_row, j, width, ends))
}

/// [`sum_into_row`] for a block of V registers.
#[target_feature(enable = "avx512f")]
fn sum_block<const V: usize>(
    terms: &Terms,
    b: &[f64],
    c_row: &mut [f64],
    j: usize,
    width: usize,
    ends: Ends<'_>,
) {
    let out = &mut c_row[j..j + width];
    let mut acc = [_mm512_setzero_pd(); V];
    for (v, sum) in acc.iter_mut().enumerate() {
        *sum = start(out, v, ends);
    }
    for (s, offset) in terms.iter() {
        let (s, row) = (_mm512_set1_pd(s), &b[offset + j..offset + j + width]);
        for (v, sum) in acc.iter_mut().enumerate() {
            *sum = _mm512_add_pd(*sum, _mm512_mul_pd(s, load(row, v)));
        }
    }
    for (v, sum) in acc.iter().enumerate() {
        finish(out, j, v, *sum, ends);
    }
}

/// `c[offset + j..][..width] += s · b_row[j..j + width]` for each term (s, offset).
#[target_feature(enable = "avx512f")]
fn add_into_rows(terms: &Terms, b_row: &[f64], c: &mut [f64], j: usize, width: usize) {
    for_registers!(width.div_ceil(LANES), V => add_block::<V>(terms, b_row, c, j, width))
}

/// [`add_into_rows`] for a block of V registers.
#[target_feature(enable = "avx512f")]
fn add_block<const V: usize>(terms: &Terms, b_row: &[f64], c: &mut [f64], j: usize, width: usize) {
    let from = &b_row[j..j + width];
    let mut x = [_mm512_setzero_pd(); V];
    for (v, lane) in x.iter_mut().enumerate() {
        *lane = load(from, v);
    }
    for (s, offset) in terms.iter() {
        let (s, out) = (_mm512_set1_pd(s), &mut c[offset + j..offset + j + width]);
        for (v, lane) in x.iter().enumerate() {
            let sum = _mm512_add_pd(load(out, v), _mm512_mul_pd(s, *lane));
            store(out, v, sum);
        }
    }
}

/// Register v of `s` (elements 8v..8v + 8), zeros past its end.
#[target_feature(enable = "avx512f")]
fn load(s: &[f64], v: usize) -> __m512d {
    if s.len() >= (v + 1) * LANES {
        // SAFETY: elements 8v..8v + 8 are inside `s`.
        return unsafe { _mm512_loadu_pd(s.as_ptr().add(v * LANES)) };
    }
    let lanes = (s.len() - v * LANES).min(LANES);
    // SAFETY: the mask covers only elements 8v..8v + lanes, inside `s` (v · 8 < s.len(), as
    // the callers' blocks are ceil(len / 8) registers); masked-off lanes are not read.
    unsafe { _mm512_maskz_loadu_pd(lanes_mask(lanes), s.as_ptr().add(v * LANES)) }
}

/// Writes register v of `s` (elements 8v..8v + 8), no further than its end.
#[target_feature(enable = "avx512f")]
fn store(s: &mut [f64], v: usize, x: __m512d) {
    let lanes = (s.len() - v * LANES).min(LANES);
    // SAFETY: as for `load`; masked-off lanes are not written.
    unsafe { _mm512_mask_storeu_pd(s.as_mut_ptr().add(v * LANES), lanes_mask(lanes), x) }
}

/// The gradient with respect to a layer's `x · Wᵀ + b`, from one pass over the output's
/// gradient `g` and the output `y` (both m x n, n a multiple of 8): `masked` = g where y passed
/// the ReLU (y > 0 or NaN) and +0 elsewhere, or g itself if `!relu`; and, if given,
/// `bias_grad` += the column sums of `masked`, added row by row.
#[target_feature(enable = "avx512f")]
pub(super) fn pre_activation_grads(
    (g, y): (&[f64], &[f64]),
    relu: bool,
    masked: &mut [f64],
    mut bias_grad: Option<&mut [f64]>,
    (m, n): (usize, usize),
) {
    assert!(n % LANES == 0);
    let (g, y, masked) = (&g[..m * n], &y[..m * n], &mut masked[..m * n]);
    for j0 in (0..n).step_by(LANES) {
        let columns = j0..j0 + LANES;
        let mut sums = match bias_grad.as_deref() {
            Some(sums) => load(&sums[columns.clone()], 0),
            None => _mm512_setzero_pd(),
        };
        for r in 0..m {
            let at = r * n + j0..r * n + j0 + LANES;
            let grad = load(&g[at.clone()], 0);
            let lanes = if relu {
                let out = load(&y[at.clone()], 0);
                let passes = _mm512_cmp_pd_mask::<_CMP_NLE_UQ>(out, _mm512_setzero_pd());
                _mm512_maskz_mov_pd(passes, grad)
            } else {
                grad
            };
            store(&mut masked[at], 0, lanes);
            sums = _mm512_add_pd(sums, lanes);
        }
        if let Some(bias_grad) = bias_grad.as_deref_mut() {
            store(&mut bias_grad[columns], 0, sums);
        }
    }
}
