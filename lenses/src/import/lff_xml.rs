//! The XML optical systems of the LensFlareFramework (the public reference implementation of
//! the lens-flare papers this project follows), as in
//! `lenses/reference/lensflareframework/*.xml`.
//!
//! ```xml
//! <opticalSystem>
//!     <fnumber>16.0</fnumber> <effectiveFocalLength>100</effectiveFocalLength>
//!     <fieldOfView>60</fieldOfView> <filmWidth>53</filmWidth> <filmHeight>40.2</filmHeight>
//!     <heightMultiplier>0.5</heightMultiplier>
//!     <elements>
//!         <element> <type>lensSpherical</type> <height>29.0</height> <thickness>7.7</thickness>
//!             <radius>30.81</radius> <refractiveIndex>1.652</refractiveIndex>
//!             <abbeNumber>58.57</abbeNumber> <coatingLambda>620</coatingLambda>
//!             <coatingIor>1.38</coatingIor> </element>
//!         ... <element> <type>apertureStop</type> ... </element> ...
//!         <element> <type>sensor</type> ... </element>
//!     </elements>
//! </opticalSystem>
//! ```
//!
//! How the fields are read (lengths in mm, front to sensor):
//! - `height` is the clear aperture DIAMETER: the semi-aperture is `height` ×
//!   `heightMultiplier` for `lensSpherical` elements and `height` × 0.5 for the
//!   `apertureStop`, as the framework reads them. A missing `heightMultiplier` is taken as
//!   0.5, since `height` is a diameter (the framework's own reader would use 1).
//! - `refractiveIndex`, `abbeNumber`: n_d and V_d of the medium after the interface; an index
//!   of 1 is air (written as no `n_d`, its Abbe number dropped); an Abbe number of 0 is
//!   "no dispersion".
//! - `coatingLambda`, `coatingIor`: a quarter-wave single film. A wavelength of 0 means a film
//!   of zero thickness (the framework computes the thickness as λ/4/n), that is uncoated.
//!   Only air–glass interfaces carry coatings in flarefit (DESIGN.md, "Glass and coatings"): the most common
//!   coating of the air–glass interfaces becomes the file's `default_coating`, and the
//!   air–glass interfaces that differ get their own `coating`. Coatings given on glass–glass
//!   interfaces and on the stop are not carried (a note in the provenance says so).
//! - The last element must be the `sensor`; it is not an interface. The `thickness` of the
//!   element before it is the distance to the sensor plane.
//! - `fnumber`, `effectiveFocalLength`, `fieldOfView` become stated facts (never trusted);
//!   `filmWidth` × `filmHeight` the sensor (36 × 24 mm when absent). `name`, `mask` and
//!   `maskFT` are not read.
//!
//! Errors name the 0-based `<element>` index; element *i* is interface *i* of the lens.

use std::collections::BTreeMap;
use std::fmt::Write;

use flarefit_schemas::lens::lens_validation::validate_lens_file;
use flarefit_schemas::lens::{
    CoatingChoice, CoatingFilm, CoatingKeyword, LensFile, PerPosition, SensorSize,
};

use super::import_error::{violation_to_import_error, ImportError, SourcePlace};
use super::interface_table::{
    export_position, parse_finite_number, prime_lens_file, rows_of_lens, InterfaceRow,
};
use super::tsv::file_name_of;

/// `heightMultiplier` when the file does not give one.
const DEFAULT_HEIGHT_MULTIPLIER: f64 = 0.5;
/// The Abbe number the framework's files give air; written for air so that its Cauchy law
/// (which divides by the Abbe number) stays finite.
const AIR_ABBE_NUMBER: f64 = 89.3;

/// One `<element>`: its child tags and their text.
struct ElementFields<'a> {
    index: usize,
    fields: BTreeMap<&'a str, &'a str>,
}

