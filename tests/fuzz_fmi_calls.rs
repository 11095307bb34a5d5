//! Property-based fuzzing of random FMI call sequences with
//! random values, in-process through the library's exported C functions
//! (`spacerobot::fmi::abi`, the same code as the FMU binary) for every FMU of
//! the registry. Instances are created with `instantiate_with` and a Rust log
//! sink (no variadic callback needed).
//!
//! Invariants checked after every call:
//! * no panic escapes (an escaping panic would abort this process);
//! * no call returns fmi2Fatal or a value outside fmi2Status;
//! * a call that returns fmi2Error leaves the instance in the error state
//!   and logged an error line;
//! * a call that succeeds was allowed in the state before it (FMI 2.0
//!   section 4.2.4, this file's own copy of the relevant rows);
//! * whenever outputs may be read, they are finite.
//!
//! Bounded in `cargo test` (fixed seed, `FUZZ_CASES` cases, default 2000);
//! longer by hand: `FUZZ_CASES=100000 cargo test --release --test fuzz_fmi_calls -- --nocapture`
//! (`FUZZ_SEED` changes the seed).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use spacerobot::fmi::abi::*;
use spacerobot::fmi::types::{fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, Fmi2Status};
use spacerobot::fmi::{LogCategory, LogSink};
use std::ffi::{c_char, c_int, CString};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use model_description::{Causality, ModelDescription, VarType, Variability};

static CALLS: AtomicU64 = AtomicU64::new(0);
static STEPS_OK: AtomicU64 = AtomicU64::new(0);

#[derive(Clone, Debug)]
enum Op {
    SetReal(usize, f64),
    SetRealPair(usize, f64, usize, f64),
    SetInteger(usize, i32),
    SetBoolean(usize, i32),
    GetAll,
    Setup(f64, Option<f64>),
    Enter,
    Exit,
    Step(f64, f64),
    Terminate,
    Reset,
    /// fmi2Reset, fmi2EnterInitializationMode, fmi2ExitInitializationMode
    Restart,
    GetState,
    SetState(usize),
    FreeState(usize),
    RoundTrip(usize, Option<(usize, u8)>),
    Logging(bool, u8),
    Unsupported(u8),
    Status(u8, c_int),
}

fn special_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -2.0f64..2.0,
        1 => -1e3f64..1e3,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => prop::sample::select(vec![
            f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300, 5e-324, -5e-324,
            f64::MIN_POSITIVE, f64::MAX, f64::MIN, 1e6, -1e6, 1e-12,
        ]),
        1 => any::<f64>(),
    ]
}

fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => Just(1e-3),
        2 => 1e-6f64..1e-2,
        1 => prop::sample::select(vec![0.0, -1e-3, f64::NAN, f64::INFINITY, 1e-12, 5e-324, 1e6]),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        6 => (any::<usize>(), special_f64()).prop_map(|(k, v)| Op::SetReal(k, v)),
        1 => (any::<usize>(), special_f64(), any::<usize>(), special_f64())
            .prop_map(|(a, x, b, y)| Op::SetRealPair(a, x, b, y)),
        2 => (any::<usize>(), prop_oneof![-3i32..120, any::<i32>()]).prop_map(|(k, v)| Op::SetInteger(k, v)),
        1 => (any::<usize>(), -1i32..3).prop_map(|(k, v)| Op::SetBoolean(k, v)),
        2 => Just(Op::GetAll),
        1 => (prop_oneof![Just(0.0), -10.0f64..10.0, Just(f64::NAN)],
              prop::option::of(prop_oneof![Just(0.05), 0.0f64..1.0])).prop_map(|(s, e)| Op::Setup(s, e)),
        3 => Just(Op::Enter),
        3 => Just(Op::Exit),
        10 => (prop_oneof![8 => Just(0.0), 1 => Just(1e-3), 1 => special_f64()], step_size())
            .prop_map(|(dt, h)| Op::Step(dt, h)),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        3 => Just(Op::Restart),
        2 => Just(Op::GetState),
        2 => any::<usize>().prop_map(Op::SetState),
        1 => any::<usize>().prop_map(Op::FreeState),
        2 => (any::<usize>(), prop::option::of((any::<usize>(), any::<u8>())))
            .prop_map(|(k, c)| Op::RoundTrip(k, c)),
        1 => (any::<bool>(), any::<u8>()).prop_map(|(o, m)| Op::Logging(o, m)),
        1 => any::<u8>().prop_map(Op::Unsupported),
        1 => (any::<u8>(), -1..5).prop_map(|(f, k)| Op::Status(f, k)),
    ]
}

