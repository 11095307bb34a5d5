//! What the FMI 3.0 `modelDescription.xml` (Co-Simulation, and Model
//! Exchange where the description has it) writes its own way, through the
//! FMI 3.0 view ([`crate::fmi3::view`]):
//!
//! * the `instantiationToken`, and `providesPerElementDependencies="true"`
//!   and `hasEventMode="false"`, which are always written;
//! * the variables are `<Float64>`, `<Int32>`, `<Enumeration>` and
//!   `<Boolean>` elements (no nested type element), runs `q[1]`..`q[n]` are
//!   one array `q` with `<Dimension start="n"/>` and a space-separated list
//!   of start values;
//! * the first variable is the independent variable `time`;
//! * Enumeration types are `<EnumerationType>`;
//! * `ModelStructure` lists `<Output>`, `<ContinuousStateDerivative>` and
//!   `<InitialUnknown>` elements whose `valueReference` and `dependencies`
//!   are value references, not indices; a derivative's `derivative`
//!   attribute is its state's value reference.

use std::fmt;

use super::{document, unknown, Elem, Standard, Var, Xml};
use crate::fmi3::{view, Type3, Variable3, View3, ViewError};
use crate::{Causality, ModelDescription, ScalarVariable, Unknown, VarType, Variability};

/// Name of the independent variable.
pub const TIME_NAME: &str = "time";
/// Description of the independent variable.
pub const TIME_DESCRIPTION: &str = "Simulation time";

/// Why a description has no FMI 3.0 `modelDescription.xml`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Error3 {
    /// The description has no FMI 3.0 view.
    View(ViewError),
    /// Some elements of an array have a start value and some do not: FMI
    /// 3.0 gives an array one list of start values for all its elements.
    PartialStart { name: String },
    /// A variable is called like the independent variable ([`TIME_NAME`]).
    TimeNameTaken,
}

impl fmt::Display for Error3 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error3::View(e) => e.fmt(f),
            Error3::PartialStart { name } => write!(
                f,
                "the FMI 3.0 array '{name}' needs a start value for every element or for none"
            ),
            Error3::TimeNameTaken => write!(
                f,
                "a variable is named '{TIME_NAME}', the name of the FMI 3.0 independent variable"
            ),
        }
    }
}

impl std::error::Error for Error3 {}

impl From<ViewError> for Error3 {
    fn from(e: ViewError) -> Self {
        Error3::View(e)
    }
}

/// The FMI 3.0 `modelDescription.xml` of `md` (UTF-8, two-space indent,
/// trailing newline), with [`instantiation_token`] of `md`.
///
/// Panics if `md` has no FMI 3.0 form ([`try_to_xml3`] reports why); the
/// registered FMUs all have one (`fmu-build` checks it).
pub fn to_xml3(md: &ModelDescription) -> String {
    try_to_xml3(md).unwrap_or_else(|e| {
        panic!(
            "{}: no FMI 3.0 modelDescription.xml: {e}",
            md.co_simulation.model_identifier
        )
    })
}

/// [`to_xml3`], or why `md` has no FMI 3.0 form.
pub fn try_to_xml3(md: &ModelDescription) -> Result<String, Error3> {
    let fmi3 = Fmi3::new(md)?;
    let token = super::digest_id(&document(md, &fmi3, ""));
    Ok(document(md, &fmi3, &token))
}

