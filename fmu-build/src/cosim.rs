//! A small co-simulation master on the `fmi` crate's FMI 2.0 importer (an
//! importer independent of this project's FMI layer): loads the plant and the
//! controller `.fmu`, wires Figure 7 of the paper, and steps both with one
//! fixed Gauss-Seidel order at every communication point `t_k`:
//!
//! 1. read the plant's outputs `q, qd, base.*, ee.*` and its Integer
//!    outputs that are controller inputs of the same name (the parameter
//!    contract `contract.*`),
//! 2. set them as the controller's inputs,
//! 3. read the controller's `tau`,
//! 4. set it as the plant's input,
//! 5. `fmi2DoStep(t_k, h)` on the plant, then on the controller.
//!
//! The fmpy script `examples/closed_loop_fmpy.py` uses the same order, so the
//! two masters agree to rounding.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

/// The FMUs' log messages. The `fmi` crate passes what an FMU sends to its
/// logger callback on to the `log` crate, with the instance name as the
/// target; this keeps the latest warnings and errors of each instance, so
/// that a failed call's error text says what the FMU said.
struct FmuMessages(Mutex<Vec<(String, String)>>);

/// Messages kept (all instances together).
const KEPT_MESSAGES: usize = 32;

static FMU_MESSAGES: FmuMessages = FmuMessages(Mutex::new(Vec::new()));

impl log::Log for FmuMessages {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= log::Level::Warn
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            if let Ok(mut v) = self.0.lock() {
                if v.len() == KEPT_MESSAGES {
                    v.remove(0);
                }
                v.push((
                    r.target().to_string(),
                    format!("{}: {}", r.level(), r.args()),
                ));
            }
        }
    }
    fn flush(&self) {}
}

/// Installs [`FMU_MESSAGES`] as the `log` logger (once; a logger installed
/// before is kept, and then no FMU messages are captured).
fn capture_fmu_messages() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if log::set_logger(&FMU_MESSAGES).is_ok() {
            log::set_max_level(log::LevelFilter::Warn);
        }
    });
}

/// What an instance logged before a call failed (its kept warnings and
/// errors): shown as `"; the FMU logged: a | b"`, nothing if there are none.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FmuLog(pub Vec<String>);

impl FmuLog {
    /// Takes the kept messages of instance `name`.
    fn take(name: &str) -> Self {
        Self(take_messages(name))
    }
}

impl std::fmt::Display for FmuLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.0.is_empty() {
            Ok(())
        } else {
            write!(f, "; the FMU logged: {}", self.0.join(" | "))
        }
    }
}

/// Why the master could not load, set up, exchange or step an FMU, or
/// write its results. Every message starts with the instance's name.
#[derive(Debug, thiserror::Error)]
pub enum CosimError {
    /// The `.fmu` cannot be opened or unpacked.
    #[error("{}: {error}", .path.display())]
    Import { path: PathBuf, error: fmi::Error },
    /// `fmi2Instantiate` returned no instance.
    #[error("{instance}: fmi2Instantiate failed: {error}{logged}")]
    Instantiate {
        instance: String,
        error: fmi::Error,
        logged: FmuLog,
    },
    /// The FMU has no variable of this name.
    #[error("{instance}: no variable {name:?}")]
    NoVariable { instance: String, name: String },
    /// The variable is not of the type the master reads or sets it as.
    #[error("{instance}: {name} is not {expected}")]
    WrongType {
        instance: String,
        name: String,
        /// `"a Real"`, `"an Integer"`, `"a Real or an Integer"`.
        expected: &'static str,
    },
    /// An FMI call failed: the call (with its arguments where they matter),
    /// the status and what the FMU logged.
    #[error("{instance}: {call}: {status:?}{logged}")]
    Call {
        instance: String,
        call: String,
        status: Fmi2Error,
        logged: FmuLog,
    },
    /// The results could not be written.
    #[error(transparent)]
    Write(#[from] crate::file::FileError),
}

/// Takes the kept messages of instance `name`.
fn take_messages(name: &str) -> Vec<String> {
    let Ok(mut v) = FMU_MESSAGES.0.lock() else {
        return Vec::new();
    };
    let mine: Vec<String> = v
        .iter()
        .filter(|(t, _)| t == name)
        .map(|(_, m)| m.clone())
        .collect();
    v.retain(|(t, _)| t != name);
    mine
}

/// Plant outputs connected to the controller inputs of the same name (Figure 7).
pub use spacerobot::fmus::controller::MEASURED;

/// Names of the plant's Integer outputs connected to the controller's
/// Integer inputs of the same name (the parameter contract).
pub fn contract_names() -> Vec<String> {
    spacerobot::fmus::contract::GROUPS
        .iter()
        .map(|g| g.name.to_string())
        .chain([spacerobot::fmus::contract::INTEGRATOR.to_string()])
        .collect()
}

/// Names `base[1]..base[n]`.
pub fn vector_names(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Real,
    Integer,
    Boolean,
}

/// One co-simulation slave loaded through the `fmi` crate.
pub struct Slave {
    inst: InstanceCS,
    vars: HashMap<String, (u32, Kind)>,
    _import: Fmi2Import,
    pub name: String,
    /// Calls that returned `fmi2Warning`, by function (`fmi2DoStep`, ...).
    pub warnings: Warnings,
}

/// How many calls of a slave returned `fmi2Warning`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Warnings {
    pub get_real: u64,
    pub do_step: u64,
    pub terminate: u64,
    /// Every other function.
    pub other: u64,
}

