//! The `barytrack` command line: argument parsing and printing only; the
//! work is done by `barytrack::commands`.
//!
//! Exit codes: 0 success, 1 runtime or I/O error, 2 bad command line,
//! 3 invalid input data (the message names file, line and value),
//! 4 `locate --strict` stopped at an inconsistent frame.

use std::path::PathBuf;
use std::process::ExitCode;

use barytrack::error::{BarytrackError, EXIT_USAGE};
use barytrack::error_analysis::{ErrorAnalysisOptions, DEFAULT_NOISE_LEVELS};
use barytrack::locate::{Method, TrackerSettings, DEFAULT_MAX_RESIDUAL};
use barytrack::plot::ImageFormat;
use barytrack::simulate::SimulationConfig;
use clap::{Args, Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "barytrack",
    version,
    about = "Barycentric organism tracker and its 3D viewer"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Args)]
struct Conditioning {
    /// Reference sets with a larger condition number are degenerate.
    #[arg(long, default_value_t = 1e6)]
    max_condition: f64,
    /// Frames whose consistency residual exceeds this fraction of the
    /// visible foods' spread are flagged `inconsistent`.
    #[arg(long, default_value_t = DEFAULT_MAX_RESIDUAL)]
    max_residual: f64,
}

impl Conditioning {
    fn settings(&self) -> Result<TrackerSettings, BarytrackError> {
        if !(self.max_condition.is_finite() && self.max_condition >= 1.0) {
            return Err(BarytrackError::Usage(format!(
                "--max-condition = {} must be a finite number of at least 1",
                self.max_condition
            )));
        }
        if !(self.max_residual.is_finite() && self.max_residual > 0.0) {
            return Err(BarytrackError::Usage(format!(
                "--max-residual = {} must be a positive finite number",
                self.max_residual
            )));
        }
        Ok(TrackerSettings {
            max_condition: self.max_condition,
            max_residual: self.max_residual,
        })
    }
}

#[derive(Subcommand)]
enum Command {
    /// Generate a run with ground truth (foods.csv, detections.csv, organism.toml, truth/).
    Simulate {
        #[arg(long)]
        out: PathBuf,
        #[arg(long, default_value_t = 2000)]
        frames: u64,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Foods present at any time (at least 5).
        #[arg(long, default_value_t = 10)]
        foods: usize,
        #[arg(long, default_value_t = 6)]
        sensors: usize,
        /// Standard deviation of the measurement noise per local coordinate.
        #[arg(long, default_value_t = 0.0)]
        noise: f64,
        #[arg(long, default_value_t = 0.05)]
        speed: f64,
        #[arg(long, default_value_t = 4.0)]
        max_turn_degrees: f64,
        #[arg(long, default_value_t = 0.01)]
        tumble_probability: f64,
        #[arg(long, default_value_t = 2.0)]
        spawn_min: f64,
        #[arg(long, default_value_t = 8.0)]
        spawn_max: f64,
        #[arg(long, default_value_t = 0.5)]
        eat_distance: f64,
        #[arg(long, default_value_t = 10.0)]
        vanish_distance: f64,
        #[arg(long, default_value_t = 0.3)]
        body_radius: f64,
        #[arg(long, default_value_t = 5.0)]
        sensor_range: f64,
        #[arg(long, default_value_t = 50.0)]
        sensor_half_angle_degrees: f64,
        /// First frame of a stretch in which new foods appear on one plane.
        #[arg(long, default_value_t = 0)]
        coplanar_start: u64,
        /// Length of that stretch in frames (0: none).
        #[arg(long, default_value_t = 0)]
        coplanar_frames: u64,
    },
    /// Recover global poses and food positions (streamed).
    Locate {
        run: PathBuf,
        /// rigid (the default) is the most accurate and never diverges on
        /// the measured runs; paper is the paper's method, for comparison.
        #[arg(long, value_parser = parse_method, default_value = "rigid")]
        method: Method,
        #[arg(long)]
        out: PathBuf,
        /// Print frames per second and peak memory on stderr.
        #[arg(long)]
        stats: bool,
        /// Stop at the first frame flagged `inconsistent` (exit code 4);
        /// the frames before it are kept in TRACK.partial.csv.
        #[arg(long)]
        strict: bool,
        #[command(flatten)]
        conditioning: Conditioning,
    },
    /// Error analysis against ground truth for all four methods.
    Error {
        run: PathBuf,
        /// Truth directory (RUN/truth for simulated runs).
        #[arg(long)]
        truth: PathBuf,
        /// Output directory (default RUN/error).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Plot format: svg or png.
        #[arg(long, default_value = "svg")]
        format: String,
        /// Comma-separated noise levels for the sweep.
        #[arg(long, value_delimiter = ',')]
        noise_levels: Option<Vec<f64>>,
        #[arg(long, default_value_t = 7)]
        noise_seed: u64,
        #[command(flatten)]
        conditioning: Conditioning,
    },
    /// Write a Rerun recording (.rrd) of the run.
    View {
        run: PathBuf,
        #[arg(long)]
        out: PathBuf,
        /// Method used to place the organism and foods.
        #[arg(long, value_parser = parse_method, default_value = "rigid")]
        method: Method,
        /// Log every Nth frame.
        #[arg(long, default_value_t = 1)]
        every: u64,
        #[command(flatten)]
        conditioning: Conditioning,
    },
    /// A static 3D trajectory picture (.png or .svg).
    Plot {
        run: PathBuf,
        #[arg(long)]
        out: PathBuf,
        #[arg(long, value_parser = parse_method, default_value = "rigid")]
        method: Method,
        /// Truth directory: draw the true path too.
        #[arg(long)]
        truth: Option<PathBuf>,
        #[command(flatten)]
        conditioning: Conditioning,
    },
    /// Frames per second of locate for each method, and peak memory.
    Bench {
        #[arg(long, default_value_t = 1_000_000)]
        frames: u64,
        /// Directory for the simulated run (reused when it matches).
        #[arg(long, default_value = "target/barytrack-bench")]
        dir: PathBuf,
        /// Comma-separated methods (default all four).
        #[arg(long, value_delimiter = ',', value_parser = parse_method)]
        methods: Option<Vec<Method>>,
    },
}

