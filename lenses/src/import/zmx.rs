//! Zemax OpticStudio sequential lens files (`*.zmx`), read.
//!
//! A `.zmx` file is text (UTF-16 LE with a byte-order mark by default, or ASCII; see
//! [`super::text_encoding`]) of one keyword a line. Global keywords come first (`MODE SEQ`,
//! `NAME`, `UNIT`, ...), then one `SURF n` block a surface, numbered 0 (the object) to the
//! image surface, then the multi-configuration editor:
//!
//! ```text
//! SURF 1
//!   TYPE STANDARD
//!   CURV 2.3272050267628577E-2 0 0 0 0 ""
//!   DISZ 9.8
//!   GLAS ___BLANK 1 0 1.691 54.8 0 0 0 0 0 0
//!   DIAM 19.2 1 0 0 1 ""
//! SURF 4
//!   STOP
//! MNUM 3 2
//! THIC 7 1 38.5
//! ```
//!
//! Read: `TYPE STANDARD` (a missing `TYPE` is OpticStudio's default, STANDARD); `CURV`
//! (curvature, 1 / lens unit; > 0: centre of curvature toward the image, as in flarefit);
//! `DISZ` (thickness to the next surface; the last lens surface's is the distance to the
//! image plane); `GLAS` (the medium after the surface: a name of flarefit's glass catalogue,
//! or the model glass `___BLANK` with its n_d and V_d as the 4th and 5th numbers); `DIAM`
//! (the clear semi-diameter); `STOP`; `UNIT` (MM, CM, IN or METER); `MNUM n [current]` and
//! `THIC surface configuration value` operands, which make a zoom of positions `config1` ...
//! `configN` (the default is the current configuration).
//!
//! Refused, naming the line, keyword, value and surface: any surface type but STANDARD
//! (EVENASPH, COORDBRK, PARAXIAL, ...), a non-zero conic `CONI`, a mirror, a curved image
//! surface, a non-sequential file, and configuration operands that change more than
//! thicknesses (`CRVT`, `GLSS`, `CONN`, `PRAM`, `IGNR`). A glass name outside flarefit's
//! catalogue is modelled by the n_d and V_d the file writes beside it, and the provenance
//! notes say so; without them it is refused. Everything else (fields, wavelengths, coatings,
//! tolerances, ...) is not lens geometry and is skipped; so are surface apertures (`CLAP`,
//! `SQAP`, ...): `DIAM` is taken as the clear semi-aperture. The file holds no sensor size:
//! imported lenses sit on a 36 × 24 mm sensor with the default MgF₂ coating.

use flarefit_schemas::lens::glass_catalogue::{find_glass, glass_names};
use flarefit_schemas::lens::lens_validation::validate_lens_file;
use flarefit_schemas::lens::{CoatingChoice, InterfaceSpec, LensFile, PerPosition, SensorSize};

use super::import_error::{violation_to_import_error, ImportError, SourcePlace};
use super::interface_table::{parse_finite_number, prime_lens_file};
use super::tsv::file_name_of;
use super::zoom_merge::merge_zoom_positions;

/// The name OpticStudio gives a model glass (one defined by n_d and V_d).
pub const ZMX_MODEL_GLASS: &str = "___BLANK";
/// The prefix of the zoom position of configuration `n`: `config1`, `config2`, ...
pub const ZMX_POSITION_PREFIX: &str = "config";
/// Configuration operands that change more than a thickness, which this importer refuses.
const REFUSED_OPERANDS: [&str; 5] = ["CRVT", "GLSS", "CONN", "PRAM", "IGNR"];

/// A number as written, with its line.
#[derive(Debug, Clone, Copy)]
struct Placed<T> {
    value: T,
    line: usize,
}

/// The medium after a surface, as its `GLAS` line gives it.
#[derive(Debug, Clone, PartialEq)]
enum ZmxMedium {
    Air,
    Catalogue(String),
    Model { n_d: f64, v_d: f64 },
}

/// One `SURF` block.
#[derive(Debug, Clone)]
struct ZmxSurface {
    line: usize,
    surface_type: Option<Placed<String>>,
    curvature: Option<Placed<f64>>,
    thickness: Option<Placed<Option<f64>>>,
    medium: ZmxMedium,
    semi_diameter: Option<Placed<f64>>,
    stop_line: Option<usize>,
    conic: Option<Placed<f64>>,
}

