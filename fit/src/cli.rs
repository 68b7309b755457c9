//! The command line of `flarefit`: argument types (clap) and dispatch to the commands.

use std::path::PathBuf;

use anyhow::Result;
use clap::{Parser, Subcommand};

use crate::commands;

/// flarefit: physically based lens-flare ghosts as sparse polynomials.
#[derive(Debug, Parser)]
#[command(name = "flarefit", version, about, propagate_version = true)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Lens prescriptions: information, ghosts, drawing, import.
    Lens {
        /// What to do with the lens.
        #[command(subcommand)]
        command: LensCommand,
    },
    /// Fit a lens: trace training data per ghost, run the greedy sparse search, write a table.
    Fit(commands::fit_command::FitArguments),
    /// Fit many lenses into a directory of tables, as one process or one shard of many; skips tables already up to date.
    #[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
    Batch(commands::batch_command::BatchArguments),
    /// Write a lens's training data (one file per ghost and a manifest).
    Dataset(commands::dataset_command::DatasetArguments),
    /// Cut a table down to what one scene can show (ghosts, zones, wavelengths, terms, precision), validated against the scene's budget.
    Export(commands::export_command::ExportArguments),
    /// Coefficient tables.
    Table {
        /// What to do with the table.
        #[command(subcommand)]
        command: TableCommand,
    },
    /// Trace one ray through a lens (plain path or one ghost).
    Trace(commands::trace_one_ray::TraceArguments),
    /// Render one frame (or a contact sheet) of a table's ghosts, or the exact tracer's, to PNG or EXR.
    Render(commands::render_command::RenderArguments),
    /// Benchmarks that print ratios measured side by side in one run (no subcommand: all of them).
    #[command(args_conflicts_with_subcommands = true)]
    Bench {
        /// Which benchmark (none: trace, fit, eval and render for each lens).
        #[command(subcommand)]
        command: Option<BenchCommand>,
        /// Options of the whole benchmark.
        #[command(flatten)]
        all: commands::bench_all::BenchAllArguments,
    },
    /// Hold a table against the exact tracer (held-out errors, images, error against run time); `--stress` for the stress suite.
    Validate(commands::validate_command::ValidateArguments),
}

