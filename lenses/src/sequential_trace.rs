//! The exact f64 sequential tracer: a ray follows a [`RayPath`] through the interfaces,
//! refracting by Snell's law or reflecting, with Fresnel/thin-film energy bookkeeping and
//! the clear-aperture and stop tests at every interface.
//!
//! Frame: lens frame, mm, +z toward the sensor. Directions are unit vectors.

use crate::fresnel::{
    coated_reflectance_propagating, film_phase_scale, interface_reflectance, ThinFilm,
};
use crate::optical_system::OpticalSystem;
use crate::ray_path::{Interaction, PathEnd, RayPath, Travel};
use crate::ray_trace_result::{RayOutputs, RayStatus, RayTrace};
use crate::surface_intersection::intersect_surface;
use crate::vector3::Vector3;

/// A ray: a point and a unit direction in the lens frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Start point, mm.
    pub origin: Vector3,
    /// Unit direction.
    pub direction: Vector3,
}

/// One path event with everything the tracer needs resolved at one wavelength.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PreparedEvent {
    pub(crate) interface: usize,
    pub(crate) vertex_z_mm: f64,
    pub(crate) radius_mm: f64,
    pub(crate) semi_aperture_mm: f64,
    pub(crate) inverse_semi_aperture_squared: f64,
    pub(crate) is_stop: bool,
    /// The rim group this interface's height ratio reports to (see [`crate::RimGroups`]).
    pub(crate) rim_group: usize,
    pub(crate) interaction: Interaction,
    /// Index of the medium the ray arrives in.
    pub(crate) n_incident: f64,
    /// Index on the other side of the interface.
    pub(crate) n_other: f64,
    pub(crate) film: Option<ThinFilm>,
    /// 4π n_c d / λ of the film at this wavelength (0 without a film).
    pub(crate) film_phase_scale: f64,
    /// True when the interface changes nothing (same index both sides, no film): only the
    /// intersection and the aperture test are needed.
    pub(crate) is_transparent: bool,
}

/// A path through a system, resolved at one wavelength, ready to trace many rays.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedPath {
    pub(crate) events: Vec<PreparedEvent>,
    pub(crate) end: PathEnd,
    pub(crate) end_plane_z_mm: f64,
    pub(crate) end_index: usize,
    pub(crate) wavelength_nm: f64,
}

impl PreparedPath {
    /// Resolves `path` through `system` at `wavelength_nm`.
    pub fn new(system: &OpticalSystem, path: &RayPath, wavelength_nm: f64) -> PreparedPath {
        let indices = system.indices_at(wavelength_nm);
        let before = |i: usize| if i == 0 { 1.0 } else { indices[i - 1] };
        let events = path
            .events
            .iter()
            .map(|event| {
                let interface = &system.interfaces[event.interface];
                let (n_incident, n_other) = match event.travel {
                    Travel::Forward => (before(event.interface), indices[event.interface]),
                    Travel::Backward => (indices[event.interface], before(event.interface)),
                };
                PreparedEvent {
                    interface: event.interface,
                    vertex_z_mm: interface.vertex_z_mm,
                    radius_mm: interface.radius_mm,
                    semi_aperture_mm: interface.semi_aperture_mm,
                    inverse_semi_aperture_squared: 1.0
                        / (interface.semi_aperture_mm * interface.semi_aperture_mm),
                    is_stop: interface.is_stop,
                    rim_group: crate::SHARED_RIM_GROUP,
                    interaction: event.interaction,
                    n_incident,
                    n_other,
                    film: interface.film,
                    film_phase_scale: interface
                        .film
                        .map_or(0.0, |f| film_phase_scale(&f, wavelength_nm)),
                    is_transparent: n_incident == n_other
                        && interface.film.is_none()
                        && event.interaction == Interaction::Refract,
                }
            })
            .collect();
        let end_plane_z_mm = match path.end {
            PathEnd::Sensor => system.sensor_z_mm,
            PathEnd::ObjectPlane(z) => z,
        };
        PreparedPath {
            events,
            end: path.end,
            end_plane_z_mm,
            end_index: system.interface_count(),
            wavelength_nm,
        }
    }

    /// This path with each rim reporting its height ratio to its group in `groups` (by
    /// default every rim is in the shared group).
    pub fn with_rim_groups(mut self, groups: &crate::RimGroups) -> PreparedPath {
        for event in &mut self.events {
            event.rim_group = groups.group_of(event.interface);
        }
        self
    }

    /// The wavelength this path was resolved at, nm.
    pub fn wavelength_nm(&self) -> f64 {
        self.wavelength_nm
    }

    /// Traces one ray.
    pub fn trace(&self, ray: Ray) -> RayTrace {
        self.trace_observed(ray, |_, _| {})
    }

    /// Traces one ray and appends every point it meets (interfaces in path order, then the
    /// end plane) to `hits`.
    pub fn trace_with_hits(&self, ray: Ray, hits: &mut Vec<Vector3>) -> RayTrace {
        self.trace_observed(ray, |_, point| hits.push(point))
    }

