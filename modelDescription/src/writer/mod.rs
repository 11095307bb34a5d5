//! Writes a [`ModelDescription`] as `modelDescription.xml`: FMI 2.0
//! ([`to_xml`]) or FMI 3.0 Co-Simulation ([`to_xml3`], through the FMI 3.0
//! view [`crate::fmi3::view`]).
//!
//! One writer serves both standards; what they write differently is the
//! `Standard` trait, implemented in `fmi2.rs` and `fmi3.rs`. Attribute sets
//! and child element order follow `fmi2ModelDescription.xsd` and
//! `fmi3ModelDescription.xsd`. Optional list elements are omitted when
//! empty, optional attributes when unset (capability flags when false). The
//! output is deterministic (no generation date), so the GUID and the
//! instantiation token can be hashes of it.

mod fmi2;
mod fmi3;

use std::borrow::Cow;

use quick_xml::events::attributes::Attribute;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::name::QName;
use quick_xml::Writer;
use sha2::{Digest, Sha256};

pub use fmi2::{guid, to_xml};
pub use fmi3::{
    instantiation_token, to_xml3, try_instantiation_token, try_to_xml3, Error3, TIME_DESCRIPTION,
    TIME_NAME,
};

use crate::{
    BaseUnit, Causality, CoSimulation, DefaultExperiment, EnumerationType, Initial, LogCategory,
    ModelDescription, ModelExchange, ScalarVariable, Unit, VarType, Variability,
};

type Xml = Writer<Vec<u8>>;

/// What one FMI standard writes differently; everything else in the file
/// is common.
trait Standard {
    /// `fmiVersion`.
    const FMI_VERSION: &'static str;
    /// The root attribute that identifies the description: `guid` (FMI 2.0)
    /// or `instantiationToken` (FMI 3.0).
    const ID_ATTRIBUTE: &'static str;
    /// Root attributes written after the common ones.
    const MORE_ROOT_ATTRIBUTES: &'static [(&'static str, &'static str)];
    /// The elements an Enumeration type is, outermost first: the first has
    /// the type's name and description, the last the `<Item>`s.
    const ENUMERATION_TYPE: &'static [&'static str];
    /// The attributes of `<CoSimulation>` after `modelIdentifier`, in order
    /// (see [`capability`]).
    const CO_SIMULATION: &'static [&'static str];
    /// The attributes of `<ModelExchange>` after `modelIdentifier`, in
    /// order; empty: this standard's document has no `<ModelExchange>`.
    const MODEL_EXCHANGE: &'static [&'static str];

    /// The variables of `<ModelVariables>`, in order.
    fn variables<'a>(&'a self, md: &'a ModelDescription) -> Vec<Var<'a>>;
    /// Writes one variable: where its attributes go, as which elements.
    fn write_variable(w: &mut Xml, var: &Var);
    /// The children of `<ModelStructure>`: groups of entries, each in its
    /// own list element if it has a name.
    fn model_structure(&self, md: &ModelDescription) -> Vec<(Option<&'static str>, Vec<Elem>)>;
}

/// One variable as written: a scalar, or an array of scalars that carry
/// the same attributes but the start value.
struct Var<'a> {
    name: &'a str,
    value_reference: u32,
    /// The scalars, in element order; the first carries the attributes.
    scalars: Vec<&'a ScalarVariable>,
    is_array: bool,
    /// The state this variable is the derivative of, as the standard's
    /// `derivative` attribute names it (FMI 2.0: its 1-based index, FMI 3.0:
    /// its value reference).
    derivative: Option<u64>,
}

