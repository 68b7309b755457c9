//! Which zones a light's incidence angle falls between, and the weights that blend their
//! outputs: linear, or a Catmull-Rom cubic (Catmull & Rom 1974) on the zones' own centre
//! angles (end zones repeated). Both reproduce a zone exactly at its centre angle. Angles
//! outside the fitted range are clamped to it and reported, never extrapolated.
//!
//! The cubic is the default. The fit's zone refinement halves intervals, so zone gaps are
//! uneven (0.25°, 0.125°, 0.0625° on the reference tables), and the uniform Catmull-Rom
//! weights (one tangent of (p₁ − p₋₁)/2 per gap) are wrong wherever two gaps differ: on
//! heliar-tronnier's reference table they put (4,0) at 0.384 px held-out RMSE against
//! 0.138 px linear. With each tangent the derivative of the parabola through a centre and its
//! neighbours ([`catmull_rom_weights_at`]) the cubic reproduces quadratics in θ on any gaps:
//! (4,0) 0.059 px, and the blend between zone centres as good as at them (between/centre
//! 2.36 → 1.06). The evaluators weigh the cubic by each ray's trust in its zones (the two
//! outer zones' rim ratios, every zone's domain; `zone_blend_evaluation`), and fall back to
//! [`ZoneWeights::fallback_weights`], the linear weights, where a zone's polynomials do not
//! hold.

/// How zone outputs are blended between neighbouring zones.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InterpolationMode {
    /// Between the two zones around the angle.
    Linear,
    /// Cubic through the four zones around the angle, on their centre angles (the default).
    #[default]
    CatmullRom,
}

/// A light whose incidence angle was outside the fitted zone range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleClamp {
    /// The incidence angle asked for, degrees.
    pub requested_deg: f64,
    /// The angle used instead, degrees (the nearest end of the range).
    pub used_deg: f64,
    /// First and last zone centre of the table, degrees.
    pub range_deg: [f64; 2],
}

/// The zones and weights of one light's angle.
///
/// Outputs: `Σ_k weights[k] · f(zones[k])` (repeated zones allowed; weights sum to 1), or with
/// `fallback_weights` where a cubic blend's outer zones are not trusted.
/// Sampling domains are always blended linearly, `Σ_k domain_weights[k] · d(domain_zones[k])`:
/// a convex blend of rectangles is a rectangle, where cubic weights could overshoot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZoneWeights {
    /// Zone indices of the coefficient blend.
    pub zones: [u32; 4],
    /// Their weights.
    pub weights: [f64; 4],
    /// The linear blend's weights on the same zones (equal to `weights` for a linear
    /// blend; 0 on a cubic blend's outer zones): what a cubic blend falls back to at a ray
    /// where an outer zone's polynomials do not hold (`zone_blend_evaluation`).
    pub fallback_weights: [f64; 4],
    /// Zone indices of the domain blend.
    pub domain_zones: [u32; 2],
    /// Their weights, in [0, 1], summing to 1.
    pub domain_weights: [f64; 2],
    /// Incidence angle the weights are for, degrees (after clamping).
    pub angle_deg: f64,
    /// Set when the requested angle was clamped.
    pub clamp: Option<AngleClamp>,
}

/// The weights of incidence angle `incidence_deg` over the zone centres `zone_angles_deg`
/// (increasing, at least one).
pub fn zone_weights(
    zone_angles_deg: &[f32],
    incidence_deg: f64,
    mode: InterpolationMode,
) -> ZoneWeights {
    let first = zone_angles_deg.first().copied().unwrap_or(0.0) as f64;
    let last = zone_angles_deg.last().copied().unwrap_or(0.0) as f64;
    let angle_deg = if incidence_deg.is_nan() {
        first
    } else {
        incidence_deg.clamp(first, last)
    };
    let clamp = (angle_deg != incidence_deg).then_some(AngleClamp {
        requested_deg: incidence_deg,
        used_deg: angle_deg,
        range_deg: [first, last],
    });
    let count = zone_angles_deg.len();
    if count <= 1 {
        return ZoneWeights {
            zones: [0; 4],
            weights: [1.0, 0.0, 0.0, 0.0],
            fallback_weights: [1.0, 0.0, 0.0, 0.0],
            domain_zones: [0, 0],
            domain_weights: [1.0, 0.0],
            angle_deg,
            clamp,
        };
    }
    let (lower, fraction) = bracket(zone_angles_deg, angle_deg);
    let upper = lower + 1;
    let (zones, weights, fallback_weights) = match mode {
        InterpolationMode::Linear => (
            [lower, upper, upper, upper],
            [1.0 - fraction, fraction, 0.0, 0.0],
            [1.0 - fraction, fraction, 0.0, 0.0],
        ),
        InterpolationMode::CatmullRom => {
            let zones = [
                lower.saturating_sub(1),
                lower,
                upper,
                (upper + 1).min(count - 1),
            ];
            let centres = zones.map(|zone| zone_angles_deg[zone] as f64);
            (
                zones,
                catmull_rom_weights_at(centres, fraction),
                [0.0, 1.0 - fraction, fraction, 0.0],
            )
        }
    };
    ZoneWeights {
        zones: zones.map(|zone| zone as u32),
        weights,
        fallback_weights,
        domain_zones: [lower as u32, upper as u32],
        domain_weights: [1.0 - fraction, fraction],
        angle_deg,
        clamp,
    }
}

