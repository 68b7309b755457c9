//! The validation report: everything `flarefit validate` measured, as `report.json` and as
//! a readable `report.md` that says where the table is good and where it is not.

use std::fmt::Write;

use serde::Serialize;

use super::evaluation_timing::EvaluationTiming;
use super::held_out_error::GhostHeldOutError;
use super::held_out_summary::HeldOutSummary;
use super::image_comparison::ImageDifference;
use super::stress_cases::StressOutcome;
use super::term_zone_sweep::{SweepKind, SweepPoint};

/// A ghost whose held-out p99 sensor error exceeds this many pixels is called out.
pub const POOR_GHOST_P99_PX: f64 = 2.0;

/// One ghost's errors with its brightness.
#[derive(Debug, Clone, Serialize)]
pub struct GhostEntry {
    /// The table's energy rank (peak flux reaching the sensor, mm² × τ); brighter is larger.
    pub energy_rank: f64,
    /// The held-out errors.
    #[serde(flatten)]
    pub error: GhostHeldOutError,
}

/// The image comparison at one angle.
#[derive(Debug, Clone, Serialize)]
pub struct ImageEntry {
    /// Incidence angle, degrees.
    pub angle_deg: f64,
    /// The differences.
    #[serde(flatten)]
    pub difference: ImageDifference,
}

/// Everything one validation run measured.
#[derive(Debug, Clone, Serialize, Default)]
pub struct ValidationReport {
    /// The lens, as named.
    pub lens: String,
    /// The table file.
    pub table: String,
    /// Pixel errors are at this resolution over the sensor.
    pub resolution: [u32; 2],
    /// mm per pixel at that resolution.
    pub mm_per_pixel: f64,
    /// The table's zone centres, degrees.
    pub zone_angles_deg: Vec<f64>,
    /// The held-out angles, degrees.
    pub held_out_angles_deg: Vec<f64>,
    /// Held-out pupil samples per axis.
    pub pupil_samples_per_axis: usize,
    /// Per ghost, brightest first.
    pub ghosts: Vec<GhostEntry>,
    /// The held-out headline: energy in ghosts meeting each target, worst bright ghost,
    /// between-centre against at-centre error.
    pub summary: Option<HeldOutSummary>,
    /// The zone centres measured for the between/centre ratio, degrees.
    pub centre_angles_deg: Vec<f64>,
    /// Image-level comparison per angle.
    pub images: Vec<ImageEntry>,
    /// The term and zone sweeps.
    pub sweeps: Vec<SweepPoint>,
    /// Ghosts the sweeps refitted.
    pub sweep_ghosts: Vec<[u16; 2]>,
    /// ns/ray of the validated table itself (all its ghosts), side by side.
    pub table_timing: Option<EvaluationTiming>,
    /// The GPU adapter used for timings, if any.
    pub gpu_adapter: Option<String>,
    /// The stress suite, when run.
    pub stress: Vec<StressOutcome>,
}

impl ValidationReport {
    /// Pretty JSON.
    pub fn to_json(&self) -> serde_json::Result<String> {
        serde_json::to_string_pretty(self)
    }

    /// The markdown report.
    pub fn to_markdown(&self) -> String {
        let mut md = String::new();
        if self.table.is_empty() {
            let _ = writeln!(md, "# flarefit stress suite\n");
        } else {
            let _ = writeln!(
                md,
                "# Validation of `{}` against `{}`\n",
                self.table, self.lens
            );
        }
        if !self.ghosts.is_empty() {
            self.write_summary(&mut md);
            self.write_ghosts(&mut md);
        }
        if !self.images.is_empty() {
            self.write_images(&mut md);
        }
        if let Some(t) = &self.table_timing {
            let gpu = match (t.gpu_ns, &t.gpu_skipped) {
                (Some(g), _) => format!("GPU {g:.2} ns/ray ({:.1}× CPU f32)", t.cpu_f32_ns / g),
                (None, Some(e)) => format!("GPU skipped ({e})"),
                (None, None) => "no GPU adapter".into(),
            };
            let _ = writeln!(md, "## Run time of this table\n\nCPU f64 {:.1} ns/ray, CPU f32 {:.1} ns/ray (f32/f64 = {:.2}), {gpu}; exact tracer {:.1} ns/ray: the polynomials are {:.1}× faster (single thread, same rays).\n", t.cpu_f64_ns, t.cpu_f32_ns, t.cpu_f32_ns / t.cpu_f64_ns, t.tracer_ns, t.tracer_over_f32());
        }
        if !self.sweeps.is_empty() {
            self.write_sweeps(&mut md);
        }
        if !self.stress.is_empty() {
            write_stress(&mut md, &self.stress);
        }
        md
    }

