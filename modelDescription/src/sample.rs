//! A small, self-consistent description used by tests and by
//! `fmu-build sample-xml` (a developer aid to check the writer against the
//! FMI 2.0 XSD). It covers Real/Integer/Boolean variables, units with a
//! display unit, log categories and outputs with and without dependencies.

use crate::{
    BaseUnit, Causality, CoSimulation, DefaultExperiment, DisplayUnit, Initial, LogCategory,
    ModelDescription, ModelStructure, ScalarVariable, Unit, Unknown, VarType, Variability,
};

/// Model identifier of [`sample`].
pub const SAMPLE_IDENTIFIER: &str = "WriterSample";

fn real(
    name: &str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    initial: Initial,
    unit: Option<&str>,
    start: Option<f64>,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: String::new(),
        causality,
        variability,
        initial: Some(initial),
        var_type: VarType::Real {
            unit: unit.map(Into::into),
            display_unit: None,
            start,
            min: None,
            max: None,
        },
    }
}

/// The sample description, GUID included.
pub fn sample() -> ModelDescription {
    use Causality::*;
    use Initial::*;
    use Variability::*;

    let mut angle = real(
        "arm.q[1]",
        0,
        Input,
        Continuous,
        Exact,
        Some("rad"),
        Some(0.0),
    );
    angle.description = "Joint angle <input> & \"quoted\"".into();
    if let VarType::Real {
        display_unit,
        min,
        max,
        ..
    } = &mut angle.var_type
    {
        *display_unit = Some("deg".into());
        *min = Some(-std::f64::consts::PI);
        *max = Some(std::f64::consts::PI);
    }
    let mut stiffness = real("E", 1, Parameter, Fixed, Exact, Some("Pa"), Some(1.05e11));
    stiffness.description = "Young's modulus".into();
    let gain = real("k_small", 2, Parameter, Tunable, Exact, None, Some(1e-8));
    let step = real("h", 3, Parameter, Fixed, Exact, Some("s"), Some(0.001));
    let count = ScalarVariable {
        name: "n".into(),
        value_reference: 4,
        description: "Number of segments".into(),
        causality: Parameter,
        variability: Fixed,
        initial: Some(Exact),
        var_type: VarType::Integer {
            start: Some(3),
            min: Some(1),
            max: Some(10),
        },
    };
    let enable = ScalarVariable {
        name: "enable".into(),
        value_reference: 5,
        description: String::new(),
        causality: Parameter,
        variability: Fixed,
        initial: Some(Exact),
        var_type: VarType::Boolean { start: Some(true) },
    };
    let mut out = real(
        "arm.tip.x",
        6,
        Output,
        Continuous,
        Calculated,
        Some("m"),
        None,
    );
    out.description = "Tip position".into();
    let steps = ScalarVariable {
        name: "steps".into(),
        value_reference: 7,
        description: "Steps taken".into(),
        causality: Output,
        variability: Discrete,
        initial: Some(Calculated),
        var_type: VarType::Integer {
            start: None,
            min: None,
            max: None,
        },
    };
    let ok = ScalarVariable {
        name: "ok".into(),
        value_reference: 8,
        description: String::new(),
        causality: Output,
        variability: Discrete,
        initial: Some(Exact),
        var_type: VarType::Boolean { start: Some(false) },
    };

    ModelDescription {
        model_name: "Writer sample".into(),
        guid: String::new(),
        description: "Sample description for the modelDescription.xml writer".into(),
        author: "spacerobot".into(),
        version: "0.1.0".into(),
        generation_tool: "fmu-build".into(),
        co_simulation: CoSimulation {
            model_identifier: SAMPLE_IDENTIFIER.into(),
            can_handle_variable_communication_step_size: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            ..Default::default()
        },
        model_exchange: None,
        units: vec![
            Unit {
                name: "rad".into(),
                base: BaseUnit {
                    rad: 1,
                    ..BaseUnit::ONE
                },
                display_units: vec![DisplayUnit {
                    name: "deg".into(),
                    factor: 180.0 / std::f64::consts::PI,
                    offset: 0.0,
                }],
            },
            Unit {
                name: "m".into(),
                base: BaseUnit {
                    m: 1,
                    ..BaseUnit::ONE
                },
                display_units: vec![],
            },
            Unit {
                name: "s".into(),
                base: BaseUnit {
                    s: 1,
                    ..BaseUnit::ONE
                },
                display_units: vec![],
            },
            Unit {
                name: "Pa".into(),
                base: BaseUnit {
                    kg: 1,
                    m: -1,
                    s: -2,
                    ..BaseUnit::ONE
                },
                display_units: vec![DisplayUnit {
                    name: "GPa".into(),
                    factor: 1e-9,
                    offset: 0.0,
                }],
            },
        ],
        type_definitions: vec![],
        log_categories: vec![
            LogCategory {
                name: "logEvents".into(),
                description: "Model events".into(),
            },
            LogCategory {
                name: "logStatusWarning".into(),
                description: "Warnings".into(),
            },
        ],
        default_experiment: Some(DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(10.0),
            tolerance: None,
            step_size: Some(0.001),
        }),
        variables: vec![angle, stiffness, gain, step, count, enable, out, steps, ok],
        model_structure: ModelStructure {
            outputs: vec![
                Unknown {
                    index: 7,
                    dependencies: Some(vec![1, 2]),
                },
                Unknown {
                    index: 8,
                    dependencies: Some(vec![]),
                },
                Unknown {
                    index: 9,
                    dependencies: None,
                },
            ],
            derivatives: vec![],
            states: vec![],
            initial_unknowns: vec![
                Unknown {
                    index: 7,
                    dependencies: Some(vec![1, 2, 3]),
                },
                Unknown {
                    index: 8,
                    dependencies: Some(vec![]),
                },
            ],
        },
    }
    .with_guid()
}
