//! The tracers with the polynomial film cosine against the same packet kernel with libm's
//! `cos` (the tracer before it), on every library lens and zoom position: the statuses,
//! sensor and stop positions, end points, directions and ρ stay the same bits (none of them
//! depends on τ), and τ stays within [`TAU_RELATIVE_TOLERANCE`] of libm's τ.
//!
//! The bound: each coated interface changes cos δ by at most 2 ulp (≤ 2⁻⁵² absolute), which
//! moves its reflectance R by |∂R/∂cos δ| · 2⁻⁵² ≈ 2 |r₀₁ r₁₂| · 2⁻⁵² (under 10⁻¹⁸ for the
//! library's films) and, through the rounding of the Airy quotient, its factor (R or 1 − R)
//! by a few ulp. Over at most 80 events that is under 10⁻¹³ of τ; the test measures the
//! worst.

use super::lane_cosine::{LibmPhaseCosine, PhaseCosine, PolynomialPhaseCosine};
use super::packet_kernel::{trace_portable, UNTRACED};
use crate::collimated_beam::beam_ray;
use crate::library::{library_names, load_library_lens};
use crate::ray_trace_result::{RayOutputs, RayTrace};
use crate::sequential_trace::{PreparedPath, Ray};
use crate::{enumerate_ghosts, GhostRule, OpticalSystem, RayPath};

/// The stated bound on |τ − τ_libm| / τ_libm.
const TAU_RELATIVE_TOLERANCE: f64 = 1e-13;

fn trace_with<C: PhaseCosine>(path: &PreparedPath, rays: &[Ray]) -> Vec<RayTrace> {
    let mut out = vec![UNTRACED; rays.len()];
    trace_portable::<C>(path, rays, &mut out);
    out
}

/// Every output but τ, by bits.
fn bits_but_tau(o: &RayOutputs) -> [u64; 11] {
    [
        o.stop_normalized[0],
        o.stop_normalized[1],
        o.sensor_mm[0],
        o.sensor_mm[1],
        o.relative_radius(),
        o.end_point.x,
        o.end_point.y,
        o.end_point.z,
        o.end_direction.x,
        o.end_direction.y,
        o.end_direction.z,
    ]
    .map(f64::to_bits)
}

/// Beams at 0°, 12° and 35° over 1.3× the front aperture.
fn rays_of(system: &OpticalSystem) -> Vec<Ray> {
    let half = 1.3 * system.interfaces[0].semi_aperture_mm;
    let z = system.entrance_plane_z_mm();
    let n = 17;
    let mut rays = Vec::new();
    for theta_deg in [0.0f64, 12.0, 35.0] {
        for row in 0..n {
            for column in 0..n {
                let x = -half + 2.0 * half * column as f64 / (n - 1) as f64;
                let y = -half + 2.0 * half * row as f64 / (n - 1) as f64;
                rays.push(beam_ray(theta_deg.to_radians(), z, x, y));
            }
        }
    }
    rays
}

#[test]
fn polynomial_cosine_keeps_positions_and_rho_and_bounds_tau_on_every_library_lens() {
    let mut worst = (0.0f64, String::new());
    let mut compared = 0usize;
    let mut tau_differs = 0usize;
    for name in library_names() {
        let file = load_library_lens(name).expect("library lens");
        let positions: Vec<Option<String>> = match &file.zoom {
            Some(zoom) => zoom.positions.iter().cloned().map(Some).collect(),
            None => vec![None],
        };
        for position in positions {
            let system = OpticalSystem::from_lens_file(&file, position.as_deref()).unwrap();
            let rays = rays_of(&system);
            let count = system.interface_count();
            let ghosts = enumerate_ghosts(&system, GhostRule::SameSideOfStop);
            let mut paths = vec![RayPath::plain(count)];
            paths.extend(
                (0..6)
                    .filter_map(|i| ghosts.get(i * ghosts.len() / 6))
                    .map(|g| RayPath::ghost(count, *g)),
            );
            paths.extend(
                ghosts
                    .iter()
                    .max_by_key(|g| (g.a - g.b, g.a))
                    .map(|g| RayPath::ghost(count, *g)),
            );
            for path in &paths {
                for wavelength in [440.0, 550.0, 656.0] {
                    let prepared = PreparedPath::new(&system, path, wavelength);
                    let ours = trace_with::<PolynomialPhaseCosine>(&prepared, &rays);
                    let libm = trace_with::<LibmPhaseCosine>(&prepared, &rays);
                    for (i, (a, b)) in ours.iter().zip(&libm).enumerate() {
                        let label = || {
                            format!(
                                "{name}@{position:?} {:?} {wavelength} nm ray {i}",
                                path.ghost
                            )
                        };
                        assert_eq!(a.status, b.status, "{}", label());
                        assert_eq!(a.unbounded_status, b.unbounded_status, "{}", label());
                        assert_eq!(a.outputs.is_some(), b.outputs.is_some(), "{}", label());
                        let (Some(x), Some(y)) = (&a.outputs, &b.outputs) else {
                            continue;
                        };
                        assert_eq!(bits_but_tau(x), bits_but_tau(y), "{}", label());
                        let relative = if y.transmittance == 0.0 {
                            x.transmittance.abs()
                        } else {
                            ((x.transmittance - y.transmittance) / y.transmittance).abs()
                        };
                        tau_differs += usize::from(x.transmittance != y.transmittance);
                        if relative > worst.0 {
                            worst = (relative, label());
                        }
                        compared += 1;
                    }
                }
            }
        }
    }
    println!(
        "worst relative τ difference {:e} ({}), {tau_differs} of {compared} τ differ",
        worst.0, worst.1
    );
    assert!(
        worst.0 <= TAU_RELATIVE_TOLERANCE,
        "τ {:e} from libm's at {}",
        worst.0,
        worst.1
    );
    assert!(compared > 30_000, "only {compared} rays with outputs");
    assert!(
        tau_differs > 0,
        "no τ differs: the comparison measured nothing"
    );
}