    fn write_summary(&self, md: &mut String) {
        let _ = writeln!(md, "Held out: {} angles between the {} zone centres ({}), {}² jittered pupil samples per ghost, angle and wavelength, plus a ring out to 1.25× the blended domain (light there is never drawn). Pixels are at {}×{} ({:.4} mm/px). Predictions are the runtime's zone blend (linear) and evaluator (f64); truth is the exact tracer.\n",
            self.held_out_angles_deg.len(), self.zone_angles_deg.len(), list(&self.held_out_angles_deg), self.pupil_samples_per_axis, self.resolution[0], self.resolution[1], self.mm_per_pixel);
        if let Some(summary) = &self.summary {
            write_headline(md, summary, self.centre_angles_deg.len());
        }
        let poor: Vec<String> = self
            .ghosts
            .iter()
            .filter(|g| g.error.sensor_px.p99 > POOR_GHOST_P99_PX)
            .map(|g| {
                let worst = g
                    .error
                    .per_angle
                    .iter()
                    .max_by(|a, b| a.1.p99.total_cmp(&b.1.p99))
                    .map_or(0.0, |a| a.0);
                format!(
                    "({},{}) p99 {:.2} px, worst near {:.2}°",
                    g.error.ghost.0, g.error.ghost.1, g.error.sensor_px.p99, worst
                )
            })
            .collect();
        if poor.is_empty() {
            let _ = writeln!(
                md,
                "**Good:** every ghost's p99 sensor error is within {POOR_GHOST_P99_PX} px.\n"
            );
        } else {
            let _ = writeln!(
                md,
                "**Not good:** {} of {} ghosts exceed {POOR_GHOST_P99_PX} px at p99: {}.\n",
                poor.len(),
                self.ghosts.len(),
                poor.join("; ")
            );
        }
    }

