//! Building the `spacerobot` shared library with cargo.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus};

/// Why the shared library was not built.
#[derive(Debug, thiserror::Error)]
pub enum CargoError {
    /// cargo could not be started.
    #[error("cannot run {}: {error}", .cargo.display())]
    Spawn {
        cargo: PathBuf,
        error: std::io::Error,
    },
    /// cargo ran and failed (its own messages are on stderr).
    #[error("cargo build of spacerobot failed ({0})")]
    Failed(ExitStatus),
    /// cargo succeeded but the library is not where it should be.
    #[error("cargo build succeeded but {} is missing", .0.display())]
    Missing(PathBuf),
}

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
pub fn build_shared_library(profile: &str) -> Result<PathBuf, CargoError> {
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
        .map_err(|error| CargoError::Spawn {
            cargo: PathBuf::from(&cargo),
            error,
        })?;
    if !status.success() {
        return Err(CargoError::Failed(status));
    }
    let so = profile_dir(profile).join("libspacerobot.so");
    if !so.is_file() {
        return Err(CargoError::Missing(so));
    }
    Ok(so)
}
