//! `spacerobot`: the continuum free-floating space robot of Tang et al. (2025)
//! as a physics library, plus the FMI 2.0 Co-Simulation layer and the two FMU
//! definitions built on it.
//!
//! * [`model`]: robot model (PCC kinematics, momentum, Lagrangian dynamics,
//!   integrators). Knows nothing about FMI.
//! * [`control`]: attitude helpers, convergence laws, task trajectory,
//!   planner and tracking controller. Knows nothing about FMI.
//! * [`fmi`]: the generic FMI 2.0 Co-Simulation layer (C ABI, state machine,
//!   logging, FMU state). Knows nothing about robots.
//! * [`fmus`]: the two FMUs (variable tables + glue between the layers).
//! * [`fmtnum`]: numbers in messages (shortest exact form).

pub mod control;
pub mod fmi;
pub mod fmtnum;
pub mod fmus;
pub mod model;
