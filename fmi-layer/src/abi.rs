//! The C ABI: every function of the surface table ([`crate::surface`]), FMI
//! 2.0 and FMI 3.0, with its C name and signature, generated from the table.
//! They are not exported from here: [`crate::export_fmi2!`] and
//! [`crate::export_fmi3!`] define the `#[no_mangle]` symbols in the library
//! that builds the FMU binary and forward to these (`fmi2Instantiate` to
//! [`instantiate_with`], `fmi3InstantiateCoSimulation` to
//! [`instantiate_co_simulation_with`], with that library's registry).
//!
//! Each function checks the instance pointer (NULL or not created here ->
//! `fmi2Error`, nothing else can be done), turns C pointers and lengths into
//! the `Option`s and slices of [`Instance`] and runs it inside
//! `catch_unwind` (`call`): a panic is logged, puts only that instance
//! into the error state and returns `fmi2Error` (`NULL` for an
//! instantiation). An FMI 3.0 function returns the same outcome as an
//! `fmi3Status`. Model Exchange and Scheduled Execution instantiation return
//! NULL with a message; the functions of features this FMU does not have
//! answer `fmi3Error` with the reason.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

use std::borrow::Cow;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::fmustate::{FmuState, STATE_MAGIC};
use super::instance::{
    instantiate_failed_as, Instance, StateSlot, StatusValue, StepOutputs, UpdateOutputs,
};
use super::logging::{CLogSink, LogSink, Logger};
use super::model::FmuEntry;
use super::state::{Api, Func};
use super::types::*;

/// Tag of a live [`Component`].
pub(crate) const COMPONENT_MAGIC: u64 = 0x434f_4d50_464d_4932; // "COMPFMI2"

/// What an `fmi2Component` / `fmi3Instance` points to.
#[repr(C)]
pub(crate) struct Component {
    pub(crate) magic: u64,
    pub(crate) inst: Instance,
}

/// The `T` behind `p`, if `p` is a live `T` of this library: a `#[repr(C)]`
/// struct whose first field is the tag `magic` ([`Component`], [`FmuState`]).
///
/// # Safety
/// `p` is NULL or what this library returned as a `T` (and was not freed),
/// or at least points to readable memory of a `u64`.
unsafe fn tagged<'a, T>(p: *mut std::ffi::c_void, magic: u64) -> Option<&'a mut T> {
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return None;
    }
    // SAFETY: non-NULL and aligned; the importer passes what this library
    // returned. The tag (the first field) rules out most wrong pointers, and
    // a tagged pointer is a live `T` (the tag is cleared when freed).
    unsafe {
        if ptr::read(p as *const u64) != magic {
            return None;
        }
        Some(&mut *(p as *mut T))
    }
}

/// The instance behind `c`, if `c` is a live component of this library.
///
/// # Safety
/// As [`tagged`].
pub(crate) unsafe fn component<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    // SAFETY: the caller's contract is `tagged`'s.
    unsafe { tagged::<Component>(c, COMPONENT_MAGIC) }.map(|comp| &mut comp.inst)
}

/// Runs `f` on the instance behind `c`, catching panics.
///
/// # Safety
/// As [`component`].
pub(crate) unsafe fn call(
    c: fmi2Component,
    func: Func,
    f: impl FnOnce(&mut Instance) -> Fmi2Status,
) -> Fmi2Status {
    // SAFETY: the caller's contract is `component`'s.
    let Some(inst) = (unsafe { component(c) }) else {
        return Fmi2Status::Error;
    };
    let inst: *mut Instance = inst;
    // SAFETY: `inst` is valid for the whole call; the closure's borrow ends
    // before the panic branch uses it again.
    match catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *inst }))) {
        Ok(status) => status,
        Err(payload) => {
            // SAFETY: as above; the closure that borrowed `inst` has returned.
            let status = catch_unwind(AssertUnwindSafe(|| unsafe {
                (*inst).panicked(func, &*payload)
            }));
            let _ = catch_unwind(AssertUnwindSafe(move || drop(payload)));
            status.unwrap_or(Fmi2Status::Error)
        }
    }
}

