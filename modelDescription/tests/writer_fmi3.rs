//! Tests of the FMI 3.0 modelDescription.xml writer: the written file parsed
//! back with quick-xml gives every FMI 2.0 scalar back (as an FMI 3.0
//! variable or array element, with its exact start value), unique value
//! references, the ModelStructure in value references, and a token that
//! follows the description.

use std::collections::HashSet;

use model_description::fmi3::view;
use model_description::sample::sample;
use model_description::writer::{
    guid, instantiation_token, to_xml3, try_to_xml3, Error3, TIME_DESCRIPTION, TIME_NAME,
};
use model_description::{
    Causality, EnumItem, EnumerationType, Initial, ModelDescription, ModelStructure,
    ScalarVariable, Unknown, VarType, Variability,
};

mod common;
use common::{parse, parse_document, Node};

fn real(name: &str, vr: u32, causality: Causality, start: Option<f64>) -> ScalarVariable {
    let (variability, initial) = match causality {
        Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
        Causality::Output => (Variability::Continuous, Some(Initial::Calculated)),
        _ => (Variability::Continuous, None),
    };
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: format!("about {}", name.split('[').next().unwrap()),
        causality,
        variability,
        initial,
        var_type: VarType::Real {
            unit: None,
            display_unit: None,
            start,
            min: None,
            max: None,
        },
    }
}

const Q_STARTS: [f64; 4] = [0.1, -2.5e10, 1e-300, std::f64::consts::PI];

/// A description with arrays of every type, an output array whose elements
/// depend on array elements, and an Enumeration.
fn with_arrays() -> ModelDescription {
    use Causality::*;
    let mut variables: Vec<ScalarVariable> = Q_STARTS
        .iter()
        .enumerate()
        .map(|(k, &s)| real(&format!("q[{}]", k + 1), 10 + k as u32, Input, Some(s)))
        .collect();
    variables.push(real("x", 3, Parameter, Some(-0.0)));
    for (k, s) in [4, -7].into_iter().enumerate() {
        variables.push(ScalarVariable {
            name: format!("n[{}]", k + 1),
            value_reference: 20 + k as u32,
            description: String::new(),
            causality: Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            var_type: VarType::Integer {
                start: Some(s),
                min: Some(-10),
                max: Some(10),
            },
        });
    }
    for (k, s) in [true, false, true].into_iter().enumerate() {
        variables.push(ScalarVariable {
            name: format!("flag[{}]", k + 1),
            value_reference: 30 + k as u32,
            description: String::new(),
            causality: Parameter,
            variability: Variability::Tunable,
            initial: Some(Initial::Exact),
            var_type: VarType::Boolean { start: Some(s) },
        });
    }
    variables.push(ScalarVariable {
        name: "mode".into(),
        value_reference: 40,
        description: "Mode".into(),
        causality: Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        var_type: VarType::Enumeration {
            declared_type: "Mode".into(),
            start: Some(2),
            min: None,
            max: None,
        },
    });
    variables.push(real("y[1]", 50, Output, None));
    variables.push(real("y[2]", 51, Output, None));
    variables.push(real("z", 52, Output, None));
    // positions (1-based): q 1..4, x 5, n 6..7, flag 8..10, mode 11, y 12..13, z 14
    ModelDescription {
        model_name: "Arrays".into(),
        co_simulation: model_description::CoSimulation {
            model_identifier: "Arrays".into(),
            can_get_and_set_fmu_state: true,
            ..Default::default()
        },
        type_definitions: vec![EnumerationType {
            name: "Mode".into(),
            description: "A mode".into(),
            items: vec![
                EnumItem {
                    name: "off".into(),
                    value: 1,
                    description: String::new(),
                },
                EnumItem {
                    name: "on".into(),
                    value: 2,
                    description: "switched on".into(),
                },
            ],
        }],
        variables,
        model_structure: ModelStructure {
            outputs: vec![
                Unknown {
                    index: 12,
                    dependencies: Some(vec![2, 5]),
                },
                Unknown {
                    index: 13,
                    dependencies: Some(vec![4, 3]),
                },
                Unknown {
                    index: 14,
                    dependencies: None,
                },
            ],
            derivatives: vec![],
            states: vec![],
            initial_unknowns: vec![
                Unknown {
                    index: 12,
                    dependencies: Some(vec![]),
                },
                Unknown {
                    index: 13,
                    dependencies: Some(vec![6]),
                },
                Unknown {
                    index: 14,
                    dependencies: Some(vec![11, 1]),
                },
            ],
        },
        ..Default::default()
    }
    .with_guid()
}

