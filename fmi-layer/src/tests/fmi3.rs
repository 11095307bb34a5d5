//! Tests of the FMI 3.0 Co-Simulation layer: the state table against an
//! independent transcription, every FMI 3.0 function in every reachable
//! state through the FMI 3.0 functions of [`crate::abi`] (with the test model of
//! `tests/mod.rs`), and the FMI 3.0 specifics through [`Instance`] with a small
//! array model: arrays, types, `time`, Int64 Enumerations, C bool bytes,
//! all-or-nothing setters, variable dependencies and the `fmi3DoStep` outputs.

use std::ffi::c_char;
use std::ptr;
use std::sync::OnceLock;

use model_description::writer::instantiation_token;
use model_description::{
    Causality, Initial, ModelDescription, ModelStructure, ScalarVariable, Unknown, VarType,
    Variability,
};

use super::*;
use crate::abi::Component;
use crate::abi::*;
use crate::instance::{Instance, StepOutputs, ERROR_STATE_NEXT3};
use crate::logging::LogCategory;
use crate::model::{FmuEntry, FmuModel, ModelLog, ModelResult};
use crate::state::{allowed, Api, Func, MachineState};
use crate::types::Fmi2Status;
use crate::types::*;

// ----- the state table -------------------------------------------------------

/// Allowed states per FMI 3.0 function, transcribed from the FMI 3.0
/// Co-Simulation state machine without event mode (letters as in
/// `tests.rs`: S startAndEnd, I instantiated, N initializationMode, C step
/// mode, P -, F step mode after a discarded step, X -, T terminated, E
/// error, Z fatal; V eventMode, W continuousTimeMode: the Model Exchange
/// states, in which the functions shared with Model Exchange are allowed
/// too). Functions of features the FMU lacks may be called in
/// every state of an instance and answer with the reason (the layer's
/// design). Independent of `state.rs` on purpose.
fn standard_table3(f: Func) -> &'static str {
    use Func::*;
    // the Model Exchange functions (FMI 3.0 section 3.2), refused on a
    // Co-Simulation instance in every state with their reason
    match f {
        Fmi3EnterEventMode | Fmi3SetTime => return "VW",
        Fmi3UpdateDiscreteStates | Fmi3EnterContinuousTimeMode => return "V",
        Fmi3CompletedIntegratorStep | Fmi3SetContinuousStates => return "W",
        Fmi3GetContinuousStateDerivatives | Fmi3GetEventIndicators | Fmi3GetContinuousStates => {
            return "NVWTE"
        }
        Fmi3GetNominalsOfContinuousStates => return "IVWTE",
        Fmi3GetNumberOfEventIndicators | Fmi3GetNumberOfContinuousStates => return "INCFXTEVW",
        // where the getters are (an FMU without providesDirectionalDerivatives
        // answers so in every state, before the state machine)
        Fmi3GetDirectionalDerivative => return "NCFXTEVW",
        _ => {}
    }
    if unsupported_reason(f).is_some() {
        return "INCFXTEVW";
    }
    match f {
        Fmi3GetVersion => "SINCPFXTEZVW",
        Fmi3SetDebugLogging | Fmi3FreeInstance | Fmi3Reset => "INCFXTEVW",
        Fmi3InstantiateModelExchange
        | Fmi3InstantiateCoSimulation
        | Fmi3InstantiateScheduledExecution => "S",
        Fmi3EnterInitializationMode => "I",
        Fmi3ExitInitializationMode => "N",
        Fmi3Terminate => "CFVW",
        Fmi3GetFloat32 | Fmi3GetFloat64 | Fmi3GetInt8 | Fmi3GetUInt8 | Fmi3GetInt16
        | Fmi3GetUInt16 | Fmi3GetInt32 | Fmi3GetUInt32 | Fmi3GetInt64 | Fmi3GetUInt64
        | Fmi3GetBoolean | Fmi3GetString | Fmi3GetBinary => "NCFXTEVW",
        Fmi3SetFloat32 | Fmi3SetFloat64 | Fmi3SetInt8 | Fmi3SetUInt8 | Fmi3SetInt16
        | Fmi3SetUInt16 | Fmi3SetInt32 | Fmi3SetUInt32 | Fmi3SetInt64 | Fmi3SetUInt64
        | Fmi3SetBoolean | Fmi3SetString | Fmi3SetBinary => "INCVW",
        Fmi3GetNumberOfVariableDependencies | Fmi3GetVariableDependencies => "INCFXTEVW",
        Fmi3GetFMUState
        | Fmi3SetFMUState
        | Fmi3FreeFMUState
        | Fmi3SerializedFMUStateSize
        | Fmi3SerializeFMUState
        | Fmi3DeserializeFMUState => "INCFXTEVW",
        Fmi3DoStep => "C",
        _ => unreachable!("{f}: not an FMI 3.0 function or missing here"),
    }
}

/// The functions the FMU does not support, with (the start of) the reason
/// their message gives after "not supported: ".
fn unsupported_reason(f: Func) -> Option<&'static str> {
    use Func::*;
    Some(match f {
        Fmi3EnterEventMode | Fmi3EvaluateDiscreteStates | Fmi3UpdateDiscreteStates => {
            "this FMU has no event mode"
        }
        Fmi3GetClock
        | Fmi3SetClock
        | Fmi3GetIntervalDecimal
        | Fmi3GetIntervalFraction
        | Fmi3GetShiftDecimal
        | Fmi3GetShiftFraction
        | Fmi3SetIntervalDecimal
        | Fmi3SetIntervalFraction
        | Fmi3SetShiftDecimal
        | Fmi3SetShiftFraction => "this FMU has no clocks",
        Fmi3EnterConfigurationMode | Fmi3ExitConfigurationMode => {
            "this FMU has no structural parameters"
        }
        Fmi3EnterContinuousTimeMode
        | Fmi3CompletedIntegratorStep
        | Fmi3SetTime
        | Fmi3SetContinuousStates
        | Fmi3GetContinuousStateDerivatives
        | Fmi3GetEventIndicators
        | Fmi3GetContinuousStates
        | Fmi3GetNominalsOfContinuousStates
        | Fmi3GetNumberOfEventIndicators
        | Fmi3GetNumberOfContinuousStates => {
            "Model Exchange functions do not apply to an instance of fmi3InstantiateCoSimulation"
        }
        Fmi3GetDirectionalDerivative => "providesDirectionalDerivatives is false",
        Fmi3GetAdjointDerivative => "providesAdjointDerivatives is false",
        Fmi3GetOutputDerivatives => "maxOutputDerivativeOrder is 0",
        Fmi3EnterStepMode => "step mode is entered from event mode",
        Fmi3ActivateModelPartition => "Scheduled Execution is not implemented",
        _ => return None,
    })
}

#[test]
fn state_table3_matches_standard() {
    let mut n = 0;
    for f in Func::of_api(Api::Fmi3) {
        assert!(f.name().starts_with("fmi3"), "{f}");
        for s in MachineState::ALL {
            let expected = standard_table3(f).contains(letter(s));
            assert_eq!(allowed(f, s), expected, "{} in {}", f.name(), s);
            n += 1;
        }
    }
    assert_eq!(n, 75 * 12);
}

