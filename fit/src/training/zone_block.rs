//! Tracing the training block of one ghost, zone and wavelength: a grid of rays over the
//! zone's sampling domain, each with its normalized inputs, exact outputs and class.

use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::RIM_GROUP_COUNT;
use flarefit_lenses::{
    trace_packets_with, Ghost, OpticalSystem, PacketLanes, PreparedPath, Ray, RayPath, RayTrace,
    RimGroups,
};
use flarefit_schemas::coefficient_table::RIM_RATIO_COUNT;
use flarefit_schemas::coefficient_table::{SamplingDomain, OUTPUT_COUNT};

// The tracer reports one ratio per rim group, and the table stores one output per group.
const _: () = assert!(RIM_GROUP_COUNT == RIM_RATIO_COUNT);
use flarefit_schemas::dataset::{DatasetBlock, DatasetSample};

use super::rim_group_selection::rim_semi_apertures_mm;
use super::sample_classification::classify_trace;
use super::trace_clock::TraceClock;

/// How training grids are traced. Both give the same rays bit for bit (the packet tracer is
/// tested against the scalar one), so the table's bytes do not depend on the choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrainingTracer {
    /// Ray by ray with the scalar tracer (the reference).
    Scalar,
    /// The packet tracer on the given lanes.
    Packets(PacketLanes),
}

impl TrainingTracer {
    /// The packet tracer on the widest lanes this CPU has.
    pub fn fastest() -> TrainingTracer {
        TrainingTracer::Packets(PacketLanes::detected())
    }

    /// Traces `rays` along `path` on this thread.
    pub fn trace(self, path: &PreparedPath, rays: &[Ray]) -> Vec<RayTrace> {
        match self {
            TrainingTracer::Scalar => rays.iter().map(|ray| path.trace(*ray)).collect(),
            TrainingTracer::Packets(lanes) => trace_packets_with(path, rays, lanes),
        }
    }
}

/// Everything needed to trace one ghost at every configured wavelength.
pub struct GhostTracer {
    /// The ghost.
    pub ghost: Ghost,
    /// Its path resolved at each wavelength, in the config's order.
    pub paths: Vec<PreparedPath>,
    /// The entrance plane, mm.
    pub entrance_z_mm: f64,
    /// Front clear semi-aperture, mm.
    pub front_semi_aperture_mm: f64,
    /// Axial depth of the first surface within its clear aperture, mm: from the entrance
    /// plane to the surface's farthest point (|sag at the rim|). A tilted ray entering
    /// below the aperture can still reach the surface inside it.
    pub front_surface_depth_mm: f64,
    /// Half width and half height of the sensor, mm.
    pub sensor_half_mm: [f64; 2],
    /// How the training grids are traced.
    pub tracer: TrainingTracer,
    /// Clear semi-aperture of every interface whose rim clips, mm (`None`: the stop).
    pub rim_semi_apertures_mm: Vec<Option<f64>>,
    /// Which rim-ratio output each rim reports to (the paths are prepared with them).
    pub rim_groups: RimGroups,
    /// Thread-seconds spent tracing training grids so far.
    pub trace_clock: TraceClock,
}

impl GhostTracer {
    /// Prepares `ghost` of `system` at `wavelengths_nm`, tracing with the fastest tracer.
    pub fn new(system: &OpticalSystem, ghost: Ghost, wavelengths_nm: &[f64]) -> GhostTracer {
        Self::with_tracer(system, ghost, wavelengths_nm, TrainingTracer::fastest())
    }

    /// Prepares `ghost` of `system` at `wavelengths_nm`, tracing with `tracer`.
    pub fn with_tracer(
        system: &OpticalSystem,
        ghost: Ghost,
        wavelengths_nm: &[f64],
        tracer: TrainingTracer,
    ) -> GhostTracer {
        let path = RayPath::ghost(system.interface_count(), ghost);
        GhostTracer {
            ghost,
            paths: wavelengths_nm
                .iter()
                .map(|&w| PreparedPath::new(system, &path, w))
                .collect(),
            entrance_z_mm: system.entrance_plane_z_mm(),
            front_semi_aperture_mm: system.interfaces[0].semi_aperture_mm,
            front_surface_depth_mm: system
                .sag_mm(0, system.interfaces[0].semi_aperture_mm)
                .abs(),
            sensor_half_mm: [
                0.5 * system.sensor_size_mm[0],
                0.5 * system.sensor_size_mm[1],
            ],
            tracer,
            rim_semi_apertures_mm: rim_semi_apertures_mm(system),
            rim_groups: RimGroups::shared(system.interface_count()),
            trace_clock: TraceClock::default(),
        }
    }