    /// Traces one ray, calling `observe(interface, point)` at every interface met and at the
    /// end plane (interface = interface count).
    pub fn trace_observed(&self, ray: Ray, mut observe: impl FnMut(usize, Vector3)) -> RayTrace {
        let mut position = ray.origin;
        let mut direction = ray.direction.normalized();
        let mut transmittance = 1.0;
        let mut rim_ratio_squared = [0.0f64; crate::RIM_GROUP_COUNT];
        let mut stop_normalized: Option<[f64; 2]> = None;
        let mut first_clip: Option<usize> = None;
        let ended = |status: RayStatus, first_clip: Option<usize>| RayTrace {
            status: first_clip.map_or(status, |interface| RayStatus::Clipped { interface }),
            unbounded_status: status,
            outputs: None,
        };
        for event in &self.events {
            // Propagate to the interface, on the cap through its vertex.
            let Some(hit) =
                intersect_surface(position, direction, event.vertex_z_mm, event.radius_mm)
            else {
                return ended(
                    RayStatus::Missed {
                        interface: event.interface,
                    },
                    first_clip,
                );
            };
            position = hit.point;
            observe(event.interface, position);
            // Aperture tests: the stop records (x_a, y_a); other rims feed ρ.
            let height_squared = position.x * position.x + position.y * position.y;
            let ratio_squared = height_squared * event.inverse_semi_aperture_squared;
            if event.is_stop {
                if stop_normalized.is_none() {
                    stop_normalized = Some([
                        position.x / event.semi_aperture_mm,
                        position.y / event.semi_aperture_mm,
                    ]);
                }
            } else {
                let group = &mut rim_ratio_squared[event.rim_group];
                *group = group.max(ratio_squared);
            }
            if ratio_squared > 1.0 && first_clip.is_none() {
                first_clip = Some(event.interface);
            }
            if event.is_transparent {
                continue;
            }
            // Orient the normal against the incoming direction.
            let mut normal = hit.normal;
            let mut cos_incidence = -direction.dot(normal);
            if cos_incidence < 0.0 {
                normal = -normal;
                cos_incidence = -cos_incidence;
            }
            let reflectance = reflectance_of(event, cos_incidence, self.wavelength_nm);
            match event.interaction {
                Interaction::Reflect => {
                    // Specular reflection: d' = d + 2 cos θ n.
                    direction = direction + normal * (2.0 * cos_incidence);
                    transmittance *= reflectance;
                }
                Interaction::Refract => {
                    // Snell's law in vector form.
                    let eta = event.n_incident / event.n_other;
                    let k = 1.0 - eta * eta * (1.0 - cos_incidence * cos_incidence);
                    if k < 0.0 {
                        return ended(
                            RayStatus::TotalInternalReflection {
                                interface: event.interface,
                            },
                            first_clip,
                        );
                    }
                    // Unit length is preserved exactly in exact arithmetic; no renormalization.
                    direction = direction * eta + normal * (eta * cos_incidence - k.sqrt());
                    transmittance *= 1.0 - reflectance;
                }
            }
        }
        // Propagate to the end plane.
        let toward_end = match self.end {
            PathEnd::Sensor => direction.z > 0.0,
            PathEnd::ObjectPlane(_) => direction.z < 0.0,
        };
        if !toward_end {
            return ended(
                RayStatus::Missed {
                    interface: self.end_index,
                },
                first_clip,
            );
        }
        let t = (self.end_plane_z_mm - position.z) / direction.z;
        let end_point = position + direction * t;
        observe(self.end_index, end_point);
        let outputs = RayOutputs {
            stop_normalized: stop_normalized.unwrap_or([0.0, 0.0]),
            sensor_mm: [end_point.x, end_point.y],
            transmittance,
            rim_ratios_squared: rim_ratio_squared,
            end_point,
            end_direction: direction,
        };
        RayTrace {
            status: first_clip.map_or(RayStatus::ReachedSensor, |interface| RayStatus::Clipped {
                interface,
            }),
            unbounded_status: RayStatus::ReachedSensor,
            outputs: Some(outputs),
        }
    }
}

/// Fresnel reflectance of an event at incidence cosine `cos_incidence`, using the
/// precomputed film phase on the common propagating-film path.
pub(crate) fn reflectance_of(event: &PreparedEvent, cos_incidence: f64, wavelength_nm: f64) -> f64 {
    match &event.film {
        None if event.n_incident == event.n_other => 0.0,
        Some(film) => {
            let cos_0 = cos_incidence.min(1.0);
            let n_sin = event.n_incident * (1.0 - cos_0 * cos_0).max(0.0).sqrt();
            if n_sin < film.index && n_sin < event.n_other {
                coated_reflectance_propagating(
                    event.n_incident,
                    event.n_other,
                    cos_0,
                    n_sin,
                    film.index,
                    event.film_phase_scale,
                )
            } else {
                interface_reflectance(
                    event.n_incident,
                    event.n_other,
                    cos_incidence,
                    Some(film),
                    wavelength_nm,
                )
            }
        }
        None => interface_reflectance(
            event.n_incident,
            event.n_other,
            cos_incidence,
            None,
            wavelength_nm,
        ),
    }
}

/// Traces one ray along `path` at `wavelength_nm` (prepares the path each call; use
/// [`PreparedPath`] for many rays).
pub fn trace_ray(system: &OpticalSystem, path: &RayPath, wavelength_nm: f64, ray: Ray) -> RayTrace {
    PreparedPath::new(system, path, wavelength_nm).trace(ray)
}
