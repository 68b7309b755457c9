//! Turning a table's wavelengths into RGB weights, so that any number of wavelengths gives
//! a correct colour.
//!
//! Each wavelength stands for a band of the visible range [380, 780] nm (widened to hold
//! every wavelength): from the midpoint with its lower neighbour to the midpoint with its
//! upper one. Its weight is the band's integral of the CIE matching functions, in linear
//! sRGB, divided per channel by the integral over the whole range: an equal-energy white
//! light through a ghost with the same τ at every wavelength renders as RGB (1, 1, 1) times
//! its irradiance, whatever the wavelengths (one wavelength renders grey).

use crate::cie_colour::{colour_matching, xyz_to_linear_srgb};

/// Lower and upper end of the visible range, nm.
pub const VISIBLE_RANGE_NM: [f64; 2] = [380.0, 780.0];

/// Integration step of the band integrals, nm.
const STEP_NM: f64 = 0.25;

/// RGB weight of each wavelength, in the table's wavelength order.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralWeights {
    /// Linear sRGB weight per wavelength; the weights sum to (1, 1, 1).
    pub rgb: Vec<[f32; 3]>,
}

impl SpectralWeights {
    /// The weights of `wavelengths_nm` (distinct, positive).
    pub fn new(wavelengths_nm: &[f32]) -> SpectralWeights {
        let mut order: Vec<usize> = (0..wavelengths_nm.len()).collect();
        order.sort_by(|&a, &b| wavelengths_nm[a].total_cmp(&wavelengths_nm[b]));
        let sorted: Vec<f64> = order.iter().map(|&i| wavelengths_nm[i] as f64).collect();
        let low = VISIBLE_RANGE_NM[0].min(sorted.first().copied().unwrap_or(380.0));
        let high = VISIBLE_RANGE_NM[1].max(sorted.last().copied().unwrap_or(780.0));
        let mut band_rgb = vec![[0.0f64; 3]; wavelengths_nm.len()];
        for (rank, &index) in order.iter().enumerate() {
            let start = if rank == 0 {
                low
            } else {
                0.5 * (sorted[rank - 1] + sorted[rank])
            };
            let end = if rank + 1 == sorted.len() {
                high
            } else {
                0.5 * (sorted[rank] + sorted[rank + 1])
            };
            band_rgb[index] = xyz_to_linear_srgb(band_integral(start, end));
        }
        let total = xyz_to_linear_srgb(band_integral(low, high));
        let rgb = band_rgb
            .iter()
            .map(|band| std::array::from_fn(|c| (band[c] / total[c]) as f32))
            .collect();
        SpectralWeights { rgb }
    }
}

/// ∫ (x̄, ȳ, z̄) dλ over [start, end] nm, midpoint rule with steps of about [`STEP_NM`].
fn band_integral(start: f64, end: f64) -> [f64; 3] {
    let steps = ((end - start) / STEP_NM).round().max(1.0) as usize;
    let step = (end - start) / steps as f64;
    let mut sum = [0.0; 3];
    for i in 0..steps {
        let value = colour_matching(start + (i as f64 + 0.5) * step);
        for c in 0..3 {
            sum[c] += value[c] * step;
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    fn channel_sums(weights: &SpectralWeights) -> [f64; 3] {
        let mut sum = [0.0; 3];
        for w in &weights.rgb {
            for c in 0..3 {
                sum[c] += w[c] as f64;
            }
        }
        sum
    }

    #[test]
    fn weights_of_any_wavelength_set_sum_to_white() {
        let sets: [&[f32]; 4] = [
            &[550.0],
            &[475.0, 550.0, 650.0],
            &[650.0, 450.0],
            &[
                400.0, 430.0, 460.0, 490.0, 520.0, 550.0, 580.0, 610.0, 640.0, 700.0,
            ],
        ];
        for set in sets {
            let sums = channel_sums(&SpectralWeights::new(set));
            for c in sums {
                assert!((c - 1.0).abs() < 2e-3, "{set:?}: {sums:?}");
            }
        }
    }

    #[test]
    fn one_wavelength_is_grey_and_bands_have_their_hue() {
        assert_eq!(SpectralWeights::new(&[550.0]).rgb[0], [1.0, 1.0, 1.0]);
        let rgb = SpectralWeights::new(&[450.0, 550.0, 650.0]).rgb;
        assert!(
            rgb[0][2] > rgb[0][0] && rgb[0][2] > rgb[0][1],
            "blue {:?}",
            rgb[0]
        );
        assert!(
            rgb[1][1] > rgb[1][0] && rgb[1][1] > rgb[1][2],
            "green {:?}",
            rgb[1]
        );
        assert!(
            rgb[2][0] > rgb[2][1] && rgb[2][0] > rgb[2][2],
            "red {:?}",
            rgb[2]
        );
    }

    #[test]
    fn the_weights_follow_the_table_order() {
        let forward = SpectralWeights::new(&[450.0, 650.0]).rgb;
        let backward = SpectralWeights::new(&[650.0, 450.0]).rgb;
        assert_eq!(forward[0], backward[1]);
        assert_eq!(forward[1], backward[0]);
    }
}
