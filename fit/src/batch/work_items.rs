//! The work items of a batch: every lens named (a zoom without `@position` is every
//! position), optionally split into ranges of its ghost list, each with its estimated cost.
//! The list depends only on the arguments and the config, so every shard derives the same
//! one; it becomes the batch manifest.

use flarefit_schemas::batch_manifest::{BatchManifest, BatchManifestItem};
use flarefit_schemas::codec::{content_hash, hash_to_hex};
use flarefit_schemas::coefficient_table::TABLE_FILE_EXTENSION;
use flarefit_schemas::error_text::escape_control_characters;
use flarefit_schemas::file_name_rule::{check_name_for_file, table_file_name};
use flarefit_schemas::fit_config::FitConfig;

use super::cost_estimate::estimated_cost;
use crate::fitting::fitted_ghosts;
use crate::fitting::lens_fit::lens_content_hash;
use crate::lens_argument::{resolve_lens_argument, resolve_lens_argument_quietly, ResolvedLens};

/// A batch's items and the lenses they fit.
pub struct BatchPlan {
    /// The items, as the manifest lists them.
    pub manifest: BatchManifest,
    /// The lenses resolved, each once.
    pub lenses: Vec<ResolvedLens>,
    /// For each item, its lens in `lenses` (`None`: the lens did not resolve).
    pub item_lenses: Vec<Option<usize>>,
}

impl BatchPlan {
    /// The lens of item `index`, when it resolved.
    pub fn lens_of(&self, index: usize) -> Option<&ResolvedLens> {
        self.item_lenses
            .get(index)
            .copied()
            .flatten()
            .and_then(|lens| self.lenses.get(lens))
    }
}

/// Every lens the arguments name, zooms expanded to their positions. A name that does not
/// resolve is kept as it is, so that the batch reports it in turn and goes on.
pub fn expand_lenses(names: &[String]) -> Vec<String> {
    let mut out = Vec::new();
    for name in names {
        let positions = if name.contains('@') {
            Vec::new()
        } else {
            resolve_lens_argument_quietly(name)
                .map(|resolved| {
                    resolved
                        .file
                        .position_names()
                        .iter()
                        .map(|p| format!("{name}@{p}"))
                        .collect()
                })
                .unwrap_or_default()
        };
        if positions.is_empty() {
            out.push(name.clone());
        } else {
            out.extend(positions);
        }
    }
    out
}

/// The half-open ranges splitting `ghost_count` ghosts into chunks of at most `chunk`,
/// as equal as possible (sizes differ by at most one); one range when it fits one chunk.
pub fn ghost_chunks(ghost_count: usize, chunk: usize) -> Vec<[usize; 2]> {
    let chunk = chunk.max(1);
    let pieces = ghost_count.div_ceil(chunk).max(1);
    (0..pieces)
        .map(|i| [i * ghost_count / pieces, (i + 1) * ghost_count / pieces])
        .collect()
}

/// The id of a part: the table's stem and its ghost range, `canon-zoom-long.ghosts-0-40`.
pub fn part_id(table: &str, range: [usize; 2]) -> String {
    format!("{}.ghosts-{}-{}", table_stem(table), range[0], range[1])
}

/// The table file name without `.fft`.
pub fn table_stem(table: &str) -> &str {
    table
        .strip_suffix(&format!(".{TABLE_FILE_EXTENSION}"))
        .unwrap_or(table)
}

