//! Checks of the `.zmx` importer and exporter: the hand-written files of
//! `lenses/testdata/zmx` (from the patents' prescriptions) against the same lenses imported
//! from the other formats, refusals, configurations, encodings and the round trip of every
//! library lens.

use std::path::{Path, PathBuf};

use flarefit_schemas::lens::glass_catalogue::WAVELENGTH_D_NM;
use flarefit_schemas::lens::{LensFile, PerPosition};

use super::interface_table::{rows_of_lens, InterfaceRow};
use super::tests::reference_dir;
use super::text_encoding::encode_utf16_le_with_mark;
use super::zmx::radius_of_curvature;
use super::*;
use crate::library::{library_names, load_library_lens};
use crate::{paraxial_properties, OpticalSystem};

/// `lenses/testdata/zmx/NAME`.
fn zmx_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("testdata/zmx")
        .join(name)
}

/// Paraxial EFL at the d line, mm.
fn efl_mm(lens: &LensFile, position: Option<&str>) -> f64 {
    let system = OpticalSystem::from_lens_file(lens, position).unwrap();
    paraxial_properties(&system, WAVELENGTH_D_NM).efl_mm
}

/// A three-surface singlet with a stop in front; `surface_2` replaces the second lens
/// surface's block.
fn singlet(surface_2: &str) -> String {
    format!(
        "VERS 190513 80 123457 L123457\nMODE SEQ\nNAME singlet\nUNIT MM X W X CM MR CPMM\n\
         SURF 0\n  TYPE STANDARD\n  CURV 0.0\n  DISZ INFINITY\n\
         SURF 1\n  TYPE STANDARD\n  CURV 0.0\n  DISZ 5\n  DIAM 8 1 0 0 1 \"\"\n  STOP\n\
         SURF 2\n  TYPE STANDARD\n  CURV 0.02 0 0 0 0 \"\"\n  DISZ 4\n  GLAS N-BK7 0 0 1.5168 64.17 0 0 0 0 0 0\n  DIAM 10 1 0 0 1 \"\"\n\
         SURF 3\n{surface_2}\n\
         SURF 4\n  TYPE STANDARD\n  CURV 0.0\n  DISZ 0\n  DIAM 21\n"
    )
}

const SURFACE_3: &str = "  TYPE STANDARD\n  CURV -0.02\n  DISZ 45\n  DIAM 10";

fn check_refused(source: &str, line: usize, field: &str, value: &str, problem: &str) {
    let error = import_lens_from_str(source, "lens.zmx", ImportFormat::Zmx).unwrap_err();
    let text = error.to_string();
    match &error {
        ImportError::Field {
            place,
            field: f,
            value: v,
            ..
        } => assert_eq!(
            (*place, f.as_str(), v.as_str()),
            (SourcePlace::Line(line), field, value),
            "{text}"
        ),
        other => panic!("expected a field error, got {other:?}"),
    }
    assert!(text.starts_with("`lens.zmx`, line "), "{text}");
    assert!(
        text.contains(problem),
        "`{text}` should mention `{problem}`"
    );
}

#[test]
fn tessar_matches_the_library_and_the_patent_tsv() {
    let lens = import_lens(&zmx_file("brendel-tessar.zmx"), ImportFormat::Auto).unwrap();
    let from_tsv = import_lens(
        &reference_dir().join("patents/brendel-tessar.tsv"),
        ImportFormat::Auto,
    )
    .unwrap();
    let library = load_library_lens("brendel-tessar").unwrap();
    assert_eq!(lens.name, "brendel-tessar");
    assert_eq!(
        lens.description,
        "Tessar f/2.8 100 mm (Brendel, US 2,854,889)"
    );
    assert_eq!(lens.stop_index(), Some(3));
    let rows = |l: &LensFile| rows_of_lens(l, None, "test").unwrap();
    assert_eq!(rows(&lens), rows(&library));
    let efl = efl_mm(&lens, None);
    assert!((efl - 100.0).abs() < 0.05, "{efl}");
    for other in [&from_tsv, &library] {
        let expected = efl_mm(other, None);
        assert!(
            (efl - expected).abs() <= 1e-12 * expected,
            "{efl} vs {expected}"
        );
    }
}

