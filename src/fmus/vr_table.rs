//! The ledger of value references, `modelDescription/generated/value_references.csv`:
//! one line `fmu,standard,name,value_reference,type` per variable of every
//! FMU in both standards (FMI 2.0 scalars; FMI 3.0 variables, arrays by their
//! first element's value reference, and `time`). Lines are only ever
//! appended: [`updated`] keeps every line of the checked-in ledger as it is
//! and adds the variables it does not list yet, and refuses a ledger line the
//! FMUs no longer match (a value reference that moved, a type that changed, a
//! variable that went). `cargo run -p fmu-build -- xml` writes it;
//! `tests/value_references.rs` fails while it is not current.

use model_description::fmi3::{view, Type3, TIME_VALUE_REFERENCE};
use model_description::{ModelDescription, VarType};

/// The ledger's first line.
pub const HEADER: &str = "fmu,standard,name,value_reference,type";

/// One ledger line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Row {
    pub fmu: String,
    /// `fmi2` or `fmi3`.
    pub standard: &'static str,
    pub name: String,
    pub value_reference: u32,
    /// The type's element name in that standard (`Real`, `Float64`, ...).
    pub var_type: &'static str,
}

impl Row {
    fn line(&self) -> String {
        format!(
            "{},{},{},{},{}",
            self.fmu, self.standard, self.name, self.value_reference, self.var_type
        )
    }

    /// The key a value reference must never move under.
    fn key(&self) -> (&str, &str, &str) {
        (&self.fmu, self.standard, &self.name)
    }
}

/// Every variable of `md` in both standards, in `ModelVariables` order.
pub fn rows_of(md: &ModelDescription) -> Vec<Row> {
    let fmu = md.model_name.clone();
    let mut rows: Vec<Row> = md
        .variables
        .iter()
        .map(|v| Row {
            fmu: fmu.clone(),
            standard: "fmi2",
            name: v.name.clone(),
            value_reference: v.value_reference,
            var_type: match v.var_type {
                VarType::Real { .. } => "Real",
                VarType::Integer { .. } => "Integer",
                VarType::Enumeration { .. } => "Enumeration",
                VarType::Boolean { .. } => "Boolean",
            },
        })
        .collect();
    let v3 = view(md).expect("the FMUs have an FMI 3.0 view");
    rows.push(Row {
        fmu: fmu.clone(),
        standard: "fmi3",
        name: "time".into(),
        value_reference: TIME_VALUE_REFERENCE,
        var_type: Type3::Float64.name(),
    });
    rows.extend(v3.variables.iter().map(|v| Row {
        fmu: fmu.clone(),
        standard: "fmi3",
        name: v.name.clone(),
        value_reference: v.value_reference,
        var_type: v.var_type.name(),
    }));
    rows
}

/// Every FMU's rows ([`rows_of`]), in registry order.
pub fn rows() -> Vec<Row> {
    super::registry()
        .iter()
        .flat_map(|e| rows_of((e.description)()))
        .collect()
}

/// The ledger `existing` (empty: none yet) with the lines of the variables
/// it does not list appended, in registry and `ModelVariables` order; an
/// error that lists every ledger line the FMUs no longer match.
pub fn updated(existing: &str) -> Result<String, String> {
    let now = rows();
    let mut out = format!("{HEADER}\n");
    let mut listed: Vec<(String, String, String)> = Vec::new();
    let mut problems = Vec::new();
    for (i, line) in existing.lines().enumerate() {
        if i == 0 {
            if line != HEADER {
                problems.push(format!("line 1 is not the header {HEADER}"));
            }
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        let [fmu, standard, name, _, _] = f[..] else {
            problems.push(format!("line {}: '{line}' has not 5 fields", i + 1));
            continue;
        };
        match now.iter().find(|r| r.key() == (fmu, standard, name)) {
            Some(r) if r.line() == line => {}
            Some(r) => problems.push(format!(
                "{fmu} {standard} {name}: the ledger has '{line}', the FMU '{}': a value \
                 reference never moves (append new variables to their block, see \
                 docs/development.md)",
                r.line()
            )),
            None => problems.push(format!(
                "{fmu} {standard} {name} (ledger line {}) is no variable any more",
                i + 1
            )),
        }
        listed.push((fmu.into(), standard.into(), name.into()));
        out.push_str(line);
        out.push('\n');
    }
    if !problems.is_empty() {
        return Err(problems.join("\n"));
    }
    for r in now {
        let (fmu, standard, name) = r.key();
        if !listed
            .iter()
            .any(|(f, s, n)| (f.as_str(), s.as_str(), n.as_str()) == (fmu, standard, name))
        {
            out.push_str(&r.line());
            out.push('\n');
        }
    }
    Ok(out)
}
