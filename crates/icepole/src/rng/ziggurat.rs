//! Fast standard normal draws: Marsaglia and Tsang's ziggurat with 256 layers.

use rand_core::Rng;

use super::random_f64;

/// Layers of the ziggurat.
const LAYERS: usize = 256;
/// Where the base layer's tail begins, for 256 layers (Marsaglia and Tsang, 2000).
const TAIL_START: f64 = 3.654_152_885_361_009;
/// The area of every layer, base layer and tail included.
const LAYER_AREA: f64 = 0.004_928_673_233_99;
/// `2^-52`, turning 52 random bits into `[0, 1)`.
const UNIT_52: f64 = 1.0 / 4_503_599_627_370_496.0;

/// `exp(-x^2 / 2)`, the unnormalised normal density.
fn density(x: f64) -> f64 {
    libm::exp(-0.5 * x * x)
}

/// Standard normal numbers by the ziggurat method (Marsaglia and Tsang, "The Ziggurat Method
/// for Generating Random Variables", 2000), about four times faster than the polar method.
///
/// The density is covered by 256 horizontal layers of equal area; layer `i` spans
/// `[0, x[i])`. One 64-bit draw picks a layer (8 bits), a sign (1 bit) and a position (52
/// bits); about 99% of draws fall inside the part of their layer that lies under the curve
/// and are returned at once. The rest are settled with an extra uniform against the density
/// (the wedge) or, in the base layer, by Marsaglia's exponential method for the tail beyond
/// `r = 3.654`. The tables are built once, with `libm`, so the numbers are the same natively and
/// in WebAssembly. These are not NumPy's `Generator.standard_normal` numbers (NumPy's tables
/// differ); [`NormalSampler`](super::NormalSampler) reproduces NumPy's legacy `randn`.
///
/// ```
/// use icepole::rng::{Pcg64, Ziggurat};
/// use rand_core::SeedableRng;
///
/// let ziggurat = Ziggurat::new();
/// let mut rng = Pcg64::seed_from_u64(1);
/// let draws: Vec<f64> = (0..10_000).map(|_| ziggurat.sample(&mut rng)).collect();
/// let mean = draws.iter().sum::<f64>() / 10_000.0;
/// let variance = draws.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 10_000.0;
/// assert!(mean.abs() < 0.03 && (variance - 1.0).abs() < 0.05);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Ziggurat {
    /// `x[i]`: the right edge of layer `i`; `x[0] = v / f(r)` (the base layer's rectangle
    /// stretched to hold the tail's area), `x[1] = r`, decreasing to `x[256] = 0`.
    x: [f64; LAYERS + 1],
    /// `density(x[i])`: the heights where the layers meet.
    f: [f64; LAYERS + 1],
}

impl Default for Ziggurat {
    fn default() -> Self {
        Self::new()
    }
}

impl Ziggurat {
    /// Builds the tables (256 square roots, logarithms and exponentials).
    pub fn new() -> Self {
        let mut x = [0.0; LAYERS + 1];
        x[0] = LAYER_AREA / density(TAIL_START);
        x[1] = TAIL_START;
        for i in 1..LAYERS - 1 {
            // Layer i has area v = x[i] (f(x[i+1]) - f(x[i])), so f(x[i+1]) = v / x[i] + f(x[i]).
            x[i + 1] = libm::sqrt(-2.0 * libm::log(LAYER_AREA / x[i] + density(x[i])));
        }
        x[LAYERS] = 0.0;
        let f = x.map(density);
        Self { x, f }
    }

    /// One standard normal number.
    #[inline]
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> f64 {
        loop {
            let bits = rng.next_u64();
            let layer = (bits & 0xff) as usize;
            let negative = bits & 0x100 != 0;
            let position = (bits >> 12) as f64 * UNIT_52;
            let x = position * self.x[layer];
            let signed = |v: f64| if negative { -v } else { v };
            if x < self.x[layer + 1] {
                return signed(x);
            }
            if layer == 0 {
                return signed(self.tail(rng));
            }
            // The wedge between the curve and the inner rectangle: accept under the density.
            let y = self.f[layer] + random_f64(rng) * (self.f[layer + 1] - self.f[layer]);
            if y < density(x) {
                return signed(x);
            }
        }
    }

    /// A draw from the normal tail beyond `r` (Marsaglia, 1964).
    #[cold]
    fn tail<R: Rng + ?Sized>(&self, rng: &mut R) -> f64 {
        loop {
            // 1 - u lies in (0, 1], so the logarithms are finite.
            let a = -libm::log(1.0 - random_f64(rng)) / TAIL_START;
            let b = -libm::log(1.0 - random_f64(rng));
            if b + b > a * a {
                return TAIL_START + a;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_have_equal_area_and_close_at_zero() {
        let z = Ziggurat::new();
        // The top layer, [0, x[255]) by [f(x[255]), 1], must have the same area v.
        let top = z.x[LAYERS - 1] * (1.0 - z.f[LAYERS - 1]);
        assert!((top - LAYER_AREA).abs() < 1e-9, "top layer area {top}");
        assert!(z.x.windows(2).skip(1).all(|w| w[0] > w[1]));
    }
}
