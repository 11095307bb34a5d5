//! THE surface table: every C function of FMI 2.0 and FMI 3.0 that the
//! library exports, declared once. A row is
//!
//! ```text
//! Standard Interface Func [states where the standard allows it] (as Fmi3Func)
//!     fn cName(argument: CType, ...) -> CType = the call it forwards to;
//! ```
//!
//! (the FMI 3.0 getters and setters of one value type each, which differ
//! only in the type, are listed as `Func cName(value type)`, the FMI 3.0
//! functions of features this FMU does not have as `Func cName(arguments)
//! = why;`, and written out as such rows by
//! [`__surface_rows!`](crate::__surface_rows)), and
//! [`fmi_surface!`](crate::fmi_surface) hands the whole table to a
//! callback macro. Three read it:
//!
//! * [`crate::state`]: the `Func` enum and the table of allowed states (the
//!   state checks of every instance method);
//! * [`crate::abi`]: one `pub unsafe extern "C" fn` per row, its body the
//!   row's call (an instantiation row, marked `[via name(entries, sink)]`,
//!   becomes `name`, which takes the registry and a test log sink);
//! * [`crate::export`]: the `#[no_mangle]` symbol of every row, forwarding
//!   to its namesake in [`crate::abi`] (or to the instantiation function with
//!   the library's registry).
//!
//! `Interface` is the interface type the standard puts the function in
//! ([`Interface`]): `Common` to all, `CoSimulation`, `ModelExchange`,
//! `ScheduledExecution`. This FMU implements Co-Simulation and Model
//! Exchange (the FMI 3.0 Model Exchange rows act on an instance of
//! `fmi3InstantiateModelExchange` and answer any other that the interface
//! type does not apply, in every state); the FMI 3.0 Scheduled Execution
//! rows are the standard's symbols of `fmi3Functions.h`, which answer that
//! the interface type is not implemented. The Model Exchange rows serve an
//! FMU whose description has
//! `<ModelExchange>` (an instance created with `fmi2ModelExchange` or by
//! `fmi3InstantiateModelExchange`).
//! The FMI 3.0 rows whose call is an FMI 2.0 function's are that function,
//! named in the log and checked by their FMI 3.0 names: an FMI 2.0 row's
//! `as Fmi3Func` ([`crate::state::Func::in_api`]).

/// The interface type of a row of the surface table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Interface {
    /// Common to every interface type (FMI 2.0 section 2.1, FMI 3.0 2.3).
    Common,
    CoSimulation,
    ModelExchange,
    ScheduledExecution,
}

/// Expands `$callback! { {$pass} rows }` with every row of the surface table
/// (module docs of [`crate::surface`]); `$pass` is handed through unchanged.
/// The types are those of [`crate::types`], `c_char` and `c_int`, in scope
/// where the callback expands.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi_surface {
    ([$($callback:tt)*] $($pass:tt)*) => { $crate::__surface_rows! { [$($callback)*] {$($pass)*} [] [
// ----- FMI 2.0 (sections 2.1 and 4.2) ---------------------------------------
Fmi2 Common GetTypesPlatform [ANY_INSTANCE | S_START | S_PROGRESS | S_FATAL]
    fn fmi2GetTypesPlatform() -> *const c_char = c"default".as_ptr();
Fmi2 Common GetVersion [ANY_INSTANCE | S_START | S_PROGRESS | S_FATAL] as Fmi3GetVersion
    fn fmi2GetVersion() -> *const c_char = c"2.0".as_ptr();
Fmi2 Common SetDebugLogging [ANY_INSTANCE | S_PROGRESS] as Fmi3SetDebugLogging
    fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize,
        categories: *const fmi2String) -> Fmi2Status
    = set_debug_logging(c, loggingOn != 0, nCategories, categories);
Fmi2 CoSimulation Instantiate [S_START] as Fmi3InstantiateCoSimulation
    fn fmi2Instantiate [via instantiate_with(entries, sink)] (instanceName: fmi2String,
        fmuType: c_int, fmuGUID: fmi2String, fmuResourceLocation: fmi2String,
        functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, loggingOn: fmi2Boolean)
        -> fmi2Component
    = instantiate2(entries, instanceName, fmuType, fmuGUID, functions, loggingOn, sink);
Fmi2 Common FreeInstance [ANY_INSTANCE] as Fmi3FreeInstance
    fn fmi2FreeInstance(c: fmi2Component) = free_instance(c);
Fmi2 Common SetupExperiment [S_INST] as Fmi3EnterInitializationMode
    fn fmi2SetupExperiment(c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real,
        startTime: fmi2Real, stopTimeDefined: fmi2Boolean, stopTime: fmi2Real) -> Fmi2Status
    = call(c, Func::SetupExperiment, |inst| inst.setup_experiment(
        (toleranceDefined != 0).then_some(tolerance), startTime,
        (stopTimeDefined != 0).then_some(stopTime)));
Fmi2 Common EnterInitializationMode [S_INST] as Fmi3EnterInitializationMode
    fn fmi2EnterInitializationMode(c: fmi2Component) -> Fmi2Status
    = call(c, Func::EnterInitializationMode, |inst| inst.enter_initialization_mode());
Fmi2 Common ExitInitializationMode [S_INIT] as Fmi3ExitInitializationMode
    fn fmi2ExitInitializationMode(c: fmi2Component) -> Fmi2Status
    = call(c, Func::ExitInitializationMode, |inst| inst.exit_initialization_mode());
Fmi2 Common Terminate [S_COMPLETE | S_FAILED | ME_MODES] as Fmi3Terminate
    fn fmi2Terminate(c: fmi2Component) -> Fmi2Status
    = call(c, Func::Terminate, |inst| inst.terminate());
Fmi2 Common Reset [ANY_INSTANCE] as Fmi3Reset
    fn fmi2Reset(c: fmi2Component) -> Fmi2Status = call(c, Func::Reset, |inst| inst.reset());
Fmi2 Common GetReal [GETTERS] as Fmi3GetFloat64
    fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
        value: *mut fmi2Real) -> Fmi2Status
    = call(c, Func::GetReal, |inst| inst.get_real(in_slice(vr, nvr), out_slice(value, nvr)));
Fmi2 Common GetInteger [GETTERS] as Fmi3GetInt32
    fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
        value: *mut fmi2Integer) -> Fmi2Status
    = call(c, Func::GetInteger, |inst| inst.get_integer(in_slice(vr, nvr), out_slice(value, nvr)));
