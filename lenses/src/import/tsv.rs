//! The tab-separated prescription format of `lenses/reference/patents/*.tsv`.
//!
//! One interface a row, front (object side) to back, six columns separated by tabs (any
//! run of whitespace is accepted):
//!
//! ```text
//! # Brendel Tessar; USP 2854889; F/2.8; EFL=100mm
//! # radius_mm  thickness_mm  nd  vd  semi_aperture_mm  kind
//! 42.97  9.8  1.691  54.8  19.2  surface
//! 0  4  1  0  15  stop
//! ```
//!
//! Lengths are millimetres. `nd`, `vd` belong to the medium after the interface: `nd` = 1 is
//! air, `vd` = 0 means "not given" (no dispersion). `kind` is `surface` or `stop`. The last
//! row's thickness is the distance to the sensor plane. `#` lines name the source and are
//! kept as the lens's provenance, except the column header and two optional directives that
//! this module reads and writes:
//!
//! - `# sensor_mm <width> <height>`: the sensor size (36 × 24 mm when absent);
//! - `# coating_film <wavelength_nm> <index>`: the default single-layer coating (MgF₂,
//!   quarter wave at 550 nm, when absent).
//!
//! Per-interface coatings are not part of the format.

use std::fmt::Write;

use flarefit_schemas::lens::lens_validation::validate_lens_file;
use flarefit_schemas::lens::{CoatingChoice, CoatingFilm, LensFile, SensorSize};

use super::import_error::{violation_to_import_error, ImportError, SourcePlace};
use super::interface_table::{parse_finite_number, prime_lens_file, rows_of_lens, InterfaceRow};

/// The six columns of a row, in order.
pub const TSV_COLUMNS: [&str; 6] = [
    "radius_mm",
    "thickness_mm",
    "nd",
    "vd",
    "semi_aperture_mm",
    "kind",
];
/// The comment directive that gives the sensor size: `# sensor_mm <width> <height>`.
pub const SENSOR_DIRECTIVE: &str = "sensor_mm";
/// The comment directive that gives the default coating: `# coating_film <nm> <index>`.
pub const COATING_DIRECTIVE: &str = "coating_film";

/// What the comment lines of a file say.
#[derive(Debug, Default)]
struct CommentFacts {
    provenance_lines: Vec<String>,
    sensor: Option<SensorSize>,
    coating: Option<CoatingFilm>,
}

/// Parses a TSV prescription held in `source`; `file` names it in errors and `name` becomes
/// the lens name. The converted lens is validated; a broken rule points at its row's line.
pub fn parse_tsv_lens(source: &str, file: &str, name: &str) -> Result<LensFile, ImportError> {
    let mut comments = CommentFacts::default();
    let mut rows = Vec::new();
    let mut row_lines = Vec::new();
    for (line_index, line) in source.lines().enumerate() {
        let line_number = line_index + 1;
        let trimmed = line.trim();
        if trimmed.is_empty() {
            continue;
        }
        if let Some(comment) = trimmed.strip_prefix('#') {
            read_comment(comment.trim(), file, line_number, &mut comments)?;
            continue;
        }
        rows.push(parse_row(trimmed, file, line_number)?);
        row_lines.push(line_number);
    }
    check_one_stop(&rows, &row_lines, file)?;
    let interfaces = rows.iter().map(InterfaceRow::to_interface_spec).collect();
    let mut lens = prime_lens_file(name, comments.sensor.unwrap_or_default(), interfaces);
    lens.default_coating = comments.coating.unwrap_or_default();
    lens.provenance.source = comments.provenance_lines.join("\n");
    lens.provenance.converted_from = format!("{} (tab-separated prescription)", file_name_of(file));
    validate_lens_file(&lens).map_err(|violation| {
        violation_to_import_error(file, violation, |i| SourcePlace::Line(row_lines[i]))
    })?;
    Ok(lens)
}

/// The last component of a path as written (`dir/x.tsv` → `x.tsv`).
pub(crate) fn file_name_of(file: &str) -> &str {
    file.rsplit(['/', '\\']).next().unwrap_or(file)
}