/// The interval `[angles[i], angles[i + 1]]` holding `angle` (inside the range) and the
/// fraction of the way through it; exactly 0 at `angles[i]`, and the last interval with
/// fraction 1 at the last angle.
fn bracket(angles: &[f32], angle: f64) -> (usize, f64) {
    let above = angles.partition_point(|&centre| (centre as f64) <= angle);
    let lower = above.saturating_sub(1).min(angles.len() - 2);
    let (start, end) = (angles[lower] as f64, angles[lower + 1] as f64);
    (lower, ((angle - start) / (end - start)).clamp(0.0, 1.0))
}

/// Cubic Hermite weights of the four control points at centres `t = [t₋₁, t₀, t₁, t₂]`
/// (increasing; an end zone repeated, t₋₁ = t₀ or t₂ = t₁, takes the one-sided tangent) at
/// fraction `u` of the way from t₀ to t₁. Each tangent is the derivative at its centre of
/// the parabola through that centre and its two neighbours, so the blend reproduces
/// quadratics in θ across uneven gaps (the fit's refined zones), is C¹ at every centre, and
/// is the uniform Catmull-Rom spline ([`catmull_rom_weights`]) where the gaps are even.
pub fn catmull_rom_weights_at(t: [f64; 4], u: f64) -> [f64; 4] {
    let (before, gap, after) = (t[1] - t[0], t[2] - t[1], t[3] - t[2]);
    let (u2, u3) = (u * u, u * u * u);
    let value_start = 2.0 * u3 - 3.0 * u2 + 1.0;
    let slope_start = (u3 - 2.0 * u2 + u) * gap;
    let value_end = -2.0 * u3 + 3.0 * u2;
    let slope_end = (u3 - u2) * gap;
    // Tangent at t₀ as weights on (p₋₁, p₀, p₁), and at t₁ on (p₀, p₁, p₂).
    let start = centred_tangent_weights(before, gap);
    let end = centred_tangent_weights(gap, after);
    [
        slope_start * start[0],
        value_start + slope_start * start[1] + slope_end * end[0],
        value_end + slope_start * start[2] + slope_end * end[1],
        slope_end * end[2],
    ]
}

/// The weights on (p₋, p, p₊) of the derivative at the middle centre of the parabola through
/// three centres `left` and `right` apart: the one-sided difference where a gap is 0.
fn centred_tangent_weights(left: f64, right: f64) -> [f64; 3] {
    if left <= 0.0 && right <= 0.0 {
        return [0.0; 3];
    }
    if left <= 0.0 {
        return [0.0, -1.0 / right, 1.0 / right];
    }
    if right <= 0.0 {
        return [-1.0 / left, 1.0 / left, 0.0];
    }
    let sum = left + right;
    [
        -right / (left * sum),
        right / (left * sum) - left / (right * sum),
        left / (right * sum),
    ]
}