#[test]
fn in_api_maps_every_shared_method_to_its_fmi3_name() {
    let pairs = [
        (Func::GetReal, "fmi3GetFloat64"),
        (Func::SetReal, "fmi3SetFloat64"),
        (Func::GetInteger, "fmi3GetInt32"),
        (Func::SetInteger, "fmi3SetInt32"),
        (Func::GetBoolean, "fmi3GetBoolean"),
        (Func::SetupExperiment, "fmi3EnterInitializationMode"),
        (Func::EnterInitializationMode, "fmi3EnterInitializationMode"),
        (Func::DeSerializeFMUstate, "fmi3DeserializeFMUState"),
        (Func::Instantiate, "fmi3InstantiateCoSimulation"),
        (Func::DoStep, "fmi3DoStep"),
    ];
    for (f, name) in pairs {
        assert_eq!(f.in_api(Api::Fmi3).name(), name);
        assert_eq!(f.in_api(Api::Fmi2), f);
    }
    for f in Func::of_api(Api::Fmi3) {
        assert_eq!(f.in_api(Api::Fmi3), f, "{f}");
        assert_eq!(f.api(), Api::Fmi3);
    }
    // every FMI 2.0 method an FMI 3.0 C function forwards to is named in FMI 3.0
    for f in Func::of_api(Api::Fmi2) {
        let g = f.in_api(Api::Fmi3);
        if g != f {
            assert_eq!(g.api(), Api::Fmi3, "{f} -> {g}");
        }
    }
}

// ----- through the C functions, test model of tests.rs ---------------------------

fn token_a() -> &'static str {
    static T: OnceLock<String> = OnceLock::new();
    T.get_or_init(|| instantiation_token(desc_a()))
}

/// The error lines; each must end with the FMI 3.0 way out of the error state
/// (or, for a failed instantiation, say that no instance was created).
fn errors3(logs: &Logs) -> Vec<String> {
    let errs: Vec<String> = logs
        .lock()
        .unwrap()
        .iter()
        .filter(|l| l.0 == Fmi2Status::Error)
        .map(|l| l.2.clone())
        .collect();
    for m in &errs {
        assert!(m.starts_with("fmi3"), "FMI 3.0 name prefix: {m:?}");
        if m.starts_with("fmi3Instantiate") {
            assert!(m.contains("no instance was created"), "{m:?}");
        } else {
            assert!(
                m.ends_with(&format!("; {ERROR_STATE_NEXT3}")),
                "the message does not say how to go on: {m:?}"
            );
        }
    }
    errs
}

fn last_error3(logs: &Logs) -> String {
    errors3(logs).pop().unwrap_or_default()
}

unsafe fn inst3(token: &str, logs: &Logs, event_mode: bool) -> fmi3Instance {
    let tok = std::ffi::CString::new(token).unwrap();
    instantiate_co_simulation_with(
        entries(),
        c"i3".as_ptr(),
        tok.as_ptr(),
        ptr::null(),
        0,
        0,
        u8::from(event_mode),
        0,
        ptr::null(),
        0,
        ptr::null_mut(),
        None,
        None,
        Some(sink(logs)),
    )
}

unsafe fn state_of(c: fmi3Instance) -> MachineState {
    (*(c as *mut Component)).inst.state()
}

unsafe fn do_step_c(c: fmi3Instance, t: f64, h: f64) -> (Fmi3Status, [bool; 3], f64) {
    let (mut a, mut b, mut e, mut last) = (true, true, true, -1.0);
    let s = fmi3DoStep(c, t, h, 0, &mut a, &mut b, &mut e, &mut last);
    (s, [a, b, e], last)
}

/// A fresh FMI 3.0 instance of the test model brought into `s`, log cleared.
unsafe fn reach3(s: MachineState) -> (fmi3Instance, Logs) {
    let logs = new_logs();
    let c = inst3(token_a(), &logs, false);
    assert!(!c.is_null(), "{:?}", logs.lock().unwrap());
    let init = |c| {
        assert_eq!(
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            Fmi3Status::OK
        );
    };
    let run = |c| {
        init(c);
        assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::OK);
    };
    match s {
        MachineState::Instantiated => {}
        MachineState::InitializationMode => init(c),
        MachineState::StepComplete => run(c),
        MachineState::StepFailed => {
            run(c);
            assert_eq!(fmi3SetInt32(c, &VR_MODE, 1, &2, 1), Fmi3Status::OK);
            let (st, flags, last) = do_step_c(c, 0.0, 0.1);
            assert_eq!(st, Fmi3Status::Discard);
            assert_eq!(flags, [false; 3]);
            assert_eq!(last, 0.0, "a discarded step ends at its start");
        }
        MachineState::Terminated => {
            run(c);
            assert_eq!(fmi3Terminate(c), Fmi3Status::OK);
        }
        MachineState::Error => {
            run(c);
            assert_eq!(fmi3SetInt32(c, &VR_MODE, 1, &1, 1), Fmi3Status::OK);
            assert_eq!(do_step_c(c, 0.0, 0.1).0, Fmi3Status::Error);
        }
        other => panic!("{other} is not reachable"),
    }
    assert_eq!(state_of(c), s);
    logs.lock().unwrap().clear();
    (c, logs)
}

/// An FMU state of the test model taken in step mode (and the instance
/// that owns it, freed by the caller after use).
unsafe fn helper_state3() -> (fmi3Instance, fmi3FMUState) {
    let (h, _) = reach3(MachineState::StepComplete);
    let mut st: fmi3FMUState = ptr::null_mut();
    assert_eq!(fmi3GetFMUState(h, &mut st), Fmi3Status::OK);
    assert!(!st.is_null());
    (h, st)
}

