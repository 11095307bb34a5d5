//! [`export_fmi2!`]: the exported C symbols of FMI 2.0, defined in the crate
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
