//! The packet tracer against the scalar tracer it must equal bit for bit: every library lens
//! (every zoom position), the plain path, a spread of ghost paths and a reversed path, at
//! three wavelengths and beams from 0° to 60° over a grid wider than the front aperture, so
//! that clipped, missed and totally reflected rays are all met; both lane kinds.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::library::{library_names, load_library_lens};
use flarefit_lenses::*;

/// Bitwise equality of two traces (f64 compared by bits, so −0 ≠ +0 and NaN = NaN).
fn same_bits(a: &RayTrace, b: &RayTrace) -> bool {
    let bits = |o: &RayOutputs| {
        [
            o.stop_normalized[0],
            o.stop_normalized[1],
            o.sensor_mm[0],
            o.sensor_mm[1],
            o.transmittance,
            o.relative_radius(),
            o.end_point.x,
            o.end_point.y,
            o.end_point.z,
            o.end_direction.x,
            o.end_direction.y,
            o.end_direction.z,
        ]
        .map(f64::to_bits)
    };
    a.status == b.status
        && a.unbounded_status == b.unbounded_status
        && match (&a.outputs, &b.outputs) {
            (None, None) => true,
            (Some(x), Some(y)) => bits(x) == bits(y),
            _ => false,
        }
}

/// Rays of beams at several angles over 1.4× the front aperture (and a few skew ones).
fn test_rays(system: &OpticalSystem) -> Vec<Ray> {
    let half = 1.4 * system.interfaces[0].semi_aperture_mm;
    let z = system.entrance_plane_z_mm();
    let n = 23;
    let mut rays = Vec::new();
    for theta_deg in [0.0f64, 7.0, 21.0, 38.0, 60.0] {
        for row in 0..n {
            for column in 0..n {
                let x = -half + 2.0 * half * column as f64 / (n - 1) as f64;
                let y = -half + 2.0 * half * row as f64 / (n - 1) as f64;
                rays.push(beam_ray(theta_deg.to_radians(), z, x, y));
            }
        }
    }
    // A skew, unnormalized direction and one parallel to the entrance plane.
    rays.push(Ray {
        origin: Vector3::new(1.0, -2.0, z),
        direction: Vector3::new(0.3, 0.2, 2.0),
    });
    rays.push(Ray {
        origin: Vector3::new(0.0, 0.0, z),
        direction: Vector3::new(0.0, 1.0, 0.0),
    });
    rays
}

/// Counts of each status kind met, to show the comparison covered terminated rays.
#[derive(Default, Debug)]
struct Coverage {
    sensor: usize,
    clipped: usize,
    missed: usize,
    tir: usize,
}

impl Coverage {
    fn count(&mut self, trace: &RayTrace) {
        match trace.status {
            RayStatus::ReachedSensor => self.sensor += 1,
            RayStatus::Clipped { .. } => self.clipped += 1,
            RayStatus::Missed { .. } => self.missed += 1,
            RayStatus::TotalInternalReflection { .. } => self.tir += 1,
        }
        if matches!(
            trace.unbounded_status,
            RayStatus::TotalInternalReflection { .. }
        ) && !matches!(trace.status, RayStatus::TotalInternalReflection { .. })
        {
            self.tir += 1;
        }
    }
}

/// The paths of a lens to compare: plain, reversed, and up to eight ghosts spread over the
/// enumeration (the first, the last and the longest included).
fn test_paths(system: &OpticalSystem) -> Vec<RayPath> {
    let count = system.interface_count();
    let ghosts = enumerate_ghosts(system, GhostRule::SameSideOfStop);
    let mut chosen: Vec<Ghost> = (0..8)
        .filter_map(|i| ghosts.get(i * ghosts.len() / 8))
        .copied()
        .collect();
    chosen.extend(ghosts.last());
    chosen.extend(ghosts.iter().max_by_key(|g| (g.a - g.b, g.a)));
    let mut paths = vec![RayPath::plain(count), RayPath::plain_reversed(count, -50.0)];
    paths.extend(chosen.into_iter().map(|g| RayPath::ghost(count, g)));
    paths
}

#[test]
fn packet_tracer_equals_the_scalar_tracer_bit_for_bit_on_every_library_lens() {
    let mut coverage = Coverage::default();
    let mut compared = 0usize;
    let lanes = [PacketLanes::Portable, PacketLanes::detected()];
    for name in library_names() {
        let file = load_library_lens(name).expect("library lens");
        let positions: Vec<Option<String>> = match &file.zoom {
            Some(zoom) => zoom.positions.iter().cloned().map(Some).collect(),
            None => vec![None],
        };
        for position in positions {
            let system = OpticalSystem::from_lens_file(&file, position.as_deref()).unwrap();
            let rays = test_rays(&system);
            for path in test_paths(&system) {
                for wavelength in [440.0, 550.0, 656.0] {
                    let prepared = PreparedPath::new(&system, &path, wavelength);
                    let scalar: Vec<RayTrace> = rays.iter().map(|r| prepared.trace(*r)).collect();
                    for lane_kind in lanes {
                        let packets = trace_packets_with(&prepared, &rays, lane_kind);
                        assert_eq!(packets.len(), scalar.len());
                        for (i, (p, s)) in packets.iter().zip(&scalar).enumerate() {
                            assert!(
                                same_bits(p, s),
                                "{name}@{position:?} {:?} {wavelength} nm, {} lanes, ray {i} \
                                 {:?}:\npacket {p:?}\nscalar {s:?}",
                                path.ghost,
                                lane_kind.name(),
                                rays[i]
                            );
                        }
                    }
                    scalar.iter().for_each(|t| coverage.count(t));
                    compared += scalar.len();
                }
            }
        }
    }
    assert!(compared > 100_000, "only {compared} rays compared");
    assert!(
        coverage.sensor > 0 && coverage.clipped > 0 && coverage.missed > 0 && coverage.tir > 0,
        "not every status was met: {coverage:?}"
    );
}

#[test]
fn parallel_packet_functions_equal_their_scalar_counterparts() {
    let file = load_library_lens("canon-zoom").unwrap();
    let system = OpticalSystem::from_lens_file(&file, Some("long")).unwrap();
    let path = RayPath::ghost(system.interface_count(), Ghost { a: 23, b: 0 });
    let prepared = PreparedPath::new(&system, &path, 550.0);
    let grid = EntranceGrid::centred(1.2 * system.interfaces[0].semi_aperture_mm, 61);
    let z = system.entrance_plane_z_mm();
    let theta = 2f64.to_radians();
    let scalar = trace_beam_grid(&prepared, theta, z, &grid);
    let packets = trace_beam_grid_packets(&prepared, theta, z, &grid, PacketLanes::detected());
    assert_eq!(scalar.len(), packets.len());
    assert!(scalar.iter().zip(&packets).all(|(a, b)| same_bits(a, b)));
    let rays: Vec<Ray> = (0..grid.len())
        .map(|i| {
            let [x, y] = grid.position_mm(i % 61, i / 61);
            beam_ray(theta, z, x, y)
        })
        .collect();
    let by_ray = trace_rays(&prepared, &rays);
    let by_packet = trace_rays_packets(&prepared, &rays, PacketLanes::Portable);
    assert!(by_ray.iter().zip(&by_packet).all(|(a, b)| same_bits(a, b)));
    assert!(by_ray.iter().any(|t| t.outputs.is_some()));
    assert!(by_ray
        .iter()
        .any(|t| matches!(t.status, RayStatus::Clipped { .. })));
    assert!(by_ray.iter().any(|t| t.outputs.is_none()));
}
