//! Shared helpers of the FMI 3.0 C-ABI tests: loads the FMU binary of every
//! FMU of the registry (`spacerobot::fmus::registry()`) from its built FMI
//! 3.0 archive (`target/fmu/fmi3/<id>.fmu`, `binaries/x86_64-linux/<id>.so`),
//! resolves every FMI 3.0 function with `libloading` and wraps one instance
//! with a capturing logger. Where the library comes from, in this order:
//! `SPACEROBOT_FMU_SO=<path>`; the archive (extracted to
//! `target/abi3-tests/<id>-<pid>.so`); `target/release/libspacerobot.so`.
//!
//! The types are this test's own copy of `fmi3PlatformTypes.h` /
//! `fmi3FunctionTypes.h`. The FMI 3.0 log callback is not variadic, so it is
//! a plain `extern "C" fn`.
#![allow(
    dead_code,
    non_snake_case,
    non_camel_case_types,
    clippy::missing_safety_doc,
    clippy::type_complexity
)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use model_description::fmi3::{view, Type3, Variable3, View3};
use model_description::{Causality, ModelDescription, VarType};

pub type Instance = *mut c_void;
pub type FMUState = *mut c_void;
pub type VR = u32;
pub type Status = i32;
pub type CStrP = *const c_char;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

pub type LogFn = unsafe extern "C" fn(*mut c_void, Status, CStrP, CStrP);

/// One message of the log callback.
#[derive(Clone, Debug)]
pub struct LogLine {
    pub status: Status,
    pub category: String,
    pub message: String,
}

#[derive(Default)]
pub struct LogBox {
    pub lines: Mutex<Vec<LogLine>>,
}

unsafe fn text(p: CStrP) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

pub unsafe extern "C" fn logger(env: *mut c_void, status: Status, category: CStrP, message: CStrP) {
    let line = LogLine {
        status,
        category: text(category),
        message: text(message),
    };
    if let Some(b) = (env as *const LogBox).as_ref() {
        if let Ok(mut v) = b.lines.lock() {
            v.push(line);
        }
    }
}

macro_rules! fmi3_functions {
    ($($name:ident : $ty:ty;)*) => {
        /// Every exported FMI 3.0 function of one loaded library.
        #[derive(Clone, Copy)]
        pub struct Fns { $(pub $name: $ty,)* }
        /// The C names of [`Fns`].
        pub const FUNCTION_NAMES: &[&str] = &[$(stringify!($name),)*];
        impl Fns {
            unsafe fn load(lib: &libloading::Library) -> Result<Fns, String> {
                Ok(Fns { $($name: *lib
                    .get::<$ty>(concat!(stringify!($name), "\0").as_bytes())
                    .map_err(|e| format!("symbol {}: {e}", stringify!($name)))?,)* })
            }
        }
    };
}

type I = Instance;
type P<T> = *mut T;
type C<T> = *const T;

