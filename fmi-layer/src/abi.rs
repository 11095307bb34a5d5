//! The C ABI: every FMI 2.0 common and Co-Simulation function (standard
//! sections 2.1 and 4.2) with its exact C name and signature. They are not
//! exported from here: [`crate::export_fmi2!`] defines the `#[no_mangle]`
//! symbols in the library that builds the FMU binary and forwards to these
//! (`fmi2Instantiate` to [`instantiate_with`] with that library's registry).
//!
//! Each function checks the component pointer (NULL or not created here ->
//! `fmi2Error`, nothing else can be done), turns C pointers and lengths into
//! the `Option`s and slices of [`Instance`] and runs it inside
//! `catch_unwind`: a panic is logged, puts only that instance into the error
//! state and returns `fmi2Error` (`NULL` for `fmi2Instantiate`).

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::borrow::Cow;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::fmustate::{FmuState, STATE_MAGIC};
use super::instance::{instantiate_failed, Instance};
use super::logging::{CLogSink, LogSink, Logger};
use super::model::FmuEntry;
use super::state::Func;
use super::types::*;

/// Tag of a live [`Component`].
pub(crate) const COMPONENT_MAGIC: u64 = 0x434f_4d50_464d_4932; // "COMPFMI2"

/// What an `fmi2Component` points to.
#[repr(C)]
pub(crate) struct Component {
    pub(crate) magic: u64,
    pub(crate) inst: Instance,
}

/// The instance behind `c`, if `c` is a live component of this library.
pub(crate) unsafe fn component<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Component>()) {
        return None;
    }
    let comp = c as *mut Component;
    // SAFETY: non-NULL and aligned; the importer passes what fmi2Instantiate
    // returned. The tag rules out most wrong pointers.
    if ptr::read(ptr::addr_of!((*comp).magic)) != COMPONENT_MAGIC {
        return None;
    }
    Some(&mut (*comp).inst)
}

/// Runs `f` on the instance behind `c`, catching panics.
pub(crate) unsafe fn call(
    c: fmi2Component,
    func: Func,
    f: impl FnOnce(&mut Instance) -> Fmi2Status,
) -> Fmi2Status {
    let Some(inst) = component(c) else {
        return Fmi2Status::Error;
    };
    let inst: *mut Instance = inst;
    // SAFETY: `inst` is valid for the whole call; the closure's borrow ends
    // before the panic branch uses it again.
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(status) => status,
        Err(payload) => {
            let status = catch_unwind(AssertUnwindSafe(|| (*inst).panicked(func, &*payload)));
            let _ = catch_unwind(AssertUnwindSafe(move || drop(payload)));
            status.unwrap_or(Fmi2Status::Error)
        }
    }
}

/// `n` elements at `p` (`None`: `p` is NULL while `n > 0`, or `n` is absurd).
pub(crate) unsafe fn in_slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

/// Mutable variant of [`in_slice`].
pub(crate) unsafe fn out_slice<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

/// The FMU state behind `p`, if it is a live state created by this library.
pub(crate) unsafe fn fmu_state<'a>(p: fmi2FMUstate) -> Option<&'a mut FmuState> {
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<FmuState>()) {
        return None;
    }
    let st = p as *mut FmuState;
    // SAFETY: as in `component`: non-NULL, aligned, tag checked before use.
    if ptr::read(ptr::addr_of!((*st).magic)) != STATE_MAGIC {
        return None;
    }
    Some(&mut *st)
}

/// A C string argument as text (`None` for NULL).
pub(crate) unsafe fn c_text<'a>(p: fmi2String) -> Option<Cow<'a, str>> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy())
    }
}