/// Calls `f` with valid arguments; the state after a successful call.
unsafe fn invoke3(c: fmi3Instance, f: Func) -> Fmi3Status {
    use Func::*;
    let vr0: [u32; 0] = [];
    let none = vr0.as_ptr();
    match f {
        Fmi3SetDebugLogging => fmi3SetDebugLogging(c, 1, 0, ptr::null()),
        Fmi3EnterInitializationMode => fmi3EnterInitializationMode(c, 1, 1e-6, 0.0, 1, 10.0),
        Fmi3ExitInitializationMode => fmi3ExitInitializationMode(c),
        Fmi3EnterEventMode => fmi3EnterEventMode(c),
        Fmi3Terminate => fmi3Terminate(c),
        Fmi3Reset => fmi3Reset(c),
        Fmi3GetFloat64 => {
            let mut v = [0.0; 2];
            fmi3GetFloat64(c, [VR_U, VR_T].as_ptr(), 2, v.as_mut_ptr(), 2)
        }
        Fmi3GetInt32 => {
            let mut v = [0; 1];
            fmi3GetInt32(c, &VR_N, 1, v.as_mut_ptr(), 1)
        }
        Fmi3GetBoolean => {
            let mut v = [false; 1];
            fmi3GetBoolean(c, &VR_EN, 1, v.as_mut_ptr(), 1)
        }
        Fmi3GetInt64 => fmi3GetInt64(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetFloat32 => fmi3GetFloat32(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetInt8 => fmi3GetInt8(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetUInt8 => fmi3GetUInt8(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetInt16 => fmi3GetInt16(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetUInt16 => fmi3GetUInt16(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetUInt32 => fmi3GetUInt32(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetUInt64 => fmi3GetUInt64(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetString => fmi3GetString(c, none, 0, ptr::null_mut(), 0),
        Fmi3GetBinary => fmi3GetBinary(c, none, 0, ptr::null_mut(), ptr::null_mut(), 0),
        Fmi3GetClock => fmi3GetClock(c, none, 0, ptr::null_mut()),
        Fmi3SetFloat64 => fmi3SetFloat64(c, &VR_U, 1, &0.5, 1),
        Fmi3SetInt32 => fmi3SetInt32(c, &VR_MODE, 1, &0, 1),
        Fmi3SetBoolean => fmi3SetBoolean(c, &VR_FLAG, 1, &1, 1),
        Fmi3SetInt64 => fmi3SetInt64(c, none, 0, ptr::null(), 0),
        Fmi3SetFloat32 => fmi3SetFloat32(c, none, 0, ptr::null(), 0),
        Fmi3SetInt8 => fmi3SetInt8(c, none, 0, ptr::null(), 0),
        Fmi3SetUInt8 => fmi3SetUInt8(c, none, 0, ptr::null(), 0),
        Fmi3SetInt16 => fmi3SetInt16(c, none, 0, ptr::null(), 0),
        Fmi3SetUInt16 => fmi3SetUInt16(c, none, 0, ptr::null(), 0),
        Fmi3SetUInt32 => fmi3SetUInt32(c, none, 0, ptr::null(), 0),
        Fmi3SetUInt64 => fmi3SetUInt64(c, none, 0, ptr::null(), 0),
        Fmi3SetString => fmi3SetString(c, none, 0, ptr::null(), 0),
        Fmi3SetBinary => fmi3SetBinary(c, none, 0, ptr::null(), ptr::null(), 0),
        Fmi3SetClock => fmi3SetClock(c, none, 0, ptr::null()),
        Fmi3GetNumberOfVariableDependencies => {
            // the test model's ModelStructure is empty: no output has
            // dependencies, so an unknown reference is the valid-looking call
            // that must fail for its reason, not for the state
            let mut n = 7usize;
            fmi3GetNumberOfVariableDependencies(c, VR_Y, &mut n)
        }
        Fmi3GetVariableDependencies => fmi3GetVariableDependencies(
            c,
            VR_Y,
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            0,
        ),
        Fmi3GetFMUState => {
            let mut st: fmi3FMUState = ptr::null_mut();
            let s = fmi3GetFMUState(c, &mut st);
            if !st.is_null() {
                fmi3FreeFMUState(c, &mut st);
            }
            s
        }
        Fmi3SetFMUState => {
            let (h, mut st) = helper_state3();
            let s = fmi3SetFMUState(c, st);
            fmi3FreeFMUState(h, &mut st);
            fmi3FreeInstance(h);
            s
        }
        Fmi3FreeFMUState => {
            let (h, mut st) = helper_state3();
            let s = fmi3FreeFMUState(c, &mut st);
            assert!(s != Fmi3Status::OK || st.is_null());
            if !st.is_null() {
                fmi3FreeFMUState(h, &mut st);
            }
            fmi3FreeInstance(h);
            s
        }
        Fmi3SerializedFMUStateSize => {
            let (h, mut st) = helper_state3();
            let mut size = 0usize;
            let s = fmi3SerializedFMUStateSize(c, st, &mut size);
            fmi3FreeFMUState(h, &mut st);
            fmi3FreeInstance(h);
            s
        }
        Fmi3SerializeFMUState => {
            let (h, mut st) = helper_state3();
            let mut size = 0usize;
            assert_eq!(fmi3SerializedFMUStateSize(h, st, &mut size), Fmi3Status::OK);
            let mut buf = vec![0u8; size];
            let s = fmi3SerializeFMUState(c, st, buf.as_mut_ptr(), size);
            fmi3FreeFMUState(h, &mut st);
            fmi3FreeInstance(h);
            s
        }
        Fmi3DeserializeFMUState => {
            let (h, mut st) = helper_state3();
            let mut size = 0usize;
            assert_eq!(fmi3SerializedFMUStateSize(h, st, &mut size), Fmi3Status::OK);
            let mut buf = vec![0u8; size];
            assert_eq!(
                fmi3SerializeFMUState(h, st, buf.as_mut_ptr(), size),
                Fmi3Status::OK
            );
            fmi3FreeFMUState(h, &mut st);
            fmi3FreeInstance(h);
            let mut out: fmi3FMUState = ptr::null_mut();
            let s = fmi3DeserializeFMUState(c, buf.as_ptr(), size, &mut out);
            if !out.is_null() {
                fmi3FreeFMUState(c, &mut out);
            }
            s
        }
        Fmi3GetDirectionalDerivative => {
            fmi3GetDirectionalDerivative(c, &VR_Z, 1, &VR_U, 1, &1.0, 1, &mut 0.0, 1)
        }
        Fmi3GetAdjointDerivative => {
            fmi3GetAdjointDerivative(c, &VR_Z, 1, &VR_U, 1, &1.0, 1, &mut 0.0, 1)
        }
        Fmi3EnterConfigurationMode => fmi3EnterConfigurationMode(c),
        Fmi3ExitConfigurationMode => fmi3ExitConfigurationMode(c),
        Fmi3GetIntervalDecimal => {
            fmi3GetIntervalDecimal(c, none, 0, ptr::null_mut(), ptr::null_mut())
        }
        Fmi3GetIntervalFraction => fmi3GetIntervalFraction(
            c,
            none,
            0,
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
        ),
        Fmi3GetShiftDecimal => fmi3GetShiftDecimal(c, none, 0, ptr::null_mut()),
        Fmi3GetShiftFraction => fmi3GetShiftFraction(c, none, 0, ptr::null_mut(), ptr::null_mut()),
        Fmi3SetIntervalDecimal => fmi3SetIntervalDecimal(c, none, 0, ptr::null()),
        Fmi3SetIntervalFraction => fmi3SetIntervalFraction(c, none, 0, ptr::null(), ptr::null()),
        Fmi3SetShiftDecimal => fmi3SetShiftDecimal(c, none, 0, ptr::null()),
        Fmi3SetShiftFraction => fmi3SetShiftFraction(c, none, 0, ptr::null(), ptr::null()),
        Fmi3EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(c),
        Fmi3UpdateDiscreteStates => {
            let mut b = [false; 5];
            let mut t = 0.0;
            let [b0, b1, b2, b3, b4] = &mut b;
            fmi3UpdateDiscreteStates(c, b0, b1, b2, b3, b4, &mut t)
        }
        Fmi3EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(c),
        Fmi3CompletedIntegratorStep => {
            let (mut a, mut b) = (false, false);
            fmi3CompletedIntegratorStep(c, 1, &mut a, &mut b)
        }
        Fmi3SetTime => fmi3SetTime(c, 0.0),
        Fmi3SetContinuousStates => fmi3SetContinuousStates(c, ptr::null(), 0),
        Fmi3GetContinuousStateDerivatives => {
            fmi3GetContinuousStateDerivatives(c, ptr::null_mut(), 0)
        }
        Fmi3GetEventIndicators => fmi3GetEventIndicators(c, ptr::null_mut(), 0),
        Fmi3GetContinuousStates => fmi3GetContinuousStates(c, ptr::null_mut(), 0),
        Fmi3GetNominalsOfContinuousStates => {
            fmi3GetNominalsOfContinuousStates(c, ptr::null_mut(), 0)
        }
        Fmi3GetNumberOfEventIndicators => fmi3GetNumberOfEventIndicators(c, &mut 0),
        Fmi3GetNumberOfContinuousStates => fmi3GetNumberOfContinuousStates(c, &mut 0),
        Fmi3EnterStepMode => fmi3EnterStepMode(c),
        Fmi3GetOutputDerivatives => fmi3GetOutputDerivatives(c, &VR_Y, 1, &1, &mut 0.0, 1),
        Fmi3DoStep => do_step_c(c, 0.0, 0.1).0,
        Fmi3ActivateModelPartition => fmi3ActivateModelPartition(c, 0, 0.0),
        _ => unreachable!("{f} is no instance function"),
    }
}

/// The state after an allowed call of `f` in `s` with [`invoke3`]'s arguments.
fn state_after(f: Func, s: MachineState) -> MachineState {
    use Func::*;
    match f {
        Fmi3EnterInitializationMode => MachineState::InitializationMode,
        Fmi3ExitInitializationMode | Fmi3DoStep | Fmi3SetFMUState => MachineState::StepComplete,
        Fmi3Terminate => MachineState::Terminated,
        Fmi3Reset => MachineState::Instantiated,
        _ => s,
    }
}

const REACHABLE: [MachineState; 6] = [
    MachineState::Instantiated,
    MachineState::InitializationMode,
    MachineState::StepComplete,
    MachineState::StepFailed,
    MachineState::Terminated,
    MachineState::Error,
];

#[test]
fn every_fmi3_function_in_every_reachable_state() {
    let mut checked = 0;
    for f in Func::of_api(Api::Fmi3) {
        if matches!(
            f,
            Func::Fmi3GetVersion
                | Func::Fmi3InstantiateModelExchange
                | Func::Fmi3InstantiateCoSimulation
                | Func::Fmi3InstantiateScheduledExecution
                | Func::Fmi3FreeInstance
        ) {
            continue;
        }
        for s in REACHABLE {
            // SAFETY: the layer's C functions called as an importer calls them: instances
            // they created, arrays valid for the lengths passed, NULL where tested.
            unsafe {
                let (c, logs) = reach3(s);
                let status = invoke3(c, f);
                let after = state_of(c);
                let errs = errors3(&logs);
                let ctx = format!("{} in {s}: {status:?}, {errs:?}", f.name());
                if let Some(why) = unsupported_reason(f) {
                    assert_eq!(status, Fmi3Status::Error, "{ctx}");
                    assert_eq!(after, MachineState::Error, "{ctx}");
                    assert_eq!(errs.len(), 1, "{ctx}");
                    let start = format!("{}: not supported: {why}", f.name());
                    assert!(errs[0].starts_with(&start), "{ctx}");
                } else if matches!(
                    f,
                    Func::Fmi3GetNumberOfVariableDependencies | Func::Fmi3GetVariableDependencies
                ) {
                    // allowed everywhere; y has no dependency list in the
                    // test model's (empty) ModelStructure
                    assert_eq!(status, Fmi3Status::Error, "{ctx}");
                    assert_eq!(errs.len(), 1, "{ctx}");
                    assert!(
                        errs[0].starts_with(&format!(
                            "{}: variable 'y' (vr {VR_Y}) is neither an output nor an initial unknown",
                            f.name()
                        )),
                        "{ctx}"
                    );
                } else if standard_table3(f).contains(letter(s)) {
                    assert_eq!(status, Fmi3Status::OK, "{ctx}");
                    assert!(errs.is_empty(), "{ctx}");
                    assert_eq!(after, state_after(f, s), "{ctx}");
                } else {
                    assert_eq!(status, Fmi3Status::Error, "{ctx}");
                    assert_eq!(after, MachineState::Error, "{ctx}");
                    let start = format!("{}: not allowed in state {s}, only in ", f.name());
                    assert_eq!(errs.len(), 1, "{ctx}");
                    assert!(errs[0].starts_with(&start), "{ctx}");
                    assert!(
                        errs[0]
                            .contains("(FMI 3.0 Co-Simulation state machine, without event mode)"),
                        "{ctx}"
                    );
                }
                fmi3FreeInstance(c);
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 70 * 6);
}

#[test]
fn version_and_other_interface_types() {
    // SAFETY: the layer's C functions called as an importer calls them: instances
    // they created, arrays valid for the lengths passed, NULL where tested.
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi3GetVersion()).to_str(),
            Ok("3.0")
        );
        static LINES: std::sync::Mutex<Vec<(i32, String, String)>> =
            std::sync::Mutex::new(Vec::new());
        unsafe extern "C" fn cb(
            env: *mut std::ffi::c_void,
            status: Fmi3Status,
            category: *const c_char,
            message: *const c_char,
        ) {
            assert_eq!(env as usize, 0x1234);
            let t = |p| std::ffi::CStr::from_ptr(p).to_string_lossy().into_owned();
            LINES
                .lock()
                .unwrap()
                .push((status as i32, t(category), t(message)));
        }
        let env = 0x1234 as *mut std::ffi::c_void;
        let tok = std::ffi::CString::new(token_a()).unwrap();
        let me = instantiate_model_exchange_with(
            entries(),
            c"me".as_ptr(),
            tok.as_ptr(),
            ptr::null(),
            0,
            1,
            env,
            Some(cb),
            None,
        );
        assert!(me.is_null());
        let se = fmi3InstantiateScheduledExecution(
            c"se".as_ptr(),
            tok.as_ptr(),
            ptr::null(),
            0,
            1,
            env,
            Some(cb),
            None,
            None,
            None,
        );
        assert!(se.is_null());
        // the calls traced (logging on), then the errors
        let mut lines = LINES.lock().unwrap().clone();
        lines.retain(|l| l.1 != "logCalls");
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert_eq!(lines[0].0, Fmi3Status::Error as i32);
        assert_eq!(lines[0].1, "logStatusError");
        assert!(
            lines[0]
                .2
                .starts_with("fmi3InstantiateModelExchange: the FMU"),
            "{lines:?}"
        );
        assert!(lines[0].2.contains("implements Co-Simulation only"));
        assert!(lines[1].2.starts_with(
            "fmi3InstantiateScheduledExecution: Scheduled Execution is not implemented"
        ));
        // NULL instance: error, nothing dereferenced
        assert_eq!(fmi3Terminate(ptr::null_mut()), Fmi3Status::Error);
        assert_eq!(fmi3EnterEventMode(ptr::null_mut()), Fmi3Status::Error);
        fmi3FreeInstance(ptr::null_mut());
    }
}

#[test]
fn instantiation_refusals() {
    // SAFETY: the layer's C functions called as an importer calls them: instances
    // they created, arrays valid for the lengths passed, NULL where tested.
    unsafe {
        let logs = new_logs();
        assert!(inst3(token_a(), &logs, true).is_null());
        let e = last_error3(&logs);
        assert!(
            e.starts_with(
                "fmi3InstantiateCoSimulation: eventModeUsed = true, but this FMU has no event mode"
            ),
            "{e}"
        );
        assert!(e.ends_with(crate::instance::NOT_INSTANTIATED3), "{e}");
        let logs = new_logs();
        assert!(inst3("{not-a-token}", &logs, false).is_null());
        let e = last_error3(&logs);
        assert!(
            e.starts_with(
                "fmi3InstantiateCoSimulation: instantiationToken \"{not-a-token}\" does not match"
            ),
            "{e}"
        );
        // the FMI 2.0 GUID is no FMI 3.0 token
        let logs = new_logs();
        assert!(inst3("{test-guid-a}", &logs, false).is_null());
        assert!(last_error3(&logs).contains("does not match"));
        // NULL token / name
        let logs = new_logs();
        let c = instantiate_co_simulation_with(
            entries(),
            c"x".as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
            Some(sink(&logs)),
        );
        assert!(c.is_null());
        assert!(last_error3(&logs)
            .starts_with("fmi3InstantiateCoSimulation: argument instantiationToken is NULL"));
        // the token is the FMI 3.0 XML's hash: the two test FMUs differ only
        // in their FMI 2.0 GUID, which the FMI 3.0 XML does not carry
        assert_eq!(instantiation_token(desc_b()), token_a());
        assert_ne!(instantiation_token(array_description()), token_a());
    }
}

#[test]
fn do_step_outputs_and_null_pointers() {
    // SAFETY: the layer's C functions called as an importer calls them: instances
    // they created, arrays valid for the lengths passed, NULL where tested.
    unsafe {
        let (c, logs) = reach3(MachineState::StepComplete);
        assert_eq!(fmi3SetFloat64(c, &VR_U, 1, &1.0, 1), Fmi3Status::OK);
        let (s, flags, last) = do_step_c(c, 0.0, 0.25);
        assert_eq!((s, flags, last), (Fmi3Status::OK, [false; 3], 0.25));
        let (s, _, last) = do_step_c(c, 0.25, 0.5);
        assert_eq!((s, last), (Fmi3Status::OK, 0.75));
        let mut y = 0.0;
        assert_eq!(fmi3GetFloat64(c, &VR_Y, 1, &mut y, 1), Fmi3Status::OK);
        assert!((y - (1.0 - (-0.75f64).exp())).abs() < 1e-12, "{y}");
        // time, readable through GetFloat64 at its own value reference
        let time_vr = crate::index::index3(desc_a())
            .unwrap()
            .view
            .time_value_reference;
        assert_eq!(time_vr, model_description::fmi3::TIME_VALUE_REFERENCE);
        let mut t = [0.0; 2];
        assert_eq!(
            fmi3GetFloat64(c, [time_vr, VR_Y].as_ptr(), 2, t.as_mut_ptr(), 2),
            Fmi3Status::OK
        );
        assert_eq!(t, [0.75, y]);
        // one NULL output: error, error state
        let (mut a, mut b, mut e) = (true, true, true);
        let s = fmi3DoStep(c, 0.75, 0.1, 0, &mut a, &mut b, &mut e, ptr::null_mut());
        assert_eq!(s, Fmi3Status::Error);
        assert_eq!(state_of(c), MachineState::Error);
        let err = last_error3(&logs);
        assert!(
            err.starts_with("fmi3DoStep: an output argument (eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime) is NULL"),
            "{err}"
        );
        fmi3FreeInstance(c);
        // a step at the wrong communication point: error, lastSuccessfulTime still written
        let (c, logs) = reach3(MachineState::StepComplete);
        let (s, _, last) = do_step_c(c, 1.0, 0.1);
        assert_eq!(s, Fmi3Status::Error);
        assert_eq!(last, 0.0);
        assert!(last_error3(&logs).starts_with("fmi3DoStep: "));
        fmi3FreeInstance(c);
    }
}

#[test]
fn enter_initialization_mode_takes_the_experiment() {
    // SAFETY: the layer's C functions called as an importer calls them: instances
    // they created, arrays valid for the lengths passed, NULL where tested.
    unsafe {
        let logs = new_logs();
        let c = inst3(token_a(), &logs, false);
        assert_eq!(
            fmi3EnterInitializationMode(c, 0, 0.0, 2.0, 1, 2.5),
            Fmi3Status::OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::OK);
        assert_eq!(do_step_c(c, 2.0, 0.25).2, 2.25);
        // past stopTime
        let (s, _, _) = do_step_c(c, 2.25, 1.0);
        assert_eq!(s, Fmi3Status::Error);
        assert!(last_error3(&logs).starts_with("fmi3DoStep: "));
        fmi3FreeInstance(c);
        // a bad experiment is refused and the instance stays instantiated? no:
        // it is an error (error state), with the FMI 3.0 name
        let logs = new_logs();
        let c = inst3(token_a(), &logs, false);
        assert_eq!(
            fmi3EnterInitializationMode(c, 0, 0.0, 1.0, 1, 0.5),
            Fmi3Status::Error
        );
        assert_eq!(state_of(c), MachineState::Error);
        assert!(last_error3(&logs).starts_with("fmi3EnterInitializationMode: "));
        assert_eq!(fmi3Reset(c), Fmi3Status::OK);
        assert_eq!(state_of(c), MachineState::Instantiated);
        fmi3FreeInstance(c);
    }
}

#[test]
fn fmu_state_serialization_round_trip3() {
    // SAFETY: the layer's C functions called as an importer calls them: instances
    // they created, arrays valid for the lengths passed, NULL where tested.
    unsafe {
        let (c, _) = reach3(MachineState::StepComplete);
        assert_eq!(fmi3SetFloat64(c, &VR_U, 1, &1.0, 1), Fmi3Status::OK);
        assert_eq!(do_step_c(c, 0.0, 0.1).0, Fmi3Status::OK);
        let mut st: fmi3FMUState = ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut st), Fmi3Status::OK);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(c, st, &mut size), Fmi3Status::OK);
        let mut buf = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(c, st, buf.as_mut_ptr(), size),
            Fmi3Status::OK
        );
        assert_eq!(fmi3FreeFMUState(c, &mut st), Fmi3Status::OK);
        assert!(st.is_null());
        let run = |c: fmi3Instance| {
            let mut out = Vec::new();
            let mut t = 0.1;
            for _ in 0..5 {
                assert_eq!(do_step_c(c, t, 0.1).0, Fmi3Status::OK);
                t += 0.1;
                let mut v = [0.0; 2];
                assert_eq!(
                    fmi3GetFloat64(c, [VR_Y, VR_Z].as_ptr(), 2, v.as_mut_ptr(), 2),
                    Fmi3Status::OK
                );
                out.extend(v.map(f64::to_bits));
            }
            out
        };
        let reference = run(c);
        // into another instance, through the bytes
        let (d, _) = reach3(MachineState::Instantiated);
        let mut st2: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(d, buf.as_ptr(), size, &mut st2),
            Fmi3Status::OK
        );
        assert_eq!(fmi3SetFMUState(d, st2), Fmi3Status::OK);
        assert_eq!(state_of(d), MachineState::StepComplete);
        assert_eq!(run(d), reference);
        assert_eq!(fmi3FreeFMUState(d, &mut st2), Fmi3Status::OK);
        // truncated bytes: error, nothing created
        let (e, logs) = reach3(MachineState::Instantiated);
        let mut st3: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(e, buf.as_ptr(), size - 1, &mut st3),
            Fmi3Status::Error
        );
        assert!(st3.is_null());
        assert!(last_error3(&logs).starts_with("fmi3DeserializeFMUState: "));
        for i in [c, d, e] {
            fmi3FreeInstance(i);
        }
    }
}

#[test]
fn fmi2_instance_refuses_fmi3_getters() {
    // an instance of fmi2Instantiate has no FMI 3.0 view
    let logs = new_logs();
    let mut i = Instance::instantiate(
        entries(),
        "i2",
        1,
        "{test-guid-a}",
        Some(sink(&logs)),
        false,
    )
    .unwrap();
    assert_eq!(i.setup_experiment(None, 0.0, None), Fmi2Status::OK);
    assert_eq!(i.enter_initialization_mode(), Fmi2Status::OK);
    let mut v = [0.0];
    assert_eq!(
        i.get_float64(Some(&[VR_U]), Some(&mut v)),
        Fmi2Status::Error
    );
    let e = logs.lock().unwrap().last().unwrap().2.clone();
    assert!(
        e.contains("FMI 3.0 functions need an instance of fmi3InstantiateCoSimulation"),
        "{e}"
    );
}

// ----- an array model, through Instance -----------------------------------------

// positions: 0 k, 1..3 u[1..3], 4..6 y[1..3], 7 e, 8 b, 9 n, 10 c
const VR_K: u32 = 0; // Real parameter tunable
const VR_UA: u32 = 1; // u[1] (u[2], u[3]: 2, 3), Real inputs
const VR_YA: u32 = 10; // y[1] (11, 12): outputs, y[i] = k*u[i] (+ u[1] for y[3])
const VR_E: u32 = 20; // Enumeration input (items 1..3)
const VR_B: u32 = 21; // Boolean input
const VR_NA: u32 = 22; // Integer input
const VR_C: u32 = 23; // Real calculated parameter c = 2k
const VR_TIME: u32 = model_description::fmi3::TIME_VALUE_REFERENCE; // FMI 3.0 time

fn array_description() -> &'static ModelDescription {
    static D: OnceLock<ModelDescription> = OnceLock::new();
    D.get_or_init(|| {
        use Causality::*;
        use Variability::*;
        let mut vars = vec![real(
            "k",
            VR_K,
            Parameter,
            Tunable,
            Some(Initial::Exact),
            Some(2.0),
        )];
        for i in 0..3u32 {
            vars.push(real(
                &format!("u[{}]", i + 1),
                VR_UA + i,
                Input,
                Continuous,
                None,
                Some(0.0),
            ));
        }
        for i in 0..3u32 {
            vars.push(real(
                &format!("y[{}]", i + 1),
                VR_YA + i,
                Output,
                Continuous,
                Some(Initial::Calculated),
                None,
            ));
        }
        vars.push(ScalarVariable {
            name: "e".into(),
            value_reference: VR_E,
            description: String::new(),
            causality: Input,
            variability: Discrete,
            initial: None,
            var_type: VarType::Enumeration {
                declared_type: "Choice".into(),
                start: Some(1),
                min: None,
                max: None,
            },
        });
        vars.push(boolean("b", VR_B, Input, Discrete, Some(false)));
        vars.push(integer("n", VR_NA, Input, Discrete, Some(4)));
        vars.push(real(
            "c",
            VR_C,
            CalculatedParameter,
            Tunable,
            Some(Initial::Calculated),
            None,
        ));
        let out = |pos: usize, deps: Vec<usize>| Unknown {
            index: pos + 1,
            dependencies: Some(deps),
        };
        ModelDescription {
            model_name: "Arrays".into(),
            guid: "{test-guid-arrays}".into(),
            log_categories: crate::log_categories(),
            variables: vars,
            model_structure: ModelStructure {
                outputs: vec![out(4, vec![2]), out(5, vec![3]), out(6, vec![2, 4])],
                derivatives: vec![],
                states: vec![],
                initial_unknowns: vec![
                    out(4, vec![1, 2]),
                    out(5, vec![1, 3]),
                    out(6, vec![1, 2, 4]),
                    out(10, vec![1]),
                ],
            },
            ..Default::default()
        }
    })
}

