//! The FMI version an archive is packaged for, and what differs between the
//! two: the modelDescription writer, the token, the platform folder, the C
//! prefix and the folder of the archives. Packaging ([`crate::fmu`]) and the
//! documentation ([`crate::docs`]) both read it.

use std::path::{Path, PathBuf};

use model_description::writer::to_xml;
use model_description::writer::{try_instantiation_token, try_to_xml3, Error3};
use model_description::ModelDescription;

/// The FMI version an archive is packaged for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    V2,
    V3,
}

impl FmiVersion {
    /// Both versions, FMI 2.0 first.
    pub const ALL: [FmiVersion; 2] = [FmiVersion::V2, FmiVersion::V3];

    /// `"2.0"` or `"3.0"`.
    pub fn label(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }

    /// The `modelDescription.xml` of `md` for this version.
    pub fn xml(self, md: &ModelDescription) -> Result<String, NoFmi3> {
        match self {
            FmiVersion::V2 => Ok(to_xml(md)),
            FmiVersion::V3 => try_to_xml3(md).map_err(|e| NoFmi3::new(md, e)),
        }
    }

    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0) of `md`.
    pub fn token(self, md: &ModelDescription) -> Result<String, NoFmi3> {
        match self {
            FmiVersion::V2 => Ok(md.guid.clone()),
            FmiVersion::V3 => try_instantiation_token(md).map_err(|e| NoFmi3::new(md, e)),
        }
    }

    /// What the token is called in the standard and the build report.
    pub fn token_name(self) -> &'static str {
        match self {
            FmiVersion::V2 => "GUID",
            FmiVersion::V3 => "instantiation token",
        }
    }

    /// The platform folder under `binaries/` (FMI 2.0 `linux64`, FMI 3.0
    /// the platform tuple `x86_64-linux`).
    pub fn platform(self) -> &'static str {
        match self {
            FmiVersion::V2 => "linux64",
            FmiVersion::V3 => "x86_64-linux",
        }
    }

    /// The prefix of the C functions (`fmi2`, `fmi3`).
    pub fn api(self) -> &'static str {
        match self {
            FmiVersion::V2 => "fmi2",
            FmiVersion::V3 => "fmi3",
        }
    }

    /// Where this version's archives (and golden XML copies) go, relative to
    /// the FMI 2.0 folder: the folder itself for FMI 2.0, its `fmi3/`
    /// subfolder for FMI 3.0.
    pub fn dir(self, base: &Path) -> PathBuf {
        match self {
            FmiVersion::V2 => base.to_path_buf(),
            FmiVersion::V3 => base.join("fmi3"),
        }
    }
}

/// The description has no FMI 3.0 form (so neither an FMI 3.0
/// modelDescription.xml nor an instantiation token).
#[derive(Debug, thiserror::Error)]
#[error("{model_identifier}: no FMI 3.0 modelDescription.xml: {reason}")]
pub struct NoFmi3 {
    pub model_identifier: String,
    /// What the FMI 3.0 writer refused.
    pub reason: Error3,
}

impl NoFmi3 {
    fn new(md: &ModelDescription, reason: Error3) -> Self {
        Self {
            model_identifier: md.co_simulation.model_identifier.clone(),
            reason,
        }
    }
}
