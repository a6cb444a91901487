//! NumPy's `SeedSequence`: turns a small integer seed into well-mixed state words.

use alloc::vec::Vec;

const POOL_SIZE: usize = 4;
const INIT_A: u32 = 0x43b0_d7e5;
const MULT_A: u32 = 0x931e_8875;
const INIT_B: u32 = 0x8b51_f9dd;
const MULT_B: u32 = 0x58f3_8ded;
const MIX_MULT_L: u32 = 0xca01_f9dd;
const MIX_MULT_R: u32 = 0x4973_f715;
const XSHIFT: u32 = 16;

/// NumPy's `SeedSequence(entropy)` for an integer `entropy` and no spawn key.
///
/// Only the entropy pool is kept, which is all `generate_state` needs.
///
/// ```
/// use icepole::rng::SeedSequence;
///
/// // np.random.SeedSequence(0).generate_state(2, np.uint64)
/// let words = SeedSequence::new(0).generate_state_u64::<2>();
/// assert_eq!(words, [0xdb2c_d7e7_b0f4_78be, 0xabf4_641a_2c71_ba49]);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SeedSequence {
    pool: [u32; POOL_SIZE],
}

/// One step of NumPy's `hashmix`, which also advances the running hash constant.
fn hashmix(value: u32, hash_const: &mut u32) -> u32 {
    let mut value = value ^ *hash_const;
    *hash_const = hash_const.wrapping_mul(MULT_A);
    value = value.wrapping_mul(*hash_const);
    value ^ (value >> XSHIFT)
}

fn mix(x: u32, y: u32) -> u32 {
    let result = MIX_MULT_L
        .wrapping_mul(x)
        .wrapping_sub(MIX_MULT_R.wrapping_mul(y));
    result ^ (result >> XSHIFT)
}

impl SeedSequence {
    /// Mixes `entropy` into the pool as NumPy does for `SeedSequence(entropy)`.
    pub fn new(entropy: u128) -> Self {
        Self::from_words(&entropy_words(entropy))
    }

    /// Mixes arbitrary 32-bit entropy words (least significant first), as NumPy does for an
    /// array or a large integer.
    pub fn from_words(entropy: &[u32]) -> Self {
        let mut pool = [0u32; POOL_SIZE];
        let mut hash_const = INIT_A;
        for (i, slot) in pool.iter_mut().enumerate() {
            *slot = hashmix(entropy.get(i).copied().unwrap_or(0), &mut hash_const);
        }
        for src in 0..POOL_SIZE {
            for dst in 0..POOL_SIZE {
                if src != dst {
                    let hashed = hashmix(pool[src], &mut hash_const);
                    pool[dst] = mix(pool[dst], hashed);
                }
            }
        }
        for &word in entropy.iter().skip(POOL_SIZE) {
            for slot in pool.iter_mut() {
                let hashed = hashmix(word, &mut hash_const);
                *slot = mix(*slot, hashed);
            }
        }
        Self { pool }
    }

    /// `generate_state(N, np.uint32)`.
    pub fn generate_state_u32<const N: usize>(&self) -> [u32; N] {
        let mut out = [0u32; N];
        let mut hash_const = INIT_B;
        for (i, slot) in out.iter_mut().enumerate() {
            let mut value = self.pool[i % POOL_SIZE] ^ hash_const;
            hash_const = hash_const.wrapping_mul(MULT_B);
            value = value.wrapping_mul(hash_const);
            *slot = value ^ (value >> XSHIFT);
        }
        out
    }

    /// `generate_state(N, np.uint64)`: pairs of 32-bit words, little-endian, as NumPy's view.
    pub fn generate_state_u64<const N: usize>(&self) -> [u64; N] {
        let mut out = [0u64; N];
        let mut hash_const = INIT_B;
        let mut word = |i: usize| {
            let mut value = self.pool[i % POOL_SIZE] ^ hash_const;
            hash_const = hash_const.wrapping_mul(MULT_B);
            value = value.wrapping_mul(hash_const);
            u64::from(value ^ (value >> XSHIFT))
        };
        for (i, slot) in out.iter_mut().enumerate() {
            let low = word(2 * i);
            let high = word(2 * i + 1);
            *slot = low | (high << 32);
        }
        out
    }
}

/// NumPy's `_coerce_to_uint32_array` for a non-negative integer: 32-bit words, least
/// significant first, and `[0]` for zero.
fn entropy_words(mut entropy: u128) -> Vec<u32> {
    let mut words = Vec::new();
    loop {
        words.push(entropy as u32);
        entropy >>= 32;
        if entropy == 0 {
            return words;
        }
    }
}