/// One `THIC surface configuration value` operand.
#[derive(Debug, Clone, Copy)]
struct ThicknessOperand {
    surface: usize,
    configuration: usize,
    value: f64,
    line: usize,
}

/// Everything the parser keeps of a file.
#[derive(Debug, Default)]
struct ZmxContent {
    name: String,
    unit_mm: f64,
    surfaces: Vec<ZmxSurface>,
    configurations: Option<Placed<(usize, usize)>>,
    thickness_operands: Vec<ThicknessOperand>,
    notes: Vec<String>,
}

/// Parses a `.zmx` file held in `source` (already decoded); `file` names it in errors and
/// `name` becomes the lens name. The converted lens is validated; a broken rule points at
/// its surface's `SURF` line.
pub fn parse_zmx_lens(source: &str, file: &str, name: &str) -> Result<LensFile, ImportError> {
    let mut content = read_keywords(source, file)?;
    check_surfaces(&content, file)?;
    let interfaces = interfaces_of(&mut content, file)?;
    let surface_lines: Vec<usize> = content.surfaces[1..].iter().map(|s| s.line).collect();
    let place_of = |i: usize| SourcePlace::Line(surface_lines.get(i).copied().unwrap_or(0));
    let mut lens = prime_lens_file(name, SensorSize::default(), interfaces);
    lens.description = content.name.clone();
    lens.provenance.source = content.name.clone();
    lens.provenance.converted_from =
        format!("{} (Zemax OpticStudio sequential .zmx)", file_name_of(file));
    content.notes.push(
        "The .zmx file holds no sensor size or flarefit coating: the lens sits on a 36 × 24 mm sensor with the default coating."
            .into(),
    );
    lens.provenance.notes = content.notes.join(" ");
    validate_lens_file(&lens)
        .map_err(|violation| violation_to_import_error(file, violation, place_of))?;
    let positions = configuration_thicknesses(&content, file)?;
    if positions.is_empty() {
        return Ok(lens);
    }
    let current = content.configurations.map_or(1, |c| c.value.1);
    let mut primes = Vec::with_capacity(positions.len());
    for (position, thicknesses) in positions {
        let mut prime = lens.clone();
        for (interface, thickness) in prime.interfaces.iter_mut().zip(thicknesses) {
            interface.thickness_mm = PerPosition::Fixed(thickness);
        }
        validate_lens_file(&prime)
            .map_err(|violation| violation_to_import_error(file, violation, place_of))?;
        primes.push((position, prime));
    }
    let mut zoom = merge_zoom_positions(name, primes)?;
    if let Some(positions) = zoom.zoom.as_mut() {
        positions.default = format!("{ZMX_POSITION_PREFIX}{current}");
    }
    validate_lens_file(&zoom)
        .map_err(|violation| violation_to_import_error(file, violation, place_of))?;
    Ok(zoom)
}