fn variables(root: &Node) -> &[Node] {
    &root.child("ModelVariables").children
}

/// The start values of an FMI 3.0 variable, split.
fn starts(n: &Node) -> Vec<&str> {
    n.attr("start")
        .map(|s| s.split(' ').collect())
        .unwrap_or_default()
}

/// The array length (0 for a scalar).
fn dimension(n: &Node) -> usize {
    match n.children.as_slice() {
        [] => 0,
        [d] => {
            assert_eq!(d.name, "Dimension");
            assert_eq!(d.keys(), ["start"]);
            d.attr("start").unwrap().parse().unwrap()
        }
        c => panic!("{}: unexpected children {c:?}", n.name),
    }
}

/// Every FMI 2.0 scalar of `md` is found in the FMI 3.0 XML, as a scalar of
/// the same name and value reference or as element k of the array `base`
/// (whose value reference is that of `base[1]`), with the same type,
/// causality and exactly the same start value.
fn check_round_trip(md: &ModelDescription) {
    let xml = to_xml3(md);
    let root = parse(&xml);
    let vars = variables(&root);
    let time = &vars[0];
    assert_eq!(time.name, "Float64");
    assert_eq!(time.attr("name"), Some(TIME_NAME));
    assert_eq!(time.attr("causality"), Some("independent"));
    assert_eq!(time.attr("variability"), Some("continuous"));
    assert_eq!(time.attr("description"), Some(TIME_DESCRIPTION));
    assert_eq!(time.attr("start"), None);
    // fixed, and above every declared value reference
    assert_eq!(time.attr("valueReference"), Some("1000000"));
    assert!(md.variables.iter().all(|v| v.value_reference < 1_000_000));

    let mut vrs = HashSet::new();
    let mut names = HashSet::new();
    for n in vars {
        assert!(vrs.insert(n.attr("valueReference").unwrap()), "VR twice");
        assert!(names.insert(n.attr("name").unwrap()), "name twice");
    }
    let mut seen = HashSet::new();
    for v in &md.variables {
        let (name, k) = match v.name.strip_suffix(']').and_then(|s| s.rsplit_once('[')) {
            Some((base, k)) => (base.to_string(), k.parse::<usize>().unwrap()),
            None => (v.name.clone(), 0),
        };
        let n = vars
            .iter()
            .find(|n| n.attr("name") == Some(&name))
            .unwrap_or_else(|| panic!("{} has no FMI 3.0 variable {name}", v.name));
        assert!(seen.insert((name.clone(), k)), "{} mapped twice", v.name);
        let tag = match v.var_type {
            VarType::Real { .. } => "Float64",
            VarType::Integer { .. } => "Int32",
            VarType::Enumeration { .. } => "Enumeration",
            VarType::Boolean { .. } => "Boolean",
        };
        assert_eq!(n.name, tag, "{}", v.name);
        assert_eq!(
            n.attr("causality"),
            Some(model_description::writer::causality_str(v.causality))
        );
        let first_vr = if k <= 1 {
            v.value_reference
        } else {
            md.variable_by_name(&format!("{name}[1]"))
                .unwrap()
                .value_reference
        };
        assert_eq!(n.attr("valueReference"), Some(&*first_vr.to_string()));
        let dim = dimension(n);
        let s = starts(n);
        if k == 0 {
            assert_eq!(dim, 0, "{} is a scalar", v.name);
        } else {
            assert!(k <= dim, "{}: element {k} of {dim}", v.name);
        }
        let own = s.get(k.saturating_sub(1)).copied();
        match v.var_type {
            VarType::Real { start, .. } => {
                assert_eq!(
                    own.map(|x| x.parse::<f64>().unwrap().to_bits()),
                    start.map(f64::to_bits)
                )
            }
            VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => {
                assert_eq!(own.map(|x| x.parse::<i32>().unwrap()), start)
            }
            VarType::Boolean { start } => {
                assert_eq!(own.map(|x| x.parse::<bool>().unwrap()), start)
            }
        }
    }
    // nothing else but time
    let elements: usize = vars[1..].iter().map(|n| dimension(n).max(1)).sum();
    assert_eq!(elements, md.variables.len());
}

