//! Physics checks of the exact tracer against independent truth: Snell's invariant measured
//! from the hit points, reversibility, the paraxial limit, energy bounds, and the explicit
//! statuses of missed and totally reflected rays.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::fresnel::{interface_reflectance, ThinFilm};
use flarefit_lenses::paraxial::{trace_paraxial, ParaxialRay};
use flarefit_lenses::ray_path::{Interaction, RayPath, Travel};
use flarefit_lenses::*;
use flarefit_schemas::lens::parse_lens_file;

/// Brendel Tessar f/2.8 (US 2,854,889), from the reference TSV, written inline so that these
/// tests do not depend on the library files.
const TESSAR: &str = r#"format = "flarefit-lens"
format_version = 1
name = "tessar-inline"
[provenance]
source = "Brendel Tessar; USP 2854889"
[sensor]
width_mm = 36.0
height_mm = 24.0
[[interface]]
radius_mm = 42.97
thickness_mm = 9.8
semi_aperture_mm = 19.2
n_d = 1.691
v_d = 54.8
[[interface]]
radius_mm = -115.33
thickness_mm = 2.1
semi_aperture_mm = 19.2
n_d = 1.5486
v_d = 45.4
[[interface]]
radius_mm = 306.84
thickness_mm = 4.16
semi_aperture_mm = 19.2
[[interface]]
radius_mm = 0.0
thickness_mm = 4.0
semi_aperture_mm = 15.0
stop = true
[[interface]]
radius_mm = -59.06
thickness_mm = 1.87
semi_aperture_mm = 17.3
n_d = 1.6398
v_d = 34.6
[[interface]]
radius_mm = 40.93
thickness_mm = 10.64
semi_aperture_mm = 17.3
[[interface]]
radius_mm = 183.92
thickness_mm = 7.05
semi_aperture_mm = 16.5
n_d = 1.691
v_d = 54.8
[[interface]]
radius_mm = -48.91
thickness_mm = 79.8088
semi_aperture_mm = 16.5
"#;

fn tessar() -> OpticalSystem {
    let lens = parse_lens_file(TESSAR, "tessar-inline").unwrap();
    OpticalSystem::from_lens_file(&lens, None).unwrap()
}

const WAVELENGTH: f64 = 550.0;

/// Unit normal of interface `index` at a point on it, pointing toward −z on the axis.
fn surface_normal(system: &OpticalSystem, index: usize, point: Vector3) -> Vector3 {
    let interface = &system.interfaces[index];
    if interface.radius_mm == 0.0 {
        return Vector3::new(0.0, 0.0, -1.0);
    }
    let centre = Vector3::new(0.0, 0.0, interface.vertex_z_mm + interface.radius_mm);
    ((point - centre) * (1.0 / interface.radius_mm)).normalized()
}

#[test]
fn paraxial_focal_length_of_the_tessar_is_the_published_100_mm() {
    let p = paraxial_properties(&tessar(), 587.56);
    assert!((p.efl_mm - 100.0).abs() / 100.0 < 1e-3, "EFL {}", p.efl_mm);
    assert!(p.bfl_mm > 0.0 && p.entrance_pupil_radius_mm > 0.0);
    assert!((p.f_number - p.efl_mm / (2.0 * p.entrance_pupil_radius_mm)).abs() < 1e-12);
}

#[test]
fn snell_invariant_holds_at_every_refraction_measured_from_hit_points() {
    let system = tessar();
    let path = RayPath::plain(system.interface_count());
    let prepared = PreparedPath::new(&system, &path, WAVELENGTH);
    let indices = system.indices_at(WAVELENGTH);
    for (theta_deg, x, y) in [(0.0, 3.0, 4.0), (8.0, -2.0, 6.0), (15.0, 5.0, -7.0)] {
        let theta = f64::to_radians(theta_deg);
        let ray = beam_ray(theta, -5.0, x, y);
        let mut hits = vec![ray.origin];
        let trace = prepared.trace_with_hits(ray, &mut hits);
        assert_eq!(trace.status, RayStatus::ReachedSensor);
        for index in 0..system.interface_count() {
            let incoming = (hits[index + 1] - hits[index]).normalized();
            let outgoing = (hits[index + 2] - hits[index + 1]).normalized();
            let normal = surface_normal(&system, index, hits[index + 1]);
            let n1 = if index == 0 { 1.0 } else { indices[index - 1] };
            let n2 = indices[index];
            let sin_in = incoming.cross(normal).length();
            let sin_out = outgoing.cross(normal).length();
            assert!(
                (n1 * sin_in - n2 * sin_out).abs() < 1e-12,
                "interface {index}: {} vs {}",
                n1 * sin_in,
                n2 * sin_out
            );
            let coplanar = incoming.cross(normal).dot(outgoing);
            assert!(
                coplanar.abs() < 1e-12,
                "interface {index} not coplanar: {coplanar}"
            );
        }
    }
}

