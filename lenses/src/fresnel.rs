//! Reflectance of an interface for unpolarized light: plain Fresnel, and a single
//! anti-reflection film by the exact Airy summation (DESIGN.md, "Glass and coatings").
//!
//! Angles enter as the cosine of the angle of incidence in the incident medium. The energy
//! transmittance of an interface is always `1 − R` (no absorption).

use crate::complex_number::Complex;
use crate::packet::lane_cosine::scalar_cosine;

/// A single thin film on an interface: index `index`, physical thickness
/// `design_wavelength_nm / (4 index)` (quarter wave at the design wavelength).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThinFilm {
    /// Film index n_c.
    pub index: f64,
    /// Design wavelength λ₀, nm.
    pub design_wavelength_nm: f64,
}

impl ThinFilm {
    /// Physical thickness of the quarter-wave film, nm.
    pub fn thickness_nm(&self) -> f64 {
        self.design_wavelength_nm / (4.0 * self.index)
    }
}

/// cos θ in a medium of index `n_layer`, from the invariant n sin θ = `n_sin` (complex when the
/// wave is evanescent there).
fn cosine_in_layer(n_sin: f64, n_layer: f64) -> Complex {
    let s = n_sin / n_layer;
    Complex::real(1.0 - s * s).sqrt()
}

/// Amplitude reflection coefficients (s, p) between two media, given each side's index and
/// complex cosine.
fn amplitude_coefficients(
    n_i: f64,
    cos_i: Complex,
    n_t: f64,
    cos_t: Complex,
) -> (Complex, Complex) {
    let s = (cos_i * n_i - cos_t * n_t) / (cos_i * n_i + cos_t * n_t);
    let p = (cos_i * n_t - cos_t * n_i) / (cos_i * n_t + cos_t * n_i);
    (s, p)
}

/// Unpolarized reflectance of the bare interface n₁ → n₂ at incidence cosine `cos_incidence`
/// (1 under total internal reflection).
pub fn uncoated_reflectance(n1: f64, n2: f64, cos_incidence: f64) -> f64 {
    let cos_i = cos_incidence.abs().min(1.0);
    let n_sin = n1 * (1.0 - cos_i * cos_i).max(0.0).sqrt();
    if n_sin >= n2 {
        return 1.0;
    }
    let cos_t = (1.0 - (n_sin / n2).powi(2)).max(0.0).sqrt();
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
    (0.5 * (rs * rs + rp * rp)).clamp(0.0, 1.0)
}

/// Unpolarized reflectance of n₁ | film | n₂ at `wavelength_nm`, exact single-film (Airy)
/// formula: r = (r₀₁ + r₁₂ e^{2iβ}) / (1 + r₀₁ r₁₂ e^{2iβ}), β = 2π n_c d cos θ_c / λ, for
/// s and p, averaged. Valid for either side of incidence and for evanescent waves in the film.
pub fn coated_reflectance(
    n1: f64,
    n2: f64,
    cos_incidence: f64,
    film: &ThinFilm,
    wavelength_nm: f64,
) -> f64 {
    let cos_0 = cos_incidence.abs().min(1.0);
    let n_sin = n1 * (1.0 - cos_0 * cos_0).max(0.0).sqrt();
    if n_sin >= n2 {
        return 1.0;
    }
    if n_sin < film.index {
        return coated_reflectance_propagating(
            n1,
            n2,
            cos_0,
            n_sin,
            film.index,
            film_phase_scale(film, wavelength_nm),
        );
    }
    coated_reflectance_complex(n1, n2, cos_0, film, wavelength_nm)
}

/// The film's phase per unit cos θ_c: δ = `phase_scale` · cos θ_c with
/// `phase_scale` = 4π n_c d / λ (d the film thickness).
pub fn film_phase_scale(film: &ThinFilm, wavelength_nm: f64) -> f64 {
    4.0 * std::f64::consts::PI * film.index * film.thickness_nm() / wavelength_nm
}

/// The Airy formula when the wave propagates in the film (real cosines everywhere): with
/// real amplitude coefficients r₀₁, r₁₂ and phase δ = 4π n_c d cos θ_c / λ,
/// |r|² = (r₀₁² + r₁₂² + 2 r₀₁ r₁₂ cos δ) / (1 + r₀₁² r₁₂² + 2 r₀₁ r₁₂ cos δ).
/// `n_sin` is the invariant n₁ sin θ₁; `phase_scale` comes from [`film_phase_scale`]. cos δ is
/// [`scalar_cosine`] (within 2 ulp of libm), which the packet tracer's lanes equal bit for bit.
pub fn coated_reflectance_propagating(
    n1: f64,
    n2: f64,
    cos_0: f64,
    n_sin: f64,
    n_c: f64,
    phase_scale: f64,
) -> f64 {
    let cos_c = (1.0 - (n_sin / n_c).powi(2)).max(0.0).sqrt();
    let cos_2 = (1.0 - (n_sin / n2).powi(2)).max(0.0).sqrt();
    let cos_delta = scalar_cosine(phase_scale * cos_c);
    let airy = |r01: f64, r12: f64| {
        let cross = 2.0 * r01 * r12 * cos_delta;
        (r01 * r01 + r12 * r12 + cross) / (1.0 + r01 * r01 * r12 * r12 + cross)
    };
    let r01_s = (n1 * cos_0 - n_c * cos_c) / (n1 * cos_0 + n_c * cos_c);
    let r12_s = (n_c * cos_c - n2 * cos_2) / (n_c * cos_c + n2 * cos_2);
    let r01_p = (n_c * cos_0 - n1 * cos_c) / (n_c * cos_0 + n1 * cos_c);
    let r12_p = (n2 * cos_c - n_c * cos_2) / (n2 * cos_c + n_c * cos_2);
    (0.5 * (airy(r01_s, r12_s) + airy(r01_p, r12_p))).clamp(0.0, 1.0)
}

