//! Deterministic zip archives (FMU now, SSP later): same entries in, same
//! bytes out.

use std::collections::BTreeSet;
use std::io::{self, Cursor, Write};
use std::path::Path;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// Deflate level used for every file entry.
pub const DEFLATE_LEVEL: i64 = 6;

/// One file of an archive: a `/`-separated relative path and its bytes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArchiveEntry {
    pub path: String,
    pub data: Vec<u8>,
    /// Unix mode 0o755 instead of 0o644 (shared libraries, scripts).
    pub executable: bool,
}

impl ArchiveEntry {
    /// A regular (0o644) file.
    pub fn file(path: impl Into<String>, data: impl Into<Vec<u8>>) -> Self {
        Self {
            path: path.into(),
            data: data.into(),
            executable: false,
        }
    }
    /// An executable (0o755) file.
    pub fn executable(path: impl Into<String>, data: impl Into<Vec<u8>>) -> Self {
        Self {
            path: path.into(),
            data: data.into(),
            executable: true,
        }
    }
}

/// The zip archive of `entries`, in the given order. Every directory is
/// written as its own entry (0o755) just before the first file inside it.
/// Timestamps are 1980-01-01 00:00:00, files are deflated at
/// [`DEFLATE_LEVEL`] with mode 0o644 (0o755 if executable). Rejects empty,
/// absolute, `..`, backslash or duplicate paths.
pub fn zip_bytes(entries: &[ArchiveEntry]) -> io::Result<Vec<u8>> {
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    let base = SimpleFileOptions::default()
        .last_modified_time(DateTime::DEFAULT)
        .large_file(false);
    let dir_opts = base
        .compression_method(CompressionMethod::Stored)
        .unix_permissions(0o755);
    let mut dirs = BTreeSet::new();
    let mut files = BTreeSet::new();
    for e in entries {
        check_path(&e.path)?;
        if !files.insert(e.path.as_str()) {
            return Err(invalid(format!("duplicate archive path {:?}", e.path)));
        }
        let parts: Vec<&str> = e.path.split('/').collect();
        for i in 1..parts.len() {
            let dir = format!("{}/", parts[..i].join("/"));
            if dirs.insert(dir.clone()) {
                zip.add_directory(dir, dir_opts).map_err(io::Error::other)?;
            }
        }
        let opts = base
            .compression_method(CompressionMethod::Deflated)
            .compression_level(Some(DEFLATE_LEVEL))
            .unix_permissions(if e.executable { 0o755 } else { 0o644 });
        zip.start_file(e.path.as_str(), opts)
            .map_err(io::Error::other)?;
        zip.write_all(&e.data)?;
    }
    Ok(zip.finish().map_err(io::Error::other)?.into_inner())
}

/// Writes [`zip_bytes`] of `entries` to `path` (parent directories
/// created), atomically: into a temporary file beside it, then renamed, so a
/// process reading the archive meanwhile sees the old one or the new one,
/// never a part.
pub fn write_zip(path: &Path, entries: &[ArchiveEntry]) -> io::Result<()> {
    let bytes = zip_bytes(entries)?;
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent)?;
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(format!(".{}.tmp", std::process::id()));
    let tmp = std::path::PathBuf::from(tmp);
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path).inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })
}

fn check_path(p: &str) -> io::Result<()> {
    let bad = p.is_empty()
        || p.starts_with('/')
        || p.ends_with('/')
        || p.contains('\\')
        || p.split('/').any(|s| s.is_empty() || s == "." || s == "..");
    if bad {
        Err(invalid(format!("invalid archive path {p:?}")))
    } else {
        Ok(())
    }
}

fn invalid(msg: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, msg)
}
