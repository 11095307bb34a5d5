//! The C ABI of FMI 3.0: every function of `fmi3Functions.h` (FMI 3.0
//! standard, sections 2.3, 3.2, 4.2 and 5.2) with its C name and signature.
//! As in [`crate::abi`], none is exported from here: [`crate::export_fmi3!`]
//! defines the `#[no_mangle]` symbols in the library that builds the FMU
//! binary and forwards to these (`fmi3InstantiateCoSimulation` to
//! [`instantiate_co_simulation_with`] with that library's registry).
//!
//! Each function checks the instance pointer, turns pointers and lengths
//! into the `Option`s and slices of [`Instance`] and runs inside
//! `catch_unwind` ([`crate::abi`]'s `call`). Functions FMI 3.0 shares with
//! FMI 2.0 (FMU state, reset, terminate, ...) are FMI 2.0's, named in the
//! log by their FMI 3.0 names. Model Exchange and Scheduled Execution
//! instantiation return NULL with a message; the functions of features this
//! FMU does not have answer `fmi3Error` with the reason.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::abi::{self, c_text, call, in_slice, out_slice, Component, COMPONENT_MAGIC};
use super::instance::{instantiate_failed, DependencyArrays, Instance, StepOutputs};
use super::logging::{C3LogSink, LogSink, Logger};
use super::model::FmuEntry;
use super::state::{Api, Func};
use super::types::*;

/// Why the functions of features this FMU lacks fail.
const NO_EVENT_MODE: &str =
    "this FMU has no event mode (hasEventMode=\"false\"; instantiate with eventModeUsed = false)";
const NO_CLOCKS: &str = "this FMU has no clocks";
const NO_CONFIGURATION: &str = "this FMU has no structural parameters, so no configuration mode";
const NO_MODEL_EXCHANGE: &str =
    "this FMU implements Co-Simulation only; Model Exchange functions do not apply";