/// Sorts one comment into provenance, a directive, or the column header (dropped).
fn read_comment(
    text: &str,
    file: &str,
    line: usize,
    facts: &mut CommentFacts,
) -> Result<(), ImportError> {
    let words: Vec<&str> = text.split_whitespace().collect();
    if words == TSV_COLUMNS {
        return Ok(());
    }
    match words.first().copied() {
        Some(SENSOR_DIRECTIVE) => {
            let [width_mm, height_mm] =
                directive_numbers(&words, file, line, "<width_mm> <height_mm>")?;
            facts.sensor = Some(SensorSize {
                width_mm,
                height_mm,
            });
        }
        Some(COATING_DIRECTIVE) => {
            let [wavelength_nm, index] =
                directive_numbers(&words, file, line, "<wavelength_nm> <index>")?;
            facts.coating = Some(CoatingFilm {
                wavelength_nm,
                index,
            });
        }
        _ => facts.provenance_lines.push(text.to_string()),
    }
    Ok(())
}

/// The two numbers after a directive word.
fn directive_numbers(
    words: &[&str],
    file: &str,
    line: usize,
    usage: &str,
) -> Result<[f64; 2], ImportError> {
    let value = words[1..].join(" ");
    let problem = format!("`# {} {usage}` needs two finite numbers", words[0]);
    match words[1..] {
        [a, b] => match (parse_finite_number(a), parse_finite_number(b)) {
            (Some(a), Some(b)) => Ok([a, b]),
            _ => Err(ImportError::field(
                file,
                SourcePlace::Line(line),
                words[0],
                value,
                problem,
            )),
        },
        _ => Err(ImportError::field(
            file,
            SourcePlace::Line(line),
            words[0],
            value,
            problem,
        )),
    }
}

