//! One FMU instance through the exported FMI 2.0 C functions, in process
//! (the same code as the FMU binary): callbacks without a logger, the Real
//! variables of a causality with their start values, and an instance
//! initialized with its Real inputs set in Initialization Mode, as a master
//! does (the controller warns about inputs never set). Shared by the tests
//! and the benches that count allocations.
#![allow(dead_code)]

use model_description::{Causality, ModelDescription, VarType};
use spacerobot::ffi::*;
use spacerobot::fmi::types::{fmi2CallbackFunctions, fmi2Component, Fmi2Status};
use std::ffi::CStr;
use std::ptr::{null, null_mut};

/// Callbacks with no logger and no memory functions.
pub fn no_callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

/// The value references and start values (0 where none) of the Real
/// variables of `causality`, in the description's order.
pub fn reals(desc: &ModelDescription, causality: Causality) -> (Vec<u32>, Vec<f64>) {
    desc.variables
        .iter()
        .filter(|v| v.causality == causality)
        .filter_map(|v| match v.var_type {
            VarType::Real { start, .. } => Some((v.value_reference, start.unwrap_or(0.0))),
            _ => None,
        })
        .unzip()
}

/// A Co-Simulation instance `name` of the FMU of `guid`, set up at t = 0 and
/// initialized with the Real inputs `vrs` set to `vals` in Initialization
/// Mode (every call asserted OK).
///
/// # Safety
/// `cb` must outlive the instance.
pub unsafe fn initialized(
    name: &CStr,
    guid: &CStr,
    cb: &fmi2CallbackFunctions,
    vrs: &[u32],
    vals: &[f64],
) -> fmi2Component {
    let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), cb, 0, 0);
    assert!(!c.is_null());
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::OK);
    assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::OK);
    let s = fmi2SetReal(c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
    assert_eq!(s, Fmi2Status::OK);
    assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::OK);
    c
}