#[derive(Clone, Debug, PartialEq)]
struct Arrays {
    k: f64,
    u: [f64; 3],
    e: i32,
    b: bool,
    n: i32,
}

impl Arrays {
    fn new() -> Self {
        Arrays {
            k: 2.0,
            u: [0.0; 3],
            e: 1,
            b: false,
            n: 4,
        }
    }
}

impl FmuModel for Arrays {
    fn description(&self) -> &'static ModelDescription {
        array_description()
    }
    fn reset(&mut self) {
        *self = Arrays::new();
    }
    fn get_real(&mut self, vr: u32) -> f64 {
        match vr {
            VR_K => self.k,
            1..=3 => self.u[vr as usize - 1],
            10 | 11 => self.k * self.u[vr as usize - 10],
            12 => self.k * self.u[2] + self.u[0],
            VR_C => 2.0 * self.k,
            _ => unreachable!("vr {vr}"),
        }
    }
    fn get_integer(&mut self, vr: u32) -> i32 {
        match vr {
            VR_E => self.e,
            VR_NA => self.n,
            _ => unreachable!("vr {vr}"),
        }
    }
    fn get_boolean(&mut self, vr: u32) -> bool {
        assert_eq!(vr, VR_B);
        self.b
    }
    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult {
        match vr {
            VR_K => self.k = value,
            1..=3 => {
                if value > 1e3 {
                    return Err(crate::model::ModelError::error(format!(
                        "u = {value} is too large"
                    )));
                }
                self.u[vr as usize - 1] = value
            }
            _ => unreachable!("vr {vr}"),
        }
        Ok(())
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult {
        match vr {
            VR_E => {
                if !(1..=3).contains(&value) {
                    return Err(crate::model::ModelError::error(format!(
                        "{value} is no item of Choice"
                    )));
                }
                self.e = value
            }
            VR_NA => self.n = value,
            _ => unreachable!("vr {vr}"),
        }
        Ok(())
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> ModelResult {
        assert_eq!(vr, VR_B);
        self.b = value;
        Ok(())
    }
    fn setup_experiment(&mut self, _: Option<f64>, _: f64, _: Option<f64>) {}
    fn exit_initialization_mode(&mut self, _: &mut dyn ModelLog) -> ModelResult {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut dyn ModelLog) -> ModelResult {
        Ok(())
    }
    fn clone_model(&self) -> Box<dyn FmuModel> {
        Box::new(self.clone())
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        for v in [self.k, self.u[0], self.u[1], self.u[2]] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&self.e.to_le_bytes());
        out.extend_from_slice(&self.n.to_le_bytes());
        out.push(self.b as u8);
    }
    fn deserialize(&mut self, bytes: &[u8]) -> ModelResult {
        let f = |i: usize| f64::from_le_bytes(bytes[8 * i..8 * i + 8].try_into().unwrap());
        let n = |i: usize| i32::from_le_bytes(bytes[32 + 4 * i..36 + 4 * i].try_into().unwrap());
        *self = Arrays {
            k: f(0),
            u: [f(1), f(2), f(3)],
            e: n(0),
            n: n(1),
            b: bytes[40] != 0,
        };
        Ok(())
    }
}

