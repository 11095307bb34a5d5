//! Shared helpers of the C-ABI hardening tests: loads the shared library of
//! every FMU of the registry (`spacerobot::fmus::registry()`) from its built
//! `.fmu` (`target/fmu/<ModelIdentifier>.fmu`, `binaries/linux64/<id>.so`),
//! resolves every FMI 2.0 function with `libloading` and wraps one instance
//! with a capturing logger.
//!
//! Where the library comes from, in this order:
//! * `SPACEROBOT_FMU_SO=<path>`: this shared library for every FMU;
//! * `target/fmu/<id>.fmu` (or `$SPACEROBOT_FMU_DIR/<id>.fmu`): its binary,
//!   extracted to `target/abi-tests/<id>-<pid>.so` and loaded from there;
//! * a `libspacerobot.so` cargo built beside the test executable or in
//!   `target/release` (printed as a note: run `cargo run --release -p fmu-build -- build` to test the
//!   packaged binaries).
//!
//! The types below are this test's own copy of `fmi2TypesPlatform.h` /
//! `fmi2FunctionTypes.h`, written independently of `spacerobot::fmi::types`.
//!
//! ## The logger callback
//! `fmi2CallbackLogger` is C-variadic (`..., fmi2String message, ...)`) and
//! stable Rust cannot define a variadic function. [`logger`] is declared as a
//! non-variadic `extern "C" fn` with the five fixed arguments, like a plain
//! logger of any importer (fmpy's ctypes callback, a C `puts`). This is
//! ABI-correct on x86_64 System V (and AArch64 Linux/AAPCS64): the caller of
//! a variadic function passes the named integer/pointer arguments in rdi,
//! rsi, rdx, rcx, r8 (x0..x4), exactly as for a non-variadic callee, and only
//! adds `%al` = number of vector registers used, which a non-variadic callee
//! ignores. The layer's contract: `message` is the formatted text with `%`
//! written `%%` and `#` written `##` and no variadic argument follows.
//! [`logger`] keeps the argument as received ([`LogLine::raw`]) and the text
//! it stands for ([`LogLine::message`]); [`LogLine::format_ok`] says whether
//! the argument keeps the contract (no other `%` conversion, no single `#`).
#![allow(
    dead_code,
    non_snake_case,
    non_camel_case_types,
    clippy::missing_safety_doc
)]

#[cfg(not(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
)))]
compile_error!("the ABI tests' logger relies on the x86_64/AArch64 Linux calling convention");

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use model_description::{Causality, ModelDescription, ScalarVariable, VarType, Variability};

// ----- C types (own copy of the FMI 2.0 headers) ---------------------------

pub type fmi2Component = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2String = *const c_char;
/// `fmi2Status` received as a raw int so an out-of-range value is visible.
pub type RawStatus = c_int;

pub const OK: RawStatus = 0;
pub const WARNING: RawStatus = 1;
pub const DISCARD: RawStatus = 2;
pub const ERROR: RawStatus = 3;
pub const FATAL: RawStatus = 4;
pub const PENDING: RawStatus = 5;

pub fn status_name(s: RawStatus) -> String {
    match s {
        OK => "fmi2OK".into(),
        WARNING => "fmi2Warning".into(),
        DISCARD => "fmi2Discard".into(),
        ERROR => "fmi2Error".into(),
        FATAL => "fmi2Fatal".into(),
        PENDING => "fmi2Pending".into(),
        s => format!("invalid fmi2Status {s}"),
    }
}

/// `fmi2CoSimulation`.
pub const CO_SIMULATION: c_int = 1;
/// `fmi2ModelExchange`.
pub const MODEL_EXCHANGE: c_int = 0;
/// `fmi2StatusKind` values.
pub const DO_STEP_STATUS: c_int = 0;
pub const PENDING_STATUS: c_int = 1;
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
pub const TERMINATED: c_int = 3;

pub type LoggerFn =
    unsafe extern "C" fn(*mut c_void, fmi2String, RawStatus, fmi2String, fmi2String, ...);

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, RawStatus)>,
    pub component_environment: *mut c_void,
}

// ----- the logger ------------------------------------------------------------