/// The attributes of a variable come in groups that the standards place
/// differently; the first scalar carries them but the start value.
impl<'a> Var<'a> {
    /// The scalar `v` as a variable of its own.
    fn scalar(v: &'a ScalarVariable) -> Self {
        Var {
            name: &v.name,
            value_reference: v.value_reference,
            scalars: vec![v],
            is_array: false,
            derivative: None,
        }
    }
    /// `name`, `valueReference`, `description`, `causality`, `variability`.
    fn common(&self, e: &mut Elem) {
        let first = self.scalars[0];
        e.attr("name", self.name);
        e.attr("valueReference", &self.value_reference.to_string());
        e.opt_str("description", &first.description);
        e.attr("causality", causality_str(first.causality));
        e.attr("variability", variability_str(first.variability));
    }
    /// `declaredType` of an Enumeration.
    fn declared_type(&self, e: &mut Elem) {
        if let VarType::Enumeration { declared_type, .. } = &self.scalars[0].var_type {
            e.attr("declaredType", declared_type);
        }
    }
    /// `initial`.
    fn initial(&self, e: &mut Elem) {
        if let Some(i) = self.scalars[0].initial {
            e.attr("initial", initial_str(i));
        }
    }
    /// `unit`, `displayUnit`, `min`, `max`, `start`: the elements' start
    /// values separated by spaces, left out unless every element has one.
    fn value(&self, e: &mut Elem) {
        match &self.scalars[0].var_type {
            VarType::Real {
                unit,
                display_unit,
                min,
                max,
                ..
            } => {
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
        let starts: Option<Vec<String>> = self.scalars.iter().map(|v| start_value(v)).collect();
        if let Some(s) = starts {
            e.attr("start", &s.join(" "));
        }
    }
}

/// The start value of `v` as written, if it has one.
fn start_value(v: &ScalarVariable) -> Option<String> {
    match v.var_type {
        VarType::Real { start, .. } => start.map(format_real),
        VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => {
            start.map(|x| x.to_string())
        }
        VarType::Boolean { start } => start.map(|b| b.to_string()),
    }
}

/// The document of `md` in standard `S`, with `id` as its GUID or token.
fn document<S: Standard>(md: &ModelDescription, s: &S, id: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    ok(w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))));

    let mut root = Elem::new("fmiModelDescription");
    root.attr("fmiVersion", S::FMI_VERSION);
    root.attr("modelName", &md.model_name);
    root.attr(S::ID_ATTRIBUTE, id);
    root.opt_str("description", &md.description);
    root.opt_str("author", &md.author);
    root.opt_str("version", &md.version);
    root.opt_str("generationTool", &md.generation_tool);
    root.attr("variableNamingConvention", "structured");
    for (k, v) in S::MORE_ROOT_ATTRIBUTES {
        root.attr(k, v);
    }
    root.open(&mut w);

    if let Some(me) = md
        .model_exchange
        .as_ref()
        .filter(|_| !S::MODEL_EXCHANGE.is_empty())
    {
        let mut e = Elem::new("ModelExchange");
        e.attr("modelIdentifier", &me.model_identifier);
        for &key in S::MODEL_EXCHANGE {
            if me_capability(me, key) {
                e.attr(key, "true");
            }
        }
        e.empty(&mut w);
    }

    let cs = &md.co_simulation;
    let mut e = Elem::new("CoSimulation");
    e.attr("modelIdentifier", &cs.model_identifier);
    for &key in S::CO_SIMULATION {
        if let Some(value) = capability(cs, key) {
            e.attr(key, &value);
        }
    }
    e.empty(&mut w);

    list(&mut w, "UnitDefinitions", &md.units, write_unit);
    list(&mut w, "TypeDefinitions", &md.type_definitions, |w, t| {
        write_enumeration_type(w, S::ENUMERATION_TYPE, t)
    });
    list(&mut w, "LogCategories", &md.log_categories, write_category);
    if let Some(de) = &md.default_experiment {
        write_default_experiment(&mut w, de);
    }

    let vars = Elem::new("ModelVariables");
    vars.open(&mut w);
    for var in s.variables(md) {
        S::write_variable(&mut w, &var);
    }
    vars.close(&mut w);

    let groups = s.model_structure(md);
    let structure = Elem::new("ModelStructure");
    if groups.iter().all(|(_, entries)| entries.is_empty()) {
        structure.empty(&mut w);
    } else {
        structure.open(&mut w);
        for (name, entries) in &groups {
            match name {
                Some(name) => list(&mut w, name, entries, |w, e| e.empty(w)),
                None => entries.iter().for_each(|e| e.empty(&mut w)),
            }
        }
        structure.close(&mut w);
    }
    root.close(&mut w);

    let mut s = String::from_utf8(w.into_inner()).expect("writer emits UTF-8 only");
    s.push('\n');
    s
}

