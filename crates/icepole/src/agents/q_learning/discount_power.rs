//! `gamma^t` for the discounted return, correctly rounded: the double nearest the exact
//! power. Python's `gamma**t` (the C library's `pow`) gives that value for the lesson's
//! discounts, so a run's returns are Python's bit for bit, not just within an ulp of them, and
//! an exported script prints the very same numbers.
//!
//! The power is taken by squaring in double-double arithmetic (Dekker's exact products, about
//! 106 bits), then rounded once; with at most 2 log2(t) products the error stays near 2^-100
//! relative, far below the half-ulp that decides the rounding.

/// `x^n`, correctly rounded, for `0 <= x <= 1` (discounts); other finite `x` get a result
/// within an ulp unless the power under- or overflows.
pub fn discount_power(x: f64, n: u64) -> f64 {
    let mut result = (1.0, 0.0);
    let mut base = (x, 0.0);
    let mut n = n;
    while n > 0 {
        if n & 1 == 1 {
            result = mul(result, base);
        }
        n >>= 1;
        if n > 0 {
            base = mul(base, base);
        }
    }
    result.0 + result.1
}

/// Splits `a` into a high part of 26 bits and the rest, exactly (Veltkamp).
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let high = c - (c - a);
    (high, a - high)
}

/// `a * b` as an exact pair `(product, error)` (Dekker), with no fused multiply-add so every
/// target computes the same bits.
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let err = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, err)
}

/// The double-double product of `a` and `b`, renormalised.
fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (p, mut e) = two_product(a.0, b.0);
    e += a.0 * b.1 + a.1 * b.0;
    let s = p + e;
    (s, e - (s - p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powers_are_the_doubles_nearest_the_exact_values() {
        // Python: repr(float(Fraction(g) ** t)), the correctly rounded value, and g ** t.
        assert_eq!(discount_power(0.95, 20), 0.3584859224085419);
        assert_eq!(discount_power(0.9, 4), 0.6561);
        assert_eq!(discount_power(0.95, 50), 0.07694497527671315);
        assert_eq!(discount_power(0.99, 77), 0.46122196741809546);
        assert_eq!(discount_power(0.95, 0), 1.0);
        assert_eq!(discount_power(0.0, 0), 1.0);
        assert_eq!(discount_power(0.0, 3), 0.0);
        assert_eq!(discount_power(1.0, 1_000_000), 1.0);
        // libm's pow is an ulp off here, which is what this function is for.
        assert_ne!(libm::pow(0.95, 20.0), 0.3584859224085419);
    }
}
