//! The FMI 3.0 call matrix shared by the Co-Simulation
//! (`tests/abi3_call_matrix.rs`) and Model Exchange
//! (`tests/abi3_me_call_matrix.rs`) tests: every exported function with
//! valid arguments on an instance in every reachable state, the status,
//! the log line and the state afterwards checked against the allowed
//! states of the function's row of `fmi-layer/src/surface.rs` (this file's
//! own copy, by rules), the functions of features the FMU lacks answering
//! fmi3Error with "not supported: ...".

use std::ptr::{null, null_mut};

use super::*;
use model_description::fmi3::Type3;
use model_description::Causality;

/// Functions of features neither interface has: fmi3Error with "not
/// supported: ..." in every state.
pub const NOT_SUPPORTED: &[&str] = &[
    "fmi3GetClock",
    "fmi3SetClock",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3ActivateModelPartition",
];

/// The Model Exchange functions: "not supported: ..." on a Co-Simulation
/// instance (without event mode), in every state.
pub const ME_ONLY: &[&str] = &[
    "fmi3EnterEventMode",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
];

/// The reachable states of a Co-Simulation instance without event mode.
pub const CS_STATES: [u8; 6] = [
    INSTANTIATED,
    INITIALIZATION_MODE,
    STEP_COMPLETE,
    STEP_FAILED,
    TERMINATED,
    ERROR_STATE,
];

/// The reachable states of a Model Exchange instance.
pub const ME_STATES: [u8; 6] = [
    INSTANTIATED,
    INITIALIZATION_MODE,
    EVENT_MODE,
    CONTINUOUS_TIME_MODE,
    TERMINATED,
    ERROR_STATE,
];

/// Whether `name` answers "not supported: ..." on an instance of `fmu`
/// (Model Exchange if `me`): the directional derivative where the
/// interface's `providesDirectionalDerivatives` is false.
pub fn unsupported(fmu: &Fmu, name: &str, me: bool) -> bool {
    let derivative = if me {
        fmu.desc
            .model_exchange
            .as_ref()
            .is_some_and(|m| m.provides_directional_derivative)
    } else {
        fmu.desc.co_simulation.provides_directional_derivative
    };
    NOT_SUPPORTED.contains(&name)
        || (!me && ME_ONLY.contains(&name))
        || (name == "fmi3GetDirectionalDerivative" && !derivative)
}

/// The states (of the interface's reachable ones) where a supported
/// function is allowed, from its row of the surface table.
pub fn allowed_in(name: &str, me: bool) -> Vec<u8> {
    let reachable: &[u8] = if me { &ME_STATES } else { &CS_STATES };
    const GET: &[u8] = &[
        INITIALIZATION_MODE,
        STEP_COMPLETE,
        STEP_FAILED,
        TERMINATED,
        ERROR_STATE,
        EVENT_MODE,
        CONTINUOUS_TIME_MODE,
    ];
    const SET: &[u8] = &[
        INSTANTIATED,
        INITIALIZATION_MODE,
        STEP_COMPLETE,
        EVENT_MODE,
        CONTINUOUS_TIME_MODE,
    ];
    const ME_MODES: &[u8] = &[EVENT_MODE, CONTINUOUS_TIME_MODE];
    let rows: &[u8] = match name {
        "fmi3EnterInitializationMode" => &[INSTANTIATED],
        "fmi3ExitInitializationMode" => &[INITIALIZATION_MODE],
        "fmi3Terminate" => &[STEP_COMPLETE, STEP_FAILED, EVENT_MODE, CONTINUOUS_TIME_MODE],
        "fmi3DoStep" => &[STEP_COMPLETE],
        "fmi3EnterEventMode" | "fmi3SetTime" => ME_MODES,
        "fmi3UpdateDiscreteStates" | "fmi3EnterContinuousTimeMode" => &[EVENT_MODE],
        "fmi3CompletedIntegratorStep" | "fmi3SetContinuousStates" => &[CONTINUOUS_TIME_MODE],
        "fmi3GetNominalsOfContinuousStates" => &[
            INSTANTIATED,
            EVENT_MODE,
            CONTINUOUS_TIME_MODE,
            TERMINATED,
            ERROR_STATE,
        ],
        "fmi3GetNumberOfEventIndicators" | "fmi3GetNumberOfContinuousStates" => reachable,
        n if n.starts_with("fmi3Get") && n != "fmi3GetFMUState" && !n.contains("Dependencies") => {
            GET
        }
        n if n.starts_with("fmi3Set") && n != "fmi3SetFMUState" && n != "fmi3SetDebugLogging" => {
            SET
        }
        _ => reachable,
    };
    rows.iter()
        .copied()
        .filter(|s| reachable.contains(s))
        .collect()
}

