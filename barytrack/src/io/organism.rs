//! `organism.toml`: the organism's sensory cells in its body frame.
//!
//! ```toml
//! body_radius = 0.3                # optional, drawing only (default 0.3)
//!
//! [[sensor]]
//! id = 0                           # unique non-negative integer
//! position = [0.3, 0.0, 0.0]       # body frame, same length unit as foods.csv
//! direction = [1.0, 0.0, 0.0]      # optional viewing axis (default: outward from the centre)
//! range = 5.0                      # optional detection range (simulator; default unlimited)
//! half_angle_degrees = 45.0        # optional detection cone half-angle (default 180)
//! ```

use std::collections::HashMap;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use crate::error::{cap_quoted_values, BarytrackError, InputError, Result};
use crate::geometry::Vec3;

/// One sensory cell, fixed on the body.
#[derive(Debug, Clone, PartialEq)]
pub struct SensoryCell {
    pub id: u32,
    /// Position in the body frame.
    pub position: Vec3,
    /// Unit viewing axis in the body frame.
    pub direction: Vec3,
    /// Detection range (length unit); `None` is unlimited.
    pub range: Option<f64>,
    /// Half-angle of the detection cone in radians (π means all around).
    pub half_angle: f64,
}

/// The organism description.
#[derive(Debug, Clone, PartialEq)]
pub struct Organism {
    pub body_radius: f64,
    pub sensors: Vec<SensoryCell>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct OrganismFile {
    body_radius: Option<Spanned<f64>>,
    #[serde(default)]
    sensor: Vec<SensorEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SensorEntry {
    id: Spanned<u32>,
    position: Spanned<[f64; 3]>,
    direction: Option<Spanned<[f64; 3]>>,
    range: Option<Spanned<f64>>,
    half_angle_degrees: Option<Spanned<f64>>,
}

fn line_of(text: &str, offset: usize) -> usize {
    1 + text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

impl Organism {
    /// Reads and validates `organism.toml`.
    pub fn read(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| BarytrackError::io(path, e))?;
        Ok(Self::parse(path, &text)?)
    }

    /// Parses and validates organism TOML text; `path` is used in messages.
    pub fn parse(path: &Path, text: &str) -> Result<Self, InputError> {
        let file: OrganismFile = toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| line_of(text, s.start)).unwrap_or(0);
            InputError::new(path, line, cap_quoted_values(e.message().trim()))
        })?;
        let error = |span: std::ops::Range<usize>, message: String| {
            InputError::new(path, line_of(text, span.start), message)
        };
        let body_radius = match &file.body_radius {
            Some(r) if !(r.get_ref().is_finite() && *r.get_ref() > 0.0) => {
                return Err(error(
                    r.span(),
                    format!(
                        "body_radius = {} must be a positive finite number",
                        r.get_ref()
                    ),
                ))
            }
            Some(r) => *r.get_ref(),
            None => 0.3,
        };
        if file.sensor.is_empty() {
            return Err(InputError::new(
                path,
                0,
                "no [[sensor]] entries: at least one sensory cell is needed",
            ));
        }
        let mut seen: HashMap<u32, usize> = HashMap::new();
        let mut sensors = Vec::with_capacity(file.sensor.len());
        for entry in &file.sensor {
            let id = *entry.id.get_ref();
            let id_line = line_of(text, entry.id.span().start);
            if let Some(first) = seen.insert(id, id_line) {
                return Err(error(
                    entry.id.span(),
                    format!("sensor id = {id} is used twice (first on line {first})"),
                ));
            }
            let position = Vec3::from(*entry.position.get_ref());
            if !position.iter().all(|v| v.is_finite()) {
                return Err(error(
                    entry.position.span(),
                    format!(
                        "sensor {id}: position = {:?} is not finite",
                        entry.position.get_ref()
                    ),
                ));
            }
            let direction = match &entry.direction {
                Some(d) => {
                    let v = Vec3::from(*d.get_ref());
                    if !v.iter().all(|c| c.is_finite()) || v.norm() == 0.0 {
                        return Err(error(
                            d.span(),
                            format!(
                                "sensor {id}: direction = {:?} must be finite and non-zero",
                                d.get_ref()
                            ),
                        ));
                    }
                    v.normalize()
                }
                None if position.norm() > 0.0 => position.normalize(),
                None => Vec3::x(),
            };
            let range = match &entry.range {
                Some(r) if !(r.get_ref().is_finite() && *r.get_ref() > 0.0) => {
                    return Err(error(
                        r.span(),
                        format!(
                            "sensor {id}: range = {} must be a positive finite number",
                            r.get_ref()
                        ),
                    ))
                }
                Some(r) => Some(*r.get_ref()),
                None => None,
            };
            let half_angle = match &entry.half_angle_degrees {
                Some(a)
                    if !(a.get_ref().is_finite()
                        && *a.get_ref() > 0.0
                        && *a.get_ref() <= 180.0) =>
                {
                    return Err(error(
                        a.span(),
                        format!(
                            "sensor {id}: half_angle_degrees = {} must be in (0, 180]",
                            a.get_ref()
                        ),
                    ))
                }
                Some(a) => a.get_ref().to_radians(),
                None => std::f64::consts::PI,
            };
            sensors.push(SensoryCell {
                id,
                position,
                direction,
                range,
                half_angle,
            });
        }
        Ok(Organism {
            body_radius,
            sensors,
        })
    }

    /// Looks a sensory cell up by id.
    pub fn sensor(&self, id: u32) -> Option<&SensoryCell> {
        self.sensors.iter().find(|s| s.id == id)
    }

    /// The TOML text of this organism (round-trips through [`Organism::parse`]).
    pub fn to_toml(&self) -> String {
        let mut out = String::from("# barytrack organism: sensory cells in the body frame.\n");
        out.push_str(&format!("body_radius = {:?}\n", self.body_radius));
        for s in &self.sensors {
            out.push_str(&format!(
                "\n[[sensor]]\nid = {}\nposition = [{:?}, {:?}, {:?}]\ndirection = [{:?}, {:?}, {:?}]\n",
                s.id, s.position.x, s.position.y, s.position.z, s.direction.x, s.direction.y, s.direction.z
            ));
            if let Some(range) = s.range {
                out.push_str(&format!("range = {range:?}\n"));
            }
            out.push_str(&format!(
                "half_angle_degrees = {:?}\n",
                s.half_angle.to_degrees()
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(text: &str) -> String {
        match Organism::parse(Path::new("organism.toml"), text) {
            Ok(o) => format!("ok {}", o.sensors.len()),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn organism_validation_cases() {
        let good = "[[sensor]]\nid = 0\nposition = [0.3, 0.0, 0.0]\n";
        let cases: &[(&str, &str)] = &[
            (good, "ok 1"),
            ("body_radius = -1.0\n[[sensor]]\nid = 0\nposition = [0.3, 0.0, 0.0]\n", "organism.toml:1: body_radius = -1 must be a positive finite number"),
            ("[[sensor]]\nid = 0\nposition = [0.3, 0.0, 0.0]\n[[sensor]]\nid = 0\nposition = [0.0, 0.3, 0.0]\n", "organism.toml:5: sensor id = 0 is used twice (first on line 2)"),
            ("[[sensor]]\nid = 0\nposition = [nan, 0.0, 0.0]\n", "organism.toml:3: sensor 0: position = [NaN, 0.0, 0.0] is not finite"),
            ("[[sensor]]\nid = 0\nposition = [0.3, 0.0, 0.0]\ndirection = [0.0, 0.0, 0.0]\n", "organism.toml:4: sensor 0: direction = [0.0, 0.0, 0.0] must be finite and non-zero"),
            ("[[sensor]]\nid = 0\nposition = [0.3, 0.0, 0.0]\nhalf_angle_degrees = 270.0\n", "organism.toml:4: sensor 0: half_angle_degrees = 270 must be in (0, 180]"),
            ("[[sensor]]\nid = 0\nposition = [0.3, 0.0]\n", "organism.toml:3: invalid length 2, expected an array of length 3"),
            ("body_radius = 0.3\n", "organism.toml:0: no [[sensor]] entries: at least one sensory cell is needed"),
            ("[[sensor]]\nid = 0\nposition = [0.3, 0.0, 0.0]\ncolour = 1\n", "organism.toml:4: unknown field `colour`, expected one of `id`, `position`, `direction`, `range`, `half_angle_degrees`"),
        ];
        for (text, expected) in cases {
            assert_eq!(check(text), *expected, "input {text:?}");
        }
    }

    #[test]
    fn organism_toml_round_trips() {
        let organism = Organism {
            body_radius: 0.25,
            sensors: vec![
                SensoryCell {
                    id: 3,
                    position: Vec3::new(0.1, 0.2, 0.3),
                    direction: Vec3::new(0.0, 0.6, 0.8),
                    range: Some(4.5),
                    half_angle: 0.5,
                },
                SensoryCell {
                    id: 9,
                    position: Vec3::new(-0.1, 0.0, 0.0),
                    direction: Vec3::new(-1.0, 0.0, 0.0),
                    range: None,
                    half_angle: std::f64::consts::PI,
                },
            ],
        };
        let parsed = Organism::parse(Path::new("o.toml"), &organism.to_toml()).unwrap();
        assert_eq!(parsed.sensors.len(), 2);
        for (a, b) in organism.sensors.iter().zip(&parsed.sensors) {
            assert_eq!(a.id, b.id);
            assert_eq!(a.position, b.position);
            assert!((a.direction - b.direction).norm() < 1e-15);
            assert_eq!(a.range, b.range);
            assert!((a.half_angle - b.half_angle).abs() < 1e-15);
        }
        assert_eq!(parsed.body_radius, 0.25);
    }
}