impl Warnings {
    /// Warnings of every function.
    pub fn total(&self) -> u64 {
        self.get_real + self.do_step + self.terminate + self.other
    }
}

/// 1 for `fmi2Warning`, else 0.
fn warned(r: &Fmi2Res) -> u64 {
    u64::from(matches!(r, Fmi2Res::Warning))
}

impl Slave {
    /// Unzips and instantiates `path` (co-simulation).
    pub fn load(path: &Path, name: &str) -> Result<Self, CosimError> {
        capture_fmu_messages();
        let import: Fmi2Import =
            fmi::import::from_path(path).map_err(|error| CosimError::Import {
                path: path.to_path_buf(),
                error,
            })?;
        let md = import.model_description();
        let mut vars = HashMap::new();
        for v in &md.model_variables.variables {
            let kind = match v.elem {
                ScalarVariableElement::Real(_) => Kind::Real,
                // an Enumeration is set and read as an Integer
                ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
                    Kind::Integer
                }
                ScalarVariableElement::Boolean(_) => Kind::Boolean,
                _ => continue,
            };
            vars.insert(v.name.clone(), (v.value_reference, kind));
        }
        let inst = InstanceCS::new(&import, name, false, false).map_err(|error| {
            CosimError::Instantiate {
                instance: name.to_string(),
                error,
                logged: FmuLog::take(name),
            }
        })?;
        Ok(Self {
            inst,
            vars,
            _import: import,
            name: name.to_string(),
            warnings: Warnings::default(),
        })
    }

    fn var(&self, name: &str) -> Result<(u32, Kind), CosimError> {
        self.vars
            .get(name)
            .copied()
            .ok_or_else(|| CosimError::NoVariable {
                instance: self.name.clone(),
                name: name.to_string(),
            })
    }

    /// The error of variable `name` not being `expected`.
    fn wrong_type(&self, name: &str, expected: &'static str) -> CosimError {
        CosimError::WrongType {
            instance: self.name.clone(),
            name: name.to_string(),
            expected,
        }
    }

    /// Value references of variables that must all be of `kind` (`what`
    /// names it in the error).
    fn vrs_of(
        &self,
        names: &[String],
        kind: Kind,
        what: &'static str,
    ) -> Result<Vec<u32>, CosimError> {
        names
            .iter()
            .map(|n| match self.var(n)? {
                (vr, k) if k == kind => Ok(vr),
                _ => Err(self.wrong_type(n, what)),
            })
            .collect()
    }

    /// Value references of Real variables.
    pub fn real_vrs(&self, names: &[String]) -> Result<Vec<u32>, CosimError> {
        self.vrs_of(names, Kind::Real, "a Real")
    }

    /// Value references of Integer variables.
    pub fn integer_vrs(&self, names: &[String]) -> Result<Vec<u32>, CosimError> {
        self.vrs_of(names, Kind::Integer, "an Integer")
    }

    pub fn get_integers(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), CosimError> {
        self.inst
            .get_integer(vrs, out)
            .map(|r| self.warnings.other += warned(&r))
            .map_err(|e| self.failed("fmi2GetInteger", e))
    }

    pub fn set_integers(&mut self, vrs: &[u32], vals: &[i32]) -> Result<(), CosimError> {
        self.inst
            .set_integer(vrs, vals)
            .map(|r| self.warnings.other += warned(&r))
            .map_err(|e| self.failed("fmi2SetInteger", e))
    }

    /// Value references and kinds of Real or Integer variables (for tables
    /// of numbers, [`Slave::get_numbers`] / [`Slave::set_numbers`]).
    pub fn number_vrs(&self, names: &[String]) -> Result<Vec<(u32, bool)>, CosimError> {
        names
            .iter()
            .map(|n| match self.var(n)? {
                (vr, Kind::Real) => Ok((vr, false)),
                (vr, Kind::Integer) => Ok((vr, true)),
                _ => Err(self.wrong_type(n, "a Real or an Integer")),
            })
            .collect()
    }

    /// Reads Real and Integer variables as numbers.
    pub fn get_numbers(&mut self, vrs: &[(u32, bool)], out: &mut [f64]) -> Result<(), CosimError> {
        for ((vr, int), o) in vrs.iter().zip(out.iter_mut()) {
            if *int {
                let mut x = [0];
                self.get_integers(&[*vr], &mut x)?;
                *o = f64::from(x[0]);
            } else {
                let mut x = [0.0];
                self.get_reals(&[*vr], &mut x)?;
                *o = x[0];
            }
        }
        Ok(())
    }

    /// Sets Real and Integer variables from numbers (Integers rounded: a
    /// table interpolated between equal Integers may be off in the last bit).
    pub fn set_numbers(&mut self, vrs: &[(u32, bool)], vals: &[f64]) -> Result<(), CosimError> {
        for ((vr, int), v) in vrs.iter().zip(vals) {
            if *int {
                self.set_integers(&[*vr], &[v.round() as i32])?;
            } else {
                self.set_reals(&[*vr], &[*v])?;
            }
        }
        Ok(())
    }

    /// Sets a parameter or input by name, converting `value` to its type.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), CosimError> {
        let (vr, kind) = self.var(name)?;
        let r = match kind {
            Kind::Real => self.inst.set_real(&[vr], &[value]),
            Kind::Integer => self.inst.set_integer(&[vr], &[value as i32]),
            Kind::Boolean => self.inst.set_boolean(&[vr], &[(value != 0.0) as i32]),
        };
        r.map(|r| self.warnings.other += warned(&r))
            .map_err(|e| self.failed(format!("setting {name} = {value}"), e))
    }

    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), CosimError> {
        self.inst
            .get_real(vrs, out)
            .map(|r| self.warnings.get_real += warned(&r))
            .map_err(|e| self.failed("fmi2GetReal", e))
    }

    pub fn set_reals(&mut self, vrs: &[u32], vals: &[f64]) -> Result<(), CosimError> {
        self.inst
            .set_real(vrs, vals)
            .map(|r| self.warnings.other += warned(&r))
            .map_err(|e| self.failed("fmi2SetReal", e))
    }

    /// Setup experiment, parameters, initialization mode.
    pub fn initialize(
        &mut self,
        start: f64,
        stop: f64,
        params: &[(String, f64)],
    ) -> Result<(), CosimError> {
        self.inst
            .setup_experiment(None, start, Some(stop))
            .map_err(|e| self.failed("fmi2SetupExperiment", e))?;
        self.inst
            .enter_initialization_mode()
            .map_err(|e| self.failed("fmi2EnterInitializationMode", e))?;
        for (k, v) in params {
            self.set(k, *v)?;
        }
        Ok(())
    }

    pub fn exit_initialization(&mut self) -> Result<(), CosimError> {
        self.inst
            .exit_initialization_mode()
            .map(|r| self.warnings.other += warned(&r))
            .map_err(|e| self.failed("fmi2ExitInitializationMode", e))
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), CosimError> {
        self.inst
            .do_step(t, h, true)
            .map(|r| self.warnings.do_step += warned(&r))
            .map_err(|e| self.failed(format!("fmi2DoStep(t = {t}, h = {h})"), e))
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), CosimError> {
        self.inst
            .terminate()
            .map(|r| self.warnings.terminate += warned(&r))
            .map_err(|e| self.failed("fmi2Terminate", e))
    }

    /// `fmi2SetDebugLogging(fmi2True, categories)`: the FMU's messages of
    /// those categories reach the `log` crate (warnings and errors are kept
    /// for [`Slave::take_messages`]).
    pub fn log_categories(&mut self, categories: &[&str]) -> Result<(), CosimError> {
        self.inst
            .set_debug_logging(true, categories)
            .map(|r| self.warnings.other += warned(&r))
            .map_err(|e| self.failed("fmi2SetDebugLogging", e))
    }

    /// The warnings and errors this instance logged since the last call
    /// (the latest few, all instances together keep at most 32).
    pub fn take_messages(&self) -> Vec<String> {
        take_messages(&self.name)
    }

    /// The error of a failed call: instance, call, status and what the FMU logged.
    fn failed(&self, call: impl Into<String>, status: Fmi2Error) -> CosimError {
        CosimError::Call {
            instance: self.name.clone(),
            call: call.into(),
            status,
            logged: FmuLog::take(&self.name),
        }
    }
}

