//! The workspace's crates and what each depends on, read from the `Cargo.toml` files, so
//! that the dependency rules of ARCHITECTURE.md ("runtime never depends on lenses or fit")
//! can be checked without running cargo.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The dependency tables of a manifest, outside `[target.*]`.
const NORMAL_TABLES: &[&str] = &["dependencies", "build-dependencies"];
const DEV_TABLE: &str = "dev-dependencies";

/// One workspace member.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WorkspaceCrate {
    /// `package.name`.
    pub name: String,
    /// The member's folder, relative to the root.
    pub folder: String,
    /// Package names of its normal and build dependencies (every target).
    pub dependencies: BTreeSet<String>,
    /// Package names of its dev-dependencies (every target).
    pub dev_dependencies: BTreeSet<String>,
}

/// Every member of the workspace at `root`, in `workspace.members` order. Errors name the
/// manifest and what is wrong with it.
pub fn workspace_crates(root: &Path) -> Result<Vec<WorkspaceCrate>, String> {
    let workspace = read_manifest(&root.join("Cargo.toml"))?;
    let renames = workspace_renames(&workspace);
    let members = workspace
        .get("workspace")
        .and_then(|w| w.get("members"))
        .and_then(|m| m.as_array())
        .ok_or("Cargo.toml: no workspace.members array")?;
    members
        .iter()
        .map(|member| {
            let folder = member
                .as_str()
                .ok_or("Cargo.toml: workspace.members holds a non-string")?;
            let manifest_path = root.join(folder).join("Cargo.toml");
            let manifest = read_manifest(&manifest_path)?;
            let name = manifest
                .get("package")
                .and_then(|p| p.get("name"))
                .and_then(|n| n.as_str())
                .ok_or(format!("{}: no package.name", manifest_path.display()))?;
            let mut dependencies = BTreeSet::new();
            let mut dev_dependencies = BTreeSet::new();
            for table in dependency_tables(&manifest) {
                let into = if table.0 == DEV_TABLE {
                    &mut dev_dependencies
                } else {
                    &mut dependencies
                };
                into.extend(package_names(table.1, &renames));
            }
            Ok(WorkspaceCrate {
                name: name.to_string(),
                folder: folder.to_string(),
                dependencies,
                dev_dependencies,
            })
        })
        .collect()
}

/// Every package `name` can link: its own dependencies and dev-dependencies, and the normal
/// dependencies of the workspace crates among them, transitively.
pub fn dependency_closure(crates: &[WorkspaceCrate], name: &str) -> BTreeSet<String> {
    let by_name: BTreeMap<&str, &WorkspaceCrate> =
        crates.iter().map(|c| (c.name.as_str(), c)).collect();
    let mut reached = BTreeSet::new();
    let mut pending: Vec<String> = by_name.get(name).map_or_else(Vec::new, |c| {
        c.dependencies
            .iter()
            .chain(&c.dev_dependencies)
            .cloned()
            .collect()
    });
    while let Some(next) = pending.pop() {
        if reached.insert(next.clone()) {
            if let Some(member) = by_name.get(next.as_str()) {
                pending.extend(member.dependencies.iter().cloned());
            }
        }
    }
    reached
}

fn read_manifest(path: &Path) -> Result<toml::Table, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    text.parse::<toml::Table>()
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// `[workspace.dependencies]` entries that rename a package (`package = "..."`).
fn workspace_renames(workspace: &toml::Table) -> BTreeMap<String, String> {
    workspace
        .get("workspace")
        .and_then(|w| w.get("dependencies"))
        .and_then(|d| d.as_table())
        .map(|table| {
            table
                .iter()
                .filter_map(|(key, value)| {
                    let package = value.get("package")?.as_str()?;
                    Some((key.clone(), package.to_string()))
                })
                .collect()
        })
        .unwrap_or_default()
}

/// (table name, table) of every dependency table, `[target.*]` ones included.
fn dependency_tables(manifest: &toml::Table) -> Vec<(&'static str, &toml::Table)> {
    let mut tables = Vec::new();
    tables_of(manifest, &mut tables);
    if let Some(targets) = manifest.get("target").and_then(|t| t.as_table()) {
        for target in targets.values().filter_map(|t| t.as_table()) {
            tables_of(target, &mut tables);
        }
    }
    tables
}

/// The dependency tables directly inside `holder`.
fn tables_of<'a>(holder: &'a toml::Table, tables: &mut Vec<(&'static str, &'a toml::Table)>) {
    for &name in NORMAL_TABLES.iter().chain([&DEV_TABLE]) {
        if let Some(table) = holder.get(name).and_then(|t| t.as_table()) {
            tables.push((name, table));
        }
    }
}

/// The package names a dependency table names: the key, or its `package` rename (from the
/// entry or, for `workspace = true` entries, from the workspace table).
fn package_names(table: &toml::Table, renames: &BTreeMap<String, String>) -> Vec<String> {
    table
        .iter()
        .map(|(key, value)| {
            if let Some(package) = value.get("package").and_then(|p| p.as_str()) {
                return package.to_string();
            }
            let inherited = value.get("workspace").and_then(|w| w.as_bool()) == Some(true);
            match renames.get(key) {
                Some(package) if inherited => package.clone(),
                _ => key.clone(),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(root: &Path, path: &str, text: &str) {
        let full = root.join(path);
        std::fs::create_dir_all(full.parent().unwrap()).unwrap();
        flarefit_schemas::atomic_write::write_atomically(full, text.as_bytes()).unwrap();
    }

    #[test]
    fn closures_follow_renames_targets_and_members_normal_dependencies() {
        let root = tempfile::tempdir().unwrap();
        let root = root.path();
        write(
            root,
            "Cargo.toml",
            "[workspace]\nmembers = [\"a\", \"b\", \"c\", \"d\"]\n\
             [workspace.dependencies]\nbee = { path = \"b\", package = \"b\" }\n",
        );
        write(
            root,
            "a/Cargo.toml",
            "[package]\nname = \"a\"\n[dependencies]\nbee.workspace = true\n\
             [target.'cfg(unix)'.dev-dependencies]\nserde = \"1\"\n",
        );
        write(
            root,
            "b/Cargo.toml",
            "[package]\nname = \"b\"\n[dependencies]\nsee = { path = \"c\", package = \"c\" }\n\
             [dev-dependencies]\nd = { path = \"d\" }\n",
        );
        write(
            root,
            "c/Cargo.toml",
            "[package]\nname = \"c\"\n[build-dependencies]\ncc = \"1\"\n",
        );
        write(root, "d/Cargo.toml", "[package]\nname = \"d\"\n");
        let crates = workspace_crates(root).unwrap();
        assert_eq!(crates.len(), 4);
        assert_eq!(crates[0].dependencies, BTreeSet::from(["b".to_string()]));
        assert_eq!(
            crates[0].dev_dependencies,
            BTreeSet::from(["serde".to_string()])
        );
        let closure: Vec<String> = dependency_closure(&crates, "a").into_iter().collect();
        // b's dev-dependency d is not part of a's graph.
        assert_eq!(closure, ["b", "c", "cc", "serde"]);
        assert!(workspace_crates(&root.join("missing")).is_err());
    }
}
