//! Deterministic pseudo-random numbers (SplitMix64, Steele, Lea & Flood,
//! "Fast splittable pseudorandom number generators", OOPSLA 2014). Written out
//! here so that a seed gives the same run on every platform and version.

/// A SplitMix64 generator.
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// A generator for one `(stream, a, b)` triple, independent of call order:
    /// used so that the noise on food `b` in frame `a` does not depend on what
    /// else was drawn.
    pub fn for_key(stream: u64, a: u64, b: u64) -> Self {
        let mut mixer = SplitMix64::new(stream ^ 0x6a09_e667_f3bc_c908);
        let first = mixer.next_u64() ^ a.wrapping_mul(0x9e37_79b9_7f4a_7c15);
        let mut mixer = SplitMix64::new(first);
        let second = mixer.next_u64() ^ b.wrapping_mul(0xc2b2_ae3d_27d4_eb4f);
        SplitMix64::new(second)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)` with 53 random bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[low, high)`.
    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }

    /// Standard normal by the Box–Muller transform.
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit();
        let u2 = self.unit();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// A direction uniform on the unit sphere.
    pub fn unit_vector(&mut self) -> crate::geometry::Vec3 {
        let z = self.uniform(-1.0, 1.0);
        let phi = self.uniform(0.0, std::f64::consts::TAU);
        let r = (1.0 - z * z).max(0.0).sqrt();
        crate::geometry::Vec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

/// Unit-variance measurement noise for food `item` in frame `frame`, the same
/// draw whatever the noise level, so that errors can be compared across levels.
pub fn unit_observation_noise(seed: u64, frame: u64, item: u64) -> crate::geometry::Vec3 {
    let mut rng = SplitMix64::for_key(seed, frame, item);
    crate::geometry::Vec3::new(rng.normal(), rng.normal(), rng.normal())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_sequence_and_moments_are_plausible() {
        let mut a = SplitMix64::new(7);
        let mut b = SplitMix64::new(7);
        for _ in 0..100 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        let mut rng = SplitMix64::new(11);
        let n = 100_000;
        let samples: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
        let mean = samples.iter().sum::<f64>() / n as f64;
        let variance = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.02, "{mean}");
        assert!((variance - 1.0).abs() < 0.02, "{variance}");
    }

    #[test]
    fn keyed_noise_depends_only_on_its_key() {
        assert_eq!(
            unit_observation_noise(1, 5, 9),
            unit_observation_noise(1, 5, 9)
        );
        assert_ne!(
            unit_observation_noise(1, 5, 9),
            unit_observation_noise(1, 9, 5)
        );
        assert_ne!(
            unit_observation_noise(1, 5, 9),
            unit_observation_noise(2, 5, 9)
        );
    }
}
