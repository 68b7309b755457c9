//! Folding the separate prescriptions of one zoom lens's positions into one lens file with
//! per-position thicknesses.
//!
//! The positions must share every surface: the same number of interfaces, the same stop, and
//! at each interface the same radius, medium and coating; the same sensor and default
//! coating. Only the axial gaps and the stated facts may change with the position.
//!
//! Semi-apertures that differ between positions are merged to the LARGEST of them: a
//! physical element's clear aperture does not change as it moves, and a smaller value at one
//! position is that listing's vignetting allowance, which the tracer reports anyway (ρ > 1).
//! The differences are written into the provenance notes, so nothing is lost silently.

use std::collections::BTreeMap;

use flarefit_schemas::lens::lens_validation::validate_lens_file;
use flarefit_schemas::lens::{InterfaceSpec, LensFile, PerPosition, ZoomPositions};

use super::import_error::ImportError;

/// Folds `positions` (position name, prime lens at that position), in zoom order, into one
/// zoom lens called `name`. Thicknesses that differ become per-position values, and so does
/// the stated focal length. The default position is the middle one (`mid` of `short`, `mid`,
/// `long`); the stated f-number and field of view are kept where all positions agree.
pub fn merge_zoom_positions(
    name: &str,
    positions: Vec<(String, LensFile)>,
) -> Result<LensFile, ImportError> {
    let zoom_error = |problem: String| ImportError::Zoom {
        name: name.to_string(),
        problem,
    };
    check_position_names(&positions).map_err(zoom_error)?;
    let (first_name, first) = &positions[0];
    for (position, lens) in &positions {
        check_prime(position, lens).map_err(zoom_error)?;
        check_same_surfaces(first_name, first, position, lens).map_err(zoom_error)?;
    }
    let mut notes = Vec::new();
    let interfaces = merge_interfaces(&positions, &mut notes);
    let mut merged = first.clone();
    merged.name = name.to_string();
    merged.interfaces = interfaces;
    let names: Vec<String> = positions.iter().map(|(p, _)| p.clone()).collect();
    merged.zoom = Some(ZoomPositions {
        default: names[(names.len() - 1) / 2].clone(),
        positions: names,
    });
    merge_stated_facts(&mut merged, &positions, &mut notes);
    merge_provenance(&mut merged, &positions, notes);
    validate_lens_file(&merged).map_err(|v| {
        zoom_error(format!(
            "the merged lens breaks a rule: {} = {}: {}",
            v.field, v.value, v.problem
        ))
    })?;
    Ok(merged)
}

fn check_position_names(positions: &[(String, LensFile)]) -> Result<(), String> {
    if positions.is_empty() {
        return Err("no positions given".into());
    }
    for (i, (position, _)) in positions.iter().enumerate() {
        if position.is_empty() || position.contains('@') || position.contains(char::is_whitespace) {
            return Err(format!(
                "position name {position:?}: a position is one word without `@`"
            ));
        }
        if positions[..i].iter().any(|(p, _)| p == position) {
            return Err(format!("position `{position}` is given twice"));
        }
    }
    Ok(())
}

fn check_prime(position: &str, lens: &LensFile) -> Result<(), String> {
    if lens.zoom.is_some() {
        return Err(format!(
            "position `{position}` (lens `{}`) is itself a zoom lens",
            lens.name
        ));
    }
    for (index, interface) in lens.interfaces.iter().enumerate() {
        if let PerPosition::ByPosition(_) = interface.thickness_mm {
            return Err(format!(
                "position `{position}`: interface[{index}].thickness_mm is already per position"
            ));
        }
    }
    Ok(())
}

/// Everything but thicknesses, semi-apertures and stated facts must agree with the first.
fn check_same_surfaces(
    first_name: &str,
    first: &LensFile,
    position: &str,
    lens: &LensFile,
) -> Result<(), String> {
    let differ = |what: &str, a: String, b: String| {
        format!("{what} is {a} at `{first_name}` but {b} at `{position}`: the positions of one zoom share their surfaces")
    };
    if lens.interfaces.len() != first.interfaces.len() {
        return Err(differ(
            "the interface count",
            first.interfaces.len().to_string(),
            lens.interfaces.len().to_string(),
        ));
    }
    if lens.stop_index() != first.stop_index() {
        return Err(differ(
            "the stop index",
            format!("{:?}", first.stop_index()),
            format!("{:?}", lens.stop_index()),
        ));
    }
    if lens.sensor != first.sensor {
        return Err(differ(
            "the sensor",
            format!("{:?}", first.sensor),
            format!("{:?}", lens.sensor),
        ));
    }
    if lens.default_coating != first.default_coating {
        return Err(differ(
            "the default coating",
            format!("{:?}", first.default_coating),
            format!("{:?}", lens.default_coating),
        ));
    }
    for (index, (a, b)) in first.interfaces.iter().zip(&lens.interfaces).enumerate() {
        let field = |name: &str| format!("interface[{index}].{name}");
        if a.radius_mm != b.radius_mm {
            return Err(differ(
                &field("radius_mm"),
                a.radius_mm.to_string(),
                b.radius_mm.to_string(),
            ));
        }
        if (a.n_d, a.v_d, &a.glass, &a.sellmeier) != (b.n_d, b.v_d, &b.glass, &b.sellmeier) {
            return Err(differ(&field("medium"), medium_text(a), medium_text(b)));
        }
        if a.coating != b.coating {
            return Err(differ(
                &field("coating"),
                format!("{:?}", a.coating),
                format!("{:?}", b.coating),
            ));
        }
    }
    Ok(())
}

