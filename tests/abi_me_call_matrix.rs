//! The Model Exchange call matrix and bad values: every FMI 2.0 function,
//! called through the C ABI of the built binary on a Model Exchange instance
//! of every FMU whose modelDescription has `<ModelExchange>` (the plant, and
//! the controller: a discrete-time FMU without continuous states), in
//! every state of the Model Exchange state machine (several ways of reaching
//! most of them), checked against this file's own copy of the table of FMI
//! 2.0.x section 3.2.3:
//!
//! * allowed calls with valid arguments succeed and lead to the state the
//!   standard says;
//! * forbidden calls (and the Co-Simulation functions, in every state)
//!   return `fmi2Error` with exactly one error line that names the function
//!   and the state, and put the instance in the error state;
//! * `fmi2GetDirectionalDerivative` succeeds wherever it is allowed
//!   (`providesDirectionalDerivative="true"`; without it, `fmi2Error` with a
//!   line); its values are checked in `tests/abi_jacobian.rs`.
//!
//! Then the bad values of the plant's Model Exchange functions: NaN or infinite
//! states (an error naming the state), wrong lengths and NULL arrays, event
//! indicators the FMU does not have, states at which the dynamics cannot
//! be evaluated (`fmi2Discard` from `fmi2GetDerivatives`, the instance stays
//! in continuousTimeMode), and the Model Exchange functions refused on a
//! Co-Simulation instance.

mod abi;

use abi::matrix::{check_every_function, Matrix, Scenario};
use abi::{ms, ok_status, EventInfo, Fmu, Inst, RawStatus, DISCARD, ERROR, OK};
use model_description::Causality;
use std::ffi::{c_char, c_int};
use std::ptr::{null, null_mut};

/// Every FMI 2.0 function, by its name after `fmi2`.
const ALL_F: [&str; 44] = [
    "GetTypesPlatform",
    "GetVersion",
    "SetDebugLogging",
    "FreeInstance",
    "SetupExperiment",
    "EnterInitializationMode",
    "ExitInitializationMode",
    "Terminate",
    "Reset",
    "GetReal",
    "GetInteger",
    "GetBoolean",
    "GetString",
    "SetReal",
    "SetInteger",
    "SetBoolean",
    "SetString",
    "GetFMUstate",
    "SetFMUstate",
    "FreeFMUstate",
    "SerializedFMUstateSize",
    "SerializeFMUstate",
    "DeSerializeFMUstate",
    "GetDirectionalDerivative",
    "EnterEventMode",
    "NewDiscreteStates",
    "EnterContinuousTimeMode",
    "CompletedIntegratorStep",
    "SetTime",
    "SetContinuousStates",
    "GetDerivatives",
    "GetEventIndicators",
    "GetContinuousStates",
    "GetNominalsOfContinuousStates",
    // Co-Simulation only: refused on a Model Exchange instance
    "SetRealInputDerivatives",
    "GetRealOutputDerivatives",
    "DoStep",
    "CancelStep",
    "GetStatus",
    "GetRealStatus",
    "GetIntegerStatus",
    "GetBooleanStatus",
    "GetStringStatus",
    "Instantiate",
];

