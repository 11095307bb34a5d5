//! The generic FMI 2.0 Co-Simulation layer: C ABI exports, the state machine
//! (enforced once, here), logging through the importer's callback, FMU state
//! get/set/serialize. It knows nothing about robots: an FMU plugs in by
//! implementing [`FmuModel`] and listing itself in [`crate::fmus::registry`].
//!
//! * [`types`]: `#[repr(C)]` types of `fmi2TypesPlatform.h`/`fmi2FunctionTypes.h`.
//! * [`state`]: machine states, functions and the table of section 4.2.4.
//! * [`instance`]: [`Instance`], the safe core (one per FMU instance).
//! * [`logging`]: log categories ([`log_categories`]), [`Logger`], [`LogSink`].
//! * [`fmustate`]: [`FmuState`] and its serialized format.
//! * [`abi`]: the exported `fmi2*` functions.
//!
//! An FMU definition implements [`FmuModel`], puts [`log_categories`] into its
//! description's `log_categories`, and adds an [`FmuEntry`] to the registry.

pub mod abi;
pub mod fmustate;
pub mod index;
pub mod instance;
pub mod logging;
mod model;
pub mod state;
pub mod types;

#[cfg(test)]
mod tests;

pub use fmustate::FmuState;
pub use instance::Instance;
pub use logging::{log_categories, LogCategory, LogSink, Logger};
pub use model::*;
pub use state::{Func, MachineState};
pub use types::{Fmi2Status, Fmi2StatusKind, Fmi2Type};
