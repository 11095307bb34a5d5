//! Building the `spacerobot` shared library with cargo.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root (the directory of the top-level `Cargo.toml`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives inside the workspace")
        .to_path_buf()
}

/// Cargo's target directory: `CARGO_TARGET_DIR` if set, else `<root>/target`.
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                workspace_root().join(d)
            }
        }
        _ => workspace_root().join("target"),
    }
}

/// The output folder of a cargo profile (`dev` builds into `debug`).
pub fn profile_dir(profile: &str) -> PathBuf {
    let sub = match profile {
        "dev" | "debug" | "test" => "debug",
        "release" | "bench" => "release",
        other => other,
    };
    target_dir().join(sub)
}

/// Runs `cargo build --lib -p spacerobot --profile PROFILE` (cargo from the
/// `CARGO` env var if set) and returns the path of `libspacerobot.so`.
pub fn build_shared_library(profile: &str) -> Result<PathBuf, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let profile_arg = if profile == "debug" { "dev" } else { profile };
    let status = Command::new(&cargo)
        .current_dir(workspace_root())
        .args([
            "build",
            "--lib",
            "-p",
            "spacerobot",
            "--profile",
            profile_arg,
        ])
        .status()
        .map_err(|e| format!("cannot run {}: {e}", Path::new(&cargo).display()))?;
    if !status.success() {
        return Err(format!("cargo build of spacerobot failed ({status})"));
    }
    let so = profile_dir(profile).join("libspacerobot.so");
    if !so.is_file() {
        return Err(format!(
            "cargo build succeeded but {} is missing",
            so.display()
        ));
    }
    Ok(so)
}