// Columns: startAndEnd, instantiated, initializationMode, eventMode,
// continuousTimeMode, terminated, error. 'x' = the function may be called
// in that state (FMI 2.0 section 3.2.3).
const TABLE: [(&str, &str); 34] = [
    //                                     S I N V W T E
    ("GetTypesPlatform", /*             */ "x x x x x x x"),
    ("GetVersion", /*                   */ "x x x x x x x"),
    ("SetDebugLogging", /*              */ ". x x x x x x"),
    ("FreeInstance", /*                 */ ". x x x x x x"),
    ("SetupExperiment", /*              */ ". x . . . . ."),
    ("EnterInitializationMode", /*      */ ". x . . . . ."),
    ("ExitInitializationMode", /*       */ ". . x . . . ."),
    ("Terminate", /*                    */ ". . . x x . ."),
    ("Reset", /*                        */ ". x x x x x x"),
    ("GetReal", /*                      */ ". . x x x x x"),
    ("GetInteger", /*                   */ ". . x x x x x"),
    ("GetBoolean", /*                   */ ". . x x x x x"),
    ("GetString", /*                    */ ". . x x x x x"),
    ("SetReal", /*                      */ ". x x x x . ."),
    ("SetInteger", /*                   */ ". x x x x . ."),
    ("SetBoolean", /*                   */ ". x x x x . ."),
    ("SetString", /*                    */ ". x x x x . ."),
    ("GetFMUstate", /*                  */ ". x x x x x x"),
    ("SetFMUstate", /*                  */ ". x x x x x x"),
    ("FreeFMUstate", /*                 */ ". x x x x x x"),
    ("SerializedFMUstateSize", /*       */ ". x x x x x x"),
    ("SerializeFMUstate", /*            */ ". x x x x x x"),
    ("DeSerializeFMUstate", /*          */ ". x x x x x x"),
    ("GetDirectionalDerivative", /*     */ ". . x x x x x"),
    ("EnterEventMode", /*               */ ". . . x x . ."),
    ("NewDiscreteStates", /*            */ ". . . x . . ."),
    ("EnterContinuousTimeMode", /*      */ ". . . x . . ."),
    ("CompletedIntegratorStep", /*      */ ". . . . x . ."),
    ("SetTime", /*                      */ ". . . x x . ."),
    ("SetContinuousStates", /*          */ ". . . . x . ."),
    ("GetDerivatives", /*               */ ". . x x x x x"),
    ("GetEventIndicators", /*           */ ". . x x x x x"),
    ("GetContinuousStates", /*          */ ". . x x x x x"),
    ("GetNominalsOfContinuousStates", /**/ ". x . x x x x"),
];

/// The machine states of the columns, in order.
const COLUMNS: [u8; 7] = [
    ms::START_AND_END,
    ms::INSTANTIATED,
    ms::INITIALIZATION_MODE,
    ms::EVENT_MODE,
    ms::CONTINUOUS_TIME_MODE,
    ms::TERMINATED,
    ms::ERROR,
];

fn allowed(f: &str, state: u8) -> bool {
    let Some(row) = TABLE.iter().find(|r| r.0 == f) else {
        return false; // a Co-Simulation function
    };
    let cols: Vec<char> = row.1.chars().filter(|c| !c.is_whitespace()).collect();
    assert_eq!(cols.len(), 7, "table row of {f}");
    let col = COLUMNS.iter().position(|s| *s == state).unwrap();
    cols[col] == 'x'
}

/// A function the FMU does not provide (the directional derivative without
/// `providesDirectionalDerivative` in `<ModelExchange>`).
fn unsupported(f: &str, fmu: &Fmu) -> bool {
    f == "GetDirectionalDerivative"
        && !fmu
            .desc
            .model_exchange
            .as_ref()
            .is_some_and(|me| me.provides_directional_derivative)
}

/// State after an allowed, successful call of `f` in `state`.
fn next_state(f: &str, state: u8) -> u8 {
    match f {
        "EnterInitializationMode" => ms::INITIALIZATION_MODE,
        "ExitInitializationMode" | "EnterEventMode" => ms::EVENT_MODE,
        "EnterContinuousTimeMode" => ms::CONTINUOUS_TIME_MODE,
        "Terminate" => ms::TERMINATED,
        "Reset" => ms::INSTANTIATED,
        _ => state,
    }
}

// ----- Model Exchange calls --------------------------------------------------

/// Number of continuous states of the plant.
const NX: usize = 19;

/// The number of continuous states of `f` (19 for the plant, none for the
/// controller).
fn nx(f: &Fmu) -> usize {
    f.desc.model_structure.derivatives.len()
}

/// Whether `f` has time events: the FMU without continuous states is the
/// sampled controller, whose event iterations name the next sample instant.
fn sampled(f: &Fmu) -> bool {
    nx(f) == 0
}

fn me_ok(i: &Inst<'_>, s: RawStatus, what: &str) {
    i.ok(s, what);
}