/// `n` elements at `p` (`None`: `p` is NULL while `n > 0`, or `n` is absurd).
///
/// # Safety
/// A non-NULL `p` points to `n` initialized elements that nothing mutates
/// while the slice lives (the importer's array and its length).
pub(crate) unsafe fn in_slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        None
    } else {
        // SAFETY: non-NULL, a length that fits `isize`; the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// Mutable variant of [`in_slice`].
///
/// # Safety
/// A non-NULL `p` points to `n` elements that only this slice accesses while
/// it lives (the importer's output array and its length).
pub(crate) unsafe fn out_slice<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        None
    } else {
        // SAFETY: non-NULL, a length that fits `isize`; the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// The FMU state behind `p`, if it is a live state created by this library.
///
/// # Safety
/// As [`tagged`].
pub(crate) unsafe fn fmu_state<'a>(p: fmi2FMUstate) -> Option<&'a mut FmuState> {
    // SAFETY: the caller's contract is `tagged`'s.
    unsafe { tagged(p, STATE_MAGIC) }
}

/// A C string argument as text (`None` for NULL).
///
/// # Safety
/// A non-NULL `p` is a NUL-terminated string that outlives the result.
pub(crate) unsafe fn c_text<'a>(p: fmi2String) -> Option<Cow<'a, str>> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL; the caller's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy())
    }
}

/// `T` as the C type of the function's result (`fmi2Status` into
/// `fmi3Status`, everything else unchanged).
fn to_c<T, U: From<T>>(x: T) -> U {
    U::from(x)
}

/// Defines the functions of the surface table (one `pub unsafe extern "C"
/// fn` per row, or the instantiation function of its `[via ...]`).
macro_rules! abi_functions {
    ({} $($api:ident $iface:ident $func:ident [$($states:tt)*] $(as $fmi3:ident)?
        fn $name:ident $([via $via:ident($entries:ident, $sink:ident)])?
        ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? = $body:expr;)*) => {$(
        abi_function! { [$($via $entries $sink)?] $iface $name ($($arg: $ty),*) ($($ret)?) $body }
    )*};
}

macro_rules! abi_function {
    ([] $iface:ident $name:ident ($($arg:ident: $ty:ty),*) ($($ret:ty)?) $body:expr) => {
        #[doc = concat!("`", stringify!($name), "` (", stringify!($iface), "): `",
            stringify!($body), "`.")]
        #[allow(unused_variables, unused_unsafe)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            // SAFETY: the importer calls with the arguments the standard
            // requires: an instance pointer that an instantiation returned
            // (checked by its tag, `component`), arrays valid for the lengths
            // passed with them or NULL (checked, `in_slice`, `out_slice`),
            // output pointers valid or NULL, NUL-terminated strings.
            to_c(unsafe { $body })
        }
    };
    ([$via:ident $entries:ident $sink:ident] $iface:ident $name:ident
        ($($arg:ident: $ty:ty),*) ($($ret:ty)?) $body:expr) => {
        #[doc = concat!("`", stringify!($name), "` (", stringify!($iface), ") over `",
            stringify!($entries), "`; `", stringify!($sink), "` replaces the importer's C \
            logger (tests: an `extern \"C\"` variadic callback cannot be written in stable Rust).")]
        #[allow(unused_variables, unused_unsafe)]
        pub unsafe fn $via(
            $entries: &[FmuEntry],
            $($arg: $ty,)*
            $sink: Option<Box<dyn LogSink>>,
        ) $(-> $ret)? {
            // SAFETY: as for every function of the table: the importer's
            // arguments as the standard requires them.
            unsafe { $body }
        }
    };
}

crate::fmi_surface!([abi_functions]);

/// Why the functions of features this FMU lacks fail.
const NO_EVENT_MODE: &str =
    "this FMU has no event mode (hasEventMode=\"false\"; instantiate with eventModeUsed = false)";
const NO_CLOCKS: &str = "this FMU has no clocks";
const NO_CONFIGURATION: &str = "this FMU has no structural parameters, so no configuration mode";
const NO_MODEL_EXCHANGE: &str = "Model Exchange functions do not apply to an instance of \
    fmi3InstantiateCoSimulation (an FMU with <ModelExchange> is instantiated for it by \
    fmi3InstantiateModelExchange)";

// ----- the calls of the table that are more than one method -------------------