impl ElementFields<'_> {
    fn text(&self, tag: &str) -> Option<&str> {
        self.fields.get(tag).copied()
    }

    /// A required finite number.
    fn number(&self, tag: &str, file: &str) -> Result<f64, ImportError> {
        match self.text(tag) {
            Some(text) => parse_finite_number(text).ok_or_else(|| {
                ImportError::field(
                    file,
                    SourcePlace::Element(self.index),
                    tag,
                    text,
                    "is not a finite number",
                )
            }),
            None => Err(ImportError::field(
                file,
                SourcePlace::Element(self.index),
                tag,
                "",
                format!("missing <{tag}>"),
            )),
        }
    }

    /// An optional finite number, `default` when absent.
    fn number_or(&self, tag: &str, default: f64, file: &str) -> Result<f64, ImportError> {
        if self.text(tag).is_some() {
            self.number(tag, file)
        } else {
            Ok(default)
        }
    }
}

/// The coating an element asks for: `None` = uncoated.
type ElementCoating = Option<CoatingFilm>;

/// Parses a LensFlareFramework XML optical system held in `source`; `file` names it in
/// errors and `name` becomes the lens name. The converted lens is validated; a broken rule
/// points at its `<element>`.
pub fn parse_lff_xml_lens(source: &str, file: &str, name: &str) -> Result<LensFile, ImportError> {
    let document = roxmltree::Document::parse(source).map_err(|error| ImportError::Syntax {
        file: file.to_string(),
        place: SourcePlace::Line(error.pos().row as usize),
        problem: format!("not well-formed XML: {error}"),
    })?;
    let root = document.root_element();
    if root.tag_name().name() != "opticalSystem" {
        return Err(ImportError::file(
            file,
            format!(
                "the root element is <{}>, not <opticalSystem>",
                root.tag_name().name()
            ),
        ));
    }
    let header = child_texts(root);
    let header_number = |tag: &str| -> Result<Option<f64>, ImportError> {
        header
            .get(tag)
            .map(|text| {
                parse_finite_number(text).ok_or_else(|| {
                    ImportError::field(file, SourcePlace::File, tag, text, "is not a finite number")
                })
            })
            .transpose()
    };
    let height_multiplier = header_number("heightMultiplier")?.unwrap_or(DEFAULT_HEIGHT_MULTIPLIER);
    let elements = element_fields(root, file)?;
    let (rows, coatings) = read_interfaces(&elements, height_multiplier, file)?;

    let sensor = match (header_number("filmWidth")?, header_number("filmHeight")?) {
        (Some(width_mm), Some(height_mm)) => SensorSize {
            width_mm,
            height_mm,
        },
        (None, None) => SensorSize::default(),
        (width, _) => {
            let missing = if width.is_none() {
                "filmWidth"
            } else {
                "filmHeight"
            };
            return Err(ImportError::field(
                file,
                SourcePlace::File,
                missing,
                "",
                "filmWidth and filmHeight go together",
            ));
        }
    };
    let interfaces = rows.iter().map(InterfaceRow::to_interface_spec).collect();
    let mut lens = prime_lens_file(name, sensor, interfaces);
    lens.stated.f_number = header_number("fnumber")?;
    lens.stated.focal_length_mm = header_number("effectiveFocalLength")?.map(PerPosition::Fixed);
    lens.stated.field_of_view_deg = header_number("fieldOfView")?;
    lens.provenance.converted_from = format!("{} (LensFlareFramework XML)", file_name_of(file));
    lens.provenance.notes = assign_coatings(&mut lens, &rows, &coatings);
    validate_lens_file(&lens)
        .map_err(|violation| violation_to_import_error(file, violation, SourcePlace::Element))?;
    Ok(lens)
}

/// The text of each child element of `node`, by tag (the first of each tag).
fn child_texts<'a>(node: roxmltree::Node<'a, 'a>) -> BTreeMap<&'a str, &'a str> {
    let mut texts = BTreeMap::new();
    for child in node.children().filter(|c| c.is_element()) {
        texts
            .entry(child.tag_name().name())
            .or_insert(child.text().unwrap_or("").trim());
    }
    texts
}

