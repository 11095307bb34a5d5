//! Precomputed value-reference index of a [`ModelDescription`]: vr ->
//! variable position, its type and the states in which it may be set
//! (FMI 2.0 standard section 2.2.7 and footnotes 1, 3, 6 of the table in
//! section 4.2.4). Built once per instance at `fmi2Instantiate`, so the hot
//! path of `fmi2Get*`/`fmi2Set*` is a binary search.
//!
//! FMI 3.0 ([`Index3`]): what an FMI 3.0 instance needs to know about its FMU's variables, built
//! once per FMU from [`model_description::fmi3::view`] (the mapping the FMI
//! 3.0 `modelDescription.xml` is written from) and shared by its instances:
//! value reference -> FMI 3.0 variable, the instantiation token and each
//! variable's per-element dependencies.

use std::sync::Mutex;

use model_description::fmi3::{view, Variable3, View3, ViewError};
use model_description::{
    Causality, Initial, ModelDescription, ScalarVariable, VarType, Variability,
};

use super::state::{MachineState, StateMask};
use super::types::Fmi3DependencyKind;

named_enum! {
    /// Type of a variable (there are no String variables).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum Kind {
        Real = "Real",
        Integer = "Integer",
        Boolean = "Boolean",
    }
    /// The FMI type name.
    fn name -> &'static str
}

impl Kind {
    fn of(var: &ScalarVariable) -> Kind {
        match var.var_type {
            VarType::Real { .. } => Kind::Real,
            VarType::Integer { .. } | VarType::Enumeration { .. } => Kind::Integer,
            VarType::Boolean { .. } => Kind::Boolean,
        }
    }
}

/// What the layer needs to know about one variable on the hot path.
#[derive(Clone, Copy, Debug)]
pub struct VarInfo {
    pub kind: Kind,
    /// States in which `fmi2Set*` may change this variable.
    pub settable: StateMask,
}

/// vr -> (position in `description.variables`, [`VarInfo`]).
pub struct VarIndex {
    /// `(vr, position)` pairs, sorted by vr.
    by_vr: Vec<(u32, u32)>,
    info: Vec<VarInfo>,
}

/// States in which `var` may be set (section 2.2.7). Outputs, calculated
/// parameters, independent variables and constants never; fixed parameters in
/// instantiated/initializationMode; tunable parameters also in stepComplete;
/// inputs in initializationMode and stepComplete, and in instantiated if they
/// have a start value; locals only where their `initial` allows it.
pub fn settable_states(var: &ScalarVariable) -> StateMask {
    let inst = MachineState::Instantiated.bit();
    let init = MachineState::InitializationMode.bit();
    // Model Exchange: eventMode is where parameters and inputs change
    // between integrations, continuousTimeMode takes continuous inputs
    let complete = MachineState::StepComplete.bit();
    let event = MachineState::EventMode.bit();
    let ct = MachineState::ContinuousTimeMode.bit();
    let has_start = var.start_as_f64().is_some();
    if var.variability == Variability::Constant {
        return 0;
    }
    match var.causality {
        Causality::Output | Causality::CalculatedParameter | Causality::Independent => 0,
        Causality::Parameter => match var.variability {
            Variability::Tunable => inst | init | complete | event,
            _ => inst | init,
        },
        Causality::Input => {
            let me = event
                | if var.variability == Variability::Continuous {
                    ct
                } else {
                    0
                };
            if has_start {
                inst | init | complete | me
            } else {
                init | complete | me
            }
        }
        Causality::Local => match (var.initial, has_start) {
            (Some(Initial::Exact), true) => inst | init,
            (Some(Initial::Approx), true) => inst,
            _ => 0,
        },
    }
}

impl VarIndex {
    /// Builds the index; two variables that share a value reference are the
    /// error, which names the reference and both variables.
    pub fn build(desc: &ModelDescription) -> Result<Self, String> {
        let info: Vec<VarInfo> = desc
            .variables
            .iter()
            .map(|v| VarInfo {
                kind: Kind::of(v),
                settable: settable_states(v),
            })
            .collect();
        let mut pairs: Vec<(u32, u32)> = desc
            .variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.value_reference, i as u32))
            .collect();
        pairs.sort_unstable();
        for w in pairs.windows(2) {
            if w[0].0 == w[1].0 {
                let name = |p: (u32, u32)| &desc.variables[p.1 as usize].name;
                let (vr, first, second) = (w[0].0, name(w[0]), name(w[1]));
                return Err(format!(
                    "value reference {vr} is used by both '{first}' and '{second}'"
                ));
            }
        }
        Ok(Self { by_vr: pairs, info })
    }

    /// Position of the variable with value reference `vr`.
    #[inline]
    pub fn position(&self, vr: u32) -> Option<usize> {
        let i = self.by_vr.binary_search_by_key(&vr, |p| p.0).ok()?;
        Some(self.by_vr[i].1 as usize)
    }

    /// Info of the variable at `pos`.
    #[inline]
    pub fn info(&self, pos: usize) -> VarInfo {
        self.info[pos]
    }
}

