//! `cargo run --release -p flarefit-bevy --example headless_flare -- TABLE --angle DEG
//! [--frames N] [--resolution WxH] [--grid G] --out DIR`: N frames of one white light
//! circling the axis at incidence DEG (azimuth stepping a full turn over the frames),
//! rendered by a windowless Bevy app through the flare plugin, written as
//! `DIR/frame-0000.png`, ... (tone mapped like `flarefit render`).

use std::path::PathBuf;
use std::process::ExitCode;

use bevy_transform::components::Transform;
use clap::Parser;
use flarefit_bevy::{render_headless_frames, write_png_frames, FlareLight, HeadlessFlareScene};

/// Irradiance of the light normal to its beam, per mm²: bright enough for the flare to lie in
/// the `Rgba16Float` target's normal range (above 6.1e-5); the PNGs' automatic exposure
/// takes the scale out.
const LIGHT_INTENSITY: f32 = 4096.0;

/// The example's arguments.
#[derive(Debug, Parser)]
struct Arguments {
    /// The table (`.fft`); its folder is the asset folder.
    table: PathBuf,
    /// Incidence of the light, degrees.
    #[arg(long)]
    angle: f64,
    /// Frames to render.
    #[arg(long, default_value_t = 8)]
    frames: usize,
    /// Target size, WIDTHxHEIGHT.
    #[arg(long, default_value = "640x360")]
    resolution: String,
    /// Rays per side of each ghost's grid.
    #[arg(long, default_value_t = 64)]
    grid: usize,
    /// Folder for the PNGs (must exist).
    #[arg(long)]
    out: PathBuf,
}

fn main() -> ExitCode {
    let arguments = Arguments::parse();
    match run(&arguments) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("flarefit: {}", message.replace(['\n', '\r'], " "));
            ExitCode::FAILURE
        }
    }
}

fn run(arguments: &Arguments) -> Result<(), String> {
    let (width, height) = arguments
        .resolution
        .split_once('x')
        .and_then(|(w, h)| Some((w.parse::<u32>().ok()?, h.parse::<u32>().ok()?)))
        .filter(|&(w, h)| (1..=16384).contains(&w) && (1..=16384).contains(&h))
        .ok_or_else(|| {
            format!(
                "--resolution `{}`: expected WIDTHxHEIGHT, 1 to 16384 each",
                arguments.resolution
            )
        })?;
    let name = arguments
        .table
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| format!("table `{}`: no file name", arguments.table.display()))?;
    let folder = match arguments.table.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let theta = arguments.angle.to_radians();
    let frames = (0..arguments.frames)
        .map(|i| {
            let phi = std::f64::consts::TAU * i as f64 / arguments.frames as f64;
            let toward = [
                phi.sin() * theta.sin(),
                -phi.cos() * theta.sin(),
                -theta.cos(),
            ];
            let [x, y, z] = toward.map(|c| (1000.0 * c) as f32);
            vec![(
                FlareLight::white(LIGHT_INTENSITY),
                Transform::from_xyz(x, y, z),
            )]
        })
        .collect();
    let scene = HeadlessFlareScene {
        asset_folder: std::path::absolute(&folder)
            .map_err(|e| format!("`{}`: {e}", folder.display()))?,
        table: name.to_string(),
        width,
        height,
        camera: Transform::IDENTITY,
        grid_size: arguments.grid,
        max_lights: 1,
        frames,
    };
    let images = render_headless_frames(&scene).map_err(|e| e.to_string())?;
    let paths = write_png_frames(&images, &arguments.out, None).map_err(|e| e.to_string())?;
    for path in paths {
        println!("wrote {}", path.display());
    }
    Ok(())
}
