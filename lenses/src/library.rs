//! The built-in lens library: every `lenses/data/NAME.toml`, compiled into the binary, and
//! the resolution of a user's lens reference (`canon-zoom@long`, `my/lens.toml`) to a lens
//! file and a zoom position.
//!
//! The data files are generated from `lenses/reference` (the source prescriptions, with their
//! licences and provenance) by
//! [`crate::import::reference_library`]; see there for how to regenerate them.

use std::path::Path;

use flarefit_schemas::lens::{load_lens_file, parse_lens_file, LensError, LensFile, LensReference};
use flarefit_schemas::located_error::DocumentKind;

use crate::import::{import_lens, ImportError, ImportFormat, SourcePlace};

/// (name, TOML source) of every library lens, sorted by name.
const LIBRARY: &[(&str, &str)] = &[
    (
        "brendel-tessar",
        include_str!("../data/brendel-tessar.toml"),
    ),
    ("canon-zoom", include_str!("../data/canon-zoom.toml")),
    (
        "double-gauss-angenieux",
        include_str!("../data/double-gauss-angenieux.toml"),
    ),
    (
        "fisheye-nikon10-5",
        include_str!("../data/fisheye-nikon10-5.toml"),
    ),
    (
        "heliar-tronnier",
        include_str!("../data/heliar-tronnier.toml"),
    ),
    ("itoh-zoom", include_str!("../data/itoh-zoom.toml")),
    ("kreitzer-tele", include_str!("../data/kreitzer-tele.toml")),
    ("nikon-28-75", include_str!("../data/nikon-28-75.toml")),
    ("nikon-zoom", include_str!("../data/nikon-zoom.toml")),
    ("pbrt-dgauss50", include_str!("../data/pbrt-dgauss50.toml")),
    (
        "pbrt-fisheye10",
        include_str!("../data/pbrt-fisheye10.toml"),
    ),
    ("pbrt-tele250", include_str!("../data/pbrt-tele250.toml")),
    ("pbrt-wide22", include_str!("../data/pbrt-wide22.toml")),
    (
        "wideangle-usp4310222",
        include_str!("../data/wideangle-usp4310222.toml"),
    ),
];

/// The names of every library lens, sorted.
pub fn library_names() -> Vec<&'static str> {
    LIBRARY.iter().map(|(name, _)| *name).collect()
}

/// The TOML text of library lens `name`.
pub fn library_lens_source(name: &str) -> Option<&'static str> {
    LIBRARY
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, source)| *source)
}

/// The file name errors give for library lens `name`.
pub fn library_file_name(name: &str) -> String {
    format!("lenses/data/{name}.toml")
}

/// Parses and validates library lens `name`.
pub fn load_library_lens(name: &str) -> Result<LensFile, LensError> {
    let file = library_file_name(name);
    let source = library_lens_source(name).ok_or_else(|| LensError {
        kind: DocumentKind::LensFile,
        file: file.clone(),
        line: None,
        field: String::new(),
        value: String::new(),
        problem: format!(
            "no library lens `{name}`; the library has: {}",
            library_names().join(", ")
        ),
    })?;
    parse_lens_file(source, &file)
}

/// Resolves what a user named: a path (a lens TOML, or an `.xml`/`.tsv`/`.dat`/`.zmx` file to
/// import) or a library name, and the zoom position to use: the one after `@`, or the
/// default of a zoom, or `None` for a prime lens. Unknown names list the library; unknown or
/// misplaced positions list the lens's positions.
pub fn resolve_lens_reference(
    reference: &LensReference,
) -> Result<(LensFile, Option<String>), LensError> {
    let name = reference.name_or_path.as_str();
    let (lens, label) = if reference.is_path() || has_import_extension(name) {
        (load_lens_path(Path::new(name))?, name.to_string())
    } else if library_lens_source(name).is_some() {
        (load_library_lens(name)?, library_file_name(name))
    } else {
        return Err(LensError {
        kind: DocumentKind::LensFile,
            file: name.to_string(),
            line: None,
            field: String::new(),
            value: String::new(),
            problem: format!(
                "not a library lens (a path needs a `/` or a .toml, .xml, .tsv, .dat or .zmx extension); the library has: {}",
                library_names().join(", ")
            ),
        });
    };
    let position = resolve_position(&lens, reference.position.as_deref(), &label)?;
    Ok((lens, position))
}

