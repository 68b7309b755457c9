//! `flarefit trace LENS [--ghost A,B] --wavelength NM --origin X,Y,Z --direction DX,DY,DZ`:
//! one ray, with its status, outputs and every hit point.

use anyhow::{bail, Result};
use clap::Args;
use flarefit_lenses::{Ghost, PreparedPath, Ray, RayPath, RayStatus, Vector3};
use serde_json::json;

use crate::cli::{parse_pair, parse_triple};
use crate::lens_argument::resolve_lens_argument;

/// Arguments of `flarefit trace`.
#[derive(Debug, Args)]
pub struct TraceArguments {
    /// A lens file path or library name, `@position` for a zoom.
    pub lens: String,
    /// Trace ghost A,B (0-based interface indices counting the stop, A > B) instead of the
    /// plain path.
    #[arg(long, value_parser = parse_pair::<usize>)]
    pub ghost: Option<[usize; 2]>,
    /// Wavelength, nm.
    #[arg(long, default_value_t = 550.0)]
    pub wavelength: f64,
    /// Start point X,Y,Z in mm (lens frame: z = 0 at the first vertex, +z to the sensor).
    #[arg(long, value_parser = parse_triple, allow_hyphen_values = true)]
    pub origin: [f64; 3],
    /// Direction DX,DY,DZ (normalized by the tracer).
    #[arg(long, value_parser = parse_triple, allow_hyphen_values = true)]
    pub direction: [f64; 3],
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

fn status_word(status: &RayStatus) -> String {
    match status.interface() {
        Some(i) => format!("{} at interface {i}", status.kind_name()),
        None => "reached the sensor".to_string(),
    }
}

/// Traces and prints the ray.
pub fn run(arguments: &TraceArguments) -> Result<()> {
    let resolved = resolve_lens_argument(&arguments.lens)?;
    let system = &resolved.system;
    let count = system.interface_count();
    let path = match arguments.ghost {
        None => RayPath::plain(count),
        Some([a, b]) => {
            if a <= b || a >= count {
                bail!("--ghost {a},{b}: need A > B and A < {count} (the interface count)");
            }
            if a == system.stop_index || b == system.stop_index {
                bail!(
                    "--ghost {a},{b}: interface {} is the aperture stop, which never reflects",
                    system.stop_index
                );
            }
            RayPath::ghost(count, Ghost { a, b })
        }
    };
    if !(arguments.wavelength.is_finite() && arguments.wavelength > 0.0) {
        bail!(
            "--wavelength {}: must be a positive number of nanometres",
            arguments.wavelength
        );
    }
    let [dx, dy, dz] = arguments.direction;
    let direction = Vector3::new(dx, dy, dz);
    if direction.length() == 0.0 {
        bail!("--direction 0,0,0: a direction needs a length");
    }
    let [x, y, z] = arguments.origin;
    let ray = Ray {
        origin: Vector3::new(x, y, z),
        direction: direction.normalized(),
    };
    let prepared = PreparedPath::new(system, &path, arguments.wavelength);
    let mut hits = Vec::new();
    let mut met = Vec::new();
    let trace = prepared.trace_observed(ray, |interface, point| {
        if interface < count {
            met.push(interface);
            hits.push(point.to_array());
        }
    });
    let outputs = trace.outputs;
    if arguments.json {
        let report = json!({
            "lens": system.name,
            "ghost": arguments.ghost,
            "wavelength_nm": arguments.wavelength,
            "status": trace.status.kind_name(),
            "status_interface": trace.status.interface(),
            "unbounded_status": trace.unbounded_status.kind_name(),
            "sensor": outputs.map(|o| o.sensor_mm),
            "stop": outputs.map(|o| o.stop_normalized),
            "tau": outputs.map(|o| o.transmittance),
            "rho": outputs.map(|o| o.relative_radius()),
            "hits": hits,
            "hit_interfaces": met,
            "sensor_point": outputs.map(|o| o.end_point.to_array()),
            "sensor_direction": outputs.map(|o| o.end_direction.to_array()),
        });
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    println!(
        "{} at {} nm: {}",
        system.name,
        arguments.wavelength,
        status_word(&trace.status)
    );
    for (interface, point) in met.iter().zip(&hits) {
        println!(
            "  interface {interface:>2}: ({:>10.5}, {:>10.5}, {:>10.5}) mm",
            point[0], point[1], point[2]
        );
    }
    match outputs {
        Some(o) => {
            let note = if trace.status == RayStatus::ReachedSensor {
                ""
            } else {
                "  (with unbounded apertures)"
            };
            println!(
                "  sensor: ({:.6}, {:.6}) mm{note}",
                o.sensor_mm[0], o.sensor_mm[1]
            );
            println!(
                "  stop (x_a, y_a): ({:.6}, {:.6})",
                o.stop_normalized[0], o.stop_normalized[1]
            );
            println!(
                "  tau {:.6e}, rho {:.6}",
                o.transmittance,
                o.relative_radius()
            );
        }
        None => {
            println!("  no outputs: the ray ends before the sensor even with unbounded apertures")
        }
    }
    Ok(())
}
