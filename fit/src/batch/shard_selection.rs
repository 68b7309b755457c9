//! Which shard of a batch this process runs: `--shard I/N` on the command line, or the
//! scheduler's environment. Shards are numbered from 0 to N − 1.
//!
//! - Slurm job arrays: `SLURM_ARRAY_TASK_ID` and `SLURM_ARRAY_TASK_COUNT`; the index is the
//!   task id minus `SLURM_ARRAY_TASK_MIN` (so `--array=0-7` and `--array=1-8` both give
//!   shards 0–7 of 8). With `--shards N` the task id itself is the index and N the count,
//!   so that `sbatch --array=3,5 ...  --shards 8` reruns shards 3 and 5 of 8.
//! - Kubernetes Indexed Jobs: `JOB_COMPLETION_INDEX` with `--shards N` (the Job's
//!   `completions`).
//!
//! Every disagreement (a flag against the environment, both schedulers at once) is an error
//! naming the variables and their values, never a silent choice.

use std::fmt;

/// Most shards a batch may be split into.
pub const MAX_SHARDS: u64 = 1_000_000;

/// One shard of a batch: this process runs the items the partition gives shard `index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShardSelection {
    /// From 0 to `count` − 1.
    pub index: usize,
    /// Number of shards, ≥ 1.
    pub count: usize,
}

impl ShardSelection {
    /// The whole batch in one process.
    pub const WHOLE_BATCH: ShardSelection = ShardSelection { index: 0, count: 1 };
}

impl fmt::Display for ShardSelection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// Environment variables read, in the order they are reported.
pub const SHARD_VARIABLES: &[&str] = &[
    "SLURM_ARRAY_TASK_ID",
    "SLURM_ARRAY_TASK_COUNT",
    "SLURM_ARRAY_TASK_MIN",
    "JOB_COMPLETION_INDEX",
];

/// Where a shard came from, for messages.
struct SourcedShard {
    selection: ShardSelection,
    source: String,
}

/// The shard from `--shard` (`shard_flag`), `--shards` (`shards_flag`) and the variables
/// `variable` returns (the process environment in the command, a map in tests). `Err` is a
/// one-line message naming the flag or variable and its value.
pub fn select_shard(
    shard_flag: Option<&str>,
    shards_flag: Option<usize>,
    variable: &dyn Fn(&str) -> Option<String>,
) -> Result<ShardSelection, String> {
    if shards_flag == Some(0) {
        return Err("--shards 0: the number of shards must be at least 1".to_string());
    }
    if let Some(count) = shards_flag {
        if count as u64 > MAX_SHARDS {
            return Err(format!(
                "--shards {count}: at most {MAX_SHARDS} shards are supported"
            ));
        }
    }
    let from_flag = shard_flag
        .map(parse_shard_flag)
        .transpose()?
        .map(|selection| SourcedShard {
            selection,
            source: format!("--shard {selection}"),
        });
    let from_slurm = slurm_shard(shards_flag, variable)?;
    let from_kubernetes = kubernetes_shard(shards_flag, variable)?;
    if let (Some(slurm), Some(kubernetes)) = (&from_slurm, &from_kubernetes) {
        return Err(format!(
            "both a Slurm array task ({}) and a Kubernetes completion index ({}) are set; unset one",
            slurm.source, kubernetes.source
        ));
    }
    let from_environment = from_slurm.or(from_kubernetes);
    let chosen = match (from_flag, from_environment) {
        (Some(flag), Some(environment)) if flag.selection != environment.selection => {
            return Err(format!(
                "{} disagrees with the scheduler's {} (shard {}); give one or make them agree",
                flag.source, environment.source, environment.selection
            ))
        }
        (Some(flag), _) => flag,
        (None, Some(environment)) => environment,
        (None, None) => match shards_flag {
            Some(count) => {
                return Err(format!(
                    "--shards {count} needs a shard index: --shard I/{count}, SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX"
                ))
            }
            None => return Ok(ShardSelection::WHOLE_BATCH),
        },
    };
    if let Some(count) = shards_flag {
        if count != chosen.selection.count {
            return Err(format!(
                "--shards {count} disagrees with {} ({} shards)",
                chosen.source, chosen.selection.count
            ));
        }
    }
    Ok(chosen.selection)
}

/// Parses `I/N` with 0 ≤ I < N.
pub fn parse_shard_flag(text: &str) -> Result<ShardSelection, String> {
    let shown = flarefit_schemas::error_text::echo_value(text);
    let Some((index, count)) = text.trim().split_once('/') else {
        return Err(format!(
            "--shard `{shown}`: expected INDEX/COUNT, like 0/8 (shards are numbered from 0)"
        ));
    };
    let index = whole_number(index.trim()).ok_or_else(|| {
        format!(
            "--shard `{shown}`: `{}` is not a whole number",
            index.trim()
        )
    })?;
    let count = whole_number(count.trim()).ok_or_else(|| {
        format!(
            "--shard `{shown}`: `{}` is not a whole number",
            count.trim()
        )
    })?;
    checked_selection(index, count).map_err(|problem| format!("--shard `{shown}`: {problem}"))
}