Fmi2 Common GetBoolean [GETTERS] as Fmi3GetBoolean
    fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
        value: *mut fmi2Boolean) -> Fmi2Status
    = call(c, Func::GetBoolean, |inst| inst.get_boolean(in_slice(vr, nvr), out_slice(value, nvr)));
Fmi2 Common GetString [GETTERS] as Fmi3GetString
    fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
        value: *mut fmi2String) -> Fmi2Status
    = call(c, Func::GetString,
        |inst| inst.no_strings(Func::GetString, in_slice(vr, nvr), !value.is_null()));
Fmi2 Common SetReal [SETTERS] as Fmi3SetFloat64
    fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
        value: *const fmi2Real) -> Fmi2Status
    = call(c, Func::SetReal, |inst| inst.set_real(in_slice(vr, nvr), in_slice(value, nvr)));
Fmi2 Common SetInteger [SETTERS] as Fmi3SetInt32
    fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
        value: *const fmi2Integer) -> Fmi2Status
    = call(c, Func::SetInteger, |inst| inst.set_integer(in_slice(vr, nvr), in_slice(value, nvr)));
Fmi2 Common SetBoolean [SETTERS] as Fmi3SetBoolean
    fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
        value: *const fmi2Boolean) -> Fmi2Status
    = call(c, Func::SetBoolean, |inst| inst.set_boolean(in_slice(vr, nvr), in_slice(value, nvr)));
Fmi2 Common SetString [SETTERS] as Fmi3SetString
    fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
        value: *const fmi2String) -> Fmi2Status
    = call(c, Func::SetString,
        |inst| inst.no_strings(Func::SetString, in_slice(vr, nvr), !value.is_null()));
Fmi2 Common GetFMUstate [ANY_INSTANCE] as Fmi3GetFMUState
    fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> Fmi2Status
    = into_fmu_state(c, Func::GetFMUstate, FMUstate, |inst, st| inst.get_fmu_state(st));
Fmi2 Common SetFMUstate [ANY_INSTANCE] as Fmi3SetFMUState
    fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> Fmi2Status
    = set_fmu_state(c, FMUstate);
Fmi2 Common FreeFMUstate [ANY_INSTANCE] as Fmi3FreeFMUState
    fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> Fmi2Status
    = free_fmu_state(c, FMUstate);
Fmi2 Common SerializedFMUstateSize [ANY_INSTANCE] as Fmi3SerializedFMUStateSize
    fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize)
        -> Fmi2Status
    = with_fmu_state(c, Func::SerializedFMUstateSize, FMUstate,
        |inst, st| inst.serialized_fmu_state_size(st, size.as_mut()));
Fmi2 Common SerializeFMUstate [ANY_INSTANCE] as Fmi3SerializeFMUState
    fn fmi2SerializeFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate,
        serializedState: *mut fmi2Byte, size: usize) -> Fmi2Status
    = with_fmu_state(c, Func::SerializeFMUstate, FMUstate,
        |inst, st| inst.serialize_fmu_state(st, out_slice(serializedState as *mut u8, size)));
Fmi2 Common DeSerializeFMUstate [ANY_INSTANCE] as Fmi3DeserializeFMUState
    fn fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: usize,
        FMUstate: *mut fmi2FMUstate) -> Fmi2Status
    = into_fmu_state(c, Func::DeSerializeFMUstate, FMUstate, |inst, st| inst
        .deserialize_fmu_state(in_slice(serializedState as *const u8, size), st));
