//! The stress suite of `flarefit validate --stress`: nothing non-finite anywhere, every
//! outcome has the status ARCHITECTURE.md's stress table documents for it (a case that
//! starts to meet its bound, or stops meeting it, fails until the table is updated), and
//! the sag-crossing check finds exactly the library lenses known to have crossing surfaces.

use flarefit::lens_argument::resolve_lens_argument;
use flarefit::validation::sag_crossing::find_sag_crossings;
use flarefit::validation::stress_cases::{run_stress_suite, STRESS_CASES};
use flarefit_lenses::library::library_names;
use indicatif::ProgressBar;

/// The status column of ARCHITECTURE.md's stress table, per outcome: `true` meets its
/// bound, `false` is flagged with a reason.
const DOCUMENTED_STATUS: &[(&str, bool)] = &[
    ("extreme_angles", true),
    ("aperture_edges", false),
    ("total_internal_reflection", true),
    ("caustic", true),
    ("focal_length_extremes: fisheye-nikon10-5", false),
    ("focal_length_extremes: kreitzer-tele", true),
    ("curvature_extremes", false),
    ("f32_high_exponents", true),
    ("few_valid_samples", true),
    ("lens_file_edges: stop larger than its neighbours", true),
    ("lens_file_edges: zero-thickness gap", true),
    ("sag_crossings: fisheye-nikon10-5", false),
    ("sag_crossings: nikon-28-75", false),
    ("sag_crossings: wideangle-usp4310222", false),
    ("sag_crossings: other library lenses", true),
];

#[test]
fn the_stress_suite_stays_finite_and_every_case_has_its_documented_status() {
    let outcomes = run_stress_suite(&[], &ProgressBar::hidden()).unwrap();
    for case in STRESS_CASES {
        assert!(
            outcomes.iter().any(|o| o.name.starts_with(case)),
            "case {case} missing"
        );
    }
    for o in &outcomes {
        assert_eq!(o.non_finite_values, 0, "{o:?}");
        assert_eq!(o.passed, o.flag_reason.is_none(), "{o:?}");
        let documented = DOCUMENTED_STATUS
            .iter()
            .find(|(name, _)| *name == o.name)
            .unwrap_or_else(|| panic!("{} is not in ARCHITECTURE.md's stress table", o.name));
        assert_eq!(
            o.passed, documented.1,
            "{} changed status: update ARCHITECTURE.md's stress table ({o:?})",
            o.name
        );
    }
    for (name, _) in DOCUMENTED_STATUS {
        assert!(
            outcomes.iter().any(|o| o.name == *name),
            "documented outcome {name} missing"
        );
    }
    assert!(run_stress_suite(&["no_such_case".into()], &ProgressBar::hidden()).is_err());
}

#[test]
fn sag_crossings_are_found_in_exactly_the_known_lenses() {
    let mut found = Vec::new();
    for name in library_names() {
        let lens = resolve_lens_argument(name).unwrap();
        for crossing in find_sag_crossings(&lens.system, 200) {
            assert!(
                crossing.min_gap_mm < 0.0 && crossing.min_gap_mm > -0.25,
                "{name}: {crossing:?}"
            );
            found.push((name.to_string(), crossing.front));
        }
    }
    let known = [
        ("fisheye-nikon10-5", 9),
        ("fisheye-nikon10-5", 14),
        ("nikon-28-75", 3),
        ("wideangle-usp4310222", 20),
    ];
    let known: Vec<(String, usize)> = known.iter().map(|(n, f)| (n.to_string(), *f)).collect();
    assert_eq!(found, known);
}
