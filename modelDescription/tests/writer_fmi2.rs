//! Tests of the modelDescription.xml writer: structure (parsed back with
//! quick-xml), number formatting, escaping, determinism and the GUID.

use model_description::sample::sample;
use model_description::writer::{format_real, guid, to_xml};
use model_description::{
    BaseUnit, Causality, CoSimulation, ModelDescription, ModelStructure, ScalarVariable, Unit,
    Unknown, VarType, Variability,
};

mod common;
use common::{parse, parse_document};

fn minimal() -> ModelDescription {
    ModelDescription {
        model_name: "Min".into(),
        co_simulation: CoSimulation {
            model_identifier: "Min".into(),
            ..Default::default()
        },
        variables: vec![ScalarVariable {
            name: "x".into(),
            value_reference: 0,
            description: String::new(),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            var_type: VarType::Real {
                unit: None,
                display_unit: None,
                start: None,
                min: None,
                max: None,
            },
        }],
        ..Default::default()
    }
}

#[test]
fn root_attributes_and_child_order() {
    let md = sample();
    let root = parse_document(&to_xml(&md));
    assert_eq!(
        root.keys(),
        [
            "fmiVersion",
            "modelName",
            "guid",
            "description",
            "author",
            "version",
            "generationTool",
            "variableNamingConvention",
            "numberOfEventIndicators"
        ]
    );
    assert_eq!(root.attr("fmiVersion"), Some("2.0"));
    assert_eq!(root.attr("variableNamingConvention"), Some("structured"));
    assert_eq!(root.attr("numberOfEventIndicators"), Some("0"));
    assert_eq!(root.attr("guid"), Some(md.guid.as_str()));
    assert_eq!(
        root.child_names(),
        [
            "CoSimulation",
            "UnitDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
}

#[test]
fn co_simulation_writes_only_true_flags_in_xsd_order() {
    let root = parse(&to_xml(&sample()));
    let cs = root.child("CoSimulation");
    assert_eq!(
        cs.keys(),
        [
            "modelIdentifier",
            "canHandleVariableCommunicationStepSize",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate"
        ]
    );
    assert!(cs.attrs[1..].iter().all(|(_, v)| v == "true"));

    let mut md = minimal();
    md.co_simulation = CoSimulation {
        model_identifier: "M".into(),
        needs_execution_tool: true,
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: true,
        max_output_derivative_order: 2,
        can_run_asynchronuously: true,
        can_be_instantiated_only_once_per_process: true,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: true,
    };
    let cs = parse(&to_xml(&md)).child("CoSimulation").attrs.clone();
    let keys: Vec<&str> = cs.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(
        keys,
        [
            "modelIdentifier",
            "needsExecutionTool",
            "canHandleVariableCommunicationStepSize",
            "canInterpolateInputs",
            "maxOutputDerivativeOrder",
            "canRunAsynchronuously",
            "canBeInstantiatedOnlyOncePerProcess",
            "canNotUseMemoryManagementFunctions",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative"
        ]
    );
    assert_eq!(cs[4].1, "2");
}

#[test]
fn units_have_only_nonzero_exponents_and_display_units() {
    let root = parse(&to_xml(&sample()));
    let units = root.child("UnitDefinitions");
    assert_eq!(units.child_names(), ["Unit", "Unit", "Unit", "Unit"]);
    let rad = &units.children[0];
    assert_eq!(rad.attr("name"), Some("rad"));
    assert_eq!(rad.child_names(), ["BaseUnit", "DisplayUnit"]);
    assert_eq!(
        rad.children[0].attrs,
        [("rad".to_string(), "1".to_string())]
    );
    let deg = &rad.children[1];
    assert_eq!(deg.keys(), ["name", "factor"]);
    assert_eq!(deg.attr("name"), Some("deg"));
    let f: f64 = deg.attr("factor").unwrap().parse().unwrap();
    assert_eq!(f, 180.0 / std::f64::consts::PI);
    let pa = &units.children[3];
    assert_eq!(pa.children[0].keys(), ["kg", "m", "s"]);
    assert_eq!(pa.children[0].attr("s"), Some("-2"));
    assert_eq!(pa.children[1].attr("factor"), Some("1e-9"));
}

#[test]
fn base_unit_factor_offset_only_when_not_default() {
    let mut md = minimal();
    md.units = vec![
        Unit {
            name: "degC".into(),
            base: BaseUnit {
                k: 1,
                factor: 1.0,
                offset: 273.15,
                ..Default::default()
            },
            display_units: vec![],
        },
        Unit {
            name: "km".into(),
            base: BaseUnit {
                m: 1,
                factor: 1000.0,
                ..BaseUnit::ONE
            },
            display_units: vec![],
        },
        // `Default` has factor 0: written as the XSD default (attribute omitted).
        Unit {
            name: "1".into(),
            base: BaseUnit::default(),
            display_units: vec![],
        },
    ];
    let root = parse(&to_xml(&md));
    let u = root.child("UnitDefinitions");
    assert_eq!(
        u.children[0].children[0].attrs,
        [("K".into(), "1".into()), ("offset".into(), "273.15".into())]
    );
    assert_eq!(
        u.children[1].children[0].attrs,
        [("m".into(), "1".into()), ("factor".into(), "1000".into())]
    );
    assert!(
        u.children[2].children.is_empty(),
        "dimensionless unit needs no BaseUnit"
    );
}

#[test]
fn variables_attributes_and_exact_reals() {
    let md = sample();
    let root = parse(&to_xml(&md));
    let vars = root.child("ModelVariables");
    assert_eq!(vars.children.len(), md.variables.len());
    let q = &vars.children[0];
    assert_eq!(
        q.keys(),
        [
            "name",
            "valueReference",
            "description",
            "causality",
            "variability",
            "initial"
        ]
    );
    assert_eq!(q.attr("name"), Some("arm.q[1]"));
    assert_eq!(
        q.attr("description"),
        Some("Joint angle <input> & \"quoted\"")
    );
    assert_eq!(q.child_names(), ["Real"]);
    assert_eq!(
        q.children[0].keys(),
        ["unit", "displayUnit", "min", "max", "start"]
    );
    assert_eq!(q.children[0].attr("displayUnit"), Some("deg"));

    // Every Real start parses back to the exact value in the description.
    for (v, n) in md.variables.iter().zip(&vars.children) {
        assert_eq!(n.attr("name"), Some(v.name.as_str()));
        assert_eq!(
            n.attr("valueReference").unwrap(),
            v.value_reference.to_string()
        );
        let t = &n.children[0];
        match &v.var_type {
            VarType::Real { start, .. } => {
                assert_eq!(t.name, "Real");
                assert_eq!(t.attr("start").map(|s| s.parse::<f64>().unwrap()), *start);
            }
            VarType::Integer { start, .. } => {
                assert_eq!(t.name, "Integer");
                assert_eq!(t.attr("start").map(|s| s.parse::<i32>().unwrap()), *start);
            }
            VarType::Boolean { start } => {
                assert_eq!(t.name, "Boolean");
                assert_eq!(t.attr("start").map(|s| s == "true"), *start);
            }
            VarType::Enumeration { start, .. } => {
                assert_eq!(t.name, "Enumeration");
                assert_eq!(t.attr("start").map(|s| s.parse::<i32>().unwrap()), *start);
            }
        }
    }
    let e = &vars.children[1];
    assert_eq!(e.children[0].attr("start"), Some("1.05e11"));
    assert_eq!(vars.children[2].children[0].attr("start"), Some("1e-8"));
    assert_eq!(vars.children[3].children[0].attr("start"), Some("0.001"));
    // initial="calculated" output: no start
    assert_eq!(vars.children[6].children[0].attr("start"), None);
    assert_eq!(vars.children[4].children[0].keys(), ["min", "max", "start"]);
}

#[test]
fn enumeration_types_and_variables() {
    use model_description::{EnumItem, EnumerationType};
    let mut md = sample();
    md.type_definitions = vec![EnumerationType {
        name: "Mode".into(),
        description: "How <it> runs".into(),
        items: vec![
            EnumItem {
                name: "slow".into(),
                value: 1,
                description: "the first".into(),
            },
            EnumItem {
                name: "fast".into(),
                value: 3,
                description: String::new(),
            },
        ],
    }];
    md.variables.push(ScalarVariable {
        name: "mode".into(),
        value_reference: 9,
        description: String::new(),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(model_description::Initial::Exact),
        var_type: VarType::Enumeration {
            declared_type: "Mode".into(),
            start: Some(3),
            min: Some(1),
            max: Some(3),
        },
    });
    let root = parse(&to_xml(&md));
    // the XSD's order: units, types, log categories
    let names = root.child_names();
    let pos = |n: &str| names.iter().position(|x| *x == n).unwrap();
    assert!(pos("UnitDefinitions") < pos("TypeDefinitions"));
    assert!(pos("TypeDefinitions") < pos("LogCategories"));
    let st = &root.child("TypeDefinitions").children[0];
    assert_eq!(st.name, "SimpleType");
    assert_eq!(
        st.attrs,
        [
            ("name".into(), "Mode".into()),
            ("description".into(), "How <it> runs".into())
        ]
    );
    let items = &st.child("Enumeration").children;
    assert_eq!(items.len(), 2);
    assert_eq!(
        items[0].attrs,
        [
            ("name".to_string(), "slow".to_string()),
            ("value".to_string(), "1".to_string()),
            ("description".to_string(), "the first".to_string())
        ]
    );
    assert_eq!(items[1].keys(), ["name", "value"]);
    let v = root.child("ModelVariables").children.last().unwrap();
    let e = &v.children[0];
    assert_eq!(e.name, "Enumeration");
    assert_eq!(
        e.attrs,
        [
            ("declaredType".to_string(), "Mode".to_string()),
            ("min".to_string(), "1".to_string()),
            ("max".to_string(), "3".to_string()),
            ("start".to_string(), "3".to_string())
        ]
    );
    assert_eq!(
        md.enumeration("Mode")
            .and_then(|t| t.item(3))
            .map(|i| i.name.as_str()),
        Some("fast")
    );
}

#[test]
fn model_structure_dependencies() {
    let root = parse(&to_xml(&sample()));
    let ms = root.child("ModelStructure");
    assert_eq!(ms.child_names(), ["Outputs", "InitialUnknowns"]);
    let outs = &ms.child("Outputs").children;
    assert_eq!(
        outs[0].attrs,
        [
            ("index".into(), "7".into()),
            ("dependencies".into(), "1 2".into())
        ]
    );
    assert_eq!(
        outs[1].attrs,
        [
            ("index".into(), "8".into()),
            ("dependencies".into(), "".into())
        ]
    );
    assert_eq!(outs[2].attrs, [("index".to_string(), "9".to_string())]);
}

#[test]
fn empty_lists_are_omitted() {
    let xml = to_xml(&minimal());
    let root = parse(&xml);
    assert_eq!(
        root.child_names(),
        ["CoSimulation", "ModelVariables", "ModelStructure"]
    );
    assert!(root.child("ModelStructure").children.is_empty());
    assert_eq!(
        root.keys(),
        [
            "fmiVersion",
            "modelName",
            "guid",
            "variableNamingConvention",
            "numberOfEventIndicators"
        ]
    );
    assert_eq!(
        root.child("ModelVariables").children[0].keys(),
        ["name", "valueReference", "causality", "variability"]
    );
    for absent in [
        "UnitDefinitions",
        "LogCategories",
        "DefaultExperiment",
        "TypeDefinitions",
        "Outputs",
        "generationDateAndTime",
    ] {
        assert!(!xml.contains(absent), "{absent} should not be written");
    }

    let mut md = minimal();
    md.model_structure = ModelStructure {
        derivatives: vec![Unknown {
            index: 1,
            dependencies: None,
        }],
        ..Default::default()
    };
    assert_eq!(
        parse(&to_xml(&md)).child("ModelStructure").child_names(),
        ["Derivatives"]
    );
}

#[test]
fn text_is_escaped_and_round_trips() {
    let mut md = minimal();
    let tricky = "a<b & c>d \"q\" 'a'\nline2\ttab\r\u{1}end é ∑";
    md.description = tricky.into();
    md.variables[0].description = tricky.into();
    let xml = to_xml(&md);
    assert!(xml.contains("&#10;") && xml.contains("&#9;") && xml.contains("&#13;"));
    assert!(!xml.contains('\u{1}'));
    let root = parse(&xml);
    let expect = tricky.replace('\u{1}', "\u{FFFD}");
    assert_eq!(root.attr("description"), Some(expect.as_str()));
    assert_eq!(
        root.child("ModelVariables").children[0].attr("description"),
        Some(expect.as_str())
    );
}

#[test]
fn format_real_round_trips_as_xs_double() {
    let values = [
        0.0,
        -0.0,
        1.0,
        -1.5,
        0.001,
        1e-4,
        9.99e-5,
        1e-8,
        1.05e11,
        1e7,
        9_999_999.0,
        std::f64::consts::PI,
        180.0 / std::f64::consts::PI,
        f64::MIN_POSITIVE,
        5e-324,
        f64::MAX,
        -f64::MAX,
        0.1 + 0.2,
        123456.789,
    ];
    for x in values {
        let s = format_real(x);
        let back: f64 = s.parse().unwrap();
        assert_eq!(back.to_bits(), x.to_bits(), "{x} -> {s}");
        // xs:double lexical space: (+|-)? digits (. digits)? ((e|E) (+|-)? digits)?
        let (mant, exp) = s
            .split_once('e')
            .map_or((s.as_str(), None), |(m, e)| (m, Some(e)));
        let mant = mant.strip_prefix('-').unwrap_or(mant);
        let (int, frac) = mant.split_once('.').unwrap_or((mant, "0"));
        assert!(
            !int.is_empty() && int.bytes().all(|b| b.is_ascii_digit()),
            "{s}"
        );
        assert!(
            !frac.is_empty() && frac.bytes().all(|b| b.is_ascii_digit()),
            "{s}"
        );
        if let Some(e) = exp {
            let e = e.strip_prefix('-').unwrap_or(e);
            assert!(
                !e.is_empty() && e.bytes().all(|b| b.is_ascii_digit()),
                "{s}"
            );
        }
    }
    assert_eq!(format_real(1e-8), "1e-8");
    assert_eq!(format_real(1.05e11), "1.05e11");
    assert_eq!(format_real(0.001), "0.001");
    assert_eq!(format_real(f64::NAN), "NaN");
    assert_eq!(format_real(f64::NEG_INFINITY), "-INF");
}

#[test]
fn output_and_guid_are_deterministic() {
    assert_eq!(to_xml(&sample()), to_xml(&sample()));
    let g = guid(&sample());
    assert_eq!(g, guid(&sample()));
    assert_eq!(g, sample().guid);
    // The guid field itself does not enter the hash.
    let mut other = sample();
    other.guid = "{something else}".into();
    assert_eq!(guid(&other), g);
    assert_eq!(other.with_guid().guid, g);
    // Format {8-4-4-4-12} lower-case hex.
    let inner = g
        .strip_prefix('{')
        .and_then(|s| s.strip_suffix('}'))
        .expect("braces");
    let groups: Vec<usize> = inner.split('-').map(str::len).collect();
    assert_eq!(groups, [8, 4, 4, 4, 12]);
    assert!(inner
        .chars()
        .all(|c| c == '-' || c.is_ascii_digit() || ('a'..='f').contains(&c)));
}

#[test]
fn guid_changes_with_interface_and_defaults() {
    let base = sample().guid;
    let mut md = sample();
    if let VarType::Real { start, .. } = &mut md.variables[1].var_type {
        *start = Some(1.05e11 + 1.0);
    }
    assert_ne!(md.with_guid().guid, base, "start value change");

    let mut md = sample();
    md.variables[0].name = "arm.q[2]".into();
    assert_ne!(md.with_guid().guid, base, "rename");

    let mut md = sample();
    md.co_simulation.can_interpolate_inputs = true;
    assert_ne!(md.with_guid().guid, base, "capability flag");

    let mut md = sample();
    md.model_structure.outputs[1].dependencies = None;
    assert_ne!(md.with_guid().guid, base, "dependencies");
}