/// Reads every line into [`ZmxContent`], checking each value it keeps.
fn read_keywords(source: &str, file: &str) -> Result<ZmxContent, ImportError> {
    let mut content = ZmxContent {
        unit_mm: 1.0,
        ..ZmxContent::default()
    };
    for (line_index, text) in source.lines().enumerate() {
        let line = line_index + 1;
        let place = SourcePlace::Line(line);
        let tokens: Vec<&str> = text.split_whitespace().collect();
        let Some(&keyword) = tokens.first() else {
            continue;
        };
        let value = tokens.get(1).copied().unwrap_or("");
        let field_error =
            |problem: String| ImportError::field(file, place, keyword, value, problem);
        let number = |index: usize| -> Result<f64, ImportError> {
            let text = tokens.get(index).copied().unwrap_or("");
            parse_finite_number(text).ok_or_else(|| {
                ImportError::field(file, place, keyword, text, "is not a finite number")
            })
        };
        let count = |index: usize| -> Result<usize, ImportError> {
            let text = tokens.get(index).copied().unwrap_or("");
            text.parse::<usize>().map_err(|_| {
                ImportError::field(file, place, keyword, text, "is not a whole number ≥ 0")
            })
        };
        match keyword {
            "MODE" if value != "SEQ" => {
                return Err(field_error(
                    "only sequential files (MODE SEQ) describe a lens this importer reads".into(),
                ))
            }
            "NAME" => content.name = text.trim_start()[4..].trim().to_string(),
            "UNIT" => {
                content.unit_mm = match value {
                    "MM" => 1.0,
                    "CM" => 10.0,
                    "IN" => 25.4,
                    "METER" | "M" => 1000.0,
                    _ => {
                        return Err(field_error(
                            "unknown lens unit; MM, CM, IN or METER".into(),
                        ))
                    }
                }
            }
            "SURF" => {
                let number = count(1)?;
                if number != content.surfaces.len() {
                    return Err(field_error(format!(
                        "surfaces are numbered in order from 0; surface {} was expected",
                        content.surfaces.len()
                    )));
                }
                content.surfaces.push(ZmxSurface {
                    line,
                    surface_type: None,
                    curvature: None,
                    thickness: None,
                    medium: ZmxMedium::Air,
                    semi_diameter: None,
                    stop_line: None,
                    conic: None,
                });
            }
            "TYPE" | "CURV" | "DISZ" | "GLAS" | "DIAM" | "STOP" | "CONI" => {
                let unit_mm = content.unit_mm;
                let surface_count = content.surfaces.len();
                let Some(surface) = content.surfaces.last_mut() else {
                    return Err(field_error("appears before the first SURF".into()));
                };
                match keyword {
                    "TYPE" => {
                        surface.surface_type = Some(Placed {
                            value: value.to_string(),
                            line,
                        })
                    }
                    "CURV" => {
                        surface.curvature = Some(Placed {
                            value: number(1)? / unit_mm,
                            line,
                        })
                    }
                    "DISZ" => {
                        let value = if value.eq_ignore_ascii_case("INFINITY") {
                            None
                        } else {
                            Some(number(1)? * unit_mm)
                        };
                        surface.thickness = Some(Placed { value, line });
                    }
                    "DIAM" => {
                        surface.semi_diameter = Some(Placed {
                            value: number(1)? * unit_mm,
                            line,
                        })
                    }
                    "CONI" => surface.conic = Some(Placed { value: number(1)?, line }),
                    "STOP" => surface.stop_line = Some(line),
                    _ => {
                        surface.medium = medium_of_glass_line(
                            &tokens,
                            file,
                            line,
                            surface_count - 1,
                            &mut content.notes,
                        )?
                    }
                }
            }
            "MNUM" => {
                let total = count(1)?;
                let current = if tokens.len() > 2 { count(2)? } else { 1 };
                if total == 0 || current == 0 || current > total {
                    return Err(field_error(format!(
                        "needs 1 or more configurations and a current one among them; the current is {current} of {total}"
                    )));
                }
                content.configurations = Some(Placed {
                    value: (total, current),
                    line,
                });
            }
            "THIC" => content.thickness_operands.push(ThicknessOperand {
                surface: count(1)?,
                configuration: count(2)?,
                value: number(3)? * content.unit_mm,
                line,
            }),
            _ if REFUSED_OPERANDS.contains(&keyword) => {
                return Err(field_error(format!(
                    "the configuration operand {keyword} changes more than a thickness between configurations; only THIC operands are imported"
                )))
            }
            _ => {}
        }
    }
    Ok(content)
}

/// The medium of a `GLAS` line of surface `surface`.
fn medium_of_glass_line(
    tokens: &[&str],
    file: &str,
    line: usize,
    surface: usize,
    notes: &mut Vec<String>,
) -> Result<ZmxMedium, ImportError> {
    let place = SourcePlace::Line(line);
    let name = tokens.get(1).copied().unwrap_or("");
    let model_numbers = || -> Result<(f64, f64), ImportError> {
        let n_d = tokens.get(4).and_then(|t| parse_finite_number(t));
        let v_d = tokens.get(5).and_then(|t| parse_finite_number(t));
        match (n_d, v_d) {
            (Some(n_d), Some(v_d)) if n_d >= 1.0 && v_d >= 0.0 => Ok((n_d, v_d)),
            _ => Err(ImportError::field(
                file,
                place,
                "GLAS",
                tokens[1..].join(" "),
                format!(
                    "surface {surface}: a glass needs n_d ≥ 1 and V_d ≥ 0 as its 4th and 5th numbers, or a name of flarefit's catalogue ({})",
                    glass_names().join(", ")
                ),
            )),
        }
    };
    if name.eq_ignore_ascii_case("MIRROR") {
        return Err(ImportError::field(
            file,
            place,
            "GLAS",
            name,
            format!("surface {surface} is a mirror; only refracting lenses are imported"),
        ));
    }
    if name == ZMX_MODEL_GLASS {
        let (n_d, v_d) = model_numbers()?;
        return Ok(ZmxMedium::Model { n_d, v_d });
    }
    if let Some(glass) = find_glass(name) {
        return Ok(ZmxMedium::Catalogue(glass.name.to_string()));
    }
    let (n_d, v_d) = model_numbers()?;
    notes.push(format!(
        "Surface {surface}: glass `{name}` is not in flarefit's catalogue; it is modelled by the n_d = {n_d}, V_d = {v_d} written beside it (line {line})."
    ));
    Ok(ZmxMedium::Model { n_d, v_d })
}

