//! Fixed-size arrays of TOML files read with their exact length: serde's own `[T; N]`
//! reads the first N elements and ignores the rest, so `b = [1, 2, 3, 4, 5]` or
//! `resolution = [1920, 1080, 3]` would pass. Use with `#[serde(deserialize_with = ...)]`.

use serde::de::{Deserialize, Deserializer, Error};

/// Deserializes exactly `N` elements; more or fewer is an error naming both counts.
pub fn exactly<'de, D, T, const N: usize>(deserializer: D) -> Result<[T; N], D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    let values = Vec::<T>::deserialize(deserializer)?;
    let found = values.len();
    values
        .try_into()
        .map_err(|_| D::Error::custom(format!("expected an array of {N} values, found {found}")))
}

/// [`exactly`] for an optional field (use with `#[serde(default)]`).
pub fn optional_exactly<'de, D, T, const N: usize>(
    deserializer: D,
) -> Result<Option<[T; N]>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    exactly(deserializer).map(Some)
}
