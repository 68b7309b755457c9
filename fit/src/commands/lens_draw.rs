//! `flarefit lens draw LENS [--ghost A,B] [--angle DEG] --out lens.svg`: the lens
//! cross-section in the y–z plane with a fan of rays along the plain or a ghost path.

use std::fmt::Write;
use std::path::PathBuf;

use super::fit_command::fit_inputs;
use crate::output_guard::refuse_output_over_inputs;
use anyhow::{bail, Context, Result};
use clap::Args;
use flarefit_lenses::collimated_beam::beam_ray;
use flarefit_lenses::{
    paraxial_properties, Ghost, OpticalSystem, PreparedPath, RayPath, RayStatus, Vector3,
};
use flarefit_schemas::atomic_write::write_atomically;

use crate::cli::parse_pair;
use crate::lens_argument::resolve_lens_argument;

/// Arguments of `flarefit lens draw`.
#[derive(Debug, Args)]
pub struct DrawArguments {
    /// A lens file path or library name, `@position` for a zoom.
    pub lens: String,
    /// Draw the rays of ghost A,B instead of the plain path.
    #[arg(long, value_parser = parse_pair::<usize>)]
    pub ghost: Option<[usize; 2]>,
    /// Incidence angle of the beam, degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub angle: f64,
    /// Number of rays in the fan.
    #[arg(long, default_value_t = 15)]
    pub rays: usize,
    /// Wavelength, nm.
    #[arg(long, default_value_t = 550.0)]
    pub wavelength: f64,
    /// The SVG file to write.
    #[arg(long)]
    pub out: PathBuf,
}

/// Maps lens coordinates (z, y) in mm to SVG pixels.
struct Canvas {
    z_min: f64,
    y_max: f64,
    scale: f64,
    margin: f64,
}

impl Canvas {
    fn point(&self, z: f64, y: f64) -> (f64, f64) {
        (
            self.margin + (z - self.z_min) * self.scale,
            self.margin + (self.y_max - y) * self.scale,
        )
    }

