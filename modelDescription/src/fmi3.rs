//! The FMI 3.0 view of a [`ModelDescription`]: which FMI 3.0 variables the
//! FMI 2.0 scalar variables form. Both the FMI 3.0 `modelDescription.xml`
//! writer and the FMI 3.0 C layer read this mapping, so the archive and the
//! binary cannot disagree.
//!
//! The mapping (FMI 3.0 standard, sections 2.4.7 and 2.4.7.1):
//!
//! * A run of scalars named `base[1]`, `base[2]`, ..., `base[n]` (consecutive
//!   in `ModelVariables`, every attribute but the start value equal) is one
//!   array variable `base` with `<Dimension start="n"/>`; its value reference
//!   is the FMI 2.0 value reference of `base[1]`, its start value the list of
//!   the elements' start values. Element `k` (1-based, row-major: there are
//!   only vectors) is the FMI 2.0 scalar `base[k]`.
//! * Every other scalar is an FMI 3.0 scalar with the same name and value
//!   reference.
//! * Types: Real -> `Float64`, Integer -> `Int32`, Enumeration ->
//!   `Enumeration` (an `fmi3Int64` at the C interface), Boolean -> `Boolean`.
//! * FMI 3.0 requires one independent variable: `time` (`Float64`,
//!   `causality="independent"`), with the fixed value reference
//!   [`TIME_VALUE_REFERENCE`]: variables added later do not move it. The
//!   FMI 2.0 value references must stay below it.
//!
//! Value references that FMI 2.0 gives to elements 2..n of an array are not
//! used by FMI 3.0.

use std::fmt;

use crate::{ModelDescription, ScalarVariable, VarType};

/// The FMI 3.0 value reference of `time`, the same in every FMU of this
/// project and never taken by a declared variable (the FMI 2.0 value
/// references are below it; [`view`] refuses a description where one is not).
/// Fixed, so that adding variables leaves every FMI 3.0 value reference as it
/// was; it fits a signed 32-bit integer, as some importers store references.
pub const TIME_VALUE_REFERENCE: u32 = 1_000_000;

/// The FMI 3.0 type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Type3 {
    Float64,
    Int32,
    /// An Enumeration: `fmi3GetInt64`/`fmi3SetInt64` at the C interface.
    Enumeration,
    Boolean,
}

impl Type3 {
    /// The element name in `modelDescription.xml` (also the type's name in
    /// messages).
    pub fn name(self) -> &'static str {
        match self {
            Type3::Float64 => "Float64",
            Type3::Int32 => "Int32",
            Type3::Enumeration => "Enumeration",
            Type3::Boolean => "Boolean",
        }
    }

    /// The FMI 3.0 type of an FMI 2.0 variable.
    pub fn of(v: &ScalarVariable) -> Type3 {
        match v.var_type {
            VarType::Real { .. } => Type3::Float64,
            VarType::Integer { .. } => Type3::Int32,
            VarType::Enumeration { .. } => Type3::Enumeration,
            VarType::Boolean { .. } => Type3::Boolean,
        }
    }
}

/// One FMI 3.0 variable: a scalar or a vector of FMI 2.0 scalars.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable3 {
    /// `q` for the array of `q[1]`...`q[6]`, else the scalar's name.
    pub name: String,
    /// The value reference of the scalar or of the array's first element.
    pub value_reference: u32,
    pub var_type: Type3,
    /// Positions (0-based) of the FMI 2.0 scalars in
    /// `ModelDescription::variables`, in element order (one for a scalar).
    pub elements: Vec<usize>,
    /// Whether this is an array (has a `<Dimension>`), even of one element.
    pub is_array: bool,
}

impl Variable3 {
    /// Number of values (1 for a scalar).
    pub fn len(&self) -> usize {
        self.elements.len()
    }

    /// Never true: every variable has at least one value.
    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }

    /// The FMI 2.0 scalar that carries the attributes (the first element).
    pub fn first<'a>(&self, md: &'a ModelDescription) -> &'a ScalarVariable {
        &md.variables[self.elements[0]]
    }
}

