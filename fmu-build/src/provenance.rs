//! What an archive says about its binary: how it was built
//! (`documentation/build.txt`: crate version, git commit, target triple,
//! compiler, cargo profile) and under which licenses it may be passed on
//! (`documentation/licenses/`: the project's own license and the license
//! files of every crate compiled into the shared library).
//!
//! The crates are the normal dependencies of the `spacerobot` library that
//! cargo resolves for the build's target ([`compiled_crates`]), without
//! procedural macros: those run inside the compiler and are not part of the
//! binary; `cargo tree` also gives their license expressions, and their
//! license files are read from the folders cargo unpacked them into. The modelDescription carries
//! none of this (its GUID would change with every commit); two builds of one
//! commit give the same bytes.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::archive::ArchiveEntry;
use crate::cargo::workspace_root;
use crate::file::FileError;

/// The archive path of the build information.
pub const BUILD_TXT: &str = "documentation/build.txt";
/// The archive folder of the license texts.
pub const LICENSES: &str = "documentation/licenses";
/// The project's own license files, at the repository root.
pub const OWN_LICENSE_FILES: [&str; 2] = ["LICENSE-MIT", "LICENSE-APACHE"];
/// The library crate the FMU binary is built from.
const FMU_CRATE: &str = "spacerobot";

/// Why the build information or the license list could not be collected.
#[derive(Debug, thiserror::Error)]
pub enum ProvenanceError {
    /// A tool (`git`, `rustc`, `cargo`) could not be started or failed.
    #[error("`{command}` failed: {reason}")]
    Tool { command: String, reason: String },
    /// A crate of the graph is not unpacked in cargo's registry folder.
    #[error("crate {name} {version} is not unpacked under {} (run a cargo build first)", .src.display())]
    NotUnpacked {
        name: String,
        version: String,
        src: PathBuf,
    },
    /// A crate compiled into the binary ships no license file.
    #[error("crate {name} {version} ({license}) ships no license file in {}", .dir.display())]
    NoLicenseFile {
        name: String,
        version: String,
        license: String,
        dir: PathBuf,
    },
    #[error(transparent)]
    File(#[from] FileError),
}

/// How the shared library was built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BuildInfo {
    /// The workspace's crate version.
    pub version: String,
    /// `git rev-parse HEAD`, with " (with uncommitted changes)" when the
    /// tracked files differ from it; "unknown" outside a git checkout.
    pub commit: String,
    /// The target triple the library was compiled for (the compiler's host).
    pub target: String,
    /// `rustc -V`.
    pub rustc: String,
    /// The cargo profile (`release` unless `build --profile` said otherwise).
    pub profile: String,
}

/// A crate compiled into the binary, with its license files.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CrateLicense {
    pub name: String,
    pub version: String,
    /// The SPDX expression of its `Cargo.toml`.
    pub license: String,
    /// (file name, bytes) of each license file in the crate's folder.
    pub files: Vec<(String, Vec<u8>)>,
}

impl CrateLicense {
    /// The crate's folder under [`LICENSES`]: `<name>-<version>`.
    pub fn folder(&self) -> String {
        format!("{}-{}", self.name, self.version)
    }
}

/// Build information and licenses of one build.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Provenance {
    pub build: BuildInfo,
    /// The project's own crates in the binary (`spacerobot`, `fmi-layer`,
    /// ...), under the project's license.
    pub own_crates: Vec<String>,
    /// The project's license files (name, bytes).
    pub own_license: Vec<(String, Vec<u8>)>,
    /// Third-party crates, sorted by name and version.
    pub crates: Vec<CrateLicense>,
}