Fmi2 Common GetDirectionalDerivative [GETTERS] as Fmi3GetDirectionalDerivative
    fn fmi2GetDirectionalDerivative(c: fmi2Component, vUnknown_ref: *const fmi2ValueReference,
        nUnknown: usize, vKnown_ref: *const fmi2ValueReference, nKnown: usize,
        dvKnown: *const fmi2Real, dvUnknown: *mut fmi2Real) -> Fmi2Status
    = call(c, Func::GetDirectionalDerivative, |inst| inst.directional_derivative(
        in_slice(vUnknown_ref, nUnknown), in_slice(vKnown_ref, nKnown),
        in_slice(dvKnown, nKnown), out_slice(dvUnknown, nUnknown)));
Fmi2 CoSimulation SetRealInputDerivatives [S_INST | S_INIT | S_COMPLETE]
    fn fmi2SetRealInputDerivatives(c: fmi2Component, _vr: *const fmi2ValueReference,
        _nvr: usize, _order: *const fmi2Integer, _value: *const fmi2Real) -> Fmi2Status
    = unsupported(c, Func::SetRealInputDerivatives, "canInterpolateInputs is false");
Fmi2 CoSimulation GetRealOutputDerivatives [S_COMPLETE | S_FAILED | S_CANCELED | S_TERM | S_ERROR] as Fmi3GetOutputDerivatives
    fn fmi2GetRealOutputDerivatives(c: fmi2Component, _vr: *const fmi2ValueReference,
        _nvr: usize, _order: *const fmi2Integer, _value: *mut fmi2Real) -> Fmi2Status
    = unsupported(c, Func::GetRealOutputDerivatives, "maxOutputDerivativeOrder is 0");
Fmi2 CoSimulation DoStep [S_COMPLETE] as Fmi3DoStep
    fn fmi2DoStep(c: fmi2Component, currentCommunicationPoint: fmi2Real,
        communicationStepSize: fmi2Real, noSetFMUStatePriorToCurrentPoint: fmi2Boolean)
        -> Fmi2Status
    = call(c, Func::DoStep, |inst| inst.do_step(currentCommunicationPoint,
        communicationStepSize, noSetFMUStatePriorToCurrentPoint != 0));
Fmi2 CoSimulation CancelStep [S_PROGRESS]
    fn fmi2CancelStep(c: fmi2Component) -> Fmi2Status
    = call(c, Func::CancelStep, |inst| inst.cancel_step());
Fmi2 CoSimulation GetStatus [STATUS]
    fn fmi2GetStatus(c: fmi2Component, s: c_int, value: *mut Fmi2Status) -> Fmi2Status
    = status(c, Func::GetStatus, s, value, |_| StatusValue::Status);
Fmi2 CoSimulation GetRealStatus [STATUS]
    fn fmi2GetRealStatus(c: fmi2Component, s: c_int, value: *mut fmi2Real) -> Fmi2Status
    = status(c, Func::GetRealStatus, s, value, StatusValue::Real);
Fmi2 CoSimulation GetIntegerStatus [STATUS]
    fn fmi2GetIntegerStatus(c: fmi2Component, s: c_int, value: *mut fmi2Integer) -> Fmi2Status
    = status(c, Func::GetIntegerStatus, s, value, |_| StatusValue::Integer);
Fmi2 CoSimulation GetBooleanStatus [STATUS]
    fn fmi2GetBooleanStatus(c: fmi2Component, s: c_int, value: *mut fmi2Boolean) -> Fmi2Status
    = status(c, Func::GetBooleanStatus, s, value, StatusValue::Boolean);
Fmi2 CoSimulation GetStringStatus [STATUS]
    fn fmi2GetStringStatus(c: fmi2Component, s: c_int, value: *mut fmi2String) -> Fmi2Status
    = status(c, Func::GetStringStatus, s, value, |_| StatusValue::String);
// ----- FMI 2.0 Model Exchange (section 3.2) ---------------------------------
Fmi2 ModelExchange EnterEventMode [ME_MODES] as Fmi3EnterEventMode
    fn fmi2EnterEventMode(c: fmi2Component) -> Fmi2Status
    = call(c, Func::EnterEventMode, |inst| inst.enter_event_mode());
Fmi2 ModelExchange NewDiscreteStates [S_EVENT] as Fmi3UpdateDiscreteStates
    fn fmi2NewDiscreteStates(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) -> Fmi2Status
    = call(c, Func::NewDiscreteStates, |inst| inst.new_discrete_states(fmi2eventInfo.as_mut()));
Fmi2 ModelExchange EnterContinuousTimeMode [S_EVENT] as Fmi3EnterContinuousTimeMode
    fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> Fmi2Status
    = call(c, Func::EnterContinuousTimeMode, |inst| inst.enter_continuous_time_mode());
Fmi2 ModelExchange CompletedIntegratorStep [S_CT] as Fmi3CompletedIntegratorStep
    fn fmi2CompletedIntegratorStep(c: fmi2Component,
        noSetFMUStatePriorToCurrentPoint: fmi2Boolean, enterEventMode: *mut fmi2Boolean,
        terminateSimulation: *mut fmi2Boolean) -> Fmi2Status
    = call(c, Func::CompletedIntegratorStep, |inst| inst.completed_integrator_step(
        noSetFMUStatePriorToCurrentPoint != 0, enterEventMode.as_mut(),
        terminateSimulation.as_mut()));
