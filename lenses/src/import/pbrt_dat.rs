//! The lens description file of pbrt-v3 / pbrt-v4's `realistic` camera (`*.dat`).
//!
//! Four whitespace-separated numbers a row, front (object side) to film, the same sign
//! convention as flarefit (R > 0: centre of curvature toward the film):
//!
//! ```text
//! # radius  thickness  index  aperture
//! 29.475    3.76       1.67   25.2
//! 0         4.5        0      17.1
//! -39.73    0          1      20
//! ```
//!
//! Lengths are millimetres; the fourth number is the clear aperture DIAMETER (the
//! semi-aperture is half of it). `index` is the refractive index of the medium after the
//! interface; pbrt reads 0 as 1 (air), and so does this module. A radius of 0 marks the
//! aperture stop, so the format cannot hold a flat refracting surface. `#` starts a comment
//! that runs to the end of the line; whole comment lines become the lens's provenance.
//!
//! pbrt replaces the last row's thickness by the focus distance. On import a last thickness
//! of 0 (what pbrt's files hold) becomes the paraxial back focal distance at the d line, so
//! that the sensor sits at infinity focus; a non-zero last thickness (what the exporter
//! writes) is kept. The format has no dispersion (V_d), sensor size or coating: imported
//! lenses are non-dispersive, on a 36 × 24 mm sensor, with the default MgF₂ coating.

use std::fmt::Write;

use flarefit_schemas::lens::lens_validation::validate_lens_file;
use flarefit_schemas::lens::{LensFile, SensorSize};

use super::import_error::{violation_to_import_error, ImportError, SourcePlace};
use super::interface_table::{
    export_position, parse_finite_number, prime_lens_file, rows_of_lens, InterfaceRow,
};
use super::tsv::{file_name_of, write_provenance_comments};

/// The column header the exporter writes (and the importer does not keep as provenance).
pub const PBRT_COLUMN_HEADER: &str = "radius_mm thickness_mm index aperture_diameter_mm";
/// The names of the four columns, for error messages.
const PBRT_COLUMNS: [&str; 4] = ["radius_mm", "thickness_mm", "index", "aperture_diameter_mm"];

/// Parses a pbrt lens file held in `source`; `file` names it in errors and `name` becomes
/// the lens name. The converted lens is validated; a broken rule points at its row's line.
pub fn parse_pbrt_lens(source: &str, file: &str, name: &str) -> Result<LensFile, ImportError> {
    let mut provenance_lines = Vec::new();
    let mut rows = Vec::new();
    let mut row_lines = Vec::new();
    for (line_index, line) in source.lines().enumerate() {
        let line_number = line_index + 1;
        let (data, comment) = match line.split_once('#') {
            Some((data, comment)) => (data.trim(), Some(comment.trim())),
            None => (line.trim(), None),
        };
        if data.is_empty() {
            if let Some(text) =
                comment.filter(|c| c.split_whitespace().collect::<Vec<_>>() != PBRT_COLUMNS)
            {
                provenance_lines.push(text.to_string());
            }
            continue;
        }
        rows.push(parse_row(data, file, line_number)?);
        row_lines.push(line_number);
    }
    check_one_stop(&rows, &row_lines, file)?;
    let mut notes = String::new();
    let last = rows.len() - 1;
    if rows[last].thickness_mm == 0.0 {
        let focus = paraxial_back_focal_distance(&rows).filter(|d| *d > 0.0).ok_or_else(|| {
            ImportError::field(
                file,
                SourcePlace::Line(row_lines[last]),
                "thickness_mm",
                0,
                "is 0 (pbrt puts the focus distance there), and the lens has no real paraxial focus behind its last surface",
            )
        })?;
        rows[last].thickness_mm = focus;
        notes = format!(
            "The last thickness is 0 in the source (pbrt replaces it by the focus distance); it is set to the paraxial back focal distance at the d line, {focus} mm: infinity focus."
        );
    }
    let interfaces = rows.iter().map(InterfaceRow::to_interface_spec).collect();
    let mut lens = prime_lens_file(name, SensorSize::default(), interfaces);
    lens.provenance.source = provenance_lines.join("\n");
    lens.provenance.converted_from =
        format!("{} (pbrt realistic camera lens file)", file_name_of(file));
    lens.provenance.notes = notes;
    validate_lens_file(&lens).map_err(|violation| {
        violation_to_import_error(file, violation, |i| SourcePlace::Line(row_lines[i]))
    })?;
    Ok(lens)
}