/// `fmi2Instantiate`.
unsafe fn instantiate2(
    entries: &[FmuEntry],
    instanceName: fmi2String,
    fmuType: c_int,
    fmuGUID: fmi2String,
    functions: *const fmi2CallbackFunctions,
    loggingOn: fmi2Boolean,
    sink: Option<Box<dyn LogSink>>,
) -> fmi2Component {
    new_component(|| {
        if functions.is_null() {
            return None;
        }
        // SAFETY: non-NULL; the importer's struct. Copied: we keep no pointer to it.
        let funcs: fmi2CallbackFunctions = unsafe { ptr::read(functions) };
        // SAFETY: NULL or a NUL-terminated string (the importer's contract).
        let name = unsafe { c_text(instanceName) };
        let env = funcs.componentEnvironment;
        let sink =
            sink.or_else(|| CLogSink::fmi2(funcs.logger, env, name.as_deref().unwrap_or("")));
        let logging_on = loggingOn != 0;
        // SAFETY: as `instanceName`.
        let guid = unsafe { c_text(fmuGUID) };
        let (Some(name), Some(guid)) = (name.as_deref(), guid) else {
            let logger = Logger::for_api(sink, logging_on, Api::Fmi2);
            return null_argument(logger, Func::Instantiate, instanceName.is_null(), "fmuGUID");
        };
        Instance::instantiate(entries, name, fmuType, &guid, sink, logging_on)
    })
}

/// `fmi3InstantiateCoSimulation`. Early return and intermediate variables
/// are not used (`earlyReturnAllowed` is accepted and never acted on; the
/// FMU never returns early); `eventModeUsed = true` is refused.
unsafe fn instantiate3(
    entries: &[FmuEntry],
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    loggingOn: fmi3BooleanIn,
    eventModeUsed: fmi3BooleanIn,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    sink: Option<Box<dyn LogSink>>,
) -> fmi3Instance {
    let sink = sink.or_else(|| CLogSink::fmi3(logMessage, instanceEnvironment));
    // SAFETY: the importer's strings, as `instantiate3_named` requires.
    unsafe {
        instantiate3_named(
            Func::Instantiate,
            instanceName,
            instantiationToken,
            loggingOn,
            sink,
            |n, t, s, l| Instance::instantiate3(entries, n, t, eventModeUsed != 0, s, l),
        )
    }
}

/// `fmi3InstantiateModelExchange`: an instance of an FMU whose description
/// has `<ModelExchange>`, found by its instantiation token.
unsafe fn instantiate3_me(
    entries: &[FmuEntry],
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    loggingOn: fmi3BooleanIn,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    sink: Option<Box<dyn LogSink>>,
) -> fmi3Instance {
    let sink = sink.or_else(|| CLogSink::fmi3(logMessage, instanceEnvironment));
    let func = Func::Fmi3InstantiateModelExchange;
    // SAFETY: the importer's strings, as `instantiate3_named` requires.
    unsafe {
        instantiate3_named(
            func,
            instanceName,
            instantiationToken,
            loggingOn,
            sink,
            |n, t, s, l| Instance::instantiate3_model_exchange(entries, n, t, s, l),
        )
    }
}

/// An FMI 3.0 instantiation `func` under `catch_unwind`: the name and the
/// token read (a NULL one refused under `func`'s name), then
/// `build(name, token, sink, loggingOn)`.
///
/// # Safety
/// `instanceName` and `instantiationToken` are NULL or NUL-terminated
/// strings (the importer's contract).
unsafe fn instantiate3_named(
    func: Func,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    loggingOn: fmi3BooleanIn,
    sink: Option<Box<dyn LogSink>>,
    build: impl FnOnce(&str, &str, Option<Box<dyn LogSink>>, bool) -> Option<Instance>,
) -> fmi3Instance {
    new_component(|| {
        let logging_on = loggingOn != 0;
        // SAFETY: NULL or NUL-terminated strings (the importer's contract).
        let (name, token) = unsafe { (c_text(instanceName), c_text(instantiationToken)) };
        let (Some(name), Some(token)) = (name, token) else {
            let logger = Logger::for_api(sink, logging_on, Api::Fmi3);
            return null_argument(logger, func, instanceName.is_null(), "instantiationToken");
        };
        build(&name, &token, sink, logging_on)
    })
}

/// A Model Exchange function of FMI 3.0 (`func`): `f` on a Model Exchange
/// instance; on any other instance the function of a feature it lacks,
/// `fmi3Error` with `why` in every state.
unsafe fn model_exchange(
    instance: fmi3Instance,
    func: Func,
    why: &str,
    f: impl FnOnce(&mut Instance) -> Fmi2Status,
) -> Fmi2Status {
    // SAFETY: the importer's instance (tag-checked).
    unsafe {
        call(instance, func, |inst| {
            if inst.is_model_exchange() {
                f(inst)
            } else {
                inst.unsupported_in_any_state(func, why)
            }
        })
    }
}