fn medium_text(interface: &InterfaceSpec) -> String {
    if let Some(glass) = &interface.glass {
        return format!("glass {glass:?}");
    }
    if let Some(terms) = &interface.sellmeier {
        return format!("sellmeier {terms:?}");
    }
    match (interface.n_d, interface.v_d) {
        (None, _) => "air".into(),
        (Some(n), None) => format!("n_d {n}"),
        (Some(n), Some(v)) => format!("n_d {n}, v_d {v}"),
    }
}

/// The first position's interfaces with per-position thicknesses and the largest
/// semi-apertures.
fn merge_interfaces(
    positions: &[(String, LensFile)],
    notes: &mut Vec<String>,
) -> Vec<InterfaceSpec> {
    let mut merged = positions[0].1.interfaces.clone();
    for (index, interface) in merged.iter_mut().enumerate() {
        let thicknesses: BTreeMap<String, f64> = positions
            .iter()
            .map(|(p, lens)| {
                (
                    p.clone(),
                    lens.interfaces[index]
                        .thickness_mm
                        .at(None)
                        .unwrap_or(f64::NAN),
                )
            })
            .collect();
        let first = thicknesses[&positions[0].0];
        interface.thickness_mm = if thicknesses.values().all(|t| *t == first) {
            PerPosition::Fixed(first)
        } else {
            PerPosition::ByPosition(thicknesses)
        };
        let apertures: Vec<(&str, f64)> = positions
            .iter()
            .map(|(p, lens)| (p.as_str(), lens.interfaces[index].semi_aperture_mm))
            .collect();
        let largest = apertures
            .iter()
            .map(|(_, a)| *a)
            .fold(f64::NEG_INFINITY, f64::max);
        if apertures.iter().any(|(_, a)| *a != largest) {
            let listed: Vec<String> = apertures.iter().map(|(p, a)| format!("{p} {a}")).collect();
            notes.push(format!(
                "interface[{index}] semi-aperture differs between positions ({} mm); the largest, {largest} mm, is kept.",
                listed.join(", ")
            ));
        }
        interface.semi_aperture_mm = largest;
    }
    merged
}

/// Stated focal length per position; f-number and field of view where all agree.
fn merge_stated_facts(
    merged: &mut LensFile,
    positions: &[(String, LensFile)],
    notes: &mut Vec<String>,
) {
    let listed = |values: &[Option<f64>]| -> String {
        let entries: Vec<String> = positions
            .iter()
            .zip(values)
            .map(|((p, _), v)| match v {
                Some(v) => format!("{p} {v}"),
                None => format!("{p} not given"),
            })
            .collect();
        entries.join(", ")
    };
    let focal: Vec<Option<f64>> = positions
        .iter()
        .map(|(p, lens)| {
            lens.stated
                .focal_length_mm
                .as_ref()
                .and_then(|f| f.at(Some(p)))
        })
        .collect();
    merged.stated.focal_length_mm = if focal.iter().all(Option::is_some) {
        Some(PerPosition::ByPosition(
            positions
                .iter()
                .zip(&focal)
                .map(|((p, _), f)| (p.clone(), f.unwrap_or_default()))
                .collect(),
        ))
    } else {
        if focal.iter().any(Option::is_some) {
            notes.push(format!(
                "A stated focal length is given for some positions only ({}); none is kept.",
                listed(&focal)
            ));
        }
        None
    };
    let agreed = |values: Vec<Option<f64>>, what: &str, notes: &mut Vec<String>| {
        if values.iter().all(|v| *v == values[0]) {
            values[0]
        } else {
            notes.push(format!(
                "The stated {what} differs between positions ({}); none is kept.",
                listed(&values)
            ));
            None
        }
    };
    merged.stated.f_number = agreed(
        positions.iter().map(|(_, l)| l.stated.f_number).collect(),
        "f-number",
        notes,
    );
    merged.stated.field_of_view_deg = agreed(
        positions
            .iter()
            .map(|(_, l)| l.stated.field_of_view_deg)
            .collect(),
        "field of view",
        notes,
    );
}