#[test]
fn a_ray_traced_back_from_its_sensor_hit_returns_to_its_origin() {
    let system = tessar();
    let forward = PreparedPath::new(
        &system,
        &RayPath::plain(system.interface_count()),
        WAVELENGTH,
    );
    let entrance_z = -5.0;
    let backward = PreparedPath::new(
        &system,
        &RayPath::plain_reversed(system.interface_count(), entrance_z),
        WAVELENGTH,
    );
    for (theta_deg, x, y) in [(0.0, 0.0, 10.0), (5.0, 7.0, -3.0), (12.0, -4.0, 2.0)] {
        let ray = beam_ray(f64::to_radians(theta_deg), entrance_z, x, y);
        let out = forward.trace(ray).outputs.unwrap();
        let back = backward.trace(Ray {
            origin: out.end_point,
            direction: -out.end_direction,
        });
        let returned = back.outputs.unwrap();
        assert!(
            (returned.end_point - ray.origin).length() < 1e-9,
            "{:?} vs {:?}",
            returned.end_point,
            ray.origin
        );
        assert!((returned.end_direction + ray.direction).length() < 1e-12);
        assert!(
            (returned.transmittance - out.transmittance).abs() < 1e-12,
            "reciprocity of τ"
        );
    }
}

#[test]
fn small_height_rays_match_the_paraxial_trace() {
    let system = tessar();
    let prepared = PreparedPath::new(&system, &RayPath::plain(system.interface_count()), 587.56);
    let states = trace_paraxial(
        &system,
        587.56,
        ParaxialRay {
            height_mm: 1.0,
            slope: 0.0,
        },
    );
    let paraxial_sensor_height = states[system.interface_count()].height_mm;
    let h = 1e-4;
    let trace = prepared.trace(beam_ray(0.0, 0.0, 0.0, h));
    let exact = trace.outputs.unwrap().sensor_mm[1];
    assert!(
        (exact / h - paraxial_sensor_height).abs() < 1e-6 * paraxial_sensor_height.abs().max(1.0),
        "{} vs {}",
        exact / h,
        paraxial_sensor_height
    );
    let slope = trace.outputs.unwrap().end_direction.y / trace.outputs.unwrap().end_direction.z;
    let efl = -h / slope;
    let paraxial_efl = paraxial_properties(&system, 587.56).efl_mm;
    assert!(
        (efl - paraxial_efl).abs() / paraxial_efl < 1e-6,
        "{efl} vs {paraxial_efl}"
    );
}

#[test]
fn transmittance_is_the_product_of_interface_factors() {
    let system = tessar();
    let ghost = Ghost { a: 2, b: 0 };
    let path = RayPath::ghost(system.interface_count(), ghost);
    let prepared = PreparedPath::new(&system, &path, WAVELENGTH);
    let indices = system.indices_at(WAVELENGTH);
    let ray = beam_ray(0.0, -1.0, 0.0, 0.0);
    let trace = prepared.trace(ray);
    let out = trace.outputs.unwrap();
    // On the axis every incidence is normal: τ is a product of normal-incidence factors.
    let mut expected = 1.0;
    for event in &path.events {
        let i = event.interface;
        let before = if i == 0 { 1.0 } else { indices[i - 1] };
        let (n1, n2) = match event.travel {
            Travel::Forward => (before, indices[i]),
            Travel::Backward => (indices[i], before),
        };
        let r = interface_reflectance(n1, n2, 1.0, system.interfaces[i].film.as_ref(), WAVELENGTH);
        expected *= match event.interaction {
            Interaction::Reflect => r,
            Interaction::Refract => 1.0 - r,
        };
    }
    assert!(
        (out.transmittance - expected).abs() < 1e-15,
        "{} vs {expected}",
        out.transmittance
    );
    assert!(out.transmittance > 0.0 && out.transmittance < 0.02 * 0.02);
    let plain = PreparedPath::new(
        &system,
        &RayPath::plain(system.interface_count()),
        WAVELENGTH,
    )
    .trace(ray);
    let tau = plain.outputs.unwrap().transmittance;
    assert!(tau > 0.9 && tau < 1.0, "plain τ {tau}");
}