Fmi2 ModelExchange SetTime [ME_MODES] as Fmi3SetTime
    fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> Fmi2Status
    = call(c, Func::SetTime, |inst| inst.set_time(time));
Fmi2 ModelExchange SetContinuousStates [S_CT] as Fmi3SetContinuousStates
    fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> Fmi2Status
    = call(c, Func::SetContinuousStates, |inst| inst.set_continuous_states(in_slice(x, nx), nx));
Fmi2 ModelExchange GetDerivatives [ME_DERIVATIVES] as Fmi3GetContinuousStateDerivatives
    fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> Fmi2Status
    = call(c, Func::GetDerivatives, |inst| inst.get_derivatives(out_slice(derivatives, nx), nx));
Fmi2 ModelExchange GetEventIndicators [ME_STATES_READ] as Fmi3GetEventIndicators
    fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize)
        -> Fmi2Status
    = call(c, Func::GetEventIndicators,
        |inst| inst.get_event_indicators(out_slice(eventIndicators, ni), ni));
Fmi2 ModelExchange GetContinuousStates [ME_STATES_READ] as Fmi3GetContinuousStates
    fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> Fmi2Status
    = call(c, Func::GetContinuousStates,
        |inst| inst.get_continuous_states(out_slice(x, nx), nx));
Fmi2 ModelExchange GetNominalsOfContinuousStates [ME_NOMINALS] as Fmi3GetNominalsOfContinuousStates
    fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize)
        -> Fmi2Status
    = call(c, Func::GetNominalsOfContinuousStates,
        |inst| inst.get_nominals_of_continuous_states(out_slice(x_nominal, nx), nx));
// ----- FMI 3.0 (fmi3Functions.h; sections 2.3, 3.2, 4.2, 5.2) ---------------
Fmi3 Common Fmi3GetVersion [ANY_INSTANCE | S_START | S_PROGRESS | S_FATAL]
    fn fmi3GetVersion() -> *const c_char = c"3.0".as_ptr();
Fmi3 Common Fmi3SetDebugLogging [ANY_INSTANCE]
    fn fmi3SetDebugLogging(instance: fmi3Instance, loggingOn: fmi3BooleanIn, nCategories: usize,
        categories: *const fmi3String) -> Fmi3Status
    = set_debug_logging(instance, loggingOn != 0, nCategories, categories);
Fmi3 ModelExchange Fmi3InstantiateModelExchange [S_START]
    fn fmi3InstantiateModelExchange [via instantiate_model_exchange_with(entries, sink)] (
        instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String,
        visible: fmi3BooleanIn, loggingOn: fmi3BooleanIn,
        instanceEnvironment: fmi3InstanceEnvironment,
        logMessage: Option<fmi3LogMessageCallback>) -> fmi3Instance
    = instantiate3_me(entries, instanceName, instantiationToken, loggingOn, instanceEnvironment,
        logMessage, sink);
Fmi3 CoSimulation Fmi3InstantiateCoSimulation [S_START]
    fn fmi3InstantiateCoSimulation [via instantiate_co_simulation_with(entries, sink)] (
        instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String,
        visible: fmi3BooleanIn, loggingOn: fmi3BooleanIn, eventModeUsed: fmi3BooleanIn,
        earlyReturnAllowed: fmi3BooleanIn,
        requiredIntermediateVariables: *const fmi3ValueReference,
        nRequiredIntermediateVariables: usize, instanceEnvironment: fmi3InstanceEnvironment,
        logMessage: Option<fmi3LogMessageCallback>,
        intermediateUpdate: Option<fmi3IntermediateUpdateCallback>) -> fmi3Instance
    = instantiate3(entries, instanceName, instantiationToken, loggingOn, eventModeUsed,
        instanceEnvironment, logMessage, sink);
Fmi3 ScheduledExecution Fmi3InstantiateScheduledExecution [S_START]
    fn fmi3InstantiateScheduledExecution(_instanceName: fmi3String,
        _instantiationToken: fmi3String, _resourcePath: fmi3String, _visible: fmi3BooleanIn,
        _loggingOn: fmi3BooleanIn, instanceEnvironment: fmi3InstanceEnvironment,
        logMessage: Option<fmi3LogMessageCallback>,
        _clockUpdate: Option<fmi3ClockUpdateCallback>,
        _lockPreemption: Option<fmi3LockPreemptionCallback>,
        _unlockPreemption: Option<fmi3UnlockPreemptionCallback>) -> fmi3Instance
    = refuse_instantiation(logMessage, instanceEnvironment,
        Func::Fmi3InstantiateScheduledExecution, "Scheduled Execution is not implemented \
        (the modelDescription.xml has no <ScheduledExecution>)");
Fmi3 Common Fmi3FreeInstance [ANY_INSTANCE]
    fn fmi3FreeInstance(instance: fmi3Instance) = free_instance(instance);