/// The FMI 3.0 variables of a [`ModelDescription`], in `ModelVariables` order,
/// plus the independent variable `time` (not in [`View3::variables`]).
#[derive(Clone, Debug, PartialEq)]
pub struct View3 {
    pub variables: Vec<Variable3>,
    /// Value reference of `time` ([`TIME_VALUE_REFERENCE`]).
    pub time_value_reference: u32,
    /// For every FMI 2.0 scalar (by position): the index in
    /// [`View3::variables`] of the FMI 3.0 variable it belongs to, and its
    /// 1-based element index there (0 for a scalar).
    pub owner: Vec<(usize, usize)>,
}

/// Why a description has no FMI 3.0 view.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ViewError {
    /// `name[k]` does not follow `name[k-1]`, or differs from `name[1]` in
    /// more than its start value.
    BrokenArray { name: String, element: String },
    /// A declared value reference is [`TIME_VALUE_REFERENCE`] or above it.
    ReservedForTime { name: String, value_reference: u32 },
}

impl fmt::Display for ViewError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ViewError::BrokenArray { name, element } => write!(
                f,
                "'{element}' cannot be an element of the FMI 3.0 array '{name}': the elements must be consecutive, numbered from 1, and differ only in their start values"
            ),
            ViewError::ReservedForTime {
                name,
                value_reference,
            } => write!(
                f,
                "'{name}' has the value reference {value_reference}: value references from {TIME_VALUE_REFERENCE} on are reserved (FMI 3.0 'time' is {TIME_VALUE_REFERENCE})"
            ),
        }
    }
}

impl std::error::Error for ViewError {}

/// `("q", 3)` for `"q[3]"`, `("der(x)", 2)` for the derivative `"der(x[2])"`;
/// `None` for a name without a trailing `[k]`.
pub fn split_index(name: &str) -> Option<(String, usize)> {
    if let Some(inner) = name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        let (base, k) = split_index(inner)?;
        return Some((format!("der({base})"), k));
    }
    let open = name.strip_suffix(']')?.rfind('[')?;
    let index = name[open + 1..name.len() - 1].parse().ok()?;
    Some((name[..open].to_string(), index))
}

/// Whether `a` and `b` may be elements of one array: everything but name,
/// value reference and start value equal.
fn same_but_start(a: &ScalarVariable, b: &ScalarVariable) -> bool {
    fn no_start(v: &ScalarVariable) -> VarType {
        let mut t = v.var_type.clone();
        match &mut t {
            VarType::Real { start, .. } => *start = None,
            VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => *start = None,
            VarType::Boolean { start } => *start = None,
        }
        t
    }
    a.description == b.description
        && a.causality == b.causality
        && a.variability == b.variability
        && a.initial == b.initial
        && no_start(a) == no_start(b)
}

/// The FMI 3.0 view of `md` (see the module documentation for the rules).
pub fn view(md: &ModelDescription) -> Result<View3, ViewError> {
    let vars = &md.variables;
    let mut variables: Vec<Variable3> = Vec::new();
    let mut owner = vec![(0, 0); vars.len()];
    let mut i = 0;
    while let Some(v) = vars.get(i) {
        let (name, elements, is_array) = match split_index(&v.name) {
            Some((base, 1)) => {
                let mut elements = vec![i];
                while let Some(w) = vars.get(i + elements.len()) {
                    match split_index(&w.name) {
                        Some((b, k)) if b == *base => {
                            if k != elements.len() + 1 || !same_but_start(v, w) {
                                return Err(ViewError::BrokenArray {
                                    name: base.to_string(),
                                    element: w.name.clone(),
                                });
                            }
                            elements.push(i + elements.len());
                        }
                        _ => break,
                    }
                }
                (base, elements, true)
            }
            Some((base, _)) => {
                return Err(ViewError::BrokenArray {
                    name: base,
                    element: v.name.clone(),
                })
            }
            None => (v.name.clone(), vec![i], false),
        };
        for (k, &pos) in elements.iter().enumerate() {
            owner[pos] = (variables.len(), if is_array { k + 1 } else { 0 });
        }
        i += elements.len();
        variables.push(Variable3 {
            name,
            value_reference: v.value_reference,
            var_type: Type3::of(v),
            elements,
            is_array,
        });
    }
    if let Some(v) = vars
        .iter()
        .find(|v| v.value_reference >= TIME_VALUE_REFERENCE)
    {
        return Err(ViewError::ReservedForTime {
            name: v.name.clone(),
            value_reference: v.value_reference,
        });
    }
    Ok(View3 {
        variables,
        time_value_reference: TIME_VALUE_REFERENCE,
        owner,
    })
}

