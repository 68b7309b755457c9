//! The packet tracer's loop: a batch of rays goes through the path event by event, four
//! lanes at a time, with the scalar tracer's operations in the scalar tracer's order on
//! every lane ([`crate::sequential_trace`] is the reference it is tested against).
//!
//! Event-major order keeps each event's constants in registers for the whole batch, and
//! rays that end (miss, TIR) are compacted out of the columns after the event that ended
//! them, so the packets after it stay full. Clipped rays go on (their unbounded outputs are
//! part of the result), exactly as in the scalar tracer.

use crate::fresnel::interface_reflectance;
use crate::ray_path::{Interaction, PathEnd};
use crate::ray_trace_result::{RayOutputs, RayStatus, RayTrace};
use crate::sequential_trace::{PreparedEvent, PreparedPath, Ray};
use crate::vector3::Vector3;

use super::lane_cosine::PhaseCosine;
use super::lanes::{lane_clamp, lane_max, lane_min, Lanes, PortableLanes};
use super::ray_columns::{RayColumns, LANES, NO_CLIP};

/// Rays per batch: the columns of one batch (12 f64 columns) stay in the L1 cache.
pub(crate) const BATCH_RAYS: usize = 256;

/// Backward tolerance of the surface intersection, mm (as in `surface_intersection`).
const BACKWARD_TOLERANCE_MM: f64 = 1e-9;

/// The status a ray ends with at `status`, given its first clip so far.
fn ended(status: RayStatus, first_clip: f64) -> RayTrace {
    RayTrace {
        status: clip_status(first_clip).unwrap_or(status),
        unbounded_status: status,
        outputs: None,
    }
}

/// `Clipped` at the recorded interface, if any.
fn clip_status(first_clip: f64) -> Option<RayStatus> {
    (first_clip != NO_CLIP).then_some(RayStatus::Clipped {
        interface: first_clip as usize,
    })
}

/// A placeholder every traced ray overwrites.
pub(crate) const UNTRACED: RayTrace = RayTrace {
    status: RayStatus::ReachedSensor,
    unbounded_status: RayStatus::ReachedSensor,
    outputs: None,
};

/// Traces `rays` along `path` on this thread with the lanes `L`; `out` has one entry per ray.
#[inline(always)]
fn trace_batches<L: Lanes, C: PhaseCosine>(
    path: &PreparedPath,
    rays: &[Ray],
    out: &mut [RayTrace],
) {
    let mut columns = RayColumns::with_capacity(BATCH_RAYS.min(rays.len()));
    let mut alive = vec![true; BATCH_RAYS];
    for (batch, results) in rays.chunks(BATCH_RAYS).zip(out.chunks_mut(BATCH_RAYS)) {
        columns.start(batch);
        alive.fill(true);
        for event in &path.events {
            if columns.live == 0 {
                break;
            }
            if trace_event::<L, C>(path, event, &mut columns, results, &mut alive) {
                columns.compact(&alive);
                alive[..columns.live].fill(true);
            }
        }
        finish(path, &columns, results);
    }
}

