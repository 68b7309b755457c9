//! The optical model: a lens at one zoom position as a plain list of interfaces with their
//! axial positions, ready to trace (pbrt-v4 style).
//!
//! Frame: +z is the optical axis toward the sensor, z = 0 at the first vertex, mm.

use flarefit_schemas::lens::{CoatingChoice, CoatingKeyword, LensFile};

use crate::fresnel::ThinFilm;
use crate::medium::Medium;

/// One interface of the lens at a zoom position.
#[derive(Debug, Clone, PartialEq)]
pub struct Interface {
    /// Axial position of the vertex, mm.
    pub vertex_z_mm: f64,
    /// Radius of curvature, mm (> 0: centre on the sensor side; 0: flat).
    pub radius_mm: f64,
    /// Clear semi-aperture, mm.
    pub semi_aperture_mm: f64,
    /// True for the aperture stop.
    pub is_stop: bool,
    /// The medium after this interface.
    pub medium_after: Medium,
    /// The anti-reflection film, if any.
    pub film: Option<ThinFilm>,
}

/// A lens at one zoom position.
#[derive(Debug, Clone, PartialEq)]
pub struct OpticalSystem {
    /// Library name, with `@position` for a zoom.
    pub name: String,
    /// The interfaces front to back, the stop among them.
    pub interfaces: Vec<Interface>,
    /// Index of the stop in `interfaces`.
    pub stop_index: usize,
    /// Axial position of the sensor plane, mm.
    pub sensor_z_mm: f64,
    /// Sensor width and height, mm.
    pub sensor_size_mm: [f64; 2],
}

/// Why a lens file could not become an optical system.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SystemError {
    /// The zoom position is not one of the lens's positions.
    #[error("lens `{lens}` has no zoom position `{position}` (positions: {positions:?})")]
    UnknownPosition {
        /// Lens name.
        lens: String,
        /// The position asked for.
        position: String,
        /// The positions it has.
        positions: Vec<String>,
    },
    /// A position was named for a prime lens.
    #[error("lens `{lens}` is not a zoom: it has no position `{position}`")]
    NotAZoom {
        /// Lens name.
        lens: String,
        /// The position asked for.
        position: String,
    },
    /// The lens file breaks a rule that validation should have caught.
    #[error("lens `{lens}`: {problem}")]
    Invalid {
        /// Lens name.
        lens: String,
        /// What is wrong.
        problem: String,
    },
}

impl OpticalSystem {
    /// Builds the system of `lens` at `position` (the default position of a zoom when `None`).
    pub fn from_lens_file(
        lens: &LensFile,
        position: Option<&str>,
    ) -> Result<OpticalSystem, SystemError> {
        let position = resolve_position(lens, position)?;
        let stop_index = lens.stop_index().ok_or_else(|| SystemError::Invalid {
            lens: lens.name.clone(),
            problem: "not exactly one aperture stop".into(),
        })?;
        let mut interfaces = Vec::with_capacity(lens.interfaces.len());
        let mut z = 0.0;
        let mut medium_before = Medium::AIR;
        for (index, spec) in lens.interfaces.iter().enumerate() {
            let medium_after = Medium::of_interface(spec);
            let film = match spec.coating {
                CoatingChoice::Film(film) => Some(film),
                CoatingChoice::Keyword(CoatingKeyword::None) => None,
                CoatingChoice::Keyword(CoatingKeyword::Default) | CoatingChoice::Unspecified => {
                    (medium_before.is_air() != medium_after.is_air())
                        .then_some(lens.default_coating)
                }
            }
            .map(|film| ThinFilm {
                index: film.index,
                design_wavelength_nm: film.wavelength_nm,
            });
            interfaces.push(Interface {
                vertex_z_mm: z,
                radius_mm: spec.radius_mm,
                semi_aperture_mm: spec.semi_aperture_mm,
                is_stop: spec.stop,
                medium_after,
                film,
            });
            let thickness =
                spec.thickness_mm
                    .at(position.as_deref())
                    .ok_or_else(|| SystemError::Invalid {
                        lens: lens.name.clone(),
                        problem: format!(
                            "interface {index} has no thickness for position {position:?}"
                        ),
                    })?;
            z += thickness;
            medium_before = medium_after;
        }
        let name = match &position {
            Some(p) => format!("{}@{p}", lens.name),
            None => lens.name.clone(),
        };
        Ok(OpticalSystem {
            name,
            interfaces,
            stop_index,
            sensor_z_mm: z,
            sensor_size_mm: [lens.sensor.width_mm, lens.sensor.height_mm],
        })
    }

    /// Number of interfaces, the stop included.
    pub fn interface_count(&self) -> usize {
        self.interfaces.len()
    }

    /// The medium before interface `index` (air before the first).
    pub fn medium_before(&self, index: usize) -> Medium {
        if index == 0 {
            Medium::AIR
        } else {
            self.interfaces[index - 1].medium_after
        }
    }

    /// Surface sag z − z_vertex at height `h` (mm) of interface `index`, on the vertex cap.
    pub fn sag_mm(&self, index: usize, h: f64) -> f64 {
        let r = self.interfaces[index].radius_mm;
        if r == 0.0 {
            return 0.0;
        }
        let h = h.min(r.abs());
        r - r.signum() * (r * r - h * h).max(0.0).sqrt()
    }

    /// The entrance plane: the plane z = const just in front of the first interface, touching
    /// its frontmost point within the clear aperture. Rays of the polynomial domain start here.
    pub fn entrance_plane_z_mm(&self) -> f64 {
        let first = &self.interfaces[0];
        self.sag_mm(0, first.semi_aperture_mm).min(0.0) + first.vertex_z_mm
    }

    /// Refractive indices after every interface at `wavelength_nm`.
    pub fn indices_at(&self, wavelength_nm: f64) -> Vec<f64> {
        self.interfaces
            .iter()
            .map(|i| i.medium_after.index_at(wavelength_nm))
            .collect()
    }
}

/// The position to use: the named one (checked), or a zoom's default, or none for a prime.
fn resolve_position(
    lens: &LensFile,
    position: Option<&str>,
) -> Result<Option<String>, SystemError> {
    match (&lens.zoom, position) {
        (None, None) => Ok(None),
        (None, Some(p)) => Err(SystemError::NotAZoom {
            lens: lens.name.clone(),
            position: p.to_string(),
        }),
        (Some(zoom), None) => Ok(Some(zoom.default.clone())),
        (Some(zoom), Some(p)) => {
            if zoom.positions.iter().any(|q| q == p) {
                Ok(Some(p.to_string()))
            } else {
                Err(SystemError::UnknownPosition {
                    lens: lens.name.clone(),
                    position: p.to_string(),
                    positions: zoom.positions.clone(),
                })
            }
        }
    }
}
