//! Rim groups: the tracer's per-group squared rim ratios against the hit points it reports, the
//! packet tracer against the scalar one, and ρ as their maximum.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::library::load_library_lens;
use flarefit_lenses::*;

/// Rays of a beam at `theta_deg` over 1.2× the front aperture.
fn beam(system: &OpticalSystem, theta_deg: f64, n: usize) -> Vec<Ray> {
    let half = 1.2 * system.interfaces[0].semi_aperture_mm;
    let z = system.entrance_plane_z_mm();
    (0..n * n)
        .map(|i| {
            let x = -half + 2.0 * half * (i % n) as f64 / (n - 1) as f64;
            let y = -half + 2.0 * half * (i / n) as f64 / (n - 1) as f64;
            beam_ray(theta_deg.to_radians(), z, x, y)
        })
        .collect()
}

/// Checks one lens, ghost and three dedicated rims; returns the rays with outputs whose
/// two dedicated ratios are both non-zero.
fn check(lens: &str, position: Option<&str>, ghost: Ghost, dedicated: [usize; 3]) -> usize {
    let file = load_library_lens(lens).unwrap();
    let system = OpticalSystem::from_lens_file(&file, position).unwrap();
    let count = system.interface_count();
    let groups = RimGroups::with_dedicated(count, &dedicated);
    let path = RayPath::ghost(count, ghost);
    let shared = PreparedPath::new(&system, &path, 550.0);
    let grouped = shared.clone().with_rim_groups(&groups);
    let mut with_outputs = 0;
    for theta_deg in [0.0, 9.0, 23.0] {
        let rays = beam(&system, theta_deg, 31);
        for lanes in [PacketLanes::Portable, PacketLanes::detected()] {
            let packets = trace_packets_with(&grouped, &rays, lanes);
            for (ray, packet) in rays.iter().zip(&packets) {
                assert_eq!(
                    *packet,
                    grouped.trace(*ray),
                    "{lens} {ghost:?} {}",
                    lanes.name()
                );
            }
        }
        for ray in &rays {
            let mut largest = [0.0f64; RIM_GROUP_COUNT];
            let trace = grouped.trace_observed(*ray, |interface, point| {
                let Some(rim) = system.interfaces.get(interface) else {
                    return;
                };
                if rim.is_stop {
                    return;
                }
                let ratio = point.x.hypot(point.y) / rim.semi_aperture_mm;
                let group = &mut largest[groups.group_of(interface)];
                *group = group.max(ratio);
            });
            let plain = shared.trace(*ray);
            assert_eq!(trace.status, plain.status);
            let (Some(outputs), Some(plain)) = (trace.outputs, plain.outputs) else {
                continue;
            };
            for (group, (&traced, &observed)) in
                outputs.rim_ratios_squared.iter().zip(&largest).enumerate()
            {
                let traced = traced.sqrt();
                assert!(
                    (traced - observed).abs() <= 1e-12 * observed.max(1.0),
                    "{lens} {ghost:?} group {group}: traced {traced}, from the hits {observed}"
                );
            }
            let maximum = outputs
                .rim_ratios_squared
                .iter()
                .fold(0.0f64, |a, &b| a.max(b));
            assert_eq!(
                outputs.relative_radius().to_bits(),
                maximum.sqrt().to_bits()
            );
            assert_eq!(
                outputs.relative_radius().to_bits(),
                plain.relative_radius().to_bits()
            );
            assert_eq!(
                plain.rim_ratios_squared[..SHARED_RIM_GROUP],
                [0.0; SHARED_RIM_GROUP]
            );
            assert_eq!(
                plain.rim_ratios_squared[SHARED_RIM_GROUP].sqrt().to_bits(),
                plain.relative_radius().to_bits()
            );
            if outputs.rim_ratios_squared[0] > 0.0 && outputs.rim_ratios_squared[1] > 0.0 {
                with_outputs += 1;
            }
        }
    }
    with_outputs
}

#[test]
fn group_ratios_are_the_largest_hit_ratios_of_their_rims() {
    let heliar = check("heliar-tronnier", None, Ghost { a: 3, b: 0 }, [1, 7, 2]);
    assert!(heliar > 300, "{heliar}");
    assert!(
        check(
            "canon-zoom",
            Some("long"),
            Ghost { a: 21, b: 2 },
            [3, 17, 5]
        ) > 100
    );
}
