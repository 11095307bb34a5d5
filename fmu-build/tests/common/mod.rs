//! Shared by the fmu-build integration tests: the built FMUs.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::SystemTime;

fn newest(dir: &Path) -> Option<SystemTime> {
    let mut best = None;
    for e in std::fs::read_dir(dir).ok()?.flatten() {
        let p = e.path();
        let t = if p.is_dir() {
            newest(&p)
        } else {
            e.metadata().and_then(|m| m.modified()).ok()
        };
        best = best.max(t);
    }
    best
}

/// The FMU folder, built by `fmu-build build` if an FMU is missing or older
/// than the sources.
pub fn fmus() -> PathBuf {
    let root = fmu_build::cargo::workspace_root();
    let dir = fmu_build::cargo::target_dir().join("fmu");
    let built = ["ContinuumSpaceRobot.fmu", "ExplicitTimeController.fmu"]
        .iter()
        .map(|f| {
            std::fs::metadata(dir.join(f))
                .and_then(|m| m.modified())
                .ok()
        })
        .min()
        .flatten();
    let src = [
        newest(&root.join("src")),
        newest(&root.join("modelDescription/src")),
        newest(&root.join("fmi-layer/src")),
        newest(&root.join("fmtnum/src")),
        newest(&root.join("fmu-build/src")),
    ]
    .into_iter()
    .flatten()
    .max();
    if built.is_none() || src > built {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        eprintln!("building the FMUs in {} (missing or stale)", dir.display());
        let out = Command::new(&cargo)
            .current_dir(&root)
            .args(["run", "--release", "-q", "-p", "fmu-build", "--", "build"])
            .env_remove("CARGO_PRIMARY_PACKAGE")
            .env_remove("CARGO_TARGET_TMPDIR")
            .output()
            .unwrap_or_else(|e| panic!("cannot run {cargo:?}: {e}"));
        assert!(
            out.status.success(),
            "`fmu-build build` failed:\n{}\n{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    dir
}
