//! Two `f64` lanes side by side: the unit the batch kernels compute in.
//!
//! In a wasm build with simd128 this is wasm's `f64x2`, written out, because the release build
//! optimises the bundle for size after link-time optimisation, and that pass never vectorises a
//! loop on its own. Elsewhere it is a plain pair, which the optimiser turns into SSE2 or AVX
//! instructions. Either way each lane is rounded exactly as scalar code would round it.

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use core::arch::wasm32::{f64x2_add, f64x2_mul, f64x2_splat, v128, v128_load, v128_store};

/// Two lanes of `f64`.
#[derive(Clone, Copy)]
pub(crate) struct F64x2(
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))] v128,
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))] [f64; 2],
);

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
impl F64x2 {
    /// `x` in both lanes.
    #[inline(always)]
    pub(crate) fn splat(x: f64) -> Self {
        Self(f64x2_splat(x))
    }

    /// The first two elements of `s`.
    #[inline(always)]
    #[allow(unsafe_code)]
    pub(crate) fn load(s: &[f64]) -> Self {
        let pair = &s[..2];
        // SAFETY: `pair` is 16 readable bytes, and v128.load takes any alignment. (Built from
        // two lane reads instead, the size-optimised build loads each lane on its own.)
        Self(unsafe { v128_load(pair.as_ptr().cast::<v128>()) })
    }

    /// Writes both lanes to the first two elements of `s`.
    #[inline(always)]
    #[allow(unsafe_code)]
    pub(crate) fn store(self, s: &mut [f64]) {
        let pair = &mut s[..2];
        // SAFETY: `pair` is 16 writable bytes, and v128.store takes any alignment.
        unsafe { v128_store(pair.as_mut_ptr().cast::<v128>(), self.0) }
    }

    /// `self + s · x` lane by lane, the product rounded before the sum (no fused multiply-add).
    #[inline(always)]
    pub(crate) fn add_product(self, s: Self, x: Self) -> Self {
        Self(f64x2_add(self.0, f64x2_mul(s.0, x.0)))
    }
}

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
impl F64x2 {
    /// `x` in both lanes.
    #[inline(always)]
    pub(crate) fn splat(x: f64) -> Self {
        Self([x, x])
    }

    /// The first two elements of `s`.
    #[inline(always)]
    pub(crate) fn load(s: &[f64]) -> Self {
        Self([s[0], s[1]])
    }

    /// Writes both lanes to the first two elements of `s`.
    #[inline(always)]
    pub(crate) fn store(self, s: &mut [f64]) {
        s[..2].copy_from_slice(&self.0);
    }

    /// `self + s · x` lane by lane, the product rounded before the sum (no fused multiply-add).
    #[inline(always)]
    pub(crate) fn add_product(self, s: Self, x: Self) -> Self {
        Self([self.0[0] + s.0[0] * x.0[0], self.0[1] + s.0[1] * x.0[1]])
    }
}
