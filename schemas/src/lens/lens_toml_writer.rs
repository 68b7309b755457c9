//! Writes a [`LensFile`] as the TOML a person would write: one `[[interface]]` block per
//! interface, numbers in their shortest exact form, so that reading it back gives the same
//! values bit for bit.

use std::fmt::Write;

use super::lens_file::{CoatingChoice, CoatingKeyword, InterfaceSpec, LensFile, PerPosition};

/// A TOML string literal with escapes.
fn quoted(text: &str) -> String {
    toml::Value::String(text.to_string()).to_string()
}

/// A float in the shortest form that reads back to the same f64 (always with a `.` or `e`).
fn number(value: f64) -> String {
    if value.is_nan() {
        "nan".to_string()
    } else if value.is_infinite() {
        if value > 0.0 { "inf" } else { "-inf" }.to_string()
    } else {
        format!("{value:?}")
    }
}

fn per_position(value: &PerPosition) -> String {
    match value {
        PerPosition::Fixed(v) => number(*v),
        PerPosition::ByPosition(values) => {
            let entries: Vec<String> = values
                .iter()
                .map(|(k, v)| format!("{} = {}", bare_or_quoted_key(k), number(*v)))
                .collect();
            format!("{{ {} }}", entries.join(", "))
        }
    }
}

fn bare_or_quoted_key(key: &str) -> String {
    if !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
    {
        key.to_string()
    } else {
        quoted(key)
    }
}

fn write_interface(out: &mut String, index: usize, interface: &InterfaceSpec) {
    let _ = writeln!(
        out,
        "\n[[interface]] # {index}{}",
        if interface.stop {
            ": aperture stop"
        } else {
            ""
        }
    );
    let _ = writeln!(out, "radius_mm = {}", number(interface.radius_mm));
    let _ = writeln!(
        out,
        "thickness_mm = {}",
        per_position(&interface.thickness_mm)
    );
    let _ = writeln!(
        out,
        "semi_aperture_mm = {}",
        number(interface.semi_aperture_mm)
    );
    if let Some(n_d) = interface.n_d {
        let _ = writeln!(out, "n_d = {}", number(n_d));
    }
    if let Some(v_d) = interface.v_d {
        let _ = writeln!(out, "v_d = {}", number(v_d));
    }
    if let Some(glass) = &interface.glass {
        let _ = writeln!(out, "glass = {}", quoted(glass));
    }
    if let Some(terms) = &interface.sellmeier {
        let list = |values: &[f64; 3]| values.map(number).join(", ");
        let _ = writeln!(
            out,
            "sellmeier = {{ b = [{}], c_um2 = [{}] }}",
            list(&terms.b),
            list(&terms.c_um2)
        );
    }
    if interface.stop {
        let _ = writeln!(out, "stop = true");
    }
    match interface.coating {
        CoatingChoice::Unspecified => {}
        CoatingChoice::Keyword(CoatingKeyword::Default) => {
            let _ = writeln!(out, "coating = \"default\"");
        }
        CoatingChoice::Keyword(CoatingKeyword::None) => {
            let _ = writeln!(out, "coating = \"none\"");
        }
        CoatingChoice::Film(film) => {
            let _ = writeln!(
                out,
                "coating = {{ wavelength_nm = {}, index = {} }}",
                number(film.wavelength_nm),
                number(film.index)
            );
        }
    }
}

/// Renders `lens` as TOML. `header_comment` lines are written first as `#` comments.
pub fn lens_file_to_toml(lens: &LensFile, header_comment: &[&str]) -> String {
    let mut out = String::new();
    for line in header_comment {
        let _ = writeln!(out, "# {line}");
    }
    let _ = writeln!(out, "format = {}", quoted(&lens.format));
    let _ = writeln!(out, "format_version = {}", lens.format_version);
    let _ = writeln!(out, "name = {}", quoted(&lens.name));
    if !lens.description.is_empty() {
        let _ = writeln!(out, "description = {}", quoted(&lens.description));
    }
    let _ = writeln!(out, "\n[provenance]");
    let _ = writeln!(out, "source = {}", quoted(&lens.provenance.source));
    for (key, value) in [
        ("converted_from", &lens.provenance.converted_from),
        ("attribution", &lens.provenance.attribution),
        ("notes", &lens.provenance.notes),
    ] {
        if !value.is_empty() {
            let _ = writeln!(out, "{key} = {}", quoted(value));
        }
    }
    let stated = &lens.stated;
    if stated.focal_length_mm.is_some()
        || stated.f_number.is_some()
        || stated.field_of_view_deg.is_some()
    {
        let _ = writeln!(out, "\n[stated]");
        if let Some(efl) = &stated.focal_length_mm {
            let _ = writeln!(out, "focal_length_mm = {}", per_position(efl));
        }
        if let Some(f) = stated.f_number {
            let _ = writeln!(out, "f_number = {}", number(f));
        }
        if let Some(fov) = stated.field_of_view_deg {
            let _ = writeln!(out, "field_of_view_deg = {}", number(fov));
        }
    }
    let _ = writeln!(out, "\n[sensor]");
    let _ = writeln!(out, "width_mm = {}", number(lens.sensor.width_mm));
    let _ = writeln!(out, "height_mm = {}", number(lens.sensor.height_mm));
    if let Some(zoom) = &lens.zoom {
        let names: Vec<String> = zoom.positions.iter().map(|p| quoted(p)).collect();
        let _ = writeln!(out, "\n[zoom]");
        let _ = writeln!(out, "positions = [{}]", names.join(", "));
        let _ = writeln!(out, "default = {}", quoted(&zoom.default));
    }
    let _ = writeln!(out, "\n[default_coating]");
    let _ = writeln!(
        out,
        "wavelength_nm = {}",
        number(lens.default_coating.wavelength_nm)
    );
    let _ = writeln!(out, "index = {}", number(lens.default_coating.index));
    for (index, interface) in lens.interfaces.iter().enumerate() {
        write_interface(&mut out, index, interface);
    }
    out
}