fn set_time(i: &Inst<'_>, t: f64) -> RawStatus {
    unsafe { (i.fmu.lib.me.fmi2SetTime)(i.c, t) }
}
fn enter_ct(i: &Inst<'_>) -> RawStatus {
    unsafe { (i.fmu.lib.me.fmi2EnterContinuousTimeMode)(i.c) }
}
fn enter_event(i: &Inst<'_>) -> RawStatus {
    unsafe { (i.fmu.lib.me.fmi2EnterEventMode)(i.c) }
}
fn new_discrete_states(i: &Inst<'_>) -> (RawStatus, EventInfo) {
    i.new_discrete_states()
}
fn completed(i: &Inst<'_>) -> (RawStatus, c_int, c_int) {
    let (mut ev, mut term) = (7, 7);
    let s = unsafe { (i.fmu.lib.me.fmi2CompletedIntegratorStep)(i.c, 1, &mut ev, &mut term) };
    (s, ev, term)
}
fn get_states(i: &Inst<'_>) -> (RawStatus, Vec<f64>) {
    let n = nx(i.fmu);
    let mut x = vec![f64::NAN; n];
    let s = unsafe { (i.fmu.lib.me.fmi2GetContinuousStates)(i.c, x.as_mut_ptr(), n) };
    (s, x)
}
fn set_states(i: &Inst<'_>, x: &[f64]) -> RawStatus {
    unsafe { (i.fmu.lib.me.fmi2SetContinuousStates)(i.c, x.as_ptr(), x.len()) }
}
fn derivatives(i: &Inst<'_>) -> (RawStatus, Vec<f64>) {
    let n = nx(i.fmu);
    let mut dx = vec![f64::NAN; n];
    let s = unsafe { (i.fmu.lib.me.fmi2GetDerivatives)(i.c, dx.as_mut_ptr(), n) };
    (s, dx)
}
fn nominals(i: &Inst<'_>) -> (RawStatus, Vec<f64>) {
    let nx = nx(i.fmu);
    let mut n = vec![f64::NAN; nx];
    let s = unsafe { (i.fmu.lib.me.fmi2GetNominalsOfContinuousStates)(i.c, n.as_mut_ptr(), nx) };
    (s, n)
}

// ----- ways of reaching each state -------------------------------------------