/// A failed instantiation: `instanceName` (if `name_null`) or the argument
/// `other` is NULL; logged through `logger`, no instance.
fn null_argument(mut logger: Logger, func: Func, name_null: bool, other: &str) -> Option<Instance> {
    let what = if name_null { "instanceName" } else { other };
    instantiate_failed_as(&mut logger, func, format_args!("argument {what} is NULL"));
    None
}

/// The pointer handed to the importer for the instance that `build` (run
/// inside `catch_unwind`) creates; NULL for none or a panic.
fn new_component(build: impl FnOnce() -> Option<Instance>) -> fmi2Component {
    match catch_unwind(AssertUnwindSafe(build)) {
        Ok(Some(inst)) => Box::into_raw(Box::new(Component {
            magic: COMPONENT_MAGIC,
            inst,
        })) as fmi2Component,
        _ => ptr::null_mut(),
    }
}

/// A failed instantiation of another interface type: the reason logged
/// through the importer's callback, NULL.
fn refuse_instantiation(
    logMessage: Option<fmi3LogMessageCallback>,
    env: fmi3InstanceEnvironment,
    func: Func,
    reason: &str,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let mut logger = Logger::for_api(CLogSink::fmi3(logMessage, env), true, Api::Fmi3);
        logger.begin(func);
        logger.error(format_args!(
            "{reason}; no instance was created (NULL); use fmi3InstantiateCoSimulation"
        ));
    }));
    ptr::null_mut()
}

