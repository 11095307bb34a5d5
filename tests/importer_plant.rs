//! The built `target/fmu/ContinuumSpaceRobot.fmu` through an independent FMI
//! 2.0 importer, the `fmi` crate (rust-fmi): unzip, parse the
//! modelDescription, dlopen the binary, instantiate for Co-Simulation and
//! simulate. Checks the physics at the C ABI (forward kinematics at t = 0,
//! momentum and centre of mass under torque), that the FMU through its C ABI
//! reproduces the in-process model code bit for bit, and that an error
//! arrives through the logger callback.
//!
//! The .fmu is built (`cargo run --release -p fmu-build -- build`, cargo from
//! `CARGO` if set) when it is missing or older than the sources.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, OnceLock};
use std::time::SystemTime;

use common::fmu_model::NoLog;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Error;
use fmi::traits::{FmiImport, FmiInstance};
use spacerobot::fmus::plant;

const ID: &str = "ContinuumSpaceRobot";
const H: f64 = 1e-3;

// ---------------------------------------------------------------- the .fmu

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `CARGO_TARGET_DIR` if set (relative to the workspace root), else `target`.
fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => root().join(d),
        _ => root().join("target"),
    }
}

/// Newest modification time of the files under `dir` (recursively).
fn newest(dir: &Path) -> Option<SystemTime> {
    let mut best = None;
    for e in std::fs::read_dir(dir).ok()?.flatten() {
        let p = e.path();
        let t = if p.is_dir() {
            newest(&p)
        } else {
            e.metadata().and_then(|m| m.modified()).ok()
        };
        best = best.max(t);
    }
    best
}

/// True when `fmu` is missing or older than a source it is built from.
fn stale(fmu: &Path) -> bool {
    let Ok(built) = std::fs::metadata(fmu).and_then(|m| m.modified()) else {
        return true;
    };
    let r = root();
    let sources = [
        newest(&r.join("src")),
        newest(&r.join("modelDescription/src")),
        newest(&r.join("fmu-build/src")),
        std::fs::metadata(r.join("Cargo.lock"))
            .and_then(|m| m.modified())
            .ok(),
    ];
    sources.into_iter().flatten().any(|s| s > built)
}

/// Path of the plant .fmu, built once per test process if missing or stale.
fn fmu_path() -> &'static Path {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        let fmu = target_dir().join("fmu").join(format!("{ID}.fmu"));
        if stale(&fmu) {
            let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
            eprintln!("building {} (missing or stale)", fmu.display());
            let out = Command::new(&cargo)
                .current_dir(root())
                .args(["run", "--release", "-q", "-p", "fmu-build", "--", "build"])
                // the per-crate variables cargo gives this test are not the
                // inner build's business
                .env_remove("CARGO_PRIMARY_PACKAGE")
                .env_remove("CARGO_TARGET_TMPDIR")
                .output()
                .unwrap_or_else(|e| panic!("cannot run {cargo:?}: {e}"));
            assert!(
                out.status.success(),
                "`cargo run --release -p fmu-build -- build` failed ({}):\n{}\n{}",
                out.status,
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
            assert!(
                fmu.is_file(),
                "fmu-build succeeded but {} is missing",
                fmu.display()
            );
        }
        fmu
    })
}

/// One import (unzipped into a temporary folder) per test.
fn import() -> Fmi2Import {
    fmi::import::from_path(fmu_path()).expect("fmi crate imports the .fmu")
}

// ---------------------------------------------------------------- logging

/// Messages of the FMU's logger callback; the `fmi` crate forwards them to
/// the `log` crate with the instance name as target.
struct Capture(Mutex<Vec<(String, log::Level, String)>>);

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        self.0
            .lock()
            .unwrap()
            .push((r.target().to_string(), r.level(), r.args().to_string()));
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture(Mutex::new(Vec::new()));

fn install_logger() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        log::set_logger(&CAPTURE).expect("no other logger in this test binary");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

fn messages_of(instance: &str) -> Vec<(log::Level, String)> {
    CAPTURE
        .0
        .lock()
        .unwrap()
        .iter()
        .filter(|(t, _, _)| t == instance)
        .map(|(_, l, m)| (*l, m.clone()))
        .collect()
}

// ---------------------------------------------------------------- helpers