/// One message the FMU sent to the logger callback.
#[derive(Clone, Debug)]
pub struct LogLine {
    pub instance: String,
    pub status: RawStatus,
    pub category: String,
    /// The text: [`LogLine::raw`] with `%%` read as `%` and `##` as `#`.
    pub message: String,
    /// The `message` argument as received.
    pub raw: String,
    /// [`LogLine::raw`] is a printf format without conversions (every `%`
    /// is part of a `%%`) and every `#` is part of a `##` (the layer's contract).
    pub format_ok: bool,
}

/// The text of a `message` argument under the layer's contract (`%%` -> `%`,
/// `##` -> `#`) and whether the argument keeps it.
pub fn unescape(raw: &str) -> (String, bool) {
    let mut out = String::with_capacity(raw.len());
    let mut ok = true;
    let mut chars = raw.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '%' || c == '#' {
            if chars.peek() == Some(&c) {
                chars.next();
            } else {
                ok = false;
            }
        }
        out.push(c);
    }
    (out, ok)
}

/// What the component environment points to: the captured lines.
#[derive(Default)]
pub struct LogBox {
    pub lines: Mutex<Vec<LogLine>>,
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// The logger callback; see the module documentation for why a non-variadic
/// definition is correct here.
pub unsafe extern "C" fn logger(
    env: *mut c_void,
    instance: fmi2String,
    status: RawStatus,
    category: fmi2String,
    message: fmi2String,
) {
    let raw = text(message);
    let (message, format_ok) = unescape(&raw);
    let line = LogLine {
        instance: text(instance),
        status,
        category: text(category),
        message,
        raw,
        format_ok,
    };
    if let Some(b) = (env as *const LogBox).as_ref() {
        if let Ok(mut v) = b.lines.lock() {
            v.push(line);
        }
    }
}

/// The callback as the C type (`transmute` of the non-variadic fn pointer
/// to the variadic pointer type; see the module documentation).
pub fn logger_fn() -> LoggerFn {
    let f: unsafe extern "C" fn(*mut c_void, fmi2String, RawStatus, fmi2String, fmi2String) =
        logger;
    // SAFETY: same calling convention for these argument classes (module doc).
    unsafe { std::mem::transmute(f) }
}

// ----- the library -------------------------------------------------------------

macro_rules! fmi_functions {
    ($(#[$doc:meta])* $fns:ident $names:ident; $($name:ident : $ty:ty;)*) => {
        $(#[$doc])*
        #[derive(Clone, Copy)]
        pub struct $fns { $(pub $name: $ty,)* }
        /// The C names of the struct's functions, in declaration order.
        pub const $names: &[&str] = &[$(stringify!($name),)*];
        impl $fns {
            unsafe fn load(lib: &libloading::Library) -> Result<$fns, String> {
                Ok($fns { $($name: *lib
                    .get::<$ty>(concat!(stringify!($name), "\0").as_bytes())
                    .map_err(|e| format!("symbol {}: {e}", stringify!($name)))?,)* })
            }
        }
    };
}

fmi_functions! {
    /// Every exported FMI 2.0 common and Co-Simulation function of one loaded library.
    Fns FUNCTION_NAMES;
    fmi2GetTypesPlatform: unsafe extern "C" fn() -> *const c_char;
    fmi2GetVersion: unsafe extern "C" fn() -> *const c_char;
    fmi2SetDebugLogging: unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> RawStatus;
    fmi2Instantiate: unsafe extern "C" fn(fmi2String, c_int, fmi2String, fmi2String, *const CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
    fmi2FreeInstance: unsafe extern "C" fn(fmi2Component);
    fmi2SetupExperiment: unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> RawStatus;
    fmi2EnterInitializationMode: unsafe extern "C" fn(fmi2Component) -> RawStatus;
    fmi2ExitInitializationMode: unsafe extern "C" fn(fmi2Component) -> RawStatus;
    fmi2Terminate: unsafe extern "C" fn(fmi2Component) -> RawStatus;
    fmi2Reset: unsafe extern "C" fn(fmi2Component) -> RawStatus;
    fmi2GetReal: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> RawStatus;
    fmi2GetInteger: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> RawStatus;
    fmi2GetBoolean: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> RawStatus;
    fmi2GetString: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> RawStatus;
    fmi2SetReal: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> RawStatus;
    fmi2SetInteger: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> RawStatus;
    fmi2SetBoolean: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> RawStatus;
    fmi2SetString: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> RawStatus;
    fmi2GetFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> RawStatus;
    fmi2SetFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> RawStatus;
    fmi2FreeFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> RawStatus;
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> RawStatus;
    fmi2SerializeFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut c_char, usize) -> RawStatus;
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(fmi2Component, *const c_char, usize, *mut fmi2FMUstate) -> RawStatus;
    fmi2GetDirectionalDerivative: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2ValueReference, usize, *const fmi2Real, *mut fmi2Real) -> RawStatus;
    fmi2SetRealInputDerivatives: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *const fmi2Real) -> RawStatus;
    fmi2GetRealOutputDerivatives: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *mut fmi2Real) -> RawStatus;
    fmi2DoStep: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> RawStatus;
    fmi2CancelStep: unsafe extern "C" fn(fmi2Component) -> RawStatus;
    fmi2GetStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut RawStatus) -> RawStatus;
    fmi2GetRealStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Real) -> RawStatus;
    fmi2GetIntegerStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Integer) -> RawStatus;
    fmi2GetBooleanStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Boolean) -> RawStatus;
    fmi2GetStringStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2String) -> RawStatus;
}

