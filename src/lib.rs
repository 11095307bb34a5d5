//! `spacerobot`: the continuum free-floating space robot of Tang et al. (2025)
//! as a physics library, plus the FMI 2.0 and FMI 3.0 Co-Simulation layer and
//! the two FMU definitions built on it.
//!
//! * [`model`]: robot model (PCC kinematics, momentum, Lagrangian dynamics,
//!   integrators). Knows nothing about FMI.
//! * [`control`]: attitude helpers, convergence laws, task trajectory,
//!   planner and tracking controller. Knows nothing about FMI.
//! * [`fmi`]: the generic FMI 2.0 and FMI 3.0 Co-Simulation layer, the `fmi-layer` crate
//!   (C ABI, state machine, logging, FMU state). Knows nothing about robots.
//! * [`fmus`]: the two FMUs (variable tables + glue between the layers).
//! * [`ffi`]: the exported FMI 2.0 and FMI 3.0 C symbols, bound to [`fmus::registry`].
//! * [`fmtnum`]: numbers in messages (shortest exact form), the `fmtnum` crate.

pub mod control;
pub mod fmus;
pub mod model;

pub use fmi_layer as fmi;
pub use fmtnum;

/// The FMI 2.0 C API of `libspacerobot.so`: every `fmi2*` symbol, serving the
/// FMUs of [`fmus::registry`] (`fmi2Instantiate` picks one by GUID).
pub mod ffi {
    fmi_layer::export_fmi2!(crate::fmus::registry);
    fmi_layer::export_fmi3!(crate::fmus::registry);
}
