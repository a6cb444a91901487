//! The lesson's summary line, `Rewards: [ 4.  5. 19. 65. ...]`: the goal counts per tenth of
//! the run, printed as the lesson's `print("Rewards: {0}".format(num_Gs))` prints its NumPy
//! float array.

use core::fmt;

/// Whole numbers displayed as NumPy prints a float array of them: `[ 4.  5. 19. 65.]`, each
/// right-aligned to the widest. (NumPy wraps an array's text at 75 characters; ten counts of at
/// most 10,000, the most a tenth of the longest run can hold, stay within 71.)
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NumpyWholeFloats<'a>(pub &'a [usize]);

impl fmt::Display for NumpyWholeFloats<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let width = self.0.iter().map(|v| digits(*v) + 1).max().unwrap_or(0);
        f.write_str("[")?;
        for (i, v) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(" ")?;
            }
            write!(f, "{:>pad$}{v}.", "", pad = width - digits(*v) - 1)?;
        }
        f.write_str("]")
    }
}

fn digits(mut v: usize) -> usize {
    let mut n = 1;
    while v >= 10 {
        v /= 10;
        n += 1;
    }
    n
}

/// The lesson's line for `counts`: `Rewards: [ 4.  5. ...]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RewardsLine<'a>(pub &'a [usize]);

impl fmt::Display for RewardsLine<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Rewards: {}", NumpyWholeFloats(self.0))
    }
}

#[cfg(test)]
mod tests {
    use alloc::string::ToString;

    use super::*;

    #[test]
    fn formats_like_numpy() {
        let f = |v: &[usize]| NumpyWholeFloats(v).to_string();
        assert_eq!(f(&[4, 5, 6, 19, 44]), "[ 4.  5.  6. 19. 44.]");
        assert_eq!(f(&[1, 49, 200]), "[  1.  49. 200.]");
        assert_eq!(f(&[]), "[]");
        assert_eq!(RewardsLine(&[0, 10]).to_string(), "Rewards: [ 0. 10.]");
    }
}