Fmi3 Common Fmi3EnterInitializationMode [S_INST]
    fn fmi3EnterInitializationMode(instance: fmi3Instance, toleranceDefined: fmi3BooleanIn,
        tolerance: fmi3Float64, startTime: fmi3Float64, stopTimeDefined: fmi3BooleanIn,
        stopTime: fmi3Float64) -> Fmi3Status
    = call(instance, Func::EnterInitializationMode, |inst| inst.enter_initialization_mode3(
        (toleranceDefined != 0).then_some(tolerance), startTime,
        (stopTimeDefined != 0).then_some(stopTime)));
Fmi3 Common Fmi3ExitInitializationMode [S_INIT]
    fn fmi3ExitInitializationMode(instance: fmi3Instance) -> Fmi3Status
    = fmi2ExitInitializationMode(instance);
Fmi3 Common Fmi3EnterEventMode [ME_MODES]
    fn fmi3EnterEventMode(instance: fmi3Instance) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3EnterEventMode, NO_EVENT_MODE,
        |inst| inst.enter_event_mode());
Fmi3 Common Fmi3Terminate [S_COMPLETE | S_FAILED | ME_MODES]
    fn fmi3Terminate(instance: fmi3Instance) -> Fmi3Status = fmi2Terminate(instance);
Fmi3 Common Fmi3Reset [ANY_INSTANCE]
    fn fmi3Reset(instance: fmi3Instance) -> Fmi3Status = fmi2Reset(instance);
]
// The FMI 3.0 getters and setters of one value type each (rows of
// `__surface_rows!`):
getters [
    Fmi3GetFloat32 fmi3GetFloat32(fmi3Float32),
    Fmi3GetFloat64 fmi3GetFloat64(fmi3Float64) = GetReal get_float64,
    Fmi3GetInt8 fmi3GetInt8(fmi3Int8),
    Fmi3GetUInt8 fmi3GetUInt8(fmi3UInt8),
    Fmi3GetInt16 fmi3GetInt16(fmi3Int16),
    Fmi3GetUInt16 fmi3GetUInt16(fmi3UInt16),
    Fmi3GetInt32 fmi3GetInt32(fmi3Int32) = GetInteger get_int32,
    Fmi3GetUInt32 fmi3GetUInt32(fmi3UInt32),
    Fmi3GetInt64 fmi3GetInt64(fmi3Int64) = Fmi3GetInt64 get_int64,
    Fmi3GetUInt64 fmi3GetUInt64(fmi3UInt64),
    Fmi3GetBoolean fmi3GetBoolean(fmi3Boolean) = GetBoolean get_boolean3,
    Fmi3GetString fmi3GetString(fmi3String),
] [
Fmi3 Common Fmi3GetBinary [GETTERS]
    fn fmi3GetBinary(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
        _valueSizes: *mut usize, values: *mut fmi3Binary, nValues: usize) -> Fmi3Status
    = no_variables(instance, Func::Fmi3GetBinary, in_slice(vr, nvr), nValues, values.is_null());
] unsupported Common [
    Fmi3GetClock fmi3GetClock(_vr: *const fmi3ValueReference, _nvr: usize,
        _values: *mut fmi3Clock) = NO_CLOCKS;
] setters [
    Fmi3SetFloat32 fmi3SetFloat32(fmi3Float32),
    Fmi3SetFloat64 fmi3SetFloat64(fmi3Float64) = SetReal set_float64,
    Fmi3SetInt8 fmi3SetInt8(fmi3Int8),
    Fmi3SetUInt8 fmi3SetUInt8(fmi3UInt8),
    Fmi3SetInt16 fmi3SetInt16(fmi3Int16),
    Fmi3SetUInt16 fmi3SetUInt16(fmi3UInt16),
    Fmi3SetInt32 fmi3SetInt32(fmi3Int32) = SetInteger set_int32,
    Fmi3SetUInt32 fmi3SetUInt32(fmi3UInt32),
    Fmi3SetInt64 fmi3SetInt64(fmi3Int64) = Fmi3SetInt64 set_int64,
    Fmi3SetUInt64 fmi3SetUInt64(fmi3UInt64),
    Fmi3SetBoolean fmi3SetBoolean(fmi3BooleanIn) = SetBoolean set_boolean3,
    Fmi3SetString fmi3SetString(fmi3String),
] [
Fmi3 Common Fmi3SetBinary [SETTERS]
    fn fmi3SetBinary(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
        _valueSizes: *const usize, values: *const fmi3Binary, nValues: usize) -> Fmi3Status
    = no_variables(instance, Func::Fmi3SetBinary, in_slice(vr, nvr), nValues, values.is_null());
] unsupported Common [
    Fmi3SetClock fmi3SetClock(_vr: *const fmi3ValueReference, _nvr: usize,
        _values: *const fmi3Clock) = NO_CLOCKS;
] [
Fmi3 Common Fmi3GetNumberOfVariableDependencies [ANY_INSTANCE]
    fn fmi3GetNumberOfVariableDependencies(instance: fmi3Instance,
        valueReference: fmi3ValueReference, nDependencies: *mut usize) -> Fmi3Status
    = call(instance, Func::Fmi3GetNumberOfVariableDependencies,
        |inst| inst.number_of_variable_dependencies(valueReference, nDependencies.as_mut()));
Fmi3 Common Fmi3GetVariableDependencies [ANY_INSTANCE]
    fn fmi3GetVariableDependencies(instance: fmi3Instance, dependent: fmi3ValueReference,
        elementIndicesOfDependent: *mut usize, independents: *mut fmi3ValueReference,
        elementIndicesOfIndependents: *mut usize, dependencyKinds: *mut Fmi3DependencyKind,
        nDependencies: usize) -> Fmi3Status
    = call(instance, Func::Fmi3GetVariableDependencies, |inst| inst.variable_dependencies(
        dependent, out_slice(elementIndicesOfDependent, nDependencies),
        out_slice(independents, nDependencies),
        out_slice(elementIndicesOfIndependents, nDependencies),
        out_slice(dependencyKinds, nDependencies), nDependencies));
Fmi3 Common Fmi3GetFMUState [ANY_INSTANCE]
    fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> Fmi3Status
    = fmi2GetFMUstate(instance, FMUState);
Fmi3 Common Fmi3SetFMUState [ANY_INSTANCE]
    fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> Fmi3Status
    = fmi2SetFMUstate(instance, FMUState);
Fmi3 Common Fmi3FreeFMUState [ANY_INSTANCE]
    fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> Fmi3Status
    = fmi2FreeFMUstate(instance, FMUState);
Fmi3 Common Fmi3SerializedFMUStateSize [ANY_INSTANCE]
    fn fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState,
        size: *mut usize) -> Fmi3Status
    = fmi2SerializedFMUstateSize(instance, FMUState, size);
