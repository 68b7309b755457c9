//! A fitted coefficient table (or a scene-export asset, the same format) as a Bevy asset:
//! `asset_server.load::<FlareTableAsset>("lens.fft")`. The bytes go through the runtime's
//! validated loader, so a broken file is a load error naming the file, never a panic.

use std::sync::Arc;

use bevy_asset::io::Reader;
use bevy_asset::{Asset, AssetLoader, LoadContext};
use bevy_reflect::TypePath;
use flarefit_runtime::{FlareTable, RuntimeError};

/// File extensions the loader claims: `.fft` (what `flarefit fit`, `batch` and `export`
/// write).
pub const FLARE_TABLE_EXTENSIONS: &[&str] = &["fft"];

/// A loaded table, shared with the render world without a copy.
#[derive(Asset, TypePath, Debug, Clone)]
pub struct FlareTableAsset {
    /// The table, as the runtime loaded it.
    pub table: Arc<FlareTable>,
}

/// Why a table did not load.
#[derive(Debug, thiserror::Error)]
pub enum FlareTableLoadError {
    /// The asset source could not be read.
    #[error("table `{path}`: {source}")]
    Read {
        /// The asset path.
        path: String,
        /// What the reader said.
        source: std::io::Error,
    },
    /// The bytes are not a valid table (the runtime's error names the field and value).
    #[error("{0}")]
    Table(#[from] RuntimeError),
}

/// Loads `.fft` tables through [`FlareTable::from_bytes`].
#[derive(Debug, Default, TypePath)]
pub struct FlareTableLoader;

impl AssetLoader for FlareTableLoader {
    type Asset = FlareTableAsset;
    type Settings = ();
    type Error = FlareTableLoadError;

    async fn load(
        &self,
        reader: &mut dyn Reader,
        _settings: &Self::Settings,
        load_context: &mut LoadContext<'_>,
    ) -> Result<FlareTableAsset, FlareTableLoadError> {
        let path = load_context.path().to_string();
        let mut bytes = Vec::new();
        reader
            .read_to_end(&mut bytes)
            .await
            .map_err(|source| FlareTableLoadError::Read {
                path: path.clone(),
                source,
            })?;
        let table = FlareTable::from_bytes(&bytes, &path)?;
        Ok(FlareTableAsset {
            table: Arc::new(table),
        })
    }

    fn extensions(&self) -> &[&str] {
        FLARE_TABLE_EXTENSIONS
    }
}