/// `(element, valueReference, dependencies)` of every ModelStructure entry.
fn structure_entries(root: &Node) -> Vec<(&str, &str, Option<&str>)> {
    let ms = root.child("ModelStructure");
    ms.children
        .iter()
        .map(|u| {
            let vr = u.attr("valueReference").unwrap();
            (u.name.as_str(), vr, u.attr("dependencies"))
        })
        .collect()
}

#[test]
fn root_co_simulation_and_child_order() {
    let md = sample();
    let root = parse_document(&to_xml3(&md));
    assert_eq!(
        root.keys(),
        [
            "fmiVersion",
            "modelName",
            "instantiationToken",
            "description",
            "author",
            "version",
            "generationTool",
            "variableNamingConvention"
        ]
    );
    assert_eq!(root.attr("fmiVersion"), Some("3.0"));
    assert_eq!(
        root.attr("instantiationToken"),
        Some(instantiation_token(&md).as_str())
    );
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
    let cs = root.child("CoSimulation");
    assert_eq!(
        cs.keys(),
        [
            "modelIdentifier",
            "canGetAndSetFMUState",
            "canSerializeFMUState",
            "providesPerElementDependencies",
            "canHandleVariableCommunicationStepSize",
            "hasEventMode"
        ]
    );
    assert_eq!(cs.attr("providesPerElementDependencies"), Some("true"));
    assert_eq!(cs.attr("hasEventMode"), Some("false"));
    // units as in FMI 2.0
    let units = root.child("UnitDefinitions");
    let rad = &units.children[0];
    assert_eq!(rad.child_names(), ["BaseUnit", "DisplayUnit"]);
    assert_eq!(
        rad.child("DisplayUnit").attr("factor"),
        Some("57.29577951308232")
    );
    assert_eq!(
        root.child("DefaultExperiment").keys(),
        ["startTime", "stopTime", "stepSize"]
    );
}

#[test]
fn sample_round_trips() {
    let md = sample();
    check_round_trip(&md);
    let root = parse(&to_xml3(&md));
    let vars = variables(&root);
    let angle = &vars[1];
    assert_eq!(angle.attr("name"), Some("arm.q"));
    assert_eq!(dimension(angle), 1, "a run of one scalar is still an array");
    assert_eq!(
        angle.keys(),
        [
            "name",
            "valueReference",
            "description",
            "causality",
            "variability",
            "initial",
            "unit",
            "displayUnit",
            "min",
            "max",
            "start"
        ]
    );
    assert_eq!(
        angle.attr("description"),
        Some("Joint angle <input> & \"quoted\"")
    );
    let n = vars.iter().find(|v| v.attr("name") == Some("n")).unwrap();
    assert_eq!(n.name, "Int32");
    assert_eq!(n.attr("min"), Some("1"));
    assert_eq!(n.attr("max"), Some("10"));
    let tip = vars
        .iter()
        .find(|v| v.attr("name") == Some("arm.tip.x"))
        .unwrap();
    assert_eq!(tip.attr("start"), None);
    assert_eq!(tip.attr("initial"), Some("calculated"));

    assert_eq!(
        structure_entries(&root),
        [
            ("Output", "6", Some("0 1")),
            ("Output", "7", Some("")),
            ("Output", "8", None),
            ("InitialUnknown", "6", Some("0 1 2")),
            ("InitialUnknown", "7", Some("")),
        ]
    );
}

