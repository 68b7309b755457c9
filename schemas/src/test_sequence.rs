//! A fixed, dependency-free sequence of pseudo-random numbers for the tests of this crate.

/// xorshift64* (Vigna 2016): the same sequence from the same seed on every machine.
pub(crate) struct Sequence(pub(crate) u64);

impl Sequence {
    /// The next 64 bits.
    pub(crate) fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
}
