//! The rules a lens file must satisfy before anything traces it.
//!
//! Every rule returns the first violation it finds, naming the field path and the value;
//! [`super::parse_lens_file`] locates the path in the source to add the line.

use super::glass_catalogue::{
    cauchy_index, find_glass, glass_names, sellmeier_index, WAVELENGTH_D_NM,
};
use super::lens_file::{
    CoatingChoice, InterfaceSpec, LensFile, PerPosition, LENS_FORMAT_NAME, LENS_FORMAT_VERSION,
};
use crate::error_text::echo_value;
use crate::file_name_rule::check_name_for_file;
use crate::input_limits::{
    COATING_INDEX_RANGE, COATING_WAVELENGTH_RANGE_NM, MAX_ABBE_NUMBER, MAX_ABS_RADIUS_MM,
    MAX_INTERFACES, MAX_REFRACTIVE_INDEX, MAX_THICKNESS_MM, MAX_ZOOM_POSITIONS,
    SEMI_APERTURE_RANGE_MM, SENSOR_SIZE_RANGE_MM,
};
use crate::rule_violation::RuleViolation;
use crate::validated_toml::{require_finite, require_positive};

/// The wavelengths over which indices must stay ≥ 1, nm (the visible range).
const VISIBLE_RANGE_NM: [f64; 2] = [380.0, 780.0];

/// Checks every rule; returns the first violation.
pub fn validate_lens_file(lens: &LensFile) -> Result<(), RuleViolation> {
    validate_header(lens)?;
    validate_zoom(lens)?;
    validate_stop_count(lens)?;
    for (index, interface) in lens.interfaces.iter().enumerate() {
        validate_interface(lens, index, interface)?;
    }
    validate_axial_order(lens)?;
    Ok(())
}

fn validate_header(lens: &LensFile) -> Result<(), RuleViolation> {
    if lens.format != LENS_FORMAT_NAME {
        return Err(RuleViolation::new(
            "format",
            format!("{:?}", lens.format),
            format!("must be \"{LENS_FORMAT_NAME}\""),
        ));
    }
    if lens.format_version != LENS_FORMAT_VERSION {
        return Err(RuleViolation::new(
            "format_version",
            lens.format_version,
            format!("this flarefit reads lens format version {LENS_FORMAT_VERSION}"),
        ));
    }
    if let Err(problem) = check_name_for_file(&lens.name) {
        return Err(RuleViolation::new(
            "name",
            format!("{:?}", lens.name),
            format!("a lens name {problem}"),
        ));
    }
    require_within(
        "sensor.width_mm",
        lens.sensor.width_mm,
        SENSOR_SIZE_RANGE_MM,
    )?;
    require_within(
        "sensor.height_mm",
        lens.sensor.height_mm,
        SENSOR_SIZE_RANGE_MM,
    )?;
    require_within(
        "default_coating.wavelength_nm",
        lens.default_coating.wavelength_nm,
        COATING_WAVELENGTH_RANGE_NM,
    )?;
    require_within(
        "default_coating.index",
        lens.default_coating.index,
        COATING_INDEX_RANGE,
    )?;
    if let Some(f_number) = lens.stated.f_number {
        require_positive("stated.f_number", f_number)?;
    }
    if let Some(fov) = lens.stated.field_of_view_deg {
        require_positive("stated.field_of_view_deg", fov)?;
    }
    if let Some(efl) = &lens.stated.focal_length_mm {
        validate_per_position(lens, "stated.focal_length_mm", efl)?;
    }
    if lens.interfaces.is_empty() {
        return Err(RuleViolation::new(
            "interface",
            "[]",
            "a lens needs at least one interface",
        ));
    }
    if lens.interfaces.len() > MAX_INTERFACES {
        return Err(RuleViolation::new(
            format!("interface[{MAX_INTERFACES}]"),
            format!("({} interfaces)", lens.interfaces.len()),
            format!("a lens has at most {MAX_INTERFACES} interfaces"),
        ));
    }
    Ok(())
}

/// `Err` unless `value` is finite and within `[range[0], range[1]]`.
fn require_within(field: &str, value: f64, range: [f64; 2]) -> Result<(), RuleViolation> {
    require_finite(field, value)?;
    if (range[0]..=range[1]).contains(&value) {
        Ok(())
    } else {
        Err(RuleViolation::new(
            field,
            echo_value(&value.to_string()),
            format!("must be between {:e} and {:e}", range[0], range[1]),
        ))
    }
}

