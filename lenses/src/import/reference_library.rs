//! The conversion of `lenses/reference` into the built-in lens library
//! (`lenses/data/NAME.toml`): which reference files make which library lens, with the
//! provenance, attribution and facts of the reference README.
//!
//! The library files are generated, never edited by hand: the ignored test
//! `regenerate_library` writes them, and the test `library_files_match_reference_conversion`
//! fails as soon as a committed file differs from a fresh conversion.

use std::path::Path;

use flarefit_schemas::lens::{lens_file_to_toml, LensFile, PerPosition, SensorSize};

use super::import_error::ImportError;
use super::{import_lens, merge_zoom_positions, ImportFormat};

/// One library lens and the reference files it is made from.
#[derive(Debug, Clone, Copy)]
pub struct ReferenceLens {
    /// Library name; also the data file's stem.
    pub name: &'static str,
    /// (zoom position, file relative to the reference directory); one file with an empty
    /// position for a prime lens.
    pub files: &'static [(&'static str, &'static str)],
    /// One line for people.
    pub description: &'static str,
    /// The provenance the reference README gives.
    pub source: &'static str,
    /// The facts the reference README table states for this lens.
    pub readme_facts: &'static str,
    /// Stated focal length, mm, f-number and full field of view, degrees, for the TSV lenses
    /// whose comments state them for the data as given (the XML files carry their own).
    pub stated: [Option<f64>; 3],
    /// The sensor, where the source names a format other than 36 × 24 mm.
    pub sensor: Option<SensorSize>,
    /// What this conversion adds to the notes.
    pub conversion_notes: &'static str,
}

/// The reference directory as the library files name it: relative to the repository root.
pub const REFERENCE_DIR_IN_REPOSITORY: &str = "lenses/reference";

/// The LensFlareFramework licence file, relative to the reference directory.
pub const LFF_LICENSE_FILE: &str = "lensflareframework/LICENSE";

/// The `#` lines at the top of every library file.
pub const LIBRARY_FILE_HEADER: &[&str] = &[
    "flarefit lens library file, generated from lenses/reference by the flarefit-lenses importers.",
    "Do not edit: `cargo test --release -p flarefit-lenses -- --ignored regenerate_library` rewrites it,",
    "and the test `library_files_match_reference_conversion` fails when it differs from a fresh conversion.",
];

const NONE3: [Option<f64>; 3] = [None, None, None];