struct Slave<'a> {
    imp: &'a Fmi2Import,
    inst: InstanceCS,
}

impl<'a> Slave<'a> {
    fn new(imp: &'a Fmi2Import, name: &str) -> Self {
        let inst = imp
            .instantiate_cs(name, false, false)
            .expect("fmi2Instantiate");
        Self { imp, inst }
    }

    fn vr(&self, name: &str) -> u32 {
        self.imp
            .model_description()
            .model_variable_by_name(name)
            .unwrap_or_else(|_| panic!("no variable {name} in the .fmu's modelDescription"))
            .value_reference
    }

    fn vrs(&self, name: &str, n: usize) -> Vec<u32> {
        (1..=n).map(|i| self.vr(&format!("{name}[{i}]"))).collect()
    }

    fn get(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; vrs.len()];
        self.inst.get_real(vrs, &mut v).expect("fmi2GetReal");
        v
    }

    fn set(&mut self, vrs: &[u32], v: &[f64]) {
        self.inst.set_real(vrs, v).expect("fmi2SetReal");
    }

    fn init(&mut self) {
        // FmiInstance's version runs fmi2SetupExperiment, then fmi2EnterInitializationMode
        FmiInstance::enter_initialization_mode(&mut self.inst, None, 0.0, None)
            .expect("fmi2SetupExperiment + fmi2EnterInitializationMode");
        Common::exit_initialization_mode(&mut self.inst).expect("fmi2ExitInitializationMode");
    }
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

// ---------------------------------------------------------------- tests

#[test]
fn initial_outputs_reproduce_the_forward_kinematics_check() {
    let imp = import();
    let md = imp.model_description();
    assert_eq!(md.model_name, ID);
    let cs = md.co_simulation.as_ref().expect("CoSimulation element");
    assert_eq!(cs.model_identifier, ID);
    let mut s = Slave::new(&imp, "fk");
    s.init();
    let (ee_r, ee_quat, q) = (s.vrs("ee.r", 3), s.vrs("ee.quat", 4), s.vrs("q", 6));
    let r = s.get(&ee_r);
    let quat = s.get(&ee_quat);
    eprintln!("t = 0: ee.r = {r:?}, ee.quat = {quat:?}");
    assert!(
        max_abs_diff(&r, &[1.031, 0.701, 0.880]) < 1e-3,
        "ee.r = {r:?}"
    );
    assert!(
        max_abs_diff(&quat, &[0.362, -0.669, 0.649, 0.0]) < 1e-3,
        "ee.quat = {quat:?}"
    );
    let norm = quat.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-12, "|ee.quat| = {norm}");
    assert_eq!(s.get(&q), vec![0.8; 6]);
    // base at rest at the origin, zero momentum
    let base = s.get(
        &[
            s.vrs("base.r", 3),
            s.vrs("base.v", 3),
            s.vrs("P", 3),
            s.vrs("L", 3),
        ]
        .concat(),
    );
    assert!(
        base.iter().all(|x| x.abs() < 1e-12),
        "base/momentum at t = 0: {base:?}"
    );
}

#[test]
fn momentum_and_centre_of_mass_are_conserved_under_smooth_torque() {
    let imp = import();
    let mut s = Slave::new(&imp, "momentum");
    s.init();
    let tau = s.vrs("tau", 6);
    let pl = [s.vrs("P", 3), s.vrs("L", 3)].concat();
    let com = s.vrs("com", 3);
    let q = s.vrs("q", 6);
    let com0 = s.get(&com);
    let q0 = s.get(&q);
    let (mut pmax, mut cmax) = (0.0f64, 0.0f64);
    for i in 0..2000 {
        let t = i as f64 * H;
        s.set(&tau, &common::smooth_torques(t));
        s.inst.do_step(t, H, true).expect("fmi2DoStep");
        let m = s.get(&pl);
        pmax = pmax.max(m.iter().fold(0.0, |a, b| a.max(b.abs())));
        cmax = cmax.max(max_abs_diff(&s.get(&com), &com0));
    }
    let moved = max_abs_diff(&s.get(&q), &q0);
    eprintln!("fmi crate, RK4 1 ms, 2 s: max |P|,|L| = {pmax:e}, com drift = {cmax:e} m, joints moved {moved:e} rad");
    assert!(pmax < 1e-7, "momentum {pmax:e}");
    assert!(cmax < 1e-8, "com drift {cmax:e} m");
    // the test means something only if the arm moved
    assert!(moved > 1e-3, "joints moved only {moved:e} rad");
    Common::terminate(&mut s.inst).expect("fmi2Terminate");
}