fn validate_zoom(lens: &LensFile) -> Result<(), RuleViolation> {
    let Some(zoom) = &lens.zoom else {
        return Ok(());
    };
    if zoom.positions.is_empty() {
        return Err(RuleViolation::new(
            "zoom.positions",
            "[]",
            "a zoom lens needs at least one position",
        ));
    }
    if zoom.positions.len() > MAX_ZOOM_POSITIONS {
        return Err(RuleViolation::new(
            format!("zoom.positions[{MAX_ZOOM_POSITIONS}]"),
            format!("({} positions)", zoom.positions.len()),
            format!("a zoom lens has at most {MAX_ZOOM_POSITIONS} positions"),
        ));
    }
    for (i, name) in zoom.positions.iter().enumerate() {
        let field = format!("zoom.positions[{i}]");
        if name.contains(char::is_whitespace) || check_name_for_file(name).is_err() {
            return Err(RuleViolation::new(
                field,
                format!("{name:?}"),
                "position names are single words without '@', '/', '\\' or a leading '.' (they become parts of file names)",
            ));
        }
        if zoom.positions[..i].contains(name) {
            return Err(RuleViolation::new(
                field,
                format!("{name:?}"),
                "duplicate position name",
            ));
        }
    }
    if !zoom.positions.contains(&zoom.default) {
        return Err(RuleViolation::new(
            "zoom.default",
            format!("{:?}", zoom.default),
            format!("is not one of the positions {:?}", zoom.positions),
        ));
    }
    Ok(())
}

fn validate_stop_count(lens: &LensFile) -> Result<(), RuleViolation> {
    let stops: Vec<usize> = lens
        .interfaces
        .iter()
        .enumerate()
        .filter(|(_, i)| i.stop)
        .map(|(i, _)| i)
        .collect();
    match stops.as_slice() {
        [_] => Ok(()),
        [] => Err(RuleViolation::new(
            "interface",
            "(no stop)",
            "exactly one interface must have `stop = true`; none has",
        )),
        [_, second, ..] => Err(RuleViolation::new(
            format!("interface[{second}].stop"),
            true,
            format!("exactly one interface must have `stop = true`; interfaces {stops:?} do"),
        )),
    }
}

/// Checks a per-position number: finite, and given for exactly the lens's positions.
fn validate_per_position(
    lens: &LensFile,
    field: &str,
    value: &PerPosition,
) -> Result<(), RuleViolation> {
    match value {
        PerPosition::Fixed(v) => require_finite(field, *v),
        PerPosition::ByPosition(values) => {
            let positions = lens.position_names();
            if positions.is_empty() {
                return Err(RuleViolation::new(
                    field,
                    "{...}",
                    "per-position values need a [zoom] table with positions",
                ));
            }
            for (name, v) in values {
                let sub = format!("{field}.{name}");
                if !positions.contains(&name.as_str()) {
                    return Err(RuleViolation::new(
                        sub,
                        v,
                        format!("`{name}` is not a zoom position (positions: {positions:?})"),
                    ));
                }
                require_finite(&sub, *v)?;
            }
            for name in positions {
                if !values.contains_key(name) {
                    return Err(RuleViolation::new(
                        field,
                        "{...}",
                        format!("missing a value for zoom position `{name}`"),
                    ));
                }
            }
            Ok(())
        }
    }
}

fn validate_interface(
    lens: &LensFile,
    index: usize,
    interface: &InterfaceSpec,
) -> Result<(), RuleViolation> {
    let field = |name: &str| format!("interface[{index}].{name}");
    require_within(
        &field("radius_mm"),
        interface.radius_mm,
        [-MAX_ABS_RADIUS_MM, MAX_ABS_RADIUS_MM],
    )?;
    validate_per_position(lens, &field("thickness_mm"), &interface.thickness_mm)?;
    require_positive(&field("semi_aperture_mm"), interface.semi_aperture_mm)?;
    require_within(
        &field("semi_aperture_mm"),
        interface.semi_aperture_mm,
        SEMI_APERTURE_RANGE_MM,
    )?;
    if interface.radius_mm != 0.0 && interface.semi_aperture_mm > interface.radius_mm.abs() {
        return Err(RuleViolation::new(
            field("semi_aperture_mm"),
            interface.semi_aperture_mm,
            format!(
                "is larger than |radius_mm| = {}: the surface cannot be that wide",
                interface.radius_mm.abs()
            ),
        ));
    }
    validate_medium(index, interface)?;
    if let CoatingChoice::Film(film) = interface.coating {
        require_within(
            &field("coating.wavelength_nm"),
            film.wavelength_nm,
            COATING_WAVELENGTH_RANGE_NM,
        )?;
        require_within(&field("coating.index"), film.index, COATING_INDEX_RANGE)?;
    }
    Ok(())
}