/// The value of the `<CoSimulation>` attribute `key` of either standard,
/// `None` to leave it out: capability flags only when true,
/// `maxOutputDerivativeOrder` when above 0; FMI 3.0 always writes
/// `providesPerElementDependencies="true"` and `hasEventMode="false"`.
fn capability(cs: &CoSimulation, key: &str) -> Option<String> {
    let flag = match key {
        "maxOutputDerivativeOrder" => {
            let order = cs.max_output_derivative_order;
            return (order > 0).then(|| order.to_string());
        }
        "providesPerElementDependencies" => return Some("true".into()),
        "hasEventMode" => return Some("false".into()),
        "needsExecutionTool" => cs.needs_execution_tool,
        "canHandleVariableCommunicationStepSize" => cs.can_handle_variable_communication_step_size,
        "canInterpolateInputs" => cs.can_interpolate_inputs,
        "canRunAsynchronuously" => cs.can_run_asynchronuously,
        "canBeInstantiatedOnlyOncePerProcess" => cs.can_be_instantiated_only_once_per_process,
        "canNotUseMemoryManagementFunctions" => cs.can_not_use_memory_management_functions,
        "canGetAndSetFMUstate" | "canGetAndSetFMUState" => cs.can_get_and_set_fmu_state,
        "canSerializeFMUstate" | "canSerializeFMUState" => cs.can_serialize_fmu_state,
        "providesDirectionalDerivative" | "providesDirectionalDerivatives" => {
            cs.provides_directional_derivative
        }
        _ => unreachable!("no CoSimulation attribute {key}"),
    };
    flag.then(|| "true".into())
}

/// Whether the `<ModelExchange>` flag `key` of either standard is true.
fn me_capability(me: &ModelExchange, key: &str) -> bool {
    match key {
        "needsExecutionTool" => me.needs_execution_tool,
        "completedIntegratorStepNotNeeded" => me.completed_integrator_step_not_needed,
        "needsCompletedIntegratorStep" => !me.completed_integrator_step_not_needed,
        "canBeInstantiatedOnlyOncePerProcess" => me.can_be_instantiated_only_once_per_process,
        "canNotUseMemoryManagementFunctions" => me.can_not_use_memory_management_functions,
        "canGetAndSetFMUstate" | "canGetAndSetFMUState" => me.can_get_and_set_fmu_state,
        "canSerializeFMUstate" | "canSerializeFMUState" => me.can_serialize_fmu_state,
        "providesDirectionalDerivative" | "providesDirectionalDerivatives" => {
            me.provides_directional_derivative
        }
        _ => unreachable!("no ModelExchange attribute {key}"),
    }
}

/// The GUID or instantiation token of a document written with an empty
/// one: the first 16 bytes of the SHA-256 of `xml`, as
/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
fn digest_id(xml: &str) -> String {
    let digest = Sha256::digest(xml.as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// An `xs:double` literal that parses back to exactly `x`: Rust's shortest
/// round-trip digits, in exponent form for very small or large magnitudes.
pub fn format_real(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "INF".into() } else { "-INF".into() };
    }
    let a = x.abs();
    if a == 0.0 || (1e-4..1e7).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `s` escaped for use inside a double-quoted attribute value. Markup
/// characters and tab/CR/LF become references (so attribute-value
/// normalisation keeps them); characters XML 1.0 forbids become U+FFFD.
pub fn escape_attr(s: &str) -> Cow<'_, str> {
    let needs = s
        .chars()
        .any(|c| matches!(c, '&' | '<' | '>' | '"' | '\'' | '\t' | '\n' | '\r') || !xml_char(c));
    if !needs {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if !xml_char(c) => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    Cow::Owned(out)
}

/// Is `c` allowed in an XML 1.0 document?
fn xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{D7FF}' | '\u{E000}'..='\u{FFFD}' | '\u{10000}'..)
}

fn ok(r: std::io::Result<()>) {
    r.expect("writing XML to memory cannot fail");
}

/// One element under construction; attribute values are escaped on insertion.
struct Elem {
    start: BytesStart<'static>,
    name: &'static str,
}

impl Elem {
    fn new(name: &'static str) -> Self {
        Self {
            start: BytesStart::new(name),
            name,
        }
    }
    fn attr(&mut self, key: &'static str, value: &str) {
        let value = escape_attr(value).into_owned();
        self.start.push_attribute(Attribute {
            key: QName(key),
            value: Cow::Owned(value),
        });
    }
    fn opt_str(&mut self, key: &'static str, value: &str) {
        if !value.is_empty() {
            self.attr(key, value);
        }
    }
    fn real(&mut self, key: &'static str, value: Option<f64>) {
        if let Some(x) = value {
            self.attr(key, &format_real(x));
        }
    }
    fn int(&mut self, key: &'static str, value: Option<i64>) {
        if let Some(x) = value {
            self.attr(key, &x.to_string());
        }
    }
    fn open(&self, w: &mut Xml) {
        ok(w.write_event(Event::Start(self.start.borrow())));
    }
    fn close(&self, w: &mut Xml) {
        ok(w.write_event(Event::End(BytesEnd::new(self.name))));
    }
    fn empty(&self, w: &mut Xml) {
        ok(w.write_event(Event::Empty(self.start.borrow())));
    }
}