/// Sources and attributions that all positions share are kept once; `converted_from`
/// names each position's file; notes gather what the merge had to decide.
fn merge_provenance(
    merged: &mut LensFile,
    positions: &[(String, LensFile)],
    merge_notes: Vec<String>,
) {
    let distinct = |text: fn(&LensFile) -> &str| -> Vec<String> {
        let mut seen: Vec<String> = Vec::new();
        for (_, lens) in positions {
            let t = text(lens).trim();
            if !t.is_empty() && !seen.iter().any(|s| s == t) {
                seen.push(t.to_string());
            }
        }
        seen
    };
    merged.provenance.source = distinct(|l| &l.provenance.source).join("\n");
    merged.provenance.attribution = distinct(|l| &l.provenance.attribution).join("\n");
    merged.provenance.converted_from = positions
        .iter()
        .map(|(p, lens)| format!("{p}: {}", lens.provenance.converted_from))
        .collect::<Vec<_>>()
        .join("; ");
    let mut notes = distinct(|l| &l.provenance.notes);
    notes.extend(merge_notes);
    merged.provenance.notes = notes.join(" ");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::import::interface_table::{prime_lens_file, InterfaceRow};
    use flarefit_schemas::lens::SensorSize;

    /// A three-interface lens whose middle gap is `gap` mm.
    fn position(gap: f64, focal: f64) -> LensFile {
        let row = |radius_mm, thickness_mm, n_d, stop| InterfaceRow {
            radius_mm,
            thickness_mm,
            n_d,
            v_d: 0.0,
            semi_aperture_mm: 10.0,
            stop,
        };
        let rows = [
            row(50.0, 5.0, 1.5, false),
            row(-50.0, gap, 1.0, false),
            row(0.0, 40.0, 1.0, true),
        ];
        let mut lens = prime_lens_file(
            "p",
            SensorSize::default(),
            rows.iter().map(InterfaceRow::to_interface_spec).collect(),
        );
        lens.provenance.source = "made up".into();
        lens.provenance.converted_from = format!("gap-{gap}.tsv");
        lens.stated.focal_length_mm = Some(PerPosition::Fixed(focal));
        lens.stated.f_number = Some(4.0);
        lens
    }

    fn three() -> Vec<(String, LensFile)> {
        vec![
            ("short".into(), position(2.0, 70.0)),
            ("mid".into(), position(6.0, 135.0)),
            ("long".into(), position(9.0, 200.0)),
        ]
    }

    fn check_rejected(positions: Vec<(String, LensFile)>, problem: &str) {
        let error = merge_zoom_positions("z", positions).unwrap_err();
        let text = error.to_string();
        assert!(text.starts_with("zoom lens `z`: "), "{text}");
        assert!(
            text.contains(problem),
            "`{text}` should mention `{problem}`"
        );
    }

    #[test]
    fn folds_thicknesses_and_focal_lengths_per_position() {
        let lens = merge_zoom_positions("z", three()).unwrap();
        assert_eq!(lens.position_names(), ["short", "mid", "long"]);
        assert_eq!(lens.zoom.as_ref().unwrap().default, "mid");
        assert_eq!(lens.interfaces[0].thickness_mm, PerPosition::Fixed(5.0));
        for (p, gap) in [("short", 2.0), ("mid", 6.0), ("long", 9.0)] {
            assert_eq!(lens.interfaces[1].thickness_mm.at(Some(p)), Some(gap));
            assert!(matches!(
                lens.interfaces[1].thickness_mm,
                PerPosition::ByPosition(_)
            ));
        }
        let focal = lens.stated.focal_length_mm.as_ref().unwrap();
        assert_eq!(
            (focal.at(Some("short")), focal.at(Some("long"))),
            (Some(70.0), Some(200.0))
        );
        assert_eq!(lens.stated.f_number, Some(4.0));
        assert_eq!(lens.provenance.source, "made up");
        assert_eq!(
            lens.provenance.converted_from,
            "short: gap-2.tsv; mid: gap-6.tsv; long: gap-9.tsv"
        );
    }

    #[test]
    fn largest_semi_aperture_is_kept_and_noted() {
        let mut positions = three();
        positions[2].1.interfaces[0].semi_aperture_mm = 12.0;
        let lens = merge_zoom_positions("z", positions).unwrap();
        assert_eq!(lens.interfaces[0].semi_aperture_mm, 12.0);
        assert!(lens.provenance.notes.contains("interface[0] semi-aperture differs between positions (short 10, mid 10, long 12 mm)"), "{}", lens.provenance.notes);
    }

    #[test]
    fn positions_that_are_not_one_zoom_are_rejected() {
        let mut p = three();
        p[1].1.interfaces.pop();
        check_rejected(p, "the interface count is 3 at `short` but 2 at `mid`");
        let mut p = three();
        p[2].1.interfaces[1].radius_mm = -51.0;
        check_rejected(
            p,
            "interface[1].radius_mm is -50 at `short` but -51 at `long`",
        );
        let mut p = three();
        p[1].1.interfaces[0].n_d = Some(1.6);
        check_rejected(
            p,
            "interface[0].medium is n_d 1.5 at `short` but n_d 1.6 at `mid`",
        );
        let mut p = three();
        p[1].0 = "short".into();
        check_rejected(p, "position `short` is given twice");
        check_rejected(Vec::new(), "no positions given");
        let mut p = three();
        p[0].1.sensor.width_mm = 24.0;
        check_rejected(p, "the sensor is");
        let zoom = merge_zoom_positions("z", three()).unwrap();
        let mut p = three();
        p[0].1 = zoom;
        check_rejected(p, "is itself a zoom lens");
    }
}