    fn write_ghosts(&self, md: &mut String) {
        let _ = writeln!(md, "## Per ghost (brightest first)\n");
        let _ = writeln!(md, "| ghost | energy rank | rays | sensor RMSE mm | sensor RMSE px | p99 px | max px | aperture RMSE | τ rel RMSE | τ rel p99 | ρ RMSE | pred. valid, traced clipped | pred. invalid, traced valid | on-sensor τ lost | on-sensor τ spurious | worst angle |");
        let _ = writeln!(
            md,
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
        );
        for g in &self.ghosts {
            let e = &g.error;
            let worst = e
                .per_angle
                .iter()
                .max_by(|a, b| a.1.p99.total_cmp(&b.1.p99))
                .map_or(String::from("-"), |(a, s)| {
                    format!("{a:.2}° ({:.2} px)", s.p99)
                });
            let mark = if e.sensor_px.p99 > POOR_GHOST_P99_PX {
                " ⚠"
            } else {
                ""
            };
            let _ = writeln!(md, "| ({},{}){mark} | {:.3e} | {} | {:.3e} | {:.3} | {:.3} | {:.3} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.2} % | {:.2} % | {:.3} % | {:.3} % | {worst} |",
                e.ghost.0, e.ghost.1, g.energy_rank, e.sensor_mm.samples, e.sensor_mm.rmse, e.sensor_px.rmse, e.sensor_px.p99, e.sensor_px.max, e.aperture.rmse, e.tau_relative.rmse, e.tau_relative.p99, e.rho.rmse, 100.0 * e.predicted_valid_traced_clipped, 100.0 * e.predicted_invalid_traced_valid, 100.0 * e.sensor_validity.lost_share, 100.0 * e.sensor_validity.spurious_share);
        }
        let worst_rays: Vec<String> = self
            .ghosts
            .iter()
            .filter_map(|g| {
                let w = g.error.worst_ray?;
                Some(format!(
                    "- ({},{}) {:.3} px at {:.3}°, {} nm: `{}`",
                    g.error.ghost.0,
                    g.error.ghost.1,
                    w.sensor_error_px,
                    w.angle_deg,
                    w.wavelength_nm,
                    w.trace_command(&self.lens, g.error.ghost)
                ))
            })
            .collect();
        if !worst_rays.is_empty() {
            let _ = writeln!(
                md,
                "\nWorst held-out ray per ghost (reproduce it with the command shown):\n\n{}",
                worst_rays.join("\n")
            );
        }
        let validity_angles: Vec<String> = self
            .ghosts
            .iter()
            .filter_map(|g| {
                let w = g.error.worst_validity_angle?;
                Some(format!(
                    "- ({},{}) {:.3}°: {:.3} % of the ghost's traced light lost or added there ({:.2} % of that angle's)",
                    g.error.ghost.0,
                    g.error.ghost.1,
                    w.angle_deg,
                    100.0 * w.share_of_ghost,
                    100.0 * w.share_of_angle
                ))
            })
            .collect();
        if !validity_angles.is_empty() {
            let _ = writeln!(
                md,
                "\nWhere each ghost's validity on the sensor is worst (the held-out angle with the most τ lost plus spurious):\n\n{}",
                validity_angles.join("\n")
            );
        }
        let _ = writeln!(
            md,
            "\nPlot: `error_vs_angle.svg` (sensor p99 px per held-out angle, per ghost).\n"
        );
    }

    fn write_images(&self, md: &mut String) {
        let _ = writeln!(
            md,
            "## Images: polynomials against the exact tracer (same rasterizer)\n"
        );
        let _ = writeln!(
            md,
            "| angle | relative L1 | relative L2 | energy difference | PSNR dB |"
        );
        let _ = writeln!(md, "|---|---|---|---|---|");
        for image in &self.images {
            let d = &image.difference;
            let psnr = d.psnr_db.map_or("identical".into(), |p| format!("{p:.1}"));
            let _ = writeln!(
                md,
                "| {:.2}° | {:.4} | {:.4} | {:+.3} % | {psnr} |",
                image.angle_deg,
                d.relative_l1,
                d.relative_l2,
                100.0 * d.relative_energy
            );
        }
        let _ = writeln!(md, "\nPictures: `images.png` (per row one angle: traced | polynomial | |difference| × 4, one exposure).\n");
    }

    fn write_sweeps(&self, md: &mut String) {
        let ghosts: Vec<String> = self
            .sweep_ghosts
            .iter()
            .map(|g| format!("({},{})", g[0], g[1]))
            .collect();
        let _ = writeln!(md, "## Error against run time\n\nRefitted ghosts: {}. GPU: {}. ns/ray single thread on the CPU; ★ marks the Pareto front of (CPU f32 ns/ray, sensor RMSE px).\n", ghosts.join(", "), self.gpu_adapter.as_deref().unwrap_or("none found"));
        let _ = writeln!(md, "| sweep | ≤ terms | zones | spacing ° | mean terms | KB | sensor RMSE px | p99 px | τ rel RMSE | CPU f64 ns | CPU f32 ns | GPU ns | tracer ns | tracer / f32 | front |");
        let _ = writeln!(
            md,
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
        );
        for p in &self.sweeps {
            let kind = match p.kind {
                SweepKind::Terms => "terms",
                SweepKind::Zones => "zones",
            };
            let gpu = p.timing.gpu_ns.map_or("-".into(), |g| format!("{g:.2}"));
            let _ = writeln!(md, "| {kind} | {} | {} | {:.3} | {:.2} | {:.1} | {:.3} | {:.3} | {:.3e} | {:.1} | {:.1} | {gpu} | {:.1} | {:.1} | {} |",
                p.max_terms, p.zone_count, p.zone_spacing_deg, p.mean_terms_per_output, p.table_bytes as f64 / 1000.0, p.sensor_px_rmse, p.sensor_px_p99, p.tau_relative_rmse, p.timing.cpu_f64_ns, p.timing.cpu_f32_ns, p.timing.tracer_ns, p.timing.tracer_over_f32(), if p.on_pareto_front { "★" } else { "" });
        }
        let _ = writeln!(md, "\nPlot: `error_vs_runtime.svg`.\n");
    }
}