fmi3_functions! {
    fmi3GetVersion: unsafe extern "C" fn() -> CStrP;
    fmi3SetDebugLogging: unsafe extern "C" fn(I, bool, usize, C<CStrP>) -> Status;
    fmi3InstantiateModelExchange: unsafe extern "C" fn(CStrP, CStrP, CStrP, bool, bool, *mut c_void, Option<LogFn>) -> I;
    fmi3InstantiateCoSimulation: unsafe extern "C" fn(CStrP, CStrP, CStrP, bool, bool, bool, bool, C<VR>, usize, *mut c_void, Option<LogFn>, *const c_void) -> I;
    fmi3InstantiateScheduledExecution: unsafe extern "C" fn(CStrP, CStrP, CStrP, bool, bool, *mut c_void, Option<LogFn>, *const c_void, *const c_void, *const c_void) -> I;
    fmi3FreeInstance: unsafe extern "C" fn(I);
    fmi3EnterInitializationMode: unsafe extern "C" fn(I, bool, f64, f64, bool, f64) -> Status;
    fmi3ExitInitializationMode: unsafe extern "C" fn(I) -> Status;
    fmi3EnterEventMode: unsafe extern "C" fn(I) -> Status;
    fmi3Terminate: unsafe extern "C" fn(I) -> Status;
    fmi3Reset: unsafe extern "C" fn(I) -> Status;
    fmi3GetFloat32: unsafe extern "C" fn(I, C<VR>, usize, P<f32>, usize) -> Status;
    fmi3GetFloat64: unsafe extern "C" fn(I, C<VR>, usize, P<f64>, usize) -> Status;
    fmi3GetInt8: unsafe extern "C" fn(I, C<VR>, usize, P<i8>, usize) -> Status;
    fmi3GetUInt8: unsafe extern "C" fn(I, C<VR>, usize, P<u8>, usize) -> Status;
    fmi3GetInt16: unsafe extern "C" fn(I, C<VR>, usize, P<i16>, usize) -> Status;
    fmi3GetUInt16: unsafe extern "C" fn(I, C<VR>, usize, P<u16>, usize) -> Status;
    fmi3GetInt32: unsafe extern "C" fn(I, C<VR>, usize, P<i32>, usize) -> Status;
    fmi3GetUInt32: unsafe extern "C" fn(I, C<VR>, usize, P<u32>, usize) -> Status;
    fmi3GetInt64: unsafe extern "C" fn(I, C<VR>, usize, P<i64>, usize) -> Status;
    fmi3GetUInt64: unsafe extern "C" fn(I, C<VR>, usize, P<u64>, usize) -> Status;
    fmi3GetBoolean: unsafe extern "C" fn(I, C<VR>, usize, P<u8>, usize) -> Status;
    fmi3GetString: unsafe extern "C" fn(I, C<VR>, usize, P<CStrP>, usize) -> Status;
    fmi3GetBinary: unsafe extern "C" fn(I, C<VR>, usize, P<usize>, P<C<u8>>, usize) -> Status;
    fmi3GetClock: unsafe extern "C" fn(I, C<VR>, usize, P<u8>) -> Status;
    fmi3SetFloat32: unsafe extern "C" fn(I, C<VR>, usize, C<f32>, usize) -> Status;
    fmi3SetFloat64: unsafe extern "C" fn(I, C<VR>, usize, C<f64>, usize) -> Status;
    fmi3SetInt8: unsafe extern "C" fn(I, C<VR>, usize, C<i8>, usize) -> Status;
    fmi3SetUInt8: unsafe extern "C" fn(I, C<VR>, usize, C<u8>, usize) -> Status;
    fmi3SetInt16: unsafe extern "C" fn(I, C<VR>, usize, C<i16>, usize) -> Status;
    fmi3SetUInt16: unsafe extern "C" fn(I, C<VR>, usize, C<u16>, usize) -> Status;
    fmi3SetInt32: unsafe extern "C" fn(I, C<VR>, usize, C<i32>, usize) -> Status;
    fmi3SetUInt32: unsafe extern "C" fn(I, C<VR>, usize, C<u32>, usize) -> Status;
    fmi3SetInt64: unsafe extern "C" fn(I, C<VR>, usize, C<i64>, usize) -> Status;
    fmi3SetUInt64: unsafe extern "C" fn(I, C<VR>, usize, C<u64>, usize) -> Status;
    fmi3SetBoolean: unsafe extern "C" fn(I, C<VR>, usize, C<u8>, usize) -> Status;
    fmi3SetString: unsafe extern "C" fn(I, C<VR>, usize, C<CStrP>, usize) -> Status;
    fmi3SetBinary: unsafe extern "C" fn(I, C<VR>, usize, C<usize>, C<C<u8>>, usize) -> Status;
    fmi3SetClock: unsafe extern "C" fn(I, C<VR>, usize, C<u8>) -> Status;
    fmi3GetNumberOfVariableDependencies: unsafe extern "C" fn(I, VR, P<usize>) -> Status;
    fmi3GetVariableDependencies: unsafe extern "C" fn(I, VR, P<usize>, P<VR>, P<usize>, P<i32>, usize) -> Status;
    fmi3GetFMUState: unsafe extern "C" fn(I, P<FMUState>) -> Status;
    fmi3SetFMUState: unsafe extern "C" fn(I, FMUState) -> Status;
    fmi3FreeFMUState: unsafe extern "C" fn(I, P<FMUState>) -> Status;
    fmi3SerializedFMUStateSize: unsafe extern "C" fn(I, FMUState, P<usize>) -> Status;
    fmi3SerializeFMUState: unsafe extern "C" fn(I, FMUState, P<u8>, usize) -> Status;
    fmi3DeserializeFMUState: unsafe extern "C" fn(I, C<u8>, usize, P<FMUState>) -> Status;
    fmi3GetDirectionalDerivative: unsafe extern "C" fn(I, C<VR>, usize, C<VR>, usize, C<f64>, usize, P<f64>, usize) -> Status;
    fmi3GetAdjointDerivative: unsafe extern "C" fn(I, C<VR>, usize, C<VR>, usize, C<f64>, usize, P<f64>, usize) -> Status;
    fmi3EnterConfigurationMode: unsafe extern "C" fn(I) -> Status;
    fmi3ExitConfigurationMode: unsafe extern "C" fn(I) -> Status;
    fmi3GetIntervalDecimal: unsafe extern "C" fn(I, C<VR>, usize, P<f64>, P<i32>) -> Status;
    fmi3GetIntervalFraction: unsafe extern "C" fn(I, C<VR>, usize, P<u64>, P<u64>, P<i32>) -> Status;
    fmi3GetShiftDecimal: unsafe extern "C" fn(I, C<VR>, usize, P<f64>) -> Status;
    fmi3GetShiftFraction: unsafe extern "C" fn(I, C<VR>, usize, P<u64>, P<u64>) -> Status;
    fmi3SetIntervalDecimal: unsafe extern "C" fn(I, C<VR>, usize, C<f64>) -> Status;
    fmi3SetIntervalFraction: unsafe extern "C" fn(I, C<VR>, usize, C<u64>, C<u64>) -> Status;
    fmi3SetShiftDecimal: unsafe extern "C" fn(I, C<VR>, usize, C<f64>) -> Status;
    fmi3SetShiftFraction: unsafe extern "C" fn(I, C<VR>, usize, C<u64>, C<u64>) -> Status;
    fmi3EvaluateDiscreteStates: unsafe extern "C" fn(I) -> Status;
    fmi3UpdateDiscreteStates: unsafe extern "C" fn(I, P<bool>, P<bool>, P<bool>, P<bool>, P<bool>, P<f64>) -> Status;
    fmi3EnterContinuousTimeMode: unsafe extern "C" fn(I) -> Status;
    fmi3CompletedIntegratorStep: unsafe extern "C" fn(I, bool, P<bool>, P<bool>) -> Status;
    fmi3SetTime: unsafe extern "C" fn(I, f64) -> Status;
    fmi3SetContinuousStates: unsafe extern "C" fn(I, C<f64>, usize) -> Status;
    fmi3GetContinuousStateDerivatives: unsafe extern "C" fn(I, P<f64>, usize) -> Status;
    fmi3GetEventIndicators: unsafe extern "C" fn(I, P<f64>, usize) -> Status;
    fmi3GetContinuousStates: unsafe extern "C" fn(I, P<f64>, usize) -> Status;
    fmi3GetNominalsOfContinuousStates: unsafe extern "C" fn(I, P<f64>, usize) -> Status;
    fmi3GetNumberOfEventIndicators: unsafe extern "C" fn(I, P<usize>) -> Status;
    fmi3GetNumberOfContinuousStates: unsafe extern "C" fn(I, P<usize>) -> Status;
    fmi3EnterStepMode: unsafe extern "C" fn(I) -> Status;
    fmi3GetOutputDerivatives: unsafe extern "C" fn(I, C<VR>, usize, C<i32>, P<f64>, usize) -> Status;
    fmi3DoStep: unsafe extern "C" fn(I, f64, f64, bool, P<bool>, P<bool>, P<bool>, P<f64>) -> Status;
    fmi3ActivateModelPartition: unsafe extern "C" fn(I, VR, f64) -> Status;
}