/// The state after an allowed call of `name` in `before`; the helper of
/// [`call`] (whose FMU state fmi3SetFMUState sets) is in step mode
/// (Co-Simulation) or in event mode (Model Exchange).
pub fn state_after(name: &str, before: u8, me: bool) -> u8 {
    let started = if me { EVENT_MODE } else { STEP_COMPLETE };
    match name {
        "fmi3EnterInitializationMode" => INITIALIZATION_MODE,
        "fmi3ExitInitializationMode" | "fmi3SetFMUState" => started,
        "fmi3DoStep" => STEP_COMPLETE,
        "fmi3EnterEventMode" => EVENT_MODE,
        "fmi3EnterContinuousTimeMode" => CONTINUOUS_TIME_MODE,
        "fmi3Terminate" => TERMINATED,
        "fmi3Reset" => INSTANTIATED,
        _ => before,
    }
}

/// The first variable of `ty` with causality `c` (value reference, values).
pub fn first_of(fmu: &Fmu, ty: Type3, c: Option<Causality>) -> Option<(u32, Vec<f64>)> {
    fmu.select(|v, cv| v.var_type == ty && c.is_none_or(|c| c == cv))
        .first()
        .map(|v| {
            let starts = v
                .elements
                .iter()
                .map(|&p| fmu.desc.variables[p].start_as_f64().unwrap_or(0.0))
                .collect();
            (v.value_reference, starts)
        })
}

