//! `flarefit lens export LENS[@POSITION] --format zmx|tsv|lff-xml|pbrt [--out FILE]`:
//! writes a lens (a library name or a lens file) in a foreign format, at one zoom position
//! (the default one when none is named), for example as a Zemax `.zmx` file that a lens
//! designer opens in OpticStudio.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use flarefit_lenses::import::{export_lens, ExportFormat};
use flarefit_schemas::atomic_write::write_atomically;
use flarefit_schemas::lens::LensReference;

use crate::lens_argument::resolve_lens_argument;
use crate::output_guard::refuse_output_over_inputs;

/// The formats `lens export` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ExportFormatArgument {
    /// Zemax OpticStudio sequential `.zmx` (ASCII).
    Zmx,
    /// LensFlareFramework XML.
    LffXml,
    /// Tab-separated patent rows.
    Tsv,
    /// pbrt realistic camera `.dat`.
    Pbrt,
}

impl From<ExportFormatArgument> for ExportFormat {
    fn from(value: ExportFormatArgument) -> Self {
        match value {
            ExportFormatArgument::Zmx => ExportFormat::Zmx,
            ExportFormatArgument::LffXml => ExportFormat::LffXml,
            ExportFormatArgument::Tsv => ExportFormat::Tsv,
            ExportFormatArgument::Pbrt => ExportFormat::PbrtDat,
        }
    }
}

/// Arguments of `flarefit lens export`.
#[derive(Debug, Args)]
pub struct ExportArguments {
    /// A lens file path or library name, `@position` for a zoom (e.g. `canon-zoom@long`).
    pub lens: String,
    /// The output format.
    #[arg(long, value_enum)]
    pub format: ExportFormatArgument,
    /// Write here instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Converts and writes the lens.
pub fn run(arguments: &ExportArguments) -> Result<()> {
    if let Some(out) = &arguments.out {
        let reference = LensReference::parse(&arguments.lens).map_err(anyhow::Error::msg)?;
        let input = Path::new(&reference.name_or_path);
        refuse_output_over_inputs("--out", out, &[("lens file", input)])?;
    }
    let resolved = resolve_lens_argument(&arguments.lens)?;
    let text = export_lens(
        &resolved.file,
        resolved.position.as_deref(),
        arguments.format.into(),
    )?;
    match &arguments.out {
        Some(out) => {
            write_atomically(out, text.as_bytes())
                .with_context(|| format!("writing {}", out.display()))?;
            eprintln!(
                "wrote {} ({} interfaces{})",
                out.display(),
                resolved.file.interfaces.len(),
                resolved
                    .position
                    .as_deref()
                    .map_or(String::new(), |p| format!(", position {p}"))
            );
        }
        None => print!("{text}"),
    }
    Ok(())
}
