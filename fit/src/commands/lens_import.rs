//! `flarefit lens import FILE... [--format auto|lff-xml|tsv|pbrt|zmx] [--positions a,b,c]
//! [--name NAME] [--out LENS.toml]`: converts foreign prescriptions into flarefit's TOML.
//! Several files with `--positions` fold the positions of one zoom into one lens file.

use std::path::PathBuf;

use crate::output_guard::refuse_output_over_inputs;
use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use flarefit_lenses::import::{import_lens, merge_zoom_positions, ImportFormat};
use flarefit_schemas::atomic_write::write_atomically;
use flarefit_schemas::lens::{lens_file_to_toml, parse_lens_file};

/// The formats `lens import` reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ImportFormatArgument {
    /// By extension, else by content.
    Auto,
    /// LensFlareFramework XML.
    LffXml,
    /// Tab-separated patent rows.
    Tsv,
    /// pbrt realistic camera `.dat`.
    Pbrt,
    /// Zemax OpticStudio sequential `.zmx` (UTF-16 or ASCII).
    Zmx,
}

impl From<ImportFormatArgument> for ImportFormat {
    fn from(value: ImportFormatArgument) -> Self {
        match value {
            ImportFormatArgument::Auto => ImportFormat::Auto,
            ImportFormatArgument::LffXml => ImportFormat::LffXml,
            ImportFormatArgument::Tsv => ImportFormat::Tsv,
            ImportFormatArgument::Pbrt => ImportFormat::PbrtDat,
            ImportFormatArgument::Zmx => ImportFormat::Zmx,
        }
    }
}

/// Arguments of `flarefit lens import`.
#[derive(Debug, Args)]
pub struct ImportArguments {
    /// The file(s) to convert; several files need `--positions`.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// The input format.
    #[arg(long, value_enum, default_value_t = ImportFormatArgument::Auto)]
    pub format: ImportFormatArgument,
    /// Zoom position names, one per file, in order (e.g. short,mid,long).
    #[arg(long, value_delimiter = ',')]
    pub positions: Vec<String>,
    /// The lens name (default: the first file's stem).
    #[arg(long)]
    pub name: Option<String>,
    /// Write here instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Converts and writes the lens.
pub fn run(arguments: &ImportArguments) -> Result<()> {
    if let Some(out) = &arguments.out {
        let inputs: Vec<(&str, &std::path::Path)> = arguments
            .files
            .iter()
            .map(|file| ("file to import", file.as_path()))
            .collect();
        refuse_output_over_inputs("--out", out, &inputs)?;
    }
    let format = ImportFormat::from(arguments.format);
    let mut lenses = Vec::with_capacity(arguments.files.len());
    for file in &arguments.files {
        lenses.push(import_lens(file, format)?);
    }
    let mut lens = if lenses.len() == 1 && arguments.positions.is_empty() {
        lenses.remove(0)
    } else {
        if arguments.positions.len() != lenses.len() {
            bail!(
                "--positions: {} names for {} files; give one zoom position name per file",
                arguments.positions.len(),
                lenses.len()
            );
        }
        let name = arguments
            .name
            .clone()
            .unwrap_or_else(|| lenses[0].name.clone());
        merge_zoom_positions(
            &name,
            arguments.positions.iter().cloned().zip(lenses).collect(),
        )?
    };
    if let Some(name) = &arguments.name {
        lens.name = name.clone();
    }
    let sources: Vec<String> = arguments
        .files
        .iter()
        .map(|f| f.display().to_string())
        .collect();
    let header = format!(
        "converted by flarefit {} from {}",
        env!("CARGO_PKG_VERSION"),
        sources.join(", ")
    );
    let text = lens_file_to_toml(&lens, &[header.as_str()]);
    parse_lens_file(&text, "converted lens").context("the converted lens does not validate")?;
    match &arguments.out {
        Some(out) => {
            write_atomically(out, text.as_bytes())
                .with_context(|| format!("writing {}", out.display()))?;
            eprintln!(
                "wrote {} ({} interfaces)",
                out.display(),
                lens.interfaces.len()
            );
        }
        None => print!("{text}"),
    }
    Ok(())
}