// ----- FMI 3.0 ---------------------------------------------------------------

/// One dependency of an element of an FMI 3.0 variable
/// (`fmi3GetVariableDependencies`); element indices 1-based, 0 for a scalar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dependency3 {
    pub element: usize,
    pub independent: u32,
    pub independent_element: usize,
    pub kind: Fmi3DependencyKind,
}

/// What a value reference of an FMI 3.0 call refers to.
#[derive(Clone, Copy, Debug)]
pub enum Target3<'a> {
    /// The independent variable `time`.
    Time,
    Variable(&'a Variable3),
}

/// The FMI 3.0 variables of one FMU.
pub struct Index3 {
    pub view: View3,
    /// `instantiationToken` of the FMI 3.0 `modelDescription.xml`.
    pub token: String,
    /// `(value reference, index in view.variables)`, sorted.
    by_vr: Vec<(u32, usize)>,
    /// Per variable: its dependencies (`None`: not an output or initial
    /// unknown, so `fmi3GetVariableDependencies` does not apply).
    dependencies: Vec<Option<Vec<Dependency3>>>,
}

impl Index3 {
    fn build(md: &ModelDescription) -> Result<Index3, ViewError> {
        let view = view(md)?;
        let mut by_vr: Vec<(u32, usize)> = view
            .variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.value_reference, i))
            .collect();
        by_vr.sort_unstable();
        let ms = &md.model_structure;
        let dependencies = view
            .variables
            .iter()
            .map(|var| {
                // Outputs: dependencies at communication points; else (a
                // calculated parameter) those of initialization.
                let first = var.elements[0] + 1;
                let list = if ms.outputs.iter().any(|u| u.index == first) {
                    &ms.outputs
                } else {
                    &ms.initial_unknowns
                };
                let deps = view.dependencies(var, list)?;
                Some(
                    deps.into_iter()
                        .map(|(element, iv, ie)| {
                            let ind = &view.variables[iv];
                            Dependency3 {
                                element,
                                independent: ind.value_reference,
                                independent_element: ie,
                                kind: kind_of(ind.first(md).variability),
                            }
                        })
                        .collect(),
                )
            })
            .collect();
        Ok(Index3 {
            token: model_description::writer::instantiation_token(md),
            view,
            by_vr,
            dependencies,
        })
    }

    /// The variable (or `time`) with this value reference.
    #[inline]
    pub fn target(&self, vr: u32) -> Option<Target3<'_>> {
        if vr == self.view.time_value_reference {
            return Some(Target3::Time);
        }
        self.find(vr)
            .map(|i| Target3::Variable(&self.view.variables[i]))
    }

    /// The index in `view.variables` of the variable with this value reference.
    fn find(&self, vr: u32) -> Option<usize> {
        let i = self.by_vr.binary_search_by_key(&vr, |&(r, _)| r).ok()?;
        Some(self.by_vr[i].1)
    }

    /// The dependencies of the variable with this value reference: `Err`
    /// with `None` for an unknown reference, `Err(Some(var))` for a variable
    /// that is no output or initial unknown.
    pub fn dependencies(&self, vr: u32) -> Result<&[Dependency3], Option<&Variable3>> {
        let pos = self.find(vr).ok_or(None)?;
        self.dependencies[pos]
            .as_deref()
            .ok_or(Some(&self.view.variables[pos]))
    }
}

/// How an unknown depends on a known of this variability: on a parameter
/// `fixed`/`tunable`, on an input `dependent` (no structure is promised).
fn kind_of(v: Variability) -> Fmi3DependencyKind {
    match v {
        Variability::Constant => Fmi3DependencyKind::Constant,
        Variability::Fixed => Fmi3DependencyKind::Fixed,
        Variability::Tunable => Fmi3DependencyKind::Tunable,
        Variability::Discrete | Variability::Continuous => Fmi3DependencyKind::Dependent,
    }
}

/// The [`Index3`] of `md`, built at the first call for it and kept for the
/// life of the process (one per FMU of the library).
pub fn index3(md: &'static ModelDescription) -> Result<&'static Index3, ViewError> {
    static CACHE: Mutex<Vec<(usize, &'static Index3)>> = Mutex::new(Vec::new());
    let key = md as *const ModelDescription as usize;
    let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(&(_, ix)) = cache.iter().find(|(k, _)| *k == key) {
        return Ok(ix);
    }
    let ix: &'static Index3 = Box::leak(Box::new(Index3::build(md)?));
    cache.push((key, ix));
    Ok(ix)
}
