//! Where a ghost's training blocks come from: traced on demand, or read from a dataset.

use anyhow::{anyhow, Result};
use flarefit_schemas::coefficient_table::SamplingDomain;
use flarefit_schemas::dataset::{DatasetBlock, GhostDataset};
use rayon::prelude::*;

use super::zone_fit::CONTINUATION_REACH;
use crate::training::rim_group_selection::{rim_interfaces_of, select_rim_groups};
use crate::training::sampling_domain_probe::ProbedDomain;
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

/// Each lit zone's domain grown to the bounding box of its own and its lit neighbours'
/// probed domains. Between two zone centres the runtime evaluates both zones' polynomials
/// at the entrance points where the ghost lies at that angle, which lie between the two
/// zones' regions: each zone's polynomials must hold there too, not only on its own
/// region (with 2° zones heliar-tronnier's (3,1) ghost moves half its size from one zone to
/// the next). Empty zones keep their probe's full-aperture domain.
fn domains_covering_neighbours(probes: &[ProbedDomain]) -> Vec<SamplingDomain> {
    let lit = |z: usize| probes[z].valid_probe_fraction > 0.0;
    (0..probes.len())
        .map(|zone| {
            let mut domain = probes[zone].domain;
            if !lit(zone) {
                return domain;
            }
            for neighbour in [zone.wrapping_sub(1), zone + 1] {
                if neighbour < probes.len() && lit(neighbour) {
                    let other = probes[neighbour].domain;
                    domain.x_min_mm = domain.x_min_mm.min(other.x_min_mm);
                    domain.x_max_mm = domain.x_max_mm.max(other.x_max_mm);
                    domain.y_min_mm = domain.y_min_mm.min(other.y_min_mm);
                    domain.y_max_mm = domain.y_max_mm.max(other.y_max_mm);
                }
            }
            domain
        })
        .collect()
}

/// A lit zone's domain grown by its own size on every side: where the neighbouring zone's
/// sliver of the ghost is looked for.
fn grown_window(domain: &SamplingDomain) -> SamplingDomain {
    let width = domain.x_max_mm - domain.x_min_mm;
    let height = domain.y_max_mm - domain.y_min_mm;
    SamplingDomain {
        x_min_mm: domain.x_min_mm - width,
        x_max_mm: domain.x_max_mm + width,
        y_min_mm: domain.y_min_mm - height,
        y_max_mm: domain.y_max_mm + height,
    }
}

/// The probe of one zone of `tracer`'s ghost at beam angle `theta_rad`, over the front
/// aperture (`window` `None`) or over `window`.
pub(crate) fn probe_zone(
    tracer: &GhostTracer,
    theta_rad: f64,
    probe_grid: usize,
    window: Option<SamplingDomain>,
) -> ProbedDomain {
    probe_sampling_domain(
        &tracer.paths,
        theta_rad,
        tracer.entrance_z_mm,
        tracer.front_semi_aperture_mm,
        tracer.front_surface_depth_mm,
        tracer.sensor_half_mm,
        probe_grid,
        window,
    )
}

/// The full-aperture probe of every zone at `zone_angles_deg` (degrees), in parallel over
/// zones: what [`BlockSource::from_probes`] starts from. Each zone's probe depends on its
/// angle alone, so probes of a zone grid's subsets can be merged.
pub fn probe_zones(
    tracer: &GhostTracer,
    zone_angles_deg: &[f64],
    probe_grid: usize,
) -> Vec<ProbedDomain> {
    zone_angles_deg
        .par_iter()
        .map(|&angle| probe_zone(tracer, angle.to_radians(), probe_grid, None))
        .collect()
}

impl<'a> BlockSource<'a> {
    /// A traced source: probes every zone's sampling domain (in parallel over zones).
    pub fn traced(
        tracer: GhostTracer,
        zone_angles_deg: &[f64],
        grid: usize,
        probe_grid: usize,
    ) -> BlockSource<'a> {
        let probes = probe_zones(&tracer, zone_angles_deg, probe_grid);
        Self::from_probes(tracer, zone_angles_deg, probes, grid, probe_grid)
    }

    /// A traced source from the full-aperture probes of its zones (`probes[z]` of zone
    /// angle `zone_angles_deg[z]`, as [`probe_zones`] gives them): the same source as
    /// [`BlockSource::traced`] gives.
    pub fn from_probes(
        tracer: GhostTracer,
        zone_angles_deg: &[f64],
        mut probes: Vec<ProbedDomain>,
        grid: usize,
        probe_grid: usize,
    ) -> BlockSource<'a> {
        let thetas_rad: Vec<f64> = zone_angles_deg.iter().map(|a| a.to_radians()).collect();
        let probe = |theta: f64, window: Option<SamplingDomain>| {
            probe_zone(&tracer, theta, probe_grid, window)
        };
        // A ghost that narrows to a sliver as it fades out can fall between the full probe's
        // rays: probe an empty zone next to a lit one again, densely, around the lit zone's
        // domain, forwards then backwards so a run of slivers is followed.
        let zones = probes.len();
        let order: Vec<(usize, usize)> = (1..zones)
            .map(|z| (z, z - 1))
            .chain((0..zones.saturating_sub(1)).rev().map(|z| (z, z + 1)))
            .collect();
        for (zone, neighbour) in order {
            if probes[zone].valid_probe_fraction > 0.0
                || probes[neighbour].valid_probe_fraction == 0.0
            {
                continue;
            }
            let retry = probe(
                thetas_rad[zone],
                Some(grown_window(&probes[neighbour].domain)),
            );
            if retry.valid_probe_fraction > 0.0 {
                probes[zone] = retry;
            }
        }
        let mut domains = domains_covering_neighbours(&probes);
        // A zone the ghost has left, within `CONTINUATION_REACH` zones of a lit one, is
        // traced over the nearest lit zone's domain (the one below on a tie): its block holds
        // the ghost's continued (clipped) rays, which the fitter continues the lit zone's
        // polynomials with (`zone_fit::fit_zone_continuation`).
        let lit = |z: usize| probes[z].valid_probe_fraction > 0.0;
        for zone in 0..zones {
            if lit(zone) {
                continue;
            }
            let nearest_lit = (1..=CONTINUATION_REACH)
                .flat_map(|distance| [zone.wrapping_sub(distance), zone + distance])
                .find(|&n| n < zones && lit(n));
            if let Some(neighbour) = nearest_lit {
                domains[zone] = domains[neighbour];
            }
        }
        let probed_valid: Vec<bool> = probes
            .iter()
            .map(|p| p.valid_probe_fraction > 0.0)
            .collect();
        // The rims that decide the ghost's clipped edge, over the zones it lights.
        let lit_zones: Vec<(f64, SamplingDomain)> = (0..zones)
            .filter(|&zone| probed_valid[zone])
            .map(|zone| (thetas_rad[zone], domains[zone]))
            .collect();
        let groups = select_rim_groups(&tracer, &lit_zones);
        let tracer = tracer.with_rim_groups(groups);
        BlockSource::Traced {
            tracer,
            domains,
            probed_valid,
            thetas_rad,
            grid,
        }
    }

    /// The interface of each dedicated rim-ratio output of the blocks (as
    /// `GhostTable::rim_interfaces`).
    pub fn rim_interfaces(
        &self,
    ) -> [u16; flarefit_schemas::coefficient_table::DEDICATED_RIM_COUNT] {
        match self {
            BlockSource::Traced { tracer, .. } => rim_interfaces_of(&tracer.rim_groups),
            BlockSource::Stored(dataset) => dataset.rim_interfaces,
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
