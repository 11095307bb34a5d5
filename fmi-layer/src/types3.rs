//! C types of the FMI 3.0 interface, laid out as in `fmi3PlatformTypes.h`
//! and `fmi3FunctionTypes.h` (FMI 3.0 standard, section 2.2).
//!
//! `fmi3Boolean` is C `bool`: one byte. Values the importer passes in are
//! read as `u8` ([`fmi3BooleanIn`]) and checked, so a byte other than 0 or 1
//! is an error message instead of undefined behaviour in Rust. Values this
//! library writes are always 0 or 1.

#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_void};

use super::types::Fmi2Status;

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
