//! Turning a lens named on the command line (a path or a library name, with `@position`)
//! into an optical system.

use anyhow::{Context, Result};
use flarefit_lenses::library::resolve_lens_reference;
use flarefit_lenses::OpticalSystem;
use flarefit_schemas::lens::{LensFile, LensReference};

/// A lens resolved from the command line.
pub struct ResolvedLens {
    /// The lens file.
    pub file: LensFile,
    /// The zoom position used (the default one when none was named).
    pub position: Option<String>,
    /// The system at that position.
    pub system: OpticalSystem,
}

/// Resolves `text` (`canon-zoom@long`, `path/to/lens.toml`).
pub fn resolve_lens_argument(text: &str) -> Result<ResolvedLens> {
    let reference = LensReference::parse(text).map_err(anyhow::Error::msg)?;
    let (file, position) =
        resolve_lens_reference(&reference).map_err(|e| anyhow::anyhow!("{e}"))?;
    let system = OpticalSystem::from_lens_file(&file, position.as_deref())
        .with_context(|| format!("lens `{text}`"))?;
    Ok(ResolvedLens {
        file,
        position,
        system,
    })
}
