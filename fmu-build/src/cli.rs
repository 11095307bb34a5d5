//! Command-line interface of `fmu-build`.

use std::num::ParseFloatError;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context};
use model_description::sample::sample;
use model_description::ModelDescription;

use crate::archive::ArchiveEntry;
use crate::cargo::{build_shared_library, target_dir, workspace_root};
use crate::fmu::{check_description, write_fmu_for, write_xml_for, BuiltFmu, FmiVersion};
use crate::provenance::Provenance;

const USAGE: &str = "\
usage: fmu-build <command> [options]

commands:
  build [--out DIR] [--profile PROFILE]
        build libspacerobot.so (cargo, default profile release) and package
        every registered FMU as DIR/<ModelIdentifier>.fmu (FMI 2.0) and
        DIR/fmi3/<ModelIdentifier>.fmu (FMI 3.0, same binary; default DIR
        target/fmu), and the closed loop of the FMI 2.0 archives as the SSP
        DIR/ContinuumSpaceRobotLoop.ssp (what `ssp` writes)
  xml [--out DIR]
        write every FMU's modelDescription.xml to DIR/<ModelIdentifier>.xml
        (FMI 2.0) and DIR/fmi3/<ModelIdentifier>.xml (FMI 3.0; default DIR
        modelDescription/generated, the checked-in copies), the variables
        table docs/variables.md and DIR/value_references.csv (the checked-in
        ledger of value references with new variables appended; refused if
        an existing value reference moved)
  run [--out DIR] [--profile PROFILE]
        build the FMUs and the SSP (as `build`), then run the main job: the paper's combined scenario
        (Section 7.3) through the co-simulation runner; writes CSV and PNG
        plots under out/main/
  sample [--out DIR] [--so PATH]
        developer aid: write the writer's sample description as
        DIR/WriterSample.xml and DIR/WriterSample.fmu, and in FMI 3.0 as
        DIR/fmi3/WriterSample.xml and .fmu (default target/fmu-sample),
        packaged with PATH or the built libspacerobot.so
  loop [--fmus DIR] [--t-start S] [--t-end T] [--h H] [--record-every N]
       [--csv PATH] [--order gs|jacobi] [--time product|sum]
       [--plant NAME=VALUE]... [--ctrl NAME=VALUE]...
        run the closed loop (plant + controller, in Gauss-Seidel order by
        default, or Jacobi: all outputs read, then all inputs set) on already
        built FMUs (default target/fmu) from startTime S (default 0) for T s
        (default 15; the task starts at S + task.t0), communication points
        S + n H (--time product, default) or summed up t += H (--time sum),
        with parameter overrides; prints the figures and the calls that
        returned a warning, writes the trajectory CSV
  ssp [--fmus DIR] [--out PATH]
        write the closed loop as an SSP 1.0 archive (SystemStructure.ssd with
        the paper's parameter sets, resources/<Model>.fmu from DIR, default
        target/fmu) to PATH (default DIR/ContinuumSpaceRobotLoop.ssp, beside
        the archives; `build` writes it there too)
  crosscheck [--fmus DIR] [--out DIR]
        write the FMI cross-check folders DIR/fmus/2.0/cs/linux64/spacerobot/
        <version>/<Model>/ (.fmu, _in.csv, _ref.csv, _ref.opt, README.md;
        default DIR target/crosscheck) for the built FMUs; the same under
        DIR/fmus/3.0/... for the FMI 3.0 archives in <fmus>/fmi3/ (if built)
  linearize [--fmu PATH] [--out DIR] [--q Q1,...,Q6] [--qd QD1,...,QD6]
            [--base-r X,Y,Z] [--base-euler PHI,THETA,PSI] [--base-v VX,VY,VZ]
            [--base-w WX,WY,WZ] [--tau T1,...,T6] [--input NAME]...
            [--output NAME]...
        linearize the plant's Model Exchange interface (PATH, default
        target/fmu/ContinuumSpaceRobot.fmu) at the pose q (default the
        Table 2 start), joint rates qd (default 0), base pose and velocity
        (default: at the origin, zero momentum) and torque tau (default the
        holding torque of q) by its directional derivatives; writes A, B, C,
        D and the eigenvalues of A as CSV to DIR (default out/linearize) and
        prints the eigenvalues; inputs (default tau) and outputs (default q,
        qd, ee.r, ee.quat) by name, a vector's name meaning all its elements
  help  show this text
";