#[test]
fn utf16_double_gauss_matches_the_lens_flare_framework_file() {
    let bytes = std::fs::read(zmx_file("double-gauss-angenieux.zmx")).unwrap();
    assert_eq!(
        &bytes[..4],
        &[0xFF, 0xFE, b'V', 0],
        "the file is UTF-16 LE with a mark"
    );
    let lens = import_lens(&zmx_file("double-gauss-angenieux.zmx"), ImportFormat::Auto).unwrap();
    let from_xml = import_lens(
        &reference_dir().join("lensflareframework/double-gauss-angenieux.xml"),
        ImportFormat::Auto,
    )
    .unwrap();
    assert_eq!(lens.interfaces.len(), 15);
    assert_eq!(lens.stop_index(), Some(7));
    let rows = |l: &LensFile| rows_of_lens(l, None, "test").unwrap();
    assert_eq!(rows(&lens), rows(&from_xml));
    let (efl, expected) = (efl_mm(&lens, None), efl_mm(&from_xml, None));
    assert!((efl - 50.0).abs() < 0.1, "{efl}");
    assert!(
        (efl - expected).abs() <= 1e-12 * expected,
        "{efl} vs {expected}"
    );
}

#[test]
fn catalogue_glass_and_unknown_glass() {
    let lens = import_lens_from_str(&singlet(SURFACE_3), "s.zmx", ImportFormat::Auto).unwrap();
    assert_eq!(lens.interfaces[1].glass.as_deref(), Some("N-BK7"));
    assert_eq!(
        (lens.interfaces[1].n_d, lens.interfaces[1].v_d),
        (None, None)
    );
    assert_eq!(lens.interfaces[1].radius_mm, 50.0);
    assert_eq!(lens.interfaces[2].radius_mm, -50.0);
    assert!(lens.interfaces[0].stop);
    let unknown = singlet(SURFACE_3).replace("GLAS N-BK7 0 0 1.5168", "GLAS SK16 0 0 1.62041");
    let lens = import_lens_from_str(&unknown, "s.zmx", ImportFormat::Auto).unwrap();
    assert_eq!(lens.interfaces[1].glass, None);
    assert_eq!(
        (lens.interfaces[1].n_d, lens.interfaces[1].v_d),
        (Some(1.62041), Some(64.17))
    );
    assert!(
        lens.provenance
            .notes
            .contains("Surface 2: glass `SK16` is not in flarefit's catalogue"),
        "{}",
        lens.provenance.notes
    );
    let bare = singlet(SURFACE_3).replace("GLAS N-BK7 0 0 1.5168 64.17 0 0 0 0 0 0", "GLAS SK16");
    check_refused(
        &bare,
        19,
        "GLAS",
        "SK16",
        "surface 2: a glass needs n_d ≥ 1 and V_d ≥ 0",
    );
    let mirror =
        singlet(SURFACE_3).replace("GLAS N-BK7 0 0 1.5168 64.17 0 0 0 0 0 0", "GLAS MIRROR");
    check_refused(&mirror, 19, "GLAS", "MIRROR", "surface 2 is a mirror");
}

#[test]
fn other_surface_types_are_refused_with_the_surface_number() {
    for kind in ["EVENASPH", "COORDBRK", "PARAXIAL", "TOROIDAL"] {
        let source = singlet(&SURFACE_3.replace("STANDARD", kind));
        check_refused(
            &source,
            22,
            "TYPE",
            kind,
            &format!("surface 3 is of type {kind}; only STANDARD"),
        );
    }
    check_refused(
        &singlet(&format!("{SURFACE_3}\n  CONI -1")),
        26,
        "CONI",
        "-1",
        "surface 3 is a conic",
    );
    check_refused(
        &singlet(SURFACE_3).replace(
            "SURF 4\n  TYPE STANDARD\n  CURV 0.0",
            "SURF 4\n  TYPE STANDARD\n  CURV 0.01",
        ),
        28,
        "CURV",
        "0.01",
        "the image surface 4 is curved",
    );
    check_refused(
        &singlet(SURFACE_3).replace("MODE SEQ", "MODE NSC"),
        2,
        "MODE",
        "NSC",
        "only sequential files",
    );
}