Fmi3 Common Fmi3SerializeFMUState [ANY_INSTANCE]
    fn fmi3SerializeFMUState(instance: fmi3Instance, FMUState: fmi3FMUState,
        serializedState: *mut fmi3Byte, size: usize) -> Fmi3Status
    = fmi2SerializeFMUstate(instance, FMUState, serializedState as *mut c_char, size);
Fmi3 Common Fmi3DeserializeFMUState [ANY_INSTANCE]
    fn fmi3DeserializeFMUState(instance: fmi3Instance, serializedState: *const fmi3Byte,
        size: usize, FMUState: *mut fmi3FMUState) -> Fmi3Status
    = fmi2DeSerializeFMUstate(instance, serializedState as *const c_char, size, FMUState);
Fmi3 Common Fmi3GetDirectionalDerivative [GETTERS]
    fn fmi3GetDirectionalDerivative(instance: fmi3Instance, unknowns: *const fmi3ValueReference,
        nUnknowns: usize, knowns: *const fmi3ValueReference, nKnowns: usize,
        seed: *const fmi3Float64, nSeed: usize, sensitivity: *mut fmi3Float64,
        nSensitivity: usize) -> Fmi3Status
    = call(instance, Func::GetDirectionalDerivative, |inst| inst.directional_derivative3(
        in_slice(unknowns, nUnknowns), in_slice(knowns, nKnowns), in_slice(seed, nSeed),
        out_slice(sensitivity, nSensitivity)));
] unsupported Common [
    Fmi3GetAdjointDerivative fmi3GetAdjointDerivative(_unknowns: *const fmi3ValueReference,
        _nUnknowns: usize, _knowns: *const fmi3ValueReference, _nKnowns: usize,
        _seed: *const fmi3Float64, _nSeed: usize, _sensitivity: *mut fmi3Float64,
        _nSensitivity: usize) = "providesAdjointDerivatives is false";
    Fmi3EnterConfigurationMode fmi3EnterConfigurationMode() = NO_CONFIGURATION;
    Fmi3ExitConfigurationMode fmi3ExitConfigurationMode() = NO_CONFIGURATION;
    Fmi3GetIntervalDecimal fmi3GetIntervalDecimal(_vr: *const fmi3ValueReference, _nvr: usize,
        _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier) = NO_CLOCKS;
    Fmi3GetIntervalFraction fmi3GetIntervalFraction(_vr: *const fmi3ValueReference, _nvr: usize,
        _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64,
        _qualifiers: *mut fmi3IntervalQualifier) = NO_CLOCKS;
    Fmi3GetShiftDecimal fmi3GetShiftDecimal(_vr: *const fmi3ValueReference, _nvr: usize,
        _shifts: *mut fmi3Float64) = NO_CLOCKS;
    Fmi3GetShiftFraction fmi3GetShiftFraction(_vr: *const fmi3ValueReference, _nvr: usize,
        _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64) = NO_CLOCKS;
    Fmi3SetIntervalDecimal fmi3SetIntervalDecimal(_vr: *const fmi3ValueReference, _nvr: usize,
        _intervals: *const fmi3Float64) = NO_CLOCKS;
    Fmi3SetIntervalFraction fmi3SetIntervalFraction(_vr: *const fmi3ValueReference, _nvr: usize,
        _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) = NO_CLOCKS;
    Fmi3SetShiftDecimal fmi3SetShiftDecimal(_vr: *const fmi3ValueReference, _nvr: usize,
        _shifts: *const fmi3Float64) = NO_CLOCKS;
    Fmi3SetShiftFraction fmi3SetShiftFraction(_vr: *const fmi3ValueReference, _nvr: usize,
        _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) = NO_CLOCKS;
    Fmi3EvaluateDiscreteStates fmi3EvaluateDiscreteStates() = NO_EVENT_MODE;
] [
Fmi3 Common Fmi3UpdateDiscreteStates [S_EVENT]
    fn fmi3UpdateDiscreteStates(instance: fmi3Instance,
        discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean, nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3UpdateDiscreteStates, NO_EVENT_MODE,
        |inst| inst.update_discrete_states(UpdateOutputs {
            discrete_states_need_update: discreteStatesNeedUpdate.as_mut(),
            terminate_simulation: terminateSimulation.as_mut(),
            nominals_changed: nominalsOfContinuousStatesChanged.as_mut(),
            values_changed: valuesOfContinuousStatesChanged.as_mut(),
            next_event_time_defined: nextEventTimeDefined.as_mut(),
            next_event_time: nextEventTime.as_mut(),
        }));
Fmi3 ModelExchange Fmi3EnterContinuousTimeMode [S_EVENT]
    fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3EnterContinuousTimeMode, NO_MODEL_EXCHANGE,
        |inst| inst.enter_continuous_time_mode());
