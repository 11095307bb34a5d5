//! Every exported FMI 3.0 function of both FMUs in every reachable state,
//! through the real binary: no crash, the status and the log line the FMI
//! 3.0 Co-Simulation state machine (without event mode) asks for, the state
//! after the call; functions of features the FMU lacks answer fmi3Error
//! with "not supported: ..." (`fmi3GetDirectionalDerivative` where
//! `providesDirectionalDerivatives` is false; where it is true, it is
//! allowed where the getters are).

mod abi3;

use std::ptr::{null, null_mut};

use abi3::*;
use model_description::fmi3::Type3;
use model_description::Causality;

const UNSUPPORTED: &[&str] = &[
    "fmi3EnterEventMode",
    "fmi3GetClock",
    "fmi3SetClock",
    "fmi3GetDirectionalDerivative",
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
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3ActivateModelPartition",
];

/// Allowed states (serialized numbering) of the supported functions, from
/// the FMI 3.0 Co-Simulation state machine without event mode.
fn allowed_in(name: &str) -> &'static [u8] {
    const ANY: &[u8] = &[
        INSTANTIATED,
        INITIALIZATION_MODE,
        STEP_COMPLETE,
        STEP_FAILED,
        TERMINATED,
        ERROR_STATE,
    ];
    const GET: &[u8] = &[
        INITIALIZATION_MODE,
        STEP_COMPLETE,
        STEP_FAILED,
        TERMINATED,
        ERROR_STATE,
    ];
    const SET: &[u8] = &[INSTANTIATED, INITIALIZATION_MODE, STEP_COMPLETE];
    if UNSUPPORTED.contains(&name) && name != "fmi3GetDirectionalDerivative" {
        return ANY;
    }
    match name {
        "fmi3EnterInitializationMode" => &[INSTANTIATED],
        "fmi3ExitInitializationMode" => &[INITIALIZATION_MODE],
        "fmi3Terminate" => &[STEP_COMPLETE, STEP_FAILED],
        "fmi3DoStep" => &[STEP_COMPLETE],
        n if n.starts_with("fmi3Get") && n != "fmi3GetFMUState" && !n.contains("Dependencies") => {
            GET
        }
        n if n.starts_with("fmi3Set") && n != "fmi3SetFMUState" && n != "fmi3SetDebugLogging" => {
            SET
        }
        _ => ANY,
    }
}

const STATES: [u8; 6] = [
    INSTANTIATED,
    INITIALIZATION_MODE,
    STEP_COMPLETE,
    STEP_FAILED,
    TERMINATED,
    ERROR_STATE,
];

fn reach<'a>(fmu: &'a Fmu, state: u8) -> Inst<'a> {
    let i = fmu.instantiate("matrix");
    match state {
        INSTANTIATED => {}
        INITIALIZATION_MODE => {
            i.ok(i.enter_init(0.0), "enter");
            i.set_inputs();
        }
        STEP_COMPLETE => {
            i.ok(i.enter_init(0.0), "enter");
            i.set_inputs();
            i.ok(i.exit_init(), "exit");
        }
        STEP_FAILED => {
            i.ok(i.enter_init(0.0), "enter");
            i.set_inputs();
            i.ok(i.exit_init(), "exit");
            i.force_state(STEP_FAILED);
        }
        TERMINATED => {
            i.ok(i.enter_init(0.0), "enter");
            i.set_inputs();
            i.ok(i.exit_init(), "exit");
            i.ok(i.terminate(), "terminate");
        }
        ERROR_STATE => {
            assert_eq!(i.exit_init(), ERROR);
        }
        _ => unreachable!(),
    }
    assert_eq!(i.machine_state(), state);
    i.clear_log();
    i
}