#[test]
fn malformed_values_are_named() {
    check_refused(
        &singlet(&SURFACE_3.replace("CURV -0.02", "CURV -0,02")),
        23,
        "CURV",
        "-0,02",
        "not a finite number",
    );
    check_refused(
        &singlet(&SURFACE_3.replace("DISZ 45", "DISZ INFINITY")),
        24,
        "DISZ",
        "INFINITY",
        "surface 3 is a lens surface",
    );
    check_refused(
        &singlet(&SURFACE_3.replace("\n  DIAM 10", "")),
        21,
        "DIAM",
        "",
        "surface 3 has no DIAM line",
    );
    check_refused(
        &singlet(&format!("{SURFACE_3}\n  STOP")),
        26,
        "STOP",
        "",
        "lines 14 and 26 both mark the aperture stop",
    );
    check_refused(
        &singlet(SURFACE_3).replace("SURF 3\n", "SURF 5\n"),
        21,
        "SURF",
        "5",
        "surface 3 was expected",
    );
    check_refused(
        &singlet(SURFACE_3).replace("UNIT MM", "UNIT FURLONG"),
        4,
        "UNIT",
        "FURLONG",
        "unknown lens unit",
    );
    check_refused(
        &singlet(&SURFACE_3.replace("DIAM 10", "DIAM 60")),
        21,
        "interface[2].semi_aperture_mm",
        "60",
        "larger than |radius_mm|",
    );
    let error = import_lens_from_str(
        &singlet(SURFACE_3).replace("  STOP\n", ""),
        "s.zmx",
        ImportFormat::Zmx,
    )
    .unwrap_err();
    assert_eq!(
        error.to_string(),
        "`s.zmx`: no surface has STOP, the aperture stop"
    );
    let error =
        import_lens_from_str("MODE SEQ\nSURF 0\nSURF 1\n", "s.zmx", ImportFormat::Zmx).unwrap_err();
    assert!(error.to_string().contains("2 SURF blocks"), "{error}");
}

#[test]
fn units_scale_to_millimetres() {
    let source = singlet(SURFACE_3).replace("UNIT MM", "UNIT CM");
    let lens = import_lens_from_str(&source, "s.zmx", ImportFormat::Zmx).unwrap();
    assert_eq!(lens.interfaces[1].radius_mm, 500.0);
    assert_eq!(lens.interfaces[2].thickness_mm, PerPosition::Fixed(450.0));
    assert_eq!(lens.interfaces[0].semi_aperture_mm, 80.0);
    let inches = singlet(SURFACE_3).replace("UNIT MM", "UNIT IN");
    let lens = import_lens_from_str(&inches, "s.zmx", ImportFormat::Zmx).unwrap();
    assert_eq!(
        lens.interfaces[1].thickness_mm,
        PerPosition::Fixed(4.0 * 25.4)
    );
}

#[test]
fn configurations_become_zoom_positions() {
    let source = format!(
        "{}MNUM 3 2\nMOFF 0 1 \"\" 0 0 0 1 1 0 0.0 \"\"\nTHIC 1 1 2\nTHIC 1 2 5\nTHIC 1 3 9\nTHIC 3 3 44\n",
        singlet(SURFACE_3)
    );
    let lens = import_lens_from_str(&source, "z.zmx", ImportFormat::Zmx).unwrap();
    assert_eq!(lens.position_names(), ["config1", "config2", "config3"]);
    assert_eq!(lens.zoom.as_ref().unwrap().default, "config2");
    let at = |i: usize, p: &str| lens.interfaces[i].thickness_mm.at(Some(p)).unwrap();
    assert_eq!(
        [at(0, "config1"), at(0, "config2"), at(0, "config3")],
        [2.0, 5.0, 9.0]
    );
    assert_eq!([at(2, "config1"), at(2, "config3")], [45.0, 44.0]);
    assert_eq!(lens.interfaces[1].thickness_mm, PerPosition::Fixed(4.0));
    let without_lens_operands = format!("{}MNUM 2 1\nTHIC 0 2 1000\n", singlet(SURFACE_3));
    let prime = import_lens_from_str(&without_lens_operands, "z.zmx", ImportFormat::Zmx).unwrap();
    assert!(prime.zoom.is_none());
    let line = singlet(SURFACE_3).lines().count() + 2;
    check_refused(
        &format!("{}MNUM 2 1\nTHIC 1 3 4\n", singlet(SURFACE_3)),
        line,
        "THIC",
        "3",
        "names configuration 3, but MNUM gives 2",
    );
    check_refused(
        &format!("{}MNUM 2 1\nCRVT 2 1 0.03\n", singlet(SURFACE_3)),
        line,
        "CRVT",
        "2",
        "only THIC operands are imported",
    );
    check_refused(
        &format!("{}MNUM 2 3\n", singlet(SURFACE_3)),
        line - 1,
        "MNUM",
        "2",
        "the current is 3 of 2",
    );
}

