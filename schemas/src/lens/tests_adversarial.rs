//! Hostile lens files: names that would become paths outside the output directory, sizes
//! beyond the documented limits, extreme values, fixed-size arrays with extra elements,
//! and error text that must stay one short, escaped line.

use super::*;
use crate::input_limits::MAX_INTERFACES;

const PRIME: &str = r#"format = "flarefit-lens"
format_version = 1
name = "test-prime"

[provenance]
source = "made up for tests"

[sensor]
width_mm = 36.0
height_mm = 24.0

[[interface]]
radius_mm = 50.0
thickness_mm = 5.0
semi_aperture_mm = 10.0
n_d = 1.5
v_d = 60.0

[[interface]]
radius_mm = 0.0
thickness_mm = 4.0
semi_aperture_mm = 6.0
stop = true

[[interface]]
radius_mm = -40.0
thickness_mm = 40.0
semi_aperture_mm = 9.0
"#;

fn edited(from: &str, to: &str) -> String {
    assert!(PRIME.contains(from), "test bug: `{from}` not in PRIME");
    PRIME.replacen(from, to, 1)
}

fn error_of(source: &str) -> LensError {
    parse_lens_file(source, "hostile.toml").expect_err("must be rejected")
}

/// The error's text: one line, no raw control character, and a bounded length.
fn checked_text(error: &LensError) -> String {
    let text = error.to_string();
    assert!(!text.chars().any(char::is_control), "{text:?}");
    assert!(
        text.chars().count() < 800,
        "{} characters",
        text.chars().count()
    );
    text
}

#[test]
fn the_base_file_is_valid() {
    parse_lens_file(PRIME, "hostile.toml").unwrap();
}

#[test]
fn names_that_would_leave_the_output_directory_are_refused_where_they_are_read() {
    for name in [
        "../../escaped-lens",
        "/tmp/absolute-lens",
        "a/b",
        ".hidden",
        "x@y",
        "",
    ] {
        let error = error_of(&edited(
            "name = \"test-prime\"",
            &format!("name = {name:?}"),
        ));
        assert_eq!(error.field, "name", "{error}");
        assert_eq!(error.line, Some(3), "{error}");
        assert!(checked_text(&error).starts_with("lens file `hostile.toml`, line 3: name = "));
    }
}

#[test]
fn zoom_positions_with_path_characters_are_refused() {
    for position in ["a/b", "..", "../up", ".x", "a\\\\b"] {
        let source = edited(
            "[[interface]]",
            &format!(
                "[zoom]\npositions = [\"{position}\"]\ndefault = \"{position}\"\n\n[[interface]]"
            ),
        );
        let error = error_of(&source);
        assert_eq!(error.field, "zoom.positions[0]", "{error}");
        assert!(error.problem.contains("file names"), "{error}");
    }
}

fn with_interfaces(count: usize) -> String {
    let mut source = PRIME.to_string();
    for _ in 3..count {
        source.push_str(
            "\n[[interface]]\nradius_mm = 0.0\nthickness_mm = 1.0\nsemi_aperture_mm = 9.0\n",
        );
    }
    source
}

#[test]
fn more_interfaces_than_the_limit_are_refused() {
    parse_lens_file(&with_interfaces(MAX_INTERFACES), "x.toml").unwrap();
    for count in [MAX_INTERFACES + 1, 50_008] {
        let error = error_of(&with_interfaces(count));
        assert!(error.problem.contains("at most 128 interfaces"), "{error}");
        assert!(checked_text(&error).contains(&format!("({count} interfaces)")));
    }
}

#[test]
fn extreme_finite_values_are_refused_with_their_line_and_a_short_number() {
    let cases = [
        (
            "thickness_mm = 5.0",
            "thickness_mm = 1e308",
            "interface[0].thickness_mm",
            14,
            "1e308",
        ),
        (
            "semi_aperture_mm = 6.0",
            "semi_aperture_mm = 1e308",
            "interface[1].semi_aperture_mm",
            22,
            "1e308",
        ),
        (
            "semi_aperture_mm = 6.0",
            "semi_aperture_mm = 1e-300",
            "interface[1].semi_aperture_mm",
            22,
            "1e-300",
        ),
        (
            "width_mm = 36.0",
            "width_mm = 1e308",
            "sensor.width_mm",
            9,
            "1e308",
        ),
        (
            "width_mm = 36.0",
            "width_mm = 1e-300",
            "sensor.width_mm",
            9,
            "1e-300",
        ),
        (
            "radius_mm = 0.0",
            "radius_mm = 1e300",
            "interface[1].radius_mm",
            20,
            "1e300",
        ),
        ("n_d = 1.5", "n_d = 1e300", "interface[0].n_d", 16, "1e300"),
    ];
    for (from, to, field, line, value) in cases {
        let error = error_of(&edited(from, to));
        assert_eq!(error.field, field, "{error}");
        assert_eq!(error.line, Some(line), "{error}");
        let text = checked_text(&error);
        assert!(text.contains(&format!("{field} = {value}: ")), "{text}");
        assert!(!text.contains("00000000"), "{text}");
    }
}

