//! The two FMU definitions. Each has one variable table (its
//! [`model_description::ModelDescription`]), read by the C layer, the XML
//! writer, the documentation and the tests.

pub mod contract;
pub mod controller;
pub mod controller_vrs;
mod errors;
pub mod plant;
pub mod plant_vrs;
pub mod robot_params;
pub mod vars;
pub mod vr_table;

use crate::fmi::FmuEntry;

static REGISTRY: [FmuEntry; 2] = [
    FmuEntry {
        description: plant::description,
        instantiate: plant::instantiate,
    },
    FmuEntry {
        description: controller::description,
        instantiate: controller::instantiate,
    },
];

/// The declared ranges of the FMU `md` describes (by model name), if it is one of these.
pub fn ranges(md: &model_description::ModelDescription) -> Option<&'static vars::Ranges> {
    match md.model_name.as_str() {
        plant::MODEL_IDENTIFIER => Some(plant::ranges()),
        controller::MODEL_IDENTIFIER => Some(controller::ranges()),
        _ => None,
    }
}

/// Every FMU this shared library implements; `fmi2Instantiate` picks one by GUID.
pub fn registry() -> &'static [FmuEntry] {
    &REGISTRY
}
