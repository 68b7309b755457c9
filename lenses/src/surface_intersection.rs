//! Where a ray meets an interface: a sphere through the vertex, or a plane. The ray meets a
//! sphere on the cap that contains the vertex (DESIGN.md, "Frames"), found with a cancellation-free
//! quadratic so that near-flat surfaces (|R| → ∞) stay exact.

use crate::vector3::Vector3;

/// Rays may start this far (mm) past a surface and still meet it: zero-thickness gaps put
/// the next vertex exactly where the ray starts.
const BACKWARD_TOLERANCE_MM: f64 = 1e-9;

/// A ray–surface hit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceHit {
    /// Distance along the (unit) direction, mm.
    pub distance_mm: f64,
    /// The hit point in the lens frame, mm.
    pub point: Vector3,
    /// Unit surface normal at the point, pointing toward −z on the axis.
    pub normal: Vector3,
}

/// Intersects the ray `origin + t·direction` (unit direction) with the interface whose vertex
/// is at z = `vertex_z_mm` and whose radius is `radius_mm` (0 = flat). `None` when it misses.
pub fn intersect_surface(
    origin: Vector3,
    direction: Vector3,
    vertex_z_mm: f64,
    radius_mm: f64,
) -> Option<SurfaceHit> {
    let local = Vector3::new(origin.x, origin.y, origin.z - vertex_z_mm);
    if radius_mm == 0.0 {
        if direction.z == 0.0 {
            return None;
        }
        let t = -local.z / direction.z;
        if !(t >= -BACKWARD_TOLERANCE_MM && t.is_finite()) {
            return None;
        }
        return Some(SurfaceHit {
            distance_mm: t,
            point: origin + direction * t,
            normal: Vector3::new(0.0, 0.0, -1.0),
        });
    }
    // Sphere through the vertex with centre (0, 0, R): |p|² − 2 R p_z = 0 with p = local + t d.
    // t² + 2 B t + C = 0, B = local·d − R d_z, C = |local|² − 2 R local_z.
    let r = radius_mm;
    let half_b = local.dot(direction) - r * direction.z;
    let c = local.dot(local) - 2.0 * r * local.z;
    let discriminant = half_b * half_b - c;
    if !(discriminant >= 0.0) {
        return None;
    }
    let root = discriminant.sqrt();
    let q = -(half_b + half_b.signum() * root);
    let mut candidates = [q, if q != 0.0 { c / q } else { -half_b }];
    if candidates[0] > candidates[1] {
        candidates.swap(0, 1);
    }
    for t in candidates {
        if !(t >= -BACKWARD_TOLERANCE_MM && t.is_finite()) {
            continue;
        }
        let p = local + direction * t;
        // The vertex cap: the half of the sphere on the vertex side of its centre.
        if p.z / r < 1.0 {
            let inverse_r = 1.0 / r;
            let normal = Vector3::new(p.x * inverse_r, p.y * inverse_r, p.z * inverse_r - 1.0);
            return Some(SurfaceHit {
                distance_mm: t,
                point: Vector3::new(p.x, p.y, p.z + vertex_z_mm),
                normal,
            });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axial_ray_meets_vertex() {
        for r in [50.0, -50.0, 0.0, 1e9] {
            let hit = intersect_surface(
                Vector3::new(0.0, 0.0, -10.0),
                Vector3::new(0.0, 0.0, 1.0),
                5.0,
                r,
            )
            .unwrap();
            assert!((hit.point.z - 5.0).abs() < 1e-12, "R {r}: {:?}", hit.point);
            assert!((hit.normal.z + 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn hits_lie_on_the_sphere_and_on_the_vertex_cap() {
        for r in [20.0, -20.0] {
            for h in [0.0, 3.0, 10.0, 19.0] {
                let hit = intersect_surface(
                    Vector3::new(0.0, h, -100.0),
                    Vector3::new(0.0, 0.0, 1.0),
                    0.0,
                    r,
                )
                .unwrap();
                let centre = Vector3::new(0.0, 0.0, r);
                assert!(((hit.point - centre).length() - r.abs()).abs() < 1e-9);
                let expected_sag = r - r.signum() * (r * r - h * h).sqrt();
                assert!((hit.point.z - expected_sag).abs() < 1e-9, "R {r} h {h}");
            }
            let backward = intersect_surface(
                Vector3::new(0.0, 5.0, 100.0),
                Vector3::new(0.0, 0.0, -1.0),
                0.0,
                r,
            )
            .unwrap();
            let expected_sag = r - r.signum() * (r * r - 25.0f64).sqrt();
            assert!((backward.point.z - expected_sag).abs() < 1e-9);
        }
    }

    #[test]
    fn misses_are_reported() {
        assert!(intersect_surface(
            Vector3::new(0.0, 30.0, -10.0),
            Vector3::new(0.0, 0.0, 1.0),
            0.0,
            20.0
        )
        .is_none());
        assert!(intersect_surface(
            Vector3::new(0.0, 0.0, -10.0),
            Vector3::new(0.0, 1.0, 0.0),
            0.0,
            0.0
        )
        .is_none());
        assert!(intersect_surface(
            Vector3::new(0.0, 0.0, 10.0),
            Vector3::new(0.0, 0.0, 1.0),
            0.0,
            0.0
        )
        .is_none());
    }
}