/// The `<element>`s of `<elements>`, in order.
fn element_fields<'a>(
    root: roxmltree::Node<'a, 'a>,
    file: &str,
) -> Result<Vec<ElementFields<'a>>, ImportError> {
    let container = root
        .children()
        .find(|c| c.is_element() && c.tag_name().name() == "elements")
        .ok_or_else(|| ImportError::file(file, "no <elements> in <opticalSystem>"))?;
    let elements: Vec<ElementFields> = container
        .children()
        .filter(|c| c.is_element() && c.tag_name().name() == "element")
        .enumerate()
        .map(|(index, node)| ElementFields {
            index,
            fields: child_texts(node),
        })
        .collect();
    if elements.is_empty() {
        return Err(ImportError::file(file, "<elements> holds no <element>"));
    }
    Ok(elements)
}

/// The interface rows and their coatings: every element but the final sensor.
fn read_interfaces(
    elements: &[ElementFields],
    height_multiplier: f64,
    file: &str,
) -> Result<(Vec<InterfaceRow>, Vec<ElementCoating>), ImportError> {
    let mut rows = Vec::new();
    let mut coatings = Vec::new();
    let last = elements.len() - 1;
    let mut stop_element: Option<usize> = None;
    for element in elements {
        let place = SourcePlace::Element(element.index);
        let kind = element.text("type").unwrap_or("");
        let stop = match kind {
            "lensSpherical" => false,
            "apertureStop" => true,
            "sensor" if element.index == last => break,
            "sensor" => {
                return Err(ImportError::field(
                    file,
                    place,
                    "type",
                    kind,
                    format!(
                        "the sensor must be the last element, but element[{}] follows it",
                        element.index + 1
                    ),
                ));
            }
            "" => {
                return Err(ImportError::field(
                    file,
                    place,
                    "type",
                    "",
                    "missing <type>",
                ))
            }
            other => {
                return Err(ImportError::field(
                    file,
                    place,
                    "type",
                    other,
                    "must be `lensSpherical`, `apertureStop` or `sensor`",
                ));
            }
        };
        if element.index == last {
            return Err(ImportError::field(
                file,
                place,
                "type",
                kind,
                "the last element must be the `sensor` (the plane the thickness before it reaches)",
            ));
        }
        if stop {
            if let Some(first) = stop_element {
                return Err(ImportError::field(
                    file,
                    place,
                    "type",
                    kind,
                    format!(
                        "element[{first}] is already the aperture stop; a lens has exactly one"
                    ),
                ));
            }
            stop_element = Some(element.index);
        }
        let multiplier = if stop { 0.5 } else { height_multiplier };
        let (radius_mm, n_d, v_d) = if stop {
            (
                element.number_or("radius", 0.0, file)?,
                element.number_or("refractiveIndex", 1.0, file)?,
                element.number_or("abbeNumber", 0.0, file)?,
            )
        } else {
            (
                element.number("radius", file)?,
                element.number("refractiveIndex", file)?,
                element.number_or("abbeNumber", 0.0, file)?,
            )
        };
        rows.push(InterfaceRow {
            radius_mm,
            thickness_mm: element.number("thickness", file)?,
            n_d,
            v_d,
            semi_aperture_mm: element.number("height", file)? * multiplier,
            stop,
        });
        coatings.push(element_coating(element, file)?);
    }
    if stop_element.is_none() {
        return Err(ImportError::file(
            file,
            "no element has <type>apertureStop</type>: a lens needs exactly one aperture stop",
        ));
    }
    Ok((rows, coatings))
}

/// The coating of one element: uncoated when `coatingLambda` is absent or 0.
fn element_coating(element: &ElementFields, file: &str) -> Result<ElementCoating, ImportError> {
    let wavelength_nm = element.number_or("coatingLambda", 0.0, file)?;
    if wavelength_nm <= 0.0 {
        return Ok(None);
    }
    let index = element.number_or("coatingIor", 0.0, file)?;
    if index <= 0.0 {
        return Err(ImportError::field(
            file,
            SourcePlace::Element(element.index),
            "coatingIor",
            element.text("coatingIor").unwrap_or(""),
            "a coating with coatingLambda > 0 needs coatingIor > 0",
        ));
    }
    Ok(Some(CoatingFilm {
        wavelength_nm,
        index,
    }))
}

/// True where the medium changes between air and glass at interface `index`.
fn is_air_glass(rows: &[InterfaceRow], index: usize) -> bool {
    let before_is_air = index == 0 || rows[index - 1].n_d == 1.0;
    before_is_air != (rows[index].n_d == 1.0)
}