    fn polyline(&self, points: &[(f64, f64)]) -> String {
        points
            .iter()
            .map(|&(z, y)| {
                let (u, v) = self.point(z, y);
                format!("{u:.2},{v:.2}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// The profile of interface `index` from −semi to +semi as (z, y) points.
fn profile(system: &OpticalSystem, index: usize) -> Vec<(f64, f64)> {
    let interface = &system.interfaces[index];
    let steps = 40;
    (0..=steps)
        .map(|k| {
            let y = interface.semi_aperture_mm * (2.0 * k as f64 / steps as f64 - 1.0);
            (interface.vertex_z_mm + system.sag_mm(index, y.abs()), y)
        })
        .collect()
}

/// Renders the SVG text.
pub fn render_svg(
    system: &OpticalSystem,
    path: &RayPath,
    angle_deg: f64,
    ray_count: usize,
    wavelength_nm: f64,
    title: &str,
) -> String {
    let max_semi = system
        .interfaces
        .iter()
        .map(|i| i.semi_aperture_mm)
        .fold(system.sensor_size_mm[1] / 2.0, f64::max);
    let y_max = max_semi * 1.15;
    let entrance_z = system.entrance_plane_z_mm();
    let lead_in = 0.15 * (system.sensor_z_mm - entrance_z).max(1.0);
    let z_min = entrance_z - lead_in;
    let z_max = system.sensor_z_mm + 0.03 * (system.sensor_z_mm - z_min);
    let width_px = 1200.0;
    let scale = (width_px - 80.0) / (z_max - z_min);
    let canvas = Canvas {
        z_min,
        y_max,
        scale,
        margin: 40.0,
    };
    let height_px = 2.0 * y_max * scale + 80.0;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width_px:.0}" height="{height_px:.0}" viewBox="0 0 {width_px:.0} {height_px:.0}">"#
    );
    let _ = writeln!(
        svg,
        r##"<rect width="100%" height="100%" fill="#ffffff"/>"##
    );
    let _ = writeln!(
        svg,
        r##"<text x="40" y="24" font-family="sans-serif" font-size="16" fill="#222">{title}</text>"##
    );
    // Optical axis.
    let (a0, b0) = canvas.point(z_min, 0.0);
    let (a1, _) = canvas.point(z_max, 0.0);
    let _ = writeln!(
        svg,
        r##"<line x1="{a0:.1}" y1="{b0:.1}" x2="{a1:.1}" y2="{b0:.1}" stroke="#999" stroke-dasharray="6 4"/>"##
    );
    // Glass elements: the region between an interface and the next when glass follows it.
    for index in 0..system.interface_count() {
        if index + 1 < system.interface_count() && !system.interfaces[index].medium_after.is_air() {
            let mut outline = profile(system, index);
            outline.extend(profile(system, index + 1).into_iter().rev());
            let _ = writeln!(
                svg,
                r##"<polygon points="{}" fill="#cfe3f5" stroke="none"/>"##,
                canvas.polyline(&outline)
            );
        }
    }
    for index in 0..system.interface_count() {
        let interface = &system.interfaces[index];
        if interface.is_stop {
            let z = interface.vertex_z_mm;
            for sign in [1.0, -1.0] {
                let line = [
                    (z, sign * interface.semi_aperture_mm),
                    (z, sign * max_semi * 1.1),
                ];
                let _ = writeln!(
                    svg,
                    r##"<polyline points="{}" stroke="#000" stroke-width="3" fill="none"/>"##,
                    canvas.polyline(&line)
                );
            }
        } else {
            let _ = writeln!(
                svg,
                r##"<polyline points="{}" stroke="#1d4f7a" stroke-width="1.5" fill="none"/>"##,
                canvas.polyline(&profile(system, index))
            );
        }
    }
    let half_height = system.sensor_size_mm[1] / 2.0;
    let sensor = [
        (system.sensor_z_mm, -half_height),
        (system.sensor_z_mm, half_height),
    ];
    let _ = writeln!(
        svg,
        r##"<polyline points="{}" stroke="#444" stroke-width="3" fill="none"/>"##,
        canvas.polyline(&sensor)
    );
    // The ray fan across the entrance pupil (or the front aperture for ghosts).
    let theta = angle_deg.to_radians();
    let paraxial = paraxial_properties(system, wavelength_nm);
    let pupil = paraxial.entrance_pupil_radius_mm;
    let reach = if path.ghost.is_some() || !(pupil.is_finite() && pupil > 0.0) {
        system.interfaces[0].semi_aperture_mm
    } else {
        pupil
    };
    // Centre the fan on the chief ray: it crosses the entrance plane where the line through
    // the entrance pupil's centre does.
    let centre = if paraxial.entrance_pupil_z_mm.is_finite() {
        -(paraxial.entrance_pupil_z_mm - entrance_z) * theta.tan()
    } else {
        0.0
    };
    let prepared = PreparedPath::new(system, path, wavelength_nm);
    let colour = if path.ghost.is_some() {
        "#d9480f"
    } else {
        "#2b8a3e"
    };
    for k in 0..ray_count.max(1) {
        let fraction = if ray_count <= 1 {
            0.5
        } else {
            k as f64 / (ray_count - 1) as f64
        };
        let y = centre + reach * (2.0 * fraction - 1.0) * 0.999;
        // Start the ray a little in front of the entrance plane, on the same beam line.
        let start = beam_ray(theta, entrance_z, 0.0, y);
        let origin = start.origin - start.direction * (lead_in / theta.cos().max(0.2));
        let mut points = vec![origin];
        let trace = prepared.trace_with_hits(
            flarefit_lenses::Ray {
                origin,
                direction: start.direction,
            },
            &mut points,
        );
        let line: Vec<(f64, f64)> = points.iter().map(|p: &Vector3| (p.z, p.y)).collect();
        let (stroke, dash) = match trace.status {
            RayStatus::ReachedSensor => (colour, ""),
            _ => ("#adb5bd", r#" stroke-dasharray="3 3""#),
        };
        let _ = writeln!(
            svg,
            r#"<polyline points="{}" stroke="{stroke}" stroke-width="0.8" fill="none"{dash}/>"#,
            canvas.polyline(&line)
        );
    }
    let _ = writeln!(svg, "</svg>");
    svg
}

/// Writes the drawing.
pub fn run(arguments: &DrawArguments) -> Result<()> {
    let resolved = resolve_lens_argument(&arguments.lens)?;
    let system = &resolved.system;
    if !arguments.angle.is_finite() || arguments.angle.abs() >= 89.0 {
        bail!(
            "--angle {}: must be between -89 and 89 degrees",
            arguments.angle
        );
    }
    let path = match arguments.ghost {
        None => RayPath::plain(system.interface_count()),
        Some([a, b]) => {
            if a <= b
                || a >= system.interface_count()
                || a == system.stop_index
                || b == system.stop_index
            {
                bail!(
                    "--ghost {a},{b}: need A > B, both below {} and neither the stop ({})",
                    system.interface_count(),
                    system.stop_index
                );
            }
            RayPath::ghost(system.interface_count(), Ghost { a, b })
        }
    };
    let title = match arguments.ghost {
        Some([a, b]) => format!("{}: ghost ({a}, {b}) at {}°", system.name, arguments.angle),
        None => format!("{}: plain path at {}°", system.name, arguments.angle),
    };
    let svg = render_svg(
        system,
        &path,
        arguments.angle,
        arguments.rays,
        arguments.wavelength,
        &title,
    );
    refuse_output_over_inputs("--out", &arguments.out, &fit_inputs(&arguments.lens, None))?;
    write_atomically(&arguments.out, svg.as_bytes())
        .with_context(|| format!("writing {}", arguments.out.display()))?;
    println!("wrote {}", arguments.out.display());
    Ok(())
}