/// True for the extensions of the foreign formats the importers read.
fn has_import_extension(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    [".xml", ".tsv", ".dat", ".zmx"]
        .iter()
        .any(|e| lower.ends_with(e))
}

/// Loads a lens TOML, or imports a foreign lens file by its extension.
fn load_lens_path(path: &Path) -> Result<LensFile, LensError> {
    if has_import_extension(&path.to_string_lossy()) {
        import_lens(path, ImportFormat::Auto).map_err(import_error_to_lens_error)
    } else {
        load_lens_file(path)
    }
}

/// An import error in the shape of a lens-file error (the line kept where there is one).
fn import_error_to_lens_error(error: ImportError) -> LensError {
    let text = error.to_string();
    let line = match error.place() {
        Some(SourcePlace::Line(line)) => Some(line),
        _ => None,
    };
    match error {
        ImportError::Field {
            file, field, value, ..
        } => LensError {
            kind: DocumentKind::LensFile,
            file,
            line,
            field,
            value,
            problem: text,
        },
        ImportError::Read { file, .. }
        | ImportError::Syntax { file, .. }
        | ImportError::File { file, .. } => LensError {
            kind: DocumentKind::LensFile,
            file,
            line,
            field: String::new(),
            value: String::new(),
            problem: text,
        },
        ImportError::Zoom { name, .. } | ImportError::Export { name, .. } => LensError {
            kind: DocumentKind::LensFile,
            file: name,
            line,
            field: String::new(),
            value: String::new(),
            problem: text,
        },
    }
}