// Machine states (standard order).
const INST: u8 = 1;
const INIT: u8 = 2;
const COMPLETE: u8 = 3;
const FAILED: u8 = 5;
const TERMINATED: u8 = 7;
const ERROR: u8 = 8;

/// States in which a successful call of each op is allowed (`desc`: of the
/// FMU called; the directional derivative where it provides one).
fn allowed(op: &Op, s: u8, desc: &ModelDescription) -> bool {
    let getters = matches!(s, INIT | COMPLETE | FAILED | TERMINATED | ERROR);
    match op {
        Op::SetReal(..) | Op::SetRealPair(..) | Op::SetInteger(..) | Op::SetBoolean(..) => {
            matches!(s, INST | INIT | COMPLETE)
        }
        Op::GetAll => getters,
        Op::Setup(..) | Op::Enter => s == INST,
        Op::Exit => s == INIT,
        Op::Step(..) => s == COMPLETE,
        Op::Terminate => matches!(s, COMPLETE | FAILED),
        Op::Status(..) => matches!(s, COMPLETE | FAILED | TERMINATED),
        Op::Unsupported(k) => {
            k % 4 == 0 && desc.co_simulation.provides_directional_derivative && getters
        }
        _ => s != 0,
    }
}

type Log = Arc<Mutex<Vec<(Fmi2Status, String)>>>;

struct Fuzzed {
    c: fmi2Component,
    desc: &'static ModelDescription,
    log: Log,
    states: Vec<fmi2FMUstate>,
    t: f64,
    _cb: Box<fmi2CallbackFunctions>,
}

impl Drop for Fuzzed {
    fn drop(&mut self) {
        unsafe {
            for st in &mut self.states {
                fmi2FreeFMUstate(self.c, st);
            }
            fmi2FreeInstance(self.c);
        }
    }
}

fn st(s: Fmi2Status) -> c_int {
    s as c_int
}

