//! Descriptions of what an agent may do and see, in Gymnasium's terms (`Discrete`, `Box`).

use alloc::vec::Vec;
use core::fmt;
use core::num::{NonZeroU64, NonZeroUsize};

use rand_core::Rng;

use crate::rng::integers;

/// Gymnasium's `Discrete(n)`: the integers `0..n`.
///
/// ```
/// use icepole::env::space::Discrete;
/// use icepole::rng::Pcg64;
/// use rand_core::SeedableRng;
///
/// let space = Discrete::new(4).unwrap();
/// assert_eq!(space.to_string(), "Discrete(4)");
/// let mut rng = Pcg64::seed_from_u64(0);
/// // Gymnasium: Discrete(4, seed=0).sample() == 3
/// assert_eq!(space.sample(&mut rng), 3);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Discrete {
    n: NonZeroU64,
}

impl Discrete {
    /// `Discrete(n)`; `None` for `n == 0`, which Gymnasium rejects too.
    pub fn new(n: usize) -> Option<Self> {
        NonZeroU64::new(n as u64).map(|n| Self { n })
    }

    /// `Discrete(n)` for an `n` known to be positive.
    pub fn from_nonzero(n: NonZeroUsize) -> Self {
        Self {
            n: NonZeroU64::MIN.saturating_add(n.get() as u64 - 1),
        }
    }

    /// The number of elements.
    pub fn n(&self) -> usize {
        self.n.get() as usize
    }

    /// Whether `x` is in the space.
    pub fn contains(&self, x: usize) -> bool {
        (x as u64) < self.n.get()
    }

    /// A uniform element, drawn as Gymnasium's `Discrete.sample()` (`np_random.integers(n)`).
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        integers(rng, self.n) as usize
    }
}

impl fmt::Display for Discrete {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Discrete({})", self.n)
    }
}

/// Gymnasium's `Box(low, high)`: vectors whose elements lie within per-element bounds (which
/// may be infinite). Only described here, for display; bounds are kept as `f64`.
///
/// ```
/// use icepole::env::space::BoxSpace;
///
/// let space = BoxSpace::new(vec![-1.0, f64::NEG_INFINITY], vec![1.0, f64::INFINITY]).unwrap();
/// assert_eq!(space.to_string(), "Box([-1, -inf], [1, inf], (2,))");
/// assert!(space.contains(&[0.5, 1e30]));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BoxSpace {
    low: Vec<f64>,
    high: Vec<f64>,
}

impl BoxSpace {
    /// A box with these bounds; `None` if their lengths differ, a bound is NaN, or
    /// `low > high` somewhere.
    pub fn new(low: Vec<f64>, high: Vec<f64>) -> Option<Self> {
        let valid = low.len() == high.len()
            && low
                .iter()
                .zip(&high)
                .all(|(l, h)| !l.is_nan() && !h.is_nan() && l <= h);
        valid.then_some(Self { low, high })
    }

    /// The lower bounds.
    pub fn low(&self) -> &[f64] {
        &self.low
    }

    /// The upper bounds.
    pub fn high(&self) -> &[f64] {
        &self.high
    }

    /// The number of elements (the shape is one-dimensional).
    pub fn dimension(&self) -> usize {
        self.low.len()
    }

    /// Whether every element of `x` lies within its bounds.
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.low.len()
            && x.iter()
                .zip(self.low.iter().zip(&self.high))
                .all(|(v, (l, h))| l <= v && v <= h)
    }
}

impl fmt::Display for BoxSpace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = |f: &mut fmt::Formatter<'_>, values: &[f64]| {
            f.write_str("[")?;
            for (i, v) in values.iter().enumerate() {
                if i > 0 {
                    f.write_str(", ")?;
                }
                if v.is_infinite() {
                    f.write_str(if *v > 0.0 { "inf" } else { "-inf" })?;
                } else {
                    write!(f, "{v}")?;
                }
            }
            f.write_str("]")
        };
        f.write_str("Box(")?;
        list(f, &self.low)?;
        f.write_str(", ")?;
        list(f, &self.high)?;
        write!(f, ", ({},))", self.low.len())
    }
}

/// Either kind of space, for code (such as the UI) that shows any environment's spaces.
#[derive(Debug, Clone, PartialEq)]
pub enum Space {
    /// A finite set of integers.
    Discrete(Discrete),
    /// A box of real vectors.
    Box(BoxSpace),
}

impl fmt::Display for Space {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Discrete(space) => space.fmt(f),
            Self::Box(space) => space.fmt(f),
        }
    }
}

/// An environment that describes its action and observation spaces.
pub trait Spaces {
    /// What the agent may do.
    fn action_space(&self) -> Space;
    /// What the agent sees.
    fn observation_space(&self) -> Space;
}