fmi_functions! {
    /// The FMI 2.0 Model Exchange functions of one loaded library.
    MeFns ME_FUNCTION_NAMES;
    fmi2EnterEventMode: unsafe extern "C" fn(fmi2Component) -> RawStatus;
    fmi2NewDiscreteStates: unsafe extern "C" fn(fmi2Component, *mut EventInfo) -> RawStatus;
    fmi2EnterContinuousTimeMode: unsafe extern "C" fn(fmi2Component) -> RawStatus;
    fmi2CompletedIntegratorStep: unsafe extern "C" fn(fmi2Component, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> RawStatus;
    fmi2SetTime: unsafe extern "C" fn(fmi2Component, fmi2Real) -> RawStatus;
    fmi2SetContinuousStates: unsafe extern "C" fn(fmi2Component, *const fmi2Real, usize) -> RawStatus;
    fmi2GetDerivatives: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> RawStatus;
    fmi2GetEventIndicators: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> RawStatus;
    fmi2GetContinuousStates: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> RawStatus;
    fmi2GetNominalsOfContinuousStates: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> RawStatus;
}

/// `fmi2EventInfo`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: fmi2Boolean,
    pub terminate_simulation: fmi2Boolean,
    pub nominals_of_continuous_states_changed: fmi2Boolean,
    pub values_of_continuous_states_changed: fmi2Boolean,
    pub next_event_time_defined: fmi2Boolean,
    pub next_event_time: fmi2Real,
}

/// A loaded FMU binary (kept loaded for the whole test process).
pub struct Lib {
    pub path: PathBuf,
    pub fns: Fns,
    pub me: MeFns,
    _lib: libloading::Library,
}

/// One FMU of the registry with its loaded binary.
pub struct Fmu {
    /// Model identifier (= model name).
    pub id: String,
    pub guid: String,
    pub desc: &'static ModelDescription,
    pub lib: Arc<Lib>,
}

#[path = "archive.rs"]
mod archive;
use archive::target_dir;

/// Extracts `binaries/linux64/<id>.so` of `fmu` into the target directory.
fn extract_so(fmu: &Path, id: &str) -> Result<PathBuf, String> {
    archive::extract_so(fmu, "linux64", "abi-tests", id)
}

/// The cdylib cargo built next to the running test executable.
fn sibling_cdylib() -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let mut dir = exe.parent()?;
    if dir.ends_with("deps") || dir.ends_with("examples") {
        dir = dir.parent()?;
    }
    [
        dir.join("libspacerobot.so"),
        target_dir().join("release/libspacerobot.so"),
    ]
    .into_iter()
    .find(|p| p.exists())
}

fn load(path: &Path) -> Arc<Lib> {
    // SAFETY: loading our own FMU binary; its initializers are Rust statics.
    let lib = unsafe { libloading::Library::new(path) }
        .unwrap_or_else(|e| panic!("cannot dlopen {}: {e}", path.display()));
    let fns = unsafe { Fns::load(&lib) }
        .unwrap_or_else(|e| panic!("{}: missing FMI function: {e}", path.display()));
    let me = unsafe { MeFns::load(&lib) }
        .unwrap_or_else(|e| panic!("{}: missing FMI function: {e}", path.display()));
    Arc::new(Lib {
        path: path.to_path_buf(),
        fns,
        me,
        _lib: lib,
    })
}