impl Fuzzed {
    fn new(index: usize) -> Self {
        let entries = spacerobot::fmus::registry();
        let desc = (entries[index].description)();
        let log: Log = Arc::default();
        let l2 = log.clone();
        let sink = move |s: Fmi2Status, _c: LogCategory, m: &str| {
            l2.lock().unwrap().push((s, m.to_string()))
        };
        let cb = Box::new(fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        });
        let name = CString::new("fuzz").unwrap();
        let guid = CString::new(desc.guid.as_str()).unwrap();
        let c = unsafe {
            instantiate_with(
                entries,
                name.as_ptr(),
                1,
                guid.as_ptr(),
                null(),
                &*cb,
                0,
                1,
                Some(Box::new(sink) as Box<dyn LogSink>),
            )
        };
        assert!(!c.is_null());
        Fuzzed {
            c,
            desc,
            log,
            states: Vec::new(),
            t: 0.0,
            _cb: cb,
        }
    }

    fn snapshot(&self) -> Vec<u8> {
        unsafe {
            let mut s: fmi2FMUstate = null_mut();
            assert_eq!(fmi2GetFMUstate(self.c, &mut s), Fmi2Status::OK);
            let mut n = 0usize;
            assert_eq!(
                fmi2SerializedFMUstateSize(self.c, s, &mut n),
                Fmi2Status::OK
            );
            let mut b = vec![0u8; n];
            assert_eq!(
                fmi2SerializeFMUstate(self.c, s, b.as_mut_ptr() as *mut c_char, n),
                Fmi2Status::OK
            );
            assert_eq!(fmi2FreeFMUstate(self.c, &mut s), Fmi2Status::OK);
            b
        }
    }

    fn machine(&self) -> u8 {
        let b = self.snapshot();
        let guid_len = u32::from_le_bytes(b[12..16].try_into().unwrap()) as usize;
        b[16 + guid_len + 12]
    }

    /// Variables that may be set, of one type (parameters and inputs).
    fn settable(
        &self,
        want: fn(&VarType) -> bool,
    ) -> Vec<&'static model_description::ScalarVariable> {
        self.desc
            .variables
            .iter()
            .filter(|v| {
                want(&v.var_type)
                    && matches!(v.causality, Causality::Input | Causality::Parameter)
                    && v.variability != Variability::Constant
            })
            .collect()
    }

    /// Values that would make a single step take very long (a separate test
    /// covers those); everything else is fuzzed freely.
    fn tame(name: &str, v: f64) -> f64 {
        if name.contains("h_max") {
            if v.is_finite() && v > 0.0 && v < 1e-4 {
                1e-4
            } else {
                v
            }
        } else if name == "solver" || name.ends_with(".solver") {
            if v == 3.0 {
                2.0
            } else {
                v
            }
        } else if name.contains("tol") {
            if v.is_finite() && v > 0.0 && v < 1e-6 {
                1e-6
            } else {
                v
            }
        } else if name.starts_with("rod.n") || name.starts_with("disc.n") {
            if v > 20.0 && v <= 100.0 {
                20.0
            } else {
                v
            }
        } else {
            v
        }
    }

    fn call(&mut self, op: &Op) -> c_int {
        let c = self.c;
        unsafe {
            match *op {
                Op::SetReal(k, v) => {
                    let mut vars = self.settable(|t| matches!(t, VarType::Real { .. }));
                    if k % 3 != 0 && vars.iter().any(|v| v.causality == Causality::Input) {
                        // mostly inputs: they may also be set while stepping
                        vars.retain(|v| v.causality == Causality::Input);
                    }
                    let var = vars[k % vars.len()];
                    let v = Self::tame(&var.name, v);
                    st(fmi2SetReal(c, &var.value_reference, 1, &v))
                }
                Op::SetRealPair(a, x, b, y) => {
                    let vars = self.settable(|t| matches!(t, VarType::Real { .. }));
                    let (va, vb) = (vars[a % vars.len()], vars[b % vars.len()]);
                    let vr = [va.value_reference, vb.value_reference];
                    let v = [Self::tame(&va.name, x), Self::tame(&vb.name, y)];
                    st(fmi2SetReal(c, vr.as_ptr(), 2, v.as_ptr()))
                }
                Op::SetInteger(k, v) => {
                    let vars = self.settable(|t| {
                        matches!(t, VarType::Integer { .. } | VarType::Enumeration { .. })
                    });
                    if vars.is_empty() {
                        return st(fmi2SetInteger(c, null(), 0, null()));
                    }
                    let var = vars[k % vars.len()];
                    let v = Self::tame(&var.name, v as f64) as i32;
                    st(fmi2SetInteger(c, &var.value_reference, 1, &v))
                }
                Op::SetBoolean(k, v) => {
                    let vars = self.settable(|t| matches!(t, VarType::Boolean { .. }));
                    if vars.is_empty() {
                        return st(fmi2SetBoolean(c, null(), 0, null()));
                    }
                    let var = vars[k % vars.len()];
                    st(fmi2SetBoolean(c, &var.value_reference, 1, &v))
                }
                Op::GetAll => self.get_outputs().0,
                Op::Setup(start, stop) => {
                    let s = fmi2SetupExperiment(
                        c,
                        0,
                        0.0,
                        start,
                        stop.is_some() as c_int,
                        start + stop.unwrap_or(0.0),
                    );
                    if s == Fmi2Status::OK {
                        self.t = start;
                    }
                    st(s)
                }
                Op::Enter => st(fmi2EnterInitializationMode(c)),
                Op::Restart => {
                    let mut s = fmi2Reset(c);
                    if s == Fmi2Status::OK {
                        self.t = 0.0;
                        s = fmi2EnterInitializationMode(c);
                    }
                    if s == Fmi2Status::OK {
                        s = fmi2ExitInitializationMode(c);
                    }
                    st(s)
                }
                Op::Exit => st(fmi2ExitInitializationMode(c)),
                Op::Step(dt, h) => {
                    let t = self.t + dt;
                    let s = fmi2DoStep(c, t, h, 1);
                    if matches!(s, Fmi2Status::OK | Fmi2Status::Warning) {
                        self.t = t + h;
                    }
                    st(s)
                }
                Op::Terminate => st(fmi2Terminate(c)),
                Op::Reset => {
                    let s = fmi2Reset(c);
                    if s == Fmi2Status::OK {
                        self.t = 0.0;
                    }
                    st(s)
                }
                Op::GetState => {
                    let mut p: fmi2FMUstate = null_mut();
                    let s = fmi2GetFMUstate(c, &mut p);
                    if !p.is_null() {
                        self.states.push(p);
                    }
                    st(s)
                }
                Op::SetState(k) => {
                    if self.states.is_empty() {
                        return st(fmi2SetFMUstate(c, null_mut()));
                    }
                    let p = self.states[k % self.states.len()];
                    let s = fmi2SetFMUstate(c, p);
                    if s == Fmi2Status::OK {
                        // the time of the restored state
                        let mut t = f64::NAN;
                        if fmi2GetRealStatus(c, 2, &mut t) == Fmi2Status::OK {
                            self.t = t;
                        } else {
                            // not readable in this state: take it from the bytes
                            let b = self.snapshot();
                            let g = u32::from_le_bytes(b[12..16].try_into().unwrap()) as usize;
                            let o = 16 + g + 12 + 2 + 8;
                            self.t = f64::from_le_bytes(b[o..o + 8].try_into().unwrap());
                        }
                    }
                    st(s)
                }
                Op::FreeState(k) => {
                    if self.states.is_empty() {
                        let mut p: fmi2FMUstate = null_mut();
                        return st(fmi2FreeFMUstate(c, &mut p));
                    }
                    let mut p = self.states.swap_remove(k % self.states.len());
                    let s = fmi2FreeFMUstate(c, &mut p);
                    assert!(p.is_null(), "fmi2FreeFMUstate left the pointer set");
                    st(s)
                }
                Op::RoundTrip(k, corrupt) => {
                    if self.states.is_empty() {
                        return st(fmi2SerializedFMUstateSize(c, null_mut(), null_mut()));
                    }
                    let p = self.states[k % self.states.len()];
                    let mut n = 0usize;
                    let s = fmi2SerializedFMUstateSize(c, p, &mut n);
                    if s != Fmi2Status::OK {
                        return st(s);
                    }
                    let mut b = vec![0u8; n];
                    let s = fmi2SerializeFMUstate(c, p, b.as_mut_ptr() as *mut c_char, n);
                    if s != Fmi2Status::OK {
                        return st(s);
                    }
                    if let Some((pos, x)) = corrupt {
                        let pos = pos % n;
                        b[pos] ^= x | 1;
                    }
                    let mut q: fmi2FMUstate = null_mut();
                    let s = fmi2DeSerializeFMUstate(c, b.as_ptr() as *const c_char, n, &mut q);
                    if !q.is_null() {
                        self.states.push(q);
                    }
                    st(s)
                }
                Op::Logging(on, mask) => {
                    let names = [
                        c"logStatusError",
                        c"logStatusWarning",
                        c"logEvents",
                        c"logCalls",
                        c"logIntegrator",
                        c"noSuchCategory",
                    ];
                    let ps: Vec<*const c_char> = names
                        .iter()
                        .enumerate()
                        .filter(|(i, _)| mask & (1 << i) != 0)
                        .map(|(_, n)| n.as_ptr())
                        .collect();
                    st(fmi2SetDebugLogging(c, on as c_int, ps.len(), ps.as_ptr()))
                }
                Op::Unsupported(k) => match k % 4 {
                    0 => st(fmi2GetDirectionalDerivative(
                        c,
                        null(),
                        0,
                        null(),
                        0,
                        null(),
                        null_mut(),
                    )),
                    1 => st(fmi2SetRealInputDerivatives(c, null(), 0, null(), null())),
                    2 => st(fmi2GetRealOutputDerivatives(
                        c,
                        null(),
                        0,
                        null(),
                        null_mut(),
                    )),
                    _ => st(fmi2CancelStep(c)),
                },
                Op::Status(f, kind) => {
                    let mut r = 0.0;
                    let mut i: c_int = 0;
                    let mut s: Fmi2Status = Fmi2Status::OK;
                    let mut p: *const c_char = null();
                    st(match f % 5 {
                        0 => fmi2GetStatus(c, kind, &mut s),
                        1 => fmi2GetRealStatus(c, kind, &mut r),
                        2 => fmi2GetIntegerStatus(c, kind, &mut i),
                        3 => fmi2GetBooleanStatus(c, kind, &mut i),
                        _ => fmi2GetStringStatus(c, kind, &mut p),
                    })
                }
            }
        }
    }

    fn get_outputs(&self) -> (c_int, Vec<f64>) {
        let vrs: Vec<u32> = self
            .desc
            .variables
            .iter()
            .filter(|v| {
                v.causality == Causality::Output && matches!(v.var_type, VarType::Real { .. })
            })
            .map(|v| v.value_reference)
            .collect();
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (st(s), out)
    }
}