/// One event for every live ray. Rays that end here get their result in `results` and are
/// flagged dead in `alive`; returns true when any did.
#[inline(always)]
fn trace_event<L: Lanes, C: PhaseCosine>(
    path: &PreparedPath,
    event: &PreparedEvent,
    columns: &mut RayColumns,
    results: &mut [RayTrace],
    alive: &mut [bool],
) -> bool {
    let live = columns.live;
    let mut any_ended = false;
    let vertex_z = L::splat(event.vertex_z_mm);
    let zero = L::splat(0.0);
    let one = L::splat(1.0);
    let interface = L::splat(event.interface as f64);
    for start in (0..live).step_by(LANES) {
        let in_batch = (1u32 << (live - start).min(LANES)) - 1;
        let px = L::load(&columns.position[0][start..]);
        let py = L::load(&columns.position[1][start..]);
        let pz = L::load(&columns.position[2][start..]);
        let dx = L::load(&columns.direction[0][start..]);
        let dy = L::load(&columns.direction[1][start..]);
        let dz = L::load(&columns.direction[2][start..]);
        // Propagate to the interface, on the cap through its vertex.
        let local_z = pz - vertex_z;
        let (hit, [x, y, z], [nx, ny, nz]) = if event.radius_mm == 0.0 {
            let t = -local_z / dz;
            let hit = L::and(t.ge(L::splat(-BACKWARD_TOLERANCE_MM)), t.is_finite());
            (
                hit,
                [px + dx * t, py + dy * t, pz + dz * t],
                [zero, zero, L::splat(-1.0)],
            )
        } else {
            intersect_sphere(px, py, local_z, dx, dy, dz, event.radius_mm, vertex_z)
        };
        let hit_bits = L::bits(hit) & in_batch;
        // Aperture tests: the stop records (x_a, y_a); other rims feed ρ.
        let height_squared = x * x + y * y;
        let ratio_squared = height_squared * L::splat(event.inverse_semi_aperture_squared);
        if event.is_stop {
            let seen = L::load(&columns.stop_seen[start..]);
            let first = L::and_not(hit, seen.eq(one));
            let semi_aperture = L::splat(event.semi_aperture_mm);
            let sx = L::load(&columns.stop_normalized[0][start..]);
            let sy = L::load(&columns.stop_normalized[1][start..]);
            L::select(first, x / semi_aperture, sx).store(&mut columns.stop_normalized[0][start..]);
            L::select(first, y / semi_aperture, sy).store(&mut columns.stop_normalized[1][start..]);
            L::select(first, one, seen).store(&mut columns.stop_seen[start..]);
        } else {
            let group = &mut columns.rim_ratio_squared[event.rim_group];
            let rho = L::load(&group[start..]);
            L::select(hit, lane_max(rho, ratio_squared), rho).store(&mut group[start..]);
        }
        let clip = L::load(&columns.first_clip[start..]);
        let first_clip = L::and(
            L::and(hit, ratio_squared.gt(one)),
            clip.eq(L::splat(NO_CLIP)),
        );
        // Rays that missed end with the clip they had before this interface.
        let missed_bits = in_batch & !hit_bits;
        if missed_bits != 0 {
            any_ended = true;
            end_lanes(columns, start, missed_bits, results, alive, |_| {
                RayStatus::Missed {
                    interface: event.interface,
                }
            });
        }
        L::select(first_clip, interface, clip).store(&mut columns.first_clip[start..]);
        x.store(&mut columns.position[0][start..]);
        y.store(&mut columns.position[1][start..]);
        z.store(&mut columns.position[2][start..]);
        if event.is_transparent {
            continue;
        }
        // Orient the normal against the incoming direction.
        let cos_raw = -(dx * nx + dy * ny + dz * nz);
        let flip = cos_raw.lt(zero);
        let nx = L::select(flip, -nx, nx);
        let ny = L::select(flip, -ny, ny);
        let nz = L::select(flip, -nz, nz);
        let cos = L::select(flip, -cos_raw, cos_raw);
        let reflectance = reflectance_lanes::<L, C>(event, cos, hit_bits, path.wavelength_nm);
        let tau = L::load(&columns.transmittance[start..]);
        let (ex, ey, ez, tau) = match event.interaction {
            Interaction::Reflect => {
                let twice = L::splat(2.0) * cos;
                (
                    dx + nx * twice,
                    dy + ny * twice,
                    dz + nz * twice,
                    tau * reflectance,
                )
            }
            Interaction::Refract => {
                let eta = event.n_incident / event.n_other;
                let k = one - L::splat(eta * eta) * (one - cos * cos);
                let tir_bits = L::bits(k.lt(zero)) & hit_bits;
                if tir_bits != 0 {
                    any_ended = true;
                    end_lanes(columns, start, tir_bits, results, alive, |_| {
                        RayStatus::TotalInternalReflection {
                            interface: event.interface,
                        }
                    });
                }
                let eta_lanes = L::splat(eta);
                let bend = eta_lanes * cos - k.sqrt();
                (
                    dx * eta_lanes + nx * bend,
                    dy * eta_lanes + ny * bend,
                    dz * eta_lanes + nz * bend,
                    tau * (one - reflectance),
                )
            }
        };
        ex.store(&mut columns.direction[0][start..]);
        ey.store(&mut columns.direction[1][start..]);
        ez.store(&mut columns.direction[2][start..]);
        tau.store(&mut columns.transmittance[start..]);
    }
    any_ended
}

/// Ends the lanes of `bits` in the packet at `start` with `status(lane)` and their recorded
/// clip, and flags them dead.
fn end_lanes(
    columns: &RayColumns,
    start: usize,
    bits: u32,
    results: &mut [RayTrace],
    alive: &mut [bool],
    status: impl Fn(usize) -> RayStatus,
) {
    for lane in 0..LANES {
        if bits & (1 << lane) != 0 {
            let i = start + lane;
            if alive[i] {
                results[columns.ray[i] as usize] = ended(status(lane), columns.first_clip[i]);
                alive[i] = false;
            }
        }
    }
}