/// `flarefit lens ...`
#[derive(Debug, Subcommand)]
pub enum LensCommand {
    /// The interface table, focal lengths, f-number, entrance pupil and ghost count.
    Info {
        /// A lens file path or library name, `@position` for a zoom (e.g. `canon-zoom@long`).
        lens: String,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// The ghosts (a, b) with an on-axis intensity estimate, brightest first.
    Ghosts(commands::lens_ghosts::GhostsArguments),
    /// Draw the cross-section with a fan of rays (plain or ghost path) as SVG.
    Draw(commands::lens_draw::DrawArguments),
    /// Convert a lens from another format into flarefit's TOML.
    Import(commands::lens_import::ImportArguments),
    /// Write a lens in another format (Zemax .zmx, LensFlareFramework XML, TSV, pbrt).
    Export(commands::lens_export::ExportArguments),
    /// List the built-in lens library.
    List,
}

/// `flarefit table ...`
#[derive(Debug, Subcommand)]
pub enum TableCommand {
    /// The ghosts, terms, errors and bytes of a table.
    Info {
        /// The table file.
        table: PathBuf,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
}

/// `flarefit bench ...`
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Rays per second of the exact tracer, single thread and all cores.
    Trace {
        /// The lens (default: canon-zoom@long).
        #[arg(default_value = "canon-zoom@long")]
        lens: String,
        /// Rays per measurement.
        #[arg(long, default_value_t = 200_000)]
        rays: usize,
        /// Also trace the same rays with another tracer, in the same run.
        #[arg(long, value_enum)]
        against: Option<commands::bench_trace::OtherTracer>,
    },
    /// Whole-lens fit time, table size per ghost and median sensor RMSE.
    Fit(commands::bench_fit::BenchFitArguments),
    /// Trace, fit, eval and render for each lens, each figure as a ratio to a baseline (same as no subcommand).
    All(commands::bench_all::BenchAllArguments),
    /// Per-frame time of the tiled rasterizer against the per-ghost baseline (1920×1080, 64² and 128² grids), per stage, with pixel writes, quad–pixel tests and the image error.
    Raster(commands::bench_raster::BenchRasterArguments),
    /// ms per frame of the per-ghost and the GPU-resident tiled frame (1920×1080, 64² and 128² grids), GPU timestamps where available, with their ratio.
    GpuFrame(commands::bench_gpu_frame::BenchGpuFrameArguments),
    /// Per-frame GPU evaluation and rasterization time at 1920×1080 (64² and 128² grids), and CPU evaluation ns/ray against the exact tracer.
    Render {
        /// Tables to use (a lens without one is fitted with a small timing config).
        tables: Vec<PathBuf>,
        /// Frames per measurement.
        #[arg(long, default_value_t = 5)]
        frames: usize,
        /// CPU figures only: no GPU adapter is requested.
        #[arg(long)]
        no_gpu: bool,
    },
}

/// A command line that parsed but is wrong (a repeated `--wavelengths` value, an
/// out-of-range flag): `main` prints it once and exits with status 2, like a usage error.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct CommandLineError(pub String);

/// `Err` of a [`CommandLineError`] with `message`.
pub fn command_line_error<T>(message: impl Into<String>) -> Result<T> {
    Err(CommandLineError(message.into()).into())
}

/// Runs a parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Lens { command } => match command {
            LensCommand::Info { lens, json } => commands::lens_info::run(&lens, json),
            LensCommand::Ghosts(arguments) => commands::lens_ghosts::run(&arguments),
            LensCommand::Draw(arguments) => commands::lens_draw::run(&arguments),
            LensCommand::Import(arguments) => commands::lens_import::run(&arguments),
            LensCommand::Export(arguments) => commands::lens_export::run(&arguments),
            LensCommand::List => commands::lens_info::list_library(),
        },
        Command::Fit(arguments) => commands::fit_command::run(&arguments),
        Command::Batch(arguments) => commands::batch_command::run(&arguments),
        Command::Dataset(arguments) => commands::dataset_command::run(&arguments),
        Command::Export(arguments) => commands::export_command::run(&arguments),
        Command::Table { command } => match command {
            TableCommand::Info { table, json } => commands::table_info::run(&table, json),
        },
        Command::Trace(arguments) => commands::trace_one_ray::run(&arguments),
        Command::Render(arguments) => commands::render_command::run(&arguments),
        Command::Bench { command, all } => match command {
            None => commands::bench_all::run(&all),
            Some(BenchCommand::All(arguments)) => commands::bench_all::run(&arguments),
            Some(BenchCommand::Trace {
                lens,
                rays,
                against,
            }) => commands::bench_trace::run(&lens, rays, against),
            Some(BenchCommand::Render {
                tables,
                frames,
                no_gpu,
            }) => commands::bench_render::run(&tables, frames, no_gpu),
            Some(BenchCommand::Fit(arguments)) => commands::bench_fit::run(&arguments),
            Some(BenchCommand::Raster(arguments)) => commands::bench_raster::run(&arguments),
            Some(BenchCommand::GpuFrame(arguments)) => commands::bench_gpu_frame::run(&arguments),
        },
        Command::Validate(arguments) => commands::validate_command::run(&arguments),
    }
}

/// Parses `A,B` into two numbers.
pub fn parse_pair<T: std::str::FromStr>(text: &str) -> Result<[T; 2], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    match parts.as_slice() {
        [a, b] => Ok([
            a.parse().map_err(|_| format!("`{a}` is not a number"))?,
            b.parse().map_err(|_| format!("`{b}` is not a number"))?,
        ]),
        _ => Err(format!(
            "`{text}`: expected two comma-separated numbers, like 3,1"
        )),
    }
}

/// Parses `X,Y,Z` into three numbers.
pub fn parse_triple(text: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!(
            "`{text}`: expected three comma-separated numbers, like 0,5,-10"
        ));
    }
    let mut out = [0.0; 3];
    for (slot, part) in out.iter_mut().zip(parts) {
        let value: f64 = part
            .parse()
            .map_err(|_| format!("`{part}` is not a number"))?;
        if !value.is_finite() {
            return Err(format!("`{part}` is not finite"));
        }
        *slot = value;
    }
    Ok(out)
}
