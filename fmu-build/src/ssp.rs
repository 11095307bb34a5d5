//! The closed loop of the paper's Figure 7 as an SSP 1.0 archive:
//! `SystemStructure.ssd` plus both FMI 2.0 FMUs under `resources/`, written
//! with the deterministic zip helper. `fmu-build build` writes it beside the
//! archives (`target/fmu/ContinuumSpaceRobotLoop.ssp`); `fmu-build ssp`
//! writes the same bytes from archives already built.
//!
//! The SSD follows the SSP 1.0 schema (namespaces
//! `http://ssp-standard.org/SSP1/...`, checked against the normative XSD
//! that fmpy ships, in `tests/python/test_ssp.py`) and what DNV's libcosim
//! reads from it:
//! - one `ssd:Component` per FMU (`type="application/x-fmu-sharedlibrary"`,
//!   `source="resources/<Model>.fmu"`, instance names [`PLANT`] and
//!   [`CONTROLLER`]), each declaring an `ssd:Connector` (kind input/output,
//!   `ssc:Real` or `ssc:Integer`) for every connected variable: libcosim
//!   refuses a connection whose connectors are not declared, and needs the
//!   type element;
//! - one `ssd:Connection` per signal of Figure 7: the plant's measured outputs
//!   ([`crate::cosim::MEASURED`]) and its Integer parameter contract
//!   ([`crate::cosim::contract_names`]) to the controller inputs of the same
//!   names, the controller's `tau[1..6]` to the plant's `tau[1..6]`;
//! - the parameters, at the FMU defaults by construction (read from the same
//!   descriptions the modelDescription.xml is written from), so the archive
//!   documents the whole scenario, in two `ssd:ParameterBinding`s per
//!   component: first an inline `ssv:ParameterSet` with that FMU's own
//!   parameters (Table 2's start state and the solver; the planner/tracker
//!   gains), then the robot parameters both FMUs have (Table 1, `theta_reg`, `tau.coords`:
//!   every parameter of the same name in both) as **one** parameter set, the
//!   file [`ROBOT_SSV`] that both components bind with `source=`. Editing
//!   that file changes the robot in both FMUs together, so the parameter
//!   contract holds. libcosim applies only the first binding of a component
//!   (its own set; the robot parameters then keep the FMU defaults, equal in
//!   both); tools that apply every binding (SSP 1.0 section 5) apply both;
//! - `ssd:DefaultExperiment startTime="0" stopTime="15"` carrying the OSP
//!   annotation (`osp:FixedStepAlgorithm baseStepSize="0.001"`) that libcosim
//!   takes as its master algorithm; without it (and without a step size given
//!   by the caller) libcosim has no algorithm to run. Other tools ignore it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use model_description::{Causality, ModelDescription, VarType};

use crate::archive::{write_zip, ArchiveEntry};
use crate::cli::ArgError;
use crate::cosim::{contract_names, vector_names, MEASURED};
use crate::file::FileError;
use crate::fmu::{registered, NotRegistered};

