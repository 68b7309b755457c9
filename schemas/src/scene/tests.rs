//! Scene file parsing and validation: one valid file, and small edits of it that each
//! break one rule and must name the field, the value and the line.

use super::*;

const VALID: &str = r#"format = "flarefit-scene"
format_version = 1
name = "test-scene"

[camera]
sensor_width_mm = 36.0
sensor_height_mm = 24.0
resolution = [1920, 1080]

[angles]
field_of_view_deg = 60.0
margin_deg = 5.0

[iris]
shape = "polygon"
blades = 6
f_number_range = [2.8, 8.0]

[colour]
mode = "spectral"

[budget]
sensor_px = 0.5
tau_relative = 0.02

[threshold]
relative = 0.01
max_ghosts = 20
"#;

fn edited(from: &str, to: &str) -> String {
    assert!(VALID.contains(from), "the valid file has no `{from}`");
    VALID.replacen(from, to, 1)
}

/// The error of `source`, which must fail, with its field, line and value checked.
fn expect_error(source: &str, field: &str, line: usize, value: &str) -> SceneError {
    let error = parse_scene_file(source, "scene.toml").expect_err("must be rejected");
    assert_eq!(error.field, field, "{error}");
    assert_eq!(error.line, Some(line), "{error}");
    assert_eq!(error.value, value, "{error}");
    assert!(error
        .to_string()
        .starts_with("scene file `scene.toml`, line"));
    error
}

#[test]
fn the_valid_scene_parses_and_derives_its_angles_and_pixel() {
    let scene = parse_scene_file(VALID, "scene.toml").unwrap();
    assert_eq!(scene.angle_range_deg(), [0.0, 35.0]);
    // 36 mm over 1920 columns against 24 mm over 1080 rows: the width is the smaller.
    assert!((scene.pixel_size_mm() - 36.0 / 1920.0).abs() < 1e-15);
    assert!((scene.sensor_budget_mm() - 0.5 * 36.0 / 1920.0).abs() < 1e-15);
    assert_eq!(scene.iris.blades, Some(6));
    assert_eq!(scene.threshold.max_ghosts, Some(20));
}

#[test]
fn an_explicit_range_replaces_the_field_of_view() {
    let source = edited(
        "field_of_view_deg = 60.0\nmargin_deg = 5.0",
        "range_deg = [5.0, 25.0]",
    );
    let scene = parse_scene_file(&source, "scene.toml").unwrap();
    assert_eq!(scene.angle_range_deg(), [5.0, 25.0]);
}

#[test]
fn colour_modes_keep_the_right_table_wavelengths() {
    let table = [475.0f32, 550.0, 650.0];
    let spectral = parse_scene_file(VALID, "s").unwrap();
    assert_eq!(spectral.kept_wavelengths(&table), Ok(vec![0, 1, 2]));
    let mono = parse_scene_file(&edited("\"spectral\"", "\"mono\""), "s").unwrap();
    assert_eq!(mono.kept_wavelengths(&[475.0, 560.0, 650.0]), Ok(vec![1]));
    let listed = edited(
        "mode = \"spectral\"",
        "mode = \"wavelengths\"\nwavelengths_nm = [650.2, 475.0]",
    );
    let listed = parse_scene_file(&listed, "s").unwrap();
    assert_eq!(listed.kept_wavelengths(&table), Ok(vec![0, 2]));
    assert_eq!(listed.kept_wavelengths(&[475.0, 550.0]), Err(650.2));
}

#[test]
fn bad_values_name_their_field_line_and_value() {
    expect_error(
        &edited("sensor_px = 0.5", "sensor_px = -1.0"),
        "budget.sensor_px",
        23,
        "-1",
    );
    expect_error(
        &edited("tau_relative = 0.02", "tau_relative = 2.0"),
        "budget.tau_relative",
        24,
        "2",
    );
    expect_error(
        &edited("resolution = [1920, 1080]", "resolution = [1920, 0]"),
        "camera.resolution[1]",
        8,
        "0",
    );
    expect_error(
        &edited("margin_deg = 5.0", "margin_deg = 70.0"),
        "angles.margin_deg",
        12,
        "70",
    );
    expect_error(&edited("blades = 6", "blades = 2"), "iris.blades", 16, "2");
    expect_error(
        &edited("f_number_range = [2.8, 8.0]", "f_number_range = [8.0, 2.8]"),
        "iris.f_number_range",
        17,
        "[8.0, 2.8]",
    );
    expect_error(
        &edited("relative = 0.01", "relative = 1.5"),
        "threshold.relative",
        27,
        "1.5",
    );
    expect_error(
        &edited("max_ghosts = 20", "max_ghosts = 0"),
        "threshold.max_ghosts",
        28,
        "0",
    );
    expect_error(
        &edited("format_version = 1", "format_version = 2"),
        "format_version",
        2,
        "2",
    );
}