fn check_sequence(index: usize, ops: &[Op]) -> Result<(), TestCaseError> {
    let mut f = Fuzzed::new(index);
    let name = &f.desc.model_name;
    for (n, op) in ops.iter().enumerate() {
        let before = f.machine();
        f.log.lock().unwrap().clear();
        let s = f.call(op);
        CALLS.fetch_add(1, Ordering::Relaxed);
        let after = f.machine();
        if matches!(op, Op::Step(..)) && (s == 0 || s == 1) {
            STEPS_OK.fetch_add(1, Ordering::Relaxed);
        }
        let ctx = || {
            format!(
                "{name}: op #{n} {op:?} in state {before} -> {s}, now {after}; log {:?}",
                f.log.lock().unwrap()
            )
        };
        prop_assert!(
            (0..=5).contains(&s) && s != 4,
            "{}: fmi2Fatal or invalid status",
            ctx()
        );
        if s == 3 {
            prop_assert_eq!(after, ERROR, "{}: fmi2Error without the error state", ctx());
            let logged = f
                .log
                .lock()
                .unwrap()
                .iter()
                .any(|(st, _)| *st == Fmi2Status::Error);
            prop_assert!(logged, "{}: fmi2Error without an error log line", ctx());
        } else if s == 0 || s == 1 {
            prop_assert!(
                allowed(op, before, f.desc),
                "{}: succeeded although not allowed",
                ctx()
            );
        }
        if matches!(after, INIT | COMPLETE | FAILED | TERMINATED | ERROR) {
            let (gs, v) = f.get_outputs();
            // An output that cannot be computed for the current inputs (a huge
            // finite input overflowing qdd) makes fmi2GetReal an error; before
            // a successful initialization, parameters that describe no robot
            // make it a warning (outputs keep their values); otherwise every
            // output is finite.
            prop_assert!(
                gs == 0 || gs == 1 || gs == 3,
                "{}: fmi2GetReal(outputs) returned {gs}",
                ctx()
            );
            if gs == 3 {
                prop_assert_eq!(
                    f.machine(),
                    ERROR,
                    "{}: fmi2GetReal error without the error state",
                    ctx()
                );
            } else {
                prop_assert!(
                    v.iter().all(|x| x.is_finite()),
                    "{}: non-finite output {:?}",
                    ctx(),
                    v
                );
            }
        }
    }
    Ok(())
}