/// Path of the binary for FMU `id`, by the rules of the module documentation.
pub fn so_path(id: &str) -> PathBuf {
    if let Some(p) = std::env::var_os("SPACEROBOT_FMU_SO") {
        return PathBuf::from(p);
    }
    let dir = std::env::var_os("SPACEROBOT_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| target_dir().join("fmu"));
    let fmu = dir.join(format!("{id}.fmu"));
    if fmu.exists() {
        return extract_so(&fmu, id).unwrap_or_else(|e| panic!("{e}"));
    }
    let p = sibling_cdylib().unwrap_or_else(|| {
        panic!(
            "neither {} nor a libspacerobot.so beside the test executable exists; \
             run `cargo run --release -p fmu-build -- build` first",
            fmu.display()
        )
    });
    eprintln!(
        "note: {} not found, testing {} (run `cargo run --release -p fmu-build -- build` to test the packaged binary)",
        fmu.display(),
        p.display()
    );
    p
}

/// Every FMU of `spacerobot::fmus::registry()`, each with its loaded binary.
pub fn fmus() -> &'static [Fmu] {
    static FMUS: OnceLock<Vec<Fmu>> = OnceLock::new();
    FMUS.get_or_init(|| {
        let mut loaded: Vec<(PathBuf, Arc<Lib>)> = Vec::new();
        spacerobot::fmus::registry()
            .iter()
            .map(|e| {
                let desc = (e.description)();
                let id = desc.co_simulation.model_identifier.clone();
                let path = so_path(&id);
                let lib = match loaded.iter().find(|(p, _)| *p == path) {
                    Some((_, l)) => l.clone(),
                    None => {
                        let l = load(&path);
                        if path.starts_with(target_dir().join("abi-tests")) {
                            // loaded: the extracted copy is no longer needed
                            let _ = std::fs::remove_file(&path);
                        }
                        loaded.push((path, l.clone()));
                        l
                    }
                };
                Fmu {
                    id,
                    guid: desc.guid.clone(),
                    desc,
                    lib,
                }
            })
            .collect()
    })
}

// ----- variables -------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
}

pub fn ty(v: &ScalarVariable) -> Ty {
    match v.var_type {
        VarType::Real { .. } => Ty::Real,
        VarType::Integer { .. } | VarType::Enumeration { .. } => Ty::Integer,
        VarType::Boolean { .. } => Ty::Boolean,
    }
}

/// Start value as f64 (`None`: no start).
pub fn start(v: &ScalarVariable) -> Option<f64> {
    v.start_as_f64()
}