fn parse_method(text: &str) -> Result<Method, String> {
    text.parse()
}

fn run(command: Command) -> Result<String, BarytrackError> {
    match command {
        Command::Simulate {
            out,
            frames,
            seed,
            foods,
            sensors,
            noise,
            speed,
            max_turn_degrees,
            tumble_probability,
            spawn_min,
            spawn_max,
            eat_distance,
            vanish_distance,
            body_radius,
            sensor_range,
            sensor_half_angle_degrees,
            coplanar_start,
            coplanar_frames,
        } => {
            let config = SimulationConfig {
                frames,
                seed,
                foods,
                sensors,
                noise,
                speed,
                max_turn_degrees,
                tumble_probability,
                spawn_min,
                spawn_max,
                eat_distance,
                vanish_distance,
                body_radius,
                sensor_range,
                sensor_half_angle_degrees,
                coplanar_start,
                coplanar_frames,
            };
            config.validate().map_err(BarytrackError::Usage)?;
            barytrack::commands::simulate(&config, &out)
        }
        Command::Locate {
            run,
            method,
            out,
            stats,
            strict,
            conditioning,
        } => {
            barytrack::commands::locate(&run, method, conditioning.settings()?, &out, stats, strict)
        }
        Command::Error {
            run,
            truth,
            out,
            format,
            noise_levels,
            noise_seed,
            conditioning,
        } => {
            let format = match format.as_str() {
                "svg" => ImageFormat::Svg,
                "png" => ImageFormat::Png,
                other => {
                    return Err(BarytrackError::Usage(format!(
                        "--format = {other}: use svg or png"
                    )))
                }
            };
            let noise_levels = noise_levels.unwrap_or_else(|| DEFAULT_NOISE_LEVELS.to_vec());
            if let Some(bad) = noise_levels.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
                return Err(BarytrackError::Usage(format!(
                    "--noise-levels: {bad} is not a non-negative finite number"
                )));
            }
            let options = ErrorAnalysisOptions {
                settings: conditioning.settings()?,
                noise_levels,
                noise_seed,
            };
            let out = out.unwrap_or_else(|| run.join("error"));
            barytrack::commands::error(&run, &truth, &options, &out, format)
        }
        Command::View {
            run,
            out,
            method,
            every,
            conditioning,
        } => view(&run, &out, method, every, conditioning.settings()?),
        Command::Plot {
            run,
            out,
            method,
            truth,
            conditioning,
        } => barytrack::commands::plot(
            &run,
            method,
            conditioning.settings()?,
            truth.as_deref(),
            &out,
        ),
        Command::Bench {
            frames,
            dir,
            methods,
        } => {
            if frames == 0 {
                return Err(BarytrackError::Usage(
                    "--frames = 0: at least one frame is needed".into(),
                ));
            }
            barytrack::commands::bench(
                frames,
                &dir,
                &methods.unwrap_or_else(|| Method::ALL.to_vec()),
            )
        }
    }
}

#[cfg(feature = "view")]
fn view(
    run: &std::path::Path,
    out: &std::path::Path,
    method: Method,
    every: u64,
    settings: TrackerSettings,
) -> Result<String, BarytrackError> {
    if every == 0 {
        return Err(BarytrackError::Usage(
            "--every = 0: use 1 to log every frame".into(),
        ));
    }
    let summary = barytrack::view::write_recording(run, method, settings, every, out)?;
    Ok(format!(
        "wrote {} frames to {} (open with: rerun {})",
        summary.frames_logged,
        out.display(),
        out.display()
    ))
}

#[cfg(not(feature = "view"))]
fn view(
    _: &std::path::Path,
    _: &std::path::Path,
    _: Method,
    _: u64,
    _: TrackerSettings,
) -> Result<String, BarytrackError> {
    Err(BarytrackError::Runtime(
        "this barytrack was built without the `view` feature (Rerun recordings)".into(),
    ))
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(error) if !error.use_stderr() => {
            print!("{error}");
            return ExitCode::SUCCESS;
        }
        Err(error) => {
            let text = error.to_string();
            let first = text
                .lines()
                .next()
                .unwrap_or("invalid command line")
                .trim_start_matches("error: ");
            eprintln!(
                "barytrack: {} (see barytrack --help)",
                barytrack::error::cap_quoted_values(first)
            );
            return ExitCode::from(EXIT_USAGE as u8);
        }
    };
    match run(cli.command) {
        Ok(text) => {
            println!("{text}");
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("barytrack: {error}");
            ExitCode::from(error.exit_code() as u8)
        }
    }
}