#[test]
fn fixed_size_arrays_take_exactly_their_length() {
    let sellmeier = |b: &str, c: &str| {
        edited(
            "n_d = 1.5\nv_d = 60.0",
            &format!("sellmeier = {{ b = {b}, c_um2 = {c} }}"),
        )
    };
    let good = sellmeier("[1.03, 0.23, 1.01]", "[0.006, 0.02, 103.5]");
    parse_lens_file(&good, "x.toml").unwrap();
    for (source, problem) in [
        (
            sellmeier("[1.03, 0.23, 1.01, 4.0, 5.0]", "[0.006, 0.02, 103.5]"),
            "expected an array of 3 values, found 5",
        ),
        (
            sellmeier("[1.03, 0.23, 1.01]", "[0.006, 0.02, 103.5, \"x\"]"),
            "invalid type: string \"x\", expected f64",
        ),
        (
            sellmeier("[1.03, 0.23]", "[0.006, 0.02, 103.5]"),
            "expected an array of 3 values, found 2",
        ),
    ] {
        let error = error_of(&source);
        assert_eq!(error.line, Some(16), "{error}");
        assert!(checked_text(&error).contains(problem), "{error}");
    }
}

#[test]
fn control_characters_and_huge_values_are_escaped_and_cut() {
    let error = error_of(&edited(
        "name = \"test-prime\"",
        "name = \"evil\\u001b[31m/x\"",
    ));
    let text = checked_text(&error);
    assert!(text.contains("\\u{1b}[31m"), "{text}");
    let huge = "y".repeat(900_000);
    let error = error_of(&edited(
        "name = \"test-prime\"",
        &format!("name = \"{huge}/\""),
    ));
    let text = checked_text(&error);
    assert!(text.contains('…'), "{text}");
}

#[test]
fn parser_errors_take_one_line() {
    for source in [
        "[interface\nradius_mm = 1.0\n".to_string(),
        format!("x = {}{}\n", "[".repeat(300), "]".repeat(300)),
        "name = \"unterminated\n".to_string(),
    ] {
        checked_text(&error_of(&source));
    }
}

#[test]
fn surfaces_crossing_inside_the_clear_aperture_are_found_with_the_rim_gap() {
    assert!(find_sag_crossings(&parse_lens_file(PRIME, "x.toml").unwrap()).is_empty());
    // R = 50 mm in front of a flat stop of 6 mm: the front surface's sag at 6 mm is
    // 0.36 mm, so an axial gap of 0.3 mm goes negative before the stop's rim.
    let lens = parse_lens_file(
        &edited("thickness_mm = 5.0", "thickness_mm = 0.3"),
        "x.toml",
    )
    .unwrap();
    let crossings = find_sag_crossings(&lens);
    assert_eq!(crossings.len(), 1, "{crossings:?}");
    let crossing = &crossings[0];
    assert_eq!(crossing.front, 0);
    let sag_at_rim = 50.0 - (50.0f64 * 50.0 - 36.0).sqrt();
    assert!(
        (crossing.rim_gap_mm - (0.3 - sag_at_rim)).abs() < 1e-12,
        "{crossing:?}"
    );
    assert!(crossing.min_gap_mm < 0.0);
    let text = crossing.to_string();
    assert!(
        text.starts_with("interface[0] and interface[1] cross inside the clear aperture"),
        "{text}"
    );
    assert!(text.contains("at the rim"), "{text}");
}

#[test]
fn lens_files_are_read_only_when_regular_and_small() {
    let directory = tempfile::tempdir().unwrap();
    let error = load_lens_file(directory.path()).unwrap_err();
    assert!(error.problem.contains("not a regular file"), "{error}");
    let large = directory.path().join("large.toml");
    crate::atomic_write::write_atomically(
        &large,
        &vec![b'#'; (crate::input_limits::MAX_TEXT_FILE_BYTES + 1) as usize],
    )
    .unwrap();
    let error = load_lens_file(&large).unwrap_err();
    assert!(
        error.problem.contains("more than the 1048576-byte limit"),
        "{error}"
    );
}