/// The FMU's outputs through the C ABI equal the model code's, called in
/// process through `FmuModel`, bit for bit (same code, same operations):
/// the layer passes values and steps without touching them.
#[test]
fn c_abi_reproduces_the_in_process_model_bit_for_bit() {
    let imp = import();
    let mut s = Slave::new(&imp, "bits");
    s.init();
    let mut m = plant::instantiate();
    m.setup_experiment(None, 0.0, None);
    m.exit_initialization_mode(&mut NoLog).unwrap();
    // every Real variable of the .fmu's own modelDescription
    let reals: Vec<u32> = imp
        .model_description()
        .get_model_variables()
        .filter(|v| matches!(v.elem, fmi::schema::fmi2::ScalarVariableElement::Real(_)))
        .map(|v| v.value_reference)
        .collect();
    assert!(reals.len() > 60, "{} Real variables", reals.len());
    let tau = s.vrs("tau", 6);
    for i in 0..300 {
        let t = i as f64 * H;
        let u = common::smooth_torques(t);
        s.set(&tau, &u);
        for (vr, x) in tau.iter().zip(u) {
            m.set_real(*vr, x).unwrap();
        }
        s.inst.do_step(t, H, true).expect("fmi2DoStep");
        m.do_step(t, H, &mut NoLog).unwrap();
        if i % 50 == 49 {
            let got = s.get(&reals);
            for (vr, g) in reals.iter().zip(&got) {
                let want = m.get_real(*vr);
                assert_eq!(
                    g.to_bits(),
                    want.to_bits(),
                    "vr {vr} at t = {}: FMU {g:e}, model {want:e}",
                    t + H
                );
            }
        }
    }
}

/// An error status comes with a message through the logger callback, and
/// the instance keeps working after `fmi2Reset`.
#[test]
fn errors_are_logged_through_the_callback() {
    install_logger();
    let imp = import();
    let mut s = Slave::new(&imp, "misuse-rs");
    // doStep before initialization
    let r = s.inst.do_step(0.0, H, true);
    assert!(matches!(r, Err(Fmi2Error::Error)), "{r:?}");
    let msgs = messages_of("misuse-rs");
    assert!(
        msgs.iter()
            .any(|(l, m)| *l == log::Level::Error && m.contains("fmi2DoStep")),
        "no error message for fmi2DoStep: {msgs:?}"
    );
    // the fmi crate's logger is printf-style (C vsnprintf of the message
    // argument): caller text with printf conversions and `#` comes through as
    // written (`#` doubled: FMI 2.0's escape, expanded by variable-reference
    // aware loggers), and the message says how to go on
    let cat = "100%_#r1#_%s%n";
    assert!(Common::set_debug_logging(&mut s.inst, true, &[cat]).is_err());
    let all = messages_of("misuse-rs");
    let (_, m) = all.last().expect("a message for fmi2SetDebugLogging");
    assert!(
        m.starts_with("fmi2SetDebugLogging: unknown log category \"100%_##r1##_%s%n\"")
            && m.ends_with("the instance is now in the error state; go on with fmi2SetFMUstate (a state saved earlier), fmi2Reset, or fmi2FreeInstance"),
        "{m:?}"
    );
    let msgs = all;
    // unknown value reference
    let mut v = [0.0];
    assert!(matches!(
        s.inst.get_real(&[999_999], &mut v),
        Err(Fmi2Error::Error)
    ));
    assert!(
        messages_of("misuse-rs").len() > msgs.len(),
        "no message for the bad vr"
    );
    // recovers
    Common::reset(&mut s.inst).expect("fmi2Reset");
    s.init();
    let r = s.get(&s.vrs("ee.r", 3));
    assert!(
        max_abs_diff(&r, &[1.031, 0.701, 0.880]) < 1e-3,
        "after reset: {r:?}"
    );
    s.inst
        .do_step(0.0, H, true)
        .expect("fmi2DoStep after reset");
}