#[test]
fn random_call_sequences() {
    let cases: u32 = std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2000);
    let seed: u64 = std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5eed_f00d);
    let started = std::time::Instant::now();
    for index in 0..spacerobot::fmus::registry().len() {
        let config = Config {
            cases,
            failure_persistence: None,
            max_shrink_iters: 2000,
            ..Config::default()
        };
        let mut seed_bytes = [0u8; 32];
        seed_bytes[..8].copy_from_slice(&(seed ^ index as u64).to_le_bytes());
        let mut runner = TestRunner::new_with_rng(
            config,
            TestRng::from_seed(RngAlgorithm::ChaCha, &seed_bytes),
        );
        // most sequences start initialized, so stepping is exercised
        let strategy = (any::<u8>(), prop::collection::vec(op(), 1..40)).prop_map(|(p, ops)| {
            let mut v = match p % 4 {
                0 => vec![],
                1 => vec![Op::Enter],
                _ => vec![Op::Setup(0.0, None), Op::Enter, Op::Exit],
            };
            v.extend(ops);
            v
        });
        let result = runner.run(&strategy, |ops| check_sequence(index, &ops));
        if let Err(e) = result {
            panic!("{e}");
        }
    }
    eprintln!(
        "fuzz: {cases} cases per FMU, {} FMI calls ({} successful steps) in {:.1} s (seed {seed:#x})",
        CALLS.load(Ordering::Relaxed),
        STEPS_OK.load(Ordering::Relaxed),
        started.elapsed().as_secs_f64()
    );
}
