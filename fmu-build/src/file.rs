//! File system calls whose error names the file: [`FileError`], shared by
//! every module that reads or writes one.

use std::io;
use std::path::{Path, PathBuf};

/// A file or folder that could not be read, written, created or copied:
/// `cannot <action> <path>: <the system's reason>`.
#[derive(Debug, thiserror::Error)]
#[error("cannot {action} {}: {error}", .path.display())]
pub struct FileError {
    /// `"read"`, `"write"`, `"create"` (a folder) or `"copy"`.
    pub action: &'static str,
    /// The file or folder (for a copy, the file copied).
    pub path: PathBuf,
    pub error: io::Error,
}

impl FileError {
    /// The error of `action` on `path`.
    pub fn new(action: &'static str, path: &Path, error: io::Error) -> Self {
        Self {
            action,
            path: path.to_path_buf(),
            error,
        }
    }
}

/// [`std::fs::read`].
pub fn read(path: &Path) -> Result<Vec<u8>, FileError> {
    std::fs::read(path).map_err(|e| FileError::new("read", path, e))
}

/// [`std::fs::write`].
pub fn write(path: &Path, data: impl AsRef<[u8]>) -> Result<(), FileError> {
    std::fs::write(path, data).map_err(|e| FileError::new("write", path, e))
}

/// [`std::fs::create_dir_all`].
pub fn create_dir_all(path: &Path) -> Result<(), FileError> {
    std::fs::create_dir_all(path).map_err(|e| FileError::new("create", path, e))
}

/// [`std::fs::copy`] of `from` to `to` (the error names `from`).
pub fn copy(from: &Path, to: &Path) -> Result<u64, FileError> {
    std::fs::copy(from, to).map_err(|e| FileError::new("copy", from, e))
}
