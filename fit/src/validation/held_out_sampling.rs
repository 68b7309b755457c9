//! Held-out samples: incidence angles between the table's zone centres (midpoints plus
//! seeded random ones) and jittered pupil positions that never coincide with the training
//! grid (which spans the domain edge to edge at `−1 + 2i/(G − 1)`).

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny seeded generator, the same sequence on
/// every machine and thread count.
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator started at `seed`.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in [0, 1) with 53 random bits.
    pub fn next_unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A seed for one (ghost, angle, wavelength) derived from the base seed.
pub fn sample_seed(seed: u64, keys: &[u64]) -> u64 {
    let mut generator = SplitMix64::new(seed);
    for key in keys {
        generator.state ^= key.wrapping_mul(0xD6E8_FEB8_6659_FD93);
        generator.next_u64();
    }
    generator.state
}

/// Held-out incidence angles, degrees, sorted: the midpoint between every pair of
/// neighbouring zone centres, plus `random_count` angles drawn uniformly over the zone
/// range with `seed` (a drawn angle within 1 % of its interval's width of a zone centre is
/// moved to the middle of its interval, so that no held-out angle is a training angle).
/// A single-zone table gets its centre only (there is nothing between centres).
pub fn held_out_angles_deg(zone_angles_deg: &[f32], random_count: usize, seed: u64) -> Vec<f64> {
    let zones: Vec<f64> = zone_angles_deg.iter().map(|&a| a as f64).collect();
    if zones.len() < 2 {
        return zones;
    }
    let mut angles: Vec<f64> = zones.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    let [first, last] = [zones[0], zones[zones.len() - 1]];
    let mut generator = SplitMix64::new(seed ^ 0xA11C_E5ED);
    for _ in 0..random_count {
        let angle = first + (last - first) * generator.next_unit();
        // The interval holding the angle (zone gaps may differ: refined zones).
        let interval = zones
            .partition_point(|&zone| zone <= angle)
            .saturating_sub(1)
            .min(zones.len() - 2);
        let spacing = zones[interval + 1] - zones[interval];
        let offset = (angle - zones[interval]).min(zones[interval + 1] - angle);
        angles.push(if offset < 0.01 * spacing {
            0.5 * (zones[interval] + zones[interval + 1])
        } else {
            angle
        });
    }
    angles.sort_by(f64::total_cmp);
    angles
}

/// `n × n` jittered normalized pupil positions (x_p, y_p) in (−1, 1)²: one uniform random
/// point inside each cell of an n × n partition of the square, row-major (row along y).
pub fn jittered_pupil_samples(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut generator = SplitMix64::new(seed);
    let cell = 2.0 / n.max(1) as f64;
    let mut samples = Vec::with_capacity(n * n);
    for row in 0..n {
        for column in 0..n {
            let x = -1.0 + cell * (column as f64 + generator.next_unit());
            let y = -1.0 + cell * (row as f64 + generator.next_unit());
            samples.push([x, y]);
        }
    }
    samples
}

/// Jittered normalized positions in the ring between the unit square and the square
/// [−scale, scale]²: the cells of an m × m partition of the larger square (m = ⌈n · scale⌉,
/// so cells are about as large as those of [`jittered_pupil_samples`]) that lie outside
/// (−1, 1)², one jittered point each.
pub struct RingSamples {
    /// Cells per axis of the partition of [−scale, scale]².
    pub per_axis: usize,
    /// The samples, row-major.
    pub samples: Vec<[f64; 2]>,
}

/// See [`RingSamples`].
pub fn ring_pupil_samples(n: usize, scale: f64, seed: u64) -> RingSamples {
    let m = ((n.max(1) as f64 * scale).ceil() as usize).max(1);
    let mut generator = SplitMix64::new(seed);
    let cell = 2.0 * scale / m as f64;
    let mut samples = Vec::new();
    for row in 0..m {
        for column in 0..m {
            let x = -scale + cell * (column as f64 + generator.next_unit());
            let y = -scale + cell * (row as f64 + generator.next_unit());
            if x.abs() >= 1.0 || y.abs() >= 1.0 {
                samples.push([x, y]);
            }
        }
    }
    RingSamples {
        per_axis: m,
        samples,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn held_out_angles_lie_strictly_between_zone_centres() {
        let zones: Vec<f32> = (0..5).map(|i| i as f32 * 10.0).collect();
        let angles = held_out_angles_deg(&zones, 20, 7);
        assert_eq!(angles.len(), 4 + 20);
        for angle in &angles {
            assert!((0.0..=40.0).contains(angle), "{angle}");
            let nearest = zones
                .iter()
                .map(|&z| (z as f64 - angle).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(nearest >= 0.1 - 1e-12, "{angle} is a zone centre");
        }
        assert!(angles.contains(&5.0) && angles.contains(&35.0));
        assert_eq!(angles, held_out_angles_deg(&zones, 20, 7));
        assert_ne!(angles, held_out_angles_deg(&zones, 20, 8));
    }

    /// Refined zones (gaps 10°, 5°, 2.5°): the midpoint of every gap, and drawn angles kept
    /// 1 % of their own interval's width from a centre.
    #[test]
    fn held_out_angles_follow_uneven_zone_gaps() {
        let zones = [0.0f32, 10.0, 15.0, 17.5, 20.0];
        let angles = held_out_angles_deg(&zones, 400, 3);
        for midpoint in [5.0, 12.5, 16.25, 18.75] {
            assert!(angles.contains(&midpoint), "{midpoint} missing");
        }
        for angle in &angles {
            let upper = zones.iter().position(|&z| z as f64 > *angle).unwrap();
            let width = (zones[upper] - zones[upper - 1]) as f64;
            let nearest = (angle - zones[upper - 1] as f64).min(zones[upper] as f64 - angle);
            assert!(
                nearest >= 0.01 * width - 1e-12,
                "{angle} within {width}° interval"
            );
        }
    }

    #[test]
    fn ring_samples_lie_outside_the_domain_and_inside_the_scaled_square() {
        let ring = ring_pupil_samples(24, 1.25, 5);
        assert_eq!(ring.per_axis, 30);
        assert!(!ring.samples.is_empty());
        for [x, y] in &ring.samples {
            assert!(x.abs().max(y.abs()) >= 1.0 && x.abs().max(y.abs()) <= 1.25);
        }
        // The ring's share of the cells is about its share of the area, 1 − 1/1.25².
        let share = ring.samples.len() as f64 / (30 * 30) as f64;
        assert!((share - (1.0 - 1.0 / 1.5625)).abs() < 0.05, "{share}");
    }

    #[test]
    fn jittered_samples_fill_every_cell_and_miss_the_training_grid() {
        let n = 8;
        let samples = jittered_pupil_samples(n, 3);
        assert_eq!(samples.len(), n * n);
        for (index, [x, y]) in samples.iter().enumerate() {
            let (row, column) = (index / n, index % n);
            let cell = 2.0 / n as f64;
            assert!(*x >= -1.0 + cell * column as f64 && *x < -1.0 + cell * (column + 1) as f64);
            assert!(*y >= -1.0 + cell * row as f64 && *y < -1.0 + cell * (row + 1) as f64);
            for g in 0..48 {
                let training = -1.0 + 2.0 * g as f64 / 47.0;
                assert!((x - training).abs() > 1e-9 || (y - training).abs() > 1e-9);
            }
        }
    }
}
