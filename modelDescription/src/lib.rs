//! The FMI 2.0 `modelDescription.xml` data model (FMI 2.0.x standard,
//! section 2.2), the FMI 3.0 view of it ([`fmi3`]) and the one writer of
//! both standards' XML ([`writer`]).
//!
//! An FMU definition builds one [`ModelDescription`]; the same value is read by
//! the C layer (value references, causality, variability, types), by the XML
//! writer, by the generated documentation and by the tests. Nothing in here
//! knows about any particular model.

pub mod fmi3;
pub mod sample;
pub mod writer;

/// `causality` attribute of a ScalarVariable (FMI 2.0 section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` attribute of a ScalarVariable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` attribute of a ScalarVariable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Type-specific part of a ScalarVariable (`<Real>`, `<Integer>`, `<Boolean>`).
#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Real {
        /// Name of a unit in [`ModelDescription::units`].
        unit: Option<String>,
        /// Name of one of that unit's display units.
        display_unit: Option<String>,
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    /// An Enumeration of the [`EnumerationType`] named `declared_type` in
    /// [`ModelDescription::type_definitions`]; accessed as an Integer.
    Enumeration {
        declared_type: String,
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
}

/// One `<Item name value description>` of an Enumeration type.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumItem {
    pub name: String,
    pub value: i32,
    pub description: String,
}

/// A `<SimpleType>` with an `<Enumeration>` in `<TypeDefinitions>`.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumerationType {
    pub name: String,
    pub description: String,
    pub items: Vec<EnumItem>,
}

impl EnumerationType {
    /// The item with this value, if any.
    pub fn item(&self, value: i32) -> Option<&EnumItem> {
        self.items.iter().find(|i| i.value == value)
    }
}

/// One `<ScalarVariable>`.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    /// Unique over all variables of the FMU, whatever their type.
    pub value_reference: u32,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub var_type: VarType,
}

impl ScalarVariable {
    pub fn is_real(&self) -> bool {
        matches!(self.var_type, VarType::Real { .. })
    }
    pub fn is_integer(&self) -> bool {
        matches!(self.var_type, VarType::Integer { .. })
    }
    pub fn is_boolean(&self) -> bool {
        matches!(self.var_type, VarType::Boolean { .. })
    }
    pub fn is_enumeration(&self) -> bool {
        matches!(self.var_type, VarType::Enumeration { .. })
    }
    /// The start value as a number (Integers and Enumerations exactly,
    /// Booleans as 0 or 1); `None` without one.
    pub fn start_as_f64(&self) -> Option<f64> {
        match self.var_type {
            VarType::Real { start, .. } => start,
            VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => {
                start.map(f64::from)
            }
            VarType::Boolean { start } => start.map(|b| b as i32 as f64),
        }
    }
}

/// Exponents of the SI base units (`<BaseUnit>`), plus factor and offset.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl BaseUnit {
    /// Dimensionless, factor 1, offset 0 (unlike `Default`, whose factor is 0).
    pub const ONE: BaseUnit = BaseUnit {
        kg: 0,
        m: 0,
        s: 0,
        a: 0,
        k: 0,
        mol: 0,
        cd: 0,
        rad: 0,
        factor: 1.0,
        offset: 0.0,
    };

    /// The factor as written: 0 (the `Default` value) means the XSD default 1.
    /// The exponents with their SI names, in the XSD's attribute order.
    pub fn exponents(&self) -> [(&'static str, i32); 8] {
        [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("K", self.k),
            ("mol", self.mol),
            ("cd", self.cd),
            ("rad", self.rad),
        ]
    }

    pub fn effective_factor(&self) -> f64 {
        if self.factor == 0.0 {
            1.0
        } else {
            self.factor
        }
    }
}

/// `<DisplayUnit name factor offset>`.
#[derive(Clone, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// `<Unit>` with its base-unit exponents and display units.
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    pub name: String,
    pub base: BaseUnit,
    pub display_units: Vec<DisplayUnit>,
}

/// `<Category name description>` in `<LogCategories>`.
#[derive(Clone, Debug, PartialEq)]
pub struct LogCategory {
    pub name: String,
    pub description: String,
}

/// `<DefaultExperiment>`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// Capability flags of `<CoSimulation>`; only the ones that are true are written.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// Capability flags of `<ModelExchange>` (FMI 2.0 section 3.3); only the
/// ones that are true are written. The description has this element when
/// the FMU implements Model Exchange ([`ModelDescription::model_exchange`]).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ModelExchange {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub completed_integrator_step_not_needed: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// One `<Unknown index dependencies>`; indices are 1-based positions in
/// `ModelVariables`. `dependencies: Some(vec![])` is written as `dependencies=""`
/// (depends on nothing); `None` omits the attribute (depends on everything).
#[derive(Clone, Debug, PartialEq)]
pub struct Unknown {
    pub index: usize,
    pub dependencies: Option<Vec<usize>>,
}

/// `<ModelStructure>`.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    /// The state derivatives (FMI 2.0 `<Derivatives>`), in the order of
    /// the continuous-state vector.
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    /// The 1-based index of the state of each entry of `derivatives`, in
    /// the same order (written as the derivative's `derivative` attribute).
    pub states: Vec<usize>,
}

/// The whole `<fmiModelDescription>`.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ModelDescription {
    pub model_name: String,
    /// Filled in by [`ModelDescription::with_guid`] from a hash of the rest.
    pub guid: String,
    pub description: String,
    pub author: String,
    pub version: String,
    pub generation_tool: String,
    pub co_simulation: CoSimulation,
    /// `<ModelExchange>`, for an FMU that implements it.
    pub model_exchange: Option<ModelExchange>,
    pub units: Vec<Unit>,
    pub type_definitions: Vec<EnumerationType>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
    pub variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
}

impl ModelDescription {
    /// Variable with this value reference, if any.
    pub fn variable(&self, vr: u32) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.value_reference == vr)
    }
    /// The Enumeration type with this name, if any.
    pub fn enumeration(&self, name: &str) -> Option<&EnumerationType> {
        self.type_definitions.iter().find(|t| t.name == name)
    }
    /// Variable with this name, if any.
    pub fn variable_by_name(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
    /// This description with [`ModelDescription::guid`] set to
    /// [`writer::guid`] of the rest (any change of interface or defaults
    /// changes it).
    pub fn with_guid(mut self) -> Self {
        self.guid = String::new();
        self.guid = writer::guid(&self);
        self
    }
    /// The `modelDescription.xml` text ([`writer::to_xml`]).
    pub fn to_xml(&self) -> String {
        writer::to_xml(self)
    }
    /// The FMI 3.0 `modelDescription.xml` text ([`writer::to_xml3`]).
    pub fn to_xml3(&self) -> String {
        writer::to_xml3(self)
    }
    /// 1-based index of the variable with this value reference in
    /// `ModelVariables` (as used by `ModelStructure`), if any.
    pub fn index_of(&self, vr: u32) -> Option<usize> {
        self.variables
            .iter()
            .position(|v| v.value_reference == vr)
            .map(|i| i + 1)
    }
}
