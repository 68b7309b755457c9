//! Turning a lens named on the command line (a path or a library name, with `@position`)
//! into an optical system.

use anyhow::{Context, Result};
use flarefit_lenses::library::resolve_lens_reference;
use flarefit_lenses::OpticalSystem;
use flarefit_schemas::error_text::escape_control_characters;
use flarefit_schemas::lens::{find_sag_crossings, LensFile, LensReference};

/// A lens resolved from the command line.
pub struct ResolvedLens {
    /// The lens file.
    pub file: LensFile,
    /// The zoom position used (the default one when none was named).
    pub position: Option<String>,
    /// The system at that position.
    pub system: OpticalSystem,
}

/// Resolves `text` (`canon-zoom@long`, `path/to/lens.toml`) and prints a warning on
/// standard error for every pair of surfaces that cross inside the clear aperture.
pub fn resolve_lens_argument(text: &str) -> Result<ResolvedLens> {
    let resolved = resolve_lens_argument_quietly(text)?;
    for warning in sag_crossing_warnings(text, &resolved.file, resolved.position.as_deref()) {
        eprintln!("{warning}");
    }
    Ok(resolved)
}

/// The warnings [`resolve_lens_argument`] prints for `file` at `position`, named `text` on
/// the command line: one line per crossing, `flarefit: warning: lens `NAME`: interface[i]
/// and ...`.
pub fn sag_crossing_warnings(text: &str, file: &LensFile, position: Option<&str>) -> Vec<String> {
    find_sag_crossings(file)
        .iter()
        .filter(|crossing| crossing.position.is_none() || crossing.position.as_deref() == position)
        .map(|crossing| {
            format!(
                "flarefit: warning: lens `{}`: {crossing}",
                escape_control_characters(text)
            )
        })
        .collect()
}

/// [`resolve_lens_argument`] without the warnings.
pub fn resolve_lens_argument_quietly(text: &str) -> Result<ResolvedLens> {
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