pub struct Lib {
    pub path: PathBuf,
    pub fns: Fns,
    _lib: libloading::Library,
}

/// One FMU of the registry with its loaded binary and FMI 3.0 view.
pub struct Fmu {
    pub id: String,
    pub token: String,
    pub desc: &'static ModelDescription,
    pub view: View3,
    pub lib: Arc<Lib>,
}

// Also loaded by tests/abi/mod.rs; a target using both (examples/valgrind_cycles.rs) has two copies.
#[allow(clippy::duplicate_mod)]
#[path = "../abi/archive.rs"]
mod archive;
use archive::target_dir;

fn extract_so(fmu: &Path, id: &str) -> Result<PathBuf, String> {
    archive::extract_so(fmu, "x86_64-linux", "abi3-tests", id)
}

/// Path of the binary for FMU `id` (module documentation).
pub fn so_path(id: &str) -> PathBuf {
    if let Some(p) = std::env::var_os("SPACEROBOT_FMU_SO") {
        return PathBuf::from(p);
    }
    let fmu = target_dir().join("fmu/fmi3").join(format!("{id}.fmu"));
    if fmu.exists() {
        return extract_so(&fmu, id).unwrap_or_else(|e| panic!("{e}"));
    }
    let p = target_dir().join("release/libspacerobot.so");
    assert!(
        p.exists(),
        "neither {} nor {} exists; run `cargo run --release -p fmu-build -- build` first",
        fmu.display(),
        p.display()
    );
    eprintln!("note: {} not found, testing {}", fmu.display(), p.display());
    p
}