impl View3 {
    /// The FMI 3.0 variable with this value reference (not `time`), if any.
    pub fn variable(&self, vr: u32) -> Option<&Variable3> {
        self.variables.iter().find(|v| v.value_reference == vr)
    }

    /// FMI 3.0 dependencies of the FMI 3.0 variable `var` from the FMI 2.0
    /// `ModelStructure` entries of its elements (`unknowns`): the
    /// `(element, independent variable index, independent element)` triples,
    /// element indices 1-based and 0 for a scalar, in order. `None` if an
    /// element depends on every known (no `dependencies` in FMI 2.0) or is
    /// not among `unknowns`.
    pub fn dependencies(
        &self,
        var: &Variable3,
        unknowns: &[crate::Unknown],
    ) -> Option<Vec<(usize, usize, usize)>> {
        let mut out = Vec::new();
        for (k, &pos) in var.elements.iter().enumerate() {
            let u = unknowns.iter().find(|u| u.index == pos + 1)?;
            let deps = u.dependencies.as_ref()?;
            let element = if var.is_array { k + 1 } else { 0 };
            for &d in deps {
                let (iv, ie) = self.owner[d - 1];
                out.push((element, iv, ie));
            }
        }
        Some(out)
    }

    /// The FMI 3.0 variables (indices into [`View3::variables`]) `var`
    /// depends on, each once, in `ModelVariables` order: the
    /// `dependencies` attribute of its `ModelStructure` entry (`None`: depends
    /// on every known).
    pub fn variable_dependencies(
        &self,
        var: &Variable3,
        unknowns: &[crate::Unknown],
    ) -> Option<Vec<usize>> {
        let mut vars: Vec<usize> = self
            .dependencies(var, unknowns)?
            .into_iter()
            .map(|(_, iv, _)| iv)
            .collect();
        vars.sort_unstable();
        vars.dedup();
        Some(vars)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Causality, Variability};

    fn real(name: &str, vr: u32, start: f64) -> ScalarVariable {
        ScalarVariable {
            name: name.into(),
            value_reference: vr,
            description: "d".into(),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            var_type: VarType::Real {
                unit: None,
                display_unit: None,
                start: Some(start),
                min: None,
                max: None,
            },
        }
    }

    #[test]
    fn groups_indexed_runs_into_arrays() {
        let md = ModelDescription {
            variables: vec![
                real("q[1]", 0, 1.0),
                real("q[2]", 1, 2.0),
                real("x", 7, 0.0),
                real("v[1]", 3, 0.0),
            ],
            ..Default::default()
        };
        let v = view(&md).unwrap();
        let names: Vec<_> = v
            .variables
            .iter()
            .map(|v| (v.name.as_str(), v.len()))
            .collect();
        assert_eq!(names, [("q", 2), ("x", 1), ("v", 1)]);
        assert_eq!(v.variables[0].value_reference, 0);
        assert!(v.variables[2].is_array && !v.variables[1].is_array);
        assert_eq!(v.owner, [(0, 1), (0, 2), (1, 0), (2, 1)]);
        assert_eq!(v.time_value_reference, TIME_VALUE_REFERENCE);
    }

    #[test]
    fn refuses_arrays_it_cannot_express() {
        let mut b = real("q[2]", 1, 2.0);
        b.description = "other".into();
        let md = ModelDescription {
            variables: vec![real("q[1]", 0, 1.0), b],
            ..Default::default()
        };
        assert!(matches!(view(&md), Err(ViewError::BrokenArray { .. })));
        let md = ModelDescription {
            variables: vec![real("q[2]", 0, 1.0)],
            ..Default::default()
        };
        assert!(view(&md).is_err());
        let md = ModelDescription {
            variables: vec![real("x", TIME_VALUE_REFERENCE, 0.0)],
            ..Default::default()
        };
        let err = view(&md).unwrap_err();
        assert!(matches!(err, ViewError::ReservedForTime { .. }));
        assert!(err.to_string().contains("'x'"), "{err}");
        assert_eq!(split_index("a.b[12]"), Some(("a.b".to_string(), 12)));
        assert_eq!(
            split_index("der(a.b[3])"),
            Some(("der(a.b)".to_string(), 3))
        );
        assert_eq!(split_index("a[x]"), None);
    }
}