/// Calls `name` with valid arguments; `None` for a function without an instance.
///
/// # Safety
/// `i` and `helper` are live instances of the same loaded library.
pub unsafe fn call(i: &Inst, name: &str, helper: &Inst) -> Option<Status> {
    let f = i.f();
    let c = i.c;
    let fmu = i.fmu;
    let e: [u32; 0] = [];
    let ep = e.as_ptr();
    let mut d = [0.0f64; 64];
    let dp = d.as_mut_ptr();
    let mut b = [false; 8];
    let [b0, b1, b2, b3, b4, ..] = &mut b;
    let get = |ty: Type3| first_of(fmu, ty, None);
    let nx = fmu.nx();
    let s = match name {
        "fmi3GetVersion"
        | "fmi3InstantiateModelExchange"
        | "fmi3InstantiateCoSimulation"
        | "fmi3InstantiateScheduledExecution"
        | "fmi3FreeInstance" => return None,
        "fmi3SetDebugLogging" => (f.fmi3SetDebugLogging)(c, true, 0, null()),
        "fmi3EnterInitializationMode" => {
            (f.fmi3EnterInitializationMode)(c, false, 0.0, 0.0, true, 100.0)
        }
        "fmi3ExitInitializationMode" => (f.fmi3ExitInitializationMode)(c),
        "fmi3EnterEventMode" => (f.fmi3EnterEventMode)(c),
        "fmi3Terminate" => (f.fmi3Terminate)(c),
        "fmi3Reset" => (f.fmi3Reset)(c),
        "fmi3GetFloat64" => {
            let (vr, v) = get(Type3::Float64).unwrap();
            (f.fmi3GetFloat64)(c, &vr, 1, dp, v.len())
        }
        "fmi3GetInt32" => match get(Type3::Int32) {
            Some((vr, _)) => (f.fmi3GetInt32)(c, &vr, 1, &mut 0, 1),
            None => (f.fmi3GetInt32)(c, ep, 0, null_mut(), 0),
        },
        "fmi3GetInt64" => match get(Type3::Enumeration) {
            Some((vr, _)) => (f.fmi3GetInt64)(c, &vr, 1, &mut 0, 1),
            None => (f.fmi3GetInt64)(c, ep, 0, null_mut(), 0),
        },
        "fmi3GetBoolean" => match get(Type3::Boolean) {
            Some((vr, _)) => (f.fmi3GetBoolean)(c, &vr, 1, &mut 0, 1),
            None => (f.fmi3GetBoolean)(c, ep, 0, null_mut(), 0),
        },
        "fmi3GetFloat32" => (f.fmi3GetFloat32)(c, ep, 0, null_mut(), 0),
        "fmi3GetInt8" => (f.fmi3GetInt8)(c, ep, 0, null_mut(), 0),
        "fmi3GetUInt8" => (f.fmi3GetUInt8)(c, ep, 0, null_mut(), 0),
        "fmi3GetInt16" => (f.fmi3GetInt16)(c, ep, 0, null_mut(), 0),
        "fmi3GetUInt16" => (f.fmi3GetUInt16)(c, ep, 0, null_mut(), 0),
        "fmi3GetUInt32" => (f.fmi3GetUInt32)(c, ep, 0, null_mut(), 0),
        "fmi3GetUInt64" => (f.fmi3GetUInt64)(c, ep, 0, null_mut(), 0),
        "fmi3GetString" => (f.fmi3GetString)(c, ep, 0, null_mut(), 0),
        "fmi3GetBinary" => (f.fmi3GetBinary)(c, ep, 0, null_mut(), null_mut(), 0),
        "fmi3GetClock" => (f.fmi3GetClock)(c, ep, 0, null_mut()),
        "fmi3SetFloat64" => {
            let (vr, v) = first_of(fmu, Type3::Float64, Some(Causality::Input)).unwrap();
            (f.fmi3SetFloat64)(c, &vr, 1, v.as_ptr(), v.len())
        }
        "fmi3SetInt32" => (f.fmi3SetInt32)(c, ep, 0, null(), 0),
        "fmi3SetInt64" => (f.fmi3SetInt64)(c, ep, 0, null(), 0),
        "fmi3SetBoolean" => (f.fmi3SetBoolean)(c, ep, 0, null(), 0),
        "fmi3SetFloat32" => (f.fmi3SetFloat32)(c, ep, 0, null(), 0),
        "fmi3SetInt8" => (f.fmi3SetInt8)(c, ep, 0, null(), 0),
        "fmi3SetUInt8" => (f.fmi3SetUInt8)(c, ep, 0, null(), 0),
        "fmi3SetInt16" => (f.fmi3SetInt16)(c, ep, 0, null(), 0),
        "fmi3SetUInt16" => (f.fmi3SetUInt16)(c, ep, 0, null(), 0),
        "fmi3SetUInt32" => (f.fmi3SetUInt32)(c, ep, 0, null(), 0),
        "fmi3SetUInt64" => (f.fmi3SetUInt64)(c, ep, 0, null(), 0),
        "fmi3SetString" => (f.fmi3SetString)(c, ep, 0, null(), 0),
        "fmi3SetBinary" => (f.fmi3SetBinary)(c, ep, 0, null(), null(), 0),
        "fmi3SetClock" => (f.fmi3SetClock)(c, ep, 0, null()),
        "fmi3GetNumberOfVariableDependencies" => {
            let (vr, _) = first_of(fmu, Type3::Float64, Some(Causality::Output)).unwrap();
            let mut n = usize::MAX;
            let s = (f.fmi3GetNumberOfVariableDependencies)(c, vr, &mut n);
            assert!(s != OK || n < 10_000, "{n}");
            s
        }
        "fmi3GetVariableDependencies" => {
            let (vr, _) = first_of(fmu, Type3::Float64, Some(Causality::Output)).unwrap();
            let mut n = 0usize;
            let n_ok = helper_count(helper, vr, &mut n);
            assert_eq!(n_ok, OK);
            let mut a = vec![0usize; n];
            let mut r = vec![0u32; n];
            let mut ie = vec![0usize; n];
            let mut k = vec![0i32; n];
            (f.fmi3GetVariableDependencies)(
                c,
                vr,
                a.as_mut_ptr(),
                r.as_mut_ptr(),
                ie.as_mut_ptr(),
                k.as_mut_ptr(),
                n,
            )
        }
        "fmi3GetFMUState" => {
            let mut st = null_mut();
            let s = (f.fmi3GetFMUState)(c, &mut st);
            if !st.is_null() {
                (f.fmi3FreeFMUState)(c, &mut st);
            }
            s
        }
        "fmi3SetFMUState" => {
            let (s0, mut st) = helper.get_state();
            assert_eq!(s0, OK);
            let s = (f.fmi3SetFMUState)(c, st);
            helper.free_state(&mut st);
            s
        }
        "fmi3FreeFMUState" => {
            let (_, mut st) = helper.get_state();
            let s = (f.fmi3FreeFMUState)(c, &mut st);
            if !st.is_null() {
                helper.free_state(&mut st);
            }
            s
        }
        "fmi3SerializedFMUStateSize" => {
            let (_, mut st) = helper.get_state();
            let s = (f.fmi3SerializedFMUStateSize)(c, st, &mut 0);
            helper.free_state(&mut st);
            s
        }
        "fmi3SerializeFMUState" => {
            let (_, mut st) = helper.get_state();
            let (_, bytes) = helper.serialize(st);
            let mut buf = vec![0u8; bytes.len()];
            let s = (f.fmi3SerializeFMUState)(c, st, buf.as_mut_ptr(), buf.len());
            assert!(s != OK || buf == bytes);
            helper.free_state(&mut st);
            s
        }
        "fmi3DeserializeFMUState" => {
            let bytes = helper.snapshot();
            let mut st = null_mut();
            let s = (f.fmi3DeserializeFMUState)(c, bytes.as_ptr(), bytes.len(), &mut st);
            if !st.is_null() {
                (f.fmi3FreeFMUState)(c, &mut st);
            }
            s
        }
        "fmi3GetDirectionalDerivative" => {
            (f.fmi3GetDirectionalDerivative)(c, ep, 0, ep, 0, null(), 0, dp, 0)
        }
        "fmi3GetAdjointDerivative" => {
            (f.fmi3GetAdjointDerivative)(c, ep, 0, ep, 0, null(), 0, dp, 0)
        }
        "fmi3EnterConfigurationMode" => (f.fmi3EnterConfigurationMode)(c),
        "fmi3ExitConfigurationMode" => (f.fmi3ExitConfigurationMode)(c),
        "fmi3GetIntervalDecimal" => (f.fmi3GetIntervalDecimal)(c, ep, 0, dp, null_mut()),
        "fmi3GetIntervalFraction" => {
            (f.fmi3GetIntervalFraction)(c, ep, 0, null_mut(), null_mut(), null_mut())
        }
        "fmi3GetShiftDecimal" => (f.fmi3GetShiftDecimal)(c, ep, 0, dp),
        "fmi3GetShiftFraction" => (f.fmi3GetShiftFraction)(c, ep, 0, null_mut(), null_mut()),
        "fmi3SetIntervalDecimal" => (f.fmi3SetIntervalDecimal)(c, ep, 0, null()),
        "fmi3SetIntervalFraction" => (f.fmi3SetIntervalFraction)(c, ep, 0, null(), null()),
        "fmi3SetShiftDecimal" => (f.fmi3SetShiftDecimal)(c, ep, 0, null()),
        "fmi3SetShiftFraction" => (f.fmi3SetShiftFraction)(c, ep, 0, null(), null()),
        "fmi3EvaluateDiscreteStates" => (f.fmi3EvaluateDiscreteStates)(c),
        "fmi3UpdateDiscreteStates" => (f.fmi3UpdateDiscreteStates)(c, b0, b1, b2, b3, b4, dp),
        "fmi3EnterContinuousTimeMode" => (f.fmi3EnterContinuousTimeMode)(c),
        "fmi3CompletedIntegratorStep" => (f.fmi3CompletedIntegratorStep)(c, true, b0, b1),
        "fmi3SetTime" => (f.fmi3SetTime)(c, 0.0),
        "fmi3SetContinuousStates" => {
            // the states as they are where this is allowed (elsewhere the
            // state machine refuses the call before the values matter)
            let x = if i.machine_state() == CONTINUOUS_TIME_MODE {
                i.states().1
            } else {
                vec![0.0; nx]
            };
            i.clear_log();
            (f.fmi3SetContinuousStates)(c, x.as_ptr(), nx)
        }
        "fmi3GetContinuousStateDerivatives" => (f.fmi3GetContinuousStateDerivatives)(c, dp, nx),
        "fmi3GetEventIndicators" => (f.fmi3GetEventIndicators)(c, dp, 0),
        "fmi3GetContinuousStates" => (f.fmi3GetContinuousStates)(c, dp, nx),
        "fmi3GetNominalsOfContinuousStates" => (f.fmi3GetNominalsOfContinuousStates)(c, dp, nx),
        "fmi3GetNumberOfEventIndicators" => (f.fmi3GetNumberOfEventIndicators)(c, &mut 0),
        "fmi3GetNumberOfContinuousStates" => (f.fmi3GetNumberOfContinuousStates)(c, &mut 0),
        "fmi3EnterStepMode" => (f.fmi3EnterStepMode)(c),
        "fmi3GetOutputDerivatives" => (f.fmi3GetOutputDerivatives)(c, ep, 0, null(), dp, 0),
        "fmi3DoStep" => {
            let (s, flags, last) = i.do_step_at(0.0, 1e-3);
            if s == OK {
                assert_eq!((flags, last), ([false; 3], 1e-3));
            }
            s
        }
        "fmi3ActivateModelPartition" => (f.fmi3ActivateModelPartition)(c, 0, 0.0),
        other => panic!("{other}: not in this test"),
    };
    Some(s)
}