/// Deterministic `instantiationToken` of `md`: the first 16 bytes of the
/// SHA-256 of its FMI 3.0 XML written with an empty token, as
/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` (made like the FMI 2.0 GUID,
/// [`crate::writer::guid`], but of the FMI 3.0 text; `md.guid` is not part
/// of it). Panics like [`to_xml3`].
pub fn instantiation_token(md: &ModelDescription) -> String {
    try_instantiation_token(md).unwrap_or_else(|e| {
        panic!(
            "{}: no FMI 3.0 instantiation token: {e}",
            md.co_simulation.model_identifier
        )
    })
}

/// [`instantiation_token`], or why `md` has no FMI 3.0 form.
pub fn try_instantiation_token(md: &ModelDescription) -> Result<String, Error3> {
    Ok(super::digest_id(&document(md, &Fmi3::new(md)?, "")))
}

/// The FMI 3.0 writer: the view of the description and its `time`.
struct Fmi3 {
    view: View3,
    time: ScalarVariable,
}

impl Fmi3 {
    /// The view of `md`, if it has an FMI 3.0 form.
    fn new(md: &ModelDescription) -> Result<Self, Error3> {
        let view = view(md)?;
        if view.variables.iter().any(|v| v.name == TIME_NAME) {
            return Err(Error3::TimeNameTaken);
        }
        for var in &view.variables {
            let scalars = var.elements.iter().map(|&p| &md.variables[p]);
            let with_start = scalars.filter(|v| v.start_as_f64().is_some()).count();
            if with_start != 0 && with_start != var.len() {
                let name = var.name.clone();
                return Err(Error3::PartialStart { name });
            }
        }
        let time = ScalarVariable {
            name: TIME_NAME.into(),
            value_reference: view.time_value_reference,
            description: TIME_DESCRIPTION.into(),
            causality: Causality::Independent,
            variability: Variability::Continuous,
            initial: None,
            var_type: VarType::Real {
                unit: None,
                display_unit: None,
                start: None,
                min: None,
                max: None,
            },
        };
        Ok(Fmi3 { view, time })
    }

    /// The FMI 3.0 variables whose first element is a state derivative, in
    /// the order of `<Derivatives>`.
    fn derivative_variables<'a>(&'a self, md: &ModelDescription) -> Vec<&'a Variable3> {
        let ms = &md.model_structure;
        ms.derivatives
            .iter()
            .filter_map(|u| {
                self.view
                    .variables
                    .iter()
                    .find(|v| v.elements[0] + 1 == u.index)
            })
            .collect()
    }

    /// The value reference of the FMI 3.0 variable that `var` is the
    /// derivative of (the state of its first element's `<Derivatives>`
    /// entry), if it is one.
    fn state_of(&self, md: &ModelDescription, var: &Variable3) -> Option<u64> {
        let ms = &md.model_structure;
        let k = ms
            .derivatives
            .iter()
            .position(|u| u.index == var.elements[0] + 1)?;
        let state = ms.states.get(k)? - 1;
        let (iv, _) = self.view.owner[state];
        Some(u64::from(self.view.variables[iv].value_reference))
    }

    /// One `<Output>` or `<InitialUnknown>`: the variable's value reference and
    /// the value references of the variables it depends on (attribute left out
    /// when it depends on every known, empty when on none).
    fn unknown(&self, tag: &'static str, var: &Variable3, unknowns: &[Unknown]) -> Elem {
        let deps = self.view.variable_dependencies(var, unknowns);
        let vrs = deps.map(|d| {
            d.into_iter()
                .map(|i| self.view.variables[i].value_reference)
        });
        unknown(tag, "valueReference", var.value_reference, vrs)
    }
}

impl Standard for Fmi3 {
    const FMI_VERSION: &'static str = "3.0";
    const ID_ATTRIBUTE: &'static str = "instantiationToken";
    const MORE_ROOT_ATTRIBUTES: &'static [(&'static str, &'static str)] = &[];
    const ENUMERATION_TYPE: &'static [&'static str] = &["EnumerationType"];
    const CO_SIMULATION: &'static [&'static str] = &[
        "needsExecutionTool",
        "canBeInstantiatedOnlyOncePerProcess",
        "canGetAndSetFMUState",
        "canSerializeFMUState",
        "providesDirectionalDerivatives",
        "providesPerElementDependencies",
        "canHandleVariableCommunicationStepSize",
        "maxOutputDerivativeOrder",
        "hasEventMode",
    ];
    const MODEL_EXCHANGE: &'static [&'static str] = &[
        "needsExecutionTool",
        "canBeInstantiatedOnlyOncePerProcess",
        "canGetAndSetFMUState",
        "canSerializeFMUState",
        "providesDirectionalDerivatives",
        "needsCompletedIntegratorStep",
    ];

    /// `time`, then the variables of the view; a state derivative with the
    /// value reference of its state.
    fn variables<'a>(&'a self, md: &'a ModelDescription) -> Vec<Var<'a>> {
        let view = self.view.variables.iter().map(|v| Var {
            name: &v.name,
            value_reference: v.value_reference,
            scalars: v.elements.iter().map(|&pos| &md.variables[pos]).collect(),
            is_array: v.is_array,
            derivative: self.state_of(md, v),
        });
        std::iter::once(Var::scalar(&self.time))
            .chain(view)
            .collect()
    }

    /// One element with all attributes (`declaredType` before `initial`), an
    /// array with its `<Dimension>`.
    fn write_variable(w: &mut Xml, var: &Var) {
        let mut e = Elem::new(Type3::of(var.scalars[0]).name());
        var.common(&mut e);
        var.declared_type(&mut e);
        var.initial(&mut e);
        var.value(&mut e);
        if let Some(state) = var.derivative {
            e.attr("derivative", &state.to_string());
        }
        if var.is_array {
            e.open(w);
            let mut d = Elem::new("Dimension");
            d.attr("start", &var.scalars.len().to_string());
            d.empty(w);
            e.close(w);
        } else {
            e.empty(w);
        }
    }

    /// The outputs (by causality), the state derivatives (in state order),
    /// then the initial unknowns (the variables with an element among them),
    /// in `ModelVariables` order.
    fn model_structure(&self, md: &ModelDescription) -> Vec<(Option<&'static str>, Vec<Elem>)> {
        let ms = &md.model_structure;
        let vars = &self.view.variables;
        let outputs = vars
            .iter()
            .filter(|v| v.first(md).causality == Causality::Output)
            .map(|v| self.unknown("Output", v, &ms.outputs))
            .collect();
        let derivatives = self
            .derivative_variables(md)
            .into_iter()
            .map(|v| self.unknown("ContinuousStateDerivative", v, &ms.derivatives))
            .collect();
        let initial = vars
            .iter()
            .filter(|v| {
                v.elements
                    .iter()
                    .any(|&pos| ms.initial_unknowns.iter().any(|u| u.index == pos + 1))
            })
            .map(|v| self.unknown("InitialUnknown", v, &ms.initial_unknowns))
            .collect();
        vec![(None, outputs), (None, derivatives), (None, initial)]
    }
}
