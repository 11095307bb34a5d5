//! Library behind the `fmu-build` CLI: deterministic zip archives
//! ([`archive`]), FMU packaging ([`fmu`]), generated documentation
//! ([`docs`]), build information and licenses ([`provenance`]), what differs between FMI 2.0 and 3.0 ([`version`]), building
//! the shared library ([`cargo`]), the plant's linearization through its
//! Model Exchange interface ([`linearize`]) and the CLI ([`cli`]). Each module's
//! errors are its own `thiserror` type, file errors [`file::FileError`]; the
//! CLI's command dispatch collects them with `anyhow`.

pub mod archive;
pub mod cargo;
pub mod cli;
pub mod cosim;
pub mod crosscheck;
pub mod docs;
pub mod file;
pub mod fmu;
pub mod linearize;
pub mod lsref;
pub mod mainjob;
pub mod plot;
pub mod provenance;
pub mod ssp;
pub mod terminals;
pub mod version;
