//! Writes a [`ModelDescription`] as FMI 2.0 `modelDescription.xml`.
//!
//! Attribute sets and child element order follow `fmi2ModelDescription.xsd`.
//! Optional list elements are omitted when empty, optional attributes when
//! unset (capability flags when false). The output is deterministic (no
//! generation date), so the GUID can be a hash of it.

use std::borrow::Cow;

use quick_xml::events::attributes::Attribute;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::name::QName;
use quick_xml::Writer;
use sha2::{Digest, Sha256};

use crate::{
    BaseUnit, Causality, CoSimulation, DefaultExperiment, EnumerationType, Initial, LogCategory,
    ModelDescription, ScalarVariable, Unit, Unknown, VarType, Variability,
};

/// The FMI 2.0 `modelDescription.xml` of `md` (UTF-8, two-space indent,
/// trailing newline).
pub fn to_xml(md: &ModelDescription) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    ok(w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))));

    let mut root = root_element(md, "2.0", "guid", &md.guid);
    root.attr("numberOfEventIndicators", "0");
    root.open(&mut w);

    write_co_simulation(&mut w, &md.co_simulation);
    write_definitions(&mut w, md, write_enumeration_type);

    let vars = Elem::new("ModelVariables");
    vars.open(&mut w);
    for v in &md.variables {
        write_variable(&mut w, v);
    }
    vars.close(&mut w);

    let ms = &md.model_structure;
    let structure = Elem::new("ModelStructure");
    if ms.outputs.is_empty() && ms.derivatives.is_empty() && ms.initial_unknowns.is_empty() {
        structure.empty(&mut w);
    } else {
        structure.open(&mut w);
        write_unknowns(&mut w, "Outputs", &ms.outputs);
        write_unknowns(&mut w, "Derivatives", &ms.derivatives);
        write_unknowns(&mut w, "InitialUnknowns", &ms.initial_unknowns);
        structure.close(&mut w);
    }
    root.close(&mut w);

    let mut s = String::from_utf8(w.into_inner()).expect("writer emits UTF-8 only");
    s.push('\n');
    s
}

/// `<fmiModelDescription>` with the attributes both standards write, in
/// their common order: `fmiVersion`, `modelName`, the identifying attribute
/// (`guid` in FMI 2.0, `instantiationToken` in FMI 3.0), `description`,
/// `author`, `version`, `generationTool`, `variableNamingConvention`.
pub(crate) fn root_element(
    md: &ModelDescription,
    fmi_version: &str,
    id_key: &'static str,
    id: &str,
) -> Elem {
    let mut root = Elem::new("fmiModelDescription");
    root.attr("fmiVersion", fmi_version);
    root.attr("modelName", &md.model_name);
    root.attr(id_key, id);
    root.opt_str("description", &md.description);
    root.opt_str("author", &md.author);
    root.opt_str("version", &md.version);
    root.opt_str("generationTool", &md.generation_tool);
    root.attr("variableNamingConvention", "structured");
    root
}

/// The elements between the interface element and `<ModelVariables>`, the
/// same in both standards but for the Enumeration types (`enumeration`
/// writes one): `UnitDefinitions` (`<Unit>`, `<BaseUnit>`, `<DisplayUnit>`
/// have one form in both), `TypeDefinitions`, `LogCategories`,
/// `DefaultExperiment`; empty ones left out.
pub(crate) fn write_definitions(
    w: &mut Writer<Vec<u8>>,
    md: &ModelDescription,
    enumeration: fn(&mut Writer<Vec<u8>>, &EnumerationType),
) {
    if !md.units.is_empty() {
        let e = Elem::new("UnitDefinitions");
        e.open(w);
        for u in &md.units {
            write_unit(w, u);
        }
        e.close(w);
    }
    if !md.type_definitions.is_empty() {
        let e = Elem::new("TypeDefinitions");
        e.open(w);
        for t in &md.type_definitions {
            enumeration(w, t);
        }
        e.close(w);
    }
    write_log_categories(w, &md.log_categories);
    if let Some(de) = &md.default_experiment {
        write_default_experiment(w, de);
    }
}