fn load(path: &Path) -> Arc<Lib> {
    // SAFETY: our own FMU binary.
    let lib = unsafe { libloading::Library::new(path) }
        .unwrap_or_else(|e| panic!("cannot dlopen {}: {e}", path.display()));
    let fns = unsafe { Fns::load(&lib) }
        .unwrap_or_else(|e| panic!("{}: missing FMI 3.0 function: {e}", path.display()));
    Arc::new(Lib {
        path: path.to_path_buf(),
        fns,
        _lib: lib,
    })
}

/// Every FMU of the registry, each with its loaded FMI 3.0 binary.
pub fn fmus() -> &'static [Fmu] {
    static FMUS: OnceLock<Vec<Fmu>> = OnceLock::new();
    FMUS.get_or_init(|| {
        spacerobot::fmus::registry()
            .iter()
            .map(|e| {
                let desc = (e.description)();
                let id = desc.co_simulation.model_identifier.clone();
                let path = so_path(&id);
                let lib = load(&path);
                if path.starts_with(target_dir().join("abi3-tests")) {
                    let _ = std::fs::remove_file(&path);
                }
                Fmu {
                    token: model_description::writer::instantiation_token(desc),
                    view: view(desc).expect("FMI 3.0 view"),
                    id,
                    desc,
                    lib,
                }
            })
            .collect()
    })
}