/// Runs `program args` in the workspace root; its trimmed stdout.
fn run(program: &str, args: &[&str]) -> Result<String, ProvenanceError> {
    let command = format!("{program} {}", args.join(" "));
    let out = Command::new(program)
        .current_dir(workspace_root())
        .args(args)
        .output()
        .map_err(|e| ProvenanceError::Tool {
            command: command.clone(),
            reason: e.to_string(),
        })?;
    if !out.status.success() {
        return Err(ProvenanceError::Tool {
            command,
            reason: format!(
                "{}: {}",
                out.status,
                String::from_utf8_lossy(&out.stderr).trim()
            ),
        });
    }
    Ok(String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// The compiler cargo uses (`RUSTC`, else `rustc`).
fn rustc() -> String {
    std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into())
}

/// The cargo that runs this program (`CARGO`, else `cargo`).
fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

/// The compiler's host triple (`host:` of `rustc -vV`).
pub fn host_triple() -> Result<String, ProvenanceError> {
    let vv = run(&rustc(), &["-vV"])?;
    vv.lines()
        .find_map(|l| l.strip_prefix("host: "))
        .map(str::to_string)
        .ok_or_else(|| ProvenanceError::Tool {
            command: format!("{} -vV", rustc()),
            reason: "no `host:` line".into(),
        })
}

/// The checked-out commit, marked when tracked files differ from it;
/// "unknown" when there is no git or no repository.
fn commit() -> String {
    let Ok(head) = run("git", &["rev-parse", "HEAD"]) else {
        return "unknown (not built from a git checkout)".into();
    };
    match run("git", &["status", "--porcelain", "--untracked-files=no"]) {
        Ok(s) if s.is_empty() => head,
        Ok(_) => format!("{head} (with uncommitted changes)"),
        Err(_) => head,
    }
}

impl BuildInfo {
    /// The build information of a build with cargo profile `profile`.
    pub fn collect(profile: &str) -> Result<Self, ProvenanceError> {
        Ok(Self {
            version: env!("CARGO_PKG_VERSION").to_string(),
            commit: commit(),
            target: host_triple()?,
            rustc: run(&rustc(), &["-V"])?,
            profile: profile.to_string(),
        })
    }

    /// The text of [`BUILD_TXT`], one `key: value` per line.
    pub fn text(&self) -> String {
        format!(
            "generator: fmu-build {}\ncrate version: {}\ngit commit: {}\ntarget: {}\ncompiler: {}\ncargo profile: {}\n",
            env!("CARGO_PKG_VERSION"),
            self.version,
            self.commit,
            self.target,
            self.rustc,
            self.profile
        )
    }
}

/// Whether a file name is a license text: `LICENSE*`, `LICENCE*`,
/// `COPYING*`, `UNLICENSE*`, `NOTICE*` or `COPYRIGHT*` (any case).
pub fn is_license_file(name: &str) -> bool {
    let n = name.to_ascii_uppercase();
    [
        "LICENSE",
        "LICENCE",
        "COPYING",
        "UNLICENSE",
        "NOTICE",
        "COPYRIGHT",
    ]
    .iter()
    .any(|p| n.starts_with(p))
}

/// The license files directly in `dir`, sorted by name.
fn license_files(dir: &Path) -> Result<Vec<(String, Vec<u8>)>, ProvenanceError> {
    let read = std::fs::read_dir(dir).map_err(|e| FileError::new("read", dir, e))?;
    let mut names = BTreeSet::new();
    for entry in read {
        let entry = entry.map_err(|e| FileError::new("read", dir, e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if entry.path().is_file() && is_license_file(&name) {
            names.insert(name);
        }
    }
    names
        .into_iter()
        .map(|n| Ok((n.clone(), crate::file::read(&dir.join(&n))?)))
        .collect()
}

/// The crates compiled into the FMU library for `target`, as (name,
/// version, whether it is a workspace member): the library's normal
/// dependencies, transitively, without procedural macros (and what only
/// they use), with the features of the library's own build, as `cargo
/// tree -p spacerobot -e normal,no-proc-macro` resolves them (`cargo
/// metadata` unifies the features of the whole workspace, dev-dependencies
/// included, and so lists crates the library does not link).
pub fn compiled_crates(target: &str) -> Result<Vec<(String, String, bool)>, ProvenanceError> {
    Ok(compiled_crates_with_license(target)?
        .into_iter()
        .map(|(name, version, member, _)| (name, version, member))
        .collect())
}

/// [`compiled_crates`] with each crate's license expression (`{l}` of
/// `cargo tree`; empty where the crate names none).
fn compiled_crates_with_license(
    target: &str,
) -> Result<Vec<(String, String, bool, String)>, ProvenanceError> {
    let tree = run(
        &cargo(),
        &[
            "tree",
            "-p",
            FMU_CRATE,
            "-e",
            "normal,no-proc-macro",
            "--prefix",
            "none",
            "--format",
            "{p}|{l}",
            "--target",
            target,
        ],
    )?;
    let mut out = BTreeSet::new();
    for line in tree.lines() {
        let (package, license) = line.split_once('|').unwrap_or((line, ""));
        let license = license.trim_end_matches(" (*)").trim();
        let mut parts = package.split(' ');
        let (Some(name), Some(version)) = (parts.next(), parts.next()) else {
            continue;
        };
        let version = version.strip_prefix('v').unwrap_or(version);
        // a path dependency (a workspace member) prints its folder after the version
        let member = package.contains(" (/");
        out.insert((
            name.to_string(),
            version.to_string(),
            member,
            license.to_string(),
        ));
    }
    Ok(out.into_iter().collect())
}

/// The folder cargo unpacked a registry crate into:
/// `$CARGO_HOME/registry/src/<index>/<name>-<version>` (`CARGO_HOME`
/// defaults to `~/.cargo`).
fn registry_dir(name: &str, version: &str) -> Result<PathBuf, ProvenanceError> {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
        .unwrap_or_else(|| PathBuf::from(".cargo"));
    let src = home.join("registry/src");
    let folder = format!("{name}-{version}");
    let indexes = std::fs::read_dir(&src).map_err(|e| FileError::new("read", &src, e))?;
    let mut found: Vec<PathBuf> = indexes
        .filter_map(|e| e.ok())
        .map(|e| e.path().join(&folder))
        .filter(|p| p.join("Cargo.toml").is_file())
        .collect();
    found.sort();
    found
        .into_iter()
        .next()
        .ok_or_else(|| ProvenanceError::NotUnpacked {
            name: name.to_string(),
            version: version.to_string(),
            src,
        })
}

impl Provenance {
    /// Collects the build information of a `profile` build and the licenses
    /// of the crates cargo compiles into the FMU library for the host.
    pub fn collect(profile: &str) -> Result<Self, ProvenanceError> {
        let build = BuildInfo::collect(profile)?;
        let mut own_crates = Vec::new();
        let mut crates = Vec::new();
        for (name, version, member, license) in compiled_crates_with_license(&build.target)? {
            if member {
                own_crates.push(name);
                continue;
            }
            let license = if license.is_empty() {
                "(no license expression)".to_string()
            } else {
                license
            };
            let dir = registry_dir(&name, &version)?;
            let files = license_files(&dir)?;
            if files.is_empty() {
                return Err(ProvenanceError::NoLicenseFile {
                    name,
                    version,
                    license,
                    dir,
                });
            }
            crates.push(CrateLicense {
                name,
                version,
                license,
                files,
            });
        }
        own_crates.sort();
        crates.sort_by(|a, b| (&a.name, &a.version).cmp(&(&b.name, &b.version)));
        let own_license = OWN_LICENSE_FILES
            .iter()
            .map(|n| Ok((n.to_string(), crate::file::read(&workspace_root().join(n))?)))
            .collect::<Result<_, ProvenanceError>>()?;
        Ok(Self {
            build,
            own_crates,
            own_license,
            crates,
        })
    }

    /// `documentation/licenses/README.txt`: what is in the folder.
    pub fn licenses_readme(&self) -> String {
        let mut s = format!(
            "Licenses of the software compiled into this FMU's binary (target {}).\n\n\
             This project ({}): MIT OR Apache-2.0, at your option; the texts are {} in this folder.\n\n\
             The crates below are the normal dependencies cargo resolved for the library on this target;\n\
             procedural macros run inside the compiler and are not part of the binary. Each crate's license\n\
             files, as the crate ships them, are in the folder <name>-<version>/.\n\n",
            self.build.target,
            self.own_crates.join(", "),
            OWN_LICENSE_FILES.join(" and ")
        );
        for c in &self.crates {
            let files: Vec<&str> = c.files.iter().map(|(n, _)| n.as_str()).collect();
            s += &format!(
                "{} {}: {} ({})\n",
                c.name,
                c.version,
                c.license,
                files.join(", ")
            );
        }
        s
    }

    /// The archive entries: [`BUILD_TXT`], then [`LICENSES`]`/README.txt`,
    /// the project's license files and each crate's folder.
    pub fn entries(&self) -> Vec<ArchiveEntry> {
        let mut out = vec![
            ArchiveEntry::file(BUILD_TXT, self.build.text()),
            ArchiveEntry::file(format!("{LICENSES}/README.txt"), self.licenses_readme()),
        ];
        for (n, data) in &self.own_license {
            out.push(ArchiveEntry::file(format!("{LICENSES}/{n}"), data.clone()));
        }
        for c in &self.crates {
            for (n, data) in &c.files {
                out.push(ArchiveEntry::file(
                    format!("{LICENSES}/{}/{n}", c.folder()),
                    data.clone(),
                ));
            }
        }
        out
    }
}
