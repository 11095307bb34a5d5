//! The generic FMI 2.0 and FMI 3.0 Co-Simulation layer, and Model Exchange
//! of both for an FMU that describes it: C ABI exports, the
//! state machine (enforced once, here, one table for both standards), logging
//! through the importer's callback, FMU state get/set/serialize. It knows
//! nothing about robots: an FMU plugs in by implementing [`FmuModel`] and
//! being listed in the registry that the library building the shared object
//! passes to [`export_fmi2!`] and [`export_fmi3!`].
//!
//! * [`types`]: `#[repr(C)]` types of the FMI 2.0 and FMI 3.0 headers.
//! * [`state`]: machine states, functions and the table (FMI 2.0 section
//!   4.2.4, FMI 3.0 Co-Simulation without event mode).
//! * [`instance`]: [`Instance`], the safe core (one per FMU instance); its
//!   FMI 3.0 methods where FMI 3.0 differs (arrays, types, dependencies).
//! * [`index`]: the variables of an FMU by value reference (FMI 2.0), and its FMI 3.0 variables (from `model_description::fmi3`).
//! * [`logging`]: log categories ([`log_categories`]), [`Logger`], [`LogSink`].
//! * [`fmustate`]: [`FmuState`] and its serialized format.
//! * [`surface`]: THE table of every C function (name, arguments, interface
//!   type, allowed states, the call it forwards to), read by [`state`],
//!   [`abi`] and [`export`].
//! * [`abi`]: the `fmi2*` and `fmi3*` functions with their C signatures.
//! * [`export`]: [`export_fmi2!`], [`export_fmi3!`], which export them as C
//!   symbols bound to a registry.
//!
//! An FMU definition implements [`FmuModel`], puts [`log_categories`] into its
//! description's `log_categories` and [`co_simulation_capabilities`] into its
//! `co_simulation`, and adds an [`FmuEntry`] to the registry that the shared
//! library exports with `fmi_layer::export_fmi2!(crate::registry)`:
//!
//! ```ignore
//! fn description() -> &'static ModelDescription {
//!     static D: OnceLock<ModelDescription> = OnceLock::new();
//!     D.get_or_init(|| ModelDescription {
//!         co_simulation: fmi::co_simulation_capabilities("Plant"),
//!         log_categories: fmi::log_categories(),
//!         ..
//!     })
//! }
//! fn instantiate() -> Box<dyn FmuModel> { Box::new(Plant::new(description())) }
//! pub const PLANT: FmuEntry = FmuEntry { description, instantiate };
//! ```
//!
//! The layer checks the state machine, value references, types,
//! causality/variability, finiteness of Reals and the communication points
//! before calling the model, so model code only computes. Every `fmi2Error`
//! puts the instance into the error state; a model panic is caught, logged
//! and turned into `fmi2Error` for that instance only.

#![deny(clippy::undocumented_unsafe_blocks)]

/// Defines an enum whose variants are numbered from 0 in the order written,
/// with `ALL` (every variant, in that order), `from_raw` (the variant of a
/// number, as C passes it in) and the method `$method` (each variant's name
/// `$name`, of type `$ty`).
macro_rules! named_enum {
    ($(#[$meta:meta])* pub enum $enum:ident { $($(#[$vmeta:meta])* $v:ident = $name:expr,)* }
        $(#[$mmeta:meta])* fn $method:ident -> $ty:ty) => {
        $(#[$meta])*
        pub enum $enum {
            $($(#[$vmeta])* $v,)*
        }

        impl $enum {
            /// Every variant, in order (`ALL[v as usize]` is `v`).
            pub const ALL: [$enum; [$(stringify!($v)),*].len()] = [$($enum::$v),*];

            /// The variant numbered `raw`; `None` if there is none.
            pub fn from_raw(raw: impl TryInto<usize>) -> Option<Self> {
                Self::ALL.get(raw.try_into().ok()?).copied()
            }

            $(#[$mmeta])*
            pub fn $method(self) -> $ty {
                match self {
                    $($enum::$v => $name,)*
                }
            }
        }
    };
}

pub mod abi;
pub mod export;
pub mod fields;
pub mod fmustate;
pub mod index;
pub mod instance;
pub mod logging;
mod model;
pub mod state;
pub mod surface;
pub mod types;

#[cfg(test)]
mod tests;

pub use fmustate::FmuState;
pub use instance::Instance;
pub use logging::{log_categories, LogCategory, LogSink, Logger};
pub use model::*;
pub use state::{Func, MachineState};
pub use types::{Fmi2Status, Fmi2StatusKind, Fmi2Type};

/// The `<ModelExchange>` capability flags (FMI 2.0 section 3.3) that match
/// this layer: FMU state get/set and serialization; no directional
/// derivatives (an FMU that implements [`FmuModel::directional_derivative`]
/// sets `provides_directional_derivative`, here and in `<CoSimulation>`);
/// the importer's memory functions are never used.
pub fn model_exchange_capabilities(model_identifier: &str) -> model_description::ModelExchange {
    model_description::ModelExchange {
        model_identifier: model_identifier.to_string(),
        needs_execution_tool: false,
        completed_integrator_step_not_needed: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
    }
}

/// The `<CoSimulation>` capability flags (FMI 2.0 section 4.3.1) that match
/// this layer: variable step size, FMU state get/set and serialization; no
/// input interpolation, output derivatives, directional derivatives or
/// asynchronous steps; the importer's memory functions are never used.
pub fn co_simulation_capabilities(model_identifier: &str) -> model_description::CoSimulation {
    model_description::CoSimulation {
        model_identifier: model_identifier.to_string(),
        needs_execution_tool: false,
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        max_output_derivative_order: 0,
        can_run_asynchronuously: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
    }
}