/// Catmull-Rom weights of the four control points `p[−1], p[0], p[1], p[2]` at fraction
/// `t` between `p[0]` and `p[1]`: `(1, 0)` → `(0, 1, 0, 0)`, `(0, 0, 1, 0)` at 1.
pub fn catmull_rom_weights(t: f64) -> [f64; 4] {
    let (t2, t3) = (t * t, t * t * t);
    [
        0.5 * (-t3 + 2.0 * t2 - t),
        0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
        0.5 * (-3.0 * t3 + 4.0 * t2 + t),
        0.5 * (t3 - t2),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    const ANGLES: [f32; 5] = [0.0, 10.0, 20.0, 30.0, 40.0];

    fn blend(weights: &ZoneWeights, values: &[f64]) -> f64 {
        (0..4)
            .map(|k| weights.weights[k] * values[weights.zones[k] as usize])
            .sum()
    }

    /// Zones added between the even ones (the fit's zone refinement): an added centre is
    /// reproduced exactly, and between uneven neighbours the linear weights follow the
    /// angle, so a linear function of θ is interpolated exactly.
    #[test]
    fn uneven_zone_gaps_interpolate_by_angle() {
        let angles = [0.0f32, 10.0, 15.0, 17.5, 20.0, 30.0];
        let values: Vec<f64> = angles.iter().map(|&a| 3.0 * a as f64 - 2.0).collect();
        for (zone, &angle) in angles.iter().enumerate() {
            let w = zone_weights(&angles, angle as f64, InterpolationMode::Linear);
            assert_eq!(blend(&w, &values), values[zone], "{angle}");
        }
        for angle in [12.5, 16.0, 17.5, 18.75, 25.0] {
            let w = zone_weights(&angles, angle, InterpolationMode::Linear);
            assert!(
                (blend(&w, &values) - (3.0 * angle - 2.0)).abs() < 1e-12,
                "{angle}"
            );
            let [a, b] = w.domain_zones.map(|z| angles[z as usize] as f64);
            assert!(
                a <= angle && angle <= b && b - a <= 10.0,
                "{angle} in [{a}, {b}]"
            );
        }
    }

    /// On uneven gaps (the fit's refined zones) the cubic weights reproduce any quadratic in
    /// θ away from the end intervals (any line there), are continuous with a continuous slope at every centre, and fall back to the linear
    /// weights on the two inner zones; the uniform Catmull-Rom weights miss the quadratic.
    #[test]
    fn cubic_weights_on_uneven_gaps_reproduce_quadratics_with_a_continuous_slope() {
        let angles = [0.0f32, 10.0, 15.0, 17.5, 20.0, 30.0, 32.5];
        let f = |a: f64| 0.02 * a * a - 0.7 * a + 3.0;
        let values: Vec<f64> = angles.iter().map(|&a| f(a as f64)).collect();
        for angle in [2.0, 11.0, 14.9, 16.0, 17.5, 18.0, 19.99, 25.0, 31.0] {
            let w = zone_weights(&angles, angle, InterpolationMode::CatmullRom);
            // The end intervals take a one-sided tangent: exact for lines only.
            if (10.0..=30.0).contains(&angle) {
                assert!((blend(&w, &values) - f(angle)).abs() < 1e-10, "{angle}");
            }
            let line: Vec<f64> = angles.iter().map(|&a| 0.3 * a as f64 - 1.0).collect();
            assert!(
                (blend(&w, &line) - (0.3 * angle - 1.0)).abs() < 1e-10,
                "{angle}"
            );
            let linear = zone_weights(&angles, angle, InterpolationMode::Linear);
            let fallback: f64 = (0..4)
                .map(|k| w.fallback_weights[k] * values[w.zones[k] as usize])
                .sum();
            assert!(
                (fallback - blend(&linear, &values)).abs() < 1e-12,
                "{angle}"
            );
        }
        // Continuity of value and slope across the centres 15, 17.5 and 20 (uneven gaps) for
        // data that is no polynomial.
        let rough: Vec<f64> = [1.0, -2.0, 4.0, 0.5, 3.0, -1.0, 2.0].to_vec();
        let at = |angle: f64| {
            blend(
                &zone_weights(&angles, angle, InterpolationMode::CatmullRom),
                &rough,
            )
        };
        for centre in [15.0, 17.5, 20.0] {
            let h = 1e-6;
            assert!((at(centre - h) - at(centre + h)).abs() < 1e-4, "{centre}");
            let left = (at(centre - h) - at(centre - 2.0 * h)) / h;
            let right = (at(centre + 2.0 * h) - at(centre + h)) / h;
            assert!((left - right).abs() < 1e-3, "{centre}: {left} vs {right}");
        }
        let uniform = catmull_rom_weights(0.4);
        let uneven = zone_weights(&angles, 16.0, InterpolationMode::CatmullRom);
        let with_uniform: f64 = (0..4)
            .map(|k| uniform[k] * values[uneven.zones[k] as usize])
            .sum();
        assert!(
            (with_uniform - f(16.0)).abs() > 1e-3,
            "uniform weights: {with_uniform}"
        );
    }

    /// On even gaps the weights from the centre angles are the uniform Catmull-Rom ones.
    #[test]
    fn even_gaps_give_the_uniform_catmull_rom_weights() {
        for u in [0.0, 0.1, 0.5, 0.77, 1.0] {
            let at = catmull_rom_weights_at([4.0, 6.0, 8.0, 10.0], u);
            let uniform = catmull_rom_weights(u);
            for k in 0..4 {
                assert!((at[k] - uniform[k]).abs() < 1e-12, "u {u} weight {k}");
            }
        }
    }

    #[test]
    fn zone_centres_select_exactly_one_zone() {
        for mode in [InterpolationMode::Linear, InterpolationMode::CatmullRom] {
            for (zone, angle) in ANGLES.iter().enumerate() {
                let w = zone_weights(&ANGLES, *angle as f64, mode);
                let mut per_zone = [0.0; 5];
                for k in 0..4 {
                    per_zone[w.zones[k] as usize] += w.weights[k];
                }
                let mut expected = [0.0; 5];
                expected[zone] = 1.0;
                assert_eq!(per_zone, expected, "{mode:?} at zone {zone}");
                assert!(w.clamp.is_none());
            }
        }
    }

    #[test]
    fn linear_weights_interpolate_a_linear_function_exactly() {
        let values: Vec<f64> = ANGLES.iter().map(|&a| 3.0 * a as f64 - 2.0).collect();
        for angle in [0.5, 13.0, 27.25, 39.9] {
            let w = zone_weights(&ANGLES, angle, InterpolationMode::Linear);
            assert!((blend(&w, &values) - (3.0 * angle - 2.0)).abs() < 1e-12);
        }
    }

    #[test]
    fn catmull_rom_reproduces_a_quadratic_away_from_the_ends() {
        let f = |a: f64| 0.01 * a * a - 0.3 * a + 1.0;
        let values: Vec<f64> = ANGLES.iter().map(|&a| f(a as f64)).collect();
        for angle in [11.0, 15.0, 27.5] {
            let w = zone_weights(&ANGLES, angle, InterpolationMode::CatmullRom);
            let weight_sum: f64 = w.weights.iter().sum();
            assert!((weight_sum - 1.0).abs() < 1e-12);
            assert!(
                (blend(&w, &values) - f(angle)).abs() < 1e-12,
                "{angle}: {} vs {}",
                blend(&w, &values),
                f(angle)
            );
        }
    }

    #[test]
    fn angles_outside_the_range_are_clamped_and_reported() {
        let high = zone_weights(&ANGLES, 55.0, InterpolationMode::CatmullRom);
        assert_eq!(high.angle_deg, 40.0);
        assert_eq!(
            high.clamp,
            Some(AngleClamp {
                requested_deg: 55.0,
                used_deg: 40.0,
                range_deg: [0.0, 40.0]
            })
        );
        let values = [1.0, 2.0, 4.0, 8.0, 16.0];
        assert!((blend(&high, &values) - 16.0).abs() < 1e-12);
        let low = zone_weights(&[5.0, 10.0], -1.0, InterpolationMode::Linear);
        assert_eq!(low.angle_deg, 5.0);
        assert_eq!(low.weights[0], 1.0);
        assert!(low.clamp.is_some());
    }

    #[test]
    fn a_single_zone_gets_all_the_weight() {
        let w = zone_weights(&[12.0], 12.0, InterpolationMode::CatmullRom);
        assert_eq!(w.weights, [1.0, 0.0, 0.0, 0.0]);
        assert!(w.clamp.is_none());
        assert!(zone_weights(&[12.0], 3.0, InterpolationMode::Linear)
            .clamp
            .is_some());
    }

    #[test]
    fn domain_weights_are_convex() {
        for angle in [0.0, 3.3, 19.99, 40.0] {
            let w = zone_weights(&ANGLES, angle, InterpolationMode::CatmullRom);
            assert!(w.domain_weights.iter().all(|&x| (0.0..=1.0).contains(&x)));
            assert!((w.domain_weights[0] + w.domain_weights[1] - 1.0).abs() < 1e-15);
        }
    }
}
