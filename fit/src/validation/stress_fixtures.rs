//! Fixtures of the stress suite: the small fit config its refits use, the brightest
//! ghosts of a lens, and synthetic lens files at the edges of validity.

use anyhow::{Context, Result};
use flarefit_lenses::ghost_intensity::estimate_ghost_intensity;
use flarefit_lenses::{enumerate_ghosts, GhostRule, OpticalSystem};
use flarefit_schemas::fit_config::{FitConfig, ZoneConfig, ZoneRefinementConfig};
use flarefit_schemas::lens::parse_lens_file;

use crate::lens_argument::ResolvedLens;

/// The small config of the stress suite's fits: `zones` zones over 0 to `max_deg`, a 20²
/// training grid, quick-preset search.
pub fn stress_fit_config(max_deg: f64, zones: usize) -> FitConfig {
    let mut config = FitConfig::quick_preset();
    config.zones = ZoneConfig {
        min_deg: 0.0,
        max_deg,
        count: zones,
        // The stress cases hold the fit to its bounds at these few zones: none added.
        refine: ZoneRefinementConfig {
            max_added_zones: 0,
            ..ZoneRefinementConfig::default()
        },
    };
    config.grid = 20;
    config.probe_grid = 16;
    config.search.selection_zones = zones.min(2);
    config.search.selection_samples = 300;
    config
}

/// The `count` brightest ghosts (a, b) of `system`, by the on-axis intensity estimate at
/// 550 nm, brightest first.
pub fn brightest_ghosts(system: &OpticalSystem, count: usize) -> Vec<[u16; 2]> {
    let mut ghosts: Vec<(f64, [u16; 2])> = enumerate_ghosts(system, GhostRule::SameSideOfStop)
        .into_iter()
        .map(|g| {
            let estimate = estimate_ghost_intensity(system, g, 550.0, 12);
            (estimate.relative_irradiance, [g.a as u16, g.b as u16])
        })
        .collect();
    ghosts.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    ghosts.into_iter().take(count).map(|(_, g)| g).collect()
}

/// A lens from TOML text (`name` names it in errors).
pub fn lens_from_toml(source: &str, name: &str) -> Result<ResolvedLens> {
    let file = parse_lens_file(source, name).map_err(|e| anyhow::anyhow!("{e}"))?;
    let system =
        OpticalSystem::from_lens_file(&file, None).with_context(|| format!("lens `{name}`"))?;
    Ok(ResolvedLens {
        file,
        position: None,
        system,
    })
}

/// A six-interface lens with a near-flat front (R = 10⁵ mm), a cemented interface between
/// two glasses whose indices differ by 2·10⁻⁴ (reflectance ≈ 4·10⁻⁹), a strongly curved
/// rear (R = −9 mm at an 8 mm semi-aperture), a stop and a positive rear element.
pub const CURVATURE_EXTREMES_LENS: &str = r#"
format = "flarefit-lens"
format_version = 1
name = "stress-curvatures"
description = "stress suite: near-flat, strongly curved and nearly index-matched cemented surfaces"

[provenance]
source = "synthetic: flarefit stress suite (fit/src/validation/stress_fixtures.rs)"

[sensor]
width_mm = 36.0
height_mm = 24.0

[[interface]]
radius_mm = 100000.0
thickness_mm = 4.0
semi_aperture_mm = 8.0
n_d = 1.5168
v_d = 64.17

[[interface]]
radius_mm = -40.0
thickness_mm = 4.0
semi_aperture_mm = 8.0
n_d = 1.517
v_d = 64.17

[[interface]]
radius_mm = -9.0
thickness_mm = 3.0
semi_aperture_mm = 8.0

[[interface]]
radius_mm = 0.0
thickness_mm = 3.0
semi_aperture_mm = 5.0
stop = true

[[interface]]
radius_mm = 20.0
thickness_mm = 4.0
semi_aperture_mm = 7.0
n_d = 1.6
v_d = 40.0

[[interface]]
radius_mm = -60.0
thickness_mm = 30.0
semi_aperture_mm = 7.0
"#;