impl Fmu {
    pub fn fns(&self) -> &Fns {
        &self.lib.fns
    }
    pub fn var(&self, name: &str) -> &Variable3 {
        self.view
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{}: no FMI 3.0 variable {name}", self.id))
    }
    pub fn causality(&self, v: &Variable3) -> Causality {
        v.first(self.desc).causality
    }
    pub fn select(&self, f: impl Fn(&Variable3, Causality) -> bool) -> Vec<&Variable3> {
        self.view
            .variables
            .iter()
            .filter(|v| f(v, self.causality(v)))
            .collect()
    }
    /// The Float64 outputs: (value references, number of values).
    pub fn float_outputs(&self) -> (Vec<VR>, usize) {
        let vs = self.select(|v, c| c == Causality::Output && v.var_type == Type3::Float64);
        (
            vs.iter().map(|v| v.value_reference).collect(),
            vs.iter().map(|v| v.len()).sum(),
        )
    }
    pub fn instantiate(&self, name: &str) -> Inst<'_> {
        self.try_instantiate(name, self.token.as_str(), false)
            .unwrap_or_else(|l| panic!("{}: fmi3InstantiateCoSimulation failed: {l:?}", self.id))
    }
    pub fn try_instantiate(
        &self,
        name: &str,
        token: &str,
        event_mode: bool,
    ) -> Result<Inst<'_>, Vec<LogLine>> {
        // SAFETY: valid C strings and a logger environment that outlives the
        // instance (it is kept in it).
        self.create(name, token, |n, t, env| unsafe {
            (self.fns().fmi3InstantiateCoSimulation)(
                n,
                t,
                c"file:///nonexistent/resources/".as_ptr(),
                false,
                true,
                event_mode,
                false,
                std::ptr::null(),
                0,
                env,
                Some(logger),
                std::ptr::null(),
            )
        })
    }
    /// An instance that `instantiate` creates from the instance name, the
    /// token and the logger environment (a [`LogBox`] kept in the instance);
    /// the log if it gives NULL.
    fn create(
        &self,
        name: &str,
        token: &str,
        instantiate: impl FnOnce(CStrP, CStrP, *mut c_void) -> Instance,
    ) -> Result<Inst<'_>, Vec<LogLine>> {
        let log = Box::new(LogBox::default());
        let n = CString::new(name).unwrap();
        let t = CString::new(token).unwrap();
        let c = instantiate(
            n.as_ptr(),
            t.as_ptr(),
            &*log as *const LogBox as *mut c_void,
        );
        if c.is_null() {
            return Err(log.lines.lock().unwrap().clone());
        }
        Ok(Inst {
            fmu: self,
            c,
            log,
            t: 0.0,
        })
    }
    /// The number of continuous states (19 for the plant, none for the controller).
    pub fn nx(&self) -> usize {
        self.desc.model_structure.derivatives.len()
    }
    /// An instance of `fmi3InstantiateModelExchange`.
    pub fn instantiate_me(&self, name: &str) -> Inst<'_> {
        // SAFETY: valid C strings and a logger environment that outlives the
        // instance (it is kept in it).
        self.create(name, &self.token, |n, t, env| unsafe {
            (self.fns().fmi3InstantiateModelExchange)(
                n,
                t,
                c"file:///nonexistent/resources/".as_ptr(),
                false,
                true,
                env,
                Some(logger),
            )
        })
        .unwrap_or_else(|l| panic!("{}: fmi3InstantiateModelExchange failed: {l:?}", self.id))
    }
    /// A Model Exchange instance in event mode after fmi3ExitInitializationMode
    /// at `start`, every Float64 input set (to its start values).
    pub fn me_event_mode(&self, name: &str, start: f64) -> Inst<'_> {
        let mut i = self.instantiate_me(name);
        i.ok(i.enter_init(start), "fmi3EnterInitializationMode");
        i.set_inputs();
        i.ok(i.exit_init(), "fmi3ExitInitializationMode");
        i.t = start;
        i
    }
    /// As [`Fmu::me_event_mode`] at 0, then one event iteration and
    /// continuous-time mode.
    pub fn me_continuous(&self, name: &str) -> Inst<'_> {
        let i = self.me_event_mode(name, 0.0);
        let (s, flags, _) = i.update_discrete_states();
        i.ok(s, "fmi3UpdateDiscreteStates");
        assert_eq!(flags, [false; 4], "{}", self.id);
        i.ok(i.enter_ct(), "fmi3EnterContinuousTimeMode");
        i
    }
    /// In step mode at t = 0, every Float64 input set (to its start values).
    pub fn running(&self, name: &str) -> Inst<'_> {
        let mut i = self.instantiate(name);
        i.ok(i.enter_init(0.0), "fmi3EnterInitializationMode");
        i.set_inputs();
        i.ok(i.exit_init(), "fmi3ExitInitializationMode");
        i.t = 0.0;
        i
    }
}

/// One instance through the C ABI; freed on drop.
pub struct Inst<'a> {
    pub fmu: &'a Fmu,
    pub c: Instance,
    pub log: Box<LogBox>,
    pub t: f64,
}

// SAFETY: FMI 3.0 allows instances on different threads; one instance is
// used by one thread at a time.
unsafe impl Send for Inst<'_> {}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            unsafe { (self.fmu.fns().fmi3FreeInstance)(self.c) };
            self.c = std::ptr::null_mut();
        }
    }
}