/// Every library lens, in library order.
pub const REFERENCE_LENSES: &[ReferenceLens] = &[
    ReferenceLens {
        name: "heliar-tronnier",
        files: &[("", "lensflareframework/heliar-tronnier.xml")],
        description: "Heliar (Tronnier), 100 mm",
        source: "Tronnier Heliar",
        readme_facts: "8 interfaces (5 in front of the stop, 3 behind); 13 ghosts with both reflections on one side of the stop, 28 two-bounce pairs; computed EFL 99.2 mm, stated 100 mm.",
        stated: NONE3,
        sensor: None,
        conversion_notes: "",
    },
    ReferenceLens {
        name: "double-gauss-angenieux",
        files: &[("", "lensflareframework/double-gauss-angenieux.xml")],
        description: "Double Gauss (Angenieux), 50 mm",
        source: "Angenieux, US 2,701,982",
        readme_facts: "14 interfaces (7 in front of the stop, 7 behind); 42 ghosts with both reflections on one side of the stop, 91 two-bounce pairs; computed EFL 50.0 mm, stated 80 mm: the stated value is wrong (the patent is a 100 mm f/1.1, this copy is scaled).",
        stated: NONE3,
        sensor: None,
        conversion_notes: "",
    },
    ReferenceLens {
        name: "itoh-zoom",
        files: &[
            ("short", "lensflareframework/itoh-zoom-short.xml"),
            ("mid", "lensflareframework/itoh-zoom-mid.xml"),
            ("long", "lensflareframework/itoh-zoom-long.xml"),
        ],
        description: "Wide-angle zoom (T. Itoh), 100-146 mm, three positions",
        source: "T. Itoh, US 4,196,968, wide-angle zoom EFL 100-146",
        readme_facts: "18 interfaces (8 in front of the stop, 10 behind); 73 ghosts with both reflections on one side of the stop, 153 two-bounce pairs; computed EFL 99.9 / 118.6 / 145.7 mm, stated 100 / 123 / 146 mm (short / mid / long).",
        stated: NONE3,
        sensor: None,
        conversion_notes: "",
    },
    ReferenceLens {
        name: "nikon-zoom",
        files: &[
            ("short", "lensflareframework/nikon-zoom-short.xml"),
            ("mid", "lensflareframework/nikon-zoom-mid.xml"),
            ("long", "lensflareframework/nikon-zoom-long.xml"),
        ],
        description: "Nikon zoom (JP S53-131852), three positions",
        source: "Nikon, JP S53-131852 via Smith, Modern Lens Design 2nd ed. pp. 527-528",
        readme_facts: "21 interfaces (17 in front of the stop, 4 behind); 142 ghosts with both reflections on one side of the stop, 210 two-bounce pairs; computed EFL 57.2 / 93.0 / 143.1 mm, stated 80 / 140 / 200 mm (short / mid / long): data and stated value disagree; keep the data, report the computed value.",
        stated: NONE3,
        sensor: None,
        conversion_notes: "",
    },
    ReferenceLens {
        name: "canon-zoom",
        files: &[
            ("short", "lensflareframework/canon-zoom-short.xml"),
            ("mid", "lensflareframework/canon-zoom-mid.xml"),
            ("long", "lensflareframework/canon-zoom-long.xml"),
        ],
        description: "Canon 70-200 mm f/2.8L zoom, three positions",
        source: "Canon, US 5,537,259, 70-200 f/2.8L",
        readme_facts: "33 interfaces (24 in front of the stop, 9 behind); 312 ghosts with both reflections on one side of the stop, 528 two-bounce pairs; computed EFL 72.1 / 134.9 / 193.9 mm, stated 70 / 135 / 200 mm (short / mid / long).",
        stated: NONE3,
        sensor: None,
        conversion_notes: "",
    },
    ReferenceLens {
        name: "brendel-tessar",
        files: &[("", "patents/brendel-tessar.tsv")],
        description: "Tessar (Brendel) f/2.8, 100 mm",
        source: "Brendel Tessar f/2.8, US 2,854,889",
        readme_facts: "computed EFL 100.0 mm.",
        stated: [Some(100.0), Some(2.8), Some(24.4)],
        sensor: None,
        conversion_notes: "",
    },
    ReferenceLens {
        name: "kreitzer-tele",
        files: &[("", "patents/kreitzer-tele.tsv")],
        description: "Telephoto (Kreitzer), 400 mm",
        source: "Kreitzer telephoto, US 4,359,272",
        readme_facts: "computed EFL 400.9 mm.",
        stated: NONE3,
        sensor: None,
        conversion_notes: "The rows are already scaled by 4 (computed EFL 400.9 mm); the EFL 100 and FOV 7.2 of the comments describe the unscaled design, so no stated facts are kept.",
    },
    ReferenceLens {
        name: "wideangle-usp4310222",
        files: &[("", "patents/wideangle-usp4310222.tsv")],
        description: "Retrofocus wide angle (Canon), 114 degrees",
        source: "Canon retrofocus wide angle 114 deg, US 4,310,222",
        readme_facts: "computed EFL 14.3 mm.",
        stated: [None, None, Some(114.0)],
        sensor: None,
        conversion_notes: "",
    },
    ReferenceLens {
        name: "fisheye-nikon10-5",
        files: &[("", "patents/fisheye-nikon10-5.tsv")],
        description: "AF DX Fisheye-Nikkor 10.5 mm f/2.8",
        source: "Nikon AF DX 10.5 mm fisheye, US 7,161,746",
        readme_facts: "computed EFL 9.9 mm.",
        stated: [Some(10.5), Some(2.8), None],
        sensor: Some(SensorSize {
            width_mm: 23.6,
            height_mm: 15.7,
        }),
        conversion_notes: "Sensor: Nikon DX, 23.6 x 15.7 mm, since the source names an AF DX lens.",
    },
    ReferenceLens {
        name: "nikon-28-75",
        files: &[("", "patents/nikon-28-75.tsv")],
        description: "Nikon 28-75 mm zoom at one position",
        source: "Nikon 28-75 mm zoom (patent not named)",
        readme_facts: "computed EFL 28.9 mm.",
        stated: NONE3,
        sensor: None,
        conversion_notes: "The source gives no Abbe numbers: every glass is non-dispersive.",
    },
    ReferenceLens {
        name: "pbrt-dgauss50",
        files: &[("", "patents/pbrt-dgauss50.tsv")],
        description: "Double Gauss 50 mm f/2 (pbrt lens set)",
        source: "double Gauss 50 mm f/2 (Tronnier, US 2,673,491), from the pbrt lens set",
        readme_facts: "computed EFL 50.36 mm.",
        stated: [Some(50.0), Some(2.0), Some(44.0)],
        sensor: None,
        conversion_notes: "The pbrt lens set gives no Abbe numbers: every glass is non-dispersive. Stated field of view: twice the 22 degree half field.",
    },
    ReferenceLens {
        name: "pbrt-wide22",
        files: &[("", "patents/pbrt-wide22.tsv")],
        description: "Wide angle 22 mm (pbrt lens set)",
        source: "wide angle 22 mm (Nakamura), from the pbrt lens set",
        readme_facts: "computed EFL 22.02 mm.",
        stated: [Some(22.0), None, None],
        sensor: None,
        conversion_notes: "The pbrt lens set gives no Abbe numbers: every glass is non-dispersive.",
    },
    ReferenceLens {
        name: "pbrt-fisheye10",
        files: &[("", "patents/pbrt-fisheye10.tsv")],
        description: "Fisheye 10 mm (pbrt lens set)",
        source: "fisheye 10 mm (Muller), from the pbrt lens set",
        readme_facts: "computed EFL 9.99 mm.",
        stated: [Some(10.0), Some(4.0), Some(155.9)],
        sensor: None,
        conversion_notes: "The pbrt lens set gives no Abbe numbers: every glass is non-dispersive.",
    },
    ReferenceLens {
        name: "pbrt-tele250",
        files: &[("", "patents/pbrt-tele250.tsv")],
        description: "Telephoto 250 mm (pbrt lens set)",
        source: "telephoto 250 mm (Sigler), from the pbrt lens set",
        readme_facts: "computed EFL 249.6 mm.",
        stated: [Some(250.0), Some(5.6), None],
        sensor: None,
        conversion_notes: "The pbrt lens set gives no Abbe numbers: every glass is non-dispersive.",
    },
];