Fmi3 ModelExchange Fmi3CompletedIntegratorStep [S_CT]
    fn fmi3CompletedIntegratorStep(instance: fmi3Instance,
        noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn, enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3CompletedIntegratorStep, NO_MODEL_EXCHANGE,
        |inst| inst.completed_integrator_step3(noSetFMUStatePriorToCurrentPoint != 0,
            enterEventMode.as_mut(), terminateSimulation.as_mut()));
Fmi3 ModelExchange Fmi3SetTime [ME_MODES]
    fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3SetTime, NO_MODEL_EXCHANGE, |inst| inst.set_time(time));
Fmi3 ModelExchange Fmi3SetContinuousStates [S_CT]
    fn fmi3SetContinuousStates(instance: fmi3Instance, continuousStates: *const fmi3Float64,
        nContinuousStates: usize) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3SetContinuousStates, NO_MODEL_EXCHANGE,
        |inst| inst.set_continuous_states(in_slice(continuousStates, nContinuousStates),
            nContinuousStates));
Fmi3 ModelExchange Fmi3GetContinuousStateDerivatives [ME_DERIVATIVES]
    fn fmi3GetContinuousStateDerivatives(instance: fmi3Instance, derivatives: *mut fmi3Float64,
        nContinuousStates: usize) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3GetContinuousStateDerivatives, NO_MODEL_EXCHANGE,
        |inst| inst.get_derivatives(out_slice(derivatives, nContinuousStates),
            nContinuousStates));
Fmi3 ModelExchange Fmi3GetEventIndicators [ME_STATES_READ]
    fn fmi3GetEventIndicators(instance: fmi3Instance, eventIndicators: *mut fmi3Float64,
        nEventIndicators: usize) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3GetEventIndicators, NO_MODEL_EXCHANGE,
        |inst| inst.get_event_indicators(out_slice(eventIndicators, nEventIndicators),
            nEventIndicators));
Fmi3 ModelExchange Fmi3GetContinuousStates [ME_STATES_READ]
    fn fmi3GetContinuousStates(instance: fmi3Instance, continuousStates: *mut fmi3Float64,
        nContinuousStates: usize) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3GetContinuousStates, NO_MODEL_EXCHANGE,
        |inst| inst.get_continuous_states(out_slice(continuousStates, nContinuousStates),
            nContinuousStates));
Fmi3 ModelExchange Fmi3GetNominalsOfContinuousStates [ME_NOMINALS]
    fn fmi3GetNominalsOfContinuousStates(instance: fmi3Instance, nominals: *mut fmi3Float64,
        nContinuousStates: usize) -> Fmi3Status
    = model_exchange(instance, Func::Fmi3GetNominalsOfContinuousStates, NO_MODEL_EXCHANGE,
        |inst| inst.get_nominals_of_continuous_states(out_slice(nominals, nContinuousStates),
            nContinuousStates));
Fmi3 ModelExchange Fmi3GetNumberOfEventIndicators [ANY_INSTANCE]
    fn fmi3GetNumberOfEventIndicators(instance: fmi3Instance, nEventIndicators: *mut usize)
        -> Fmi3Status
    = model_exchange(instance, Func::Fmi3GetNumberOfEventIndicators, NO_MODEL_EXCHANGE,
        |inst| inst.number_of_event_indicators(nEventIndicators.as_mut()));