/// One data row: five numbers and a kind.
fn parse_row(text: &str, file: &str, line: usize) -> Result<InterfaceRow, ImportError> {
    let place = SourcePlace::Line(line);
    let columns: Vec<&str> = text.split_whitespace().collect();
    if columns.len() < TSV_COLUMNS.len() {
        let expected = format!(
            "a row has {} columns ({}), this one has {}",
            TSV_COLUMNS.len(),
            TSV_COLUMNS.join(" "),
            columns.len()
        );
        let ends_with_kind = columns
            .last()
            .is_some_and(|last| parse_finite_number(last).is_none());
        if ends_with_kind {
            // The kind is there, so a number in the middle is missing; which one is unknowable.
            return Err(ImportError::field(
                file,
                place,
                "row",
                text,
                format!("a column is missing: {expected}"),
            ));
        }
        let missing = TSV_COLUMNS[columns.len()];
        return Err(ImportError::field(
            file,
            place,
            missing,
            "",
            format!("missing column `{missing}`: {expected}"),
        ));
    }
    if columns.len() > TSV_COLUMNS.len() {
        return Err(ImportError::field(
            file,
            place,
            format!("column {}", TSV_COLUMNS.len() + 1),
            columns[TSV_COLUMNS.len()],
            format!(
                "a row has {} columns ({}), this one has {}",
                TSV_COLUMNS.len(),
                TSV_COLUMNS.join(" "),
                columns.len()
            ),
        ));
    }
    let mut numbers = [0.0; 5];
    for (slot, (text, column)) in numbers.iter_mut().zip(columns.iter().zip(TSV_COLUMNS)) {
        *slot = parse_finite_number(text).ok_or_else(|| {
            ImportError::field(file, place, column, text, "is not a finite number")
        })?;
    }
    let stop = match columns[5] {
        kind if kind.eq_ignore_ascii_case("surface") => false,
        kind if kind.eq_ignore_ascii_case("stop") => true,
        kind => {
            return Err(ImportError::field(
                file,
                place,
                "kind",
                kind,
                "must be `surface` or `stop`",
            ));
        }
    };
    let [radius_mm, thickness_mm, n_d, v_d, semi_aperture_mm] = numbers;
    Ok(InterfaceRow {
        radius_mm,
        thickness_mm,
        n_d,
        v_d,
        semi_aperture_mm,
        stop,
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
        [] => Err(ImportError::file(
            file,
            "no row has kind `stop`: a lens needs exactly one aperture stop",
        )),
        [_] => Ok(()),
        [first, second, ..] => Err(ImportError::field(
            file,
            SourcePlace::Line(*second),
            "kind",
            "stop",
            format!(
                "lines {first} and {second} are both the aperture stop; a lens has exactly one"
            ),
        )),
    }
}

/// Writes `lens` at `position` (a zoom's default when `None`) as TSV: the provenance source
/// as `#` lines, the sensor and coating directives, the column header, then one row per
/// interface with every number in its shortest exact form.
pub fn write_tsv_lens(lens: &LensFile, position: Option<&str>) -> Result<String, ImportError> {
    let position = super::interface_table::export_position(lens, position, "TSV")?;
    let rows = rows_of_lens(lens, position.as_deref(), "TSV")?;
    let mut out = String::new();
    write_provenance_comments(&mut out, lens, position.as_deref());
    let _ = writeln!(
        out,
        "# {SENSOR_DIRECTIVE}\t{}\t{}",
        lens.sensor.width_mm, lens.sensor.height_mm
    );
    let _ = writeln!(
        out,
        "# {COATING_DIRECTIVE}\t{}\t{}",
        lens.default_coating.wavelength_nm, lens.default_coating.index
    );
    if lens
        .interfaces
        .iter()
        .any(|i| !matches!(i.coating, CoatingChoice::Unspecified))
    {
        let _ = writeln!(
            out,
            "# note: per-interface coatings of the lens file are not part of this format"
        );
    }
    let _ = writeln!(out, "# {}", TSV_COLUMNS.join("\t"));
    for row in rows {
        let kind = if row.stop { "stop" } else { "surface" };
        let _ = writeln!(
            out,
            "{}\t{}\t{}\t{}\t{}\t{kind}",
            row.radius_mm, row.thickness_mm, row.n_d, row.v_d, row.semi_aperture_mm
        );
    }
    Ok(out)
}

/// `#` lines naming the lens and its source (shared by the text exporters).
pub(crate) fn write_provenance_comments(out: &mut String, lens: &LensFile, position: Option<&str>) {
    let source = if lens.provenance.source.trim().is_empty() {
        match position {
            Some(p) => format!("{}@{p}", lens.name),
            None => lens.name.clone(),
        }
    } else {
        lens.provenance.source.clone()
    };
    for line in source.lines() {
        let _ = writeln!(out, "# {}", line.trim_end());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TESSAR: &str = "# Brendel Tessar; USP 2854889\n\
        # radius_mm\tthickness_mm\tnd\tvd\tsemi_aperture_mm\tkind\n\
        42.97\t9.8\t1.691\t54.8\t19.2\tsurface\n\
        -115.33\t2.1\t1.5486\t45.4\t19.2\tsurface\n\
        306.84\t4.16\t1\t0\t19.2\tsurface\n\
        0\t4\t1\t0\t15\tstop\n\
        -59.06\t1.87\t1.6398\t34.6\t17.3\tsurface\n\
        40.93\t10.64\t1\t0\t17.3\tsurface\n";

    /// Replaces `from` by `to` in TESSAR and checks the error's place, field, value and text.
    fn check_error(
        from: &str,
        to: &str,
        place: SourcePlace,
        field: &str,
        value: &str,
        problem: &str,
    ) {
        assert!(TESSAR.contains(from), "test bug: `{from}` not in TESSAR");
        let source = TESSAR.replacen(from, to, 1);
        let error =
            parse_tsv_lens(&source, "dir/tessar.tsv", "tessar").expect_err("must be rejected");
        let text = error.to_string();
        match &error {
            ImportError::Field {
                file,
                place: p,
                field: f,
                value: v,
                ..
            } => {
                assert_eq!(
                    (file.as_str(), *p, f.as_str(), v.as_str()),
                    ("dir/tessar.tsv", place, field, value),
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
    fn reads_rows_media_stop_and_provenance() {
        let lens = parse_tsv_lens(TESSAR, "tessar.tsv", "tessar").unwrap();
        assert_eq!(lens.interfaces.len(), 6);
        assert_eq!(lens.stop_index(), Some(3));
        assert_eq!(lens.interfaces[0].n_d, Some(1.691));
        assert_eq!(lens.interfaces[0].v_d, Some(54.8));
        assert_eq!(
            (lens.interfaces[2].n_d, lens.interfaces[2].v_d),
            (None, None)
        );
        assert_eq!(lens.interfaces[5].thickness_mm.at(None), Some(10.64));
        assert_eq!(lens.provenance.source, "Brendel Tessar; USP 2854889");
        assert_eq!(lens.sensor, SensorSize::default());
        assert_eq!(lens.default_coating, CoatingFilm::default());
    }

    #[test]
    fn directives_set_sensor_and_coating() {
        let source = format!("# sensor_mm 23.6 15.7\n# coating_film\t620\t1.38\n{TESSAR}");
        let lens = parse_tsv_lens(&source, "t.tsv", "t").unwrap();
        assert_eq!(
            lens.sensor,
            SensorSize {
                width_mm: 23.6,
                height_mm: 15.7
            }
        );
        assert_eq!(
            lens.default_coating,
            CoatingFilm {
                wavelength_nm: 620.0,
                index: 1.38
            }
        );
        let error =
            parse_tsv_lens(&format!("# sensor_mm 23.6\n{TESSAR}"), "t.tsv", "t").unwrap_err();
        assert_eq!(error.place(), Some(SourcePlace::Line(1)), "{error}");
        assert!(error.to_string().contains("sensor_mm = `23.6`"), "{error}");
    }

    #[test]
    fn bad_number() {
        check_error(
            "-59.06",
            "-59.o6",
            SourcePlace::Line(7),
            "radius_mm",
            "-59.o6",
            "not a finite number",
        );
        check_error(
            "\t17.3\tsurface\n40",
            "\tnan\tsurface\n40",
            SourcePlace::Line(7),
            "semi_aperture_mm",
            "nan",
            "finite",
        );
    }

    #[test]
    fn missing_and_extra_columns() {
        check_error(
            "\t2.1\t1.5486\t45.4\t19.2\tsurface",
            "\t2.1\t1.5486\t45.4\t19.2",
            SourcePlace::Line(4),
            "kind",
            "",
            "missing column `kind`",
        );
        check_error(
            "306.84\t4.16\t1\t0\t19.2\tsurface",
            "306.84\t4.16\t1\t19.2\tsurface",
            SourcePlace::Line(5),
            "row",
            "306.84\t4.16\t1\t19.2\tsurface",
            "a column is missing",
        );
        check_error(
            "0\t4\t1\t0\t15\tstop",
            "0\t4\t1",
            SourcePlace::Line(6),
            "vd",
            "",
            "missing column `vd`",
        );
        check_error(
            "40.93\t10.64\t1\t0\t17.3\tsurface",
            "40.93\t10.64\t1\t0\t17.3\tsurface\tx",
            SourcePlace::Line(8),
            "column 7",
            "x",
            "6 columns",
        );
    }

    #[test]
    fn unknown_kind() {
        check_error(
            "17.3\tsurface\n40",
            "17.3\tlens\n40",
            SourcePlace::Line(7),
            "kind",
            "lens",
            "`surface` or `stop`",
        );
    }

    #[test]
    fn stop_count() {
        let error = parse_tsv_lens(&TESSAR.replace("stop", "surface"), "t.tsv", "t").unwrap_err();
        assert!(
            matches!(&error, ImportError::File { file, problem } if file == "t.tsv" && problem.contains("no row has kind `stop`")),
            "{error}"
        );
        check_error(
            "19.2\tsurface\n0",
            "19.2\tstop\n0",
            SourcePlace::Line(6),
            "kind",
            "stop",
            "lines 5 and 6 are both",
        );
        let error = parse_tsv_lens("# only a comment\n\n", "t.tsv", "t").unwrap_err();
        assert!(error.to_string().contains("no interface rows"), "{error}");
    }

    #[test]
    fn broken_rules_point_at_the_row() {
        check_error(
            "40.93\t10.64\t1\t0\t17.3",
            "40.93\t10.64\t1\t0\t41",
            SourcePlace::Line(8),
            "interface[5].semi_aperture_mm",
            "41",
            "larger than |radius_mm|",
        );
        check_error(
            "1.6398",
            "0.8",
            SourcePlace::Line(7),
            "interface[4].n_d",
            "0.8",
            "must be ≥ 1",
        );
        check_error(
            "\t1.87\t",
            "\t-1.87\t",
            SourcePlace::Line(7),
            "interface[4].thickness_mm",
            "-1.87",
            "negative axial gap",
        );
    }

    #[test]
    fn written_tsv_reads_back_identically() {
        let mut lens = parse_tsv_lens(TESSAR, "tessar.tsv", "tessar").unwrap();
        lens.sensor = SensorSize {
            width_mm: 24.0,
            height_mm: 16.0,
        };
        lens.default_coating = CoatingFilm {
            wavelength_nm: 600.0,
            index: 1.25,
        };
        lens.interfaces[1].thickness_mm = flarefit_schemas::lens::PerPosition::Fixed(0.1 + 0.2);
        let written = write_tsv_lens(&lens, None).unwrap();
        let again = parse_tsv_lens(&written, "again.tsv", "tessar").unwrap();
        assert_eq!(again.interfaces, lens.interfaces);
        assert_eq!(
            (again.sensor, again.default_coating),
            (lens.sensor, lens.default_coating)
        );
        assert_eq!(again.provenance.source, lens.provenance.source);
    }
}