/// The plan of a batch of `lens_arguments` fitted with `config`; lenses with more than
/// `ghost_chunk` ghosts are split into ghost ranges. Warnings about the lenses are printed
/// on standard error (as `fit` prints them).
pub fn plan_batch(
    lens_arguments: &[String],
    config: &FitConfig,
    ghost_chunk: Option<usize>,
) -> BatchPlan {
    let config_hash = hash_to_hex(&content_hash(config.to_toml_string().as_bytes()));
    let mut items: Vec<BatchManifestItem> = Vec::new();
    let mut lenses: Vec<ResolvedLens> = Vec::new();
    let mut item_lenses = Vec::new();
    let mut push = |items: &mut Vec<BatchManifestItem>, item, lens| {
        items.push(item);
        item_lenses.push(lens);
    };
    for argument in expand_lenses(lens_arguments) {
        let resolved = match resolve_lens_argument(&argument) {
            Ok(resolved) => resolved,
            Err(error) => {
                let problem = format!("{error:#}");
                let item = unresolved_item(&items, &argument, problem);
                push(&mut items, item, None);
                continue;
            }
        };
        let table = table_file_name(&resolved.file.name, resolved.position.as_deref());
        let lens_hash = hash_to_hex(&lens_content_hash(
            &resolved.file,
            resolved.position.as_deref(),
        ));
        if let Err(problem) = check_name_for_file(&table) {
            let item = unresolved_item(&items, &argument, format!("table `{table}` {problem}"));
            push(&mut items, item, None);
            continue;
        }
        if let Some(earlier) = items.iter().find(|i| i.table.as_deref() == Some(&table)) {
            if earlier.lens_hash_sha256.as_deref() == Some(lens_hash.as_str()) {
                continue;
            }
            let problem = format!(
                "writes the same table `{table}` as lens `{}`, which is another lens of the same name; rename one",
                earlier.lens
            );
            let item = unresolved_item(&items, &argument, problem);
            push(&mut items, item, None);
            continue;
        }
        let ghost_count = fitted_ghosts(&resolved.system, config).len();
        let ranges: Vec<Option<[usize; 2]>> = match ghost_chunk {
            Some(chunk) if ghost_count > chunk => ghost_chunks(ghost_count, chunk)
                .into_iter()
                .map(Some)
                .collect(),
            _ => vec![None],
        };
        let lens_index = lenses.len();
        lenses.push(resolved);
        for range in ranges {
            let fitted = range.map_or(ghost_count, |[a, b]| b - a);
            let item = BatchManifestItem {
                id: match range {
                    Some(range) => part_id(&table, range),
                    None => table_stem(&table).to_string(),
                },
                lens: argument.clone(),
                table: Some(table.clone()),
                ghosts: range,
                ghost_count,
                lens_hash_sha256: Some(lens_hash.clone()),
                estimated_cost: estimated_cost(fitted, config.zones.count),
                problem: None,
            };
            push(&mut items, item, Some(lens_index));
        }
    }
    BatchPlan {
        manifest: BatchManifest::new(config_hash, items),
        lenses,
        item_lenses,
    }
}

/// An item for a lens that cannot be fitted: id `unresolved-<argument>` (characters other
/// than letters, digits, `-` and `_` become `_`, cut at 60, numbered when repeated).
fn unresolved_item(
    items: &[BatchManifestItem],
    argument: &str,
    problem: String,
) -> BatchManifestItem {
    let readable: String = argument
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .take(60)
        .collect();
    let base = format!("unresolved-{readable}");
    let mut id = base.clone();
    let mut serial = 2;
    while items.iter().any(|item| item.id == id) {
        id = format!("{base}-{serial}");
        serial += 1;
    }
    BatchManifestItem {
        id,
        lens: escape_control_characters(argument),
        table: None,
        ghosts: None,
        ghost_count: 0,
        lens_hash_sha256: None,
        estimated_cost: 0,
        problem: Some(escape_control_characters(&problem)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ghost_chunks_cover_the_list_in_near_equal_ranges() {
        assert_eq!(ghost_chunks(13, 5), [[0, 4], [4, 8], [8, 13]]);
        assert_eq!(ghost_chunks(13, 13), [[0, 13]]);
        assert_eq!(ghost_chunks(312, 40).len(), 8);
        for (count, chunk) in [(312, 40), (73, 10), (7, 1), (42, 41)] {
            let ranges = ghost_chunks(count, chunk);
            assert_eq!(ranges[0][0], 0);
            assert_eq!(ranges.last().unwrap()[1], count);
            for pair in ranges.windows(2) {
                assert_eq!(pair[0][1], pair[1][0]);
            }
            assert!(ranges.iter().all(|[a, b]| b > a && b - a <= chunk));
        }
    }

    #[test]
    fn the_plan_splits_big_lenses_and_keeps_bad_ones_as_failures() {
        let config = FitConfig::quick_preset();
        let arguments = [
            "heliar-tronnier".to_string(),
            "heliar-tronnier".to_string(),
            "no-such-lens".to_string(),
            "double-gauss-angenieux".to_string(),
        ];
        let plan = plan_batch(&arguments, &config, Some(20));
        let ids: Vec<&str> = plan.manifest.items.iter().map(|i| i.id.as_str()).collect();
        assert_eq!(
            ids,
            [
                "heliar-tronnier",
                "unresolved-no-such-lens",
                "double-gauss-angenieux.ghosts-0-14",
                "double-gauss-angenieux.ghosts-14-28",
                "double-gauss-angenieux.ghosts-28-42",
            ]
        );
        assert!(plan.manifest.items[1].problem.is_some());
        assert!(plan.lens_of(1).is_none() && plan.lens_of(4).is_some());
        assert_eq!(
            plan.manifest.items[0].estimated_cost,
            13 * config.zones.count as u64
        );
        plan.manifest.validate("plan").unwrap();
        let again = plan_batch(&arguments, &config, Some(20));
        assert_eq!(again.manifest.to_json_text(), plan.manifest.to_json_text());
    }
}
