//! Turning raw draws into numbers, the way NumPy does.

use core::num::NonZeroU64;

use rand_core::Rng;

/// `2^-53`: the spacing of doubles in `[0.5, 1)`, so `(u64 >> 11) * 2^-53` covers `[0, 1)`.
const DOUBLE_UNIT: f64 = 1.0 / 9_007_199_254_740_992.0;

/// A double in `[0, 1)` from one 64-bit draw: `(next_u64 >> 11) * 2^-53`.
///
/// This is NumPy's `Generator.random()` and the `u` of Gymnasium's `categorical_sample`.
#[inline]
pub fn random_f64<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * DOUBLE_UNIT
}

/// `low + (high - low) * random_f64(rng)`: NumPy's `Generator.uniform(low, high)`, one draw.
///
/// `uniform(low, high, size=k)` is `k` calls in a row.
#[inline]
pub fn uniform<R: Rng + ?Sized>(rng: &mut R, low: f64, high: f64) -> f64 {
    low + (high - low) * random_f64(rng)
}

/// An integer in `0..n`, exactly as NumPy's `Generator.integers(n)` (Lemire's method without
/// bias; 32-bit draws when `n - 1` fits in 32 bits, as NumPy does).
///
/// Gymnasium's `Discrete(n).sample()` is `integers(n)`.
pub fn integers<R: Rng + ?Sized>(rng: &mut R, n: NonZeroU64) -> u64 {
    let range = n.get() - 1;
    if range == 0 {
        return 0;
    }
    if range < u64::from(u32::MAX) {
        let range = range as u32;
        let exclusive = u64::from(range) + 1;
        let mut product = u64::from(rng.next_u32()) * exclusive;
        if (product as u32 as u64) < exclusive {
            let threshold = u64::from((u32::MAX - range) % (range + 1));
            while (product as u32 as u64) < threshold {
                product = u64::from(rng.next_u32()) * exclusive;
            }
        }
        return product >> 32;
    }
    if range == u64::from(u32::MAX) {
        return u64::from(rng.next_u32());
    }
    if range == u64::MAX {
        return rng.next_u64();
    }
    let exclusive = range + 1;
    let mut product = u128::from(rng.next_u64()) * u128::from(exclusive);
    if (product as u64) < exclusive {
        let threshold = (u64::MAX - range) % exclusive;
        while (product as u64) < threshold {
            product = u128::from(rng.next_u64()) * u128::from(exclusive);
        }
    }
    (product >> 64) as u64
}

/// Standard normal draws by the Marsaglia polar method, keeping the second value of each pair.
///
/// This is the algorithm of NumPy's legacy `np.random.randn` (`legacy_gauss`), the function the
/// lesson's Q-learning calls; `np.random.RandomState(np.random.PCG64(seed)).standard_normal(k)`
/// gives the same numbers as `k` calls of [`NormalSampler::sample`] on
/// `Pcg64::seed_from_u64(seed)`. (NumPy's newer `Generator.standard_normal` uses a ziggurat,
/// which this is not.) Each pair costs two or more [`random_f64`] draws, one `ln` and one `sqrt`
/// from `libm`, so the numbers are the same natively and in WebAssembly.
///
/// ```
/// use icepole::rng::{NormalSampler, Pcg64};
/// use rand_core::SeedableRng;
///
/// let mut rng = Pcg64::seed_from_u64(7);
/// let mut normal = NormalSampler::new();
/// let draws: Vec<f64> = (0..1000).map(|_| normal.sample(&mut rng)).collect();
/// let mean = draws.iter().sum::<f64>() / 1000.0;
/// assert!(mean.abs() < 0.15);
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NormalSampler {
    spare: Option<f64>,
}

impl NormalSampler {
    /// A sampler with no cached value.
    pub const fn new() -> Self {
        Self { spare: None }
    }

    /// The next standard normal number.
    #[inline]
    pub fn sample<R: Rng + ?Sized>(&mut self, rng: &mut R) -> f64 {
        if let Some(spare) = self.spare.take() {
            return spare;
        }
        let (first, second) = polar_pair(rng);
        self.spare = Some(first);
        second
    }
}

/// One standard normal number: the first value [`NormalSampler::sample`] would give (the other
/// of the pair is dropped).
pub fn standard_normal<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    polar_pair(rng).1
}

/// Two independent standard normal numbers, in `legacy_gauss`'s order (kept, returned).
#[inline]
fn polar_pair<R: Rng + ?Sized>(rng: &mut R) -> (f64, f64) {
    loop {
        let x1 = 2.0 * random_f64(rng) - 1.0;
        let x2 = 2.0 * random_f64(rng) - 1.0;
        let r2 = x1 * x1 + x2 * x2;
        if r2 < 1.0 && r2 != 0.0 {
            let f = libm::sqrt(-2.0 * libm::log(r2) / r2);
            return (f * x1, f * x2);
        }
    }
}
