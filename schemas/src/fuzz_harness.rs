//! The fuzz harness of the decoders that read untrusted bytes: the table decoder, the lens
//! parser and the scene parser. Each target runs a fixed number of seeded proptest cases
//! inside `cargo test` (CI), so it is deterministic and small; set `FLAREFIT_FUZZ_CASES`
//! to run more. Every case must end in a value or an error, never a panic, and every error
//! must print as one line without control characters and at bounded length.

use std::sync::atomic::{AtomicUsize, Ordering};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use crate::coefficient_table::test_tables::small_table;
use crate::coefficient_table::{CoefficientTable, TABLE_FRAME};
use crate::lens::{find_sag_crossings, lens_file_to_toml, parse_lens_file};
use crate::scene::parse_scene_file;

/// Cases per target unless `FLAREFIT_FUZZ_CASES` says otherwise.
const DEFAULT_CASES: u32 = 1000;

fn cases() -> u32 {
    std::env::var("FLAREFIT_FUZZ_CASES")
        .ok()
        .and_then(|text| text.parse().ok())
        .unwrap_or(DEFAULT_CASES)
}

/// Runs `test` on `cases()` values of `strategy` from a fixed seed and returns how many ran.
fn run_target<S: Strategy>(
    name: &str,
    strategy: S,
    test: impl Fn(S::Value) -> Result<(), TestCaseError>,
) -> usize {
    let config = Config {
        cases: cases(),
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let count = AtomicUsize::new(0);
    let result = runner.run(&strategy, |value| {
        count.fetch_add(1, Ordering::Relaxed);
        test(value)
    });
    if let Err(error) = result {
        panic!("fuzz target {name}: {error}");
    }
    let ran = count.load(Ordering::Relaxed);
    eprintln!("fuzz target {name}: {ran} cases");
    ran
}

/// An error message must be one line, free of control characters and not flood a terminal.
fn check_message(message: &str) -> Result<(), TestCaseError> {
    prop_assert!(
        !message.chars().any(char::is_control),
        "control character in {message:?}"
    );
    prop_assert!(
        message.chars().count() <= 1200,
        "{} characters",
        message.chars().count()
    );
    Ok(())
}

/// One edit of a text: delete `delete` characters at `at` (a fraction of the length) and
/// insert `insert`.
fn edit_strategy() -> impl Strategy<Value = (f64, usize, String)> {
    (
        0.0..1.0f64,
        0usize..24,
        "[ -~\n\t\u{1b}\u{7}\u{0}é\u{2028}\\[\\]{}=\"',.0-9e+-]{0,24}",
    )
}

fn apply_edits(base: &str, edits: &[(f64, usize, String)]) -> String {
    let mut text: Vec<char> = base.chars().collect();
    for (at, delete, insert) in edits {
        let start = ((*at * text.len() as f64) as usize).min(text.len());
        let end = (start + delete).min(text.len());
        text.splice(start..end, insert.chars());
    }
    text.into_iter().collect()
}

const LENS_BASE: &str = r#"format = "flarefit-lens"
format_version = 1
name = "fuzz-zoom"

[provenance]
source = "made up for the fuzz harness"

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
sellmeier = { b = [1.03, 0.23, 1.01], c_um2 = [0.006, 0.02, 103.5] }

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
thickness_mm = 40.0
semi_aperture_mm = 9.0
n_d = 1.5
v_d = 60.0
coating = { wavelength_nm = 500.0, index = 1.38 }
"#;

const SCENE_BASE: &str = r#"format = "flarefit-scene"
format_version = 1
name = "fuzz-scene"

[camera]
sensor_width_mm = 36.0
sensor_height_mm = 24.0
resolution = [1920, 1080]

[angles]
range_deg = [0.0, 30.0]

[iris]
shape = "polygon"
blades = 6
f_number_range = [2.8, 8.0]

[colour]
mode = "wavelengths"
wavelengths_nm = [550.0]

[budget]
sensor_px = 0.5
tau_relative = 0.02

[threshold]
relative = 0.01
max_ghosts = 20
"#;

#[test]
fn fuzz_table_decoder_single_byte_flips_are_always_caught() {
    let bytes = small_table().to_bytes().unwrap();
    let length = bytes.len();
    let ran = run_target(
        "table byte flips",
        (0..length, 1u8..=255),
        |(index, mask)| {
            let mut corrupted = bytes.clone();
            corrupted[index] ^= mask;
            match CoefficientTable::from_bytes(&corrupted, "fuzz.fft") {
                Ok(_) => prop_assert!(false, "flip of byte {index} by {mask:#04x} was accepted"),
                Err(error) => check_message(&error.to_string())?,
            }
            Ok(())
        },
    );
    assert_eq!(ran, cases() as usize);
}

#[test]
fn fuzz_table_decoder_reframed_payload_edits_never_panic() {
    let table = small_table();
    let payload = crate::codec::encode(&table).unwrap();
    let edits = prop::collection::vec(
        (
            0.0..1.0f64,
            0usize..9,
            prop::collection::vec(any::<u8>(), 0..9),
        ),
        1..4,
    );
    let ran = run_target("table payload edits", edits, |edits| {
        let mut edited = payload.clone();
        for (at, delete, insert) in edits {
            let start = ((at * edited.len() as f64) as usize).min(edited.len());
            let end = (start + delete).min(edited.len());
            edited.splice(start..end, insert);
        }
        // A valid frame around the edited payload, so decoding and validation run.
        let framed = crate::codec::frame(TABLE_FRAME, &edited);
        match CoefficientTable::from_bytes(&framed, "fuzz.fft") {
            Ok(decoded) => {
                prop_assert!(
                    decoded.to_bytes().is_ok(),
                    "a loaded table must encode again"
                );
            }
            Err(error) => check_message(&error.to_string())?,
        }
        Ok(())
    });
    assert_eq!(ran, cases() as usize);
}

#[test]
fn fuzz_table_decoder_arbitrary_bytes_never_panic() {
    let strategy = (
        any::<u64>(),
        prop::collection::vec(any::<u8>(), 0..256),
        any::<bool>(),
    );
    let ran = run_target(
        "table arbitrary bytes",
        strategy,
        |(claimed, body, with_magic)| {
            let mut bytes = Vec::new();
            if with_magic {
                bytes.extend_from_slice(&TABLE_FRAME.magic);
                bytes.extend_from_slice(&TABLE_FRAME.version.to_le_bytes());
                bytes.extend_from_slice(&claimed.to_le_bytes());
            }
            bytes.extend_from_slice(&body);
            match CoefficientTable::from_bytes(&bytes, "fuzz.fft") {
                Ok(_) => prop_assert!(false, "random bytes decoded as a table"),
                Err(error) => check_message(&error.to_string())?,
            }
            Ok(())
        },
    );
    assert_eq!(ran, cases() as usize);
}

#[test]
fn fuzz_lens_parser_never_panics_and_errors_stay_one_line() {
    parse_lens_file(LENS_BASE, "fuzz.toml").unwrap();
    let strategy = prop::collection::vec(edit_strategy(), 1..4);
    let ran = run_target("lens parser", strategy, |edits| {
        let source = apply_edits(LENS_BASE, &edits);
        match parse_lens_file(&source, "fuzz.toml") {
            Ok(lens) => {
                let _ = find_sag_crossings(&lens);
                let written = lens_file_to_toml(&lens, &[]);
                let reread = parse_lens_file(&written, "rewritten.toml");
                prop_assert!(reread.is_ok(), "{reread:?} of\n{written}");
            }
            Err(error) => check_message(&error.to_string())?,
        }
        Ok(())
    });
    assert_eq!(ran, cases() as usize);
}

#[test]
fn fuzz_scene_parser_never_panics_and_errors_stay_one_line() {
    parse_scene_file(SCENE_BASE, "fuzz.toml").unwrap();
    let strategy = prop::collection::vec(edit_strategy(), 1..4);
    let ran = run_target("scene parser", strategy, |edits| {
        let source = apply_edits(SCENE_BASE, &edits);
        match parse_scene_file(&source, "fuzz.toml") {
            Ok(scene) => {
                let _ = scene.angle_range_deg();
                let _ = scene.kept_wavelengths(&[475.0, 550.0, 650.0]);
            }
            Err(error) => check_message(&error.to_string())?,
        }
        Ok(())
    });
    assert_eq!(ran, cases() as usize);
}