/// The medium as a `GLAS` value: the glass name, or `___BLANK n_d V_d`.
fn medium_text(medium: &ZmxMedium) -> String {
    match medium {
        ZmxMedium::Air => "air".into(),
        ZmxMedium::Catalogue(name) => name.clone(),
        ZmxMedium::Model { n_d, v_d } => format!("{ZMX_MODEL_GLASS} {n_d} {v_d}"),
    }
}

/// Surface types, conics, the object and image surfaces and the one stop.
fn check_surfaces(content: &ZmxContent, file: &str) -> Result<(), ImportError> {
    let surfaces = &content.surfaces;
    if surfaces.len() < 3 {
        return Err(ImportError::file(
            file,
            format!(
                "{} SURF blocks; a lens needs the object surface 0, one or more lens surfaces and the image surface",
                surfaces.len()
            ),
        ));
    }
    for (number, surface) in surfaces.iter().enumerate() {
        if let Some(kind) = &surface.surface_type {
            if kind.value != "STANDARD" {
                return Err(ImportError::field(
                    file,
                    SourcePlace::Line(kind.line),
                    "TYPE",
                    &kind.value,
                    format!(
                        "surface {number} is of type {}; only STANDARD (spherical or flat) surfaces are imported",
                        kind.value
                    ),
                ));
            }
        }
        if let Some(conic) = surface.conic.filter(|c| c.value != 0.0) {
            return Err(ImportError::field(
                file,
                SourcePlace::Line(conic.line),
                "CONI",
                conic.value,
                format!("surface {number} is a conic; only spheres (CONI 0) are imported"),
            ));
        }
    }
    let image_number = surfaces.len() - 1;
    let image = &surfaces[image_number];
    if let Some(curvature) = image.curvature.filter(|c| c.value != 0.0) {
        return Err(ImportError::field(
            file,
            SourcePlace::Line(curvature.line),
            "CURV",
            curvature.value,
            format!("the image surface {image_number} is curved; flarefit's sensor is flat"),
        ));
    }
    for (number, surface) in [(0, &surfaces[0]), (image_number, image)] {
        if let Some(line) = surface.stop_line {
            return Err(ImportError::field(
                file,
                SourcePlace::Line(line),
                "STOP",
                number,
                "the stop must be a lens surface, not the object or image surface",
            ));
        }
    }
    if surfaces[0].medium != ZmxMedium::Air {
        return Err(ImportError::field(
            file,
            SourcePlace::Line(surfaces[0].line),
            "GLAS",
            medium_text(&surfaces[0].medium),
            "the object space must be air",
        ));
    }
    let stops: Vec<usize> = surfaces.iter().filter_map(|s| s.stop_line).collect();
    match stops.as_slice() {
        [] => Err(ImportError::file(
            file,
            "no surface has STOP, the aperture stop",
        )),
        [_] => Ok(()),
        [first, second, ..] => Err(ImportError::field(
            file,
            SourcePlace::Line(*second),
            "STOP",
            "",
            format!(
                "lines {first} and {second} both mark the aperture stop; a lens has exactly one"
            ),
        )),
    }
}

