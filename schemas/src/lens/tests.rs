//! Data-driven checks of lens file parsing and validation: one valid file, and many small
//! edits of it that each break one rule.

use super::*;

const VALID: &str = r#"format = "flarefit-lens"
format_version = 1
name = "test-zoom"

[provenance]
source = "made up for tests"

[sensor]
width_mm = 36.0
height_mm = 24.0

[zoom]
positions = ["short", "long"]
default = "short"

[[interface]]
radius_mm = 50.0
thickness_mm = 5.0
semi_aperture_mm = 10.0
n_d = 1.5
v_d = 60.0

[[interface]]
radius_mm = -50.0
thickness_mm = { short = 3.0, long = 6.0 }
semi_aperture_mm = 10.0

[[interface]]
radius_mm = 0.0
thickness_mm = 4.0
semi_aperture_mm = 6.0
stop = true

[[interface]]
radius_mm = 40.0
thickness_mm = 4.0
semi_aperture_mm = 9.0
glass = "N-BK7"
coating = { wavelength_nm = 500.0, index = 1.38 }

[[interface]]
radius_mm = -40.0
thickness_mm = 40.0
semi_aperture_mm = 9.0
coating = "none"
"#;

/// Replaces the `occurrence`-th (0-based) `from` in VALID by `to`, parses, and checks that
/// the error names `field`, points at `line` and mentions `problem`.
fn check_error(from: &str, occurrence: usize, to: &str, field: &str, line: usize, problem: &str) {
    let start = VALID
        .match_indices(from)
        .nth(occurrence)
        .unwrap_or_else(|| panic!("test bug: `{from}` #{occurrence} not in VALID"))
        .0;
    let source = format!("{}{}{}", &VALID[..start], to, &VALID[start + from.len()..]);
    let error = parse_lens_file(&source, "test.toml").expect_err("edited file must be rejected");
    let text = error.to_string();
    assert_eq!(error.field, field, "field of: {text}");
    assert_eq!(error.line, Some(line), "line of: {text}");
    assert!(
        text.contains(problem),
        "`{text}` should mention `{problem}`"
    );
    assert!(text.starts_with("lens file `test.toml`"), "{text}");
}

#[test]
fn valid_file_parses() {
    let lens = parse_lens_file(VALID, "test.toml").unwrap();
    assert_eq!(lens.interfaces.len(), 5);
    assert_eq!(lens.stop_index(), Some(2));
    assert_eq!(lens.interfaces[1].thickness_mm.at(Some("long")), Some(6.0));
    assert_eq!(lens.default_coating, CoatingFilm::default());
    assert_eq!(
        lens.interfaces[4].coating,
        CoatingChoice::Keyword(CoatingKeyword::None)
    );
}

#[test]
fn index_below_one() {
    check_error(
        "n_d = 1.5",
        0,
        "n_d = 0.9",
        "interface[0].n_d",
        20,
        "must be ≥ 1",
    );
}

#[test]
fn semi_aperture_not_positive() {
    check_error(
        "semi_aperture_mm = 10.0",
        0,
        "semi_aperture_mm = 0.0",
        "interface[0].semi_aperture_mm",
        19,
        "greater than 0",
    );
    check_error(
        "semi_aperture_mm = 6.0",
        0,
        "semi_aperture_mm = -1.0",
        "interface[2].semi_aperture_mm",
        31,
        "greater than 0",
    );
}

#[test]
fn semi_aperture_wider_than_radius() {
    check_error(
        "semi_aperture_mm = 9.0",
        0,
        "semi_aperture_mm = 41.0",
        "interface[3].semi_aperture_mm",
        37,
        "larger than |radius_mm|",
    );
}

#[test]
fn stop_count() {
    check_error("stop = true\n", 0, "", "interface", 16, "none has");
    check_error(
        "coating = \"none\"",
        0,
        "stop = true",
        "interface[4].stop",
        45,
        "interfaces [2, 4] do",
    );
}

#[test]
fn non_finite_numbers() {
    check_error(
        "radius_mm = 40.0",
        0,
        "radius_mm = nan",
        "interface[3].radius_mm",
        35,
        "finite",
    );
    check_error(
        "thickness_mm = 4.0",
        1,
        "thickness_mm = inf",
        "interface[3].thickness_mm",
        36,
        "finite",
    );
    check_error(
        "width_mm = 36.0",
        0,
        "width_mm = -inf",
        "sensor.width_mm",
        9,
        "finite",
    );
}

#[test]
fn negative_axial_gap() {
    check_error(
        "long = 6.0",
        0,
        "long = -6.0",
        "interface[1].thickness_mm.long",
        25,
        "cross",
    );
}

#[test]
fn unknown_glass() {
    check_error(
        "\"N-BK7\"",
        0,
        "\"N-BK99\"",
        "interface[3].glass",
        38,
        "unknown glass",
    );
}

#[test]
fn zoom_positions_must_match() {
    check_error(
        "long = 6.0",
        0,
        "tele = 6.0",
        "interface[1].thickness_mm.tele",
        25,
        "not a zoom position",
    );
    check_error(
        "default = \"short\"",
        0,
        "default = \"wide\"",
        "zoom.default",
        14,
        "not one of the positions",
    );
}

#[test]
fn syntax_and_type_errors_name_the_line() {
    let source = VALID.replace("radius_mm = -50.0", "radius_mm = \"round\"");
    let error = parse_lens_file(&source, "x.toml").unwrap_err();
    assert_eq!(error.line, Some(24), "{error}");
    let source = VALID.replace("v_d = 60.0", "v_d = 60.0\nabbe = 3.0");
    let error = parse_lens_file(&source, "x.toml").unwrap_err();
    assert!(error.to_string().contains("abbe"), "{error}");
}

#[test]
fn written_toml_reads_back_identically() {
    let lens = parse_lens_file(VALID, "test.toml").unwrap();
    let written = lens_file_to_toml(&lens, &["header"]);
    let again = parse_lens_file(&written, "written.toml").unwrap();
    assert_eq!(lens, again);
    assert_eq!(written, lens_file_to_toml(&again, &["header"]));
}

#[test]
fn missing_file_is_an_error() {
    let error = load_lens_file(std::path::Path::new("/nonexistent/lens.toml")).unwrap_err();
    assert!(error.to_string().contains("cannot read"), "{error}");
}