fn validate_medium(index: usize, interface: &InterfaceSpec) -> Result<(), RuleViolation> {
    let field = |name: &str| format!("interface[{index}].{name}");
    let given = [
        interface.n_d.is_some(),
        interface.glass.is_some(),
        interface.sellmeier.is_some(),
    ];
    if given.iter().filter(|g| **g).count() > 1 {
        return Err(RuleViolation::new(
            field("glass"),
            "",
            "give the medium once: n_d/v_d, glass or sellmeier",
        ));
    }
    if interface.v_d.is_some() && interface.n_d.is_none() {
        return Err(RuleViolation::new(
            field("v_d"),
            interface.v_d.unwrap_or_default(),
            "v_d needs n_d",
        ));
    }
    if let Some(n_d) = interface.n_d {
        require_finite(&field("n_d"), n_d)?;
        let v_d = interface.v_d.unwrap_or(0.0);
        require_finite(&field("v_d"), v_d)?;
        if v_d < 0.0 {
            return Err(RuleViolation::new(
                field("v_d"),
                v_d,
                "must be ≥ 0 (0 = no dispersion)",
            ));
        }
        if n_d < 1.0 {
            return Err(RuleViolation::new(
                field("n_d"),
                n_d,
                "refractive index must be ≥ 1",
            ));
        }
        require_within(&field("n_d"), n_d, [1.0, MAX_REFRACTIVE_INDEX])?;
        require_within(&field("v_d"), v_d, [0.0, MAX_ABBE_NUMBER])?;
        require_index_at_least_one(&field("n_d"), n_d, |l| cauchy_index(n_d, v_d, l))?;
    }
    if let Some(name) = &interface.glass {
        let Some(glass) = find_glass(name) else {
            return Err(RuleViolation::new(
                field("glass"),
                format!("{name:?}"),
                format!("unknown glass; the catalogue has {:?}", glass_names()),
            ));
        };
        require_index_at_least_one(
            &field("glass"),
            sellmeier_index(&glass.sellmeier, WAVELENGTH_D_NM),
            |l| sellmeier_index(&glass.sellmeier, l),
        )?;
    }
    if let Some(terms) = &interface.sellmeier {
        for (i, v) in terms.b.iter().chain(terms.c_um2.iter()).enumerate() {
            require_finite(&format!("interface[{index}].sellmeier[{i}]"), *v)?;
        }
        require_index_at_least_one(
            &field("sellmeier"),
            sellmeier_index(terms, WAVELENGTH_D_NM),
            |l| sellmeier_index(terms, l),
        )?;
    }
    Ok(())
}

/// A medium's index must be ≥ 1 across the visible range.
fn require_index_at_least_one(
    field: &str,
    n_d: f64,
    index_at: impl Fn(f64) -> f64,
) -> Result<(), RuleViolation> {
    for wavelength in [VISIBLE_RANGE_NM[0], WAVELENGTH_D_NM, VISIBLE_RANGE_NM[1]] {
        let n = index_at(wavelength);
        if !(n.is_finite() && n >= 1.0) {
            return Err(RuleViolation::new(
                field,
                n_d,
                format!("refractive index must be ≥ 1 over the visible range; it is {n:.5} at {wavelength} nm"),
            ));
        }
    }
    Ok(())
}

/// Vertices must not cross on the axis: every thickness in [0, [`MAX_THICKNESS_MM`]] at
/// every zoom position.
fn validate_axial_order(lens: &LensFile) -> Result<(), RuleViolation> {
    for (index, interface) in lens.interfaces.iter().enumerate() {
        for (position, thickness) in interface.thickness_mm.values() {
            if thickness < 0.0 {
                let field = match position {
                    Some(p) => format!("interface[{index}].thickness_mm.{p}"),
                    None => format!("interface[{index}].thickness_mm"),
                };
                return Err(RuleViolation::new(
                    field,
                    thickness,
                    "negative axial gap: the next surface would cross this one on the axis",
                ));
            }
            if thickness > MAX_THICKNESS_MM {
                let field = match position {
                    Some(p) => format!("interface[{index}].thickness_mm.{p}"),
                    None => format!("interface[{index}].thickness_mm"),
                };
                return Err(RuleViolation::new(
                    field,
                    echo_value(&thickness.to_string()),
                    format!("must be at most {MAX_THICKNESS_MM:e} mm"),
                ));
            }
        }
    }
    Ok(())
}