/// The interfaces of lens surfaces 1 .. image − 1.
fn interfaces_of(content: &mut ZmxContent, file: &str) -> Result<Vec<InterfaceSpec>, ImportError> {
    let surfaces = &content.surfaces;
    if let Some(distance) = surfaces[0].thickness.and_then(|t| t.value) {
        content.notes.push(format!(
            "The object sits {distance} mm in front of the first surface in the source; flarefit's lights are at infinity, so it is not used."
        ));
    }
    let image_number = surfaces.len() - 1;
    let mut interfaces = Vec::with_capacity(image_number - 1);
    for (number, surface) in surfaces.iter().enumerate().take(image_number).skip(1) {
        let missing = |keyword: &str| {
            ImportError::field(
                file,
                SourcePlace::Line(surface.line),
                keyword,
                "",
                format!("surface {number} has no {keyword} line"),
            )
        };
        let thickness = surface.thickness.ok_or_else(|| missing("DISZ"))?;
        let thickness_mm = thickness.value.ok_or_else(|| {
            ImportError::field(
                file,
                SourcePlace::Line(thickness.line),
                "DISZ",
                "INFINITY",
                format!(
                    "surface {number} is a lens surface; only the object distance may be infinite"
                ),
            )
        })?;
        let semi_aperture_mm = surface.semi_diameter.ok_or_else(|| missing("DIAM"))?.value;
        let curvature = surface.curvature.map_or(0.0, |c| c.value);
        let (n_d, v_d, glass) = match &surface.medium {
            ZmxMedium::Air => (None, None, None),
            ZmxMedium::Catalogue(name) => (None, None, Some(name.clone())),
            ZmxMedium::Model { n_d, v_d } => {
                if *n_d == 1.0 {
                    (None, None, None)
                } else {
                    (Some(*n_d), (*v_d != 0.0).then_some(*v_d), None)
                }
            }
        };
        interfaces.push(InterfaceSpec {
            radius_mm: radius_of_curvature(curvature),
            thickness_mm: PerPosition::Fixed(thickness_mm),
            semi_aperture_mm,
            n_d,
            v_d,
            glass,
            sellmeier: None,
            stop: surface.stop_line.is_some(),
            coating: CoatingChoice::Unspecified,
        });
    }
    Ok(interfaces)
}

/// The radius of curvature 1 / `curvature` (0 for a flat surface), mm, as the shortest
/// decimal whose reciprocal is `curvature` exactly, so that a radius written as its
/// curvature reads back as the same number.
pub fn radius_of_curvature(curvature: f64) -> f64 {
    if curvature == 0.0 {
        return 0.0;
    }
    let exact = 1.0 / curvature;
    (1..=17)
        .filter_map(|digits| format!("{exact:.*e}", digits - 1).parse::<f64>().ok())
        .find(|candidate| 1.0 / candidate == curvature)
        .unwrap_or(exact)
}

/// The per-configuration thicknesses of the lens surfaces, one entry per configuration
/// named `config1` ...; empty when the file has no `THIC` operand on a lens surface.
fn configuration_thicknesses(
    content: &ZmxContent,
    file: &str,
) -> Result<Vec<(String, Vec<f64>)>, ImportError> {
    let image_number = content.surfaces.len() - 1;
    let total = content.configurations.map_or(1, |c| c.value.0);
    for operand in &content.thickness_operands {
        let place = SourcePlace::Line(operand.line);
        if operand.surface > image_number {
            return Err(ImportError::field(
                file,
                place,
                "THIC",
                operand.surface,
                format!(
                    "names surface {}, but the image is surface {image_number}",
                    operand.surface
                ),
            ));
        }
        if operand.configuration == 0 || operand.configuration > total {
            return Err(ImportError::field(
                file,
                place,
                "THIC",
                operand.configuration,
                format!(
                    "names configuration {}, but MNUM gives {total}",
                    operand.configuration
                ),
            ));
        }
    }
    let lens_operands: Vec<&ThicknessOperand> = content
        .thickness_operands
        .iter()
        .filter(|o| (1..image_number).contains(&o.surface))
        .collect();
    if lens_operands.is_empty() {
        return Ok(Vec::new());
    }
    let base: Vec<f64> = content.surfaces[1..image_number]
        .iter()
        .map(|s| s.thickness.and_then(|t| t.value).unwrap_or(0.0))
        .collect();
    let mut positions = Vec::with_capacity(total);
    for configuration in 1..=total {
        let mut thicknesses = base.clone();
        for operand in lens_operands
            .iter()
            .filter(|o| o.configuration == configuration)
        {
            thicknesses[operand.surface - 1] = operand.value;
        }
        positions.push((format!("{ZMX_POSITION_PREFIX}{configuration}"), thicknesses));
    }
    Ok(positions)
}
