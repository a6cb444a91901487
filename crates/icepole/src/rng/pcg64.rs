//! NumPy's PCG64 bit generator (128-bit LCG with XSL-RR output).

use core::convert::Infallible;

use rand_core::{SeedableRng, TryRng};

use super::SeedSequence;

/// The 128-bit LCG multiplier of PCG64 (`PCG_DEFAULT_MULTIPLIER_128`).
const MULTIPLIER: u128 = 0x2360_ed05_1fc6_5da4_4385_df64_9fcc_f645;

/// NumPy's `PCG64` bit generator, bit for bit.
///
/// [`Pcg64`]'s `seed_from_u64` matches `np.random.default_rng(seed)` and Gymnasium's
/// `reset(seed=seed)`. `next_u32` matches NumPy's too: it hands out the low half of a 64-bit
/// draw and keeps the high half for the next call, as NumPy's `pcg64_next32` does.
///
/// ```
/// use icepole::rng::Pcg64;
/// use rand_core::{Rng, SeedableRng};
///
/// let mut rng = Pcg64::seed_from_u64(0);
/// // np.random.PCG64(0).random_raw()
/// assert_eq!(rng.next_u64(), 0xa30f_ebcf_d9c2_825f);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pcg64 {
    state: u128,
    increment: u128,
    /// The high half of the last 64-bit draw, not yet handed out by `next_u32`.
    spare_u32: Option<u32>,
}

impl Pcg64 {
    /// PCG's `srandom_r(initstate, initseq)`.
    pub fn from_state_and_sequence(initstate: u128, initseq: u128) -> Self {
        let mut rng = Self {
            state: 0,
            increment: (initseq << 1) | 1,
            spare_u32: None,
        };
        rng.advance_state();
        rng.state = rng.state.wrapping_add(initstate);
        rng.advance_state();
        rng
    }

    /// The generator NumPy builds from a `SeedSequence`: four 64-bit state words give
    /// `initstate = s0:s1` and `initseq = s2:s3`.
    pub fn from_seed_sequence(seed_sequence: &SeedSequence) -> Self {
        let words = seed_sequence.generate_state_u64::<4>();
        Self::from_words(words)
    }

    fn from_words(words: [u64; 4]) -> Self {
        let initstate = (u128::from(words[0]) << 64) | u128::from(words[1]);
        let initseq = (u128::from(words[2]) << 64) | u128::from(words[3]);
        Self::from_state_and_sequence(initstate, initseq)
    }

    #[inline]
    fn advance_state(&mut self) {
        self.state = self
            .state
            .wrapping_mul(MULTIPLIER)
            .wrapping_add(self.increment);
    }

    /// One 64-bit output: advance, then XSL-RR on the new state.
    #[inline]
    fn next_raw(&mut self) -> u64 {
        self.advance_state();
        let rotation = (self.state >> 122) as u32;
        let folded = ((self.state >> 64) as u64) ^ (self.state as u64);
        folded.rotate_right(rotation)
    }
}

impl TryRng for Pcg64 {
    type Error = Infallible;

    #[inline]
    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        if let Some(spare) = self.spare_u32.take() {
            return Ok(spare);
        }
        let draw = self.next_raw();
        self.spare_u32 = Some((draw >> 32) as u32);
        Ok(draw as u32)
    }

    #[inline]
    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        Ok(self.next_raw())
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        rand_core::utils::fill_bytes_via_next_word(dst, || self.try_next_u64())
    }
}

impl SeedableRng for Pcg64 {
    /// The four 64-bit words that `SeedSequence.generate_state(4, np.uint64)` would give,
    /// little-endian.
    type Seed = [u8; 32];

    fn from_seed(seed: [u8; 32]) -> Self {
        let mut words = [0u64; 4];
        for (word, bytes) in words.iter_mut().zip(seed.chunks_exact(8)) {
            let mut le = [0u8; 8];
            le.copy_from_slice(bytes);
            *word = u64::from_le_bytes(le);
        }
        Self::from_words(words)
    }

    /// `np.random.default_rng(seed)`: PCG64 seeded through `SeedSequence(seed)`.
    fn seed_from_u64(seed: u64) -> Self {
        Self::from_seed_sequence(&SeedSequence::new(u128::from(seed)))
    }
}
