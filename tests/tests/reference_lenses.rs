//! Conformance of the lens library and the tracer with the facts measured on the reference
//! prescriptions (`lenses/reference/README.md`): paraxial focal lengths and ghost
//! counts, for every lens and zoom position.

use flarefit_lenses::library::load_library_lens;
use flarefit_lenses::{enumerate_ghosts, paraxial_properties, GhostRule, OpticalSystem};

/// One reference fact: lens, position, EFL as printed in the README and its decimals, ghost
/// counts (same side of the stop, all pairs; `None` where the README gives none).
struct Reference {
    lens: &'static str,
    position: Option<&'static str>,
    efl_mm: f64,
    decimals: i32,
    ghosts: Option<(usize, usize)>,
}

const fn fact(
    lens: &'static str,
    position: Option<&'static str>,
    efl_mm: f64,
    decimals: i32,
    ghosts: Option<(usize, usize)>,
) -> Reference {
    Reference {
        lens,
        position,
        efl_mm,
        decimals,
        ghosts,
    }
}

const REFERENCES: &[Reference] = &[
    fact("heliar-tronnier", None, 99.2, 1, Some((13, 28))),
    fact("double-gauss-angenieux", None, 50.0, 1, Some((42, 91))),
    fact("itoh-zoom", Some("short"), 99.9, 1, Some((73, 153))),
    fact("itoh-zoom", Some("mid"), 118.6, 1, Some((73, 153))),
    fact("itoh-zoom", Some("long"), 145.7, 1, Some((73, 153))),
    fact("nikon-zoom", Some("short"), 57.2, 1, Some((142, 210))),
    fact("nikon-zoom", Some("mid"), 93.0, 1, Some((142, 210))),
    fact("nikon-zoom", Some("long"), 143.1, 1, Some((142, 210))),
    fact("canon-zoom", Some("short"), 72.1, 1, Some((312, 528))),
    fact("canon-zoom", Some("mid"), 134.9, 1, Some((312, 528))),
    fact("canon-zoom", Some("long"), 193.9, 1, Some((312, 528))),
    fact("brendel-tessar", None, 100.0, 1, None),
    fact("kreitzer-tele", None, 400.9, 1, None),
    fact("wideangle-usp4310222", None, 14.3, 1, None),
    fact("fisheye-nikon10-5", None, 9.9, 1, None),
    fact("nikon-28-75", None, 28.9, 1, None),
    fact("pbrt-dgauss50", None, 50.36, 2, None),
    fact("pbrt-wide22", None, 22.02, 2, None),
    fact("pbrt-fisheye10", None, 9.99, 2, None),
    fact("pbrt-tele250", None, 249.6, 1, None),
];

fn system(reference: &Reference) -> OpticalSystem {
    let lens =
        load_library_lens(reference.lens).unwrap_or_else(|e| panic!("{}: {e}", reference.lens));
    OpticalSystem::from_lens_file(&lens, reference.position).unwrap()
}

/// The EFL must agree within 0.1 %, or within the rounding of the printed value where that is
/// coarser (14.3 mm printed to 0.1 mm carries ±0.05 mm).
#[test]
fn focal_lengths_match_the_measured_reference_values() {
    let mut report = Vec::new();
    for reference in REFERENCES {
        let efl = paraxial_properties(&system(reference), 587.56).efl_mm;
        let rounding = 0.5 * 10f64.powi(-reference.decimals);
        let tolerance = (1e-3 * reference.efl_mm).max(rounding);
        let error = (efl - reference.efl_mm).abs();
        report.push(format!(
            "{}@{:?}: {efl:.3} vs {} (±{tolerance:.3})",
            reference.lens, reference.position, reference.efl_mm
        ));
        assert!(error <= tolerance, "{}", report.last().unwrap());
    }
    println!("{}", report.join("\n"));
}

#[test]
fn ghost_counts_are_the_published_ones() {
    for reference in REFERENCES {
        let Some((same_side, all_pairs)) = reference.ghosts else {
            continue;
        };
        let system = system(reference);
        assert_eq!(
            enumerate_ghosts(&system, GhostRule::SameSideOfStop).len(),
            same_side,
            "{}",
            reference.lens
        );
        assert_eq!(
            enumerate_ghosts(&system, GhostRule::AllPairs).len(),
            all_pairs,
            "{}",
            reference.lens
        );
    }
}

#[test]
fn every_library_lens_traces_an_axial_ray_to_the_axis() {
    use flarefit_lenses::collimated_beam::beam_ray;
    use flarefit_lenses::{PreparedPath, RayPath, RayStatus};
    for reference in REFERENCES {
        let system = system(reference);
        let path = PreparedPath::new(&system, &RayPath::plain(system.interface_count()), 550.0);
        let trace = path.trace(beam_ray(0.0, system.entrance_plane_z_mm(), 0.0, 0.0));
        assert_eq!(trace.status, RayStatus::ReachedSensor, "{}", reference.lens);
        let sensor = trace.outputs.unwrap().sensor_mm;
        assert!(
            sensor[0].abs() < 1e-12 && sensor[1].abs() < 1e-12,
            "{}: {sensor:?}",
            reference.lens
        );
    }
}