/// `<name>` with one child per item written by `write`; nothing if there
/// are no items.
fn list<T>(w: &mut Xml, name: &'static str, items: &[T], mut write: impl FnMut(&mut Xml, &T)) {
    if items.is_empty() {
        return;
    }
    let e = Elem::new(name);
    e.open(w);
    for item in items {
        write(w, item);
    }
    e.close(w);
}

fn write_unit(w: &mut Xml, u: &Unit) {
    let mut e = Elem::new("Unit");
    e.attr("name", &u.name);
    let base = base_unit_elem(&u.base);
    if base.is_none() && u.display_units.is_empty() {
        e.empty(w);
        return;
    }
    e.open(w);
    if let Some(b) = base {
        b.empty(w);
    }
    for d in &u.display_units {
        let mut de = Elem::new("DisplayUnit");
        de.attr("name", &d.name);
        de.real("factor", (d.factor != 1.0).then_some(d.factor));
        de.real("offset", (d.offset != 0.0).then_some(d.offset));
        de.empty(w);
    }
    e.close(w);
}

/// `<BaseUnit>` with only its nonzero exponents and a non-default
/// factor/offset; `None` for a dimensionless unit with factor 1, offset 0.
/// A factor of 0 (the `Default` value) is taken as the XSD default 1.
fn base_unit_elem(b: &BaseUnit) -> Option<Elem> {
    let exps = b.exponents();
    let factor = b.effective_factor();
    if exps.iter().all(|(_, x)| *x == 0) && factor == 1.0 && b.offset == 0.0 {
        return None;
    }
    let mut e = Elem::new("BaseUnit");
    for (k, x) in exps {
        e.int(k, (x != 0).then_some(x.into()));
    }
    e.real("factor", (factor != 1.0).then_some(factor));
    e.real("offset", (b.offset != 0.0).then_some(b.offset));
    Some(e)
}

/// An Enumeration type as the nested `elements` (see
/// [`Standard::ENUMERATION_TYPE`]) with its `<Item>`s in the innermost.
fn write_enumeration_type(w: &mut Xml, elements: &[&'static str], t: &EnumerationType) {
    let mut elements: Vec<Elem> = elements.iter().map(|&name| Elem::new(name)).collect();
    elements[0].attr("name", &t.name);
    elements[0].opt_str("description", &t.description);
    for e in &elements {
        e.open(w);
    }
    for i in &t.items {
        let mut ie = Elem::new("Item");
        ie.attr("name", &i.name);
        ie.int("value", Some(i.value.into()));
        ie.opt_str("description", &i.description);
        ie.empty(w);
    }
    for e in elements.iter().rev() {
        e.close(w);
    }
}

fn write_category(w: &mut Xml, c: &LogCategory) {
    let mut ce = Elem::new("Category");
    ce.attr("name", &c.name);
    ce.opt_str("description", &c.description);
    ce.empty(w);
}

fn write_default_experiment(w: &mut Xml, de: &DefaultExperiment) {
    let mut e = Elem::new("DefaultExperiment");
    e.real("startTime", de.start_time);
    e.real("stopTime", de.stop_time);
    e.real("tolerance", de.tolerance);
    e.real("stepSize", de.step_size);
    e.empty(w);
}

/// One ModelStructure entry `<tag key="id" dependencies="...">`, without
/// `dependencies` when `deps` is `None`.
fn unknown<D: ToString>(
    tag: &'static str,
    key: &'static str,
    id: impl ToString,
    deps: Option<impl IntoIterator<Item = D>>,
) -> Elem {
    let mut e = Elem::new(tag);
    e.attr(key, &id.to_string());
    if let Some(deps) = deps {
        let s: Vec<String> = deps.into_iter().map(|d| d.to_string()).collect();
        e.attr("dependencies", &s.join(" "));
    }
    e
}

/// The XML spelling of a causality.
pub fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

/// The XML spelling of a variability.
pub fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The XML spelling of an `initial` value.
pub fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}