/// `fmi2FreeInstance`, `fmi3FreeInstance`: frees the instance; NULL is a no-op.
unsafe fn free_instance(c: fmi2Component) {
    // SAFETY: the caller's contract is `component`'s.
    let Some(inst) = (unsafe { component(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| inst.free_instance()));
    let comp = c as *mut Component;
    // SAFETY: a live component (tag checked above), created by Box::into_raw
    // in `new_component`; the tag is cleared so that a second free is refused.
    let boxed = unsafe {
        (*comp).magic = 0;
        Box::from_raw(comp)
    };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// `fmi2SetDebugLogging`, `fmi3SetDebugLogging`.
unsafe fn set_debug_logging(
    c: fmi2Component,
    logging_on: bool,
    nCategories: usize,
    categories: *const fmi2String,
) -> Fmi2Status {
    // SAFETY: the importer's instance and its array of `nCategories` strings.
    unsafe {
        call(c, Func::SetDebugLogging, |inst| {
            if nCategories == 0 {
                return inst.set_debug_logging(logging_on, None);
            }
            let Some(ptrs) = in_slice(categories, nCategories) else {
                return inst.reject(
                    Func::SetDebugLogging,
                    format_args!("argument categories is NULL but nCategories = {nCategories}"),
                );
            };
            let names: Option<Vec<Cow<str>>> = ptrs.iter().map(|&p| c_text(p)).collect();
            let Some(names) = names else {
                let i = ptrs.iter().position(|p| p.is_null()).unwrap_or_default();
                let reason = format_args!("categories[{i}] is NULL");
                return inst.reject(Func::SetDebugLogging, reason);
            };
            let refs: Vec<&str> = names.iter().map(|n| n.as_ref()).collect();
            inst.set_debug_logging(logging_on, Some(&refs))
        })
    }
}

/// `fmi2GetFMUstate`, `fmi2DeSerializeFMUstate`, `fmi2FreeFMUstate`: `f`
/// on the slot `*FMUstate`: NULL -> a new state; else the given state
/// (created here, same FMU), overwritten or freed.
///
/// # Safety
/// `c` as for [`component`]; `FMUstate` NULL or valid.
unsafe fn into_fmu_state(
    c: fmi2Component,
    func: Func,
    FMUstate: *mut fmi2FMUstate,
    f: impl FnOnce(&mut Instance, StateSlot<'_>) -> Fmi2Status,
) -> Fmi2Status {
    // SAFETY: the importer's instance; `FMUstate` NULL (checked) or valid.
    unsafe {
        call(c, func, |inst| {
            let Some(slot) = FMUstate.as_mut() else {
                return inst.reject(func, format_args!("argument FMUstate is NULL"));
            };
            if slot.is_null() {
                return f(inst, StateSlot::New(slot));
            }
            match fmu_state(*slot) {
                Some(st) => f(inst, StateSlot::Reuse(st)),
                None => not_a_state(inst, func, "*FMUstate is"),
            }
        })
    }
}

/// The error of `func` that an FMU state argument is not one of this FMU
/// (`what`: the argument and how it fails, e.g. `*FMUstate is`).
fn not_a_state(inst: &mut Instance, func: Func, what: &str) -> Fmi2Status {
    inst.reject(
        func,
        format_args!("{what} not an FMU state created by this FMU"),
    )
}

/// `fmi2SetFMUstate`.
unsafe fn set_fmu_state(c: fmi2Component, FMUstate: fmi2FMUstate) -> Fmi2Status {
    // SAFETY: the importer's instance and state (both tag-checked).
    unsafe {
        call(c, Func::SetFMUstate, |inst| match fmu_state(FMUstate) {
            Some(st) => inst.set_fmu_state(st),
            None if FMUstate.is_null() => {
                inst.reject(Func::SetFMUstate, format_args!("argument FMUstate is NULL"))
            }
            None => not_a_state(inst, Func::SetFMUstate, "FMUstate is"),
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to NULL (NULL: no-op),
/// its argument checked as by [`into_fmu_state`].
unsafe fn free_fmu_state(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> Fmi2Status {
    // SAFETY: the importer's instance; `FMUstate` non-NULL (checked) and valid
    // where the slot is an existing state, which was created by Box::into_raw
    // here and is no longer borrowed once freed.
    unsafe {
        into_fmu_state(c, Func::FreeFMUstate, FMUstate, |inst, slot| {
            let StateSlot::Reuse(st) = slot else {
                return Fmi2Status::OK;
            };
            let status = inst.free_fmu_state();
            if status == Fmi2Status::OK {
                drop(Box::from_raw(st as *mut FmuState));
                *FMUstate = ptr::null_mut();
            }
            status
        })
    }
}

/// `f` on a state of this library (`fmi2SerializedFMUstateSize`,
/// `fmi2SerializeFMUstate`).
unsafe fn with_fmu_state(
    c: fmi2Component,
    func: Func,
    FMUstate: fmi2FMUstate,
    f: impl FnOnce(&mut Instance, &FmuState) -> Fmi2Status,
) -> Fmi2Status {
    // SAFETY: the importer's instance and state (both tag-checked).
    unsafe {
        call(c, func, |inst| match fmu_state(FMUstate) {
            Some(st) => f(inst, st),
            None => not_a_state(inst, func, "FMUstate is NULL or"),
        })
    }
}

/// A function of a feature this FMU does not have: `fmi2Error` or
/// `fmi3Error`, `why` logged ([`Instance::unsupported`]).
unsafe fn unsupported(instance: fmi3Instance, func: Func, why: &str) -> Fmi2Status {
    // SAFETY: the importer's instance (tag-checked).
    unsafe { call(instance, func, |inst| inst.unsupported(func, why)) }
}

/// `fmi2Get*Status` (`func`) of status kind `kind`, its value pointer
/// `value` as `as_value` makes it a [`StatusValue`].
unsafe fn status<'a, T: 'a>(
    c: fmi2Component,
    func: Func,
    kind: c_int,
    value: *mut T,
    as_value: impl FnOnce(&'a mut T) -> StatusValue<'a>,
) -> Fmi2Status {
    // SAFETY: the importer's instance (tag-checked); `value` NULL or valid.
    let value = unsafe { value.as_mut() }.map_or(StatusValue::Null, as_value);
    // SAFETY: as above.
    unsafe { call(c, func, |inst| inst.get_status(func, kind, value)) }
}

/// A getter or setter of a type this FMU has no variable of (the type is
/// the name of `func` after `fmi3Get`/`fmi3Set`): no value reference is OK,
/// any is an error naming the variable's real type.
unsafe fn no_variables(
    instance: fmi3Instance,
    func: Func,
    vr: Option<&[u32]>,
    n_values: usize,
    values_null: bool,
) -> Fmi2Status {
    let type_name = &func.name()["fmi3Get".len()..];
    // SAFETY: the importer's instance (tag-checked).
    unsafe {
        call(instance, func, |inst| {
            inst.no_variables_of_type(func, type_name, vr, n_values, n_values == 0 || !values_null)
        })
    }
}