/// One data row: radius, thickness, index, aperture diameter.
fn parse_row(text: &str, file: &str, line: usize) -> Result<InterfaceRow, ImportError> {
    let place = SourcePlace::Line(line);
    let columns: Vec<&str> = text.split_whitespace().collect();
    if columns.len() != PBRT_COLUMNS.len() {
        return Err(ImportError::field(
            file,
            place,
            "row",
            text,
            format!(
                "a row has 4 numbers ({}), this one has {}",
                PBRT_COLUMNS.join(" "),
                columns.len()
            ),
        ));
    }
    let mut numbers = [0.0; 4];
    for (slot, (text, column)) in numbers.iter_mut().zip(columns.iter().zip(PBRT_COLUMNS)) {
        *slot = parse_finite_number(text).ok_or_else(|| {
            ImportError::field(file, place, column, text, "is not a finite number")
        })?;
    }
    let [radius_mm, thickness_mm, index, diameter_mm] = numbers;
    Ok(InterfaceRow {
        radius_mm,
        thickness_mm,
        n_d: if index == 0.0 { 1.0 } else { index },
        v_d: 0.0,
        semi_aperture_mm: diameter_mm / 2.0,
        stop: radius_mm == 0.0,
    })
}

fn check_one_stop(
    rows: &[InterfaceRow],
    row_lines: &[usize],
    file: &str,
) -> Result<(), ImportError> {
    if rows.is_empty() {
        return Err(ImportError::file(
            file,
            "no interface rows (only comments or blank lines)",
        ));
    }
    let stop_lines: Vec<usize> = rows
        .iter()
        .zip(row_lines)
        .filter(|(r, _)| r.stop)
        .map(|(_, l)| *l)
        .collect();
    match stop_lines.as_slice() {
        [] => Err(ImportError::file(file, "no row has radius 0, which marks the aperture stop in pbrt's format")),
        [_] => Ok(()),
        [first, second, ..] => Err(ImportError::field(
            file,
            SourcePlace::Line(*second),
            "radius_mm",
            0,
            format!("lines {first} and {second} both have radius 0, which marks the aperture stop; a lens has exactly one"),
        )),
    }
}

/// Distance from the last vertex to the paraxial focus of a beam parallel to the axis, mm,
/// by the y–nu trace n'u' = n u − y (n' − n) / R at the d line (each row's `n_d`), with the
/// lens in air. `None` for an afocal lens.
pub fn paraxial_back_focal_distance(rows: &[InterfaceRow]) -> Option<f64> {
    let (mut height, mut slope, mut index) = (1.0_f64, 0.0_f64, 1.0_f64);
    for (i, row) in rows.iter().enumerate() {
        let curvature = if row.radius_mm == 0.0 {
            0.0
        } else {
            1.0 / row.radius_mm
        };
        slope = (index * slope - height * (row.n_d - index) * curvature) / row.n_d;
        index = row.n_d;
        if i + 1 < rows.len() {
            height += slope * row.thickness_mm;
        }
    }
    (slope != 0.0).then(|| -height / slope)
}

