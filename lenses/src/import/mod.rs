//! Importers and exporters of foreign lens prescription formats. Every importer produces a
//! validated [`LensFile`] (write it with `flarefit_schemas::lens::lens_file_to_toml`):
//!
//! - [`lff_xml`]: the XML optical systems of the LensFlareFramework;
//! - [`tsv`]: the tab-separated patent prescriptions of `lenses/reference/patents`;
//! - [`pbrt_dat`]: pbrt-v3/v4 `realistic` camera lens files;
//! - [`zmx`]: Zemax OpticStudio sequential `.zmx` files (UTF-16 or ASCII, see
//!   [`text_encoding`]), written by [`zmx_writer`].
//!
//! [`merge_zoom_positions`] folds the prescriptions of one zoom's positions into one file;
//! [`export_lens`] writes a lens (at one zoom position) back in any of the four formats.
//! [`reference_library`] converts `lenses/reference` into the built-in library.

pub mod import_error;
pub mod interface_table;
pub mod lff_xml;
pub mod pbrt_dat;
pub mod reference_library;
pub mod text_encoding;
pub mod tsv;
pub mod zmx;
pub mod zmx_writer;
pub mod zoom_merge;

use std::path::Path;

use flarefit_schemas::codec::read_file_at_most;
use flarefit_schemas::input_limits::MAX_TEXT_FILE_BYTES;
use flarefit_schemas::lens::LensFile;

pub use import_error::{ImportError, SourcePlace};
pub use zoom_merge::merge_zoom_positions;

/// The format of a file to import.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImportFormat {
    /// Decide by the file extension (`.xml`, `.tsv`, `.dat`, `.zmx`), else by the content.
    Auto,
    /// LensFlareFramework XML.
    LffXml,
    /// Tab-separated patent prescription.
    Tsv,
    /// pbrt realistic camera lens file.
    PbrtDat,
    /// Zemax OpticStudio sequential file.
    Zmx,
}

/// The format to export to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExportFormat {
    /// Tab-separated patent prescription.
    Tsv,
    /// LensFlareFramework XML.
    LffXml,
    /// pbrt realistic camera lens file.
    PbrtDat,
    /// Zemax OpticStudio sequential file (ASCII).
    Zmx,
}

/// Reads and converts the lens file at `path`: a regular file of at most
/// [`MAX_TEXT_FILE_BYTES`] (a pipe, a device or a larger file is refused before reading).
/// The lens is named by the file stem.
pub fn import_lens(path: &Path, format: ImportFormat) -> Result<LensFile, ImportError> {
    let file = path.display().to_string();
    let bytes =
        read_file_at_most(path, MAX_TEXT_FILE_BYTES).map_err(|error| ImportError::Read {
            file: file.clone(),
            message: error.to_string(),
        })?;
    import_lens_from_bytes(&bytes, &file, format)
}

/// Converts the lens file whose bytes are `bytes`: UTF-16 with a byte-order mark (as Zemax
/// OpticStudio writes) or UTF-8/ASCII text; see [`import_lens_from_str`].
pub fn import_lens_from_bytes(
    bytes: &[u8],
    file: &str,
    format: ImportFormat,
) -> Result<LensFile, ImportError> {
    let source = text_encoding::decode_lens_text(bytes, file)?;
    import_lens_from_str(&source, file, format)
}

/// Converts the lens file held in `source`; `file` names it in errors, and its stem names
/// the lens (`dir/canon-zoom-mid.xml` → `canon-zoom-mid`).
pub fn import_lens_from_str(
    source: &str,
    file: &str,
    format: ImportFormat,
) -> Result<LensFile, ImportError> {
    let name = lens_name_of(file);
    let format = match format {
        ImportFormat::Auto => detect_format(source, file)?,
        known => known,
    };
    match format {
        ImportFormat::LffXml => lff_xml::parse_lff_xml_lens(source, file, &name),
        ImportFormat::Tsv => tsv::parse_tsv_lens(source, file, &name),
        ImportFormat::Zmx => zmx::parse_zmx_lens(source, file, &name),
        ImportFormat::PbrtDat | ImportFormat::Auto => {
            pbrt_dat::parse_pbrt_lens(source, file, &name)
        }
    }
}

/// The file stem of `file` (its last path component without the extension).
fn lens_name_of(file: &str) -> String {
    let base = tsv::file_name_of(file);
    match base.rsplit_once('.') {
        Some((stem, _)) if !stem.is_empty() => stem.to_string(),
        _ => base.to_string(),
    }
}

/// The format of `file`: by extension, else by content. Content rules: XML starts with `<`;
/// a first line of a `.zmx` keyword (`VERS`, `MODE`, `NAME`, `UNIT`, `SURF`) is Zemax; a
/// data row of six columns ending in a word is TSV; a data row of four numbers is pbrt.
pub fn detect_format(source: &str, file: &str) -> Result<ImportFormat, ImportError> {
    let extension = tsv::file_name_of(file)
        .rsplit_once('.')
        .map(|(_, e)| e.to_ascii_lowercase());
    match extension.as_deref() {
        Some("xml") => return Ok(ImportFormat::LffXml),
        Some("tsv") => return Ok(ImportFormat::Tsv),
        Some("dat") => return Ok(ImportFormat::PbrtDat),
        Some("zmx") => return Ok(ImportFormat::Zmx),
        _ => {}
    }
    let text = source.trim_start_matches('\u{feff}').trim_start();
    if text.starts_with('<') {
        return Ok(ImportFormat::LffXml);
    }
    let first_word = text.split_whitespace().next().unwrap_or("");
    if ["VERS", "MODE", "NAME", "UNIT", "SURF"].contains(&first_word) {
        return Ok(ImportFormat::Zmx);
    }
    let first_row = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .find(|l| !l.is_empty());
    if let Some(row) = first_row {
        let columns: Vec<&str> = row.split_whitespace().collect();
        let numeric = |c: &&str| c.parse::<f64>().is_ok();
        if columns.len() == tsv::TSV_COLUMNS.len()
            && columns[..5].iter().all(numeric)
            && !numeric(&columns[5])
        {
            return Ok(ImportFormat::Tsv);
        }
        if columns.len() == 4 && columns.iter().all(numeric) {
            return Ok(ImportFormat::PbrtDat);
        }
    }
    Err(ImportError::file(
        file,
        "cannot tell the format: not .xml, .tsv, .dat or .zmx, and the content is neither XML, \
         Zemax keywords, six-column TSV rows nor four-number pbrt rows",
    ))
}

/// Writes `lens` at zoom `position` (the default position of a zoom when `None`) in
/// `format`. Fails for an unknown position, or what the format cannot express (pbrt: a flat
/// refracting surface or a curved stop).
pub fn export_lens(
    lens: &LensFile,
    position: Option<&str>,
    format: ExportFormat,
) -> Result<String, ImportError> {
    match format {
        ExportFormat::Tsv => tsv::write_tsv_lens(lens, position),
        ExportFormat::LffXml => lff_xml::write_lff_xml_lens(lens, position),
        ExportFormat::PbrtDat => pbrt_dat::write_pbrt_lens(lens, position),
        ExportFormat::Zmx => zmx_writer::write_zmx_lens(lens, position),
    }
}

/// The import format that reads what `format` writes.
pub fn import_format_of(format: ExportFormat) -> ImportFormat {
    match format {
        ExportFormat::Tsv => ImportFormat::Tsv,
        ExportFormat::LffXml => ImportFormat::LffXml,
        ExportFormat::PbrtDat => ImportFormat::PbrtDat,
        ExportFormat::Zmx => ImportFormat::Zmx,
    }
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod zmx_tests;