/// A command line that does not parse: every message starts with the
/// subcommand.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ArgError {
    /// No such subcommand (the usage follows).
    #[error("unknown command {0:?}\n\n{USAGE}")]
    UnknownCommand(String),
    /// An argument the subcommand does not take.
    #[error("{cmd}: unexpected argument {arg:?}")]
    Unexpected { cmd: String, arg: String },
    /// An option at the end of the line, without its value.
    #[error("{cmd}: {option} needs {what}")]
    NoValue {
        cmd: String,
        option: String,
        /// `"a value"`, `"NAME=VALUE"`.
        what: &'static str,
    },
    /// A value that is not one of those the option takes.
    #[error("{cmd}: {option} {value:?}: expected {expected}")]
    Expected {
        cmd: String,
        option: String,
        value: String,
        /// What it takes (`"gs or jacobi"`, `"NAME=VALUE"`).
        expected: &'static str,
    },
    /// A value that is not a number.
    #[error("{cmd}: {option} {value:?}: {error}")]
    NotANumber {
        cmd: String,
        option: String,
        value: String,
        error: ParseFloatError,
    },
}

impl ArgError {
    /// `cmd: unexpected argument "arg"`.
    pub fn unexpected(cmd: &str, arg: &str) -> Self {
        Self::Unexpected {
            cmd: cmd.to_string(),
            arg: arg.to_string(),
        }
    }
    /// `cmd: option needs a value`.
    pub fn no_value(cmd: &str, option: &str) -> Self {
        Self::NoValue {
            cmd: cmd.to_string(),
            option: option.to_string(),
            what: "a value",
        }
    }
}

/// Parsed options of a subcommand.
#[derive(Debug, Default, PartialEq)]
struct Opts {
    out: Option<PathBuf>,
    profile: Option<String>,
    so: Option<PathBuf>,
}

fn parse_opts(cmd: &str, args: &[String], allowed: &[&str]) -> Result<Opts, ArgError> {
    let mut o = Opts::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let (key, inline) = match a.split_once('=') {
            Some((k, v)) if k.starts_with("--") => (k, Some(v.to_string())),
            _ => (a.as_str(), None),
        };
        if !allowed.contains(&key) {
            return Err(ArgError::unexpected(cmd, a));
        }
        let value = match inline {
            Some(v) => v,
            None => it
                .next()
                .cloned()
                .ok_or_else(|| ArgError::no_value(cmd, key))?,
        };
        match key {
            "--out" => o.out = Some(PathBuf::from(value)),
            "--profile" => o.profile = Some(value),
            "--so" => o.so = Some(PathBuf::from(value)),
            _ => unreachable!(),
        }
    }
    Ok(o)
}

/// Every registered FMU description, checked.
fn descriptions() -> anyhow::Result<Vec<&'static ModelDescription>> {
    let mds: Vec<_> = spacerobot::fmus::registry()
        .iter()
        .map(|e| (e.description)())
        .collect();
    for md in &mds {
        check_description(md)?;
    }
    let mut ids: Vec<&str> = mds
        .iter()
        .map(|m| m.co_simulation.model_identifier.as_str())
        .collect();
    ids.sort_unstable();
    if let Some(w) = ids.windows(2).find(|w| w[0] == w[1]) {
        bail!("model identifier {} is registered twice", w[0]);
    }
    Ok(mds)
}

fn report(b: &BuiltFmu) {
    let version = match b.version {
        FmiVersion::V2 => String::new(),
        v => format!(" (FMI {})", v.label()),
    };
    println!(
        "built {}{version}: {} ({} bytes, {} {})",
        b.model_identifier,
        b.path.display(),
        b.size,
        b.version.token_name(),
        b.guid
    );
}

/// `build`: the shared library, then per registry entry the FMI 2.0
/// `<out>/<id>.fmu` and the FMI 3.0 `<out>/fmi3/<id>.fmu` (same binary),
/// then, when the plant and the controller are among them, the SSP of
/// their FMI 2.0 archives beside them ([`crate::ssp::write_beside`], the
/// bytes of `fmu-build ssp`).
pub fn build(out: &Path, profile: &str) -> anyhow::Result<Vec<BuiltFmu>> {
    let mds = descriptions()?;
    let so = build_shared_library(profile)?;
    let prov = Provenance::collect(profile)?.entries();
    if mds.is_empty() {
        println!("the FMU registry (spacerobot::fmus::registry) is empty: no FMU to package");
    }
    let write_all =
        |extra: &dyn Fn(&ModelDescription, FmiVersion) -> anyhow::Result<Vec<ArchiveEntry>>| {
            let mut built = Vec::new();
            for version in FmiVersion::ALL {
                for md in &mds {
                    built.push(write_fmu_for(out, md, &so, version, &extra(md, version)?)?);
                }
            }
            anyhow::Ok(built)
        };
    // build information, licenses, terminals and icon of each archive
    let scratch = target_dir().join("icons");
    let base = |md: &ModelDescription, version| -> anyhow::Result<Vec<ArchiveEntry>> {
        let mut extra = prov.clone();
        extra.extend(crate::terminals::entries(md, version, &scratch)?);
        Ok(extra)
    };
    let mut built = write_all(&|md, version| base(md, version))?;
    let has = |built: &[BuiltFmu], id: &str| {
        built
            .iter()
            .any(|b| b.version == FmiVersion::V2 && b.model_identifier == id)
    };
    let pair = has(&built, crate::ssp::PLANT_MODEL) && has(&built, crate::ssp::CONTROLLER_MODEL);
    if pair {
        // the reference results, simulated from the archives just written,
        // go into each archive beside the build information
        let refs = crate::lsref::simulate(out)?;
        built = write_all(&|md, version| {
            let mut extra = base(md, version)?;
            if let Some(r) = refs
                .iter()
                .find(|r| r.model_identifier == md.co_simulation.model_identifier)
            {
                extra.extend(r.entries(md, version)?);
            }
            Ok(extra)
        })?;
    }
    for b in &built {
        report(b);
    }
    if pair {
        crate::ssp::report(&crate::ssp::write_beside(out)?);
    }
    Ok(built)
}

