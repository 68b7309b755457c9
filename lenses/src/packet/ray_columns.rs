//! The state of a batch of rays in structure-of-arrays form: one column per quantity, the
//! live rays packed at the front so that every packet of four lanes is full but the last.
//! When rays end (miss, TIR) the columns are compacted in order, so ended rays cost the
//! events after them nothing.

use crate::sequential_trace::Ray;

/// Lanes per packet.
pub(crate) const LANES: usize = 4;

/// "No clip yet" in the `first_clip` column (interfaces are ≥ 0).
pub(crate) const NO_CLIP: f64 = -1.0;

/// Columns of the live rays of one batch (lens frame, mm; directions unit vectors).
pub(crate) struct RayColumns {
    /// Position x, y, z, mm.
    pub(crate) position: [Vec<f64>; 3],
    /// Unit direction x, y, z.
    pub(crate) direction: [Vec<f64>; 3],
    /// τ so far.
    pub(crate) transmittance: Vec<f64>,
    /// Largest (height / semi-aperture)² over the non-stop interfaces so far, per rim group.
    pub(crate) rim_ratio_squared: [Vec<f64>; crate::RIM_GROUP_COUNT],
    /// (x_a, y_a) of the first stop crossing (valid where `stop_seen` is 1).
    pub(crate) stop_normalized: [Vec<f64>; 2],
    /// 1 once the ray has crossed the stop, else 0.
    pub(crate) stop_seen: Vec<f64>,
    /// The first clipping interface, or [`NO_CLIP`].
    pub(crate) first_clip: Vec<f64>,
    /// Each live ray's index in the batch.
    pub(crate) ray: Vec<u32>,
    /// Live rays (the columns hold `live` values, padded to a whole packet).
    pub(crate) live: usize,
}

impl RayColumns {
    /// Columns for batches of up to `capacity` rays.
    pub(crate) fn with_capacity(capacity: usize) -> RayColumns {
        let padded = capacity.div_ceil(LANES) * LANES;
        let column = || vec![0.0; padded];
        RayColumns {
            position: [column(), column(), column()],
            direction: [column(), column(), column()],
            transmittance: column(),
            rim_ratio_squared: std::array::from_fn(|_| column()),
            stop_normalized: [column(), column()],
            stop_seen: column(),
            first_clip: column(),
            ray: vec![0; padded],
            live: 0,
        }
    }

    /// Loads `rays` (at most the capacity) as fresh rays, directions normalized exactly as
    /// the scalar tracer normalizes them.
    pub(crate) fn start(&mut self, rays: &[Ray]) {
        for (i, ray) in rays.iter().enumerate() {
            let direction = ray.direction.normalized();
            let origin = ray.origin;
            self.position[0][i] = origin.x;
            self.position[1][i] = origin.y;
            self.position[2][i] = origin.z;
            self.direction[0][i] = direction.x;
            self.direction[1][i] = direction.y;
            self.direction[2][i] = direction.z;
            self.transmittance[i] = 1.0;
            self.rim_ratio_squared.iter_mut().for_each(|c| c[i] = 0.0);
            self.stop_normalized[0][i] = 0.0;
            self.stop_normalized[1][i] = 0.0;
            self.stop_seen[i] = 0.0;
            self.first_clip[i] = NO_CLIP;
            self.ray[i] = i as u32;
        }
        self.live = rays.len();
        let padded = self.live.div_ceil(LANES) * LANES;
        for i in self.live..padded {
            self.position.iter_mut().for_each(|c| c[i] = 0.0);
            self.direction.iter_mut().for_each(|c| c[i] = 0.0);
            self.direction[2][i] = 1.0;
        }
    }

    /// Keeps the live rays whose `alive` flag is set, in order, and updates `live`.
    pub(crate) fn compact(&mut self, alive: &[bool]) {
        let live = self.live;
        let mut columns: [&mut Vec<f64>; 15] = {
            let [px, py, pz] = &mut self.position;
            let [dx, dy, dz] = &mut self.direction;
            let [sx, sy] = &mut self.stop_normalized;
            let [r0, r1, r2, r3] = &mut self.rim_ratio_squared;
            [
                px,
                py,
                pz,
                dx,
                dy,
                dz,
                &mut self.transmittance,
                r0,
                r1,
                r2,
                r3,
                sx,
                sy,
                &mut self.stop_seen,
                &mut self.first_clip,
            ]
        };
        let mut kept = 0;
        for i in 0..live {
            if alive[i] {
                if kept != i {
                    for column in columns.iter_mut() {
                        column[kept] = column[i];
                    }
                    self.ray[kept] = self.ray[i];
                }
                kept += 1;
            }
        }
        self.live = kept;
    }
}