Fmi3 ModelExchange Fmi3GetNumberOfContinuousStates [ANY_INSTANCE]
    fn fmi3GetNumberOfContinuousStates(instance: fmi3Instance, nContinuousStates: *mut usize)
        -> Fmi3Status
    = model_exchange(instance, Func::Fmi3GetNumberOfContinuousStates, NO_MODEL_EXCHANGE,
        |inst| inst.number_of_continuous_states(nContinuousStates.as_mut()));
] unsupported CoSimulation [
    Fmi3EnterStepMode fmi3EnterStepMode() = "step mode is entered from event mode, \
        which this FMU does not have; after fmi3ExitInitializationMode the instance is in \
        step mode already";
    Fmi3GetOutputDerivatives fmi3GetOutputDerivatives(_vr: *const fmi3ValueReference, _nvr: usize,
        _orders: *const fmi3Int32, _values: *mut fmi3Float64,
        _nValues: usize) = "maxOutputDerivativeOrder is 0";
] [
Fmi3 CoSimulation Fmi3DoStep [S_COMPLETE]
    fn fmi3DoStep(instance: fmi3Instance, currentCommunicationPoint: fmi3Float64,
        communicationStepSize: fmi3Float64, noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn,
        eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
        earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) -> Fmi3Status
    = call(instance, Func::DoStep, |inst| inst.do_step3(currentCommunicationPoint,
        communicationStepSize, noSetFMUStatePriorToCurrentPoint != 0, StepOutputs {
            event_handling_needed: eventHandlingNeeded.as_mut(),
            terminate_simulation: terminateSimulation.as_mut(),
            early_return: earlyReturn.as_mut(),
            last_successful_time: lastSuccessfulTime.as_mut(),
        }));
] unsupported ScheduledExecution [
    Fmi3ActivateModelPartition fmi3ActivateModelPartition(_clockReference: fmi3ValueReference,
        _activationTime: fmi3Float64) = "Scheduled Execution is not implemented";
] } };
}

/// The rows of [`fmi_surface!`](crate::fmi_surface) in one list, gathered
/// section by section into `[$rows]`: a section `[...]` of rows as they
/// are, `getters`/`setters [...]` of FMI 3.0 getters and setters, each
/// written out as the row of `fmi3Get<T>`/`fmi3Set<T>(instance, vr, nvr,
/// values, nValues)` from `Func cName(value type)`, its call `= Checked
/// method` (the [`crate::Instance`] method, checked and logged as
/// `Func::Checked`) for a type this FMU has variables of, else
/// `no_variables`; `unsupported Interface [...]` of FMI 3.0 functions of
/// features this FMU does not have, each `Func cName(arguments after the
/// instance) = why;`, allowed in every state of an instance, answering
/// `fmi3Error` with `why`.
#[doc(hidden)]
#[macro_export]
macro_rules! __surface_rows {
    ([$($callback:tt)*] {$($pass:tt)*} [$($rows:tt)*]) => {
        $($callback)*! { {$($pass)*} $($rows)* }
    };
    ($cb:tt $pass:tt [$($rows:tt)*] [$($more:tt)*] $($rest:tt)*) => {
        $crate::__surface_rows! { $cb $pass [$($rows)* $($more)*] $($rest)* }
    };
    ($cb:tt $pass:tt [$($rows:tt)*]
        getters [$($f:ident $n:ident($t:ty) $(= $c:ident $m:ident)?,)*] $($rest:tt)*) => {
        $crate::__surface_rows! { $cb $pass [$($rows)* $(Fmi3 Common $f [GETTERS]
            fn $n(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut $t, nValues: usize) -> Fmi3Status
            = $crate::__value_call!($f out_slice(instance, vr, nvr, values, nValues) $($c $m)?);
        )*] $($rest)* }
    };
    ($cb:tt $pass:tt [$($rows:tt)*]
        setters [$($f:ident $n:ident($t:ty) $(= $c:ident $m:ident)?,)*] $($rest:tt)*) => {
        $crate::__surface_rows! { $cb $pass [$($rows)* $(Fmi3 Common $f [SETTERS]
            fn $n(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const $t, nValues: usize) -> Fmi3Status
            = $crate::__value_call!($f in_slice(instance, vr, nvr, values, nValues) $($c $m)?);
        )*] $($rest)* }
    };
    ($cb:tt $pass:tt [$($rows:tt)*] unsupported $iface:ident
        [$($f:ident $n:ident($($a:ident: $t:ty),* $(,)?) = $why:expr;)*] $($rest:tt)*) => {
        $crate::__surface_rows! { $cb $pass [$($rows)* $(Fmi3 $iface $f [ANY_INSTANCE]
            fn $n(instance: fmi3Instance, $($a: $t),*) -> Fmi3Status
            = unsupported(instance, Func::$f, $why);
        )*] $($rest)* }
    };
}

/// The call of a getter or setter row of [`__surface_rows!`](crate::__surface_rows):
/// `no_variables`, or `$method` checked as `$checked` with the values
/// through `$slice` (`out_slice` for a getter, `in_slice` for a setter).
#[doc(hidden)]
#[macro_export]
macro_rules! __value_call {
    ($func:ident $slice:ident($inst:ident, $vr:ident, $nvr:ident, $values:ident, $n:ident)) => {
        no_variables(
            $inst,
            Func::$func,
            in_slice($vr, $nvr),
            $n,
            $values.is_null(),
        )
    };
    ($func:ident $slice:ident($inst:ident, $vr:ident, $nvr:ident, $values:ident, $n:ident)
        $checked:ident $method:ident) => {
        call($inst, Func::$checked, |inst| {
            inst.$method(in_slice($vr, $nvr), $slice($values, $n))
        })
    };
}