/// The order in which a master exchanges values at a communication point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Order {
    /// Plant outputs to the controller, then the controller's `tau` (computed
    /// from them) to the plant ([`Coupled::exchange`]).
    #[default]
    GaussSeidel,
    /// Every output read first, then every input set (libcosim's order and
    /// that of parallel masters): the plant gets the `tau` the controller had
    /// before the new measurement ([`Coupled::exchange_jacobi`]).
    Jacobi,
}

/// What to run.
#[derive(Clone, Debug)]
pub struct LoopSpec {
    pub plant: PathBuf,
    pub controller: PathBuf,
    /// The experiment's start time (s): both FMUs' `startTime`; the task
    /// starts at `t_start + task.t0`.
    pub t_start: f64,
    /// Length of the run (s): it covers `[t_start, t_start + t_end]`.
    pub t_end: f64,
    /// Communication step (s).
    pub h: f64,
    pub plant_params: Vec<(String, f64)>,
    pub controller_params: Vec<(String, f64)>,
    /// Record every `record_every`-th communication point (and the last).
    pub record_every: usize,
    pub order: Order,
    pub time: MasterTime,
}

/// How a master computes its communication points (both are found in
/// masters; the loop must not depend on which).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MasterTime {
    /// `t_n = t_start + n h`.
    #[default]
    Product,
    /// `t_n+1 = t_n + h`, rounding errors summed up.
    Sum,
}

