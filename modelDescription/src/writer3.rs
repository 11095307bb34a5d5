//! Writes a [`ModelDescription`] as FMI 3.0 Co-Simulation
//! `modelDescription.xml`, through its FMI 3.0 view ([`crate::fmi3::view`]).
//!
//! Element and attribute order follow `fmi3ModelDescription.xsd` and the
//! schema files it includes. As in the FMI 2.0 writer, optional elements are
//! left out when empty, optional attributes when unset, capability flags when
//! false (their XSD default), except `providesPerElementDependencies="true"`
//! and `hasEventMode="false"`, which are always written. The output is
//! deterministic, so the instantiation token can be a hash of it.
//!
//! What FMI 3.0 adds or changes against the FMI 2.0 file:
//!
//! * the variables are `<Float64>`, `<Int32>`, `<Enumeration>` and
//!   `<Boolean>` elements (no nested type element), runs `q[1]`..`q[n]` are
//!   one array `q` with `<Dimension start="n"/>` and a space-separated list
//!   of start values;
//! * the first variable is the independent variable `time`;
//! * `ModelStructure` lists `<Output>` and `<InitialUnknown>` elements whose
//!   `valueReference` and `dependencies` are value references, not indices.

use std::fmt;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

use crate::fmi3::{view, Type3, Variable3, View3, ViewError};
use crate::writer::{
    causality_str, format_real, initial_str, ok, root_element, variability_str, write_definitions,
    Elem,
};
use crate::{Causality, CoSimulation, EnumerationType, ModelDescription, Unknown, VarType};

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
    let token = try_instantiation_token(md)?;
    write(md, &view(md)?, &token)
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
    let xml = write(md, &view(md)?, "")?;
    let digest = Sha256::digest(xml.as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    Ok(format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    ))
}

fn write(md: &ModelDescription, v3: &View3, token: &str) -> Result<String, Error3> {
    if v3.variables.iter().any(|v| v.name == TIME_NAME) {
        return Err(Error3::TimeNameTaken);
    }
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    ok(w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))));

    let root = root_element(md, "3.0", "instantiationToken", token);
    root.open(&mut w);

    write_co_simulation(&mut w, &md.co_simulation);
    write_definitions(&mut w, md, write_enumeration_type);

    let vars = Elem::new("ModelVariables");
    vars.open(&mut w);
    let mut time = Elem::new("Float64");
    time.attr("name", TIME_NAME);
    time.attr("valueReference", &v3.time_value_reference.to_string());
    time.attr("description", TIME_DESCRIPTION);
    time.attr("causality", "independent");
    time.attr("variability", "continuous");
    time.empty(&mut w);
    for var in &v3.variables {
        write_variable(&mut w, md, var)?;
    }
    vars.close(&mut w);

    let ms = &md.model_structure;
    let outputs: Vec<&Variable3> = v3
        .variables
        .iter()
        .filter(|v| v.first(md).causality == Causality::Output)
        .collect();
    let initial: Vec<&Variable3> = v3
        .variables
        .iter()
        .filter(|v| {
            v.elements
                .iter()
                .any(|&pos| ms.initial_unknowns.iter().any(|u| u.index == pos + 1))
        })
        .collect();
    let structure = Elem::new("ModelStructure");
    if outputs.is_empty() && initial.is_empty() {
        structure.empty(&mut w);
    } else {
        structure.open(&mut w);
        for var in outputs {
            write_unknown(&mut w, "Output", v3, var, &ms.outputs);
        }
        for var in initial {
            write_unknown(&mut w, "InitialUnknown", v3, var, &ms.initial_unknowns);
        }
        structure.close(&mut w);
    }
    root.close(&mut w);

    let mut s = String::from_utf8(w.into_inner()).expect("writer emits UTF-8 only");
    s.push('\n');
    Ok(s)
}

fn write_co_simulation(w: &mut Writer<Vec<u8>>, cs: &CoSimulation) {
    let mut e = Elem::new("CoSimulation");
    e.attr("modelIdentifier", &cs.model_identifier);
    e.flag("needsExecutionTool", cs.needs_execution_tool);
    e.flag(
        "canBeInstantiatedOnlyOncePerProcess",
        cs.can_be_instantiated_only_once_per_process,
    );
    e.flag("canGetAndSetFMUState", cs.can_get_and_set_fmu_state);
    e.flag("canSerializeFMUState", cs.can_serialize_fmu_state);
    e.flag(
        "providesDirectionalDerivatives",
        cs.provides_directional_derivative,
    );
    e.attr("providesPerElementDependencies", "true");
    e.flag(
        "canHandleVariableCommunicationStepSize",
        cs.can_handle_variable_communication_step_size,
    );
    if cs.max_output_derivative_order > 0 {
        e.int(
            "maxOutputDerivativeOrder",
            Some(cs.max_output_derivative_order.into()),
        );
    }
    e.attr("hasEventMode", "false");
    e.empty(w);
}

