//! The two FMU definitions. Each has one variable table (its
//! [`model_description::ModelDescription`]), read by the C layer, the XML
//! writer, the documentation and the tests.

use crate::fmi::FmuEntry;

/// Every FMU this shared library implements; `fmi2Instantiate` picks one by GUID.
pub fn registry() -> &'static [FmuEntry] {
    &[]
}