    /// This tracer with its paths reporting their rim ratios in `groups`.
    pub fn with_rim_groups(mut self, groups: RimGroups) -> GhostTracer {
        self.paths = self
            .paths
            .into_iter()
            .map(|path| path.with_rim_groups(&groups))
            .collect();
        self.rim_groups = groups;
        self
    }
}

/// The entrance-plane position (mm) of grid sample (column, row) of an n × n grid that spans
/// `domain` edge to edge.
pub fn grid_position_mm(domain: &SamplingDomain, n: usize, column: usize, row: usize) -> [f64; 2] {
    let fraction = |i: usize| {
        if n <= 1 {
            0.5
        } else {
            i as f64 / (n - 1) as f64
        }
    };
    let x = domain.x_min_mm as f64
        + (domain.x_max_mm as f64 - domain.x_min_mm as f64) * fraction(column);
    let y =
        domain.y_min_mm as f64 + (domain.y_max_mm as f64 - domain.y_min_mm as f64) * fraction(row);
    [x, y]
}

/// Traces the n × n block of zone `zone` (beam at `theta_rad`) at wavelength `wavelength`.
/// Samples are row-major (row along y). Outputs of rays without outputs are NaN.
///
/// The lens is rotationally symmetric and the beam lies in the y–z plane, so the ray
/// entering at (−x, y) is the mirror image of the ray at (x, y): its x outputs (x_a, x_s)
/// change sign and the others are equal. When the domain is symmetric in x (the probe
/// always makes it so), only the columns with x ≤ 0 (and the middle one) are traced and the
/// others are their mirror images, which halves the tracing.
pub fn trace_zone_block(
    tracer: &GhostTracer,
    zone: usize,
    theta_rad: f64,
    wavelength: usize,
    domain: SamplingDomain,
    n: usize,
) -> DatasetBlock {
    let symmetric = domain.x_min_mm == -domain.x_max_mm;
    let traced_columns = if symmetric { n.div_ceil(2) } else { n };
    let entrances: Vec<[f64; 2]> = (0..n)
        .flat_map(|row| (0..traced_columns).map(move |column| (column, row)))
        .map(|(column, row)| grid_position_mm(&domain, n, column, row))
        .collect();
    let rays: Vec<Ray> = entrances
        .iter()
        .map(|&[x, y]| beam_ray(theta_rad, tracer.entrance_z_mm, x, y))
        .collect();
    let path = &tracer.paths[wavelength];
    let traces = tracer.trace_clock.time(|| tracer.tracer.trace(path, &rays));
    let traced: Vec<DatasetSample> = entrances
        .iter()
        .zip(&traces)
        .map(|(&entrance_mm, trace)| sample_of_trace(tracer, &domain, entrance_mm, trace))
        .collect();
    let mut samples = Vec::with_capacity(n * n);
    for traced_row in traced.chunks(traced_columns) {
        for column in 0..n {
            if column < traced_columns {
                samples.push(traced_row[column]);
            } else {
                samples.push(mirrored_sample(&traced_row[n - 1 - column], &domain));
            }
        }
    }
    DatasetBlock {
        zone: zone as u16,
        wavelength: wavelength as u16,
        domain,
        grid: n as u16,
        samples,
    }
}

/// One traced training sample entering at `entrance_mm` (mm on the entrance plane), at
/// beam angle `theta_rad` and wavelength index `wavelength`.
pub fn traced_sample(
    tracer: &GhostTracer,
    theta_rad: f64,
    wavelength: usize,
    domain: &SamplingDomain,
    entrance_mm: [f64; 2],
) -> DatasetSample {
    let trace = tracer.paths[wavelength].trace(beam_ray(
        theta_rad,
        tracer.entrance_z_mm,
        entrance_mm[0],
        entrance_mm[1],
    ));
    sample_of_trace(tracer, domain, entrance_mm, &trace)
}

/// The training sample of the ray that entered at `entrance_mm` and gave `trace`.
fn sample_of_trace(
    tracer: &GhostTracer,
    domain: &SamplingDomain,
    entrance_mm: [f64; 2],
    trace: &RayTrace,
) -> DatasetSample {
    let class = classify_trace(trace, tracer.sensor_half_mm);
    let outputs = match trace.outputs {
        Some(o) if class.has_outputs() => [
            o.stop_normalized[0],
            o.stop_normalized[1],
            o.sensor_mm[0],
            o.sensor_mm[1],
            o.transmittance,
            o.rim_ratios_squared[0],
            o.rim_ratios_squared[1],
            o.rim_ratios_squared[2],
            o.rim_ratios_squared[3],
        ],
        _ => [f64::NAN; OUTPUT_COUNT],
    };
    DatasetSample {
        entrance_mm,
        inputs: domain.normalized_inputs(entrance_mm[0], entrance_mm[1]),
        outputs,
        class,
    }
}