/// `<EnumerationType name description>` with its `<Item>`s as children
/// (FMI 2.0 nests them in `<SimpleType><Enumeration>`).
fn write_enumeration_type(w: &mut Writer<Vec<u8>>, t: &EnumerationType) {
    let mut e = Elem::new("EnumerationType");
    e.attr("name", &t.name);
    e.opt_str("description", &t.description);
    e.open(w);
    for i in &t.items {
        let mut ie = Elem::new("Item");
        ie.attr("name", &i.name);
        ie.int("value", Some(i.value.into()));
        ie.opt_str("description", &i.description);
        ie.empty(w);
    }
    e.close(w);
}

/// The `start` attribute of `var`: the elements' start values separated by
/// spaces, `None` if no element has one.
fn start_list(md: &ModelDescription, var: &Variable3) -> Result<Option<String>, Error3> {
    let starts: Vec<Option<String>> = var
        .elements
        .iter()
        .map(|&pos| match md.variables[pos].var_type {
            VarType::Real { start, .. } => start.map(format_real),
            VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => {
                start.map(|x| x.to_string())
            }
            VarType::Boolean { start } => start.map(|b| b.to_string()),
        })
        .collect();
    if starts.iter().all(Option::is_none) {
        return Ok(None);
    }
    let all: Option<Vec<String>> = starts.into_iter().collect();
    match all {
        Some(v) => Ok(Some(v.join(" "))),
        None => Err(Error3::PartialStart {
            name: var.name.clone(),
        }),
    }
}

fn write_variable(
    w: &mut Writer<Vec<u8>>,
    md: &ModelDescription,
    var: &Variable3,
) -> Result<(), Error3> {
    let first = var.first(md);
    let mut e = Elem::new(var.var_type.name());
    e.attr("name", &var.name);
    e.attr("valueReference", &var.value_reference.to_string());
    e.opt_str("description", &first.description);
    e.attr("causality", causality_str(first.causality));
    e.attr("variability", variability_str(first.variability));
    if let VarType::Enumeration { declared_type, .. } = &first.var_type {
        e.attr("declaredType", declared_type);
    }
    if let Some(i) = first.initial {
        e.attr("initial", initial_str(i));
    }
    match &first.var_type {
        VarType::Real {
            unit,
            display_unit,
            min,
            max,
            ..
        } => {
            debug_assert_eq!(var.var_type, Type3::Float64);
            if let Some(u) = unit {
                e.attr("unit", u);
            }
            if let Some(d) = display_unit {
                e.attr("displayUnit", d);
            }
            e.real("min", *min);
            e.real("max", *max);
        }
        VarType::Integer { min, max, .. } | VarType::Enumeration { min, max, .. } => {
            e.int("min", min.map(i64::from));
            e.int("max", max.map(i64::from));
        }
        VarType::Boolean { .. } => {}
    }
    if let Some(s) = start_list(md, var)? {
        e.attr("start", &s);
    }
    if var.is_array {
        e.open(w);
        let mut d = Elem::new("Dimension");
        d.attr("start", &var.len().to_string());
        d.empty(w);
        e.close(w);
    } else {
        e.empty(w);
    }
    Ok(())
}

/// One `<Output>` or `<InitialUnknown>`: the variable's value reference and
/// the value references of the variables it depends on (attribute left out
/// when it depends on every known, empty when on none).
fn write_unknown(
    w: &mut Writer<Vec<u8>>,
    tag: &'static str,
    v3: &View3,
    var: &Variable3,
    unknowns: &[Unknown],
) {
    let mut e = Elem::new(tag);
    e.attr("valueReference", &var.value_reference.to_string());
    if let Some(deps) = v3.variable_dependencies(var, unknowns) {
        let vrs: Vec<String> = deps
            .iter()
            .map(|&i| v3.variables[i].value_reference.to_string())
            .collect();
        e.attr("dependencies", &vrs.join(" "));
    }
    e.empty(w);
}
