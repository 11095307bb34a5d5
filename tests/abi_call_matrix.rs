//! The call matrix: every FMI 2.0 common + Co-Simulation
//! function, called through the C ABI of the built binary of every FMU of the
//! registry, in every state of the Co-Simulation state machine that can be
//! reached (several ways of reaching most of them), checked against this
//! file's own copy of the table of FMI 2.0.x section 4.2.4.
//!
//! * allowed calls (with valid arguments) succeed (OK/Warning; `fmi2Discard`
//!   for a status kind the FMU does not report) and lead to the state the
//!   standard says;
//! * forbidden calls return `fmi2Error` with exactly one error log line that
//!   names the function and the state, and put the instance in the error state;
//! * the unsupported functions (`fmi2GetDirectionalDerivative` of an FMU
//!   without `providesDirectionalDerivative`, `fmi2SetRealInputDerivatives`,
//!   `fmi2GetRealOutputDerivatives`, `fmi2CancelStep`) return `fmi2Error`
//!   with a log line everywhere;
//! * nothing crashes (the test process would die) or hangs (timeouts).
//!
//! The machine state after each call is read from the instance's serialized
//! FMU state (`fmi2GetFMUstate` + `fmi2SerializeFMUstate`, allowed in every
//! instance state and side-effect free). stepFailed and stepCanceled are not
//! entered by these FMUs (no `fmi2Discard` step, no asynchronous step), so
//! they are reached through a serialized FMU state whose machine-state byte
//! is patched (checksum recomputed) and restored with `fmi2SetFMUstate`.
//! stepInProgress and fatal cannot be reached at all (and a serialized state
//! claiming them is rejected, checked below).
//! Leaks of these calls are checked by `scripts/valgrind.sh`.

mod abi;

use abi::matrix::{check_every_function, Drive, Matrix, Scenario};
use abi::{ms, ok_status, status_name, Fmu, Inst, RawStatus, DISCARD, ERROR, OK};
use model_description::Causality;
use std::ffi::{c_char, c_int, CStr, CString};
use std::ptr::{null, null_mut};