#[test]
fn arrays_round_trip_with_exact_starts_and_dependencies() {
    let md = with_arrays();
    check_round_trip(&md);
    let root = parse(&to_xml3(&md));
    let vars = variables(&root);
    let names: Vec<(&str, &str, usize)> = vars
        .iter()
        .map(|n| (n.name.as_str(), n.attr("name").unwrap(), dimension(n)))
        .collect();
    assert_eq!(
        names,
        [
            ("Float64", "time", 0),
            ("Float64", "q", 4),
            ("Float64", "x", 0),
            ("Int32", "n", 2),
            ("Boolean", "flag", 3),
            ("Enumeration", "mode", 0),
            ("Float64", "y", 2),
            ("Float64", "z", 0),
        ]
    );
    assert_eq!(vars[0].attr("valueReference"), Some("1000000"));
    assert_eq!(vars[1].attr("valueReference"), Some("10"));
    let q: Vec<f64> = starts(&vars[1])
        .iter()
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(q.len(), 4);
    for (a, b) in q.iter().zip(Q_STARTS) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
    assert_eq!(vars[2].attr("start"), Some("-0"));
    assert_eq!(vars[3].attr("start"), Some("4 -7"));
    assert_eq!(vars[4].attr("start"), Some("true false true"));
    let mode = &vars[5];
    assert_eq!(
        mode.keys(),
        [
            "name",
            "valueReference",
            "description",
            "causality",
            "variability",
            "declaredType",
            "initial",
            "start"
        ]
    );
    assert_eq!(mode.attr("declaredType"), Some("Mode"));
    let types = root.child("TypeDefinitions");
    assert_eq!(types.child_names(), ["EnumerationType"]);
    let t = &types.children[0];
    assert_eq!(t.keys(), ["name", "description"]);
    assert_eq!(t.child_names(), ["Item", "Item"]);
    assert_eq!(t.children[1].attr("description"), Some("switched on"));

    // Outputs: y (elements depend on q[2], x and on q[4], q[3]: q and x
    // once each, as value references), z on everything.
    assert_eq!(
        structure_entries(&root),
        [
            ("Output", "50", Some("10 3")),
            ("Output", "52", None),
            ("InitialUnknown", "50", Some("20")),
            ("InitialUnknown", "52", Some("10 40")),
        ]
    );
    // the per-element form the C layer reports
    let v3 = view(&md).unwrap();
    let y = v3.variable(50).unwrap();
    assert_eq!(
        v3.dependencies(y, &md.model_structure.outputs),
        Some(vec![(1, 0, 2), (1, 1, 0), (2, 0, 4), (2, 0, 3)])
    );
}

#[test]
fn token_follows_the_description() {
    let md = with_arrays();
    let token = instantiation_token(&md);
    assert_eq!(token.len(), 38);
    assert!(token.starts_with('{') && token.ends_with('}'));
    assert_eq!(
        token.split('-').map(str::len).collect::<Vec<_>>(),
        [9, 4, 4, 4, 13]
    );
    assert_eq!(to_xml3(&md), to_xml3(&md.clone()), "deterministic");
    assert_eq!(instantiation_token(&md), token, "pure");
    assert_ne!(token, md.guid, "not the FMI 2.0 GUID");
    // The FMI 2.0 GUID is not part of the FMI 3.0 file.
    let mut other_guid = md.clone();
    other_guid.guid = "{x}".into();
    assert_eq!(instantiation_token(&other_guid), token);

    let mut start = md.clone();
    if let VarType::Real { start: s, .. } = &mut start.variables[2].var_type {
        *s = Some(1e-299);
    }
    let mut deps = md.clone();
    deps.model_structure.outputs[0].dependencies = Some(vec![2]);
    let mut name = md.clone();
    name.model_name.push('!');
    let mut cs = md.clone();
    cs.co_simulation.can_serialize_fmu_state = true;
    for (what, changed) in [("start", start), ("deps", deps), ("name", name), ("cs", cs)] {
        let t = instantiation_token(&changed);
        assert_ne!(t, token, "{what}");
        assert!(to_xml3(&changed).contains(&format!("instantiationToken=\"{t}\"")));
    }
    assert_ne!(instantiation_token(&sample()), guid(&sample()));
}

#[test]
fn descriptions_without_an_fmi3_form_are_refused() {
    let mut md = with_arrays();
    if let VarType::Real { start, .. } = &mut md.variables[1].var_type {
        *start = None;
    }
    assert_eq!(
        try_to_xml3(&md),
        Err(Error3::PartialStart { name: "q".into() })
    );
    let mut md = with_arrays();
    md.variables[4].name = TIME_NAME.into();
    assert_eq!(try_to_xml3(&md), Err(Error3::TimeNameTaken));
    let mut md = with_arrays();
    md.variables[1].description = "different".into();
    let err = try_to_xml3(&md).unwrap_err();
    assert!(matches!(err, Error3::View(_)), "{err}");
    assert!(err.to_string().contains("q[2]"), "{err}");
}