fn run_cmd(cmd: &str, rest: &[String]) -> anyhow::Result<()> {
    match cmd {
        "build" | "run" => {
            let o = parse_opts(cmd, rest, &["--out", "--profile"])?;
            let out = o.out.unwrap_or_else(|| target_dir().join("fmu"));
            let built = build(&out, o.profile.as_deref().unwrap_or("release"))?;
            if cmd == "run" {
                let _ = built;
                let results = workspace_root().join("out").join("main");
                crate::mainjob::main_job(&out, &results).context("main job")?;
            }
            Ok(())
        }
        "xml" => {
            let o = parse_opts(cmd, rest, &["--out"])?;
            let given = o.out.is_some();
            let out = o
                .out
                .unwrap_or_else(|| workspace_root().join("modelDescription/generated"));
            let mds = descriptions()?;
            if mds.is_empty() {
                println!("the FMU registry is empty: no modelDescription.xml to write");
            }
            for version in FmiVersion::ALL {
                for md in &mds {
                    println!("wrote {}", write_xml_for(&out, md, version)?.display());
                }
            }
            // the variables table beside the docs (or beside the XML with --out)
            let table = if given {
                out.join("variables.md")
            } else {
                workspace_root().join("docs/variables.md")
            };
            std::fs::write(&table, crate::docs::variables_markdown(&mds))
                .with_context(|| format!("cannot write {}", table.display()))?;
            println!("wrote {}", table.display());
            // the value-reference ledger: the checked-in one, new variables appended
            let checked_in =
                workspace_root().join("modelDescription/generated/value_references.csv");
            let ledger = std::fs::read_to_string(&checked_in).unwrap_or_default();
            let ledger = spacerobot::fmus::vr_table::updated(&ledger)
                .map_err(|e| anyhow!("{}:\n{e}", checked_in.display()))?;
            let path = out.join("value_references.csv");
            std::fs::write(&path, ledger)
                .with_context(|| format!("cannot write {}", path.display()))?;
            println!("wrote {}", path.display());
            Ok(())
        }
        "sample" => {
            let o = parse_opts(cmd, rest, &["--out", "--so"])?;
            let out = o.out.unwrap_or_else(|| target_dir().join("fmu-sample"));
            let so = match o.so {
                Some(p) => p,
                None => build_shared_library("release")?,
            };
            let md = sample();
            let prov = Provenance::collect("release")?.entries();
            for version in FmiVersion::ALL {
                println!("wrote {}", write_xml_for(&out, &md, version)?.display());
                report(&write_fmu_for(&out, &md, &so, version, &prov)?);
            }
            Ok(())
        }
        "loop" => loop_cmd(rest),
        "linearize" => crate::linearize::cli(
            rest,
            target_dir().join("fmu").join("ContinuumSpaceRobot.fmu"),
            workspace_root().join("out").join("linearize"),
        ),
        "ssp" => crate::ssp::cli(rest),
        "crosscheck" => crate::crosscheck::cli(rest),
        "help" | "--help" | "-h" => {
            print!("{USAGE}");
            Ok(())
        }
        other => Err(ArgError::UnknownCommand(other.to_string()).into()),
    }
}

/// Runs the CLI with `args` (without the program name); returns the exit code.
pub fn main(args: Vec<String>) -> i32 {
    let Some((cmd, rest)) = args.split_first() else {
        eprint!("{USAGE}");
        return 2;
    };
    if rest.iter().any(|a| a == "--help" || a == "-h") {
        print!("{USAGE}");
        return 0;
    }
    match run_cmd(cmd, rest) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("fmu-build: error: {e:#}");
            1
        }
    }
}

