//! The stress suite of `flarefit validate --stress`: nothing non-finite anywhere, the cases
//! that are documented as meeting their bounds meet them, the others carry a reason, and the
//! sag-crossing check finds exactly the library lenses known to have crossing surfaces.

use flarefit::lens_argument::resolve_lens_argument;
use flarefit::validation::sag_crossing::find_sag_crossings;
use flarefit::validation::stress_cases::{run_stress_suite, STRESS_CASES};
use flarefit_lenses::library::library_names;
use indicatif::ProgressBar;

#[test]
fn the_stress_suite_stays_finite_and_meets_or_flags_every_bound() {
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
    }
    let must_pass = [
        "extreme_angles",
        "total_internal_reflection",
        "caustic",
        "f32_high_exponents",
        "few_valid_samples",
        "lens_file_edges: stop larger than its neighbours",
        "lens_file_edges: zero-thickness gap",
        "focal_length_extremes: kreitzer-tele",
        "sag_crossings: other library lenses",
    ];
    for name in must_pass {
        let outcome = outcomes.iter().find(|o| o.name == name).unwrap();
        assert!(outcome.passed, "{outcome:?}");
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