#[test]
fn radii_read_back_as_written() {
    for radius in [42.97, -115.33, 82.059998, 279.640015, 1275.5, -0.3, 1e6] {
        assert_eq!(radius_of_curvature(1.0 / radius), radius);
    }
    assert_eq!(radius_of_curvature(0.0), 0.0);
    assert_eq!(radius_of_curvature(0.02), 50.0);
}

/// The rows of `lens` at `position` with each radius within 2 ulp-scale of `expected`'s
/// replaced by `expected`'s, so that rows compare exactly apart from curvature rounding.
fn rows_within_rounding(
    lens: &LensFile,
    position: &str,
    expected: &[InterfaceRow],
) -> Vec<InterfaceRow> {
    let mut rows = rows_of_lens(lens, Some(position).filter(|p| !p.is_empty()), "test").unwrap();
    for (row, expected) in rows.iter_mut().zip(expected) {
        if (row.radius_mm - expected.radius_mm).abs() <= 1e-15 * expected.radius_mm.abs() {
            row.radius_mm = expected.radius_mm;
        }
    }
    rows
}

#[test]
fn every_library_lens_round_trips_through_zmx() {
    for name in library_names() {
        let lens = load_library_lens(name).unwrap();
        let positions: Vec<Option<String>> = match &lens.zoom {
            Some(zoom) => zoom.positions.iter().cloned().map(Some).collect(),
            None => vec![None],
        };
        for (index, position) in positions.iter().enumerate() {
            let position = position.as_deref();
            let label = format!("{name}@{position:?}");
            let written = export_lens(&lens, position, ExportFormat::Zmx)
                .unwrap_or_else(|e| panic!("{label}: {e}"));
            assert!(written.is_ascii(), "{label}");
            let again = import_lens_from_str(&written, &format!("{name}.zmx"), ImportFormat::Auto)
                .unwrap_or_else(|e| panic!("{label}: {e}\n{written}"));
            let utf16 = import_lens_from_bytes(
                &encode_utf16_le_with_mark(&written),
                &format!("{name}.zmx"),
                ImportFormat::Auto,
            )
            .unwrap();
            assert_eq!(utf16, again, "{label}");
            let read_position = match &lens.zoom {
                Some(zoom) => {
                    let config = format!("config{}", index + 1);
                    assert_eq!(
                        again.position_names().len(),
                        zoom.positions.len(),
                        "{label}"
                    );
                    assert_eq!(again.zoom.as_ref().unwrap().default, config, "{label}");
                    config
                }
                None => String::new(),
            };
            let expected = rows_of_lens(&lens, position, "test").unwrap();
            assert_eq!(
                rows_within_rounding(&again, &read_position, &expected),
                expected,
                "{label}"
            );
            let glasses = |l: &LensFile| {
                l.interfaces
                    .iter()
                    .map(|i| i.glass.clone())
                    .collect::<Vec<_>>()
            };
            assert_eq!(glasses(&again), glasses(&lens), "{label}");
            let efl = efl_mm(&lens, position);
            let efl_again = efl_mm(
                &again,
                Some(read_position.as_str()).filter(|p| !p.is_empty()),
            );
            assert!(
                (efl - efl_again).abs() <= 1e-12 * efl.abs(),
                "{label}: {efl} vs {efl_again}"
            );
            if let Some(zoom) = &lens.zoom {
                for (other, name) in zoom.positions.iter().enumerate() {
                    let expected = rows_of_lens(&lens, Some(name), "test").unwrap();
                    let config = format!("config{}", other + 1);
                    assert_eq!(
                        rows_within_rounding(&again, &config, &expected),
                        expected,
                        "{label} {name}"
                    );
                }
            }
        }
    }
}

