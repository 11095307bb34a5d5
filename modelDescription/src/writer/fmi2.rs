//! What the FMI 2.0 `modelDescription.xml` writes its own way: the `guid`,
//! `<ScalarVariable>` with a nested type element (`<Real>`, `<Integer>`,
//! `<Enumeration>`, `<Boolean>`), Enumeration types in
//! `<SimpleType><Enumeration>`, and a ModelStructure of 1-based indices.

use super::{document, unknown, Elem, Standard, Var, Xml};
use crate::{ModelDescription, Unknown, VarType};

/// The FMI 2.0 writer: every scalar is a variable.
struct Fmi2;

/// The FMI 2.0 `modelDescription.xml` of `md` (UTF-8, two-space indent,
/// trailing newline).
pub fn to_xml(md: &ModelDescription) -> String {
    document(md, &Fmi2, &md.guid)
}

/// Deterministic GUID of `md`: the first 16 bytes of the SHA-256 of
/// [`to_xml`] of `md` with an empty `guid`, as `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid(md: &ModelDescription) -> String {
    super::digest_id(&document(md, &Fmi2, ""))
}

impl Standard for Fmi2 {
    const FMI_VERSION: &'static str = "2.0";
    const ID_ATTRIBUTE: &'static str = "guid";
    const MORE_ROOT_ATTRIBUTES: &'static [(&'static str, &'static str)] =
        &[("numberOfEventIndicators", "0")];
    const ENUMERATION_TYPE: &'static [&'static str] = &["SimpleType", "Enumeration"];
    const CO_SIMULATION: &'static [&'static str] = &[
        "needsExecutionTool",
        "canHandleVariableCommunicationStepSize",
        "canInterpolateInputs",
        "maxOutputDerivativeOrder",
        "canRunAsynchronuously",
        "canBeInstantiatedOnlyOncePerProcess",
        "canNotUseMemoryManagementFunctions",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "providesDirectionalDerivative",
    ];

    const MODEL_EXCHANGE: &'static [&'static str] = &[
        "needsExecutionTool",
        "completedIntegratorStepNotNeeded",
        "canBeInstantiatedOnlyOncePerProcess",
        "canNotUseMemoryManagementFunctions",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "providesDirectionalDerivative",
    ];

    /// Every scalar; a state derivative with the index of its state.
    fn variables<'a>(&'a self, md: &'a ModelDescription) -> Vec<Var<'a>> {
        let ms = &md.model_structure;
        let state_of = |i: usize| {
            let k = ms.derivatives.iter().position(|u| u.index == i + 1)?;
            ms.states.get(k).map(|&s| s as u64)
        };
        md.variables
            .iter()
            .enumerate()
            .map(|(i, v)| Var {
                derivative: state_of(i),
                ..Var::scalar(v)
            })
            .collect()
    }

    /// `<ScalarVariable>` with the common attributes and `initial`, the type
    /// element inside it with the rest.
    fn write_variable(w: &mut Xml, var: &Var) {
        let mut e = Elem::new("ScalarVariable");
        var.common(&mut e);
        var.initial(&mut e);
        e.open(w);
        let mut t = Elem::new(match var.scalars[0].var_type {
            VarType::Real { .. } => "Real",
            VarType::Integer { .. } => "Integer",
            VarType::Enumeration { .. } => "Enumeration",
            VarType::Boolean { .. } => "Boolean",
        });
        var.declared_type(&mut t);
        var.value(&mut t);
        if let Some(state) = var.derivative {
            t.attr("derivative", &state.to_string());
        }
        t.empty(w);
        e.close(w);
    }

    /// `<Outputs>`, `<Derivatives>` and `<InitialUnknowns>` of `<Unknown>`s
    /// as they are in `md`.
    fn model_structure(&self, md: &ModelDescription) -> Vec<(Option<&'static str>, Vec<Elem>)> {
        let ms = &md.model_structure;
        let group = |name, unknowns: &[Unknown]| {
            let entries = unknowns
                .iter()
                .map(|u| unknown("Unknown", "index", u.index, u.dependencies.as_ref()))
                .collect();
            (Some(name), entries)
        };
        vec![
            group("Outputs", &ms.outputs),
            group("Derivatives", &ms.derivatives),
            group("InitialUnknowns", &ms.initial_unknowns),
        ]
    }
}