impl Fmu {
    pub fn fns(&self) -> &Fns {
        &self.lib.fns
    }
    pub fn vars(&self) -> &'static [ScalarVariable] {
        &self.desc.variables
    }
    pub fn var(&self, name: &str) -> Option<&'static ScalarVariable> {
        self.desc.variables.iter().find(|v| v.name == name)
    }
    pub fn vr(&self, name: &str) -> u32 {
        self.var(name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.id))
            .value_reference
    }
    pub fn select(
        &self,
        f: impl Fn(&ScalarVariable) -> bool,
    ) -> impl Iterator<Item = &'static ScalarVariable> {
        self.desc.variables.iter().filter(move |v| f(v))
    }
    /// Value references of every Real output.
    pub fn real_outputs(&self) -> Vec<u32> {
        self.select(|v| v.causality == Causality::Output && ty(v) == Ty::Real)
            .map(|v| v.value_reference)
            .collect()
    }
    /// Every Real variable's value reference (for full snapshots).
    pub fn all_reals(&self) -> Vec<u32> {
        self.select(|v| ty(v) == Ty::Real)
            .map(|v| v.value_reference)
            .collect()
    }
    pub fn inputs(&self) -> Vec<&'static ScalarVariable> {
        self.select(|v| v.causality == Causality::Input).collect()
    }
    pub fn parameters(&self) -> Vec<&'static ScalarVariable> {
        self.select(|v| {
            v.causality == Causality::Parameter && v.variability != Variability::Constant
        })
        .collect()
    }
    pub fn default_step(&self) -> f64 {
        1e-3
    }

    /// A new instance (logging on, every category), or panics.
    pub fn instantiate(&self, name: &str) -> Inst<'_> {
        self.try_instantiate(name, true)
            .unwrap_or_else(|logs| panic!("{}: fmi2Instantiate failed: {logs:?}", self.id))
    }

    /// A new instance, or the log lines of the failure.
    pub fn try_instantiate(&self, name: &str, logging_on: bool) -> Result<Inst<'_>, Vec<LogLine>> {
        self.try_instantiate_as(name, CO_SIMULATION, logging_on)
    }

    /// A new Model Exchange instance (logging on, every category), or panics.
    pub fn instantiate_me(&self, name: &str) -> Inst<'_> {
        self.try_instantiate_as(name, MODEL_EXCHANGE, true)
            .unwrap_or_else(|logs| panic!("{}: fmi2Instantiate (ME) failed: {logs:?}", self.id))
    }

    /// A new instance of the interface type `fmu_type`, or the log lines of the failure.
    pub fn try_instantiate_as(
        &self,
        name: &str,
        fmu_type: c_int,
        logging_on: bool,
    ) -> Result<Inst<'_>, Vec<LogLine>> {
        let log = Box::new(LogBox::default());
        let cb = Box::new(CallbackFunctions {
            logger: Some(logger_fn()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*log as *const LogBox as *mut c_void,
        });
        let cname = CString::new(name).unwrap();
        let guid = CString::new(self.guid.as_str()).unwrap();
        let res = CString::new("file:///nonexistent/resources").unwrap();
        // SAFETY: valid C strings and a callback struct that outlives the instance.
        let c = unsafe {
            (self.fns().fmi2Instantiate)(
                cname.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                res.as_ptr(),
                &*cb,
                0,
                logging_on as c_int,
            )
        };
        if c.is_null() {
            return Err(log.lines.lock().unwrap().clone());
        }
        Ok(Inst {
            fmu: self,
            c,
            log,
            _cb: cb,
            t: 0.0,
        })
    }

    /// Instantiated, initialized with `params` (name, value; Real, Integer
    /// or Boolean by the variable's type), in stepComplete at t = 0.
    pub fn initialized(&self, name: &str, params: &[(&str, f64)]) -> Inst<'_> {
        let mut i = self.instantiate(name);
        let s = i.setup(0.0);
        i.ok(s, "fmi2SetupExperiment");
        i.ok(i.enter_init(), "fmi2EnterInitializationMode");
        for (n, v) in params {
            let s = i.set_by_name(n, *v);
            i.ok(s, &format!("set {n} = {v}"));
        }
        i.ok(i.exit_init(), "fmi2ExitInitializationMode");
        i
    }
}

// ----- an instance -----------------------------------------------------------

/// One FMU instance through the C ABI; freed on drop.
pub struct Inst<'a> {
    pub fmu: &'a Fmu,
    pub c: fmi2Component,
    pub log: Box<LogBox>,
    _cb: Box<CallbackFunctions>,
    /// Expected next communication point (kept by [`Inst::step`]).
    pub t: f64,
}

// SAFETY: FMI 2.0 allows different instances in different threads; one
// instance is only used by one thread at a time (moved, not shared).
unsafe impl Send for Inst<'_> {}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        self.free();
    }
}

pub fn ok_status(s: RawStatus) -> bool {
    s == OK || s == WARNING
}

