//! Checks of the importers against the reference prescriptions of `lenses/reference`, the
//! round trips through every format, and the committed library files against a fresh
//! conversion.

use std::path::{Path, PathBuf};

use proptest::prelude::*;

use flarefit_schemas::lens::{lens_file_to_toml, parse_lens_file, CoatingChoice, LensFile};

use super::reference_library::{convert_reference_lens, reference_library_files, REFERENCE_LENSES};
use super::*;

/// `lenses/reference`, located from this crate's manifest directory.
pub(crate) fn reference_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference");
    assert!(
        dir.join("README.md").is_file(),
        "the reference lenses are expected at {}",
        dir.display()
    );
    dir
}

/// `lenses/data`, where the library files live.
fn library_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data")
}

/// Every reference prescription file, sorted.
fn reference_files() -> Vec<PathBuf> {
    let mut files = Vec::new();
    for sub in ["lensflareframework", "patents"] {
        for entry in std::fs::read_dir(reference_dir().join(sub)).unwrap() {
            let path = entry.unwrap().path();
            if matches!(
                path.extension().and_then(|e| e.to_str()),
                Some("xml" | "tsv")
            ) {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

/// The format-neutral content of each interface at `position`: radius, thickness, n_d, v_d
/// (0 = none), semi-aperture and stop flag.
fn interface_rows_at(
    lens: &LensFile,
    position: Option<&str>,
) -> Vec<(f64, f64, Option<f64>, f64, f64, bool)> {
    lens.interfaces
        .iter()
        .map(|i| {
            (
                i.radius_mm,
                i.thickness_mm.at(position).expect("thickness at position"),
                i.n_d,
                i.v_d.unwrap_or(0.0),
                i.semi_aperture_mm,
                i.stop,
            )
        })
        .collect()
}

/// The lens positions to check: every zoom position, or `None` once for a prime.
fn positions_of(lens: &LensFile) -> Vec<Option<String>> {
    match &lens.zoom {
        Some(zoom) => zoom.positions.iter().cloned().map(Some).collect(),
        None => vec![None],
    }
}

#[test]
fn reference_files_are_all_found() {
    assert_eq!(
        reference_files().len(),
        20,
        "11 LensFlareFramework XML files and 9 TSV files"
    );
}

#[test]
fn every_reference_file_imports_and_reads_back_from_toml() {
    for path in reference_files() {
        let lens = import_lens(&path, ImportFormat::Auto).unwrap_or_else(|e| panic!("{e}"));
        let written = lens_file_to_toml(&lens, &["round trip"]);
        let again =
            parse_lens_file(&written, "written.toml").unwrap_or_else(|e| panic!("{e}\n{written}"));
        assert_eq!(again, lens, "{}", path.display());
    }
}

#[test]
fn tsv_lenses_have_one_interface_per_data_row() {
    for path in reference_files()
        .into_iter()
        .filter(|p| p.extension().unwrap() == "tsv")
    {
        let text = std::fs::read_to_string(&path).unwrap();
        let data_rows = text
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
            .count();
        let lens = import_lens(&path, ImportFormat::Auto).unwrap();
        assert_eq!(lens.interfaces.len(), data_rows, "{}", path.display());
        assert!(data_rows >= 7, "{}: {data_rows} rows", path.display());
    }
}

/// The `<thickness>` texts of an XML file in order, the sensor's (last) left out: a plain
/// text scan, independent of the XML importer.
fn scanned_xml_thicknesses(path: &Path) -> Vec<f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut values: Vec<f64> = text
        .split("<thickness>")
        .skip(1)
        .map(|rest| {
            rest.split("</thickness>")
                .next()
                .unwrap()
                .trim()
                .parse()
                .unwrap()
        })
        .collect();
    values.pop();
    values
}

#[test]
fn folded_zooms_keep_the_thicknesses_of_each_source_file() {
    for name in ["itoh-zoom", "nikon-zoom", "canon-zoom"] {
        let entry = REFERENCE_LENSES.iter().find(|e| e.name == name).unwrap();
        let lens = convert_reference_lens(&reference_dir(), entry).unwrap();
        assert_eq!(lens.position_names(), ["short", "mid", "long"], "{name}");
        assert_eq!(lens.zoom.as_ref().unwrap().default, "mid", "{name}");
        for position in ["short", "mid", "long"] {
            let source = reference_dir().join(format!("lensflareframework/{name}-{position}.xml"));
            let expected = scanned_xml_thicknesses(&source);
            let actual: Vec<f64> = lens
                .interfaces
                .iter()
                .map(|i| i.thickness_mm.at(Some(position)).unwrap())
                .collect();
            assert_eq!(actual, expected, "{name}@{position}");
        }
        let varying = lens
            .interfaces
            .iter()
            .filter(|i| {
                !matches!(
                    i.thickness_mm,
                    flarefit_schemas::lens::PerPosition::Fixed(_)
                )
            })
            .count();
        assert!(
            varying >= 1,
            "{name}: some gap must change with the zoom position"
        );
        let focal = lens.stated.focal_length_mm.as_ref().unwrap();
        assert!(
            focal.at(Some("short")).unwrap() < focal.at(Some("long")).unwrap(),
            "{name}"
        );
    }
}

#[test]
fn lens_flare_framework_coatings() {
    // Every coated file: 620 nm, n = 1.38 on every air–glass interface.
    let lens = import_lens(
        &reference_dir().join("lensflareframework/heliar-tronnier.xml"),
        ImportFormat::Auto,
    )
    .unwrap();
    assert_eq!(
        lens.default_coating,
        flarefit_schemas::lens::CoatingFilm {
            wavelength_nm: 620.0,
            index: 1.38
        }
    );
    assert!(lens
        .interfaces
        .iter()
        .all(|i| i.coating == CoatingChoice::Unspecified));
    // The Angenieux file has coatingLambda 0 (a film of zero thickness) everywhere: uncoated.
    let lens = import_lens(
        &reference_dir().join("lensflareframework/double-gauss-angenieux.xml"),
        ImportFormat::Auto,
    )
    .unwrap();
    let uncoated = lens
        .interfaces
        .iter()
        .filter(|i| {
            i.coating == CoatingChoice::Keyword(flarefit_schemas::lens::CoatingKeyword::None)
        })
        .count();
    assert_eq!(
        uncoated, 12,
        "the 12 air–glass interfaces (14 surfaces, 2 cemented)"
    );
}

#[test]
fn pbrt_focus_matches_the_sensor_gap_of_the_tsv_files() {
    // Each TSV's last thickness was computed elsewhere as the paraxial back focal distance.
    // Written as pbrt files (stop index 0, last thickness 0, diameters), our import must
    // recompute it to the printed precision. (pbrt-wide22 is left out: its rows are rounded
    // from pbrt's more precise file, and its sensor gap is 3e-4 mm off the rounded data's
    // focus; wideangle-usp4310222 and kreitzer-tele have flat glass surfaces, which pbrt
    // cannot hold.)
    for name in [
        "brendel-tessar",
        "fisheye-nikon10-5",
        "nikon-28-75",
        "pbrt-dgauss50",
        "pbrt-fisheye10",
        "pbrt-tele250",
    ] {
        let path = reference_dir().join(format!("patents/{name}.tsv"));
        let text = std::fs::read_to_string(&path).unwrap();
        let rows: Vec<Vec<&str>> = text
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
            .map(|l| l.split('\t').collect())
            .collect();
        let mut dat = String::from("# rows of the TSV in pbrt form\n");
        for (i, row) in rows.iter().enumerate() {
            let thickness = if i + 1 == rows.len() { "0" } else { row[1] };
            let index = if row[5] == "stop" { "0" } else { row[2] };
            let diameter = 2.0 * row[4].parse::<f64>().unwrap();
            dat += &format!("{} {thickness} {index} {diameter}\n", row[0]);
        }
        let lens = import_lens_from_str(&dat, &format!("{name}.dat"), ImportFormat::Auto)
            .unwrap_or_else(|e| panic!("{e}"));
        let printed = rows.last().unwrap()[1];
        let decimals = printed.split_once('.').map_or(0, |(_, d)| d.len());
        let tolerance = 0.5 * 10f64.powi(-(decimals as i32)) + 1e-9;
        let expected: f64 = printed.parse().unwrap();
        let computed = lens
            .interfaces
            .last()
            .unwrap()
            .thickness_mm
            .at(None)
            .unwrap();
        assert!(
            (computed - expected).abs() <= tolerance,
            "{name}: {computed} vs {expected} ± {tolerance}"
        );
    }
}

#[test]
fn export_then_import_reproduces_every_library_lens() {
    for entry in REFERENCE_LENSES {
        let lens = convert_reference_lens(&reference_dir(), entry).unwrap();
        for position in positions_of(&lens) {
            let position = position.as_deref();
            let expected = interface_rows_at(&lens, position);
            for format in [
                ExportFormat::Tsv,
                ExportFormat::LffXml,
                ExportFormat::PbrtDat,
            ] {
                let label = format!("{}@{position:?} as {format:?}", entry.name);
                let written = match export_lens(&lens, position, format) {
                    Ok(written) => written,
                    Err(error) => {
                        // pbrt reads radius 0 as the stop: lenses with flat glass cannot go there.
                        let flat_glass = lens
                            .interfaces
                            .iter()
                            .any(|i| i.radius_mm == 0.0 && !i.stop);
                        assert!(
                            format == ExportFormat::PbrtDat && flat_glass,
                            "{label}: {error}"
                        );
                        assert!(
                            error.to_string().contains("flat refracting surface"),
                            "{label}: {error}"
                        );
                        continue;
                    }
                };
                let again = import_lens_from_str(&written, "exported", import_format_of(format))
                    .unwrap_or_else(|e| panic!("{label}: {e}\n{written}"));
                let mut expected = expected.clone();
                if format == ExportFormat::PbrtDat {
                    expected.iter_mut().for_each(|row| row.3 = 0.0);
                }
                assert_eq!(interface_rows_at(&again, None), expected, "{label}");
                if format != ExportFormat::PbrtDat {
                    assert_eq!(again.default_coating, lens.default_coating, "{label}");
                    assert_eq!(again.sensor, lens.sensor, "{label}");
                }
                if format == ExportFormat::LffXml {
                    let coatings =
                        |l: &LensFile| l.interfaces.iter().map(|i| i.coating).collect::<Vec<_>>();
                    assert_eq!(coatings(&again), coatings(&lens), "{label}");
                }
            }
        }
    }
}

#[test]
fn pbrt_cannot_hold_flat_glass() {
    let entry = REFERENCE_LENSES
        .iter()
        .find(|e| e.name == "heliar-tronnier")
        .unwrap();
    let lens = convert_reference_lens(&reference_dir(), entry).unwrap();
    let error = export_lens(&lens, None, ExportFormat::PbrtDat).unwrap_err();
    assert!(
        error
            .to_string()
            .contains("interface[6] is a flat refracting surface"),
        "{error}"
    );
}

#[test]
fn export_positions() {
    let entry = REFERENCE_LENSES
        .iter()
        .find(|e| e.name == "canon-zoom")
        .unwrap();
    let lens = convert_reference_lens(&reference_dir(), entry).unwrap();
    let default = export_lens(&lens, None, ExportFormat::Tsv).unwrap();
    assert_eq!(
        default,
        export_lens(&lens, Some("mid"), ExportFormat::Tsv).unwrap()
    );
    assert_ne!(
        default,
        export_lens(&lens, Some("long"), ExportFormat::Tsv).unwrap()
    );
    let error = export_lens(&lens, Some("wide"), ExportFormat::LffXml).unwrap_err();
    assert!(
        error.to_string().contains(
            "unknown zoom position `wide`; the positions are [\"short\", \"mid\", \"long\"]"
        ),
        "{error}"
    );
    let prime = convert_reference_lens(&reference_dir(), &REFERENCE_LENSES[0]).unwrap();
    let error = export_lens(&prime, Some("mid"), ExportFormat::Tsv).unwrap_err();
    assert!(error.to_string().contains("not a zoom"), "{error}");
}

#[test]
fn format_detection() {
    let check = |source: &str, file: &str, expected: Option<ImportFormat>| {
        assert_eq!(
            detect_format(source, file).ok(),
            expected,
            "{file}: {source:?}"
        );
    };
    check("", "a.XML", Some(ImportFormat::LffXml));
    check("", "dir/a.tsv", Some(ImportFormat::Tsv));
    check("", "a.dat", Some(ImportFormat::PbrtDat));
    check(
        "\u{feff}  <opticalSystem/>",
        "lens",
        Some(ImportFormat::LffXml),
    );
    check(
        "# c\n1 2 1.5 0 3 surface\n",
        "lens",
        Some(ImportFormat::Tsv),
    );
    check(
        "# c\n\n10 2 1.5 6 # note\n",
        "lens.txt",
        Some(ImportFormat::PbrtDat),
    );
    check("1 2 3\n", "lens", None);
    check("", "lens", None);
    let error = import_lens_from_str("hello world", "lens.txt", ImportFormat::Auto).unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("`lens.txt`: cannot tell the format"),
        "{error}"
    );
}

#[test]
fn unreadable_file_is_named() {
    let error = import_lens(Path::new("/nonexistent/x.tsv"), ImportFormat::Auto).unwrap_err();
    assert!(
        matches!(&error, ImportError::Read { file, .. } if file == "/nonexistent/x.tsv"),
        "{error}"
    );
}

#[test]
fn imported_lens_is_named_by_the_file_stem() {
    let lens = import_lens_from_str(
        "0 1 1 10\n50 40 1.5 10\n",
        "some/dir/my-lens.v2.dat",
        ImportFormat::Auto,
    )
    .unwrap();
    assert_eq!(lens.name, "my-lens.v2");
}

#[test]
fn library_files_match_reference_conversion() {
    let files = reference_library_files(&reference_dir()).unwrap();
    assert_eq!(files.len(), 14);
    for (file_name, expected) in &files {
        let path = library_dir().join(file_name);
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == *expected,
            "{} differs from a fresh conversion of lenses/reference; run \
             `cargo test --release -p flarefit-lenses -- --ignored regenerate_library`",
            path.display()
        );
    }
    let mut on_disk: Vec<String> = std::fs::read_dir(library_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    on_disk.sort();
    let mut expected: Vec<String> = files.into_iter().map(|(n, _)| n).collect();
    expected.sort();
    assert_eq!(
        on_disk, expected,
        "lenses/data holds exactly the converted lenses"
    );
}

/// Rewrites `lenses/data/*.toml` from `lenses/reference` (atomically, one file at a
/// time). Run with `cargo test --release -p flarefit-lenses -- --ignored regenerate_library`.
#[test]
#[ignore]
fn regenerate_library() {
    let files = reference_library_files(&reference_dir()).unwrap();
    std::fs::create_dir_all(library_dir()).unwrap();
    for (file_name, text) in files {
        flarefit_schemas::atomic_write::write_atomically(
            library_dir().join(file_name),
            text.as_bytes(),
        )
        .unwrap();
    }
}

proptest! {
    /// Malformed input gives errors, never panics: each reference file with one line
    /// removed, duplicated or cut short, read as every format.
    #[test]
    fn edited_reference_files_never_panic(file in 0usize..20, line in 0usize..200, edit in 0u8..3, cut in 0usize..40) {
        let files = reference_files();
        let path = &files[file % files.len()];
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        let at = line % lines.len();
        match edit {
            0 => { lines.remove(at); }
            1 => { let copy = lines[at].clone(); lines.insert(at, copy); }
            _ => { let keep = lines[at].char_indices().nth(cut).map_or(lines[at].len(), |(i, _)| i); lines[at].truncate(keep); }
        }
        let edited = lines.join("\n");
        for format in [ImportFormat::Auto, ImportFormat::LffXml, ImportFormat::Tsv, ImportFormat::PbrtDat, ImportFormat::Zmx] {
            let _ = import_lens_from_str(&edited, "edited", format);
        }
    }

    /// Arbitrary text never panics an importer.
    #[test]
    fn arbitrary_text_never_panics(text in "[ -~\t\n]{0,400}") {
        for format in [ImportFormat::Auto, ImportFormat::LffXml, ImportFormat::Tsv, ImportFormat::PbrtDat, ImportFormat::Zmx] {
            let _ = import_lens_from_str(&text, "random", format);
        }
    }
}