/// Recorded signals (one column per name, one row per recorded point).
#[derive(Clone, Debug, Default)]
pub struct LoopResult {
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    pub wall_seconds: f64,
    pub steps: usize,
    /// Calls that returned `fmi2Warning`: plant, controller.
    pub warnings: [Warnings; 2],
}

impl LoopResult {
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

/// Signals recorded from the plant and from the controller.
pub fn recorded_plant() -> Vec<String> {
    let mut v = Vec::new();
    for (n, k) in [
        ("q", 6),
        ("qd", 6),
        ("ee.r", 3),
        ("ee.quat", 4),
        ("base.r", 3),
        ("P", 3),
        ("L", 3),
        ("com", 3),
    ] {
        v.extend(vector_names(n, k));
    }
    v.push("K".into());
    v.push("U".into());
    v
}

pub fn recorded_controller() -> Vec<String> {
    let mut v = Vec::new();
    for (n, k) in [
        ("tau", 6),
        ("q_d", 6),
        ("qd_d", 6),
        ("qdd_d", 6),
        ("ee_d.r", 3),
        ("ee_d.quat", 4),
        ("s", 6),
    ] {
        v.extend(vector_names(n, k));
    }
    v.push("err.pos".into());
    v.push("err.att".into());
    v
}

/// Runs the closed loop; `progress(t - t_start)` is called about every 1% of the horizon.
pub fn run_loop(spec: &LoopSpec, mut progress: impl FnMut(f64)) -> Result<LoopResult, CosimError> {
    let mut lp = Coupled::start(
        &spec.plant,
        &spec.controller,
        (spec.t_start, spec.t_start + spec.t_end),
        &spec.plant_params,
        &spec.controller_params,
    )?;
    let rec_p = recorded_plant();
    let rec_c = recorded_controller();
    let p_rec = lp.plant.real_vrs(&rec_p)?;
    let c_rec = lp.ctrl.real_vrs(&rec_c)?;
    let mut names = vec!["time".to_string()];
    names.extend(rec_p.iter().cloned());
    names.extend(rec_c.iter().cloned());

    let n = (spec.t_end / spec.h).round() as usize;
    let mut rows = Vec::with_capacity(n / spec.record_every.max(1) + 2);
    let mut rp = vec![0.0; p_rec.len()];
    let mut rc = vec![0.0; c_rec.len()];
    let every = (n / 100).max(1);
    let start = Instant::now();
    let mut t = spec.t_start;
    for k in 0..=n {
        if spec.time == MasterTime::Product {
            t = spec.t_start + k as f64 * spec.h;
        }
        lp.exchange_in(spec.order)?;
        if k % spec.record_every.max(1) == 0 || k == n {
            lp.plant.get_reals(&p_rec, &mut rp)?;
            lp.ctrl.get_reals(&c_rec, &mut rc)?;
            let mut row = Vec::with_capacity(names.len());
            row.push(t);
            row.extend_from_slice(&rp);
            row.extend_from_slice(&rc);
            rows.push(row);
        }
        if k == n {
            break;
        }
        lp.step(t, spec.h)?;
        if k % every == 0 {
            progress(t - spec.t_start);
        }
        t += spec.h;
    }
    let wall_seconds = start.elapsed().as_secs_f64();
    lp.plant.terminate()?;
    lp.ctrl.terminate()?;
    Ok(LoopResult {
        names,
        rows,
        wall_seconds,
        steps: n,
        warnings: [lp.plant.warnings, lp.ctrl.warnings],
    })
}

/// Plant and controller wired as in Figure 7 and stepped in the order of the
/// module doc: [`Coupled::exchange`] is items 1-4, [`Coupled::step`] item 5.
pub struct Coupled {
    pub plant: Slave,
    pub ctrl: Slave,
    p_meas: Vec<u32>,
    c_meas: Vec<u32>,
    p_tau: Vec<u32>,
    c_tau: Vec<u32>,
    p_int: Vec<u32>,
    c_int: Vec<u32>,
    /// The contract values of the last exchange, in [`contract_names`] order.
    pub contract: Vec<i32>,
    /// The measured signals of the last exchange, in [`Coupled::measured_names`] order.
    pub measured: Vec<f64>,
    /// The torque of the last exchange.
    pub tau: [f64; 6],
}

impl Coupled {
    /// Loads both FMUs and initializes them (experiment from `t0` to
    /// `t_end`, the given parameters); the controller's initialization sees
    /// the plant's initial outputs as its inputs (they fix the task's start).
    pub fn start(
        plant: &Path,
        controller: &Path,
        span: (f64, f64),
        plant_params: &[(String, f64)],
        controller_params: &[(String, f64)],
    ) -> Result<Self, CosimError> {
        Self::start_in_order(
            plant,
            controller,
            span,
            plant_params,
            controller_params,
            false,
        )
    }