/// `fmi3GetVersion`: `"3.0"`.
pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`.
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3BooleanIn,
    nCategories: usize,
    categories: *const fmi3String,
) -> Fmi3Status {
    abi::fmi2SetDebugLogging(
        instance,
        c_int::from(loggingOn != 0),
        nCategories,
        categories,
    )
    .into()
}

/// A failed instantiation of another interface type: the reason logged
/// through the importer's callback, NULL.
unsafe fn refuse_instantiation(
    logMessage: Option<fmi3LogMessageCallback>,
    env: fmi3InstanceEnvironment,
    func: Func,
    reason: &str,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let sink = logMessage.map(|l| Box::new(C3LogSink::new(l, env)) as Box<dyn LogSink>);
        let mut logger = Logger::for_api(sink, true, Api::Fmi3);
        logger.begin(func);
        logger.error(format_args!(
            "{reason}; no instance was created (NULL); use fmi3InstantiateCoSimulation"
        ));
    }));
    ptr::null_mut()
}

/// `fmi3InstantiateModelExchange`: NULL (Co-Simulation only).
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3BooleanIn,
    _loggingOn: fmi3BooleanIn,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    refuse_instantiation(
        logMessage,
        instanceEnvironment,
        Func::Fmi3InstantiateModelExchange,
        "Model Exchange is not implemented (the modelDescription.xml has no <ModelExchange>)",
    )
}

/// `fmi3InstantiateScheduledExecution`: NULL (Co-Simulation only).
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3BooleanIn,
    _loggingOn: fmi3BooleanIn,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    _clockUpdate: Option<fmi3ClockUpdateCallback>,
    _lockPreemption: Option<fmi3LockPreemptionCallback>,
    _unlockPreemption: Option<fmi3UnlockPreemptionCallback>,
) -> fmi3Instance {
    refuse_instantiation(
        logMessage,
        instanceEnvironment,
        Func::Fmi3InstantiateScheduledExecution,
        "Scheduled Execution is not implemented (the modelDescription.xml has no <ScheduledExecution>)",
    )
}

/// `fmi3InstantiateCoSimulation` over `entries`. `sink` replaces the C
/// callback (tests). Early return and intermediate variables are not used
/// (`earlyReturnAllowed` is accepted and never acted on; the FMU never
/// returns early); `eventModeUsed = true` is refused.
pub unsafe fn instantiate_co_simulation_with(
    entries: &[FmuEntry],
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3BooleanIn,
    loggingOn: fmi3BooleanIn,
    eventModeUsed: fmi3BooleanIn,
    _earlyReturnAllowed: fmi3BooleanIn,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    _intermediateUpdate: Option<fmi3IntermediateUpdateCallback>,
    sink: Option<Box<dyn LogSink>>,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let sink = sink.or_else(|| {
            logMessage.map(|l| Box::new(C3LogSink::new(l, instanceEnvironment)) as Box<dyn LogSink>)
        });
        let logging_on = loggingOn != 0;
        let (Some(name), Some(token)) = (c_text(instanceName), c_text(instantiationToken)) else {
            let mut logger = Logger::for_api(sink, logging_on, Api::Fmi3);
            let what = if instanceName.is_null() {
                "instanceName"
            } else {
                "instantiationToken"
            };
            instantiate_failed(&mut logger, format_args!("argument {what} is NULL"));
            return ptr::null_mut();
        };
        match Instance::instantiate3(entries, &name, &token, eventModeUsed != 0, sink, logging_on) {
            Some(inst) => Box::into_raw(Box::new(Component {
                magic: COMPONENT_MAGIC,
                inst,
            })) as fmi3Instance,
            None => ptr::null_mut(),
        }
    }));
    result.unwrap_or(ptr::null_mut())
}

/// `fmi3FreeInstance`: NULL is a no-op.
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    abi::fmi2FreeInstance(instance)
}

/// `fmi3EnterInitializationMode`: the experiment, then initialization mode.
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3BooleanIn,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3BooleanIn,
    stopTime: fmi3Float64,
) -> Fmi3Status {
    call(instance, Func::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode3(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
    .into()
}

/// `fmi3ExitInitializationMode`: then step mode (no event mode).
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> Fmi3Status {
    abi::fmi2ExitInitializationMode(instance).into()
}

/// `fmi3Terminate`.
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> Fmi3Status {
    abi::fmi2Terminate(instance).into()
}

/// `fmi3Reset`.
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> Fmi3Status {
    abi::fmi2Reset(instance).into()
}

/// A function of a feature this FMU does not have: `fmi3Error`, `why` logged.
unsafe fn unsupported(instance: fmi3Instance, func: Func, why: &str) -> Fmi3Status {
    call(instance, func, |inst| inst.unsupported(func, why)).into()
}

/// `fmi3EnterEventMode`: not supported.
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> Fmi3Status {
    unsupported(instance, Func::Fmi3EnterEventMode, NO_EVENT_MODE)
}

// ----- getters and setters ------------------------------------------------

/// `fmi3GetFloat64`.
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::GetReal, |inst| {
        inst.get_float64(
            in_slice(valueReferences, nValueReferences),
            out_slice(values, nValues),
        )
    })
    .into()
}

/// `fmi3GetInt32`.
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::GetInteger, |inst| {
        inst.get_int32(
            in_slice(valueReferences, nValueReferences),
            out_slice(values, nValues),
        )
    })
    .into()
}

/// `fmi3GetInt64` (the Enumerations).
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::Fmi3GetInt64, |inst| {
        inst.get_int64(
            in_slice(valueReferences, nValueReferences),
            out_slice(values, nValues),
        )
    })
    .into()
}

/// `fmi3GetBoolean`.
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::GetBoolean, |inst| {
        inst.get_boolean3(
            in_slice(valueReferences, nValueReferences),
            out_slice(values, nValues),
        )
    })
    .into()
}

/// `fmi3SetFloat64`.
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::SetReal, |inst| {
        inst.set_float64(
            in_slice(valueReferences, nValueReferences),
            in_slice(values, nValues),
        )
    })
    .into()
}

/// `fmi3SetInt32`.
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::SetInteger, |inst| {
        inst.set_int32(
            in_slice(valueReferences, nValueReferences),
            in_slice(values, nValues),
        )
    })
    .into()
}

/// `fmi3SetInt64` (the Enumerations).
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::Fmi3SetInt64, |inst| {
        inst.set_int64(
            in_slice(valueReferences, nValueReferences),
            in_slice(values, nValues),
        )
    })
    .into()
}

/// `fmi3SetBoolean` (each value a C `bool` byte).
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3BooleanIn,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::SetBoolean, |inst| {
        inst.set_boolean3(
            in_slice(valueReferences, nValueReferences),
            in_slice(values, nValues),
        )
    })
    .into()
}

/// The getters and setters of types this FMU has no variable of: no value
/// reference is OK, any is an error naming the variable's real type.
macro_rules! no_variables_of_type {
    ($($name:ident, $func:ident, $type:literal, $value:ty;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: this FMU has no ", $type, " variables.")]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: $value,
            nValues: usize,
        ) -> Fmi3Status {
            call(instance, Func::$func, |inst| {
                inst.no_variables_of_type(
                    Func::$func,
                    $type,
                    in_slice(valueReferences, nValueReferences),
                    nValues,
                    nValues == 0 || !values.is_null(),
                )
            })
            .into()
        }
    )*};
}

no_variables_of_type! {
    fmi3GetFloat32, Fmi3GetFloat32, "Float32", *mut fmi3Float32;
    fmi3GetInt8, Fmi3GetInt8, "Int8", *mut fmi3Int8;
    fmi3GetUInt8, Fmi3GetUInt8, "UInt8", *mut fmi3UInt8;
    fmi3GetInt16, Fmi3GetInt16, "Int16", *mut fmi3Int16;
    fmi3GetUInt16, Fmi3GetUInt16, "UInt16", *mut fmi3UInt16;
    fmi3GetUInt32, Fmi3GetUInt32, "UInt32", *mut fmi3UInt32;
    fmi3GetUInt64, Fmi3GetUInt64, "UInt64", *mut fmi3UInt64;
    fmi3GetString, Fmi3GetString, "String", *mut fmi3String;
    fmi3SetFloat32, Fmi3SetFloat32, "Float32", *const fmi3Float32;
    fmi3SetInt8, Fmi3SetInt8, "Int8", *const fmi3Int8;
    fmi3SetUInt8, Fmi3SetUInt8, "UInt8", *const fmi3UInt8;
    fmi3SetInt16, Fmi3SetInt16, "Int16", *const fmi3Int16;
    fmi3SetUInt16, Fmi3SetUInt16, "UInt16", *const fmi3UInt16;
    fmi3SetUInt32, Fmi3SetUInt32, "UInt32", *const fmi3UInt32;
    fmi3SetUInt64, Fmi3SetUInt64, "UInt64", *const fmi3UInt64;
    fmi3SetString, Fmi3SetString, "String", *const fmi3String;
}

/// `fmi3GetBinary`: this FMU has no Binary variables.
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::Fmi3GetBinary, |inst| {
        inst.no_variables_of_type(
            Func::Fmi3GetBinary,
            "Binary",
            in_slice(valueReferences, nValueReferences),
            nValues,
            nValues == 0 || !values.is_null(),
        )
    })
    .into()
}

/// `fmi3SetBinary`: this FMU has no Binary variables.
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> Fmi3Status {
    call(instance, Func::Fmi3SetBinary, |inst| {
        inst.no_variables_of_type(
            Func::Fmi3SetBinary,
            "Binary",
            in_slice(valueReferences, nValueReferences),
            nValues,
            nValues == 0 || !values.is_null(),
        )
    })
    .into()
}

/// `fmi3GetClock`: not supported (no clocks).
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3GetClock, NO_CLOCKS)
}

/// `fmi3SetClock`: not supported (no clocks).
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _values: *const fmi3Clock,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3SetClock, NO_CLOCKS)
}

// ----- variable dependencies ----------------------------------------------

/// `fmi3GetNumberOfVariableDependencies`.
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> Fmi3Status {
    call(
        instance,
        Func::Fmi3GetNumberOfVariableDependencies,
        |inst| inst.number_of_variable_dependencies(valueReference, nDependencies.as_mut()),
    )
    .into()
}

/// `fmi3GetVariableDependencies`.
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut Fmi3DependencyKind,
    nDependencies: usize,
) -> Fmi3Status {
    call(instance, Func::Fmi3GetVariableDependencies, |inst| {
        let out = DependencyArrays {
            element_indices_of_dependent: out_slice(elementIndicesOfDependent, nDependencies),
            independents: out_slice(independents, nDependencies),
            element_indices_of_independents: out_slice(elementIndicesOfIndependents, nDependencies),
            dependency_kinds: out_slice(dependencyKinds, nDependencies),
        };
        inst.variable_dependencies(dependent, out, nDependencies)
    })
    .into()
}

// ----- FMU state (FMI 2.0's, FMI 3.0 names) --------------------------------

/// `fmi3GetFMUState`.
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> Fmi3Status {
    abi::fmi2GetFMUstate(instance, FMUState).into()
}

/// `fmi3SetFMUState`.
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> Fmi3Status {
    abi::fmi2SetFMUstate(instance, FMUState).into()
}

/// `fmi3FreeFMUState`.
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> Fmi3Status {
    abi::fmi2FreeFMUstate(instance, FMUState).into()
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> Fmi3Status {
    abi::fmi2SerializedFMUstateSize(instance, FMUState, size).into()
}

/// `fmi3SerializeFMUState`.
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> Fmi3Status {
    abi::fmi2SerializeFMUstate(instance, FMUState, serializedState as *mut c_char, size).into()
}

/// `fmi3DeserializeFMUState`.
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> Fmi3Status {
    abi::fmi2DeSerializeFMUstate(instance, serializedState as *const c_char, size, FMUState).into()
}

// ----- derivatives, configuration, clocks, discrete states: not supported --

/// `fmi3GetDirectionalDerivative`: not supported.
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3GetDirectionalDerivative,
        "providesDirectionalDerivatives is false",
    )
}

/// `fmi3GetAdjointDerivative`: not supported.
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3GetAdjointDerivative,
        "providesAdjointDerivatives is false",
    )
}

/// `fmi3EnterConfigurationMode`: not supported.
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> Fmi3Status {
    unsupported(instance, Func::Fmi3EnterConfigurationMode, NO_CONFIGURATION)
}

/// `fmi3ExitConfigurationMode`: not supported.
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> Fmi3Status {
    unsupported(instance, Func::Fmi3ExitConfigurationMode, NO_CONFIGURATION)
}

/// `fmi3GetIntervalDecimal`: not supported (no clocks).
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *mut fmi3Float64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3GetIntervalDecimal, NO_CLOCKS)
}

/// `fmi3GetIntervalFraction`: not supported (no clocks).
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3GetIntervalFraction, NO_CLOCKS)
}

/// `fmi3GetShiftDecimal`: not supported (no clocks).
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *mut fmi3Float64,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3GetShiftDecimal, NO_CLOCKS)
}

/// `fmi3GetShiftFraction`: not supported (no clocks).
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3GetShiftFraction, NO_CLOCKS)
}

/// `fmi3SetIntervalDecimal`: not supported (no clocks).
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *const fmi3Float64,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3SetIntervalDecimal, NO_CLOCKS)
}

/// `fmi3SetIntervalFraction`: not supported (no clocks).
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3SetIntervalFraction, NO_CLOCKS)
}

/// `fmi3SetShiftDecimal`: not supported (no clocks).
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *const fmi3Float64,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3SetShiftDecimal, NO_CLOCKS)
}

/// `fmi3SetShiftFraction`: not supported (no clocks).
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3SetShiftFraction, NO_CLOCKS)
}

/// `fmi3EvaluateDiscreteStates`: not supported (no event mode).
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> Fmi3Status {
    unsupported(instance, Func::Fmi3EvaluateDiscreteStates, NO_EVENT_MODE)
}

/// `fmi3UpdateDiscreteStates`: not supported (no event mode).
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    _discreteStatesNeedUpdate: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
    _nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    _valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    _nextEventTimeDefined: *mut fmi3Boolean,
    _nextEventTime: *mut fmi3Float64,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3UpdateDiscreteStates, NO_EVENT_MODE)
}

// ----- Model Exchange: not implemented --------------------------------------

/// `fmi3EnterContinuousTimeMode`: Model Exchange only.
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3EnterContinuousTimeMode,
        NO_MODEL_EXCHANGE,
    )
}

/// `fmi3CompletedIntegratorStep`: Model Exchange only.
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn,
    _enterEventMode: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3CompletedIntegratorStep,
        NO_MODEL_EXCHANGE,
    )
}

/// `fmi3SetTime`: Model Exchange only.
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, _time: fmi3Float64) -> Fmi3Status {
    unsupported(instance, Func::Fmi3SetTime, NO_MODEL_EXCHANGE)
}

/// `fmi3SetContinuousStates`: Model Exchange only.
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    _continuousStates: *const fmi3Float64,
    _nContinuousStates: usize,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3SetContinuousStates, NO_MODEL_EXCHANGE)
}

/// `fmi3GetContinuousStateDerivatives`: Model Exchange only.
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    _derivatives: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3GetContinuousStateDerivatives,
        NO_MODEL_EXCHANGE,
    )
}

/// `fmi3GetEventIndicators`: Model Exchange only.
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    _eventIndicators: *mut fmi3Float64,
    _nEventIndicators: usize,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3GetEventIndicators, NO_MODEL_EXCHANGE)
}

/// `fmi3GetContinuousStates`: Model Exchange only.
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    _continuousStates: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> Fmi3Status {
    unsupported(instance, Func::Fmi3GetContinuousStates, NO_MODEL_EXCHANGE)
}

/// `fmi3GetNominalsOfContinuousStates`: Model Exchange only.
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    _nominals: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3GetNominalsOfContinuousStates,
        NO_MODEL_EXCHANGE,
    )
}

/// `fmi3GetNumberOfEventIndicators`: Model Exchange only.
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    _nEventIndicators: *mut usize,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3GetNumberOfEventIndicators,
        NO_MODEL_EXCHANGE,
    )
}

/// `fmi3GetNumberOfContinuousStates`: Model Exchange only.
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    _nContinuousStates: *mut usize,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3GetNumberOfContinuousStates,
        NO_MODEL_EXCHANGE,
    )
}

// ----- Co-Simulation -----------------------------------------------------------

/// `fmi3EnterStepMode`: only from event mode, which is not used (after
/// `fmi3ExitInitializationMode` the instance is in step mode).
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3EnterStepMode,
        "step mode is entered from event mode, which this FMU does not have; after fmi3ExitInitializationMode the instance is in step mode already",
    )
}

/// `fmi3GetOutputDerivatives`: not supported.
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3GetOutputDerivatives,
        "maxOutputDerivativeOrder is 0",
    )
}

/// `fmi3DoStep`.
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> Fmi3Status {
    call(instance, Func::DoStep, |inst| {
        inst.do_step3(
            currentCommunicationPoint,
            communicationStepSize,
            noSetFMUStatePriorToCurrentPoint != 0,
            StepOutputs {
                event_handling_needed: eventHandlingNeeded.as_mut(),
                terminate_simulation: terminateSimulation.as_mut(),
                early_return: earlyReturn.as_mut(),
                last_successful_time: lastSuccessfulTime.as_mut(),
            },
        )
    })
    .into()
}

/// `fmi3ActivateModelPartition`: Scheduled Execution only.
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
) -> Fmi3Status {
    unsupported(
        instance,
        Func::Fmi3ActivateModelPartition,
        "Scheduled Execution is not implemented",
    )
}
