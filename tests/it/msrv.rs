//! The declared minimum supported Rust version is true: no package of the locked dependency
//! tree needs a newer Rust than the workspace's `rust-version` (checked with `cargo
//! metadata`, so it works without installing that toolchain).

use std::process::Command;

use serde_json::Value;

/// `"1.89"` or `"1.85.0"` as comparable numbers.
fn version(v: &str) -> Vec<u64> {
    v.split('.').map(|p| p.parse().unwrap_or(0)).collect()
}

#[test]
fn rust_version_covers_every_locked_dependency() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--locked"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: Value = serde_json::from_slice(&out.stdout).unwrap();
    let packages = meta["packages"].as_array().unwrap();
    let ours = packages
        .iter()
        .find(|p| p["name"] == "standoff")
        .and_then(|p| p["rust_version"].as_str())
        .expect("the facade declares a rust-version");
    let mut needs: Vec<(Vec<u64>, String)> = packages
        .iter()
        .filter_map(|p| {
            let rv = p["rust_version"].as_str()?;
            Some((
                version(rv),
                format!("{} {} needs {rv}", p["name"], p["version"]),
            ))
        })
        .collect();
    needs.sort();
    let (newest, who) = needs.last().cloned().unwrap();
    assert!(
        newest <= version(ours),
        "rust-version = {ours} is too old: {who}"
    );
    // The check has something to check: most crates of the tree declare a rust-version.
    assert!(
        needs.len() > 50,
        "only {} packages declare a rust-version",
        needs.len()
    );
}