/// Writes `lens` at `position` (a zoom's default when `None`) as a pbrt lens file: the
/// provenance as `#` lines, the column header, then one row per interface in shortest exact
/// form, the last thickness being the distance to the sensor. Fails for a flat refracting
/// surface or a curved stop, which pbrt cannot express.
pub fn write_pbrt_lens(lens: &LensFile, position: Option<&str>) -> Result<String, ImportError> {
    let position = export_position(lens, position, "pbrt")?;
    let rows = rows_of_lens(lens, position.as_deref(), "pbrt")?;
    let export_error = |problem: String| ImportError::Export {
        name: lens.name.clone(),
        format: "pbrt".into(),
        problem,
    };
    for (index, row) in rows.iter().enumerate() {
        if row.radius_mm == 0.0 && !row.stop {
            return Err(export_error(format!(
                "interface[{index}] is a flat refracting surface; pbrt reads radius 0 as the aperture stop"
            )));
        }
        if row.stop && row.radius_mm != 0.0 {
            return Err(export_error(format!(
                "the aperture stop interface[{index}] is curved (radius {} mm); pbrt's stop is flat",
                row.radius_mm
            )));
        }
    }
    let mut out = String::new();
    write_provenance_comments(&mut out, lens, position.as_deref());
    if rows.iter().any(|r| r.v_d != 0.0) {
        let _ = writeln!(
            out,
            "# note: the format has no Abbe numbers; the indices are read as non-dispersive"
        );
    }
    let _ = writeln!(out, "# {PBRT_COLUMN_HEADER}");
    for row in rows {
        let _ = writeln!(
            out,
            "{}\t{}\t{}\t{}",
            row.radius_mm,
            row.thickness_mm,
            row.n_d,
            row.semi_aperture_mm * 2.0
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rows of patents/pbrt-dgauss50.tsv laid out as pbrt's dgauss.50mm.dat: aperture
    /// diameters, the stop's index 0 (air, as pbrt reads it), the last thickness 0.
    const DGAUSS: &str = "# D-GAUSS F/2 22deg HFOV\n\
        # radius\taxpos\tN\taperture\n\
        29.475\t3.76\t1.67\t25.2\n\
        84.83\t0.12\t1\t25.2\n\
        19.275\t4.025\t1.67\t23\n\
        40.77\t3.275\t1.699\t23\n\
        12.75\t5.705\t1\t18\n\
        0\t4.5\t0\t17.1\n\
        -14.495\t1.18\t1.603\t17\n\
        40.77\t6.065\t1.658\t20\n\
        -20.385\t0.19\t1\t20\n\
        437.065\t3.22\t1.717\t20\n\
        -39.73\t0\t1\t20\n";

    fn check_error(from: &str, to: &str, line: usize, field: &str, value: &str, problem: &str) {
        assert!(DGAUSS.contains(from), "test bug: `{from}` not in DGAUSS");
        let error =
            parse_pbrt_lens(&DGAUSS.replacen(from, to, 1), "dgauss.dat", "dgauss").unwrap_err();
        let text = error.to_string();
        match &error {
            ImportError::Field {
                place,
                field: f,
                value: v,
                ..
            } => {
                assert_eq!(
                    (*place, f.as_str(), v.as_str()),
                    (SourcePlace::Line(line), field, value),
                    "{text}"
                );
            }
            other => panic!("expected a field error, got {other:?}"),
        }
        assert!(
            text.contains(problem),
            "`{text}` should mention `{problem}`"
        );
    }

    #[test]
    fn reads_diameters_stop_and_air() {
        let lens = parse_pbrt_lens(DGAUSS, "dgauss.dat", "dgauss").unwrap();
        assert_eq!(lens.interfaces.len(), 11);
        assert_eq!(lens.stop_index(), Some(5));
        assert_eq!(lens.interfaces[5].semi_aperture_mm, 8.55);
        assert_eq!(lens.interfaces[5].n_d, None, "index 0 is air");
        assert_eq!(lens.interfaces[0].n_d, Some(1.67));
        assert_eq!(lens.interfaces[0].v_d, None);
        assert_eq!(
            lens.provenance.source,
            "D-GAUSS F/2 22deg HFOV\nradius\taxpos\tN\taperture"
        );
    }

    #[test]
    fn zero_last_thickness_becomes_the_paraxial_focus() {
        // The thickness of the sensor gap in patents/pbrt-dgauss50.tsv, computed elsewhere
        // from the same prescription, printed to 4 decimals.
        let lens = parse_pbrt_lens(DGAUSS, "dgauss.dat", "dgauss").unwrap();
        let last = lens.interfaces[10].thickness_mm.at(None).unwrap();
        assert!((last - 36.1059).abs() < 5e-5, "{last}");
        assert!(lens
            .provenance
            .notes
            .contains("paraxial back focal distance"));
        let kept =
            parse_pbrt_lens(&DGAUSS.replace("-39.73\t0\t", "-39.73\t40\t"), "d.dat", "d").unwrap();
        assert_eq!(kept.interfaces[10].thickness_mm.at(None), Some(40.0));
    }

    #[test]
    fn back_focal_distance_of_a_thin_lens_is_its_focal_length() {
        // A thin biconvex lens, R = ±100 mm, n = 1.5: 1/f = (n − 1)(2/R) → f = 100 mm.
        let row = |radius_mm, n_d, stop| InterfaceRow {
            radius_mm,
            thickness_mm: 0.0,
            n_d,
            v_d: 0.0,
            semi_aperture_mm: 10.0,
            stop,
        };
        let rows = [
            row(0.0, 1.0, true),
            row(100.0, 1.5, false),
            row(-100.0, 1.0, false),
        ];
        let distance = paraxial_back_focal_distance(&rows).unwrap();
        assert!((distance - 100.0).abs() < 1e-12, "{distance}");
        assert_eq!(paraxial_back_focal_distance(&[row(0.0, 1.0, true)]), None);
    }

    #[test]
    fn malformed_rows() {
        check_error(
            "84.83\t0.12\t1\t25.2",
            "84.83\t0.12\t1",
            4,
            "row",
            "84.83\t0.12\t1",
            "4 numbers",
        );
        check_error(
            "19.275\t4.025",
            "19.275\t4,025",
            5,
            "thickness_mm",
            "4,025",
            "not a finite number",
        );
        check_error(
            "-14.495\t1.18\t1.603\t17",
            "-14.495\t1.18\t1.603\t17\t3",
            9,
            "row",
            "-14.495\t1.18\t1.603\t17\t3",
            "this one has 5",
        );
        check_error(
            "40.77\t6.065\t1.658\t20",
            "0\t6.065\t1.658\t20",
            10,
            "radius_mm",
            "0",
            "lines 8 and 10 both have radius 0",
        );
        check_error(
            "-20.385\t0.19\t1\t20",
            "-20.385\t0.19\t1\t60",
            11,
            "interface[8].semi_aperture_mm",
            "30",
            "larger than |radius_mm|",
        );
    }

    #[test]
    fn no_stop_no_rows_no_focus() {
        let error = parse_pbrt_lens(&DGAUSS.replace("0\t4.5\t0", "-100\t4.5\t0"), "d.dat", "d")
            .unwrap_err();
        assert!(error.to_string().contains("no row has radius 0"), "{error}");
        let error = parse_pbrt_lens("# nothing\n", "d.dat", "d").unwrap_err();
        assert!(error.to_string().contains("no interface rows"), "{error}");
        // A diverging lens has its paraxial focus in front of the last surface.
        let diverging = "0\t1\t1\t10\n-50\t2\t1.5\t10\n50\t0\t1\t10\n";
        let error = parse_pbrt_lens(diverging, "neg.dat", "neg").unwrap_err();
        assert_eq!(error.place(), Some(SourcePlace::Line(3)), "{error}");
        assert!(
            error.to_string().contains("no real paraxial focus"),
            "{error}"
        );
    }

    #[test]
    fn written_file_reads_back_identically() {
        let lens = parse_pbrt_lens(DGAUSS, "dgauss.dat", "dgauss").unwrap();
        let written = write_pbrt_lens(&lens, None).unwrap();
        let again = parse_pbrt_lens(&written, "again.dat", "dgauss").unwrap();
        assert_eq!(again.interfaces, lens.interfaces);
        let mut flat = lens.clone();
        flat.interfaces[3].radius_mm = 0.0;
        let error = write_pbrt_lens(&flat, None).unwrap_err();
        assert!(
            error
                .to_string()
                .contains("interface[3] is a flat refracting surface"),
            "{error}"
        );
        let mut curved_stop = lens.clone();
        curved_stop.interfaces[5].radius_mm = -80.0;
        let error = write_pbrt_lens(&curved_stop, None).unwrap_err();
        assert!(
            error
                .to_string()
                .contains("the aperture stop interface[5] is curved"),
            "{error}"
        );
    }
}