fn array_entries() -> &'static [FmuEntry] {
    fn make() -> Box<dyn FmuModel> {
        Box::new(Arrays::new())
    }
    static E: [FmuEntry; 1] = [FmuEntry {
        description: array_description,
        instantiate: make,
    }];
    &E
}

fn arrays(state: MachineState) -> (Instance, Logs) {
    let logs = new_logs();
    let token = instantiation_token(array_description());
    let mut i = Instance::instantiate3(
        array_entries(),
        "arr",
        &token,
        false,
        Some(sink(&logs)),
        false,
    )
    .expect("instantiate3");
    if state != MachineState::Instantiated {
        assert_eq!(
            i.enter_initialization_mode3(None, 0.0, None),
            Fmi2Status::OK
        );
    }
    if state == MachineState::StepComplete {
        assert_eq!(i.exit_initialization_mode(), Fmi2Status::OK);
    }
    assert_eq!(i.state(), state);
    (i, logs)
}

/// Every value of the model as bits (to check that rejected calls change nothing).
fn snapshot(i: &mut Instance) -> Vec<u64> {
    let mut r = [0.0; 9];
    assert_eq!(
        i.get_float64(Some(&[VR_K, VR_UA, VR_YA, VR_C, VR_TIME]), Some(&mut r[..])),
        Fmi2Status::OK
    );
    let mut e = [0i64];
    assert_eq!(i.get_int64(Some(&[VR_E]), Some(&mut e)), Fmi2Status::OK);
    let mut n = [0i32];
    assert_eq!(i.get_int32(Some(&[VR_NA]), Some(&mut n)), Fmi2Status::OK);
    let mut b = [false];
    assert_eq!(i.get_boolean3(Some(&[VR_B]), Some(&mut b)), Fmi2Status::OK);
    let mut out: Vec<u64> = r.iter().map(|x| x.to_bits()).collect();
    out.extend([e[0] as u64, n[0] as u64, b[0] as u64]);
    out
}

