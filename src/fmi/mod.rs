//! The generic FMI 2.0 Co-Simulation layer: C ABI exports, the state machine
//! (enforced once, here), logging through the importer's callback, FMU state
//! get/set/serialize. It knows nothing about robots: an FMU plugs in by
//! implementing [`FmuModel`] and listing itself in [`crate::fmus::registry`].

mod model;
pub use model::*;
