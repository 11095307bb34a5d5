//! Packaging one FMU: modelDescription.xml, the Linux binary and the
//! generated documentation, as a deterministic zip. The same code packages
//! the FMI 2.0 and the FMI 3.0 archive of a description ([`FmiVersion`]);
//! both hold the same shared library, which implements both interfaces.

use std::path::{Path, PathBuf};

use model_description::writer::guid;
use model_description::ModelDescription;

use crate::archive::{write_zip, ArchiveEntry};
use crate::docs::index_html_for;
use crate::file::FileError;
pub use crate::version::{FmiVersion, NoFmi3};

/// No FMU of the registry has this model identifier.
#[derive(Debug, thiserror::Error)]
#[error("no registered FMU {0}")]
pub struct NotRegistered(pub String);

/// Why an FMU (or its modelDescription.xml) was not written.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// The model identifier is not a C identifier.
    #[error("model identifier {0:?} is not a valid C identifier")]
    InvalidIdentifier(String),
    /// The description's GUID is not the digest of the description.
    #[error(
        "{model_identifier}: GUID {guid:?} does not match the description (expected {expected}); build it with with_guid()"
    )]
    GuidMismatch {
        model_identifier: String,
        guid: String,
        expected: String,
    },
    #[error(transparent)]
    NoFmi3(#[from] NoFmi3),
    #[error(transparent)]
    File(#[from] FileError),
}

/// What [`write_fmu`] produced.
#[derive(Clone, Debug)]
pub struct BuiltFmu {
    pub path: PathBuf,
    pub size: u64,
    /// The GUID (FMI 2.0) or the instantiation token (FMI 3.0).
    pub guid: String,
    pub model_identifier: String,
    pub version: FmiVersion,
}

/// The registered FMU description with model identifier `id`.
pub fn registered(id: &str) -> Result<&'static ModelDescription, NotRegistered> {
    spacerobot::fmus::registry()
        .iter()
        .map(|e| (e.description)())
        .find(|m| m.co_simulation.model_identifier == id)
        .ok_or_else(|| NotRegistered(id.to_string()))
}

/// Checks what the packager relies on: a usable model identifier, a GUID
/// that matches the description (see `ModelDescription::with_guid`) and an
/// FMI 3.0 form of it (see `model_description::fmi3`).
pub fn check_description(md: &ModelDescription) -> Result<(), PackageError> {
    let id = &md.co_simulation.model_identifier;
    let valid_id = id
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid_id {
        return Err(PackageError::InvalidIdentifier(id.clone()));
    }
    let expected = guid(md);
    if md.guid != expected {
        return Err(PackageError::GuidMismatch {
            model_identifier: id.clone(),
            guid: md.guid.clone(),
            expected,
        });
    }
    FmiVersion::V3.token(md)?;
    Ok(())
}

/// The FMI 2.0 archive entries of the FMU of `md` with shared library bytes
/// `so`, then `extra`.
pub fn fmu_entries(
    md: &ModelDescription,
    so: Vec<u8>,
    extra: &[ArchiveEntry],
) -> Vec<ArchiveEntry> {
    fmu_entries_for(md, so, FmiVersion::V2, extra).expect("the FMI 2.0 form always exists")
}

/// The archive entries of the `version` FMU of `md` with shared library
/// bytes `so`: modelDescription.xml, `binaries/<platform>/<id>.so`,
/// `documentation/index.html`, then `extra` (the build information and
/// licenses of [`crate::provenance::Provenance::entries`], the reference
/// results of [`crate::lsref`]).
pub fn fmu_entries_for(
    md: &ModelDescription,
    so: Vec<u8>,
    version: FmiVersion,
    extra: &[ArchiveEntry],
) -> Result<Vec<ArchiveEntry>, NoFmi3> {
    let id = &md.co_simulation.model_identifier;
    let mut entries = vec![
        ArchiveEntry::file("modelDescription.xml", version.xml(md)?),
        ArchiveEntry::executable(format!("binaries/{}/{id}.so", version.platform()), so),
        ArchiveEntry::file("documentation/index.html", index_html_for(md, version)),
    ];
    entries.extend_from_slice(extra);
    Ok(entries)
}

/// Writes the FMI 2.0 `<out_dir>/<ModelIdentifier>.fmu` with the shared
/// library at `so_path` and the `extra` entries.
pub fn write_fmu(
    out_dir: &Path,
    md: &ModelDescription,
    so_path: &Path,
    extra: &[ArchiveEntry],
) -> Result<BuiltFmu, PackageError> {
    write_fmu_for(out_dir, md, so_path, FmiVersion::V2, extra)
}

/// Writes the `version` archive `<version.dir(out_dir)>/<ModelIdentifier>.fmu`
/// (FMI 3.0: in `out_dir/fmi3/`) with the shared library at `so_path` and
/// the `extra` entries.
pub fn write_fmu_for(
    out_dir: &Path,
    md: &ModelDescription,
    so_path: &Path,
    version: FmiVersion,
    extra: &[ArchiveEntry],
) -> Result<BuiltFmu, PackageError> {
    check_description(md)?;
    let so = crate::file::read(so_path)?;
    let id = md.co_simulation.model_identifier.clone();
    let path = version.dir(out_dir).join(format!("{id}.fmu"));
    write_zip(&path, &fmu_entries_for(md, so, version, extra)?)
        .map_err(|e| FileError::new("write", &path, e))?;
    let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    Ok(BuiltFmu {
        path,
        size,
        guid: version.token(md)?,
        model_identifier: id,
        version,
    })
}

/// Writes the FMI 2.0 `<out_dir>/<ModelIdentifier>.xml` (the checked-in
/// golden copies).
pub fn write_xml(out_dir: &Path, md: &ModelDescription) -> Result<PathBuf, PackageError> {
    write_xml_for(out_dir, md, FmiVersion::V2)
}

/// Writes the `version` modelDescription.xml as
/// `<version.dir(out_dir)>/<ModelIdentifier>.xml` (FMI 3.0: in `out_dir/fmi3/`).
pub fn write_xml_for(
    out_dir: &Path,
    md: &ModelDescription,
    version: FmiVersion,
) -> Result<PathBuf, PackageError> {
    let dir = version.dir(out_dir);
    let path = dir.join(format!("{}.xml", md.co_simulation.model_identifier));
    crate::file::create_dir_all(&dir)?;
    crate::file::write(&path, version.xml(md)?)?;
    Ok(path)
}