fn expect_error(i: &mut Instance, logs: &Logs, status: Fmi2Status, start: &str) {
    assert_eq!(status, Fmi2Status::Error, "{:?}", logs.lock().unwrap());
    assert_eq!(i.state(), MachineState::Error);
    let e = last_error3(logs);
    assert!(e.starts_with(start), "expected {start:?}, got {e:?}");
}

#[test]
fn the_array_model_has_the_expected_view() {
    let ix = crate::index::index3(array_description()).unwrap();
    let names: Vec<(&str, u32, usize)> = ix
        .view
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v.value_reference, v.len()))
        .collect();
    assert_eq!(
        names,
        [
            ("k", VR_K, 1),
            ("u", VR_UA, 3),
            ("y", VR_YA, 3),
            ("e", VR_E, 1),
            ("b", VR_B, 1),
            ("n", VR_NA, 1),
            ("c", VR_C, 1)
        ]
    );
    assert_eq!(ix.view.time_value_reference, VR_TIME);
}

#[test]
fn arrays_get_and_set() {
    let (mut i, logs) = arrays(MachineState::StepComplete);
    assert_eq!(
        i.set_float64(Some(&[VR_UA]), Some(&[1.0, 2.0, 3.0])),
        Fmi2Status::OK
    );
    let mut v = [0.0; 7];
    assert_eq!(
        i.get_float64(Some(&[VR_YA, VR_K, VR_UA]), Some(&mut v)),
        Fmi2Status::OK
    );
    assert_eq!(v, [2.0, 4.0, 7.0, 2.0, 1.0, 2.0, 3.0]);
    // the FMI 2.0 references of elements 2..n are no FMI 3.0 references
    let mut one = [0.0];
    let s = i.get_float64(Some(&[VR_UA + 1]), Some(&mut one));
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3GetFloat64: unknown value reference 2 for a variable of type Float64",
    );
    assert!(errors3(&logs).len() == 1);
}