/// The sphere through the vertex with centre (0, 0, R), met on its vertex cap (as
/// `surface_intersection::intersect_surface`): the hit mask, the point and the normal.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn intersect_sphere<L: Lanes>(
    px: L,
    py: L,
    local_z: L,
    dx: L,
    dy: L,
    dz: L,
    radius_mm: f64,
    vertex_z: L,
) -> (L::Mask, [L; 3], [L; 3]) {
    let r = L::splat(radius_mm);
    let half_b = (px * dx + py * dy + local_z * dz) - r * dz;
    let c = (px * px + py * py + local_z * local_z) - L::splat(2.0 * radius_mm) * local_z;
    let discriminant = half_b * half_b - c;
    let real = discriminant.ge(L::splat(0.0));
    let root = discriminant.sqrt();
    let q = -(half_b + half_b.signum() * root);
    let other = L::select(q.ne(L::splat(0.0)), c / q, -half_b);
    let swap = q.gt(other);
    let near = L::select(swap, other, q);
    let far = L::select(swap, q, other);
    let one = L::splat(1.0);
    let local = [px, py, local_z];
    let direction = [dx, dy, dz];
    let (near_ok, near_point) = on_vertex_cap(local, direction, near, r);
    let (far_ok, far_point) = on_vertex_cap(local, direction, far, r);
    let hit = L::and(real, L::or(near_ok, far_ok));
    let x = L::select(near_ok, near_point[0], far_point[0]);
    let y = L::select(near_ok, near_point[1], far_point[1]);
    let z = L::select(near_ok, near_point[2], far_point[2]);
    let inverse_r = L::splat(1.0 / radius_mm);
    (
        hit,
        [x, y, z + vertex_z],
        [x * inverse_r, y * inverse_r, z * inverse_r - one],
    )
}

/// Whether the candidate distance `t` is accepted and meets the vertex cap of the sphere of
/// radius `r` (local frame: vertex at the origin), and the local point there.
#[inline(always)]
fn on_vertex_cap<L: Lanes>(local: [L; 3], direction: [L; 3], t: L, r: L) -> (L::Mask, [L; 3]) {
    let accepted = L::and(t.ge(L::splat(-BACKWARD_TOLERANCE_MM)), t.is_finite());
    let point = [
        local[0] + direction[0] * t,
        local[1] + direction[1] * t,
        local[2] + direction[2] * t,
    ];
    (L::and(accepted, (point[2] / r).lt(L::splat(1.0))), point)
}

/// The Airy sum |r|² of one polarization from its amplitude coefficients r₀₁, r₁₂ and cos δ
/// (as `fresnel::coated_reflectance_propagating` sums it).
#[inline(always)]
fn airy_reflectance<L: Lanes>(r01: L, r12: L, cos_delta: L) -> L {
    let cross = L::splat(2.0) * r01 * r12 * cos_delta;
    (r01 * r01 + r12 * r12 + cross) / (L::splat(1.0) + r01 * r01 * r12 * r12 + cross)
}