#[test]
fn zmx_is_detected_by_extension_and_content() {
    assert_eq!(detect_format("", "A.ZMX").unwrap(), ImportFormat::Zmx);
    assert_eq!(
        detect_format("\u{feff}VERS 190513 80 123457\nMODE SEQ\n", "lens").unwrap(),
        ImportFormat::Zmx
    );
    assert_eq!(
        detect_format("SURF 0\n", "lens.txt").unwrap(),
        ImportFormat::Zmx
    );
}

#[test]
fn object_and_image_surfaces() {
    let finite = singlet(SURFACE_3).replace("DISZ INFINITY", "DISZ 1000");
    let lens = import_lens_from_str(&finite, "s.zmx", ImportFormat::Zmx).unwrap();
    assert!(
        lens.provenance
            .notes
            .contains("The object sits 1000 mm in front of the first surface"),
        "{}",
        lens.provenance.notes
    );
    let stop_on_object = singlet(SURFACE_3).replace("DISZ INFINITY", "DISZ INFINITY\n  STOP");
    check_refused(
        &stop_on_object,
        9,
        "STOP",
        "0",
        "the stop must be a lens surface",
    );
    let glass_object = singlet(SURFACE_3).replace(
        "DISZ INFINITY",
        "DISZ INFINITY\n  GLAS ___BLANK 1 0 1.33 55 0 0 0 0 0 0",
    );
    check_refused(
        &glass_object,
        5,
        "GLAS",
        "___BLANK 1.33 55",
        "the object space must be air",
    );
    let line = singlet(SURFACE_3).lines().count() + 2;
    check_refused(
        &format!("{}MNUM 2 1\nTHIC 9 1 4\n", singlet(SURFACE_3)),
        line,
        "THIC",
        "9",
        "names surface 9, but the image is surface 4",
    );
}

#[test]
fn oversized_and_non_regular_files_are_refused_before_reading() {
    let directory = std::env::temp_dir().join(format!("flarefit-zmx-test-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    let big = directory.join("big.zmx");
    let mut text = std::fs::read_to_string(zmx_file("brendel-tessar.zmx")).unwrap();
    while text.len() as u64 <= flarefit_schemas::input_limits::MAX_TEXT_FILE_BYTES {
        text.push_str("NOTE 0 padding padding padding padding padding padding padding\n");
    }
    flarefit_schemas::atomic_write::write_atomically(&big, text.as_bytes()).unwrap();
    let error = import_lens(&big, ImportFormat::Auto).unwrap_err();
    assert!(
        error
            .to_string()
            .contains("more than the 1048576-byte limit"),
        "{error}"
    );
    let error = import_lens(&directory, ImportFormat::Zmx).unwrap_err();
    std::fs::remove_dir_all(&directory).unwrap();
    assert!(error.to_string().contains("not a regular file"), "{error}");
}

#[test]
fn sellmeier_media_are_written_as_model_glass_and_noted() {
    let mut lens = load_library_lens("brendel-tessar").unwrap();
    let glass = flarefit_schemas::lens::glass_catalogue::find_glass("F2").unwrap();
    lens.interfaces[4].n_d = None;
    lens.interfaces[4].v_d = None;
    lens.interfaces[4].sellmeier = Some(glass.sellmeier);
    let written = export_lens(&lens, None, ExportFormat::Zmx).unwrap();
    assert!(
        written.contains("NOTE 0 surface 5: a Sellmeier medium, written as a model glass"),
        "{written}"
    );
    let again = import_lens_from_str(&written, "s.zmx", ImportFormat::Zmx).unwrap();
    let n_d = again.interfaces[4].n_d.unwrap();
    assert!((n_d - 1.62004).abs() < 1e-4, "F2 n_d {n_d}");
    assert_eq!(again.interfaces[4].sellmeier, None);
}