/// Why the SSP (or its robot parameter set) was not written. A model is
/// named by its model name.
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// A parameter without a start value has no value to write.
    #[error("{model}: parameter {parameter} has no start value")]
    NoStart { model: String, parameter: String },
    /// An Enumeration parameter starts at a value its type has no item for.
    #[error(
        "{model}: parameter {parameter} starts at {value}, no item of its type {declared_type}"
    )]
    NoItem {
        model: String,
        parameter: String,
        value: i32,
        declared_type: String,
    },
    /// A connector that no connection carries (a Boolean or an Enumeration).
    #[error("{model}: {name} is a Boolean or an Enumeration, which no connection carries")]
    NotConnectable { model: String, name: String },
    /// A connector of the wrong causality.
    #[error("{model}: {name} is not an {expected:?} (found {found:?})")]
    WrongCausality {
        model: String,
        name: String,
        expected: Causality,
        found: Causality,
    },
    /// A connector that is no variable of the model.
    #[error("{model}: no variable {name:?}")]
    NoVariable { model: String, name: String },
    /// A robot parameter with different defaults in the two FMUs (the
    /// shared parameter set would change one of them).
    #[error("parameter {parameter} has different defaults in {plant} ({plant_value}) and {controller} ({controller_value})")]
    DifferentDefaults {
        parameter: String,
        plant: String,
        plant_value: String,
        controller: String,
        controller_value: String,
    },
    /// An FMU of the loop is not registered.
    #[error(transparent)]
    NotRegistered(#[from] NotRegistered),
    /// An archive of the loop is not built.
    #[error("cannot read {}: {error} (run `fmu-build build` first)", .path.display())]
    MissingFmu {
        path: PathBuf,
        error: std::io::Error,
    },
    /// The SSP archive could not be written.
    #[error(transparent)]
    Write(#[from] FileError),
}

/// Name of the system and of the archive (`<SYSTEM_NAME>.ssp`).
pub const SYSTEM_NAME: &str = "ContinuumSpaceRobotLoop";
/// Instance (component) names in the SSD.
pub const PLANT: &str = "plant";
pub const CONTROLLER: &str = "controller";
pub const PLANT_MODEL: &str = "ContinuumSpaceRobot";
pub const CONTROLLER_MODEL: &str = "ExplicitTimeController";

/// The shared robot parameter set, bound by both components.
pub const ROBOT_SSV: &str = "resources/RobotParameters.ssv";

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// One connection: (start element, start connector, end element, end connector).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Connection {
    pub start_element: &'static str,
    pub start_connector: String,
    pub end_element: &'static str,
    pub end_connector: String,
}

/// The signals of Figure 7: plant measurements and parameter contract to the
/// controller, `tau` back.
pub fn connections() -> Vec<Connection> {
    let mut v: Vec<Connection> = MEASURED
        .iter()
        .flat_map(|(n, k)| vector_names(n, *k))
        .chain(contract_names())
        .map(|n| Connection {
            start_element: PLANT,
            start_connector: n.clone(),
            end_element: CONTROLLER,
            end_connector: n,
        })
        .collect();
    v.extend(vector_names("tau", 6).into_iter().map(|n| Connection {
        start_element: CONTROLLER,
        start_connector: n.clone(),
        end_element: PLANT,
        end_connector: n,
    }));
    v
}

/// XML attribute escaping: the modelDescription writer's.
fn esc(s: &str) -> std::borrow::Cow<'_, str> {
    model_description::writer::escape_attr(s)
}

/// An `xs:double` literal that reads back to the same `f64`.
fn dbl(x: f64) -> String {
    format!("{x:e}")
}

/// `(name, ssv element, value literal)` of every parameter of `md`, in
/// description order.
pub fn parameter_values(
    md: &ModelDescription,
) -> Result<Vec<(String, &'static str, String)>, SspError> {
    let mut out = Vec::new();
    for v in &md.variables {
        if v.causality != Causality::Parameter {
            continue;
        }
        let missing = || SspError::NoStart {
            model: md.model_name.clone(),
            parameter: v.name.clone(),
        };
        let (kind, lit) = match &v.var_type {
            VarType::Real { start, .. } => ("Real", dbl(start.ok_or_else(missing)?)),
            VarType::Integer { start, .. } => ("Integer", start.ok_or_else(missing)?.to_string()),
            VarType::Boolean { start } => ("Boolean", start.ok_or_else(missing)?.to_string()),
            // an Enumeration as the Integer value of its item: SSV's own
            // Enumeration element (the item's name) is refused by libcosim
            VarType::Enumeration {
                declared_type,
                start,
                ..
            } => {
                let value = start.ok_or_else(missing)?;
                md.enumeration(declared_type)
                    .and_then(|t| t.item(value))
                    .ok_or_else(|| SspError::NoItem {
                        model: md.model_name.clone(),
                        parameter: v.name.clone(),
                        value,
                        declared_type: declared_type.clone(),
                    })?;
                ("Integer", value.to_string())
            }
        };
        out.push((v.name.clone(), kind, lit));
    }
    Ok(out)
}

