//! `flarefit batch` as a library: a lens library fitted by many processes at once under
//! an existing scheduler (Slurm job arrays, Kubernetes Indexed Jobs), into one shared
//! output directory.
//!
//! - [`work_items`]: the items (lens at a zoom position, or a range of its ghosts) and the
//!   plan every shard derives from the same arguments; [`cost_estimate`] weighs them;
//! - [`balanced_partition`]: the deterministic, cost-balanced split into shards;
//! - [`shard_selection`]: which shard this process is (`--shard`, the environment);
//! - [`shard_run`]: one shard's run (manifest, fits, logs, merges);
//! - [`item_files`], [`item_log`]: where an item's table, part and log go;
//! - [`item_status`]: `flarefit batch status`;
//! - [`ghost_range_merge`]: one table from the parts of its ghost ranges.

pub mod balanced_partition;
pub mod cost_estimate;
pub mod ghost_range_merge;
pub mod item_files;
pub mod item_log;
pub mod item_status;
pub mod shard_run;
pub mod shard_selection;
pub mod work_items;