fn instantiated(f: &'static Fmu) -> Inst<'static> {
    f.instantiate_me("me-matrix")
}
fn init_mode(f: &'static Fmu) -> Inst<'static> {
    let mut i = instantiated(f);
    let s = i.setup(0.0);
    me_ok(&i, s, "fmi2SetupExperiment");
    me_ok(&i, i.enter_init(), "fmi2EnterInitializationMode");
    i
}
fn event_mode(f: &'static Fmu) -> Inst<'static> {
    let i = init_mode(f);
    me_ok(&i, i.exit_init(), "fmi2ExitInitializationMode");
    i
}
fn continuous(f: &'static Fmu) -> Inst<'static> {
    let i = event_mode(f);
    let (s, info) = new_discrete_states(&i);
    me_ok(&i, s, "fmi2NewDiscreteStates");
    assert_eq!(info.new_discrete_states_needed, 0);
    // the controller's next sample instant (startTime 0 + ctrl.Ts), else none
    assert_eq!(info.next_event_time_defined, c_int::from(sampled(f)));
    if sampled(f) {
        assert_eq!(info.next_event_time, 1e-3);
    }
    me_ok(&i, enter_ct(&i), "fmi2EnterContinuousTimeMode");
    i
}
/// Three explicit-Euler steps of 0.1 ms by the test as host.
fn integrated(f: &'static Fmu) -> Inst<'static> {
    let i = continuous(f);
    let (s, mut x) = get_states(&i);
    me_ok(&i, s, "fmi2GetContinuousStates");
    let h = 1e-4;
    for k in 1..=3 {
        let (s, dx) = derivatives(&i);
        me_ok(&i, s, "fmi2GetDerivatives");
        for (xi, di) in x.iter_mut().zip(&dx) {
            *xi += h * di;
        }
        me_ok(&i, set_time(&i, k as f64 * h), "fmi2SetTime");
        me_ok(&i, set_states(&i, &x), "fmi2SetContinuousStates");
        let (s, ev, term) = completed(&i);
        me_ok(&i, s, "fmi2CompletedIntegratorStep");
        assert_eq!((ev, term), (0, 0));
    }
    i
}
fn event_after_integration(f: &'static Fmu) -> Inst<'static> {
    let i = integrated(f);
    me_ok(&i, enter_event(&i), "fmi2EnterEventMode");
    i
}
fn terminated_from_ct(f: &'static Fmu) -> Inst<'static> {
    let i = integrated(f);
    me_ok(&i, i.terminate(), "fmi2Terminate");
    i
}
fn terminated_from_event(f: &'static Fmu) -> Inst<'static> {
    let i = event_mode(f);
    me_ok(&i, i.terminate(), "fmi2Terminate");
    i
}
fn error_forbidden_in_ct(f: &'static Fmu) -> Inst<'static> {
    let i = integrated(f);
    assert_eq!(new_discrete_states(&i).0, ERROR);
    i
}
fn error_nan_state(f: &'static Fmu) -> Inst<'static> {
    let i = continuous(f);
    let mut x = get_states(&i).1;
    match x.get_mut(4) {
        Some(v) => *v = f64::NAN,
        // no states: a NaN where there is none
        None => x.push(f64::NAN),
    }
    assert_eq!(set_states(&i, &x), ERROR);
    i
}
fn error_do_step(f: &'static Fmu) -> Inst<'static> {
    let i = event_mode(f);
    assert_eq!(i.do_step_raw(0.0, 1e-3), ERROR);
    i
}
fn reset_from_ct(f: &'static Fmu) -> Inst<'static> {
    let mut i = integrated(f);
    let s = i.reset();
    me_ok(&i, s, "fmi2Reset");
    i
}
fn restored_from_error(f: &'static Fmu) -> Inst<'static> {
    let i = integrated(f);
    let (s, mut st) = i.get_state();
    me_ok(&i, s, "fmi2GetFMUstate");
    assert_eq!(new_discrete_states(&i).0, ERROR);
    me_ok(&i, i.set_state(st), "fmi2SetFMUstate");
    me_ok(&i, i.free_state(&mut st), "fmi2FreeFMUstate");
    i
}

const SCENARIOS: &[Scenario] = &[
    ("instantiated", ms::INSTANTIATED, instantiated),
    ("initializationMode", ms::INITIALIZATION_MODE, init_mode),
    (
        "eventMode after exitInitializationMode",
        ms::EVENT_MODE,
        event_mode,
    ),
    (
        "continuousTimeMode after enterContinuousTimeMode",
        ms::CONTINUOUS_TIME_MODE,
        continuous,
    ),
    (
        "continuousTimeMode after 3 integrator steps",
        ms::CONTINUOUS_TIME_MODE,
        integrated,
    ),
    (
        "eventMode after 3 integrator steps",
        ms::EVENT_MODE,
        event_after_integration,
    ),
    (
        "terminated from continuousTimeMode",
        ms::TERMINATED,
        terminated_from_ct,
    ),
    (
        "terminated from eventMode",
        ms::TERMINATED,
        terminated_from_event,
    ),
    (
        "error after a forbidden call in continuousTimeMode",
        ms::ERROR,
        error_forbidden_in_ct,
    ),
    ("error after a NaN state", ms::ERROR, error_nan_state),
    (
        "error after fmi2DoStep in eventMode",
        ms::ERROR,
        error_do_step,
    ),
    (
        "instantiated after reset from continuousTimeMode",
        ms::INSTANTIATED,
        reset_from_ct,
    ),
    (
        "continuousTimeMode restored by fmi2SetFMUstate from error",
        ms::CONTINUOUS_TIME_MODE,
        restored_from_error,
    ),
];

// ----- one call with valid arguments -------------------------------------------

/// Calls `f` on `i` with arguments valid for an allowed call. Returns the
/// status and whether the instance still exists.
fn call(i: &mut Inst<'static>, f: &str) -> (RawStatus, bool) {
    let fmu = i.fmu;
    let fns = *fmu.fns();
    let c = i.c;
    let out = fmu.real_outputs()[0];
    let tau = fmu
        .select(|v| v.causality == Causality::Input && abi::ty(v) == abi::Ty::Real)
        .next()
        .unwrap();
    let s = unsafe {
        match f {
            "GetTypesPlatform" => {
                assert!(!(fns.fmi2GetTypesPlatform)().is_null());
                OK
            }
            "GetVersion" => {
                assert!(!(fns.fmi2GetVersion)().is_null());
                OK
            }
            "SetDebugLogging" => i.set_debug_logging(true, &["logStatusError"]),
            "FreeInstance" => {
                i.free();
                return (OK, false);
            }
            "SetupExperiment" => (fns.fmi2SetupExperiment)(c, 1, 1e-6, 0.0, 0, 0.0),
            "EnterInitializationMode" => i.enter_init(),
            "ExitInitializationMode" => i.exit_init(),
            "Terminate" => i.terminate(),
            "Reset" => i.reset(),
            "GetReal" => i.get_reals(&[out]).0,
            "GetInteger" => i.get_integers(&[]).0,
            "GetBoolean" => i.get_booleans(&[]).0,
            "GetString" => {
                let mut v: [*const c_char; 1] = [null()];
                (fns.fmi2GetString)(c, null(), 0, v.as_mut_ptr())
            }
            "SetReal" => i.set_reals(&[tau.value_reference], &[abi::start(tau).unwrap()]),
            "SetInteger" => i.set_integers(&[], &[]),
            "SetBoolean" => i.set_booleans(&[], &[]),
            "SetString" => {
                let v: [*const c_char; 1] = [null()];
                (fns.fmi2SetString)(c, null(), 0, v.as_ptr())
            }
            "GetFMUstate" => {
                let (s, mut st) = i.get_state();
                if !st.is_null() {
                    i.free_state(&mut st);
                }
                s
            }
            "SetFMUstate" => {
                let (s0, mut st) = i.get_state();
                me_ok(i, s0, "fmi2GetFMUstate (preparation)");
                let s = i.set_state(st);
                i.free_state(&mut st);
                s
            }
            "FreeFMUstate" => {
                let (s0, mut st) = i.get_state();
                me_ok(i, s0, "fmi2GetFMUstate (preparation)");
                i.free_state(&mut st)
            }
            "SerializedFMUstateSize" => {
                let (s0, mut st) = i.get_state();
                me_ok(i, s0, "fmi2GetFMUstate (preparation)");
                let (s, _) = i.state_size(st);
                i.free_state(&mut st);
                s
            }
            "SerializeFMUstate" => {
                let (s0, mut st) = i.get_state();
                me_ok(i, s0, "fmi2GetFMUstate (preparation)");
                let (s, _) = i.serialize_state(st);
                i.free_state(&mut st);
                s
            }
            "DeSerializeFMUstate" => {
                let bytes = i.snapshot();
                let (s, mut st) = i.deserialize_state(&bytes);
                if !st.is_null() {
                    i.free_state(&mut st);
                }
                s
            }
            "GetDirectionalDerivative" => {
                let (dv, mut du) = ([1.0], [0.0]);
                let known = tau.value_reference;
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
            "EnterEventMode" => enter_event(i),
            "NewDiscreteStates" => new_discrete_states(i).0,
            "EnterContinuousTimeMode" => enter_ct(i),
            "CompletedIntegratorStep" => completed(i).0,
            "SetTime" => set_time(i, 0.0),
            "SetContinuousStates" => {
                // the states as they are where this is allowed (elsewhere
                // the state machine refuses it before the values matter)
                let x = if i.machine_state() == ms::CONTINUOUS_TIME_MODE {
                    let (s0, x) = get_states(i);
                    me_ok(i, s0, "fmi2GetContinuousStates (preparation)");
                    x
                } else {
                    let mut x = vec![0.0; nx(fmu)];
                    if let Some(w) = x.get_mut(15) {
                        *w = 1.0;
                    }
                    x
                };
                i.clear_log();
                set_states(i, &x)
            }
            "GetDerivatives" => derivatives(i).0,
            "GetEventIndicators" => (fmu.lib.me.fmi2GetEventIndicators)(c, null_mut(), 0),
            "GetContinuousStates" => get_states(i).0,
            "GetNominalsOfContinuousStates" => nominals(i).0,
            "SetRealInputDerivatives" => {
                let order: c_int = 1;
                (fns.fmi2SetRealInputDerivatives)(c, &tau.value_reference, 1, &order, &0.0)
            }
            "GetRealOutputDerivatives" => {
                let (order, mut v): (c_int, f64) = (1, 0.0);
                (fns.fmi2GetRealOutputDerivatives)(c, &out, 1, &order, &mut v)
            }
            "DoStep" => i.do_step_raw(0.0, 1e-3),
            "CancelStep" => (fns.fmi2CancelStep)(c),
            "GetStatus" => {
                let mut v: RawStatus = -1;
                (fns.fmi2GetStatus)(c, abi::DO_STEP_STATUS, &mut v)
            }
            "GetRealStatus" => {
                let mut v = 0.0;
                (fns.fmi2GetRealStatus)(c, abi::LAST_SUCCESSFUL_TIME, &mut v)
            }
            "GetIntegerStatus" => {
                let mut v: c_int = 0;
                (fns.fmi2GetIntegerStatus)(c, abi::LAST_SUCCESSFUL_TIME, &mut v)
            }
            "GetBooleanStatus" => {
                let mut v: c_int = 0;
                (fns.fmi2GetBooleanStatus)(c, abi::TERMINATED, &mut v)
            }
            "GetStringStatus" => {
                let mut v: *const c_char = null();
                (fns.fmi2GetStringStatus)(c, abi::PENDING_STATUS, &mut v)
            }
            other => unreachable!("{other}"),
        }
    };
    (s, true)
}

/// The FMUs with a Model Exchange interface.
fn me_fmus() -> Vec<&'static Fmu> {
    let fmus: Vec<&'static Fmu> = abi::fmus()
        .iter()
        .filter(|f| f.desc.model_exchange.is_some())
        .collect();
    assert!(!fmus.is_empty(), "no FMU has <ModelExchange>");
    fmus
}

/// The FMUs with a Model Exchange interface and continuous states (the
/// plant): the bad values of the states.
fn plant_fmus() -> Vec<&'static Fmu> {
    let fmus: Vec<&'static Fmu> = me_fmus().into_iter().filter(|f| nx(f) == NX).collect();
    assert!(!fmus.is_empty(), "no FMU has {NX} continuous states");
    fmus
}

/// The Model Exchange matrix: a function the table does not list (a
/// Co-Simulation function) is forbidden in every state.
const MATRIX: Matrix<&str> = Matrix {
    scenarios: SCENARIOS,
    functions: &ALL_F,
    name: |f| format!("fmi2{f}"),
    call,
    allowed,
    provided: |f, fmu| !unsupported(f, fmu),
    succeeded: |_, s| ok_status(s),
    next_state,
};

#[test]
fn table_copy_is_complete() {
    assert_eq!(abi::ME_FUNCTION_NAMES.len(), 10);
    let mut names: Vec<String> = abi::FUNCTION_NAMES
        .iter()
        .chain(abi::ME_FUNCTION_NAMES)
        .map(|n| n.trim_start_matches("fmi2").to_string())
        .collect();
    names.sort();
    let mut ours: Vec<String> = ALL_F.iter().map(|f| f.to_string()).collect();
    ours.sort();
    assert_eq!(names, ours);
    for (f, _) in TABLE {
        assert!(ALL_F.contains(&f), "{f}");
    }
}

#[test]
fn every_function_in_every_reachable_state() {
    for fmu in me_fmus() {
        let n = abi::with_timeout(300.0, &format!("{} ME call matrix", fmu.id), move || {
            check_every_function(fmu, &MATRIX)
        });
        eprintln!(
            "{}: {n} calls checked ({} scenarios x 43 functions)",
            fmu.id,
            SCENARIOS.len()
        );
    }
}

// ----- bad values ---------------------------------------------------------------

/// The one error line of the last call, which must start with `fmi2{f}:`.
fn one_error(i: &Inst<'_>, f: &str) -> String {
    let errors: Vec<String> = i.error_lines().into_iter().map(|l| l.message).collect();
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(errors[0].starts_with(&format!("fmi2{f}:")), "{errors:?}");
    errors[0].clone()
}

#[test]
fn non_finite_states_are_errors_that_name_the_state() {
    for fmu in plant_fmus() {
        for (k, bad) in [(0, f64::NAN), (7, f64::INFINITY), (17, f64::NEG_INFINITY)] {
            let i = continuous(fmu);
            let mut x = get_states(&i).1;
            x[k] = bad;
            i.clear_log();
            assert_eq!(set_states(&i, &x), ERROR);
            let m = one_error(&i, "SetContinuousStates");
            let name = &fmu.desc.variables[fmu.desc.model_structure.states[k] - 1].name;
            assert!(
                m.contains(&format!("continuous state {} ('{name}')", k + 1)),
                "{m}"
            );
            assert_eq!(i.machine_state(), ms::ERROR);
        }
    }
}

/// One call of a bad-value case.
type Call = Box<dyn Fn(&Inst<'_>) -> RawStatus>;

#[test]
fn wrong_lengths_null_arrays_and_event_indicators_are_errors() {
    for fmu in plant_fmus() {
        let me = fmu.lib.me;
        let x = [0.0; NX + 1];
        let cases: Vec<(&str, Call, &str)> = vec![
            (
                "SetContinuousStates",
                Box::new(move |i| unsafe { (me.fmi2SetContinuousStates)(i.c, x.as_ptr(), NX + 1) }),
                "x has 20 elements, but this FMU has 19 continuous states",
            ),
            (
                "SetContinuousStates",
                Box::new(move |i| unsafe { (me.fmi2SetContinuousStates)(i.c, null(), NX) }),
                "argument x is NULL",
            ),
            (
                "GetDerivatives",
                Box::new(move |i| unsafe {
                    let mut d = [0.0; 3];
                    (me.fmi2GetDerivatives)(i.c, d.as_mut_ptr(), 3)
                }),
                "derivatives has 3 elements",
            ),
            (
                "GetDerivatives",
                Box::new(move |i| unsafe { (me.fmi2GetDerivatives)(i.c, null_mut(), NX) }),
                "argument derivatives is NULL",
            ),
            (
                "GetContinuousStates",
                Box::new(move |i| unsafe { (me.fmi2GetContinuousStates)(i.c, null_mut(), NX) }),
                "argument x is NULL",
            ),
            (
                "GetNominalsOfContinuousStates",
                Box::new(move |i| unsafe {
                    let mut n = [0.0; 1];
                    (me.fmi2GetNominalsOfContinuousStates)(i.c, n.as_mut_ptr(), 1)
                }),
                "x_nominal has 1 elements",
            ),
            (
                "GetEventIndicators",
                Box::new(move |i| unsafe {
                    let mut z = [0.0; 1];
                    (me.fmi2GetEventIndicators)(i.c, z.as_mut_ptr(), 1)
                }),
                "this FMU has no event indicators",
            ),
            (
                "NewDiscreteStates",
                Box::new(move |i| unsafe { (me.fmi2NewDiscreteStates)(i.c, null_mut()) }),
                "argument fmi2eventInfo is NULL",
            ),
            (
                "CompletedIntegratorStep",
                Box::new(move |i| unsafe {
                    let mut t = 0;
                    (me.fmi2CompletedIntegratorStep)(i.c, 1, null_mut(), &mut t)
                }),
                "argument enterEventMode is NULL",
            ),
            (
                "SetTime",
                Box::new(move |i| unsafe { (me.fmi2SetTime)(i.c, f64::NAN) }),
                "time NaN is not finite",
            ),
        ];
        for (f, run, want) in cases {
            let i = if f == "NewDiscreteStates" {
                event_mode(fmu)
            } else {
                continuous(fmu)
            };
            i.clear_log();
            assert_eq!(run(&i), ERROR, "fmi2{f}");
            let m = one_error(&i, f);
            assert!(m.contains(want), "fmi2{f}: {m}");
            assert_eq!(i.machine_state(), ms::ERROR, "fmi2{f}");
        }
    }
}

#[test]
fn states_the_dynamics_cannot_take_are_discarded_with_a_message() {
    for fmu in plant_fmus() {
        // a zero attitude quaternion, a bending angle past the model's range
        for (k, value, want) in [
            (15, 0.0, "attitude quaternion has norm"),
            (2, 1e7, "beyond the model's range"),
        ] {
            let i = continuous(fmu);
            let mut x = get_states(&i).1;
            if k == 15 {
                x[15..19].fill(value);
            } else {
                x[k] = value;
            }
            me_ok(&i, set_states(&i, &x), "fmi2SetContinuousStates");
            i.clear_log();
            let (s, _) = derivatives(&i);
            assert_eq!(s, DISCARD, "{want}");
            let lines = i.lines();
            assert!(
                lines
                    .iter()
                    .any(|l| l.message.starts_with("fmi2GetDerivatives:")
                        && l.message.contains(want)
                        && l.message.contains("retry with a smaller step")),
                "{lines:?}"
            );
            assert_eq!(i.machine_state(), ms::CONTINUOUS_TIME_MODE);
            // the host retries from valid states
            let (s, x0) = get_states(&continuous(fmu));
            me_ok(&i, s, "fmi2GetContinuousStates");
            me_ok(&i, set_states(&i, &x0), "fmi2SetContinuousStates");
            me_ok(&i, derivatives(&i).0, "fmi2GetDerivatives");
        }
    }
}

#[test]
fn the_initial_states_and_derivatives_are_those_of_the_start() {
    for fmu in plant_fmus() {
        let i = init_mode(fmu);
        let (s, x_init) = get_states(&i);
        me_ok(&i, s, "fmi2GetContinuousStates in initializationMode");
        let (s, dx_init) = derivatives(&i);
        me_ok(&i, s, "fmi2GetDerivatives in initializationMode");
        me_ok(&i, i.exit_init(), "fmi2ExitInitializationMode");
        let (s, x) = get_states(&i);
        me_ok(&i, s, "fmi2GetContinuousStates");
        let (s, dx) = derivatives(&i);
        me_ok(&i, s, "fmi2GetDerivatives");
        assert_eq!(x, x_init);
        assert_eq!(dx, dx_init);
        // the Table 2 start at rest under its holding torque: no motion,
        // a unit quaternion
        assert!(dx.iter().all(|d| d.abs() < 1e-9), "{dx:?}");
        let qn: f64 = x[15..19].iter().map(|q| q * q).sum();
        assert!((qn - 1.0).abs() < 1e-15);
        let (s, n) = nominals(&i);
        me_ok(&i, s, "fmi2GetNominalsOfContinuousStates");
        assert!(n.iter().all(|v| *v > 0.0));
        // the states' variables hold the state vector
        let vrs: Vec<u32> = fmu
            .desc
            .model_structure
            .states
            .iter()
            .map(|k| fmu.desc.variables[k - 1].value_reference)
            .collect();
        let (s, v) = i.get_reals(&vrs);
        me_ok(&i, s, "fmi2GetReal of the states");
        assert_eq!(v, x);
    }
}

#[test]
fn model_exchange_functions_are_refused_on_a_co_simulation_instance() {
    for fmu in me_fmus() {
        let i = fmu.initialized("cs", &[]);
        i.clear_log();
        assert_eq!(derivatives(&i).0, ERROR);
        let m = one_error(&i, "GetDerivatives");
        assert!(
            m.contains("is a Model Exchange function, and this instance was instantiated for Co-Simulation"),
            "{m}"
        );
    }
}

/// `contract.integrator` of a Model Exchange instance is 3, integrated by
/// the host (after `fmi2ExitInitializationMode`, also after `fmi2Reset`
/// and after an FMU state of its own is restored); a Co-Simulation instance's is its
/// solver's class (2 for the default modal integrator).
#[test]
fn the_contract_says_the_host_integrates_a_model_exchange_instance() {
    for fmu in plant_fmus() {
        let vr = fmu.vr("contract.integrator");
        let class = |i: &Inst<'_>| {
            let (s, v) = i.get_integers(&[vr]);
            i.ok(s, "fmi2GetInteger");
            v[0]
        };
        let i = event_mode(fmu);
        assert_eq!(class(&i), 3);
        let mut i = continuous(fmu);
        assert_eq!(class(&i), 3);
        let bytes = i.snapshot();
        i.reinitialize();
        assert_eq!(class(&i), 3);
        let (s, mut st) = i.deserialize_state(&bytes);
        i.ok(s, "fmi2DeSerializeFMUstate");
        i.ok(
            unsafe { (fmu.fns().fmi2SetFMUstate)(i.c, st) },
            "fmi2SetFMUstate",
        );
        assert_eq!(class(&i), 3);
        i.free_state(&mut st);
        let cs = fmu.initialized("cs", &[]);
        assert_eq!(class(&cs), 2);
    }
}