/// Appends the headline: energy in ghosts meeting each target.
pub fn write_headline(md: &mut String, summary: &HeldOutSummary, centre_angles: usize) {
    let t = &summary.targets;
    let e = &summary.energy_meeting;
    let w = &summary.worst_bright;
    let _ = writeln!(md, "## Headline\n");
    let _ = writeln!(md, "{} ghosts carry 90 % of the traced energy on the sensor; they {} every target. Energy-weighted median sensor RMSE {:.3} px.\n",
        summary.bright_ghosts.len(), if summary.bright_ghosts_meet_all { "meet" } else { "do not all meet" }, summary.energy_weighted_median_rmse_px);
    let _ = writeln!(
        md,
        "| target | bound | share of energy in ghosts meeting it | worst of the 90 % ghosts |"
    );
    let _ = writeln!(md, "|---|---|---|---|");
    let _ = writeln!(
        md,
        "| sensor RMSE | ≤ {} px | {:.1} % | {:.3} px |",
        t.sensor_rmse_px,
        100.0 * e.sensor_rmse,
        w.sensor_rmse_px
    );
    let _ = writeln!(
        md,
        "| sensor p99 | ≤ {} px | {:.1} % | {:.3} px |",
        t.sensor_p99_px,
        100.0 * e.sensor_p99,
        w.sensor_p99_px
    );
    let _ = writeln!(
        md,
        "| sensor max | ≤ {} px | {:.1} % | {:.3} px |",
        t.sensor_max_px,
        100.0 * e.sensor_max,
        w.sensor_max_px
    );
    let _ = writeln!(
        md,
        "| validity on the sensor (τ lost + spurious) | ≤ {} % | {:.1} % | {:.3} % |",
        100.0 * t.validity_share,
        100.0 * e.validity,
        100.0 * w.validity_share
    );
    let _ = writeln!(
        md,
        "| τ RMSE / peak τ | ≤ {} % | {:.1} % | {:.3} % |",
        100.0 * t.tau_relative_rmse,
        100.0 * e.tau,
        100.0 * w.tau_relative_rmse
    );
    if centre_angles > 0 {
        let _ = writeln!(md, "| between-centre RMSE / at-centre RMSE ({centre_angles} centres) | ≤ {} | {:.1} % | {:.2} |", t.between_over_centre, 100.0 * e.between_over_centre, w.between_over_centre);
        let _ = writeln!(md, "| validity at zone centres (reported beside the one above, not a target) | | | {:.3} % |", 100.0 * w.centre_validity_share);
    }
    let _ = writeln!(md, "| every target | | {:.1} % | |\n", 100.0 * e.all);
}

/// Appends the stress suite's table.
pub fn write_stress(md: &mut String, outcomes: &[StressOutcome]) {
    let _ = writeln!(md, "## Stress suite\n");
    let _ = writeln!(
        md,
        "| case | expected behaviour | measured | bound | result |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|");
    let cell = |text: &str| text.replace('|', "\\|");
    for o in outcomes {
        let result = if o.passed {
            "meets bound".to_string()
        } else {
            format!("**flagged**: {}", o.flag_reason.as_deref().unwrap_or("-"))
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} |",
            cell(&o.name),
            cell(&o.expected),
            cell(&o.measured),
            cell(&o.bound),
            cell(&result)
        );
    }
    md.push('\n');
}

fn list(values: &[f64]) -> String {
    let shown: Vec<String> = values.iter().take(12).map(|v| format!("{v:.2}°")).collect();
    if values.len() > 12 {
        format!("{}, …", shown.join(", "))
    } else {
        shown.join(", ")
    }
}
