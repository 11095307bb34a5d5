//! [`crate::export_fmi2!`]: the exported C symbols of FMI 2.0 (and [`crate::export_fmi3!`], those of FMI 3.0), defined in the crate
//! that builds the shared library and bound there to its FMUs.
//!
//! The layer's functions in [`crate::abi`] carry the standard's names and C
//! signatures but are not exported themselves (a library linking the layer
//! could not otherwise choose its models). The macro defines, in the module
//! it is invoked in, one `#[no_mangle] extern "C"` function per FMI 2.0
//! function, each forwarding to its namesake in [`crate::abi`];
//! `fmi2Instantiate` forwards with the registry given to the macro.

/// Exports the FMI 2.0 C API from this crate, serving the FMUs that
/// `$registry()` (a path to a `fn() -> &'static [FmuEntry]`, absolute or in
/// scope where the macro is invoked) lists. Invoke it once per shared library:
///
/// ```ignore
/// pub mod ffi {
///     fmi_layer::export_fmi2!(crate::fmus::registry);
/// }
/// ```
#[macro_export]
macro_rules! export_fmi2 {
    ($registry:path) => {
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::abi::fmi2GetTypesPlatform()
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::abi::fmi2GetVersion()
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: $crate::types::fmi2String,
            fmuType: ::std::ffi::c_int,
            fmuGUID: $crate::types::fmi2String,
            fmuResourceLocation: $crate::types::fmi2String,
            functions: *const $crate::types::fmi2CallbackFunctions,
            visible: $crate::types::fmi2Boolean,
            loggingOn: $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Component {
            $crate::abi::instantiate_with(
                $registry(),
                instanceName,
                fmuType,
                fmuGUID,
                fmuResourceLocation,
                functions,
                visible,
                loggingOn,
                None,
            )
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::types::fmi2Component) {
            $crate::abi::fmi2FreeInstance(c)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::types::fmi2Component,
            loggingOn: $crate::types::fmi2Boolean,
            nCategories: usize,
            categories: *const $crate::types::fmi2String,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SetDebugLogging(c, loggingOn, nCategories, categories)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::types::fmi2Component,
            toleranceDefined: $crate::types::fmi2Boolean,
            tolerance: $crate::types::fmi2Real,
            startTime: $crate::types::fmi2Real,
            stopTimeDefined: $crate::types::fmi2Boolean,
            stopTime: $crate::types::fmi2Real,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SetupExperiment(
                c,
                toleranceDefined,
                tolerance,
                startTime,
                stopTimeDefined,
                stopTime,
            )
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2EnterInitializationMode(c)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2ExitInitializationMode(c)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Terminate(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2Terminate(c)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Reset(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2Reset(c)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::types::fmi2Real,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetReal(c, vr, nvr, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::types::fmi2Integer,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetInteger(c, vr, nvr, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::types::fmi2Boolean,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetBoolean(c, vr, nvr, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::types::fmi2String,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetString(c, vr, nvr, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::types::fmi2Real,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SetReal(c, vr, nvr, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::types::fmi2Integer,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SetInteger(c, vr, nvr, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::types::fmi2Boolean,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SetBoolean(c, vr, nvr, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::types::fmi2String,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SetString(c, vr, nvr, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::types::fmi2Component,
            FMUstate: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetFMUstate(c, FMUstate)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::types::fmi2Component,
            FMUstate: $crate::types::fmi2FMUstate,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SetFMUstate(c, FMUstate)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::types::fmi2Component,
            FMUstate: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2FreeFMUstate(c, FMUstate)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::types::fmi2Component,
            FMUstate: $crate::types::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SerializedFMUstateSize(c, FMUstate, size)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::types::fmi2Component,
            FMUstate: $crate::types::fmi2FMUstate,
            serializedState: *mut $crate::types::fmi2Byte,
            size: usize,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SerializeFMUstate(c, FMUstate, serializedState, size)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::types::fmi2Component,
            serializedState: *const $crate::types::fmi2Byte,
            size: usize,
            FMUstate: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2DeSerializeFMUstate(c, serializedState, size, FMUstate)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::types::fmi2Component,
            _vUnknown_ref: *const $crate::types::fmi2ValueReference,
            _nUnknown: usize,
            _vKnown_ref: *const $crate::types::fmi2ValueReference,
            _nKnown: usize,
            _dvKnown: *const $crate::types::fmi2Real,
            _dvUnknown: *mut $crate::types::fmi2Real,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetDirectionalDerivative(
                c,
                _vUnknown_ref,
                _nUnknown,
                _vKnown_ref,
                _nKnown,
                _dvKnown,
                _dvUnknown,
            )
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::types::fmi2Component,
            _vr: *const $crate::types::fmi2ValueReference,
            _nvr: usize,
            _order: *const $crate::types::fmi2Integer,
            _value: *const $crate::types::fmi2Real,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2SetRealInputDerivatives(c, _vr, _nvr, _order, _value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::types::fmi2Component,
            _vr: *const $crate::types::fmi2ValueReference,
            _nvr: usize,
            _order: *const $crate::types::fmi2Integer,
            _value: *mut $crate::types::fmi2Real,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetRealOutputDerivatives(c, _vr, _nvr, _order, _value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::types::fmi2Component,
            currentCommunicationPoint: $crate::types::fmi2Real,
            communicationStepSize: $crate::types::fmi2Real,
            noSetFMUStatePriorToCurrentPoint: $crate::types::fmi2Boolean,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2DoStep(
                c,
                currentCommunicationPoint,
                communicationStepSize,
                noSetFMUStatePriorToCurrentPoint,
            )
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CancelStep(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2CancelStep(c)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::types::fmi2Component,
            s: ::std::ffi::c_int,
            value: *mut $crate::types::Fmi2Status,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetStatus(c, s, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::types::fmi2Component,
            s: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2Real,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetRealStatus(c, s, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::types::fmi2Component,
            s: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2Integer,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetIntegerStatus(c, s, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::types::fmi2Component,
            s: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2Boolean,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetBooleanStatus(c, s, value)
        }

        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::types::fmi2Component,
            s: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2String,
        ) -> $crate::types::Fmi2Status {
            $crate::abi::fmi2GetStringStatus(c, s, value)
        }
    };
}

/// Defines `#[no_mangle]` forwarders to the namesakes in [`crate::abi3`]
/// (used by [`crate::export_fmi3!`]; signatures as in `fmi3FunctionTypes.h`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_forward {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?;)*) => {$(
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            $crate::abi3::$name($($arg),*)
        }
    )*};
}

/// Exports the FMI 3.0 C API (every function of `fmi3Functions.h`) from
/// this crate, serving the FMUs that `$registry()` lists, as
/// [`crate::export_fmi2!`] does for FMI 2.0. Both may be invoked in one library:
///
/// ```ignore
/// pub mod ffi {
///     fmi_layer::export_fmi2!(crate::fmus::registry);
///     fmi_layer::export_fmi3!(crate::fmus::registry);
/// }
/// ```
#[macro_export]
macro_rules! export_fmi3 {
    ($registry:path) => {
        /// The FMI 3.0 symbols (`#[no_mangle]`: exported whatever the module).
        pub mod fmi3_symbols {
            #![allow(unused_imports)]
            use $crate::types::*;
            use ::std::ffi::c_char;

            #[no_mangle]
            #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3BooleanIn,
                loggingOn: fmi3BooleanIn,
                eventModeUsed: fmi3BooleanIn,
                earlyReturnAllowed: fmi3BooleanIn,
                requiredIntermediateVariables: *const fmi3ValueReference,
                nRequiredIntermediateVariables: usize,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: Option<fmi3LogMessageCallback>,
                intermediateUpdate: Option<fmi3IntermediateUpdateCallback>,
            ) -> fmi3Instance {
                $crate::abi3::instantiate_co_simulation_with(
                    $registry(),
                    instanceName,
                    instantiationToken,
                    resourcePath,
                    visible,
                    loggingOn,
                    eventModeUsed,
                    earlyReturnAllowed,
                    requiredIntermediateVariables,
                    nRequiredIntermediateVariables,
                    instanceEnvironment,
                    logMessage,
                    intermediateUpdate,
                    None,
                )
            }

            $crate::__fmi3_forward! {
                fmi3GetVersion() -> *const c_char;
                fmi3SetDebugLogging(instance: fmi3Instance, loggingOn: fmi3BooleanIn, nCategories: usize, categories: *const fmi3String) -> Fmi3Status;
                fmi3InstantiateModelExchange(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3BooleanIn, loggingOn: fmi3BooleanIn, instanceEnvironment: fmi3InstanceEnvironment, logMessage: Option<fmi3LogMessageCallback>) -> fmi3Instance;
                fmi3InstantiateScheduledExecution(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3BooleanIn, loggingOn: fmi3BooleanIn, instanceEnvironment: fmi3InstanceEnvironment, logMessage: Option<fmi3LogMessageCallback>, clockUpdate: Option<fmi3ClockUpdateCallback>, lockPreemption: Option<fmi3LockPreemptionCallback>, unlockPreemption: Option<fmi3UnlockPreemptionCallback>) -> fmi3Instance;
                fmi3FreeInstance(instance: fmi3Instance);
                fmi3EnterInitializationMode(instance: fmi3Instance, toleranceDefined: fmi3BooleanIn, tolerance: fmi3Float64, startTime: fmi3Float64, stopTimeDefined: fmi3BooleanIn, stopTime: fmi3Float64) -> Fmi3Status;
                fmi3ExitInitializationMode(instance: fmi3Instance) -> Fmi3Status;
                fmi3EnterEventMode(instance: fmi3Instance) -> Fmi3Status;
                fmi3Terminate(instance: fmi3Instance) -> Fmi3Status;
                fmi3Reset(instance: fmi3Instance) -> Fmi3Status;
                fmi3GetFloat32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float32, nValues: usize) -> Fmi3Status;
                fmi3GetFloat64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float64, nValues: usize) -> Fmi3Status;
                fmi3GetInt8(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int8, nValues: usize) -> Fmi3Status;
                fmi3GetUInt8(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt8, nValues: usize) -> Fmi3Status;
                fmi3GetInt16(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int16, nValues: usize) -> Fmi3Status;
                fmi3GetUInt16(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt16, nValues: usize) -> Fmi3Status;
                fmi3GetInt32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int32, nValues: usize) -> Fmi3Status;
                fmi3GetUInt32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt32, nValues: usize) -> Fmi3Status;
                fmi3GetInt64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int64, nValues: usize) -> Fmi3Status;
                fmi3GetUInt64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt64, nValues: usize) -> Fmi3Status;
                fmi3GetBoolean(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Boolean, nValues: usize) -> Fmi3Status;
                fmi3GetString(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3String, nValues: usize) -> Fmi3Status;
                fmi3GetBinary(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, valueSizes: *mut usize, values: *mut fmi3Binary, nValues: usize) -> Fmi3Status;
                fmi3GetClock(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Clock) -> Fmi3Status;
                fmi3SetFloat32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float32, nValues: usize) -> Fmi3Status;
                fmi3SetFloat64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float64, nValues: usize) -> Fmi3Status;
                fmi3SetInt8(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int8, nValues: usize) -> Fmi3Status;
                fmi3SetUInt8(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt8, nValues: usize) -> Fmi3Status;
                fmi3SetInt16(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int16, nValues: usize) -> Fmi3Status;
                fmi3SetUInt16(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt16, nValues: usize) -> Fmi3Status;
                fmi3SetInt32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int32, nValues: usize) -> Fmi3Status;
                fmi3SetUInt32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt32, nValues: usize) -> Fmi3Status;
                fmi3SetInt64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int64, nValues: usize) -> Fmi3Status;
                fmi3SetUInt64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt64, nValues: usize) -> Fmi3Status;
                fmi3SetBoolean(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3BooleanIn, nValues: usize) -> Fmi3Status;
                fmi3SetString(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3String, nValues: usize) -> Fmi3Status;
                fmi3SetBinary(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, valueSizes: *const usize, values: *const fmi3Binary, nValues: usize) -> Fmi3Status;
                fmi3SetClock(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Clock) -> Fmi3Status;
                fmi3GetNumberOfVariableDependencies(instance: fmi3Instance, valueReference: fmi3ValueReference, nDependencies: *mut usize) -> Fmi3Status;
                fmi3GetVariableDependencies(instance: fmi3Instance, dependent: fmi3ValueReference, elementIndicesOfDependent: *mut usize, independents: *mut fmi3ValueReference, elementIndicesOfIndependents: *mut usize, dependencyKinds: *mut Fmi3DependencyKind, nDependencies: usize) -> Fmi3Status;
                fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> Fmi3Status;
                fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> Fmi3Status;
                fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> Fmi3Status;
                fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize) -> Fmi3Status;
                fmi3SerializeFMUState(instance: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) -> Fmi3Status;
                fmi3DeserializeFMUState(instance: fmi3Instance, serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) -> Fmi3Status;
                fmi3GetDirectionalDerivative(instance: fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: usize, knowns: *const fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64, nSeed: usize, sensitivity: *mut fmi3Float64, nSensitivity: usize) -> Fmi3Status;
                fmi3GetAdjointDerivative(instance: fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: usize, knowns: *const fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64, nSeed: usize, sensitivity: *mut fmi3Float64, nSensitivity: usize) -> Fmi3Status;
                fmi3EnterConfigurationMode(instance: fmi3Instance) -> Fmi3Status;
                fmi3ExitConfigurationMode(instance: fmi3Instance) -> Fmi3Status;
                fmi3GetIntervalDecimal(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) -> Fmi3Status;
                fmi3GetIntervalFraction(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) -> Fmi3Status;
                fmi3GetShiftDecimal(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, shifts: *mut fmi3Float64) -> Fmi3Status;
                fmi3GetShiftFraction(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) -> Fmi3Status;
                fmi3SetIntervalDecimal(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, intervals: *const fmi3Float64) -> Fmi3Status;
                fmi3SetIntervalFraction(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> Fmi3Status;
                fmi3SetShiftDecimal(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, shifts: *const fmi3Float64) -> Fmi3Status;
                fmi3SetShiftFraction(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> Fmi3Status;
                fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> Fmi3Status;
                fmi3UpdateDiscreteStates(instance: fmi3Instance, discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, nominalsOfContinuousStatesChanged: *mut fmi3Boolean, valuesOfContinuousStatesChanged: *mut fmi3Boolean, nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64) -> Fmi3Status;
                fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> Fmi3Status;
                fmi3CompletedIntegratorStep(instance: fmi3Instance, noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn, enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean) -> Fmi3Status;
                fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> Fmi3Status;
                fmi3SetContinuousStates(instance: fmi3Instance, continuousStates: *const fmi3Float64, nContinuousStates: usize) -> Fmi3Status;
                fmi3GetContinuousStateDerivatives(instance: fmi3Instance, derivatives: *mut fmi3Float64, nContinuousStates: usize) -> Fmi3Status;
                fmi3GetEventIndicators(instance: fmi3Instance, eventIndicators: *mut fmi3Float64, nEventIndicators: usize) -> Fmi3Status;
                fmi3GetContinuousStates(instance: fmi3Instance, continuousStates: *mut fmi3Float64, nContinuousStates: usize) -> Fmi3Status;
                fmi3GetNominalsOfContinuousStates(instance: fmi3Instance, nominals: *mut fmi3Float64, nContinuousStates: usize) -> Fmi3Status;
                fmi3GetNumberOfEventIndicators(instance: fmi3Instance, nEventIndicators: *mut usize) -> Fmi3Status;
                fmi3GetNumberOfContinuousStates(instance: fmi3Instance, nContinuousStates: *mut usize) -> Fmi3Status;
                fmi3EnterStepMode(instance: fmi3Instance) -> Fmi3Status;
                fmi3GetOutputDerivatives(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, orders: *const fmi3Int32, values: *mut fmi3Float64, nValues: usize) -> Fmi3Status;
                fmi3DoStep(instance: fmi3Instance, currentCommunicationPoint: fmi3Float64, communicationStepSize: fmi3Float64, noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn, eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) -> Fmi3Status;
                fmi3ActivateModelPartition(instance: fmi3Instance, clockReference: fmi3ValueReference, activationTime: fmi3Float64) -> Fmi3Status;
            }
        }
    };
}