#[test]
fn contradictory_or_missing_choices_are_rejected() {
    let both = edited(
        "margin_deg = 5.0",
        "margin_deg = 5.0\nrange_deg = [0.0, 10.0]",
    );
    expect_error(&both, "angles.range_deg", 13, "[0.0, 10.0]");
    let both_thresholds = edited("relative = 0.01", "relative = 0.01\nabsolute = 0.5");
    expect_error(&both_thresholds, "threshold.absolute", 28, "0.5");
    let round_with_blades = edited("shape = \"polygon\"", "shape = \"round\"");
    expect_error(&round_with_blades, "iris.blades", 16, "6");
    let list_without_mode = edited("mode = \"spectral\"", "mode = \"wavelengths\"");
    expect_error(&list_without_mode, "colour.mode", 20, "\"wavelengths\"");
}

#[test]
fn syntax_errors_and_unknown_keys_give_the_line() {
    let unknown = edited("sensor_px = 0.5", "sensor_px = 0.5\nsensor_pixels = 1.0");
    let error = parse_scene_file(&unknown, "scene.toml").unwrap_err();
    assert_eq!(error.line, Some(24), "{error}");
    assert!(error.problem.contains("sensor_pixels"), "{error}");
    let bad_shape = edited("\"polygon\"", "\"hexagon\"");
    let error = parse_scene_file(&bad_shape, "scene.toml").unwrap_err();
    assert_eq!(error.line, Some(15), "{error}");
    assert!(error.problem.contains("hexagon"), "{error}");
}

#[test]
fn a_missing_file_is_an_error_naming_it() {
    let error = load_scene_file(std::path::Path::new("/nonexistent/scene.toml")).unwrap_err();
    assert_eq!(error.file, "/nonexistent/scene.toml");
    assert!(error.problem.starts_with("cannot read"), "{error}");
}

#[test]
fn fixed_size_arrays_with_extra_elements_are_refused_on_their_line() {
    for (from, to, line) in [
        (
            "resolution = [1920, 1080]",
            "resolution = [1920, 1080, 3]",
            8,
        ),
        ("resolution = [1920, 1080]", "resolution = [1920]", 8),
        (
            "f_number_range = [2.8, 8.0]",
            "f_number_range = [2.8, 8.0, 11.0]",
            17,
        ),
        (
            "field_of_view_deg = 60.0\nmargin_deg = 5.0",
            "range_deg = [0.0, 10.0, 20.0]",
            11,
        ),
    ] {
        let error = parse_scene_file(&edited(from, to), "scene.toml").expect_err(to);
        assert_eq!(error.line, Some(line), "{error}");
        let text = error.to_string();
        assert!(text.contains("expected an array of"), "{text}");
        assert!(!text.contains('\n'), "{text}");
    }
    let scene = parse_scene_file(
        &edited(
            "field_of_view_deg = 60.0\nmargin_deg = 5.0",
            "range_deg = [0.0, 10.0]",
        ),
        "scene.toml",
    )
    .unwrap();
    assert_eq!(scene.angles.range_deg, Some([0.0, 10.0]));
}

#[test]
fn scene_errors_escape_control_characters_and_cut_long_values() {
    let source = edited("[camera]", "[camera\u{7}]");
    let text = parse_scene_file(&source, "scene.toml")
        .unwrap_err()
        .to_string();
    assert!(!text.chars().any(char::is_control), "{text:?}");
    let huge = format!("sensor_px = {}", "9".repeat(5000));
    let text = parse_scene_file(&edited("sensor_px = 0.5", &huge), "scene.toml")
        .unwrap_err()
        .to_string();
    assert!(text.chars().count() < 800, "{text}");
}