/// Fresnel reflectance of `event` at incidence cosines `cos` (the scalar tracer's
/// `reflectance_of` on every lane of `live_bits`); lanes outside the real-film formula take
/// the scalar function itself.
#[inline(always)]
fn reflectance_lanes<L: Lanes, C: PhaseCosine>(
    event: &PreparedEvent,
    cos: L,
    live_bits: u32,
    wavelength_nm: f64,
) -> L {
    let zero = L::splat(0.0);
    let one = L::splat(1.0);
    let n1 = L::splat(event.n_incident);
    let n2 = L::splat(event.n_other);
    match &event.film {
        None if event.n_incident == event.n_other => zero,
        None => {
            let cos_i = lane_min(cos.abs(), one);
            let n_sin = n1 * lane_max(one - cos_i * cos_i, zero).sqrt();
            let beyond = n_sin.ge(n2);
            let s = n_sin / n2;
            let cos_t = lane_max(one - s * s, zero).sqrt();
            let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
            let rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
            let r = lane_clamp(L::splat(0.5) * (rs * rs + rp * rp), 0.0, 1.0);
            L::select(beyond, one, r)
        }
        Some(film) => {
            let n_c = L::splat(film.index);
            let cos_0 = lane_min(cos, one);
            let n_sin = n1 * lane_max(one - cos_0 * cos_0, zero).sqrt();
            let propagating = L::and(n_sin.lt(n_c), n_sin.lt(n2));
            let s_c = n_sin / n_c;
            let s_2 = n_sin / n2;
            let cos_c = lane_max(one - s_c * s_c, zero).sqrt();
            let cos_2 = lane_max(one - s_2 * s_2, zero).sqrt();
            let cos_delta = C::cos(L::splat(event.film_phase_scale) * cos_c);
            let r01_s = (n1 * cos_0 - n_c * cos_c) / (n1 * cos_0 + n_c * cos_c);
            let r12_s = (n_c * cos_c - n2 * cos_2) / (n_c * cos_c + n2 * cos_2);
            let r01_p = (n_c * cos_0 - n1 * cos_c) / (n_c * cos_0 + n1 * cos_c);
            let r12_p = (n2 * cos_c - n_c * cos_2) / (n2 * cos_c + n_c * cos_2);
            let r = lane_clamp(
                L::splat(0.5)
                    * (airy_reflectance(r01_s, r12_s, cos_delta)
                        + airy_reflectance(r01_p, r12_p, cos_delta)),
                0.0,
                1.0,
            );
            let other_bits = live_bits & !L::bits(propagating);
            if other_bits == 0 {
                return r;
            }
            let mut values = [0.0; LANES];
            let mut cosines = [0.0; LANES];
            r.store(&mut values);
            cos.store(&mut cosines);
            for lane in 0..LANES {
                if other_bits & (1 << lane) != 0 {
                    values[lane] = interface_reflectance(
                        event.n_incident,
                        event.n_other,
                        cosines[lane],
                        Some(film),
                        wavelength_nm,
                    );
                }
            }
            L::load(&values)
        }
    }
}

/// Propagates the rays still live after the last event to the end plane and writes their
/// results (the scalar tracer's arithmetic, ray by ray).
fn finish(path: &PreparedPath, columns: &RayColumns, results: &mut [RayTrace]) {
    for i in 0..columns.live {
        let position = Vector3::new(
            columns.position[0][i],
            columns.position[1][i],
            columns.position[2][i],
        );
        let direction = Vector3::new(
            columns.direction[0][i],
            columns.direction[1][i],
            columns.direction[2][i],
        );
        let first_clip = columns.first_clip[i];
        let toward_end = match path.end {
            PathEnd::Sensor => direction.z > 0.0,
            PathEnd::ObjectPlane(_) => direction.z < 0.0,
        };
        let result = if toward_end {
            let t = (path.end_plane_z_mm - position.z) / direction.z;
            let end_point = position + direction * t;
            let stop_normalized = if columns.stop_seen[i] == 1.0 {
                [columns.stop_normalized[0][i], columns.stop_normalized[1][i]]
            } else {
                [0.0, 0.0]
            };
            RayTrace {
                status: clip_status(first_clip).unwrap_or(RayStatus::ReachedSensor),
                unbounded_status: RayStatus::ReachedSensor,
                outputs: Some(RayOutputs {
                    stop_normalized,
                    sensor_mm: [end_point.x, end_point.y],
                    transmittance: columns.transmittance[i],
                    rim_ratios_squared: std::array::from_fn(|g| columns.rim_ratio_squared[g][i]),
                    end_point,
                    end_direction: direction,
                }),
            }
        } else {
            ended(
                RayStatus::Missed {
                    interface: path.end_index,
                },
                first_clip,
            )
        };
        results[columns.ray[i] as usize] = result;
    }
}

/// Traces `rays` on this thread with the portable lanes and the film cosine `C`.
pub(crate) fn trace_portable<C: PhaseCosine>(
    path: &PreparedPath,
    rays: &[Ray],
    out: &mut [RayTrace],
) {
    trace_batches::<PortableLanes, C>(path, rays, out);
}

/// Traces `rays` on this thread with AVX2 lanes and the film cosine `C`.
///
/// # Safety
/// The CPU must support AVX2 (`is_x86_feature_detected!("avx2")`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn trace_avx2<C: PhaseCosine>(
    path: &PreparedPath,
    rays: &[Ray],
    out: &mut [RayTrace],
) {
    trace_batches::<super::avx2_lanes::Avx2Lanes, C>(path, rays, out);
}