/// Deterministic GUID of `md`: the first 16 bytes of the SHA-256 of
/// [`to_xml`] of `md` with an empty `guid`, as `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid(md: &ModelDescription) -> String {
    let xml = if md.guid.is_empty() {
        to_xml(md)
    } else {
        to_xml(&ModelDescription {
            guid: String::new(),
            ..md.clone()
        })
    };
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

pub(crate) fn ok(r: std::io::Result<()>) {
    r.expect("writing XML to memory cannot fail");
}

/// One element under construction; attribute values are escaped on insertion.
pub(crate) struct Elem {
    start: BytesStart<'static>,
    name: &'static str,
}

impl Elem {
    pub(crate) fn new(name: &'static str) -> Self {
        Self {
            start: BytesStart::new(name),
            name,
        }
    }
    pub(crate) fn attr(&mut self, key: &'static str, value: &str) {
        let value = escape_attr(value).into_owned();
        self.start.push_attribute(Attribute {
            key: QName(key),
            value: Cow::Owned(value),
        });
    }
    pub(crate) fn opt_str(&mut self, key: &'static str, value: &str) {
        if !value.is_empty() {
            self.attr(key, value);
        }
    }
    pub(crate) fn flag(&mut self, key: &'static str, value: bool) {
        if value {
            self.attr(key, "true");
        }
    }
    pub(crate) fn real(&mut self, key: &'static str, value: Option<f64>) {
        if let Some(x) = value {
            self.attr(key, &format_real(x));
        }
    }
    pub(crate) fn int(&mut self, key: &'static str, value: Option<i64>) {
        if let Some(x) = value {
            self.attr(key, &x.to_string());
        }
    }
    pub(crate) fn open(&self, w: &mut Writer<Vec<u8>>) {
        ok(w.write_event(Event::Start(self.start.borrow())));
    }
    pub(crate) fn close(&self, w: &mut Writer<Vec<u8>>) {
        ok(w.write_event(Event::End(BytesEnd::new(self.name))));
    }
    pub(crate) fn empty(self, w: &mut Writer<Vec<u8>>) {
        ok(w.write_event(Event::Empty(self.start)));
    }
}

fn write_co_simulation(w: &mut Writer<Vec<u8>>, cs: &CoSimulation) {
    let mut e = Elem::new("CoSimulation");
    e.attr("modelIdentifier", &cs.model_identifier);
    e.flag("needsExecutionTool", cs.needs_execution_tool);
    e.flag(
        "canHandleVariableCommunicationStepSize",
        cs.can_handle_variable_communication_step_size,
    );
    e.flag("canInterpolateInputs", cs.can_interpolate_inputs);
    if cs.max_output_derivative_order > 0 {
        e.int(
            "maxOutputDerivativeOrder",
            Some(cs.max_output_derivative_order.into()),
        );
    }
    e.flag("canRunAsynchronuously", cs.can_run_asynchronuously);
    e.flag(
        "canBeInstantiatedOnlyOncePerProcess",
        cs.can_be_instantiated_only_once_per_process,
    );
    e.flag(
        "canNotUseMemoryManagementFunctions",
        cs.can_not_use_memory_management_functions,
    );
    e.flag("canGetAndSetFMUstate", cs.can_get_and_set_fmu_state);
    e.flag("canSerializeFMUstate", cs.can_serialize_fmu_state);
    e.flag(
        "providesDirectionalDerivative",
        cs.provides_directional_derivative,
    );
    e.empty(w);
}

fn write_unit(w: &mut Writer<Vec<u8>>, u: &Unit) {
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
        if d.factor != 1.0 {
            de.real("factor", Some(d.factor));
        }
        if d.offset != 0.0 {
            de.real("offset", Some(d.offset));
        }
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
        if x != 0 {
            e.int(k, Some(x.into()));
        }
    }
    if factor != 1.0 {
        e.real("factor", Some(factor));
    }
    if b.offset != 0.0 {
        e.real("offset", Some(b.offset));
    }
    Some(e)
}