/// The `ssc` type element of variable `name` of `md`, checking its causality
/// (connections carry Reals and Integers).
fn connector_type(
    md: &ModelDescription,
    name: &str,
    causality: Causality,
) -> Result<&'static str, SspError> {
    let model = md.model_name.clone();
    let name = name.to_string();
    match md.variables.iter().find(|v| v.name == name) {
        Some(v) if v.causality == causality => match v.var_type {
            VarType::Real { .. } => Ok("Real"),
            VarType::Integer { .. } => Ok("Integer"),
            VarType::Boolean { .. } | VarType::Enumeration { .. } => {
                Err(SspError::NotConnectable { model, name })
            }
        },
        Some(v) => Err(SspError::WrongCausality {
            model,
            name,
            expected: causality,
            found: v.causality,
        }),
        None => Err(SspError::NoVariable { model, name }),
    }
}

/// The parameters of the same name in both FMUs (the robot's), in the
/// plant's order; their start values must be equal.
pub fn shared_parameters(
    plant: &ModelDescription,
    ctrl: &ModelDescription,
) -> Result<Vec<(String, &'static str, String)>, SspError> {
    let theirs = parameter_values(ctrl)?;
    let mut out = Vec::new();
    for p in parameter_values(plant)? {
        if let Some(c) = theirs.iter().find(|c| c.0 == p.0) {
            if c != &p {
                return Err(SspError::DifferentDefaults {
                    parameter: p.0,
                    plant: plant.model_name.clone(),
                    plant_value: p.2,
                    controller: ctrl.model_name.clone(),
                    controller_value: c.2.clone(),
                });
            }
            out.push(p);
        }
    }
    Ok(out)
}