// ----- this test's copy of the table of section 4.2.4 ---------------------

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum F {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const ALL_F: [F; 34] = [
    F::GetTypesPlatform,
    F::GetVersion,
    F::SetDebugLogging,
    F::Instantiate,
    F::FreeInstance,
    F::SetupExperiment,
    F::EnterInitializationMode,
    F::ExitInitializationMode,
    F::Terminate,
    F::Reset,
    F::GetReal,
    F::GetInteger,
    F::GetBoolean,
    F::GetString,
    F::SetReal,
    F::SetInteger,
    F::SetBoolean,
    F::SetString,
    F::GetFMUstate,
    F::SetFMUstate,
    F::FreeFMUstate,
    F::SerializedFMUstateSize,
    F::SerializeFMUstate,
    F::DeSerializeFMUstate,
    F::GetDirectionalDerivative,
    F::SetRealInputDerivatives,
    F::GetRealOutputDerivatives,
    F::DoStep,
    F::CancelStep,
    F::GetStatus,
    F::GetRealStatus,
    F::GetIntegerStatus,
    F::GetBooleanStatus,
    F::GetStringStatus,
];

impl F {
    fn name(self) -> String {
        format!("fmi2{self:?}")
    }
    fn unsupported(self) -> bool {
        matches!(
            self,
            F::GetDirectionalDerivative
                | F::SetRealInputDerivatives
                | F::GetRealOutputDerivatives
                | F::CancelStep
        )
    }
}

// Columns of the table: startAndEnd, instantiated, initializationMode,
// stepComplete, stepInProgress, stepFailed, stepCanceled, terminated, error,
// fatal. 'x' = the function may be called in that state.
const TABLE: [(F, &str); 34] = [
    //                               S I M C P F X T E !
    (F::GetTypesPlatform, /*      */ "x x x x x x x x x x"),
    (F::GetVersion, /*            */ "x x x x x x x x x x"),
    (F::SetDebugLogging, /*       */ ". x x x x x x x x ."),
    (F::Instantiate, /*           */ "x . . . . . . . . ."),
    (F::FreeInstance, /*          */ ". x x x . x x x x ."),
    (F::SetupExperiment, /*       */ ". x . . . . . . . ."),
    (F::EnterInitializationMode, /**/ ". x . . . . . . . ."),
    (F::ExitInitializationMode, /**/ ". . x . . . . . . ."),
    (F::Terminate, /*             */ ". . . x . x . . . ."),
    (F::Reset, /*                 */ ". x x x . x x x x ."),
    (F::GetReal, /*               */ ". . x x . x x x x ."),
    (F::GetInteger, /*            */ ". . x x . x x x x ."),
    (F::GetBoolean, /*            */ ". . x x . x x x x ."),
    (F::GetString, /*             */ ". . x x . x x x x ."),
    (F::SetReal, /*               */ ". x x x . . . . . ."),
    (F::SetInteger, /*            */ ". x x x . . . . . ."),
    (F::SetBoolean, /*            */ ". x x x . . . . . ."),
    (F::SetString, /*             */ ". x x x . . . . . ."),
    (F::GetFMUstate, /*           */ ". x x x . x x x x ."),
    (F::SetFMUstate, /*           */ ". x x x . x x x x ."),
    (F::FreeFMUstate, /*          */ ". x x x . x x x x ."),
    (F::SerializedFMUstateSize, /**/ ". x x x . x x x x ."),
    (F::SerializeFMUstate, /*     */ ". x x x . x x x x ."),
    (F::DeSerializeFMUstate, /*   */ ". x x x . x x x x ."),
    (F::GetDirectionalDerivative, ". . x x . x x x x ."),
    (F::SetRealInputDerivatives, /**/ ". x x x . . . . . ."),
    (F::GetRealOutputDerivatives, ". . . x . x x x x ."),
    (F::DoStep, /*                */ ". . . x . . . . . ."),
    (F::CancelStep, /*            */ ". . . . x . . . . ."),
    (F::GetStatus, /*             */ ". . . x x x . x . ."),
    (F::GetRealStatus, /*         */ ". . . x x x . x . ."),
    (F::GetIntegerStatus, /*      */ ". . . x x x . x . ."),
    (F::GetBooleanStatus, /*      */ ". . . x x x . x . ."),
    (F::GetStringStatus, /*       */ ". . . x x x . x . ."),
];

fn allowed(f: F, state: u8) -> bool {
    let row = TABLE.iter().find(|r| r.0 == f).unwrap().1;
    let cols: Vec<char> = row.chars().filter(|c| !c.is_whitespace()).collect();
    assert_eq!(cols.len(), 10, "table row of {f:?}");
    cols[state as usize] == 'x'
}

/// State after an allowed, successful call of `f` in `state`.
fn next_state(f: F, state: u8) -> u8 {
    match f {
        F::EnterInitializationMode => ms::INITIALIZATION_MODE,
        F::ExitInitializationMode => ms::STEP_COMPLETE,
        F::Terminate => ms::TERMINATED,
        F::Reset => ms::INSTANTIATED,
        F::DoStep => ms::STEP_COMPLETE,
        _ => state,
    }
}

// ----- ways of reaching each state -------------------------------------------

fn instantiated(f: &'static Fmu) -> Inst<'static> {
    f.instantiate("matrix")
}
fn after_setup(f: &'static Fmu) -> Inst<'static> {
    let mut i = f.instantiate("matrix");
    let s = i.setup(0.0);
    i.ok(s, "fmi2SetupExperiment");
    i
}
fn init_mode(f: &'static Fmu) -> Inst<'static> {
    let i = after_setup(f);
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    i
}
fn init_mode_without_setup(f: &'static Fmu) -> Inst<'static> {
    let i = f.instantiate("matrix");
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    i
}
fn step_complete(f: &'static Fmu) -> Inst<'static> {
    let i = init_mode(f);
    i.ok(i.exit_init(), "fmi2ExitInitializationMode");
    i
}
fn stepped(f: &'static Fmu) -> Inst<'static> {
    let mut i = step_complete(f);
    for _ in 0..3 {
        let s = i.step(f.default_step());
        i.ok(s, "fmi2DoStep");
    }
    i
}
/// A snapshot of a stepped instance with the machine state patched, restored.
fn crafted(f: &'static Fmu, state: u8) -> Inst<'static> {
    let i = stepped(f);
    let bytes = abi::with_machine_state(&i.snapshot(), state);
    let (s, mut st) = i.deserialize_state(&bytes);
    i.ok(s, "fmi2DeSerializeFMUstate(patched)");
    i.ok(i.set_state(st), "fmi2SetFMUstate(patched)");
    i.ok(i.free_state(&mut st), "fmi2FreeFMUstate");
    i
}
fn step_failed(f: &'static Fmu) -> Inst<'static> {
    crafted(f, ms::STEP_FAILED)
}
fn step_canceled(f: &'static Fmu) -> Inst<'static> {
    crafted(f, ms::STEP_CANCELED)
}
fn terminated(f: &'static Fmu) -> Inst<'static> {
    let i = stepped(f);
    i.ok(i.terminate(), "fmi2Terminate");
    i
}
fn terminated_without_steps(f: &'static Fmu) -> Inst<'static> {
    let i = step_complete(f);
    i.ok(i.terminate(), "fmi2Terminate");
    i
}
fn error_forbidden_in_instantiated(f: &'static Fmu) -> Inst<'static> {
    let i = f.instantiate("matrix");
    assert_eq!(i.do_step_raw(0.0, 1e-3), ERROR);
    i
}
fn error_forbidden_in_init(f: &'static Fmu) -> Inst<'static> {
    let i = init_mode(f);
    assert_eq!(i.terminate(), ERROR);
    i
}
fn error_bad_value_after_steps(f: &'static Fmu) -> Inst<'static> {
    let i = stepped(f);
    let vr = match f.inputs().iter().find(|v| abi::ty(v) == abi::Ty::Real) {
        Some(v) => v.value_reference,
        None => f.real_outputs()[0],
    };
    assert_eq!(i.set_reals(&[vr], &[f64::NAN]), ERROR);
    i
}
fn error_in_terminated(f: &'static Fmu) -> Inst<'static> {
    let i = terminated(f);
    assert_eq!(i.do_step_raw(i.t, 1e-3), ERROR);
    i
}
fn reset_from_stepped(f: &'static Fmu) -> Inst<'static> {
    let mut i = stepped(f);
    let s = i.reset();
    i.ok(s, "fmi2Reset");
    i
}
fn reset_from_error(f: &'static Fmu) -> Inst<'static> {
    let mut i = error_bad_value_after_steps(f);
    let s = i.reset();
    i.ok(s, "fmi2Reset");
    i
}
fn reset_from_terminated(f: &'static Fmu) -> Inst<'static> {
    let mut i = terminated(f);
    let s = i.reset();
    i.ok(s, "fmi2Reset");
    i
}
fn reset_then_initialized(f: &'static Fmu) -> Inst<'static> {
    let mut i = reset_from_stepped(f);
    let s = i.setup(0.0);
    i.ok(s, "fmi2SetupExperiment");
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    i.ok(i.exit_init(), "fmi2ExitInitializationMode");
    let s = i.step(1e-3);
    i.ok(s, "fmi2DoStep");
    i
}
fn restored_from_error(f: &'static Fmu) -> Inst<'static> {
    let i = stepped(f);
    let (s, mut st) = i.get_state();
    i.ok(s, "fmi2GetFMUstate");
    assert_eq!(i.do_step_raw(i.t + 1.0, 1e-3), ERROR);
    i.ok(i.set_state(st), "fmi2SetFMUstate");
    i.ok(i.free_state(&mut st), "fmi2FreeFMUstate");
    i
}

const SCENARIOS: &[Scenario] = &[
    ("instantiated", ms::INSTANTIATED, instantiated),
    (
        "instantiated after setupExperiment",
        ms::INSTANTIATED,
        after_setup,
    ),
    ("initializationMode", ms::INITIALIZATION_MODE, init_mode),
    (
        "initializationMode without setupExperiment",
        ms::INITIALIZATION_MODE,
        init_mode_without_setup,
    ),
    (
        "stepComplete after exitInitializationMode",
        ms::STEP_COMPLETE,
        step_complete,
    ),
    ("stepComplete after 3 steps", ms::STEP_COMPLETE, stepped),
    (
        "stepFailed (patched FMU state)",
        ms::STEP_FAILED,
        step_failed,
    ),
    (
        "stepCanceled (patched FMU state)",
        ms::STEP_CANCELED,
        step_canceled,
    ),
    ("terminated after 3 steps", ms::TERMINATED, terminated),
    (
        "terminated without a step",
        ms::TERMINATED,
        terminated_without_steps,
    ),
    (
        "error after a forbidden call in instantiated",
        ms::ERROR,
        error_forbidden_in_instantiated,
    ),
    (
        "error after a forbidden call in initializationMode",
        ms::ERROR,
        error_forbidden_in_init,
    ),
    (
        "error after a NaN input in stepComplete",
        ms::ERROR,
        error_bad_value_after_steps,
    ),
    (
        "error after a forbidden call in terminated",
        ms::ERROR,
        error_in_terminated,
    ),
    (
        "instantiated after reset from stepComplete",
        ms::INSTANTIATED,
        reset_from_stepped,
    ),
    (
        "instantiated after reset from error",
        ms::INSTANTIATED,
        reset_from_error,
    ),
    (
        "instantiated after reset from terminated",
        ms::INSTANTIATED,
        reset_from_terminated,
    ),
    (
        "stepComplete after reset and a new initialization",
        ms::STEP_COMPLETE,
        reset_then_initialized,
    ),
    (
        "stepComplete restored by fmi2SetFMUstate from error",
        ms::STEP_COMPLETE,
        restored_from_error,
    ),
];

// ----- one call with valid arguments -------------------------------------------

fn first_var(
    fmu: &Fmu,
    ty: abi::Ty,
    pred: impl Fn(&model_description::ScalarVariable) -> bool,
) -> Option<u32> {
    fmu.select(|v| abi::ty(v) == ty && pred(v))
        .map(|v| v.value_reference)
        .next()
}

/// Calls `f` on `i` with arguments valid for an allowed call. Returns the
/// status and whether the instance still exists.
fn call(i: &mut Inst<'static>, f: F) -> (RawStatus, bool) {
    let fmu = i.fmu;
    let fns = *fmu.fns();
    let c = i.c;
    let t = i.t;
    let out = fmu.real_outputs()[0];
    let s = unsafe {
        match f {
            F::GetTypesPlatform => {
                assert_eq!(
                    CStr::from_ptr((fns.fmi2GetTypesPlatform)()).to_str(),
                    Ok("default")
                );
                OK
            }
            F::GetVersion => {
                assert_eq!(CStr::from_ptr((fns.fmi2GetVersion)()).to_str(), Ok("2.0"));
                OK
            }
            F::SetDebugLogging => {
                i.set_debug_logging(true, &["logStatusError", "logStatusWarning"])
            }
            F::Instantiate => unreachable!(),
            F::FreeInstance => {
                i.free();
                return (OK, false);
            }
            F::SetupExperiment => (fns.fmi2SetupExperiment)(c, 1, 1e-6, 0.0, 1, 100.0),
            F::EnterInitializationMode => i.enter_init(),
            F::ExitInitializationMode => i.exit_init(),
            F::Terminate => i.terminate(),
            F::Reset => i.reset(),
            F::GetReal => i.get_reals(&[out]).0,
            F::GetInteger => match first_var(fmu, abi::Ty::Integer, |_| true) {
                Some(vr) => i.get_integers(&[vr]).0,
                None => i.get_integers(&[]).0,
            },
            F::GetBoolean => match first_var(fmu, abi::Ty::Boolean, |_| true) {
                Some(vr) => i.get_booleans(&[vr]).0,
                None => i.get_booleans(&[]).0,
            },
            F::GetString => {
                let mut v: [*const c_char; 1] = [null()];
                (fns.fmi2GetString)(c, null(), 0, v.as_mut_ptr())
            }
            F::SetReal => {
                // an input with a start value may be set in all three states
                match fmu
                    .select(|v| v.causality == Causality::Input && abi::ty(v) == abi::Ty::Real)
                    .next()
                {
                    Some(v) => i.set_reals(&[v.value_reference], &[abi::start(v).unwrap()]),
                    None => i.set_reals(&[], &[]),
                }
            }
            F::SetInteger => i.set_integers(&[], &[]),
            F::SetBoolean => i.set_booleans(&[], &[]),
            F::SetString => {
                let v: [*const c_char; 1] = [null()];
                (fns.fmi2SetString)(c, null(), 0, v.as_ptr())
            }
            F::GetFMUstate => {
                let (s, mut st) = i.get_state();
                if !st.is_null() {
                    i.ok(i.free_state(&mut st), "fmi2FreeFMUstate");
                }
                s
            }
            F::SetFMUstate => {
                let (s0, mut st) = i.get_state();
                i.ok(s0, "fmi2GetFMUstate (preparation)");
                let s = i.set_state(st);
                i.free_state(&mut st);
                s
            }
            F::FreeFMUstate => {
                let (s0, mut st) = i.get_state();
                i.ok(s0, "fmi2GetFMUstate (preparation)");
                let s = i.free_state(&mut st);
                assert!(st.is_null(), "fmi2FreeFMUstate must set *FMUstate = NULL");
                s
            }
            F::SerializedFMUstateSize => {
                let (s0, mut st) = i.get_state();
                i.ok(s0, "fmi2GetFMUstate (preparation)");
                let (s, n) = i.state_size(st);
                assert!(!ok_status(s) || n > 0);
                i.free_state(&mut st);
                s
            }
            F::SerializeFMUstate => {
                let (s0, mut st) = i.get_state();
                i.ok(s0, "fmi2GetFMUstate (preparation)");
                let (s, _) = i.serialize_state(st);
                i.free_state(&mut st);
                s
            }
            F::DeSerializeFMUstate => {
                let bytes = i.snapshot();
                let (s, mut st) = i.deserialize_state(&bytes);
                if !st.is_null() {
                    i.free_state(&mut st);
                }
                s
            }
            F::GetDirectionalDerivative => {
                let known = fmu.inputs().first().map_or(out, |v| v.value_reference);
                let dv = [1.0];
                let mut du = [0.0];
                (fns.fmi2GetDirectionalDerivative)(
                    c,
                    &out,
                    1,
                    &known,
                    1,
                    dv.as_ptr(),
                    du.as_mut_ptr(),
                )
            }
            F::SetRealInputDerivatives => {
                let vr = fmu.inputs().first().map_or(out, |v| v.value_reference);
                let order: c_int = 1;
                (fns.fmi2SetRealInputDerivatives)(c, &vr, 1, &order, &0.0)
            }
            F::GetRealOutputDerivatives => {
                let order: c_int = 1;
                let mut v = 0.0;
                (fns.fmi2GetRealOutputDerivatives)(c, &out, 1, &order, &mut v)
            }
            F::DoStep => i.step(fmu.default_step()),
            F::CancelStep => (fns.fmi2CancelStep)(c),
            F::GetStatus => {
                let mut v: RawStatus = -1;
                (fns.fmi2GetStatus)(c, abi::DO_STEP_STATUS, &mut v)
            }
            F::GetRealStatus => {
                let mut v = f64::NAN;
                let s = (fns.fmi2GetRealStatus)(c, abi::LAST_SUCCESSFUL_TIME, &mut v);
                if s == OK {
                    assert!(
                        (v - t).abs() <= 1e-12,
                        "fmi2LastSuccessfulTime {v}, expected {t}"
                    );
                }
                s
            }
            F::GetIntegerStatus => {
                let mut v: c_int = -1;
                (fns.fmi2GetIntegerStatus)(c, abi::LAST_SUCCESSFUL_TIME, &mut v)
            }
            F::GetBooleanStatus => {
                let mut v: c_int = -1;
                let s = (fns.fmi2GetBooleanStatus)(c, abi::TERMINATED, &mut v);
                if s == OK {
                    assert!(v == 0 || v == 1);
                }
                s
            }
            F::GetStringStatus => {
                let mut v: *const c_char = null();
                (fns.fmi2GetStringStatus)(c, abi::PENDING_STATUS, &mut v)
            }
        }
    };
    (s, true)
}

/// Statuses that count as "succeeded" for an allowed call of `f`.
fn success(f: F, s: RawStatus) -> bool {
    match f {
        // status kinds this FMU does not report: fmi2Discard (section 4.2.3)
        F::GetStatus | F::GetIntegerStatus | F::GetStringStatus => s == DISCARD || ok_status(s),
        _ => ok_status(s),
    }
}

/// The Co-Simulation matrix.
const MATRIX: Matrix<F> = Matrix {
    scenarios: SCENARIOS,
    functions: &ALL_F,
    name: F::name,
    call,
    allowed,
    provided: |f, fmu| {
        !f.unsupported()
            || (f == F::GetDirectionalDerivative
                && fmu.desc.co_simulation.provides_directional_derivative)
    },
    succeeded: success,
    next_state,
};

#[test]
fn table_copy_is_complete() {
    for f in ALL_F {
        assert!(TABLE.iter().filter(|r| r.0 == f).count() == 1, "{f:?}");
        for s in 0..10u8 {
            let _ = allowed(f, s);
        }
    }
    assert_eq!(abi::FUNCTION_NAMES.len(), 34);
    for (f, n) in ALL_F.iter().zip(abi::FUNCTION_NAMES) {
        assert_eq!(&f.name(), n);
    }
}

#[test]
fn every_function_in_every_reachable_state() {
    let mut total = 0;
    for fmu in abi::fmus() {
        let n = abi::with_timeout(120.0, &format!("{} call matrix", fmu.id), move || {
            check_every_function(fmu, &MATRIX)
        });
        eprintln!(
            "{}: {n} calls x states checked ({} scenarios x 33 functions) in {}",
            fmu.id,
            SCENARIOS.len(),
            fmu.lib.path.display()
        );
        total += n;
    }
    eprintln!("call matrix: {total} calls in all");
}

/// startAndEnd: no instance. Every function taking a component returns
/// fmi2Error for NULL and for a pointer that is no component of this
/// library; fmi2FreeInstance(NULL) is a no-op; fmi2Instantiate checks its
/// arguments (a failure returns NULL with a log line).
#[test]
fn start_and_end_and_foreign_pointers() {
    let mut calls = 0;
    for fmu in abi::fmus() {
        let fns = *fmu.fns();
        let garbage = Box::new([0x5a5a_5a5a_5a5a_5a5au64; 64]);
        for c in [null_mut(), garbage.as_ptr() as *mut std::ffi::c_void] {
            let vr = [0u32];
            let mut r = [0.0f64];
            let mut n = [0i32];
            let mut st: abi::fmi2FMUstate = null_mut();
            let mut size = 0usize;
            let mut buf = [0 as c_char; 16];
            let statuses = unsafe {
                [
                    (fns.fmi2SetDebugLogging)(c, 1, 0, null()),
                    (fns.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
                    (fns.fmi2EnterInitializationMode)(c),
                    (fns.fmi2ExitInitializationMode)(c),
                    (fns.fmi2Terminate)(c),
                    (fns.fmi2Reset)(c),
                    (fns.fmi2GetReal)(c, vr.as_ptr(), 1, r.as_mut_ptr()),
                    (fns.fmi2GetInteger)(c, vr.as_ptr(), 1, n.as_mut_ptr()),
                    (fns.fmi2GetBoolean)(c, vr.as_ptr(), 1, n.as_mut_ptr()),
                    (fns.fmi2GetString)(c, vr.as_ptr(), 0, null_mut()),
                    (fns.fmi2SetReal)(c, vr.as_ptr(), 1, r.as_ptr()),
                    (fns.fmi2SetInteger)(c, vr.as_ptr(), 1, n.as_ptr()),
                    (fns.fmi2SetBoolean)(c, vr.as_ptr(), 1, n.as_ptr()),
                    (fns.fmi2SetString)(c, vr.as_ptr(), 0, null()),
                    (fns.fmi2GetFMUstate)(c, &mut st),
                    (fns.fmi2SetFMUstate)(c, st),
                    (fns.fmi2FreeFMUstate)(c, &mut st),
                    (fns.fmi2SerializedFMUstateSize)(c, st, &mut size),
                    (fns.fmi2SerializeFMUstate)(c, st, buf.as_mut_ptr(), 16),
                    (fns.fmi2DeSerializeFMUstate)(c, buf.as_ptr(), 16, &mut st),
                    (fns.fmi2GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()),
                    (fns.fmi2SetRealInputDerivatives)(c, null(), 0, null(), null()),
                    (fns.fmi2GetRealOutputDerivatives)(c, null(), 0, null(), null_mut()),
                    (fns.fmi2DoStep)(c, 0.0, 1e-3, 1),
                    (fns.fmi2CancelStep)(c),
                    (fns.fmi2GetStatus)(c, 0, null_mut()),
                    (fns.fmi2GetRealStatus)(c, 2, r.as_mut_ptr()),
                    (fns.fmi2GetIntegerStatus)(c, 2, n.as_mut_ptr()),
                    (fns.fmi2GetBooleanStatus)(c, 3, n.as_mut_ptr()),
                    (fns.fmi2GetStringStatus)(c, 1, null_mut()),
                ]
            };
            for (k, s) in statuses.iter().enumerate() {
                assert_eq!(*s, ERROR, "{}: call #{k} with component {c:?}", fmu.id);
            }
            assert!(st.is_null());
            unsafe { (fns.fmi2FreeInstance)(c) };
            calls += statuses.len() + 1;
        }
        unsafe {
            assert_eq!(
                CStr::from_ptr((fns.fmi2GetTypesPlatform)()).to_str(),
                Ok("default")
            );
            assert_eq!(CStr::from_ptr((fns.fmi2GetVersion)()).to_str(), Ok("2.0"));
        }
        calls += 2;

        // fmi2Instantiate in startAndEnd: success, then argument failures.
        let i = fmu.instantiate("start");
        assert_eq!(i.machine_state(), ms::INSTANTIATED);
        drop(i);
        let log = Box::new(abi::LogBox::default());
        let cb = abi::CallbackFunctions {
            logger: Some(abi::logger_fn()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*log as *const abi::LogBox as *mut std::ffi::c_void,
        };
        let name = CString::new("start").unwrap();
        let guid = CString::new(fmu.guid.as_str()).unwrap();
        let bad_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        type Case<'a> = (
            &'a str,
            *const c_char,
            c_int,
            *const c_char,
            *const abi::CallbackFunctions,
            bool,
        );
        let cases: [Case; 5] = [
            (
                "unknown GUID",
                name.as_ptr(),
                1,
                bad_guid.as_ptr(),
                &cb,
                true,
            ),
            (
                "fmuType ModelExchange",
                name.as_ptr(),
                0,
                guid.as_ptr(),
                &cb,
                true,
            ),
            ("fmuType 7", name.as_ptr(), 7, guid.as_ptr(), &cb, true),
            ("NULL GUID", name.as_ptr(), 1, null(), &cb, true),
            (
                "NULL callback functions",
                name.as_ptr(),
                1,
                guid.as_ptr(),
                null(),
                false,
            ),
        ];
        for (what, n, ty, g, cbp, logs) in cases {
            if ty == 0 && fmu.desc.model_exchange.is_some() {
                // this FMU implements Model Exchange (tests/abi_me_call_matrix.rs)
                continue;
            }
            log.lines.lock().unwrap().clear();
            let c = unsafe { (fns.fmi2Instantiate)(n, ty, g, null(), cbp, 0, 0) };
            calls += 1;
            assert!(
                c.is_null(),
                "{}: fmi2Instantiate with {what} must fail",
                fmu.id
            );
            let lines = log.lines.lock().unwrap().clone();
            if logs {
                assert!(
                    lines.len() == 1
                        && lines[0].status == ERROR
                        && lines[0].message.starts_with("fmi2Instantiate:")
                        && lines[0].format_ok,
                    "{}: fmi2Instantiate with {what}: log {lines:?}",
                    fmu.id
                );
            }
        }
        // NULL instance name: the layer logs with an empty instance name.
        log.lines.lock().unwrap().clear();
        let c = unsafe { (fns.fmi2Instantiate)(null(), 1, guid.as_ptr(), null(), &cb, 0, 0) };
        calls += 1;
        assert!(c.is_null(), "{}: NULL instanceName", fmu.id);
        assert_eq!(log.lines.lock().unwrap().len(), 1);
    }
    eprintln!("startAndEnd / foreign pointers: {calls} calls");
}

/// Every variable x every state of an instance: fmi2Set* with the
/// variable's start value succeeds exactly where section 2.2.7 / table
/// footnotes 1-3 allow it (own copy of the rules: inputs in instantiated,
/// initializationMode, stepComplete; fixed parameters in the first two;
/// tunable parameters in all three; outputs, calculated parameters,
/// independent and constant variables never), and fmi2Get* of each variable
/// succeeds in every state where getters are allowed.
#[test]
fn every_variable_in_every_state() {
    use model_description::Variability;
    let mut calls = 0;
    for fmu in abi::fmus() {
        let states: &[(u8, Drive)] = &[
            (ms::INSTANTIATED, instantiated),
            (ms::INITIALIZATION_MODE, init_mode),
            (ms::STEP_COMPLETE, stepped),
            (ms::TERMINATED, terminated),
            (ms::ERROR, error_bad_value_after_steps),
        ];
        let mut failures = Vec::new();
        for &(state, drive) in states {
            let mut i = drive(fmu);
            for v in fmu.vars() {
                let may_set = v.variability != Variability::Constant
                    && match v.causality {
                        Causality::Input => matches!(
                            state,
                            ms::INSTANTIATED | ms::INITIALIZATION_MODE | ms::STEP_COMPLETE
                        ),
                        Causality::Parameter => match v.variability {
                            Variability::Tunable => {
                                matches!(
                                    state,
                                    ms::INSTANTIATED | ms::INITIALIZATION_MODE | ms::STEP_COMPLETE
                                )
                            }
                            _ => matches!(state, ms::INSTANTIATED | ms::INITIALIZATION_MODE),
                        },
                        _ => false,
                    };
                // value: the current one where it can be read, else the start value
                let value = if allowed(F::GetReal, state) {
                    let (s, x) = i.get_var(v);
                    calls += 1;
                    if !ok_status(s) {
                        failures.push(format!(
                            "{}: get '{}' in {}: {}",
                            fmu.id,
                            v.name,
                            ms::NAMES[state as usize],
                            status_name(s)
                        ));
                    }
                    x
                } else {
                    abi::start(v).unwrap_or(0.0)
                };
                let s = i.set_var(v, value);
                calls += 1;
                if may_set != ok_status(s) || (!may_set && s != ERROR) {
                    failures.push(format!(
                        "{}: set '{}' ({:?}, {:?}) = {value} in {}: {} (expected {})",
                        fmu.id,
                        v.name,
                        v.causality,
                        v.variability,
                        ms::NAMES[state as usize],
                        status_name(s),
                        if may_set { "success" } else { "fmi2Error" }
                    ));
                }
                if !ok_status(s) {
                    let lines = i.error_lines();
                    if allowed(F::SetReal, state)
                        && !lines.iter().any(|l| l.message.contains(&v.name))
                    {
                        failures.push(format!(
                            "{}: rejected set of '{}' not named in the log {lines:?}",
                            fmu.id, v.name
                        ));
                    }
                    if state != ms::ERROR {
                        i = drive(fmu);
                    }
                }
                i.clear_log();
            }
        }
        assert!(
            failures.is_empty(),
            "{} failures:\n{}",
            failures.len(),
            failures.join("\n")
        );
    }
    eprintln!("variables x states: {calls} calls");
}

/// Serialized FMU states claiming a state that cannot be saved (startAndEnd,
/// stepInProgress, fatal, or no state at all) are rejected with fmi2Error
/// and change nothing (the data stay those of before).
#[test]
fn unreachable_states_cannot_be_restored() {
    for fmu in abi::fmus() {
        for bad in [ms::START_AND_END, ms::STEP_IN_PROGRESS, ms::FATAL, 12, 255] {
            let i = stepped(fmu);
            let before = i.snapshot();
            let bytes = abi::with_machine_state(&before, bad);
            let (s, st) = i.deserialize_state(&bytes);
            assert_eq!(s, ERROR, "{}: deserialize with machine state {bad}", fmu.id);
            assert!(st.is_null());
            assert_eq!(i.error_lines().len(), 1, "{:?}", i.lines());
            assert_eq!(abi::data_of(&i.snapshot()), abi::data_of(&before));
        }
    }
}

/// Errors are logged even with loggingOn = false; other messages are not.
#[test]
fn errors_are_logged_with_logging_off() {
    for fmu in abi::fmus() {
        let i = fmu.try_instantiate("quiet", false).unwrap();
        assert!(ok_status(i.enter_init()));
        assert!(i.lines().is_empty(), "{:?}", i.lines());
        assert_eq!(i.do_step_raw(0.0, 1e-3), ERROR);
        let lines = i.lines();
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert_eq!(lines[0].category, "logStatusError");
        assert!(lines[0].message.starts_with("fmi2DoStep:"), "{lines:?}");
        assert_eq!(lines[0].instance, "quiet");
    }
}