/// Sets the default coating and the per-interface coatings of the air–glass interfaces
/// (see the module documentation); returns the provenance note about what was dropped.
fn assign_coatings(
    lens: &mut LensFile,
    rows: &[InterfaceRow],
    coatings: &[ElementCoating],
) -> String {
    let air_glass: Vec<usize> = (0..rows.len()).filter(|&i| is_air_glass(rows, i)).collect();
    let mut counts: Vec<(ElementCoating, usize)> = Vec::new();
    for &i in &air_glass {
        match counts.iter_mut().find(|(c, _)| *c == coatings[i]) {
            Some((_, count)) => *count += 1,
            None => counts.push((coatings[i], 1)),
        }
    }
    // The most common coating; among equals the first met, front to back.
    let most_common = counts
        .iter()
        .fold(
            None::<(ElementCoating, usize)>,
            |best, &(c, n)| match best {
                Some((_, m)) if m >= n => best,
                _ => Some((c, n)),
            },
        )
        .and_then(|(c, _)| c);
    if let Some(film) = most_common {
        lens.default_coating = film;
    }
    for &i in &air_glass {
        // An uncoated interface always says so: the default coating is a film.
        if coatings[i] != most_common || coatings[i].is_none() {
            lens.interfaces[i].coating = match coatings[i] {
                Some(film) => CoatingChoice::Film(film),
                None => CoatingChoice::Keyword(CoatingKeyword::None),
            };
        }
    }
    let mut notes = Vec::new();
    if most_common.is_none() && !air_glass.is_empty() {
        notes.push("The source gives no coating (coatingLambda 0, a film of zero thickness) on its air–glass interfaces: they are uncoated here.".to_string());
    }
    let dropped: Vec<String> = (0..rows.len())
        .filter(|&i| !is_air_glass(rows, i) && !rows[i].stop && coatings[i].is_some())
        .map(|i| i.to_string())
        .collect();
    if !dropped.is_empty() {
        notes.push(format!(
            "The source also coats the glass–glass interfaces {}; flarefit leaves cemented interfaces uncoated (DESIGN.md).",
            dropped.join(", ")
        ));
    }
    notes.join(" ")
}

