//! Where the ABI tests find the FMUs' shared library: cargo's target
//! directory, and the binary extracted from a built archive. Shared by the
//! FMI 2.0 (tests/abi/mod.rs) and FMI 3.0 (tests/abi3/mod.rs) test support.

use std::path::{Path, PathBuf};

/// Cargo's target directory (`CARGO_TARGET_DIR`, relative to the crate
/// root, or `<crate root>/target`).
pub fn target_dir() -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    match std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from) {
        Some(p) if p.is_absolute() => p,
        Some(p) => root.join(p),
        None => root.join("target"),
    }
}

/// Extracts `binaries/<platform>/<id>.so` of `fmu` into `<target>/<folder>`,
/// named per process (tests run in parallel processes).
pub fn extract_so(fmu: &Path, platform: &str, folder: &str, id: &str) -> Result<PathBuf, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let entry = format!("binaries/{platform}/{id}.so");
    let mut f = zip
        .by_name(&entry)
        .map_err(|e| format!("{}: no {entry}: {e}", fmu.display()))?;
    let dir = target_dir().join(folder);
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let out = dir.join(format!("{id}-{}.so", std::process::id()));
    let mut w = std::fs::File::create(&out).map_err(|e| e.to_string())?;
    std::io::copy(&mut f, &mut w).map_err(|e| e.to_string())?;
    Ok(out)
}
