//! `<ModelStructure><InitialUnknowns>` of both FMUs against what the model
//! code computes in Initialization Mode: every output (and each continuous
//! state and state derivative of Model Exchange) is an initial unknown with
//! `dependencies`; changing any known (an input, or a parameter with
//! `initial="exact"`) changes only initial unknowns that list it; and the
//! plant's initial outputs other than `qdd` do not depend on `tau` or `d`
//! (so a master connecting the controller's `tau` sees no algebraic loop).

mod common;

use common::fmu_model::NoLog;
use model_description::{Causality, Initial, ModelDescription, VarType};
use spacerobot::fmi::FmuModel;
use spacerobot::fmus::{controller, plant};

/// The initial unknowns' values (the outputs and, for Model Exchange, the
/// continuous states and their derivatives), by 1-based index.
fn outputs(m: &mut dyn FmuModel, md: &ModelDescription) -> Vec<(usize, u64)> {
    let unknown = |i: usize| {
        md.model_structure
            .initial_unknowns
            .iter()
            .any(|u| u.index == i + 1)
    };
    // in Initialization Mode the layer calls update_outputs before a get
    let reals: Vec<u32> = md
        .variables
        .iter()
        .enumerate()
        .filter(|(i, v)| unknown(*i) && matches!(v.var_type, VarType::Real { .. }))
        .map(|(_, v)| v.value_reference)
        .collect();
    m.update_outputs(&reals, &mut NoLog)
        .expect("valid parameters");
    md.variables
        .iter()
        .enumerate()
        .filter(|(i, _)| unknown(*i))
        .map(|(i, v)| {
            let bits = match v.var_type {
                VarType::Real { .. } => m.get_real(v.value_reference).to_bits(),
                VarType::Integer { .. } | VarType::Enumeration { .. } => {
                    m.get_integer(v.value_reference) as u64
                }
                VarType::Boolean { .. } => m.get_boolean(v.value_reference) as u64,
            };
            (i + 1, bits)
        })
        .collect()
}

/// The controller's Enumeration parameters whose other item is a combination
/// it refuses with the other parameters at their defaults (`plan.coords =
/// bending` or `tau.coords = bending` need `ctrl.coords = bending`): they are
/// perturbed together with `ctrl.coords`.
const WITH_CTRL_COORDS: [&str; 2] = ["plan.coords", "tau.coords"];

/// Sets known `k` to a nearby value that keeps the parameters valid.
fn perturb(m: &mut dyn FmuModel, k: &model_description::ScalarVariable) {
    let has_ctrl_coords = m.description().variable_by_name("ctrl.coords").is_some();
    if has_ctrl_coords && WITH_CTRL_COORDS.contains(&k.name.as_str()) {
        m.set_by_name("ctrl.coords", 2.0).unwrap();
    }
    let vr = k.value_reference;
    match k.var_type {
        VarType::Real { start, .. } => {
            let x = start.unwrap_or(0.0);
            m.set_real(vr, x * (1.0 + 1e-3) + 1e-3).unwrap();
        }
        VarType::Integer { start, max, .. } | VarType::Enumeration { start, max, .. } => {
            let x = start.unwrap_or(0);
            let y = if max.is_some_and(|mx| x >= mx) {
                x - 1
            } else {
                x + 1
            };
            m.set_integer(vr, y).unwrap();
        }
        VarType::Boolean { start } => m.set_boolean(vr, !start.unwrap_or(false)).unwrap(),
    }
}

fn check(md: &ModelDescription, new: fn() -> Box<dyn FmuModel>) {
    let ms = &md.model_structure;
    let n_out = md
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    // every output, and each continuous state and its derivative
    let n_states = 2 * ms.derivatives.len();
    assert_eq!(
        ms.initial_unknowns.len(),
        n_out + n_states,
        "{}",
        md.model_name
    );
    let deps = |index: usize| -> &Vec<usize> {
        ms.initial_unknowns
            .iter()
            .find(|u| u.index == index)
            .and_then(|u| u.dependencies.as_ref())
            .unwrap_or_else(|| panic!("{}: index {index} without dependencies", md.model_name))
    };
    let mut base = new();
    base.setup_experiment(None, 0.0, None);
    let before = outputs(base.as_mut(), md);
    let mut changed_any = 0;
    for (ki, k) in md.variables.iter().enumerate() {
        let known = k.causality == Causality::Input
            || (k.causality == Causality::Parameter && k.initial == Some(Initial::Exact));
        if !known {
            continue;
        }
        let mut m = new();
        m.setup_experiment(None, 0.0, None);
        perturb(m.as_mut(), k);
        let after = outputs(m.as_mut(), md);
        for ((index, a), (_, b)) in before.iter().zip(&after) {
            if a != b {
                changed_any += 1;
                assert!(
                    deps(*index).contains(&(ki + 1)),
                    "{}: initial {} changes with {} but does not list it",
                    md.model_name,
                    md.variables[index - 1].name,
                    k.name
                );
            }
        }
    }
    assert!(
        changed_any > 100,
        "{}: the perturbations changed too little ({changed_any})",
        md.model_name
    );
}

#[test]
fn plant_initial_unknowns_list_what_they_depend_on() {
    check(plant::description(), plant::instantiate);
}

#[test]
fn controller_initial_unknowns_list_what_they_depend_on() {
    check(controller::description(), controller::instantiate);
}

