//! CIE 1931 2° colour matching functions and the conversion from XYZ to linear sRGB.
//!
//! The matching functions are the multi-lobe piecewise Gaussian fit of Wyman, Sloan &
//! Shirley, "Simple Analytic Approximations to the CIE XYZ Color Matching Functions",
//! JCGT 2(2), 2013 (their equation 2); the matrix is IEC 61966-2-1 (sRGB, D65).

/// A Gaussian lobe with different widths left (`below`) and right (`above`) of `centre`,
/// all in nm.
fn lobe(wavelength_nm: f64, centre: f64, below: f64, above: f64) -> f64 {
    let width = if wavelength_nm < centre { below } else { above };
    let t = (wavelength_nm - centre) / width;
    (-0.5 * t * t).exp()
}

/// (x̄, ȳ, z̄) at `wavelength_nm`.
pub fn colour_matching(wavelength_nm: f64) -> [f64; 3] {
    let l = wavelength_nm;
    let x = 1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7)
        - 0.065 * lobe(l, 501.1, 20.4, 26.2);
    let y = 0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1);
    let z = 1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8);
    [x, y, z]
}

/// Linear sRGB (D65 primaries) of CIE XYZ.
pub fn xyz_to_linear_srgb([x, y, z]: [f64; 3]) -> [f64; 3] {
    [
        3.2404542 * x - 1.5371385 * y - 0.4985314 * z,
        -0.9692660 * x + 1.8760108 * y + 0.0415560 * z,
        0.0556434 * x - 0.2040259 * y + 1.0572252 * z,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// CIE 1931 2° tabulated values (CIE 015:2004, 5 nm table) and the tolerance of the
    /// analytic fit there (Wyman et al. report errors of a few percent of the peak).
    fn check(wavelength_nm: f64, tabulated: [f64; 3]) {
        let fitted = colour_matching(wavelength_nm);
        for (channel, (f, t)) in fitted.iter().zip(tabulated).enumerate() {
            assert!(
                (f - t).abs() < 0.03,
                "{wavelength_nm} nm channel {channel}: fit {f}, table {t}"
            );
        }
    }

    #[test]
    fn the_fit_follows_the_cie_table() {
        check(450.0, [0.3362, 0.0380, 1.7721]);
        check(500.0, [0.0049, 0.3230, 0.2720]);
        check(555.0, [0.5121, 1.0000, 0.0057]);
        check(600.0, [1.0622, 0.6310, 0.0008]);
        check(650.0, [0.2835, 0.1070, 0.0000]);
    }

    #[test]
    fn d65_white_maps_to_equal_rgb() {
        let white = xyz_to_linear_srgb([0.95047, 1.0, 1.08883]);
        for channel in white {
            assert!((channel - 1.0).abs() < 1e-3, "{white:?}");
        }
    }
}