/// The Slurm array task's shard, when `SLURM_ARRAY_TASK_ID` is set.
fn slurm_shard(
    shards_flag: Option<usize>,
    variable: &dyn Fn(&str) -> Option<String>,
) -> Result<Option<SourcedShard>, String> {
    let Some(task_id) = read_number(variable, "SLURM_ARRAY_TASK_ID")? else {
        return Ok(None);
    };
    let shown_id = format!("SLURM_ARRAY_TASK_ID={task_id}");
    if let Some(count) = shards_flag {
        let selection = checked_selection(task_id, count as u64)
            .map_err(|problem| format!("{shown_id} with --shards {count}: {problem}"))?;
        return Ok(Some(SourcedShard {
            selection,
            source: format!("{shown_id} with --shards {count}"),
        }));
    }
    let Some(count) = read_number(variable, "SLURM_ARRAY_TASK_COUNT")? else {
        return Err(format!(
            "{shown_id} is set but SLURM_ARRAY_TASK_COUNT is not; give --shards N"
        ));
    };
    let minimum = read_number(variable, "SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
    let source =
        format!("{shown_id}, SLURM_ARRAY_TASK_MIN={minimum}, SLURM_ARRAY_TASK_COUNT={count}");
    let Some(index) = task_id.checked_sub(minimum) else {
        return Err(format!(
            "{source}: the task id is below the array's minimum"
        ));
    };
    let selection = checked_selection(index, count).map_err(|problem| {
        format!(
            "{source}: {problem} (submit the array as --array=0-{}, or give --shards N to use the task id as the index)",
            count.saturating_sub(1)
        )
    })?;
    Ok(Some(SourcedShard { selection, source }))
}

/// The Kubernetes Indexed Job's shard, when `JOB_COMPLETION_INDEX` is set.
fn kubernetes_shard(
    shards_flag: Option<usize>,
    variable: &dyn Fn(&str) -> Option<String>,
) -> Result<Option<SourcedShard>, String> {
    let Some(index) = read_number(variable, "JOB_COMPLETION_INDEX")? else {
        return Ok(None);
    };
    let source = format!("JOB_COMPLETION_INDEX={index}");
    let Some(count) = shards_flag else {
        return Err(format!(
            "{source} is set but --shards is not; give --shards N with N the Job's completions"
        ));
    };
    let selection = checked_selection(index, count as u64)
        .map_err(|problem| format!("{source} with --shards {count}: {problem}"))?;
    Ok(Some(SourcedShard {
        selection,
        source: format!("{source} with --shards {count}"),
    }))
}

/// The variable `name` as a whole number; `Ok(None)` when unset, `Err` naming it and its
/// value when it is not a whole number.
fn read_number(
    variable: &dyn Fn(&str) -> Option<String>,
    name: &str,
) -> Result<Option<u64>, String> {
    let Some(text) = variable(name) else {
        return Ok(None);
    };
    whole_number(text.trim()).map(Some).ok_or_else(|| {
        format!(
            "{name}=`{}` is not a whole number",
            flarefit_schemas::error_text::echo_value(&text)
        )
    })
}

/// Decimal digits only (no sign), as a number.
fn whole_number(text: &str) -> Option<u64> {
    if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    text.parse().ok()
}

/// `index`/`count` when 1 ≤ count ≤ [`MAX_SHARDS`] and index < count.
fn checked_selection(index: u64, count: u64) -> Result<ShardSelection, String> {
    if count == 0 {
        return Err("the number of shards must be at least 1".to_string());
    }
    if count > MAX_SHARDS {
        return Err(format!("at most {MAX_SHARDS} shards are supported"));
    }
    if index >= count {
        return Err(format!(
            "shard index {index} is not below the shard count {count} (shards are numbered 0 to {})",
            count - 1
        ));
    }
    Ok(ShardSelection {
        index: index as usize,
        count: count as usize,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn environment(pairs: &[(&str, &str)]) -> impl Fn(&str) -> Option<String> {
        let pairs: Vec<(String, String)> = pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        move |name| {
            pairs
                .iter()
                .find(|(k, _)| k == name)
                .map(|(_, v)| v.clone())
        }
    }

    fn select(
        shard: Option<&str>,
        shards: Option<usize>,
        pairs: &[(&str, &str)],
    ) -> Result<ShardSelection, String> {
        select_shard(shard, shards, &environment(pairs))
    }

    fn shard(index: usize, count: usize) -> ShardSelection {
        ShardSelection { index, count }
    }

    #[test]
    fn flags_and_schedulers_give_the_shard() {
        assert_eq!(select(None, None, &[]), Ok(ShardSelection::WHOLE_BATCH));
        assert_eq!(select(Some("2/5"), None, &[]), Ok(shard(2, 5)));
        assert_eq!(select(Some(" 0 / 1 "), Some(1), &[]), Ok(shard(0, 1)));
        let slurm = [
            ("SLURM_ARRAY_TASK_ID", "4"),
            ("SLURM_ARRAY_TASK_COUNT", "8"),
        ];
        assert_eq!(select(None, None, &slurm), Ok(shard(4, 8)));
        assert_eq!(select(Some("4/8"), Some(8), &slurm), Ok(shard(4, 8)));
        let one_based = [
            ("SLURM_ARRAY_TASK_ID", "8"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "8"),
        ];
        assert_eq!(select(None, None, &one_based), Ok(shard(7, 8)));
        // A rerun of some shards: `--array=3,5` with --shards 8.
        let rerun = [
            ("SLURM_ARRAY_TASK_ID", "5"),
            ("SLURM_ARRAY_TASK_MIN", "3"),
            ("SLURM_ARRAY_TASK_COUNT", "2"),
        ];
        assert_eq!(select(None, Some(8), &rerun), Ok(shard(5, 8)));
        let kubernetes = [("JOB_COMPLETION_INDEX", "3")];
        assert_eq!(select(None, Some(4), &kubernetes), Ok(shard(3, 4)));
    }

    #[test]
    fn bad_and_inconsistent_values_name_the_variable_and_value() {
        /// `--shard`, `--shards`, the environment, and what the message must contain.
        type Case<'a> = (
            Option<&'a str>,
            Option<usize>,
            Vec<(&'a str, &'a str)>,
            &'a [&'a str],
        );
        let cases: Vec<Case> = vec![
            (
                Some("3/3"),
                None,
                vec![],
                &["--shard `3/3`", "index 3", "count 3"],
            ),
            (Some("1/0"), None, vec![], &["--shard `1/0`", "at least 1"]),
            (Some("a/4"), None, vec![], &["`a` is not a whole number"]),
            (Some("-1/4"), None, vec![], &["`-1` is not a whole number"]),
            (Some("2"), None, vec![], &["--shard `2`", "INDEX/COUNT"]),
            (None, Some(0), vec![], &["--shards 0"]),
            (None, Some(4), vec![], &["--shards 4 needs a shard index"]),
            (
                Some("1/4"),
                Some(5),
                vec![],
                &["--shards 5 disagrees with --shard 1/4"],
            ),
            (
                None,
                None,
                vec![("SLURM_ARRAY_TASK_ID", "x7")],
                &["SLURM_ARRAY_TASK_ID=`x7` is not a whole number"],
            ),
            (
                None,
                None,
                vec![("SLURM_ARRAY_TASK_ID", "2")],
                &["SLURM_ARRAY_TASK_ID=2", "SLURM_ARRAY_TASK_COUNT is not"],
            ),
            (
                None,
                None,
                vec![
                    ("SLURM_ARRAY_TASK_ID", "9"),
                    ("SLURM_ARRAY_TASK_COUNT", "4"),
                ],
                &[
                    "SLURM_ARRAY_TASK_ID=9",
                    "SLURM_ARRAY_TASK_COUNT=4",
                    "index 9",
                ],
            ),
            (
                None,
                None,
                vec![
                    ("SLURM_ARRAY_TASK_ID", "0"),
                    ("SLURM_ARRAY_TASK_MIN", "1"),
                    ("SLURM_ARRAY_TASK_COUNT", "4"),
                ],
                &["SLURM_ARRAY_TASK_MIN=1", "below the array's minimum"],
            ),
            (
                None,
                None,
                vec![("JOB_COMPLETION_INDEX", "1")],
                &["JOB_COMPLETION_INDEX=1", "--shards is not"],
            ),
            (
                None,
                Some(2),
                vec![("JOB_COMPLETION_INDEX", "2")],
                &["JOB_COMPLETION_INDEX=2 with --shards 2", "index 2"],
            ),
            (
                None,
                Some(4),
                vec![("JOB_COMPLETION_INDEX", " ")],
                &["JOB_COMPLETION_INDEX=` ` is not a whole number"],
            ),
            (
                Some("1/4"),
                None,
                vec![
                    ("SLURM_ARRAY_TASK_ID", "2"),
                    ("SLURM_ARRAY_TASK_COUNT", "4"),
                ],
                &[
                    "--shard 1/4 disagrees",
                    "SLURM_ARRAY_TASK_ID=2",
                    "shard 2/4",
                ],
            ),
            (
                None,
                Some(4),
                vec![("SLURM_ARRAY_TASK_ID", "1"), ("JOB_COMPLETION_INDEX", "1")],
                &["both a Slurm array task", "JOB_COMPLETION_INDEX=1"],
            ),
        ];
        for (flag, shards, pairs, expected) in cases {
            let message = select(flag, shards, &pairs).unwrap_err();
            for part in expected {
                assert!(
                    message.contains(part),
                    "{flag:?} {shards:?} {pairs:?}: `{message}` lacks `{part}`"
                );
            }
            assert!(!message.contains('\n'), "{message}");
        }
    }
}