unsafe fn helper_count(h: &Inst, vr: u32, n: &mut usize) -> Status {
    (h.f().fmi3GetNumberOfVariableDependencies)(h.c, vr, n)
}

/// Every FMI 3.0 function with an instance, on instances of `fmu` (Model
/// Exchange if `me`) in every state of `states` reached by `reach`, checked
/// against [`allowed_in`]: the number of calls checked; panics with every
/// mismatch.
pub fn check_every_function<'a>(
    fmu: &'a Fmu,
    me: bool,
    reach: impl Fn(u8) -> Inst<'a>,
    helper: &Inst,
) -> usize {
    let states: &[u8] = if me { &ME_STATES } else { &CS_STATES };
    let mut failures = Vec::new();
    let mut checked = 0;
    for &name in FUNCTION_NAMES {
        for &state in states {
            let i = reach(state);
            assert_eq!(i.machine_state(), state, "{}: reached", fmu.id);
            i.clear_log();
            // SAFETY: a live instance of the loaded library; `call` passes valid arguments.
            let Some(s) = (unsafe { call(&i, name, helper) }) else {
                continue;
            };
            checked += 1;
            let errs = i.errors();
            let after = i.machine_state();
            let ctx = format!(
                "{}: {name} in {}: {s}, {errs:?}",
                fmu.id, STATE_NAMES[state as usize]
            );
            let mut fail = |what: &str| failures.push(format!("{ctx}: {what}"));
            if !errs
                .iter()
                .all(|e| e.starts_with(&format!("{name}: ")) && e.ends_with(ERROR_STATE_NEXT3))
            {
                fail("an error line without the function or the end");
            }
            if i.lines().iter().any(|l| l.message.starts_with("fmi2")) {
                fail("an FMI 2.0 name in the log");
            }
            let (want_status, want_after, prefix) = if unsupported(fmu, name, me) {
                (ERROR, ERROR_STATE, format!("{name}: not supported: "))
            } else if me && name == "fmi3DoStep" {
                let prefix = format!(
                    "{name}: not allowed in state {}: {name} is a Co-Simulation function, \
                     and this instance was instantiated for Model Exchange",
                    STATE_NAMES[state as usize]
                );
                (ERROR, ERROR_STATE, prefix)
            } else if allowed_in(name, me).contains(&state) {
                (OK, state_after(name, state, me), String::new())
            } else {
                let prefix = format!(
                    "{name}: not allowed in state {}, only in ",
                    STATE_NAMES[state as usize]
                );
                (ERROR, ERROR_STATE, prefix)
            };
            if s != want_status {
                fail(&format!("status {s}, expected {want_status}"));
            }
            if want_status == OK && !errs.is_empty() {
                fail("succeeded with error lines");
            }
            if want_status == ERROR && (errs.len() != 1 || !errs[0].starts_with(&prefix)) {
                fail(&format!("expected one error line starting with '{prefix}'"));
            }
            if after != want_after {
                fail(&format!(
                    "afterwards in {}, expected {}",
                    STATE_NAMES[after as usize], STATE_NAMES[want_after as usize]
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    checked
}
