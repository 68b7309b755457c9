//! Where a ghost's training blocks come from: traced on demand, or read from a dataset.

use anyhow::{anyhow, Result};
use flarefit_schemas::coefficient_table::SamplingDomain;
use flarefit_schemas::dataset::{DatasetBlock, GhostDataset};
use rayon::prelude::*;

use crate::training::{probe_sampling_domain, trace_zone_block, GhostTracer};

/// The training blocks of one ghost.
pub enum BlockSource<'a> {
    /// Traced on demand: the tracer, each zone's domain, beam angles (rad) and grid size.
    Traced {
        /// The ghost's tracer.
        tracer: GhostTracer,
        /// Sampling domain per zone.
        domains: Vec<SamplingDomain>,
        /// Whether the probe found any valid ray in each zone.
        probed_valid: Vec<bool>,
        /// Beam angle per zone, radians.
        thetas_rad: Vec<f64>,
        /// Samples per side.
        grid: usize,
    },
    /// Read back from `flarefit dataset` output.
    Stored(&'a GhostDataset),
}

impl<'a> BlockSource<'a> {
    /// A traced source: probes every zone's sampling domain (in parallel over zones).
    pub fn traced(
        tracer: GhostTracer,
        zone_angles_deg: &[f64],
        grid: usize,
        probe_grid: usize,
    ) -> BlockSource<'a> {
        let thetas_rad: Vec<f64> = zone_angles_deg.iter().map(|a| a.to_radians()).collect();
        let middle = tracer.paths.len() / 2;
        let probes: Vec<_> = thetas_rad
            .par_iter()
            .map(|&theta| {
                probe_sampling_domain(
                    std::slice::from_ref(&tracer.paths[middle]),
                    theta,
                    tracer.entrance_z_mm,
                    tracer.front_semi_aperture_mm,
                    tracer.sensor_half_mm,
                    probe_grid,
                )
            })
            .collect();
        let domains = probes.iter().map(|p| p.domain).collect();
        let probed_valid = probes
            .iter()
            .map(|p| p.valid_probe_fraction > 0.0)
            .collect();
        BlockSource::Traced {
            tracer,
            domains,
            probed_valid,
            thetas_rad,
            grid,
        }
    }

    /// Number of zones.
    pub fn zone_count(&self) -> usize {
        match self {
            BlockSource::Traced { domains, .. } => domains.len(),
            BlockSource::Stored(dataset) => dataset.zone_angles_deg.len(),
        }
    }

    /// The sampling domain of `zone`.
    pub fn domain(&self, zone: usize) -> Result<SamplingDomain> {
        match self {
            BlockSource::Traced { domains, .. } => domains
                .get(zone)
                .copied()
                .ok_or_else(|| anyhow!("no zone {zone}")),
            BlockSource::Stored(dataset) => dataset
                .block(zone, 0)
                .map(|b| b.domain)
                .ok_or_else(|| anyhow!("dataset has no zone {zone}")),
        }
    }

    /// False when a zone has nothing to fit: for a traced zone, its probe found no valid
    /// ray (so it need not be traced densely); for a stored zone, none of its blocks holds
    /// a valid sample.
    pub fn zone_may_have_data(&self, zone: usize) -> bool {
        match self {
            BlockSource::Traced { probed_valid, .. } => {
                probed_valid.get(zone).copied().unwrap_or(false)
            }
            BlockSource::Stored(dataset) => (0..dataset.wavelengths_nm.len()).any(|w| {
                dataset.block(zone, w).is_some_and(|block| {
                    block
                        .samples
                        .iter()
                        .any(|s| crate::training::sample_classification::is_valid_class(s.class))
                })
            }),
        }
    }

    /// The block of `zone` at `wavelength` (index into the config's wavelengths).
    pub fn block(
        &self,
        zone: usize,
        wavelength: usize,
    ) -> Result<std::borrow::Cow<'_, DatasetBlock>> {
        match self {
            BlockSource::Traced {
                tracer,
                domains,
                thetas_rad,
                grid,
                ..
            } => Ok(std::borrow::Cow::Owned(trace_zone_block(
                tracer,
                zone,
                thetas_rad[zone],
                wavelength,
                domains[zone],
                *grid,
            ))),
            BlockSource::Stored(dataset) => dataset
                .block(zone, wavelength)
                .map(std::borrow::Cow::Borrowed)
                .ok_or_else(|| {
                    anyhow!("dataset has no block for zone {zone}, wavelength {wavelength}")
                }),
        }
    }
}
