//! Packaging one FMU: modelDescription.xml, the Linux binary and the
//! generated documentation, as a deterministic zip.

use std::path::{Path, PathBuf};

use model_description::writer::{guid, to_xml};
use model_description::ModelDescription;

use crate::archive::{write_zip, ArchiveEntry};
use crate::docs::index_html;

/// What [`write_fmu`] produced.
#[derive(Clone, Debug)]
pub struct BuiltFmu {
    pub path: PathBuf,
    pub size: u64,
    pub guid: String,
    pub model_identifier: String,
}

/// The registered FMU description with model identifier `id`.
pub fn registered(id: &str) -> Result<&'static ModelDescription, String> {
    spacerobot::fmus::registry()
        .iter()
        .map(|e| (e.description)())
        .find(|m| m.co_simulation.model_identifier == id)
        .ok_or_else(|| format!("no registered FMU {id}"))
}

/// Checks what the packager relies on: a usable model identifier and a GUID
/// that matches the description (see `ModelDescription::with_guid`).
pub fn check_description(md: &ModelDescription) -> Result<(), String> {
    let id = &md.co_simulation.model_identifier;
    let valid_id = id
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid_id {
        return Err(format!(
            "model identifier {id:?} is not a valid C identifier"
        ));
    }
    let expected = guid(md);
    if md.guid != expected {
        return Err(format!(
            "{id}: GUID {:?} does not match the description (expected {expected}); build it with with_guid()",
            md.guid
        ));
    }
    Ok(())
}

/// The archive entries of the FMU of `md` with shared library bytes `so`.
pub fn fmu_entries(md: &ModelDescription, so: Vec<u8>) -> Vec<ArchiveEntry> {
    let id = &md.co_simulation.model_identifier;
    vec![
        ArchiveEntry::file("modelDescription.xml", to_xml(md)),
        ArchiveEntry::executable(format!("binaries/linux64/{id}.so"), so),
        ArchiveEntry::file("documentation/index.html", index_html(md)),
    ]
}

/// Writes `<out_dir>/<ModelIdentifier>.fmu` with the shared library at `so_path`.
pub fn write_fmu(
    out_dir: &Path,
    md: &ModelDescription,
    so_path: &Path,
) -> Result<BuiltFmu, String> {
    check_description(md)?;
    let so =
        std::fs::read(so_path).map_err(|e| format!("cannot read {}: {e}", so_path.display()))?;
    let id = md.co_simulation.model_identifier.clone();
    let path = out_dir.join(format!("{id}.fmu"));
    write_zip(&path, &fmu_entries(md, so))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    Ok(BuiltFmu {
        path,
        size,
        guid: md.guid.clone(),
        model_identifier: id,
    })
}

/// Writes `<out_dir>/<ModelIdentifier>.xml` (the checked-in golden copies).
pub fn write_xml(out_dir: &Path, md: &ModelDescription) -> Result<PathBuf, String> {
    let path = out_dir.join(format!("{}.xml", md.co_simulation.model_identifier));
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    std::fs::write(&path, to_xml(md))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}
