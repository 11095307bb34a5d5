//! C types of the FMI 2.0 and FMI 3.0 interfaces. FMI 2.0: laid out exactly as in
//! `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h` (FMI 2.0 standard,
//! sections 2.1.2 and 2.1.3).
//!
//! Enumerations that the importer passes *in* (`fmi2Type`, `fmi2StatusKind`)
//! are received as `c_int` at the ABI and converted with `from_raw`, so an
//! out-of-range value from C is an error message instead of undefined
//! behaviour. `fmi2Status`, which only this library produces, is a
//! `#[repr(C)]` enum.

//! FMI 3.0: laid out as in `fmi3PlatformTypes.h`
//! and `fmi3FunctionTypes.h` (FMI 3.0 standard, section 2.2).
//!
//! `fmi3Boolean` is C `bool`: one byte. Values the importer passes in are
//! read as `u8` ([`fmi3BooleanIn`]) and checked, so a byte other than 0 or 1
//! is an error message instead of undefined behaviour in Rust. Values this
//! library writes are always 0 or 1.

#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: pointer to an FMU instance.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: importer's pointer, handed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (`fmi2True` = 1, `fmi2False` = 0).
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`: NUL-terminated C string.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

named_enum! {
    /// `fmi2Status` (section 2.1.3): result of every FMI function.
    #[repr(C)]
    #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
    pub enum Fmi2Status {
        OK = "fmi2OK",
        Warning = "fmi2Warning",
        Discard = "fmi2Discard",
        Error = "fmi2Error",
        Fatal = "fmi2Fatal",
        Pending = "fmi2Pending",
    }
    /// The C name, e.g. `"fmi2Error"`.
    fn name -> &'static str
}

named_enum! {
    /// `fmi2Type` (section 2.1.5): which interface `fmi2Instantiate` is asked for.
    #[repr(C)]
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum Fmi2Type {
        ModelExchange = "fmi2ModelExchange",
        CoSimulation = "fmi2CoSimulation",
    }
    /// The C name, e.g. `"fmi2CoSimulation"`.
    fn name -> &'static str
}

named_enum! {
    /// `fmi2StatusKind` (section 4.2.3): what `fmi2Get*Status` is asked for.
    #[repr(C)]
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum Fmi2StatusKind {
        DoStepStatus = "fmi2DoStepStatus",
        PendingStatus = "fmi2PendingStatus",
        LastSuccessfulTime = "fmi2LastSuccessfulTime",
        Terminated = "fmi2Terminated",
    }
    /// The C name, e.g. `"fmi2LastSuccessfulTime"`.
    fn name -> &'static str
}

/// `fmi2CallbackLogger`: variadic in C (`const char* message, ...`). This
/// library passes the formatted text as `message`, `%` written `%%` and `#`
/// written `##` ([`super::logging::escape_message`]), and no variadic
/// argument.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    Fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
/// `fmi2CallbackAllocateMemory` (not used: Rust allocates).
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory` (not used).
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished` (not used: no asynchronous `fmi2DoStep`).
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, Fmi2Status);

/// `fmi2CallbackFunctions` (section 2.1.5). A NULL function pointer is `None`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    pub stepFinished: Option<fmi2StepFinished>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo` (section 3.2.2), filled by `fmi2NewDiscreteStates`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

// ----- FMI 3.0 ---------------------------------------------------------------

/// `fmi3Instance`.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: the importer's pointer, handed back to its callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`.
pub type fmi3ValueReference = u32;
/// `fmi3Float32`.
pub type fmi3Float32 = f32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int8`.
pub type fmi3Int8 = i8;
/// `fmi3UInt8`.
pub type fmi3UInt8 = u8;
/// `fmi3Int16`.
pub type fmi3Int16 = i16;
/// `fmi3UInt16`.
pub type fmi3UInt16 = u16;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3UInt32`.
pub type fmi3UInt32 = u32;
/// `fmi3Int64`.
pub type fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type fmi3UInt64 = u64;
/// `fmi3Boolean` as this library writes it (C `bool`, 0 or 1).
pub type fmi3Boolean = bool;
/// `fmi3Boolean` as the importer passes it in: read as a byte, checked.
pub type fmi3BooleanIn = u8;
/// `fmi3Char`.
pub type fmi3Char = c_char;
/// `fmi3String`.
pub type fmi3String = *const fmi3Char;
/// `fmi3Byte`.
pub type fmi3Byte = u8;
/// `fmi3Binary`.
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock` (C `bool`).
pub type fmi3Clock = u8;

/// `fmi3Status` (section 2.2.3).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Fmi3Status {
    OK = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl From<Fmi2Status> for Fmi3Status {
    /// The same outcome (`fmi2Pending` is never produced on the FMI 3.0 path;
    /// it would be an error).
    fn from(s: Fmi2Status) -> Self {
        match s {
            Fmi2Status::OK => Fmi3Status::OK,
            Fmi2Status::Warning => Fmi3Status::Warning,
            Fmi2Status::Discard => Fmi3Status::Discard,
            Fmi2Status::Error | Fmi2Status::Pending => Fmi3Status::Error,
            Fmi2Status::Fatal => Fmi3Status::Fatal,
        }
    }
}

/// `fmi3DependencyKind` (section 2.2.10).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi3DependencyKind {
    Independent = 0,
    Constant = 1,
    Fixed = 2,
    Tunable = 3,
    Discrete = 4,
    Dependent = 5,
}

/// `fmi3IntervalQualifier` (clocks; never written by this library).
pub type fmi3IntervalQualifier = i32;

/// `fmi3LogMessageCallback`: not variadic; `message` is plain text.
pub type fmi3LogMessageCallback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    Fmi3Status,
    fmi3String, // category
    fmi3String, // message
);

/// `fmi3IntermediateUpdateCallback` (never called: no intermediate update).
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    fmi3Float64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
);

/// `fmi3ClockUpdateCallback` (Scheduled Execution; never called).
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(fmi3InstanceEnvironment);
/// `fmi3LockPreemptionCallback` (Scheduled Execution; never called).
pub type fmi3LockPreemptionCallback = unsafe extern "C" fn();
/// `fmi3UnlockPreemptionCallback` (Scheduled Execution; never called).
pub type fmi3UnlockPreemptionCallback = unsafe extern "C" fn();