/// The entry of library lens `name`.
pub fn reference_lens(name: &str) -> Option<&'static ReferenceLens> {
    REFERENCE_LENSES.iter().find(|entry| entry.name == name)
}

/// Converts one library lens from the reference files under `reference_dir`.
pub fn convert_reference_lens(
    reference_dir: &Path,
    entry: &ReferenceLens,
) -> Result<LensFile, ImportError> {
    let mut positions = Vec::with_capacity(entry.files.len());
    for (position, relative) in entry.files {
        let mut lens = import_lens(&reference_dir.join(relative), ImportFormat::Auto)?;
        // The importer wrote "FILE_NAME (format)"; name the file by its reference path.
        let file_name = super::tsv::file_name_of(relative);
        lens.provenance.converted_from = lens.provenance.converted_from.replacen(
            file_name,
            &format!("{REFERENCE_DIR_IN_REPOSITORY}/{relative}"),
            1,
        );
        positions.push((position.to_string(), lens));
    }
    let mut lens = match positions.as_slice() {
        [(position, _)] if position.is_empty() => positions.remove(0).1,
        _ => merge_zoom_positions(entry.name, positions)?,
    };
    lens.name = entry.name.to_string();
    lens.description = entry.description.to_string();
    let comments = std::mem::take(&mut lens.provenance.source);
    lens.provenance.source = entry.source.to_string();
    let mut notes = vec![format!("Reference README: {}", entry.readme_facts)];
    if !comments.trim().is_empty() {
        let lines: Vec<String> = comments
            .lines()
            .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" "))
            .filter(|l| !l.is_empty())
            .collect();
        notes.push(format!(
            "Comments of the source file: {}",
            lines.join(" | ")
        ));
    }
    for note in [lens.provenance.notes.as_str(), entry.conversion_notes] {
        if !note.trim().is_empty() {
            notes.push(note.trim().to_string());
        }
    }
    lens.provenance.notes = notes.join("\n");
    if entry
        .files
        .iter()
        .any(|(_, f)| f.starts_with("lensflareframework/"))
    {
        let license_path = reference_dir.join(LFF_LICENSE_FILE);
        let license =
            std::fs::read_to_string(&license_path).map_err(|error| ImportError::Read {
                file: license_path.display().to_string(),
                message: error.to_string(),
            })?;
        lens.provenance.attribution = format!(
            "Optical system shipped with the LensFlareFramework (the public reference implementation of the lens-flare papers this project follows), under the BSD-2-Clause licence:\n\n{}",
            license.trim_end()
        );
    }
    let [focal, f_number, field] = entry.stated;
    if let Some(focal) = focal {
        lens.stated.focal_length_mm = Some(PerPosition::Fixed(focal));
    }
    lens.stated.f_number = f_number.or(lens.stated.f_number);
    lens.stated.field_of_view_deg = field.or(lens.stated.field_of_view_deg);
    if let Some(sensor) = entry.sensor {
        lens.sensor = sensor;
    }
    Ok(lens)
}

/// Every library file as (file name, TOML text), converted from `reference_dir`.
pub fn reference_library_files(reference_dir: &Path) -> Result<Vec<(String, String)>, ImportError> {
    REFERENCE_LENSES
        .iter()
        .map(|entry| {
            let lens = convert_reference_lens(reference_dir, entry)?;
            Ok((
                format!("{}.toml", entry.name),
                lens_file_to_toml(&lens, LIBRARY_FILE_HEADER),
            ))
        })
        .collect()
}