/// `loop`: the closed loop with parameter overrides, for scripts and tests.
fn loop_cmd(args: &[String]) -> anyhow::Result<()> {
    use crate::cosim::{run_loop, write_csv, LoopSpec};
    let mut fmus = target_dir().join("fmu");
    let mut spec = LoopSpec {
        plant: PathBuf::new(),
        controller: PathBuf::new(),
        t_start: 0.0,
        t_end: 15.0,
        h: 1e-3,
        plant_params: vec![],
        controller_params: vec![],
        record_every: 1,
        order: Default::default(),
        time: Default::default(),
    };
    let mut csv: Option<PathBuf> = None;
    let mut it = args.iter();
    const CMD: &str = "loop";
    let value = |v: Option<&String>, k: &str| v.cloned().ok_or_else(|| ArgError::no_value(CMD, k));
    let not_a_number = |k: &str, v: &str, error| ArgError::NotANumber {
        cmd: CMD.into(),
        option: k.into(),
        value: v.into(),
        error,
    };
    let expected = |k: &str, v: &str, expected| ArgError::Expected {
        cmd: CMD.into(),
        option: k.into(),
        value: v.into(),
        expected,
    };
    let num = |v: Option<&String>, k: &str| -> Result<f64, ArgError> {
        let v = value(v, k)?;
        v.parse::<f64>().map_err(|e| not_a_number(k, &v, e))
    };
    let kv = |v: Option<&String>, k: &str| -> Result<(String, f64), ArgError> {
        let v = v.ok_or_else(|| ArgError::NoValue {
            cmd: CMD.into(),
            option: k.into(),
            what: "NAME=VALUE",
        })?;
        let (n, x) = v
            .split_once('=')
            .ok_or_else(|| expected(k, v, "NAME=VALUE"))?;
        let x = match x {
            "true" => 1.0,
            "false" => 0.0,
            _ => x.parse::<f64>().map_err(|e| not_a_number(k, v, e))?,
        };
        Ok((n.to_string(), x))
    };
    while let Some(a) = it.next() {
        match a.as_str() {
            "--fmus" => fmus = PathBuf::from(value(it.next(), a)?),
            "--t-start" => spec.t_start = num(it.next(), a)?,
            "--t-end" => spec.t_end = num(it.next(), a)?,
            "--time" => {
                spec.time = match value(it.next(), a)?.as_str() {
                    "product" => crate::cosim::MasterTime::Product,
                    "sum" => crate::cosim::MasterTime::Sum,
                    v => return Err(expected(a, v, "product or sum").into()),
                }
            }
            "--h" => spec.h = num(it.next(), a)?,
            "--record-every" => spec.record_every = num(it.next(), a)? as usize,
            "--order" => {
                spec.order = match value(it.next(), a)?.as_str() {
                    "gs" => crate::cosim::Order::GaussSeidel,
                    "jacobi" => crate::cosim::Order::Jacobi,
                    v => return Err(expected(a, v, "gs or jacobi").into()),
                }
            }
            "--csv" => csv = Some(PathBuf::from(value(it.next(), a)?)),
            "--plant" => spec.plant_params.push(kv(it.next(), a)?),
            "--ctrl" => spec.controller_params.push(kv(it.next(), a)?),
            other => return Err(ArgError::unexpected(CMD, other).into()),
        }
    }
    spec.plant = fmus.join("ContinuumSpaceRobot.fmu");
    spec.controller = fmus.join("ExplicitTimeController.fmu");
    let r = run_loop(&spec, |_| {})?;
    crate::mainjob::print_summary(&r, &spec);
    if let Some(p) = csv {
        write_csv(&p, &r)?;
        println!("wrote {}", p.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(v: &[&str]) -> Vec<String> {
        v.iter().map(|x| x.to_string()).collect()
    }

    #[test]
    fn parses_options() {
        let o = parse_opts(
            "build",
            &s(&["--out", "d", "--profile=dev"]),
            &["--out", "--profile"],
        )
        .unwrap();
        assert_eq!(o.out, Some(PathBuf::from("d")));
        assert_eq!(o.profile.as_deref(), Some("dev"));
        assert!(parse_opts("xml", &s(&["--so", "x"]), &["--out"]).is_err());
        assert!(parse_opts("xml", &s(&["--out"]), &["--out"]).is_err());
        assert!(parse_opts("xml", &s(&["stray"]), &["--out"]).is_err());
    }

    #[test]
    fn unknown_command_fails() {
        assert_eq!(main(s(&["frobnicate"])), 1);
        assert_eq!(main(vec![]), 2);
        assert_eq!(main(s(&["help"])), 0);
        assert_eq!(main(s(&["loop", "--help"])), 0);
    }
}