    /// Like [`Coupled::start`]; with `controller_first` the controller
    /// leaves initialization before its inputs are set (they are set by the
    /// first [`Coupled::exchange`]), as a master that initializes the FMUs in
    /// another order would do.
    pub fn start_in_order(
        plant: &Path,
        controller: &Path,
        (t0, t_end): (f64, f64),
        plant_params: &[(String, f64)],
        controller_params: &[(String, f64)],
        controller_first: bool,
    ) -> Result<Self, CosimError> {
        let p = Slave::load(plant, "plant")?;
        let c = Slave::load(controller, "controller")?;
        let measured = Self::measured_names();
        let tau = vector_names("tau", 6);
        let ints = contract_names();
        let mut lp = Coupled {
            p_int: p.integer_vrs(&ints)?,
            c_int: c.integer_vrs(&ints)?,
            contract: vec![0; ints.len()],
            p_meas: p.real_vrs(&measured)?,
            c_meas: c.real_vrs(&measured)?,
            p_tau: p.real_vrs(&tau)?,
            c_tau: c.real_vrs(&tau)?,
            measured: vec![0.0; measured.len()],
            tau: [0.0; 6],
            plant: p,
            ctrl: c,
        };
        lp.plant.initialize(t0, t_end, plant_params)?;
        lp.plant.exit_initialization()?;
        lp.ctrl.initialize(t0, t_end, controller_params)?;
        if !controller_first {
            lp.plant.get_reals(&lp.p_meas, &mut lp.measured)?;
            lp.ctrl.set_reals(&lp.c_meas, &lp.measured)?;
            lp.plant.get_integers(&lp.p_int, &mut lp.contract)?;
            lp.ctrl.set_integers(&lp.c_int, &lp.contract)?;
        }
        lp.ctrl.exit_initialization()?;
        Ok(lp)
    }