fn write_enumeration_type(w: &mut Writer<Vec<u8>>, t: &EnumerationType) {
    let mut e = Elem::new("SimpleType");
    e.attr("name", &t.name);
    e.opt_str("description", &t.description);
    e.open(w);
    let en = Elem::new("Enumeration");
    en.open(w);
    for i in &t.items {
        let mut ie = Elem::new("Item");
        ie.attr("name", &i.name);
        ie.int("value", Some(i.value.into()));
        ie.opt_str("description", &i.description);
        ie.empty(w);
    }
    en.close(w);
    e.close(w);
}

/// `<LogCategories>` (nothing if there are none); the same in FMI 2.0 and 3.0.
fn write_log_categories(w: &mut Writer<Vec<u8>>, categories: &[LogCategory]) {
    if categories.is_empty() {
        return;
    }
    let e = Elem::new("LogCategories");
    e.open(w);
    for c in categories {
        let mut ce = Elem::new("Category");
        ce.attr("name", &c.name);
        ce.opt_str("description", &c.description);
        ce.empty(w);
    }
    e.close(w);
}

fn write_default_experiment(w: &mut Writer<Vec<u8>>, de: &DefaultExperiment) {
    let mut e = Elem::new("DefaultExperiment");
    e.real("startTime", de.start_time);
    e.real("stopTime", de.stop_time);
    e.real("tolerance", de.tolerance);
    e.real("stepSize", de.step_size);
    e.empty(w);
}

fn write_variable(w: &mut Writer<Vec<u8>>, v: &ScalarVariable) {
    let mut e = Elem::new("ScalarVariable");
    e.attr("name", &v.name);
    e.attr("valueReference", &v.value_reference.to_string());
    e.opt_str("description", &v.description);
    e.attr("causality", causality_str(v.causality));
    e.attr("variability", variability_str(v.variability));
    if let Some(i) = v.initial {
        e.attr("initial", initial_str(i));
    }
    e.open(w);
    match &v.var_type {
        VarType::Real {
            unit,
            display_unit,
            start,
            min,
            max,
        } => {
            let mut t = Elem::new("Real");
            if let Some(u) = unit {
                t.attr("unit", u);
            }
            if let Some(d) = display_unit {
                t.attr("displayUnit", d);
            }
            t.real("min", *min);
            t.real("max", *max);
            t.real("start", *start);
            t.empty(w);
        }
        VarType::Integer { start, min, max } => {
            let mut t = Elem::new("Integer");
            t.int("min", min.map(i64::from));
            t.int("max", max.map(i64::from));
            t.int("start", start.map(i64::from));
            t.empty(w);
        }
        VarType::Enumeration {
            declared_type,
            start,
            min,
            max,
        } => {
            let mut t = Elem::new("Enumeration");
            t.attr("declaredType", declared_type);
            t.int("min", min.map(i64::from));
            t.int("max", max.map(i64::from));
            t.int("start", start.map(i64::from));
            t.empty(w);
        }
        VarType::Boolean { start } => {
            let mut t = Elem::new("Boolean");
            if let Some(b) = start {
                t.attr("start", if *b { "true" } else { "false" });
            }
            t.empty(w);
        }
    }
    e.close(w);
}

fn write_unknowns(w: &mut Writer<Vec<u8>>, list: &'static str, unknowns: &[Unknown]) {
    if unknowns.is_empty() {
        return;
    }
    let e = Elem::new(list);
    e.open(w);
    for u in unknowns {
        let mut ue = Elem::new("Unknown");
        ue.attr("index", &u.index.to_string());
        if let Some(deps) = &u.dependencies {
            let s: Vec<String> = deps.iter().map(|d| d.to_string()).collect();
            ue.attr("dependencies", &s.join(" "));
        }
        ue.empty(w);
    }
    e.close(w);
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