impl Inst<'_> {
    pub fn f(&self) -> &Fns {
        self.fmu.fns()
    }
    pub fn ok(&self, s: Status, what: &str) {
        assert!(
            s == OK,
            "{}: {what} returned {s}: {:?}",
            self.fmu.id,
            self.lines()
        );
    }
    /// `s` is OK or a warning (the random inputs of the determinism tests
    /// are no physical state: the controller's prediction may fail there).
    pub fn ok_or_warning(&self, s: Status, what: &str) {
        assert!(
            s == OK || s == WARNING,
            "{}: {what} returned {s}: {:?}",
            self.fmu.id,
            self.lines()
        );
    }
    pub fn lines(&self) -> Vec<LogLine> {
        self.log.lines.lock().unwrap().clone()
    }
    pub fn clear_log(&self) {
        self.log.lines.lock().unwrap().clear();
    }
    pub fn errors(&self) -> Vec<String> {
        self.lines()
            .into_iter()
            .filter(|l| l.status == ERROR)
            .map(|l| l.message)
            .collect()
    }
    pub fn last_error(&self) -> String {
        self.errors().pop().unwrap_or_default()
    }
    /// Sets every Float64 input to its start values, as a master that
    /// passes values before it reads outputs (the controller warns about
    /// measured inputs never set).
    pub fn set_inputs(&self) {
        let inputs = self
            .fmu
            .select(|v, c| c == Causality::Input && v.var_type == Type3::Float64);
        for v in inputs {
            let start: Vec<f64> = v
                .elements
                .iter()
                .map(|&e| match self.fmu.desc.variables[e].var_type {
                    VarType::Real { start, .. } => start.unwrap_or(0.0),
                    _ => 0.0,
                })
                .collect();
            self.ok(self.set_f64(&[v.value_reference], &start), "set inputs");
        }
    }
    pub fn enter_init(&self, start: f64) -> Status {
        unsafe { (self.f().fmi3EnterInitializationMode)(self.c, false, 0.0, start, false, 0.0) }
    }
    pub fn exit_init(&self) -> Status {
        unsafe { (self.f().fmi3ExitInitializationMode)(self.c) }
    }
    pub fn terminate(&self) -> Status {
        unsafe { (self.f().fmi3Terminate)(self.c) }
    }
    pub fn reset(&mut self) -> Status {
        self.t = 0.0;
        unsafe { (self.f().fmi3Reset)(self.c) }
    }
    /// `fmi3DoStep` at `t` over `h`: status, the three flags, lastSuccessfulTime.
    pub fn do_step_at(&self, t: f64, h: f64) -> (Status, [bool; 3], f64) {
        let (mut a, mut b, mut e, mut last) = (true, true, true, f64::NAN);
        let s = unsafe {
            (self.f().fmi3DoStep)(self.c, t, h, false, &mut a, &mut b, &mut e, &mut last)
        };
        (s, [a, b, e], last)
    }
    /// A step from the expected communication point; checks the outputs of a successful step.
    pub fn step(&mut self, h: f64) -> Status {
        let (s, flags, last) = self.do_step_at(self.t, h);
        if s == OK || s == WARNING {
            assert_eq!(flags, [false; 3], "{}", self.fmu.id);
            assert_eq!(last.to_bits(), (self.t + h).to_bits(), "{}", self.fmu.id);
            self.t += h;
        }
        s
    }
    pub fn get_f64(&self, vrs: &[VR], n: usize) -> (Status, Vec<f64>) {
        let mut v = vec![f64::NAN; n];
        let s = unsafe {
            (self.f().fmi3GetFloat64)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n)
        };
        (s, v)
    }
    pub fn set_f64(&self, vrs: &[VR], v: &[f64]) -> Status {
        unsafe { (self.f().fmi3SetFloat64)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    }
    pub fn get_i32(&self, vrs: &[VR], n: usize) -> (Status, Vec<i32>) {
        let mut v = vec![i32::MIN; n];
        let s =
            unsafe { (self.f().fmi3GetInt32)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) };
        (s, v)
    }
    pub fn set_i32(&self, vrs: &[VR], v: &[i32]) -> Status {
        unsafe { (self.f().fmi3SetInt32)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    }
    pub fn get_i64(&self, vrs: &[VR], n: usize) -> (Status, Vec<i64>) {
        let mut v = vec![i64::MIN; n];
        let s =
            unsafe { (self.f().fmi3GetInt64)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) };
        (s, v)
    }
    pub fn set_i64(&self, vrs: &[VR], v: &[i64]) -> Status {
        unsafe { (self.f().fmi3SetInt64)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    }
    pub fn get_bool(&self, vrs: &[VR], n: usize) -> (Status, Vec<u8>) {
        let mut v = vec![7u8; n];
        let s = unsafe {
            (self.f().fmi3GetBoolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n)
        };
        (s, v)
    }
    pub fn set_bool(&self, vrs: &[VR], v: &[u8]) -> Status {
        unsafe { (self.f().fmi3SetBoolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    }
    /// Every Float64 output, as bits.
    pub fn output_bits(&self) -> Vec<u64> {
        let (vrs, n) = self.fmu.float_outputs();
        let (s, v) = self.get_f64(&vrs, n);
        self.ok(s, "fmi3GetFloat64 of the outputs");
        v.into_iter().map(f64::to_bits).collect()
    }
    pub fn get_state(&self) -> (Status, FMUState) {
        let mut st = std::ptr::null_mut();
        let s = unsafe { (self.f().fmi3GetFMUState)(self.c, &mut st) };
        (s, st)
    }
    pub fn set_state(&self, st: FMUState) -> Status {
        unsafe { (self.f().fmi3SetFMUState)(self.c, st) }
    }
    pub fn free_state(&self, st: &mut FMUState) -> Status {
        unsafe { (self.f().fmi3FreeFMUState)(self.c, st) }
    }
    pub fn serialize(&self, st: FMUState) -> (Status, Vec<u8>) {
        let mut n = 0;
        let s = unsafe { (self.f().fmi3SerializedFMUStateSize)(self.c, st, &mut n) };
        if s != OK {
            return (s, vec![]);
        }
        let mut buf = vec![0u8; n];
        let s = unsafe { (self.f().fmi3SerializeFMUState)(self.c, st, buf.as_mut_ptr(), n) };
        (s, buf)
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (Status, FMUState) {
        let mut st = std::ptr::null_mut();
        let s = unsafe {
            (self.f().fmi3DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), &mut st)
        };
        (s, st)
    }
}

/// The Model Exchange calls (the lengths those of the FMU).
impl Inst<'_> {
    pub fn enter_event(&self) -> Status {
        // SAFETY: a live instance of the loaded library.
        unsafe { (self.f().fmi3EnterEventMode)(self.c) }
    }
    pub fn enter_ct(&self) -> Status {
        // SAFETY: a live instance of the loaded library.
        unsafe { (self.f().fmi3EnterContinuousTimeMode)(self.c) }
    }
    pub fn set_time(&self, t: f64) -> Status {
        // SAFETY: a live instance of the loaded library.
        unsafe { (self.f().fmi3SetTime)(self.c, t) }
    }
    /// `fmi3UpdateDiscreteStates`: status, (discreteStatesNeedUpdate,
    /// terminateSimulation, nominalsOfContinuousStatesChanged,
    /// valuesOfContinuousStatesChanged), nextEventTime if defined.
    pub fn update_discrete_states(&self) -> (Status, [bool; 4], Option<f64>) {
        let mut b = [true; 5];
        let mut next = f64::NAN;
        let [b0, b1, b2, b3, b4] = &mut b;
        // SAFETY: a live instance; every output points to a local.
        let s =
            unsafe { (self.f().fmi3UpdateDiscreteStates)(self.c, b0, b1, b2, b3, b4, &mut next) };
        (s, [b[0], b[1], b[2], b[3]], b[4].then_some(next))
    }
    /// `fmi3CompletedIntegratorStep`: status, enterEventMode, terminateSimulation.
    pub fn completed(&self) -> (Status, bool, bool) {
        let (mut e, mut t) = (true, true);
        // SAFETY: a live instance; the outputs point to locals.
        let s = unsafe { (self.f().fmi3CompletedIntegratorStep)(self.c, true, &mut e, &mut t) };
        (s, e, t)
    }
    pub fn states(&self) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; self.fmu.nx()];
        // SAFETY: a live instance; `x` has the length passed.
        let s = unsafe { (self.f().fmi3GetContinuousStates)(self.c, x.as_mut_ptr(), x.len()) };
        (s, x)
    }
    pub fn set_states(&self, x: &[f64]) -> Status {
        // SAFETY: a live instance; `x` has the length passed.
        unsafe { (self.f().fmi3SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
    }
    pub fn derivatives(&self) -> (Status, Vec<f64>) {
        let mut d = vec![f64::NAN; self.fmu.nx()];
        // SAFETY: a live instance; `d` has the length passed.
        let s = unsafe {
            (self.f().fmi3GetContinuousStateDerivatives)(self.c, d.as_mut_ptr(), d.len())
        };
        (s, d)
    }
    /// `n` explicit-Euler steps of `h` from `self.t` by the test as host
    /// (in continuous-time mode), `inputs(step)` set before each step; the
    /// states after each step.
    pub fn euler(
        &mut self,
        h: f64,
        n: usize,
        inputs: impl Fn(usize) -> (Vec<VR>, Vec<f64>),
    ) -> Vec<Vec<f64>> {
        let (s, mut x) = self.states();
        self.ok(s, "fmi3GetContinuousStates");
        let t0 = self.t;
        (0..n)
            .map(|k| {
                let (vrs, v) = inputs(k);
                self.ok(self.set_f64(&vrs, &v), "fmi3SetFloat64(inputs)");
                let (s, dx) = self.derivatives();
                self.ok(s, "fmi3GetContinuousStateDerivatives");
                for (xi, di) in x.iter_mut().zip(&dx) {
                    *xi += h * di;
                }
                self.t = t0 + (k + 1) as f64 * h;
                self.ok(self.set_time(self.t), "fmi3SetTime");
                self.ok(self.set_states(&x), "fmi3SetContinuousStates");
                let (s, enter, terminate) = self.completed();
                self.ok(s, "fmi3CompletedIntegratorStep");
                assert_eq!((enter, terminate), (false, false), "{}", self.fmu.id);
                x.clone()
            })
            .collect()
    }
    pub fn nominals(&self) -> (Status, Vec<f64>) {
        let mut n = vec![f64::NAN; self.fmu.nx()];
        // SAFETY: a live instance; `n` has the length passed.
        let s = unsafe {
            (self.f().fmi3GetNominalsOfContinuousStates)(self.c, n.as_mut_ptr(), n.len())
        };
        (s, n)
    }
}

pub mod matrix;

/// The end of every error message of an instance.
pub const ERROR_STATE_NEXT3: &str = "the instance is now in the error state; go on with fmi3SetFMUState (a state saved earlier), fmi3Reset, or fmi3FreeInstance";

// Also loaded by tests/abi/mod.rs; a target using both (examples/valgrind_cycles.rs) has two copies.
#[allow(clippy::duplicate_mod)]
#[path = "../abi/state_bytes.rs"]
mod state_bytes;
#[allow(unused_imports)]
pub use state_bytes::ms::{
    CONTINUOUS_TIME_MODE, ERROR as ERROR_STATE, EVENT_MODE, INITIALIZATION_MODE, INSTANTIATED,
    NAMES as STATE_NAMES, STEP_COMPLETE, STEP_FAILED, TERMINATED,
};
#[allow(unused_imports)]
pub use state_bytes::{machine_state_offset, with_machine_state};

impl Inst<'_> {
    /// The whole serialized FMU state now.
    pub fn snapshot(&self) -> Vec<u8> {
        let (s, mut st) = self.get_state();
        self.ok(s, "fmi3GetFMUState");
        let (s, bytes) = self.serialize(st);
        self.ok(s, "fmi3SerializeFMUState");
        self.ok(self.free_state(&mut st), "fmi3FreeFMUState");
        bytes
    }
    /// The machine state (read from a serialized FMU state; the log is left as it was).
    pub fn machine_state(&self) -> u8 {
        let n = self.lines().len();
        let b = self.snapshot();
        self.log.lines.lock().unwrap().truncate(n);
        b[machine_state_offset(&b)]
    }
    /// Puts the instance into `state` through a crafted FMU state.
    pub fn force_state(&self, state: u8) {
        let b = with_machine_state(&self.snapshot(), state);
        let (s, mut st) = self.deserialize(&b);
        self.ok(s, "fmi3DeserializeFMUState");
        self.ok(self.set_state(st), "fmi3SetFMUState");
        self.ok(self.free_state(&mut st), "fmi3FreeFMUState");
    }
}