#[test]
fn default_coating_sits_on_air_glass_interfaces_only() {
    let system = tessar();
    let coated: Vec<bool> = system.interfaces.iter().map(|i| i.film.is_some()).collect();
    // 0 air|glass, 1 glass|glass (cemented), 2 glass|air, 3 stop air|air, 4 air|glass,
    // 5 glass|air, 6 air|glass, 7 glass|air.
    assert_eq!(
        coated,
        vec![true, false, true, false, true, true, true, true]
    );
    assert_eq!(
        system.interfaces[0].film,
        Some(ThinFilm {
            index: 1.38,
            design_wavelength_nm: 550.0
        })
    );
}

#[test]
fn clipped_rays_keep_their_unbounded_outputs() {
    let system = tessar();
    let prepared = PreparedPath::new(
        &system,
        &RayPath::plain(system.interface_count()),
        WAVELENGTH,
    );
    let trace = prepared.trace(beam_ray(0.0, -5.0, 0.0, 18.0));
    assert!(
        matches!(trace.status, RayStatus::Clipped { interface: 3 }),
        "{:?}",
        trace.status
    );
    assert_eq!(trace.unbounded_status, RayStatus::ReachedSensor);
    let out = trace.outputs.unwrap();
    assert!(out.stop_normalized[1] > 1.0);
    assert!(trace.valid_outputs().is_none());
    let inside = prepared.trace(beam_ray(0.0, -5.0, 0.0, 5.0));
    assert_eq!(inside.status, RayStatus::ReachedSensor);
    assert!(inside.outputs.unwrap().relative_radius() < 1.0);
}

#[test]
fn misses_and_total_internal_reflection_are_reported_as_statuses() {
    let system = tessar();
    let prepared = PreparedPath::new(
        &system,
        &RayPath::plain(system.interface_count()),
        WAVELENGTH,
    );
    // Far outside the first sphere (R = 42.97): no intersection at all.
    let trace = prepared.trace(beam_ray(0.0, -5.0, 0.0, 60.0));
    assert_eq!(trace.status, RayStatus::Missed { interface: 0 });
    assert!(trace.outputs.is_none());
    // A steep ray inside the first element reaches its rear face beyond the critical angle.
    let glass_block = r#"format = "flarefit-lens"
format_version = 1
name = "prism"
[provenance]
source = "test"
[sensor]
width_mm = 36.0
height_mm = 24.0
[[interface]]
radius_mm = 0.0
thickness_mm = 10.0
semi_aperture_mm = 50.0
n_d = 1.9
[[interface]]
radius_mm = 0.0
thickness_mm = 10.0
semi_aperture_mm = 50.0
stop = true
n_d = 1.9
[[interface]]
radius_mm = -12.0
thickness_mm = 10.0
semi_aperture_mm = 11.5
"#;
    let lens = parse_lens_file(glass_block, "prism").unwrap();
    let block = OpticalSystem::from_lens_file(&lens, None).unwrap();
    let prepared = PreparedPath::new(&block, &RayPath::plain(block.interface_count()), WAVELENGTH);
    // Parallel to the axis at 8 mm the rear sphere (R = −12) is met at sin i = 2/3 > 1/1.9.
    let trace = prepared.trace(beam_ray(0.0, -1.0, 0.0, 8.0));
    assert_eq!(
        trace.status,
        RayStatus::TotalInternalReflection { interface: 2 }
    );
    assert_eq!(
        trace.unbounded_status,
        RayStatus::TotalInternalReflection { interface: 2 }
    );
}

#[test]
fn ghost_enumeration_follows_the_rule() {
    let system = tessar();
    // 7 reflecting interfaces: 3 in front of the stop, 4 behind: C(3,2) + C(4,2) = 9.
    assert_eq!(
        enumerate_ghosts(&system, GhostRule::SameSideOfStop).len(),
        9
    );
    assert_eq!(enumerate_ghosts(&system, GhostRule::AllPairs).len(), 21);
    assert!(enumerate_ghosts(&system, GhostRule::AllPairs)
        .iter()
        .all(|g| g.a > g.b && g.a != 3 && g.b != 3));
}