/// `<ssv:Parameter>` lines of `params`, indented by `indent`.
fn parameter_lines(out: &mut String, indent: &str, params: &[(String, &'static str, String)]) {
    for (p, kind, lit) in params {
        let _ = writeln!(
            out,
            r#"{indent}<ssv:Parameter name="{}"><ssv:{kind} value="{}"/></ssv:Parameter>"#,
            esc(p),
            esc(lit)
        );
    }
}

/// The shared robot parameter set ([`ROBOT_SSV`]), an SSV 1.0 file.
pub fn robot_ssv(plant: &ModelDescription, ctrl: &ModelDescription) -> Result<String, SspError> {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        r#"<ssv:ParameterSet xmlns:ssv="{NS_SSV}" version="1.0" name="robot" description="The robot parameters both FMUs have (Table 1, theta_reg, tau.coords): bound by both components, so they stay equal (the parameter contract)">"#
    );
    x.push_str("  <ssv:Parameters>\n");
    parameter_lines(&mut x, "    ", &shared_parameters(plant, ctrl)?);
    x.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    Ok(x)
}

fn component(
    out: &mut String,
    name: &str,
    md: &ModelDescription,
    connectors: &[(String, &str)],
    shared: &[(String, &'static str, String)],
) -> Result<(), SspError> {
    let id = &md.co_simulation.model_identifier;
    let _ = writeln!(
        out,
        r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="resources/{}.fmu" implementation="CoSimulation">"#,
        esc(name),
        esc(id)
    );
    out.push_str("        <ssd:Connectors>\n");
    for (c, kind) in connectors {
        let causality = if *kind == "input" {
            Causality::Input
        } else {
            Causality::Output
        };
        let ty = connector_type(md, c, causality)?;
        let _ = writeln!(
            out,
            r#"          <ssd:Connector name="{}" kind="{kind}"><ssc:{ty}/></ssd:Connector>"#,
            esc(c)
        );
    }
    out.push_str("        </ssd:Connectors>\n");
    out.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
    let _ = writeln!(
        out,
        r#"              <ssv:ParameterSet version="1.0" name="{}" description="{} defaults: the paper's values (Table 2, gains); the robot's (Table 1) are in {ROBOT_SSV}">"#,
        esc(&format!("{id}-paper")),
        esc(id)
    );
    out.push_str("                <ssv:Parameters>\n");
    let own: Vec<_> = parameter_values(md)?
        .into_iter()
        .filter(|p| !shared.iter().any(|s| s.0 == p.0))
        .collect();
    parameter_lines(out, "                  ", &own);
    out.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n");
    out.push_str("            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n");
    let _ = writeln!(
        out,
        r#"          <ssd:ParameterBinding source="{ROBOT_SSV}"/>"#
    );
    out.push_str("        </ssd:ParameterBindings>\n");
    out.push_str("      </ssd:Component>\n");
    Ok(())
}

/// `SystemStructure.ssd` for the plant and controller descriptions, with
/// communication step `step` (s) and stop time `stop` (s) in the default
/// experiment.
pub fn ssd_xml(
    plant: &ModelDescription,
    ctrl: &ModelDescription,
    step: f64,
    stop: f64,
) -> Result<String, SspError> {
    let conns = connections();
    let mut p_conn: Vec<(String, &str)> = Vec::new();
    let mut c_conn: Vec<(String, &str)> = Vec::new();
    for c in &conns {
        let (start, end) = if c.start_element == PLANT {
            (&mut p_conn, &mut c_conn)
        } else {
            (&mut c_conn, &mut p_conn)
        };
        start.push((c.start_connector.clone(), "output"));
        end.push((c.end_connector.clone(), "input"));
    }
    // outputs first, then inputs, each in connection order
    let order = |v: &mut Vec<(String, &str)>| v.sort_by_key(|(_, k)| *k != "output");
    order(&mut p_conn);
    order(&mut c_conn);

    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        r#"<ssd:SystemStructureDescription xmlns:ssd="{NS_SSD}" xmlns:ssc="{NS_SSC}" xmlns:ssv="{NS_SSV}" xmlns:osp="{NS_OSP}" version="1.0" name="{SYSTEM_NAME}" generationTool="fmu-build {}">"#,
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        r#"  <ssd:System name="{SYSTEM_NAME}" description="Continuum free-floating space robot (plant) under the explicit-time planner and tracking controller: the paper's Figure 7, Section 7.3 scenario">"#
    );
    x.push_str("    <ssd:Elements>\n");
    let shared = shared_parameters(plant, ctrl)?;
    component(&mut x, PLANT, plant, &p_conn, &shared)?;
    component(&mut x, CONTROLLER, ctrl, &c_conn, &shared)?;
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for c in &conns {
        let _ = writeln!(
            x,
            r#"      <ssd:Connection startElement="{}" startConnector="{}" endElement="{}" endConnector="{}"/>"#,
            c.start_element,
            esc(&c.start_connector),
            c.end_element,
            esc(&c.end_connector)
        );
    }
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    let _ = writeln!(
        x,
        r#"  <ssd:DefaultExperiment startTime="0" stopTime="{}">"#,
        dbl(stop)
    );
    x.push_str(
        "    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n",
    );
    let _ = writeln!(
        x,
        r#"        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{}"/></osp:Algorithm>"#,
        dbl(step)
    );
    x.push_str("      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n");
    x.push_str("</ssd:SystemStructureDescription>\n");
    Ok(x)
}

/// The archive entries: the SSD and `resources/<Model>.fmu` read from `fmu_dir`.
pub fn ssp_entries(fmu_dir: &Path) -> Result<Vec<ArchiveEntry>, SspError> {
    let plant = registered(PLANT_MODEL)?;
    let ctrl = registered(CONTROLLER_MODEL)?;
    let ex = plant.default_experiment.unwrap_or_default();
    let step = ex.step_size.unwrap_or(1e-3);
    let stop = ex.stop_time.unwrap_or(15.0);
    let mut entries = vec![
        ArchiveEntry::file("SystemStructure.ssd", ssd_xml(plant, ctrl, step, stop)?),
        ArchiveEntry::file(ROBOT_SSV, robot_ssv(plant, ctrl)?),
    ];
    for id in [PLANT_MODEL, CONTROLLER_MODEL] {
        let p = fmu_dir.join(format!("{id}.fmu"));
        let bytes = std::fs::read(&p).map_err(|error| SspError::MissingFmu {
            path: p.clone(),
            error,
        })?;
        entries.push(ArchiveEntry::file(format!("resources/{id}.fmu"), bytes));
    }
    Ok(entries)
}

/// Writes the SSP archive to `out`; returns its path.
pub fn write_ssp(fmu_dir: &Path, out: &Path) -> Result<PathBuf, SspError> {
    let entries = ssp_entries(fmu_dir)?;
    write_zip(out, &entries).map_err(|e| FileError::new("write", out, e))?;
    Ok(out.to_path_buf())
}

/// Where the SSP of the archives in `fmu_dir` goes by default: beside them,
/// `<fmu_dir>/<SYSTEM_NAME>.ssp`.
pub fn default_path(fmu_dir: &Path) -> PathBuf {
    fmu_dir.join(format!("{SYSTEM_NAME}.ssp"))
}

/// Writes the SSP of the archives in `fmu_dir` to [`default_path`] (what
/// `fmu-build build` does after packaging); returns its path.
pub fn write_beside(fmu_dir: &Path) -> Result<PathBuf, SspError> {
    write_ssp(fmu_dir, &default_path(fmu_dir))
}

/// Prints the line of a written SSP archive.
pub fn report(p: &Path) {
    let size = std::fs::metadata(p).map(|m| m.len()).unwrap_or(0);
    println!("wrote {} ({size} bytes)", p.display());
}

/// Parses `[--fmus DIR] [--out PATH]` (defaults `target/fmu` and
/// `target/<default_out>`).
pub fn fmus_out_args(
    args: &[String],
    cmd: &str,
    default_out: &str,
) -> Result<(PathBuf, PathBuf), ArgError> {
    let (fmus, out) = fmus_opt_out_args(args, cmd)?;
    let out = out.unwrap_or_else(|| crate::cargo::target_dir().join(default_out));
    Ok((fmus, out))
}

/// Parses `[--fmus DIR] [--out PATH]`: the FMU folder (default
/// `target/fmu`) and the output if given.
fn fmus_opt_out_args(args: &[String], cmd: &str) -> Result<(PathBuf, Option<PathBuf>), ArgError> {
    let mut fmus = crate::cargo::target_dir().join("fmu");
    let mut out = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let (k, inline) = match a.split_once('=') {
            Some((k, v)) if k.starts_with("--") => (k, Some(v.to_string())),
            _ => (a.as_str(), None),
        };
        let mut value = || {
            inline
                .clone()
                .or_else(|| it.next().cloned())
                .ok_or_else(|| ArgError::no_value(cmd, k))
        };
        match k {
            "--fmus" => fmus = PathBuf::from(value()?),
            "--out" => out = Some(PathBuf::from(value()?)),
            _ => return Err(ArgError::unexpected(cmd, a)),
        }
    }
    Ok((fmus, out))
}

/// `fmu-build ssp [--fmus DIR] [--out PATH]` (default PATH: beside the
/// archives, [`default_path`]).
pub fn cli(args: &[String]) -> anyhow::Result<()> {
    let (fmus, out) = fmus_opt_out_args(args, "ssp")?;
    let out = out.unwrap_or_else(|| default_path(&fmus));
    report(&write_ssp(&fmus, &out)?);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure7_connections() {
        let c = connections();
        assert_eq!(c.len(), 6 + 6 + 3 + 4 + 3 + 3 + 3 + 4 + 5 + 6);
        assert!(c.iter().any(|c| c.start_element == PLANT
            && c.start_connector == "contract.stiffness"
            && c.end_connector == "contract.stiffness"));
        assert!(c.iter().any(|c| c.start_element == CONTROLLER
            && c.start_connector == "tau[6]"
            && c.end_connector == "tau[6]"));
    }

    #[test]
    fn ssd_declares_every_connector_and_the_defaults() {
        let p = registered(PLANT_MODEL).unwrap();
        let k = registered(CONTROLLER_MODEL).unwrap();
        let x = ssd_xml(p, k, 1e-3, 15.0).unwrap();
        assert!(x.contains(r#"<ssd:Connector name="ee.quat[4]" kind="output"><ssc:Real/>"#));
        assert!(x.contains(r#"<ssd:Connector name="tau[1]" kind="input"><ssc:Real/>"#));
        assert!(x.contains(r#"<ssv:Parameter name="plan.Tp"><ssv:Real value="5e0"/>"#));
        assert!(x.contains(r#"<ssv:Parameter name="solver"><ssv:Integer value="4"/>"#));
        assert!(x.contains(r#"<ssv:Parameter name="ctrl.zoh_comp"><ssv:Boolean value="true"/>"#));
        assert!(x.contains(r#"baseStepSize="1e-3""#));
        assert!(
            x.contains(r#"<ssd:Connector name="contract.stiffness" kind="input"><ssc:Integer/>"#)
        );
        // the robot's parameters are in the shared set, bound by both
        assert!(!x.contains(r#"<ssv:Parameter name="rod.E">"#));
        assert_eq!(x.matches(&format!(r#"source="{ROBOT_SSV}""#)).count(), 2);
        let shared = shared_parameters(p, k).unwrap();
        assert_eq!(shared.len(), 23);
        let ssv = robot_ssv(p, k).unwrap();
        assert!(ssv.contains(r#"<ssv:Parameter name="rod.E"><ssv:Real value="#));
        assert!(ssv.contains(r#"<ssv:Parameter name="theta_reg">"#));
        assert!(ssv.contains(r#"<ssv:Parameter name="tau.coords">"#));
        assert!(!ssv.contains("solver"));
        assert_eq!(x.matches("<ssd:Connection ").count(), connections().len());
        // deterministic
        assert_eq!(x, ssd_xml(p, k, 1e-3, 15.0).unwrap());
    }

    /// `build`'s SSP (beside the archives) and the `ssp` command's are the
    /// same bytes, wherever the latter writes; both pack the archives found.
    #[test]
    fn the_archive_beside_the_fmus_is_the_ssp_commands() {
        let dir = std::env::temp_dir().join(format!("fmu-build-ssp-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        assert!(write_beside(&dir)
            .unwrap_err()
            .to_string()
            .contains("run `fmu-build build` first"));
        for id in [PLANT_MODEL, CONTROLLER_MODEL] {
            std::fs::write(dir.join(format!("{id}.fmu")), format!("stand-in {id}")).unwrap();
        }
        let beside = write_beside(&dir).unwrap();
        assert_eq!(beside, dir.join("ContinuumSpaceRobotLoop.ssp"));
        let bytes = std::fs::read(&beside).unwrap();
        let elsewhere = dir.join("elsewhere.ssp");
        let fmus = dir.to_str().unwrap().to_string();
        cli(&[
            "--fmus".into(),
            fmus.clone(),
            format!("--out={}", elsewhere.display()),
        ])
        .unwrap();
        assert_eq!(std::fs::read(&elsewhere).unwrap(), bytes);
        std::fs::remove_file(&beside).unwrap();
        cli(&["--fmus".into(), fmus]).unwrap();
        assert_eq!(std::fs::read(&beside).unwrap(), bytes);
        let z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
        let names: Vec<String> = z.file_names().map(|n| n.unwrap().into_owned()).collect();
        for want in [
            "SystemStructure.ssd",
            "resources/ContinuumSpaceRobot.fmu",
            "resources/ExplicitTimeController.fmu",
        ] {
            assert!(names.iter().any(|n| n == want), "{want}: {names:?}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