#[test]
fn count_mismatch_is_an_error() {
    for n in [2usize, 4] {
        let (mut i, logs) = arrays(MachineState::StepComplete);
        let mut v = vec![0.0; n];
        let s = i.get_float64(Some(&[VR_UA]), Some(&mut v));
        expect_error(
            &mut i,
            &logs,
            s,
            &format!("fmi3GetFloat64: nValues = {n}, but the value references address 3 values"),
        );
        let (mut i, logs) = arrays(MachineState::StepComplete);
        let before = snapshot(&mut i);
        let v = vec![5.0; n];
        let s = i.set_float64(Some(&[VR_UA]), Some(&v));
        let after = {
            // read what is there even in the error state (getters allowed)
            snapshot(&mut i)
        };
        assert_eq!(before, after, "a rejected set changes nothing");
        expect_error(
            &mut i,
            &logs,
            s,
            &format!("fmi3SetFloat64: nValues = {n}, but the value references address 3 values"),
        );
    }
}

#[test]
fn wrong_types_are_refused() {
    type Case = (&'static str, fn(&mut Instance) -> Fmi2Status);
    let cases: [Case; 8] = [
        (
            "fmi3GetInt32: variable 'u' (vr 1, 3 elements) is of type Float64, not Int32",
            |i| i.get_int32(Some(&[VR_UA]), Some(&mut [0; 3])),
        ),
        (
            "fmi3GetInt32: variable 'e' (vr 20) is of type Enumeration, not Int32",
            |i| i.get_int32(Some(&[VR_E]), Some(&mut [0])),
        ),
        (
            "fmi3SetInt32: variable 'e' (vr 20) is of type Enumeration, not Int32",
            |i| i.set_int32(Some(&[VR_E]), Some(&[2])),
        ),
        (
            "fmi3GetInt64: variable 'n' (vr 22) is of type Int32, not Enumeration",
            |i| i.get_int64(Some(&[VR_NA]), Some(&mut [0])),
        ),
        (
            "fmi3SetInt64: variable 'n' (vr 22) is of type Int32, not Enumeration",
            |i| i.set_int64(Some(&[VR_NA]), Some(&[2])),
        ),
        (
            "fmi3GetBoolean: variable 'k' (vr 0) is of type Float64, not Boolean",
            |i| i.get_boolean3(Some(&[VR_K]), Some(&mut [false])),
        ),
        (
            "fmi3SetFloat64: variable 'b' (vr 21) is of type Boolean, not Float64",
            |i| i.set_float64(Some(&[VR_B]), Some(&[1.0])),
        ),
        (
            "fmi3GetInt32: variable 'time' (vr 1000000) is of type Float64, not Int32",
            |i| i.get_int32(Some(&[VR_TIME]), Some(&mut [0])),
        ),
    ];
    for (msg, call) in cases {
        let (mut i, logs) = arrays(MachineState::StepComplete);
        let s = call(&mut i);
        expect_error(&mut i, &logs, s, msg);
    }
    // types without variables: named by the function, the variable's real type given
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let s = i.no_variables_of_type(Func::Fmi3GetUInt8, "UInt8", Some(&[VR_UA]), 3, true);
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3GetUInt8: variable 'u' (vr 1, 3 elements) is of type Float64, not UInt8 (this FMU has no UInt8 variables)",
    );
    let (mut i, _) = arrays(MachineState::StepComplete);
    assert_eq!(
        i.no_variables_of_type(Func::Fmi3SetString, "String", Some(&[]), 0, false),
        Fmi2Status::OK
    );
    // no value reference but values: the count is wrong
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let s = i.no_variables_of_type(Func::Fmi3GetInt8, "Int8", Some(&[]), 2, true);
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3GetInt8: nValues = 2, but the value references address 0 values (an array counts all its elements)",
    );
}

#[test]
fn enumerations_only_through_int64() {
    let (mut i, logs) = arrays(MachineState::StepComplete);
    assert_eq!(i.set_int64(Some(&[VR_E]), Some(&[3])), Fmi2Status::OK);
    let mut e = [0i64];
    assert_eq!(i.get_int64(Some(&[VR_E]), Some(&mut e)), Fmi2Status::OK);
    assert_eq!(e, [3]);
    let before = snapshot(&mut i);
    for big in [i64::from(i32::MAX) + 1, i64::from(i32::MIN) - 1, i64::MAX] {
        let (mut j, logs) = arrays(MachineState::StepComplete);
        let s = j.set_int64(Some(&[VR_E]), Some(&[big]));
        expect_error(
            &mut j,
            &logs,
            s,
            &format!(
                "fmi3SetInt64: value {big} of variable 'e' (vr 20) is no item of the Enumeration"
            ),
        );
        let mut e = [0i64];
        assert_eq!(j.get_int64(Some(&[VR_E]), Some(&mut e)), Fmi2Status::OK);
        assert_eq!(e, [1], "unchanged");
    }
    assert_eq!(before, snapshot(&mut i));
    assert!(errors3(&logs).is_empty());
}

#[test]
fn time_is_readable_and_not_settable() {
    let (mut i, logs) = arrays(MachineState::StepComplete);
    assert_eq!(
        i.do_step3(0.0, 0.5, false, outs(&mut [false; 3], &mut 0.0)),
        Fmi2Status::OK
    );
    let mut t = [0.0];
    assert_eq!(
        i.get_float64(Some(&[VR_TIME]), Some(&mut t)),
        Fmi2Status::OK
    );
    assert_eq!(t, [0.5]);
    let before = snapshot(&mut i);
    let s = i.set_float64(Some(&[VR_K, VR_TIME]), Some(&[3.0, 1.0]));
    let after = snapshot(&mut i);
    assert_eq!(before, after);
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3SetFloat64: variable 'time' (vr 1000000) is the independent variable and cannot be set; nothing was set",
    );
}

fn outs<'a>(flags: &'a mut [bool; 3], last: &'a mut f64) -> StepOutputs<'a> {
    let [a, b, c] = flags;
    StepOutputs {
        event_handling_needed: Some(a),
        terminate_simulation: Some(b),
        early_return: Some(c),
        last_successful_time: Some(last),
    }
}

