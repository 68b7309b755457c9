//! `flarefit lens ghosts LENS [--json]`: every ghost with an on-axis intensity estimate,
//! brightest first.

use anyhow::Result;
use clap::Args;
use flarefit_lenses::ghost_intensity::estimate_ghost_intensity;
use flarefit_lenses::{enumerate_ghosts, GhostRule};
use rayon::prelude::*;
use serde_json::json;

use crate::lens_argument::resolve_lens_argument;

/// Arguments of `flarefit lens ghosts`.
#[derive(Debug, Args)]
pub struct GhostsArguments {
    /// A lens file path or library name, `@position` for a zoom.
    pub lens: String,
    /// Enumerate every pair of interfaces, not only pairs on one side of the stop.
    #[arg(long)]
    pub all_pairs: bool,
    /// Wavelength of the estimate, nm.
    #[arg(long, default_value_t = 550.0)]
    pub wavelength: f64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Prints the ghost list.
pub fn run(arguments: &GhostsArguments) -> Result<()> {
    let resolved = resolve_lens_argument(&arguments.lens)?;
    let rule = if arguments.all_pairs {
        GhostRule::AllPairs
    } else {
        GhostRule::SameSideOfStop
    };
    let ghosts = enumerate_ghosts(&resolved.system, rule);
    let mut estimates: Vec<_> = ghosts
        .par_iter()
        .map(|&ghost| estimate_ghost_intensity(&resolved.system, ghost, arguments.wavelength, 33))
        .collect();
    estimates.sort_by(|x, y| {
        y.relative_irradiance
            .total_cmp(&x.relative_irradiance)
            .then((x.ghost.a, x.ghost.b).cmp(&(y.ghost.a, y.ghost.b)))
    });
    if arguments.json {
        let list: Vec<_> = estimates
            .iter()
            .map(|e| {
                json!({
                    "a": e.ghost.a, "b": e.ghost.b,
                    "relative_irradiance": e.relative_irradiance,
                    "mean_tau": e.mean_transmittance,
                    "valid_fraction": e.valid_fraction,
                    "spot_rms_radius_mm": e.spot_rms_radius_mm,
                })
            })
            .collect();
        let report = json!({"lens": resolved.system.name, "wavelength_nm": arguments.wavelength, "ghost_count": list.len(), "ghosts": list});
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    println!(
        "{}: {} ghosts at {} nm, on-axis, brightest first",
        resolved.system.name,
        estimates.len(),
        arguments.wavelength
    );
    println!(
        "{:>4} {:>4} {:>14} {:>11} {:>7} {:>11}",
        "a", "b", "rel. irrad.", "mean τ", "valid", "spot rms mm"
    );
    for e in &estimates {
        println!(
            "{:>4} {:>4} {:>14.4e} {:>11.3e} {:>6.1}% {:>11.3}",
            e.ghost.a,
            e.ghost.b,
            e.relative_irradiance,
            e.mean_transmittance,
            100.0 * e.valid_fraction,
            e.spot_rms_radius_mm
        );
    }
    Ok(())
}