/// Escapes text for XML content and comments.
fn escape_xml(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The coating the exporter writes for interface `index`: (wavelength, index), 0/0 for none.
fn exported_coating(lens: &LensFile, rows: &[InterfaceRow], index: usize) -> (f64, f64) {
    let film = match lens.interfaces[index].coating {
        CoatingChoice::Film(film) => Some(film),
        CoatingChoice::Keyword(CoatingKeyword::None) => None,
        CoatingChoice::Keyword(CoatingKeyword::Default) | CoatingChoice::Unspecified => {
            is_air_glass(rows, index).then_some(lens.default_coating)
        }
    };
    film.map_or((0.0, 0.0), |f| (f.wavelength_nm, f.index))
}

/// Writes `lens` at `position` (a zoom's default when `None`) as a LensFlareFramework XML
/// optical system, numbers in shortest exact form, `heightMultiplier` 0.5 and the sensor as
/// the last element. Glass without dispersion is written with Abbe number 0, which this
/// module reads back as such (the framework's own Cauchy law would divide by it).
pub fn write_lff_xml_lens(lens: &LensFile, position: Option<&str>) -> Result<String, ImportError> {
    let position = export_position(lens, position, "LensFlareFramework XML")?;
    let rows = rows_of_lens(lens, position.as_deref(), "LensFlareFramework XML")?;
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let source = escape_xml(&lens.provenance.source).replace("--", "- -");
    if !source.trim().is_empty() {
        let _ = writeln!(out, "<!-- {} -->", source.trim());
    }
    let _ = writeln!(out, "<opticalSystem>");
    let title = match &position {
        Some(p) => format!("{}@{p}", lens.name),
        None => lens.name.clone(),
    };
    let _ = writeln!(out, "    <name>{}</name>", escape_xml(&title));
    let stated = &lens.stated;
    if let Some(f_number) = stated.f_number {
        let _ = writeln!(out, "    <fnumber>{f_number}</fnumber>");
    }
    if let Some(efl) = stated
        .focal_length_mm
        .as_ref()
        .and_then(|e| e.at(position.as_deref()))
    {
        let _ = writeln!(
            out,
            "    <effectiveFocalLength>{efl}</effectiveFocalLength>"
        );
    }
    if let Some(fov) = stated.field_of_view_deg {
        let _ = writeln!(out, "    <fieldOfView>{fov}</fieldOfView>");
    }
    let _ = writeln!(out, "    <filmWidth>{}</filmWidth>", lens.sensor.width_mm);
    let _ = writeln!(
        out,
        "    <filmHeight>{}</filmHeight>",
        lens.sensor.height_mm
    );
    let _ = writeln!(
        out,
        "    <heightMultiplier>{DEFAULT_HEIGHT_MULTIPLIER}</heightMultiplier>"
    );
    let _ = writeln!(out, "    <elements>");
    for (index, row) in rows.iter().enumerate() {
        let (coating_nm, coating_index) = exported_coating(lens, &rows, index);
        let abbe = if row.n_d == 1.0 {
            AIR_ABBE_NUMBER
        } else {
            row.v_d
        };
        write_element(
            &mut out,
            if row.stop {
                "apertureStop"
            } else {
                "lensSpherical"
            },
            &[
                ("height", row.semi_aperture_mm * 2.0),
                ("thickness", row.thickness_mm),
                ("radius", row.radius_mm),
                ("refractiveIndex", row.n_d),
                ("abbeNumber", abbe),
                ("coatingLambda", coating_nm),
                ("coatingIor", coating_index),
            ],
        );
    }
    let sensor_height = lens.sensor.width_mm.max(lens.sensor.height_mm);
    write_element(
        &mut out,
        "sensor",
        &[
            ("height", sensor_height),
            ("thickness", 0.0),
            ("radius", 0.0),
            ("refractiveIndex", 1.0),
            ("abbeNumber", AIR_ABBE_NUMBER),
            ("coatingLambda", 0.0),
            ("coatingIor", 0.0),
        ],
    );
    let _ = writeln!(out, "    </elements>");
    let _ = writeln!(out, "</opticalSystem>");
    Ok(out)
}

fn write_element(out: &mut String, kind: &str, fields: &[(&str, f64)]) {
    let _ = writeln!(out, "        <element>");
    let _ = writeln!(out, "            <type>{kind}</type>");
    for (tag, value) in fields {
        let _ = writeln!(out, "            <{tag}>{value}</{tag}>");
    }
    let _ = writeln!(out, "        </element>");
}

#[cfg(test)]
mod tests {
    use super::*;

    fn element(
        kind: &str,
        height: &str,
        thickness: &str,
        radius: &str,
        n: &str,
        abbe: &str,
        coating: (&str, &str),
    ) -> String {
        format!(
            "<element><type>{kind}</type><height>{height}</height><thickness>{thickness}</thickness>\
             <radius>{radius}</radius><refractiveIndex>{n}</refractiveIndex><abbeNumber>{abbe}</abbeNumber>\
             <coatingLambda>{}</coatingLambda><coatingIor>{}</coatingIor></element>\n",
            coating.0, coating.1
        )
    }

    /// A cemented doublet, the stop, a singlet and the sensor.
    fn sample() -> String {
        let c = ("620.000000", "1.380000");
        let mut elements = String::new();
        elements += &element("lensSpherical", "20", "5", "40", "1.6", "50", c);
        elements += &element("lensSpherical", "20", "2", "-30", "1.7", "30", c);
        elements += &element("lensSpherical", "20", "3", "-100", "1.0", "89.3", c);
        elements += &element("apertureStop", "12", "4", "0.0", "1.0", "89.3", c);
        elements += &element("lensSpherical", "18", "4", "60", "1.5", "0", ("0", "0"));
        elements += &element("lensSpherical", "18", "45", "-60", "1.0", "89.3", c);
        elements += &element("sensor", "24", "0", "0", "1.0", "89.3", ("0", "0"));
        format!(
            "<?xml version=\"1.0\"?>\n<opticalSystem>\n<name>sample</name><fnumber>8</fnumber>\
             <effectiveFocalLength>50</effectiveFocalLength><fieldOfView>40</fieldOfView>\
             <filmWidth>36</filmWidth><filmHeight>24</filmHeight><heightMultiplier>0.5</heightMultiplier>\n\
             <elements>\n{elements}</elements>\n</opticalSystem>\n"
        )
    }

    /// Replaces the `occurrence`-th `from` in the sample and checks the error.
    fn check_error(
        from: &str,
        occurrence: usize,
        to: &str,
        place: SourcePlace,
        field: &str,
        value: &str,
        problem: &str,
    ) {
        let source = sample();
        let start = source
            .match_indices(from)
            .nth(occurrence)
            .unwrap_or_else(|| panic!("test bug: `{from}` #{occurrence} not in the sample"))
            .0;
        let edited = format!("{}{to}{}", &source[..start], &source[start + from.len()..]);
        let error =
            parse_lff_xml_lens(&edited, "sample.xml", "sample").expect_err("must be rejected");
        let text = error.to_string();
        match &error {
            ImportError::Field {
                place: p,
                field: f,
                value: v,
                ..
            } => {
                assert_eq!(
                    (*p, f.as_str(), v.as_str()),
                    (place, field, value),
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
    fn reads_elements_heights_media_and_facts() {
        let lens = parse_lff_xml_lens(&sample(), "sample.xml", "sample").unwrap();
        assert_eq!(lens.interfaces.len(), 6, "the sensor is not an interface");
        assert_eq!(lens.stop_index(), Some(3));
        assert_eq!(
            lens.interfaces[0].semi_aperture_mm, 10.0,
            "height × heightMultiplier"
        );
        assert_eq!(
            lens.interfaces[3].semi_aperture_mm, 6.0,
            "stop: height × 0.5"
        );
        assert_eq!(
            (lens.interfaces[2].n_d, lens.interfaces[2].v_d),
            (None, None),
            "air"
        );
        assert_eq!(
            (lens.interfaces[4].n_d, lens.interfaces[4].v_d),
            (Some(1.5), None),
            "abbe 0"
        );
        assert_eq!(
            lens.interfaces[5].thickness_mm.at(None),
            Some(45.0),
            "distance to the sensor"
        );
        assert_eq!(lens.stated.f_number, Some(8.0));
        assert_eq!(lens.stated.focal_length_mm, Some(PerPosition::Fixed(50.0)));
        assert_eq!(lens.stated.field_of_view_deg, Some(40.0));
        assert_eq!(
            lens.sensor,
            SensorSize {
                width_mm: 36.0,
                height_mm: 24.0
            }
        );
    }

    #[test]
    fn most_common_air_glass_coating_becomes_the_default() {
        let lens = parse_lff_xml_lens(&sample(), "sample.xml", "sample").unwrap();
        assert_eq!(
            lens.default_coating,
            CoatingFilm {
                wavelength_nm: 620.0,
                index: 1.38
            }
        );
        // Interface 4 (air → glass) is uncoated in the source; 1 is glass–glass.
        let choices: Vec<CoatingChoice> = lens.interfaces.iter().map(|i| i.coating).collect();
        assert_eq!(choices[4], CoatingChoice::Keyword(CoatingKeyword::None));
        for i in [0, 1, 2, 3, 5] {
            assert_eq!(choices[i], CoatingChoice::Unspecified, "interface {i}");
        }
        assert!(
            lens.provenance.notes.contains("glass–glass interfaces 1"),
            "{}",
            lens.provenance.notes
        );
        let uncoated = sample().replace("620.000000", "0.000000");
        let lens = parse_lff_xml_lens(&uncoated, "u.xml", "u").unwrap();
        for i in [0, 2, 4, 5] {
            assert_eq!(
                lens.interfaces[i].coating,
                CoatingChoice::Keyword(CoatingKeyword::None),
                "interface {i}"
            );
        }
        assert!(
            lens.provenance.notes.contains("uncoated"),
            "{}",
            lens.provenance.notes
        );
    }

    #[test]
    fn malformed_elements() {
        check_error(
            "<radius>-30</radius>",
            0,
            "<radius>-3O</radius>",
            SourcePlace::Element(1),
            "radius",
            "-3O",
            "not a finite number",
        );
        check_error(
            "<thickness>2</thickness>",
            0,
            "",
            SourcePlace::Element(1),
            "thickness",
            "",
            "missing <thickness>",
        );
        check_error(
            "apertureStop",
            0,
            "iris",
            SourcePlace::Element(3),
            "type",
            "iris",
            "must be `lensSpherical`",
        );
        check_error(
            "<height>18</height>",
            1,
            "<height>130</height>",
            SourcePlace::Element(5),
            "interface[5].semi_aperture_mm",
            "65",
            "larger than |radius_mm|",
        );
        check_error(
            "<refractiveIndex>1.5</refractiveIndex>",
            0,
            "<refractiveIndex>0.5</refractiveIndex>",
            SourcePlace::Element(4),
            "interface[4].n_d",
            "0.5",
            "must be ≥ 1",
        );
        check_error(
            "<coatingIor>1.380000</coatingIor>",
            2,
            "<coatingIor>0</coatingIor>",
            SourcePlace::Element(2),
            "coatingIor",
            "0",
            "needs coatingIor > 0",
        );
        check_error(
            "<filmWidth>36</filmWidth>",
            0,
            "<filmWidth>wide</filmWidth>",
            SourcePlace::File,
            "filmWidth",
            "wide",
            "not a finite number",
        );
    }

    #[test]
    fn sensor_and_stop_placement() {
        check_error(
            "<type>sensor</type>",
            0,
            "<type>lensSpherical</type>",
            SourcePlace::Element(6),
            "type",
            "lensSpherical",
            "last element must be the `sensor`",
        );
        check_error(
            "<type>lensSpherical</type>",
            3,
            "<type>sensor</type>",
            SourcePlace::Element(4),
            "type",
            "sensor",
            "must be the last element",
        );
        check_error(
            "<type>lensSpherical</type>",
            3,
            "<type>apertureStop</type>",
            SourcePlace::Element(4),
            "type",
            "apertureStop",
            "element[3] is already the aperture stop",
        );
        let no_stop = sample().replace("apertureStop", "lensSpherical");
        let error = parse_lff_xml_lens(&no_stop, "s.xml", "s").unwrap_err();
        assert!(
            error
                .to_string()
                .contains("no element has <type>apertureStop</type>"),
            "{error}"
        );
    }

    #[test]
    fn files_without_elements_or_not_xml() {
        let empty = "<opticalSystem><fnumber>2</fnumber><elements>\n</elements></opticalSystem>";
        let error = parse_lff_xml_lens(empty, "e.xml", "e").unwrap_err();
        assert_eq!(
            error,
            ImportError::file("e.xml", "<elements> holds no <element>")
        );
        let error =
            parse_lff_xml_lens("<opticalSystem></opticalSystem>", "e.xml", "e").unwrap_err();
        assert!(error.to_string().contains("no <elements>"), "{error}");
        let error = parse_lff_xml_lens("<lens/>", "e.xml", "e").unwrap_err();
        assert!(error.to_string().contains("not <opticalSystem>"), "{error}");
        let error = parse_lff_xml_lens(
            "<opticalSystem>\n<elements>\n</opticalSystem>",
            "e.xml",
            "e",
        )
        .unwrap_err();
        assert!(
            matches!(
                error,
                ImportError::Syntax {
                    place: SourcePlace::Line(3),
                    ..
                }
            ),
            "{error}"
        );
    }

    #[test]
    fn written_xml_reads_back_identically() {
        let lens = parse_lff_xml_lens(&sample(), "sample.xml", "sample").unwrap();
        let written = write_lff_xml_lens(&lens, None).unwrap();
        let again = parse_lff_xml_lens(&written, "again.xml", "sample").unwrap();
        assert_eq!(again.interfaces, lens.interfaces);
        assert_eq!(
            (again.sensor, again.default_coating, &again.stated),
            (lens.sensor, lens.default_coating, &lens.stated)
        );
    }
}