/// The general Airy formula with complex cosines, for reference and for evanescent films.
pub fn coated_reflectance_complex(
    n1: f64,
    n2: f64,
    cos_incidence: f64,
    film: &ThinFilm,
    wavelength_nm: f64,
) -> f64 {
    let cos_0 = cos_incidence.abs().min(1.0);
    let n_sin = n1 * (1.0 - cos_0 * cos_0).max(0.0).sqrt();
    if n_sin >= n2 {
        return 1.0;
    }
    let cos_0 = Complex::real(cos_0);
    let cos_film = cosine_in_layer(n_sin, film.index);
    let cos_2 = cosine_in_layer(n_sin, n2);
    let (r01_s, r01_p) = amplitude_coefficients(n1, cos_0, film.index, cos_film);
    let (r12_s, r12_p) = amplitude_coefficients(film.index, cos_film, n2, cos_2);
    let phase =
        cos_film * (4.0 * std::f64::consts::PI * film.index * film.thickness_nm() / wavelength_nm);
    let propagation = phase.exp_i();
    let total = |r01: Complex, r12: Complex| {
        let one = Complex::real(1.0);
        ((r01 + r12 * propagation) / (one + r01 * r12 * propagation)).norm_squared()
    };
    (0.5 * (total(r01_s, r12_s) + total(r01_p, r12_p))).clamp(0.0, 1.0)
}

/// Reflectance of an interface with an optional film.
pub fn interface_reflectance(
    n1: f64,
    n2: f64,
    cos_incidence: f64,
    film: Option<&ThinFilm>,
    wavelength_nm: f64,
) -> f64 {
    match film {
        Some(film) => coated_reflectance(n1, n2, cos_incidence, film, wavelength_nm),
        None => uncoated_reflectance(n1, n2, cos_incidence),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MGF2_550: ThinFilm = ThinFilm {
        index: 1.38,
        design_wavelength_nm: 550.0,
    };

    #[test]
    fn normal_incidence_uncoated_is_the_textbook_value() {
        let r = uncoated_reflectance(1.0, 1.5, 1.0);
        assert!((r - 0.04).abs() < 1e-15, "{r}");
        assert!((uncoated_reflectance(1.5, 1.0, 1.0) - 0.04).abs() < 1e-15);
    }

    #[test]
    fn quarter_wave_film_check_value_of_design_md() {
        let r = coated_reflectance(1.0, 1.5, 1.0, &MGF2_550, 550.0);
        let expected = ((1.5f64 - 1.38 * 1.38) / (1.5 + 1.38 * 1.38)).powi(2);
        assert!((expected - 0.014110).abs() < 5e-7);
        assert!((r - expected).abs() < 1e-12, "{r} vs {expected}");
        let reverse = coated_reflectance(1.5, 1.0, 1.0, &MGF2_550, 550.0);
        assert!((reverse - expected).abs() < 1e-12);
    }

    #[test]
    fn brewster_angle_zeroes_p_and_total_reflection_is_one() {
        let brewster = (1.5f64).atan();
        let cos_b = brewster.cos();
        let cos_t = (1.0 - (brewster.sin() / 1.5).powi(2)).sqrt();
        let rs = (cos_b - 1.5 * cos_t) / (cos_b + 1.5 * cos_t);
        let r = uncoated_reflectance(1.0, 1.5, cos_b);
        assert!((r - 0.5 * rs * rs).abs() < 1e-14);
        let critical = (1.0f64 / 1.5).asin();
        assert_eq!(uncoated_reflectance(1.5, 1.0, (critical + 0.01).cos()), 1.0);
        assert_eq!(
            coated_reflectance(1.5, 1.0, (critical + 0.01).cos(), &MGF2_550, 500.0),
            1.0
        );
    }

    #[test]
    fn real_fast_path_equals_the_complex_airy_formula() {
        for (n1, n2) in [(1.0, 1.5), (1.5, 1.0), (1.0, 1.9), (1.9, 1.0), (1.62, 1.0)] {
            for step in 0..=200 {
                let cos = step as f64 / 200.0;
                for wavelength in [420.0, 550.0, 680.0] {
                    let fast = coated_reflectance(n1, n2, cos, &MGF2_550, wavelength);
                    let slow = coated_reflectance_complex(n1, n2, cos, &MGF2_550, wavelength);
                    assert!(
                        (fast - slow).abs() < 1e-13,
                        "{n1} {n2} {cos} {wavelength}: {fast} vs {slow}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_film_of_zero_optical_effect_matches_uncoated() {
        let matched = ThinFilm {
            index: 1.5,
            design_wavelength_nm: 550.0,
        };
        for cos in [1.0, 0.9, 0.5, 0.2] {
            let a = coated_reflectance(1.0, 1.5, cos, &matched, 480.0);
            let b = uncoated_reflectance(1.0, 1.5, cos);
            assert!((a - b).abs() < 1e-12, "cos {cos}: {a} vs {b}");
        }
    }

    #[test]
    fn coated_reflectance_is_finite_and_bounded_everywhere() {
        for n1 in [1.0, 1.5, 1.9] {
            for n2 in [1.0, 1.5, 1.9] {
                for step in 0..=100 {
                    let cos = step as f64 / 100.0;
                    for wavelength in [400.0, 550.0, 700.0] {
                        let r = coated_reflectance(n1, n2, cos, &MGF2_550, wavelength);
                        assert!(
                            r.is_finite() && (0.0..=1.0).contains(&r),
                            "{n1} {n2} {cos} {wavelength}: {r}"
                        );
                    }
                }
            }
        }
    }
}