impl Inst<'_> {
    fn f(&self) -> &Fns {
        self.fmu.fns()
    }
    pub fn free(&mut self) {
        if !self.c.is_null() {
            unsafe { (self.f().fmi2FreeInstance)(self.c) };
            self.c = std::ptr::null_mut();
        }
    }
    /// Panics unless `s` is OK/Warning, with the log.
    pub fn ok(&self, s: RawStatus, what: &str) {
        assert!(
            ok_status(s),
            "{}: {what} returned {}; log: {:#?}",
            self.fmu.id,
            status_name(s),
            self.lines()
        );
    }
    pub fn lines(&self) -> Vec<LogLine> {
        self.log.lines.lock().unwrap().clone()
    }
    pub fn take_lines(&self) -> Vec<LogLine> {
        std::mem::take(&mut *self.log.lines.lock().unwrap())
    }
    pub fn clear_log(&self) {
        self.log.lines.lock().unwrap().clear();
    }
    /// Error-status lines (category logStatusError or status fmi2Error).
    pub fn error_lines(&self) -> Vec<LogLine> {
        self.lines()
            .into_iter()
            .filter(|l| l.status == ERROR || l.category == "logStatusError")
            .collect()
    }

    pub fn set_debug_logging(&self, on: bool, cats: &[&str]) -> RawStatus {
        let cs: Vec<CString> = cats.iter().map(|c| CString::new(*c).unwrap()).collect();
        let ps: Vec<fmi2String> = cs.iter().map(|c| c.as_ptr()).collect();
        unsafe { (self.f().fmi2SetDebugLogging)(self.c, on as c_int, ps.len(), ps.as_ptr()) }
    }
    pub fn setup(&mut self, start: f64) -> RawStatus {
        let s = unsafe { (self.f().fmi2SetupExperiment)(self.c, 0, 0.0, start, 0, 0.0) };
        if ok_status(s) {
            self.t = start;
        }
        s
    }
    pub fn enter_init(&self) -> RawStatus {
        unsafe { (self.f().fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit_init(&self) -> RawStatus {
        unsafe { (self.f().fmi2ExitInitializationMode)(self.c) }
    }
    pub fn terminate(&self) -> RawStatus {
        unsafe { (self.f().fmi2Terminate)(self.c) }
    }
    /// `fmi2Reset`, then `fmi2SetupExperiment` (start 0),
    /// `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`, each
    /// checked.
    pub fn reinitialize(&mut self) {
        let s = self.reset();
        self.ok(s, "fmi2Reset");
        let s = self.setup(0.0);
        self.ok(s, "fmi2SetupExperiment");
        self.ok(self.enter_init(), "fmi2EnterInitializationMode");
        self.ok(self.exit_init(), "fmi2ExitInitializationMode");
    }

    pub fn reset(&mut self) -> RawStatus {
        let s = unsafe { (self.f().fmi2Reset)(self.c) };
        if ok_status(s) {
            self.t = 0.0;
        }
        s
    }
    /// `fmi2NewDiscreteStates` of a Model Exchange instance, its event info
    /// (the flags start at 7, so a field the FMU does not write shows).
    pub fn new_discrete_states(&self) -> (RawStatus, EventInfo) {
        let mut info = EventInfo {
            new_discrete_states_needed: 7,
            next_event_time_defined: 7,
            ..Default::default()
        };
        // SAFETY: a live instance and an event info the call may write.
        let s = unsafe { (self.fmu.lib.me.fmi2NewDiscreteStates)(self.c, &mut info) };
        (s, info)
    }
    pub fn do_step_raw(&self, t: f64, h: f64) -> RawStatus {
        unsafe { (self.f().fmi2DoStep)(self.c, t, h, 1) }
    }
    /// `fmi2DoStep(self.t, h)`; advances `self.t` on success.
    pub fn step(&mut self, h: f64) -> RawStatus {
        let s = self.do_step_raw(self.t, h);
        if ok_status(s) {
            self.t += h;
        }
        s
    }
    pub fn get_reals(&self, vrs: &[u32]) -> (RawStatus, Vec<f64>) {
        let mut out = vec![f64::from_bits(0x7ff8_dead_beef_0000); vrs.len()];
        let s =
            unsafe { (self.f().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn get_integers(&self, vrs: &[u32]) -> (RawStatus, Vec<i32>) {
        let mut out = vec![0; vrs.len()];
        let s =
            unsafe { (self.f().fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn get_booleans(&self, vrs: &[u32]) -> (RawStatus, Vec<i32>) {
        let mut out = vec![0; vrs.len()];
        let s =
            unsafe { (self.f().fmi2GetBoolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn set_reals(&self, vrs: &[u32], v: &[f64]) -> RawStatus {
        assert_eq!(vrs.len(), v.len());
        unsafe { (self.f().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn set_integers(&self, vrs: &[u32], v: &[i32]) -> RawStatus {
        assert_eq!(vrs.len(), v.len());
        unsafe { (self.f().fmi2SetInteger)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn set_booleans(&self, vrs: &[u32], v: &[i32]) -> RawStatus {
        assert_eq!(vrs.len(), v.len());
        unsafe { (self.f().fmi2SetBoolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    /// Sets variable `var` to `value` with the setter of its type.
    pub fn set_var(&self, var: &ScalarVariable, value: f64) -> RawStatus {
        let vr = [var.value_reference];
        match ty(var) {
            Ty::Real => self.set_reals(&vr, &[value]),
            Ty::Integer => self.set_integers(&vr, &[value as i32]),
            Ty::Boolean => self.set_booleans(&vr, &[(value != 0.0) as i32]),
        }
    }
    pub fn set_by_name(&self, name: &str, value: f64) -> RawStatus {
        let var = self
            .fmu
            .var(name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.fmu.id));
        self.set_var(var, value)
    }
    /// Value of `var` as f64 (status, value).
    pub fn get_var(&self, var: &ScalarVariable) -> (RawStatus, f64) {
        let vr = [var.value_reference];
        match ty(var) {
            Ty::Real => {
                let (s, v) = self.get_reals(&vr);
                (s, v[0])
            }
            Ty::Integer => {
                let (s, v) = self.get_integers(&vr);
                (s, v[0] as f64)
            }
            Ty::Boolean => {
                let (s, v) = self.get_booleans(&vr);
                (s, v[0] as f64)
            }
        }
    }
    /// Every Real output (panics on a non-OK status).
    pub fn outputs(&self) -> Vec<f64> {
        let vrs = self.fmu.real_outputs();
        let (s, v) = self.get_reals(&vrs);
        self.ok(s, "fmi2GetReal(outputs)");
        v
    }
    /// Bits of every Real variable (for bit-identity comparisons).
    pub fn real_bits(&self) -> Vec<u64> {
        let vrs = self.fmu.all_reals();
        let (s, v) = self.get_reals(&vrs);
        self.ok(s, "fmi2GetReal(all)");
        v.into_iter().map(f64::to_bits).collect()
    }

    // ----- FMU states ---------------------------------------------------

    pub fn get_state(&self) -> (RawStatus, fmi2FMUstate) {
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { (self.f().fmi2GetFMUstate)(self.c, &mut st) };
        (s, st)
    }
    pub fn set_state(&self, st: fmi2FMUstate) -> RawStatus {
        unsafe { (self.f().fmi2SetFMUstate)(self.c, st) }
    }
    pub fn free_state(&self, st: &mut fmi2FMUstate) -> RawStatus {
        unsafe { (self.f().fmi2FreeFMUstate)(self.c, st) }
    }
    pub fn state_size(&self, st: fmi2FMUstate) -> (RawStatus, usize) {
        let mut n = 0usize;
        let s = unsafe { (self.f().fmi2SerializedFMUstateSize)(self.c, st, &mut n) };
        (s, n)
    }
    pub fn serialize_state(&self, st: fmi2FMUstate) -> (RawStatus, Vec<u8>) {
        let (s, n) = self.state_size(st);
        if !ok_status(s) {
            return (s, Vec::new());
        }
        let mut buf = vec![0u8; n];
        let s = unsafe {
            (self.f().fmi2SerializeFMUstate)(self.c, st, buf.as_mut_ptr() as *mut c_char, n)
        };
        (s, buf)
    }
    pub fn deserialize_state(&self, bytes: &[u8]) -> (RawStatus, fmi2FMUstate) {
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe {
            (self.f().fmi2DeSerializeFMUstate)(
                self.c,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                &mut st,
            )
        };
        (s, st)
    }
    /// Get + serialize + free: the instance's complete state as bytes
    /// (these calls are allowed in every state of an instance and change
    /// nothing).
    pub fn snapshot(&self) -> Vec<u8> {
        let (s, mut st) = self.get_state();
        self.ok(s, "fmi2GetFMUstate");
        let (s, bytes) = self.serialize_state(st);
        self.ok(s, "fmi2SerializeFMUstate");
        let s = self.free_state(&mut st);
        self.ok(s, "fmi2FreeFMUstate");
        assert!(
            st.is_null(),
            "fmi2FreeFMUstate did not set the pointer to NULL"
        );
        bytes
    }
    /// Machine state recorded in a fresh snapshot.
    pub fn machine_state(&self) -> u8 {
        machine_state_of(&self.snapshot())
    }
}

// ----- the serialized format (documented in fmi-layer/src/fmustate.rs) ------------

#[path = "state_bytes.rs"]
mod state_bytes;
pub use state_bytes::*;

pub mod matrix;

/// Runs `f` in a thread and panics if it has not finished after `secs`
/// (a hang is a failure, not a stuck test run).
pub fn with_timeout<T: Send + 'static>(
    secs: f64,
    what: &str,
    f: impl FnOnce() -> T + Send + 'static,
) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(std::time::Duration::from_secs_f64(secs)) {
        Ok(v) => v,
        Err(_) => panic!("{what}: did not finish within {secs} s (hang)"),
    }
}