/// The sample of the ray mirrored in x: x inputs and x outputs negated, class unchanged.
fn mirrored_sample(sample: &DatasetSample, domain: &SamplingDomain) -> DatasetSample {
    let entrance_mm = [-sample.entrance_mm[0], sample.entrance_mm[1]];
    let mut outputs = sample.outputs;
    outputs[0] = -outputs[0];
    outputs[2] = -outputs[2];
    DatasetSample {
        entrance_mm,
        inputs: domain.normalized_inputs(entrance_mm[0], entrance_mm[1]),
        outputs,
        class: sample.class,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flarefit_lenses::library::load_library_lens;

    /// The mirrored half of a symmetric block equals tracing those rays directly.
    #[test]
    fn mirrored_columns_match_direct_tracing() {
        let file = load_library_lens("heliar-tronnier").unwrap();
        let system = OpticalSystem::from_lens_file(&file, None).unwrap();
        let ghost = Ghost { a: 3, b: 2 };
        let tracer = GhostTracer::new(&system, ghost, &[550.0]);
        let domain = SamplingDomain {
            x_min_mm: -14.0,
            x_max_mm: 14.0,
            y_min_mm: -16.0,
            y_max_mm: 12.0,
        };
        let theta = 12f64.to_radians();
        let n = 9;
        let block = trace_zone_block(&tracer, 0, theta, 0, domain, n);
        let mut compared = 0;
        for (index, sample) in block.samples.iter().enumerate() {
            let direct = traced_sample(&tracer, theta, 0, &domain, sample.entrance_mm);
            assert_eq!(direct.class, sample.class, "sample {index}");
            for (a, b) in direct.outputs.iter().zip(&sample.outputs) {
                assert!(
                    (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-9,
                    "sample {index}: {a} vs {b}"
                );
            }
            compared += usize::from(direct.class.has_outputs());
        }
        assert!(compared > n * n / 4, "only {compared} samples with outputs");
        let expected_x = grid_position_mm(&domain, n, n - 1, 0)[0];
        assert!((block.samples[n - 1].entrance_mm[0] - expected_x).abs() < 1e-12);
    }

    /// The packet tracer and the scalar tracer give the same block, bit for bit.
    #[test]
    fn packet_and_scalar_tracers_give_the_same_block() {
        let file = load_library_lens("heliar-tronnier").unwrap();
        let system = OpticalSystem::from_lens_file(&file, None).unwrap();
        let ghost = Ghost { a: 4, b: 0 };
        let domain = SamplingDomain {
            x_min_mm: -15.0,
            x_max_mm: 15.0,
            y_min_mm: -18.0,
            y_max_mm: 14.0,
        };
        let theta = 20f64.to_radians();
        let scalar = GhostTracer::with_tracer(&system, ghost, &[480.0], TrainingTracer::Scalar);
        let packets = GhostTracer::with_tracer(
            &system,
            ghost,
            &[480.0],
            TrainingTracer::Packets(PacketLanes::Portable),
        );
        let a = trace_zone_block(&scalar, 0, theta, 0, domain, 17);
        let b = trace_zone_block(&packets, 0, theta, 0, domain, 17);
        let fastest = GhostTracer::new(&system, ghost, &[480.0]);
        let c = trace_zone_block(&fastest, 0, theta, 0, domain, 17);
        let bits = |block: &DatasetBlock| -> Vec<u64> {
            block
                .samples
                .iter()
                .flat_map(|s| s.outputs.iter().chain(&s.inputs).map(|v| v.to_bits()))
                .collect()
        };
        assert_eq!(bits(&a), bits(&b));
        assert_eq!(bits(&a), bits(&c));
        assert!(a
            .samples
            .iter()
            .zip(&b.samples)
            .all(|(x, y)| x.class == y.class));
        assert!(a.samples.iter().any(|s| s.class.has_outputs()));
        assert!(a.samples.iter().any(|s| !s.class.has_outputs()));
        assert!(scalar.trace_clock.seconds() > 0.0 && packets.trace_clock.seconds() > 0.0);
    }
}