#[test]
fn unknown_references_and_null_arguments() {
    type Case = (&'static str, fn(&mut Instance) -> Fmi2Status);
    let cases: [Case; 7] = [
        (
            "fmi3GetFloat64: unknown value reference 99 for a variable of type Float64",
            |i| i.get_float64(Some(&[99]), Some(&mut [0.0])),
        ),
        (
            "fmi3SetInt64: unknown value reference 99 for a variable of type Enumeration",
            |i| i.set_int64(Some(&[99]), Some(&[1])),
        ),
        ("fmi3GetFloat64: argument valueReferences is NULL", |i| {
            i.get_float64(None, Some(&mut [0.0]))
        }),
        ("fmi3GetFloat64: argument values is NULL", |i| {
            i.get_float64(Some(&[VR_K]), None)
        }),
        ("fmi3SetBoolean: argument values is NULL", |i| {
            i.set_boolean3(Some(&[VR_B]), None)
        }),
        ("fmi3SetInt32: argument valueReferences is NULL", |i| {
            i.set_int32(None, Some(&[1]))
        }),
        (
            "fmi3GetNumberOfVariableDependencies: argument nDependencies is NULL",
            |i| i.number_of_variable_dependencies(VR_YA, None),
        ),
    ];
    for (msg, call) in cases {
        let (mut i, logs) = arrays(MachineState::StepComplete);
        let before = snapshot(&mut i);
        let s = call(&mut i);
        assert_eq!(before, snapshot(&mut i), "{msg}");
        expect_error(&mut i, &logs, s, msg);
    }
}

#[test]
fn c_bool_bytes() {
    let (mut i, _) = arrays(MachineState::StepComplete);
    assert_eq!(i.set_boolean3(Some(&[VR_B]), Some(&[1])), Fmi2Status::OK);
    let mut b = [false];
    assert_eq!(i.get_boolean3(Some(&[VR_B]), Some(&mut b)), Fmi2Status::OK);
    assert_eq!(b, [true]);
    for byte in [2u8, 255] {
        let (mut i, logs) = arrays(MachineState::StepComplete);
        let s = i.set_boolean3(Some(&[VR_B]), Some(&[byte]));
        expect_error(
            &mut i,
            &logs,
            s,
            &format!("fmi3SetBoolean: value {byte} of variable 'b' (vr 21) is not a C bool (0 or 1); nothing was set"),
        );
        let mut b = [true];
        assert_eq!(i.get_boolean3(Some(&[VR_B]), Some(&mut b)), Fmi2Status::OK);
        assert_eq!(b, [false]);
    }
}

#[test]
fn rejected_sets_change_nothing() {
    // a bad value in the middle, then a model refusal in the last element
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let before = snapshot(&mut i);
    let s = i.set_float64(Some(&[VR_K, VR_UA]), Some(&[5.0, 1.0, f64::NAN, 2.0]));
    assert_eq!(before, snapshot(&mut i));
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3SetFloat64: value NaN of variable 'u[2]' (vr 2) is not finite; nothing was set",
    );
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let before = snapshot(&mut i);
    let s = i.set_float64(Some(&[VR_K, VR_UA]), Some(&[5.0, 1.0, 2.0, 1e6]));
    assert_eq!(before, snapshot(&mut i), "rolled back");
    expect_error(&mut i, &logs, s, "fmi3SetFloat64: u = 1000000 is too large");
    // an Enumeration item the model refuses, after an accepted one
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let before = snapshot(&mut i);
    let s = i.set_int64(Some(&[VR_E, VR_E]), Some(&[2, 7]));
    assert_eq!(before, snapshot(&mut i));
    expect_error(&mut i, &logs, s, "fmi3SetInt64: 7 is no item of Choice");
    // causality: an output cannot be set, named by its element
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let before = snapshot(&mut i);
    let s = i.set_float64(Some(&[VR_UA, VR_YA]), Some(&[1.0; 6]));
    assert_eq!(before, snapshot(&mut i));
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3SetFloat64: variable 'y[1]' (vr 10, causality output",
    );
}

fn dependencies(i: &mut Instance, vr: u32) -> Vec<(usize, u32, usize, Fmi3DependencyKind)> {
    let mut n = 0;
    assert_eq!(
        i.number_of_variable_dependencies(vr, Some(&mut n)),
        Fmi2Status::OK
    );
    let mut ed = vec![usize::MAX; n];
    let mut ind = vec![u32::MAX; n];
    let mut ie = vec![usize::MAX; n];
    let mut k = vec![Fmi3DependencyKind::Independent; n];
    let out = (
        Some(&mut ed[..]),
        Some(&mut ind[..]),
        Some(&mut ie[..]),
        Some(&mut k[..]),
    );
    assert_eq!(
        i.variable_dependencies(vr, out.0, out.1, out.2, out.3, n),
        Fmi2Status::OK
    );
    (0..n).map(|j| (ed[j], ind[j], ie[j], k[j])).collect()
}

#[test]
fn variable_dependencies_per_element() {
    use Fmi3DependencyKind::*;
    for state in [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
    ] {
        let (mut i, logs) = arrays(state);
        // outputs: ModelStructure <Outputs> (y[1] <- u[1], y[2] <- u[2], y[3] <- u[1], u[3])
        assert_eq!(
            dependencies(&mut i, VR_YA),
            [
                (1, VR_UA, 1, Dependent),
                (2, VR_UA, 2, Dependent),
                (3, VR_UA, 1, Dependent),
                (3, VR_UA, 3, Dependent)
            ]
        );
        // a calculated parameter: <InitialUnknowns> (c <- k, tunable), a scalar: element 0
        assert_eq!(dependencies(&mut i, VR_C), [(0, VR_K, 0, Tunable)]);
        assert!(errors3(&logs).is_empty());
    }
    // an input has none to report
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let s = i.number_of_variable_dependencies(VR_UA, Some(&mut 0));
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3GetNumberOfVariableDependencies: variable 'u' (vr 1, 3 elements) is neither an output nor an initial unknown",
    );
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let s = i.number_of_variable_dependencies(VR_TIME, Some(&mut 0));
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3GetNumberOfVariableDependencies: unknown value reference 1000000",
    );
    // wrong nDependencies, NULL arrays
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let mut a = [0usize; 3];
    let mut b = [0u32; 3];
    let mut c = [0usize; 3];
    let mut d = [Independent; 3];
    let s = i.variable_dependencies(
        VR_YA,
        Some(&mut a),
        Some(&mut b),
        Some(&mut c),
        Some(&mut d),
        3,
    );
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3GetVariableDependencies: nDependencies = 3, but the variable with vr 10 has 4",
    );
    let (mut i, logs) = arrays(MachineState::StepComplete);
    let s = i.variable_dependencies(VR_C, None, None, None, None, 1);
    expect_error(
        &mut i,
        &logs,
        s,
        "fmi3GetVariableDependencies: argument one of the dependency arrays is NULL",
    );
}

#[test]
fn discarded_step_reports_the_last_successful_time() {
    let logs = new_logs();
    let mut i =
        Instance::instantiate3(entries(), "d", token_a(), false, Some(sink(&logs)), true).unwrap();
    assert_eq!(
        i.enter_initialization_mode3(None, 0.0, None),
        Fmi2Status::OK
    );
    assert_eq!(i.exit_initialization_mode(), Fmi2Status::OK);
    let (mut f, mut last) = ([true; 3], -1.0);
    assert_eq!(
        i.do_step3(0.0, 0.5, false, outs(&mut f, &mut last)),
        Fmi2Status::OK
    );
    assert_eq!((f, last), ([false; 3], 0.5));
    assert_eq!(i.set_int32(Some(&[VR_MODE]), Some(&[2])), Fmi2Status::OK);
    let (mut f, mut last) = ([true; 3], -1.0);
    assert_eq!(
        i.do_step3(0.5, 0.5, false, outs(&mut f, &mut last)),
        Fmi2Status::Discard
    );
    assert_eq!((f, last), ([false; 3], 0.5));
    assert_eq!(i.state(), MachineState::StepFailed);
    let l = logs.lock().unwrap();
    let discard = l
        .iter()
        .find(|m| m.0 == Fmi2Status::Discard)
        .expect("a discard line");
    assert!(
        discard.2.starts_with(
            "fmi3DoStep: the step from t = 0.5 over h = 0.5 was discarded: forced discard"
        ),
        "{discard:?}"
    );
    assert!(discard.2.contains("fmi3Terminate"), "{discard:?}");
    assert_eq!(discard.1, LogCategory::StatusWarning);
    // calls are traced under their FMI 3.0 names
    assert!(l
        .iter()
        .any(|m| m.2.starts_with("fmi3EnterInitializationMode(")
            || m.2.starts_with("fmi3EnterInitializationMode:")));
    assert!(!l.iter().any(|m| m.2.starts_with("fmi2")), "{l:?}");
}