/// `fmi2GetTypesPlatform`: `"default"`.
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate` over `entries`. `sink` replaces the C logger of
/// `functions` (tests: an `extern "C"` variadic callback cannot be written
/// in stable Rust).
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_with(
    entries: &[FmuEntry],
    instanceName: fmi2String,
    fmuType: c_int,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
    sink: Option<Box<dyn LogSink>>,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return ptr::null_mut();
        }
        // SAFETY: non-NULL; the importer's struct. Copied: we keep no pointer to it.
        let funcs: fmi2CallbackFunctions = ptr::read(functions);
        let name = c_text(instanceName);
        let sink = sink.or_else(|| {
            funcs.logger.map(|l| {
                Box::new(CLogSink::new(
                    l,
                    funcs.componentEnvironment,
                    name.as_deref().unwrap_or(""),
                )) as Box<dyn LogSink>
            })
        });
        let logging_on = loggingOn != 0;
        let (Some(name), Some(guid)) = (name.as_deref(), c_text(fmuGUID)) else {
            let mut logger = Logger::new(sink, logging_on);
            let what = if instanceName.is_null() {
                "instanceName"
            } else {
                "fmuGUID"
            };
            instantiate_failed(&mut logger, format_args!("argument {what} is NULL"));
            return ptr::null_mut();
        };
        match Instance::instantiate(entries, name, fmuType, &guid, sink, logging_on) {
            Some(inst) => Box::into_raw(Box::new(Component {
                magic: COMPONENT_MAGIC,
                inst,
            })) as fmi2Component,
            None => ptr::null_mut(),
        }
    }));
    result.unwrap_or(ptr::null_mut())
}

/// `fmi2FreeInstance`: frees the instance; NULL is a no-op.
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let Some(inst) = component(c) else { return };
    let _ = catch_unwind(AssertUnwindSafe(|| inst.free_instance()));
    let comp = c as *mut Component;
    (*comp).magic = 0;
    // SAFETY: created by Box::into_raw in instantiate_with; tag was live.
    let boxed = Box::from_raw(comp);
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// `fmi2SetDebugLogging`.
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> Fmi2Status {
    call(c, Func::SetDebugLogging, |inst| {
        if nCategories == 0 {
            return inst.set_debug_logging(loggingOn != 0, None);
        }
        let Some(ptrs) = in_slice(categories, nCategories) else {
            return inst.reject(
                Func::SetDebugLogging,
                format_args!("argument categories is NULL but nCategories = {nCategories}"),
            );
        };
        let mut names: Vec<Cow<str>> = Vec::with_capacity(ptrs.len());
        for (i, &p) in ptrs.iter().enumerate() {
            match c_text(p) {
                Some(n) => names.push(n),
                None => {
                    return inst.reject(
                        Func::SetDebugLogging,
                        format_args!("categories[{i}] is NULL"),
                    )
                }
            }
        }
        let refs: Vec<&str> = names.iter().map(|n| n.as_ref()).collect();
        inst.set_debug_logging(loggingOn != 0, Some(&refs))
    })
}

/// `fmi2SetupExperiment`.
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> Fmi2Status {
    call(c, Func::SetupExperiment, |inst| {
        inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
}

/// `fmi2EnterInitializationMode`.
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> Fmi2Status {
    call(c, Func::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode()
    })
}

/// `fmi2ExitInitializationMode`.
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> Fmi2Status {
    call(c, Func::ExitInitializationMode, |inst| {
        inst.exit_initialization_mode()
    })
}

/// `fmi2Terminate`.
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> Fmi2Status {
    call(c, Func::Terminate, |inst| inst.terminate())
}

/// `fmi2Reset`.
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> Fmi2Status {
    call(c, Func::Reset, |inst| inst.reset())
}

/// `fmi2GetReal`.
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> Fmi2Status {
    call(c, Func::GetReal, |inst| {
        inst.get_real(in_slice(vr, nvr), out_slice(value, nvr))
    })
}

/// `fmi2GetInteger`.
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> Fmi2Status {
    call(c, Func::GetInteger, |inst| {
        inst.get_integer(in_slice(vr, nvr), out_slice(value, nvr))
    })
}

/// `fmi2GetBoolean`.
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> Fmi2Status {
    call(c, Func::GetBoolean, |inst| {
        inst.get_boolean(in_slice(vr, nvr), out_slice(value, nvr))
    })
}

/// `fmi2GetString` (no String variables).
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> Fmi2Status {
    call(c, Func::GetString, |inst| {
        inst.get_string(in_slice(vr, nvr), !value.is_null())
    })
}

/// `fmi2SetReal`.
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> Fmi2Status {
    call(c, Func::SetReal, |inst| {
        inst.set_real(in_slice(vr, nvr), in_slice(value, nvr))
    })
}

/// `fmi2SetInteger`.
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> Fmi2Status {
    call(c, Func::SetInteger, |inst| {
        inst.set_integer(in_slice(vr, nvr), in_slice(value, nvr))
    })
}

/// `fmi2SetBoolean`.
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> Fmi2Status {
    call(c, Func::SetBoolean, |inst| {
        inst.set_boolean(in_slice(vr, nvr), in_slice(value, nvr))
    })
}

/// `fmi2SetString` (no String variables).
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> Fmi2Status {
    call(c, Func::SetString, |inst| {
        inst.set_string(in_slice(vr, nvr), !value.is_null())
    })
}

/// `fmi2GetFMUstate`: `*FMUstate` NULL -> a new state; else the given state
/// (created here, same FMU) is overwritten.
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> Fmi2Status {
    call(c, Func::GetFMUstate, |inst| {
        if FMUstate.is_null() {
            return inst.reject(Func::GetFMUstate, format_args!("argument FMUstate is NULL"));
        }
        let current = *FMUstate;
        if current.is_null() {
            let (status, new) = inst.get_fmu_state(None);
            if let Some(st) = new {
                *FMUstate = Box::into_raw(st) as fmi2FMUstate;
            }
            return status;
        }
        match fmu_state(current) {
            Some(st) => inst.get_fmu_state(Some(st)).0,
            None => inst.reject(
                Func::GetFMUstate,
                format_args!("*FMUstate is not an FMU state created by this FMU"),
            ),
        }
    })
}

/// `fmi2SetFMUstate`.
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> Fmi2Status {
    call(c, Func::SetFMUstate, |inst| match fmu_state(FMUstate) {
        Some(st) => inst.set_fmu_state(st),
        None if FMUstate.is_null() => {
            inst.reject(Func::SetFMUstate, format_args!("argument FMUstate is NULL"))
        }
        None => inst.reject(
            Func::SetFMUstate,
            format_args!("FMUstate is not an FMU state created by this FMU"),
        ),
    })
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to NULL (NULL: no-op).
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> Fmi2Status {
    call(c, Func::FreeFMUstate, |inst| {
        if FMUstate.is_null() {
            return inst.reject(
                Func::FreeFMUstate,
                format_args!("argument FMUstate is NULL"),
            );
        }
        let current = *FMUstate;
        if current.is_null() {
            return Fmi2Status::OK;
        }
        if fmu_state(current).is_none() {
            return inst.reject(
                Func::FreeFMUstate,
                format_args!("*FMUstate is not an FMU state created by this FMU"),
            );
        }
        // SAFETY: a live state of this library, created by Box::into_raw.
        let boxed = Box::from_raw(current as *mut FmuState);
        let (status, back) = inst.free_fmu_state(boxed);
        match back {
            Some(st) => {
                let _ = Box::into_raw(st);
            }
            None => *FMUstate = ptr::null_mut(),
        }
        status
    })
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> Fmi2Status {
    call(c, Func::SerializedFMUstateSize, |inst| {
        match fmu_state(FMUstate) {
            Some(st) => inst.serialized_fmu_state_size(st, size.as_mut()),
            None => inst.reject(
                Func::SerializedFMUstateSize,
                format_args!("FMUstate is NULL or not an FMU state created by this FMU"),
            ),
        }
    })
}

/// `fmi2SerializeFMUstate`.
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> Fmi2Status {
    call(c, Func::SerializeFMUstate, |inst| {
        match fmu_state(FMUstate) {
            Some(st) => inst.serialize_fmu_state(st, out_slice(serializedState as *mut u8, size)),
            None => inst.reject(
                Func::SerializeFMUstate,
                format_args!("FMUstate is NULL or not an FMU state created by this FMU"),
            ),
        }
    })
}

/// `fmi2DeSerializeFMUstate`: `*FMUstate` NULL -> a new state; else the given
/// state (created here, same FMU) is overwritten.
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> Fmi2Status {
    call(c, Func::DeSerializeFMUstate, |inst| {
        if FMUstate.is_null() {
            return inst.reject(
                Func::DeSerializeFMUstate,
                format_args!("argument FMUstate is NULL"),
            );
        }
        let bytes = in_slice(serializedState as *const u8, size);
        let current = *FMUstate;
        if current.is_null() {
            let (status, new) = inst.deserialize_fmu_state(bytes, None);
            if let Some(st) = new {
                *FMUstate = Box::into_raw(st) as fmi2FMUstate;
            }
            return status;
        }
        match fmu_state(current) {
            Some(st) => inst.deserialize_fmu_state(bytes, Some(st)).0,
            None => inst.reject(
                Func::DeSerializeFMUstate,
                format_args!("*FMUstate is not an FMU state created by this FMU"),
            ),
        }
    })
}

/// `fmi2GetDirectionalDerivative`: not supported (Error).
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> Fmi2Status {
    call(c, Func::GetDirectionalDerivative, |inst| {
        inst.get_directional_derivative()
    })
}

/// `fmi2SetRealInputDerivatives`: not supported (Error).
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> Fmi2Status {
    call(c, Func::SetRealInputDerivatives, |inst| {
        inst.set_real_input_derivatives()
    })
}

/// `fmi2GetRealOutputDerivatives`: not supported (Error).
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> Fmi2Status {
    call(c, Func::GetRealOutputDerivatives, |inst| {
        inst.get_real_output_derivatives()
    })
}

/// `fmi2DoStep`.
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> Fmi2Status {
    call(c, Func::DoStep, |inst| {
        inst.do_step(
            currentCommunicationPoint,
            communicationStepSize,
            noSetFMUStatePriorToCurrentPoint != 0,
        )
    })
}

/// `fmi2CancelStep`: Error (no asynchronous steps).
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> Fmi2Status {
    call(c, Func::CancelStep, |inst| inst.cancel_step())
}

/// `fmi2GetStatus` (`s` is an `fmi2StatusKind`).
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    call(c, Func::GetStatus, |inst| {
        inst.get_status(s, !value.is_null())
    })
}

/// `fmi2GetRealStatus` (`s` is an `fmi2StatusKind`).
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Real,
) -> Fmi2Status {
    call(c, Func::GetRealStatus, |inst| {
        inst.get_real_status(s, value.as_mut())
    })
}

/// `fmi2GetIntegerStatus` (`s` is an `fmi2StatusKind`).
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Integer,
) -> Fmi2Status {
    call(c, Func::GetIntegerStatus, |inst| {
        inst.get_integer_status(s, value.as_mut())
    })
}

/// `fmi2GetBooleanStatus` (`s` is an `fmi2StatusKind`).
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Boolean,
) -> Fmi2Status {
    call(c, Func::GetBooleanStatus, |inst| {
        inst.get_boolean_status(s, value.as_mut())
    })
}

/// `fmi2GetStringStatus` (`s` is an `fmi2StatusKind`).
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2String,
) -> Fmi2Status {
    call(c, Func::GetStringStatus, |inst| {
        inst.get_string_status(s, !value.is_null())
    })
}