#[test]
fn plant_initial_outputs_other_than_qdd_do_not_depend_on_the_inputs() {
    let md = plant::description();
    let inputs: Vec<usize> = md
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(inputs.len(), 12);
    for u in &md.model_structure.initial_unknowns {
        let name = &md.variables[u.index - 1].name;
        let d = u.dependencies.as_ref().unwrap();
        let on_inputs = inputs.iter().filter(|i| d.contains(i)).count();
        // qdd, and the bending accelerations of Model Exchange (derivatives,
        // no outputs: no algebraic loop through a connection)
        if name.starts_with("qdd[") || name.starts_with("der(state.xd[") {
            assert_eq!(on_inputs, 12, "{name}");
        } else {
            assert_eq!(on_inputs, 0, "{name} depends on tau or d");
        }
    }
}

#[test]
fn controller_outputs_do_not_depend_on_the_contract_inputs() {
    let md = controller::description();
    let contract: Vec<usize> = md
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            // ctrl.delay acts from the second sample on only
            v.name.starts_with("contract.")
                || v.name == "ctrl.check_params"
                || v.name == "ctrl.delay"
        })
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(contract.len(), 7);
    for u in md
        .model_structure
        .initial_unknowns
        .iter()
        .chain(&md.model_structure.outputs)
    {
        let d = u.dependencies.as_ref().unwrap();
        assert!(
            contract.iter().all(|c| !d.contains(c)),
            "{}",
            md.variables[u.index - 1].name
        );
    }
}

/// The plant's Real outputs by value reference (after the layer's
/// refresh), for a Model Exchange plant at the states it was given.
fn real_outputs(m: &mut dyn FmuModel, md: &ModelDescription) -> Vec<(usize, f64)> {
    let reals: Vec<(usize, u32)> = md
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.causality == Causality::Output && matches!(v.var_type, VarType::Real { .. })
        })
        .map(|(i, v)| (i + 1, v.value_reference))
        .collect();
    let vrs: Vec<u32> = reals.iter().map(|r| r.1).collect();
    m.update_outputs(&vrs, &mut NoLog).expect("outputs");
    reals.iter().map(|&(i, vr)| (i, m.get_real(vr))).collect()
}

/// `<Outputs>` of the plant list exactly the continuous states and inputs
/// each output is computed from: at a moving state with a non-zero total
/// momentum (the base drifts and turns) and a base turned and moved off
/// the origin, perturbing any state or input
/// changes exactly the outputs that list it (beyond rounding: the momenta
/// `P`, `L` are the conserved start value and list nothing).
#[test]
fn plant_outputs_list_exactly_the_states_and_inputs_they_depend_on() {
    let md = plant::description();
    let ms = &md.model_structure;
    let start = |m: &mut dyn FmuModel| {
        m.setup_experiment(None, 0.0, None);
        m.set_by_name("zero_momentum", 0.0).unwrap();
        for (k, v) in [0.02, -0.01, 0.03].iter().enumerate() {
            m.set_by_name(&format!("base.v_start[{}]", k + 1), *v)
                .unwrap();
            m.set_by_name(&format!("base.w_start[{}]", k + 1), -2.0 * v)
                .unwrap();
        }
        for k in 1..=6 {
            m.set_by_name(&format!("qd_start[{k}]"), 0.05 * k as f64)
                .unwrap();
        }
        // a base turned about every axis and off the origin
        for (k, e) in [0.3, -0.2, 0.5].iter().enumerate() {
            m.set_by_name(&format!("base.euler_start[{}]", k + 1), *e)
                .unwrap();
            m.set_by_name(&format!("base.r_start[{}]", k + 1), -e)
                .unwrap();
        }
        m.exit_initialization_mode(&mut NoLog).unwrap();
    };
    let mut base = plant::instantiate();
    start(base.as_mut());
    let mut z = vec![0.0; base.continuous_states()];
    base.get_continuous_states(&mut z).unwrap();
    let before = real_outputs(base.as_mut(), md);
    let knowns: Vec<(usize, Option<usize>)> = ms
        .states
        .iter()
        .enumerate()
        .map(|(k, &i)| (i, Some(k)))
        .chain(
            md.variables
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == Causality::Input)
                .map(|(i, _)| (i + 1, None)),
        )
        .collect();
    let deps = |index: usize| -> &Vec<usize> {
        ms.outputs
            .iter()
            .find(|u| u.index == index)
            .and_then(|u| u.dependencies.as_ref())
            .unwrap()
    };
    let mut listed_unchanged = Vec::new();
    for (ki, state) in knowns {
        let mut m = plant::instantiate();
        start(m.as_mut());
        match state {
            Some(k) => {
                let mut x = z.clone();
                x[k] += 1e-3 * x[k].abs().max(0.1);
                m.set_continuous_states(&x).unwrap();
            }
            None => {
                let vr = md.variables[ki - 1].value_reference;
                let u = m.get_real(vr);
                m.set_real(vr, u + 1.0).unwrap();
            }
        }
        let after = real_outputs(m.as_mut(), md);
        for ((index, a), (_, b)) in before.iter().zip(&after) {
            let changed = (a - b).abs() > 1e-9 * a.abs().max(1.0);
            let name = &md.variables[index - 1].name;
            let known = &md.variables[ki - 1].name;
            let listed = deps(*index).contains(&ki);
            assert!(
                !changed || listed,
                "{name} changes with {known} but does not list it"
            );
            if listed && !changed {
                listed_unchanged.push(format!("{name} / {known}"));
            }
        }
    }
    assert!(
        listed_unchanged.is_empty(),
        "listed but unchanged: {listed_unchanged:?}"
    );
}