    /// Names of the signals the controller measures ([`MEASURED`]).
    pub fn measured_names() -> Vec<String> {
        MEASURED
            .iter()
            .flat_map(|(n, k)| vector_names(n, *k))
            .collect()
    }

    /// Items 1-4 at the current point: plant outputs to the controller,
    /// the controller's `tau` to the plant.
    pub fn exchange(&mut self) -> Result<(), CosimError> {
        self.plant.get_reals(&self.p_meas, &mut self.measured)?;
        self.ctrl.set_reals(&self.c_meas, &self.measured)?;
        self.plant.get_integers(&self.p_int, &mut self.contract)?;
        self.ctrl.set_integers(&self.c_int, &self.contract)?;
        self.ctrl.get_reals(&self.c_tau, &mut self.tau)?;
        self.plant.set_reals(&self.p_tau, &self.tau)
    }

    /// Jacobi order: every output first (the plant's measured signals and
    /// contract, the controller's `tau`), then every input.
    pub fn exchange_jacobi(&mut self) -> Result<(), CosimError> {
        self.plant.get_reals(&self.p_meas, &mut self.measured)?;
        self.plant.get_integers(&self.p_int, &mut self.contract)?;
        self.ctrl.get_reals(&self.c_tau, &mut self.tau)?;
        self.ctrl.set_reals(&self.c_meas, &self.measured)?;
        self.ctrl.set_integers(&self.c_int, &self.contract)?;
        self.plant.set_reals(&self.p_tau, &self.tau)
    }

    /// [`Coupled::exchange`] or [`Coupled::exchange_jacobi`].
    pub fn exchange_in(&mut self, order: Order) -> Result<(), CosimError> {
        match order {
            Order::GaussSeidel => self.exchange(),
            Order::Jacobi => self.exchange_jacobi(),
        }
    }

    /// Item 5: `fmi2DoStep(t, h)` on the plant, then on the controller.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), CosimError> {
        self.plant.do_step(t, h)?;
        self.ctrl.do_step(t, h)
    }
}

/// Writes a result as CSV (header line of names).
pub fn write_csv(path: &Path, r: &LoopResult) -> Result<(), CosimError> {
    use std::io::Write;
    let io = |e: std::io::Error| crate::file::FileError::new("write", path, e);
    let f = std::fs::File::create(path).map_err(io)?;
    let mut w = std::io::BufWriter::new(f);
    writeln!(w, "{}", r.names.join(",")).map_err(io)?;
    for row in &r.rows {
        let line: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        writeln!(w, "{}", line.join(",")).map_err(io)?;
    }
    Ok(())
}