/// The position to use: the named one if the lens has it, else the zoom default.
fn resolve_position(
    lens: &LensFile,
    position: Option<&str>,
    label: &str,
) -> Result<Option<String>, LensError> {
    let error = |value: &str, problem: String| LensError {
        kind: DocumentKind::LensFile,
        file: label.to_string(),
        line: None,
        field: "zoom.positions".to_string(),
        value: value.to_string(),
        problem,
    };
    match (&lens.zoom, position) {
        (None, None) => Ok(None),
        (None, Some(p)) => Err(error(
            p,
            format!(
                "`{}` is not a zoom lens, so `@{p}` names no position",
                lens.name
            ),
        )),
        (Some(zoom), None) => Ok(Some(zoom.default.clone())),
        (Some(zoom), Some(p)) if zoom.positions.iter().any(|q| q == p) => Ok(Some(p.to_string())),
        (Some(zoom), Some(p)) => Err(error(
            p,
            format!(
                "`{}` has no zoom position `{p}`; its positions are: {}",
                lens.name,
                zoom.positions.join(", ")
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::import::reference_library::REFERENCE_LENSES;
    use flarefit_schemas::atomic_write::write_atomically;

    /// Checks a library lens's interface count without the stop, and the split around it.
    fn check_interfaces(name: &str, non_stop: usize, in_front: usize, behind: usize) {
        let lens = load_library_lens(name).unwrap();
        let stop = lens
            .stop_index()
            .unwrap_or_else(|| panic!("{name}: no single stop"));
        assert_eq!(
            lens.interfaces.len() - 1,
            non_stop,
            "{name}: interfaces without the stop"
        );
        assert_eq!(
            (stop, lens.interfaces.len() - 1 - stop),
            (in_front, behind),
            "{name}: around the stop"
        );
    }

    #[test]
    fn every_library_lens_parses_and_validates() {
        assert_eq!(library_names().len(), 14);
        for name in library_names() {
            let lens = load_library_lens(name).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(lens.name, name);
            assert!(!lens.provenance.source.is_empty(), "{name}: provenance");
            assert!(
                lens.provenance.converted_from.contains("lenses/reference/"),
                "{name}"
            );
        }
    }

    #[test]
    fn library_holds_exactly_the_reference_conversions() {
        let mut expected: Vec<&str> = REFERENCE_LENSES.iter().map(|e| e.name).collect();
        expected.sort();
        assert_eq!(library_names(), expected);
    }

    #[test]
    fn interface_counts_and_stops_match_the_reference_readme() {
        check_interfaces("heliar-tronnier", 8, 5, 3);
        check_interfaces("double-gauss-angenieux", 14, 7, 7);
        check_interfaces("itoh-zoom", 18, 8, 10);
        check_interfaces("nikon-zoom", 21, 17, 4);
        check_interfaces("canon-zoom", 33, 24, 9);
    }

    #[test]
    fn lens_flare_framework_lenses_carry_the_bsd_attribution() {
        for name in [
            "heliar-tronnier",
            "double-gauss-angenieux",
            "itoh-zoom",
            "nikon-zoom",
            "canon-zoom",
        ] {
            let lens = load_library_lens(name).unwrap();
            let attribution = &lens.provenance.attribution;
            assert!(attribution.contains("BSD-2-Clause"), "{name}");
            assert!(
                attribution.contains("Copyright 2017-2024 \"The Authors\""),
                "{name}"
            );
            assert!(
                attribution.contains("THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS"),
                "{name}"
            );
        }
        assert_eq!(
            load_library_lens("brendel-tessar")
                .unwrap()
                .provenance
                .attribution,
            ""
        );
    }

    #[test]
    fn unknown_library_lens() {
        let error = load_library_lens("canon-zom").unwrap_err();
        assert_eq!(error.file, "lenses/data/canon-zom.toml");
        assert!(
            error
                .problem
                .contains("the library has: brendel-tessar, canon-zoom,"),
            "{error}"
        );
    }

    fn resolve(text: &str) -> Result<(LensFile, Option<String>), LensError> {
        resolve_lens_reference(&LensReference::parse(text).unwrap())
    }

    #[test]
    fn library_names_resolve_with_positions() {
        let (lens, position) = resolve("canon-zoom").unwrap();
        assert_eq!(
            (lens.name.as_str(), position.as_deref()),
            ("canon-zoom", Some("mid"))
        );
        let (_, position) = resolve("canon-zoom@long").unwrap();
        assert_eq!(position.as_deref(), Some("long"));
        let (lens, position) = resolve("heliar-tronnier").unwrap();
        assert_eq!((lens.name.as_str(), position), ("heliar-tronnier", None));
    }

    #[test]
    fn bad_names_and_positions_list_the_choices() {
        let error = resolve("canon-zoom@wide").unwrap_err();
        assert_eq!(
            (error.field.as_str(), error.value.as_str()),
            ("zoom.positions", "wide")
        );
        assert!(
            error
                .problem
                .contains("its positions are: short, mid, long"),
            "{error}"
        );
        let error = resolve("heliar-tronnier@long").unwrap_err();
        assert!(error.problem.contains("is not a zoom lens"), "{error}");
        let error = resolve("no-such-lens").unwrap_err();
        assert!(
            error.problem.contains("the library has: brendel-tessar"),
            "{error}"
        );
        assert!(error.problem.contains("wideangle-usp4310222"), "{error}");
    }

    #[test]
    fn paths_resolve_to_files() {
        let dir =
            std::env::temp_dir().join(format!("flarefit-library-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let toml_path = dir.join("zoom.toml");
        write_atomically(
            &toml_path,
            library_lens_source("itoh-zoom").unwrap().as_bytes(),
        )
        .unwrap();
        let dat_path = dir.join("simple.dat");
        write_atomically(&dat_path, b"0 1 1 10\n50 40 1.5 10\n").unwrap();
        let (lens, position) = resolve(&format!("{}@short", toml_path.display())).unwrap();
        let from_path = (lens.name.clone(), position);
        let (lens, position) = resolve(&dat_path.display().to_string()).unwrap();
        let from_dat = (lens.name.clone(), position, lens.interfaces.len());
        let missing = resolve(&dir.join("missing.tsv").display().to_string()).unwrap_err();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(
            from_path,
            ("itoh-zoom".to_string(), Some("short".to_string()))
        );
        assert_eq!(from_dat, ("simple".to_string(), None, 2));
        assert!(missing.problem.contains("cannot read"), "{missing}");
    }
}