/// The first variable of `ty` with causality `c` (value reference, values).
fn first_of(fmu: &Fmu, ty: Type3, c: Option<Causality>) -> Option<(u32, Vec<f64>)> {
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
unsafe fn call(i: &Inst, name: &str, helper: &Inst) -> Option<Status> {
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
        "fmi3SetContinuousStates" => (f.fmi3SetContinuousStates)(c, dp, 0),
        "fmi3GetContinuousStateDerivatives" => (f.fmi3GetContinuousStateDerivatives)(c, dp, 0),
        "fmi3GetEventIndicators" => (f.fmi3GetEventIndicators)(c, dp, 0),
        "fmi3GetContinuousStates" => (f.fmi3GetContinuousStates)(c, dp, 0),
        "fmi3GetNominalsOfContinuousStates" => (f.fmi3GetNominalsOfContinuousStates)(c, dp, 0),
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

fn state_after(name: &str, before: u8) -> u8 {
    match name {
        "fmi3EnterInitializationMode" => INITIALIZATION_MODE,
        "fmi3ExitInitializationMode" | "fmi3DoStep" | "fmi3SetFMUState" => STEP_COMPLETE,
        "fmi3Terminate" => TERMINATED,
        "fmi3Reset" => INSTANTIATED,
        _ => before,
    }
}

#[test]
fn every_fmi3_function_in_every_reachable_state() {
    assert_eq!(FUNCTION_NAMES.len(), 75);
    for fmu in fmus() {
        let helper = fmu.running("helper");
        let mut checked = 0;
        for &name in FUNCTION_NAMES {
            for state in STATES {
                let i = reach(fmu, state);
                let Some(s) = (unsafe { call(&i, name, &helper) }) else {
                    continue;
                };
                let errs = i.errors();
                let after = i.machine_state();
                let ctx = format!(
                    "{}: {name} in {}: {s}, {errs:?}",
                    fmu.id, STATE_NAMES[state as usize]
                );
                for e in &errs {
                    assert!(e.starts_with(&format!("{name}: ")), "{ctx}");
                    assert!(e.ends_with(ERROR_STATE_NEXT3), "{ctx}");
                }
                assert!(
                    i.lines().iter().all(|l| !l.message.starts_with("fmi2")),
                    "{ctx}"
                );
                // the directional derivative of an FMU that provides it is
                // allowed where the getters are
                let provided = name == "fmi3GetDirectionalDerivative"
                    && fmu.desc.co_simulation.provides_directional_derivative;
                if UNSUPPORTED.contains(&name) && !provided {
                    assert_eq!(s, ERROR, "{ctx}");
                    assert_eq!(errs.len(), 1, "{ctx}");
                    assert!(
                        errs[0].starts_with(&format!("{name}: not supported: ")),
                        "{ctx}"
                    );
                    assert_eq!(after, ERROR_STATE, "{ctx}");
                } else if allowed_in(name).contains(&state) {
                    assert_eq!(s, OK, "{ctx}");
                    assert!(errs.is_empty(), "{ctx}");
                    assert_eq!(after, state_after(name, state), "{ctx}");
                } else {
                    assert_eq!(s, ERROR, "{ctx}");
                    assert_eq!(errs.len(), 1, "{ctx}");
                    assert!(
                        errs[0].starts_with(&format!(
                            "{name}: not allowed in state {}, only in ",
                            STATE_NAMES[state as usize]
                        )),
                        "{ctx}"
                    );
                    assert_eq!(after, ERROR_STATE, "{ctx}");
                }
                checked += 1;
            }
        }
        assert_eq!(checked, 70 * 6, "{}", fmu.id);
    }
}

#[test]
fn version_and_refused_instantiations() {
    for fmu in fmus() {
        let f = fmu.fns();
        let v = unsafe { std::ffi::CStr::from_ptr((f.fmi3GetVersion)()) };
        assert_eq!(v.to_str(), Ok("3.0"));
        // event mode, an unknown token, the FMI 2.0 GUID
        let e = fmu.try_instantiate("x", &fmu.token, true).err().unwrap();
        assert!(e.iter().any(|l| l.status == ERROR
            && l.message
                .starts_with("fmi3InstantiateCoSimulation: eventModeUsed = true")));
        let e = fmu.try_instantiate("x", "{0}", false).err().unwrap();
        assert!(e
            .iter()
            .any(|l| l.message.contains("does not match the token")));
        let e = fmu
            .try_instantiate("x", &fmu.desc.guid, false)
            .err()
            .unwrap();
        assert!(e
            .iter()
            .any(|l| l.message.contains("does not match the token")));
        // ME / SE: NULL with the reason
        let log = Box::new(LogBox::default());
        let env = &*log as *const LogBox as *mut std::ffi::c_void;
        let t = std::ffi::CString::new(fmu.token.as_str()).unwrap();
        let me = unsafe {
            (f.fmi3InstantiateModelExchange)(
                c"me".as_ptr(),
                t.as_ptr(),
                null(),
                false,
                true,
                env,
                Some(logger),
            )
        };
        let se = unsafe {
            (f.fmi3InstantiateScheduledExecution)(
                c"se".as_ptr(),
                t.as_ptr(),
                null(),
                false,
                true,
                env,
                Some(logger),
                null(),
                null(),
                null(),
            )
        };
        // an FMU with <ModelExchange> gives an instance (tests/python/test_model_exchange.py)
        let has_me = fmu.desc.model_exchange.is_some();
        assert_eq!(me.is_null(), !has_me);
        if !me.is_null() {
            unsafe { (f.fmi3FreeInstance)(me) };
        }
        assert!(se.is_null());
        let lines: Vec<_> = log
            .lines
            .lock()
            .unwrap()
            .iter()
            .filter(|l| l.status == ERROR)
            .cloned()
            .collect();
        let (me_lines, lines) = lines.split_at(if has_me { 0 } else { 1 });
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(me_lines.iter().all(|l| l
            .message
            .starts_with("fmi3InstantiateModelExchange: the FMU")));
        assert!(lines[0].message.starts_with(
            "fmi3InstantiateScheduledExecution: Scheduled Execution is not implemented"
        ));
        assert!(lines
            .iter()
            .all(|l| l.status == ERROR && l.category == "logStatusError"));
        // a NULL argument of the ME instantiation: named with its function
        let log = Box::new(LogBox::default());
        let env = &*log as *const LogBox as *mut std::ffi::c_void;
        let me = unsafe {
            (f.fmi3InstantiateModelExchange)(
                c"me".as_ptr(),
                null(),
                null(),
                false,
                true,
                env,
                Some(logger),
            )
        };
        assert!(me.is_null());
        let lines = log.lines.lock().unwrap().clone();
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(
            lines[0]
                .message
                .starts_with("fmi3InstantiateModelExchange: argument instantiationToken is NULL"),
            "{lines:?}"
        );
        // each FMU's token selects its own FMU
        let i = fmu.running("own");
        let (vrs, n) = fmu.float_outputs();
        let (s, _) = i.get_f64(&vrs, n);
        assert_eq!(s, OK);
        // NULL instance
        unsafe {
            assert_eq!(
                (f.fmi3DoStep)(
                    null_mut(),
                    0.0,
                    1.0,
                    false,
                    null_mut(),
                    null_mut(),
                    null_mut(),
                    null_mut()
                ),
                ERROR
            );
            assert_eq!((f.fmi3EnterEventMode)(null_mut()), ERROR);
            (f.fmi3FreeInstance)(null_mut());
        }
    }
}
