//! A seeded, thread-independent choice of sample indices (SplitMix64), so that the same seed
//! gives the same table bytes on any machine and thread count.

/// SplitMix64 step (Steele, Lea & Flood 2014).
fn split_mix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A seed derived from a base seed and a list of keys (ghost, zone, wavelength).
pub fn derived_seed(seed: u64, keys: &[u64]) -> u64 {
    let mut state = seed;
    for key in keys {
        state ^= key.wrapping_mul(0xD6E8_FEB8_6659_FD93);
        split_mix(&mut state);
    }
    state
}

/// `count` distinct indices of `0..len`, sorted, chosen uniformly by a partial
/// Fisher–Yates shuffle seeded with `seed`. All indices when `count ≥ len`.
pub fn subsample_indices(len: usize, count: usize, seed: u64) -> Vec<usize> {
    let mut indices: Vec<usize> = (0..len).collect();
    if count >= len {
        return indices;
    }
    let mut state = seed;
    for i in 0..count {
        let j = i + (split_mix(&mut state) % (len - i) as u64) as usize;
        indices.swap(i, j);
    }
    indices.truncate(count);
    indices.sort_unstable();
    indices
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subsamples_are_distinct_sorted_and_reproducible() {
        let a = subsample_indices(6400, 1600, 7);
        assert_eq!(a.len(), 1600);
        assert!(a.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(a, subsample_indices(6400, 1600, 7));
        assert_ne!(a, subsample_indices(6400, 1600, 8));
        assert_eq!(subsample_indices(10, 20, 1), (0..10).collect::<Vec<_>>());
        assert_ne!(derived_seed(1, &[2, 3]), derived_seed(1, &[3, 2]));
    }
}
