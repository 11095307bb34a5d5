//! The parameter contract between the plant and the controller through the
//! `FmuModel` trait (below the C layer): the plant's `contract.*` outputs
//! wired by identical name to the controller's inputs, in Gauss-Seidel order
//! at 1 ms; a mismatch of any robot parameter is an error at the
//! controller's first step, naming the group; `ctrl.check_params = false`
//! lets a deliberate model-error study run; the fingerprint's stability.

mod common;

use common::fmu_model::NoLog;
use model_description::{Causality, ModelDescription};
use spacerobot::fmi::{FmuModel, ModelStatus};
use spacerobot::fmus::contract::{self, GROUPS};
use spacerobot::fmus::{controller, plant};

fn set(m: &mut dyn FmuModel, name: &str, v: f64) {
    m.set_by_name(name, v)
        .unwrap_or_else(|e| panic!("{name}: {}", e.message));
}

fn start(md: &ModelDescription, name: &str) -> f64 {
    md.variable_by_name(name).unwrap().start_as_f64().unwrap()
}

/// Every controller input with the plant output of the same name (the
/// wiring of the runners): (plant vr, controller vr, is Integer).
fn wires() -> Vec<(u32, u32, bool)> {
    let p = plant::description();
    controller::description()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|c| {
            let o = p
                .variable_by_name(&c.name)
                .expect("a plant output of the same name");
            assert_eq!(o.causality, Causality::Output, "{}", c.name);
            (o.value_reference, c.value_reference, c.is_integer())
        })
        .collect()
}

struct Loop {
    plant: Box<dyn FmuModel>,
    ctrl: Box<dyn FmuModel>,
    wires: Vec<(u32, u32, bool)>,
}

impl Loop {
    /// Both initialized (plant first, then the controller from the plant's outputs).
    fn new(plant_params: &[(&str, f64)], ctrl_params: &[(&str, f64)]) -> Self {
        let mut lp = Loop {
            plant: plant::instantiate(),
            ctrl: controller::instantiate(),
            wires: wires(),
        };
        lp.plant.setup_experiment(None, 0.0, Some(1.0));
        lp.ctrl.setup_experiment(None, 0.0, Some(1.0));
        for (k, v) in plant_params {
            set(lp.plant.as_mut(), k, *v);
        }
        for (k, v) in ctrl_params {
            set(lp.ctrl.as_mut(), k, *v);
        }
        lp.plant.exit_initialization_mode(&mut NoLog).unwrap();
        lp.exchange_measured();
        lp.ctrl.exit_initialization_mode(&mut NoLog).unwrap();
        lp
    }

    fn exchange_measured(&mut self) {
        for &(p, c, int) in &self.wires {
            if int {
                let x = self.plant.get_integer(p);
                self.ctrl.set_integer(c, x).unwrap();
            } else {
                let x = self.plant.get_real(p);
                self.ctrl.set_real(c, x).unwrap();
            }
        }
    }

    /// `n` Gauss-Seidel steps of 1 ms; the first failing call's (step, who, error).
    fn run(&mut self, n: usize) -> Result<(), (usize, &'static str, ModelStatus, String)> {
        let tau_c = controller::vrs().tau;
        let tau_p = plant::vrs().tau;
        let h = 1e-3;
        for k in 0..n {
            self.exchange_measured();
            for (c, p) in tau_c.vrs().into_iter().zip(tau_p.vrs()) {
                let u = self.ctrl.get_real(c);
                self.plant.set_real(p, u).unwrap();
            }
            let t = k as f64 * h;
            self.plant
                .do_step(t, h, &mut NoLog)
                .map_err(|e| (k, "plant", e.status, e.message))?;
            self.ctrl
                .do_step(t, h, &mut NoLog)
                .map_err(|e| (k, "controller", e.status, e.message))?;
        }
        Ok(())
    }
}

fn rod_e() -> f64 {
    start(plant::description(), "rod.E")
}

#[test]
fn equal_parameters_pass_and_the_contract_is_published() {
    let mut lp = Loop::new(&[], &[]);
    let v = plant::vrs();
    for vr in v.contract {
        assert_ne!(lp.plant.get_integer(vr), 0);
    }
    assert_eq!(
        lp.plant.get_integer(v.integrator),
        contract::INTEGRATOR_ACCURATE
    );
    lp.run(50).unwrap();
    // changed equally in both: still equal
    let e = rod_e() * 1.01;
    let mut lp = Loop::new(
        &[("rod.E", e), ("theta_reg", 2e-3)],
        &[("rod.E", e), ("theta_reg", 2e-3)],
    );
    lp.run(50).unwrap();
}

#[test]
fn rod_e_one_percent_off_is_an_error_at_the_first_step() {
    for e in [rod_e() * 1.01, rod_e() * 0.99] {
        rod_e_mismatch(e);
    }
}

fn rod_e_mismatch(e: f64) {
    let mut lp = Loop::new(&[("rod.E", e)], &[]);
    let (k, who, status, msg) = lp.run(200).unwrap_err();
    assert_eq!(
        (k, who, status),
        (0, "controller", ModelStatus::Error),
        "{msg}"
    );
    for want in [
        "contract.stiffness",
        "rod.E",
        "rod.Ixx",
        "equal in both FMUs",
        "ctrl.check_params = false",
    ] {
        assert!(msg.contains(want), "{want:?} not in {msg}");
    }
    assert!(!msg.contains("contract.geometry"), "{msg}");
    // the plant is still where it started: the loop has not diverged
    let q1 = lp.plant.get_real(plant::vrs().q.vrs()[1]);
    assert!((q1 - 0.8).abs() < 1e-3, "{q1}");
}

#[test]
fn check_params_false_lets_a_model_error_study_run() {
    let e = rod_e() * 1.001;
    let mut lp = Loop::new(&[("rod.E", e)], &[("ctrl.check_params", 0.0)]);
    lp.run(100).unwrap();
    // and without the check, 1 % off diverges (the case the check is for)
    // (measured: the plant discards the step at t = 46 ms)
    let mut lp = Loop::new(&[("rod.E", rod_e() * 0.99)], &[("ctrl.check_params", 0.0)]);
    let (k, who, status, msg) = lp.run(500).unwrap_err();
    assert_eq!((who, status), ("plant", ModelStatus::Discard), "{msg}");
    assert!(k > 10, "{k}: {msg}");
}

/// Every scalar robot parameter changed in the plant alone is caught, as a
/// mismatch of its own group only.
#[test]
fn each_group_and_each_parameter_is_detected() {
    let md = plant::description();
    let mut seen = 0;
    for g in &GROUPS {
        for (name, _) in contract::members(md, g) {
            let x = start(md, &name);
            let discrete = matches!(
                md.variable_by_name(&name).unwrap().var_type,
                model_description::VarType::Enumeration { .. }
            );
            let changed = if name.ends_with(".n") || discrete {
                x + 1.0
            } else if x == 0.0 {
                1e-3
            } else {
                x * 1.001
            };
            let mut lp = Loop::new(&[(name.as_str(), changed)], &[]);
            let (k, who, status, msg) = lp.run(3).unwrap_err();
            assert_eq!(
                (k, who, status),
                (0, "controller", ModelStatus::Error),
                "{name}: {msg}"
            );
            assert!(msg.contains(g.name) && msg.contains(&name), "{name}: {msg}");
            for other in GROUPS.iter().filter(|o| o.name != g.name) {
                assert!(!msg.contains(other.name), "{name}: {msg}");
            }
            seen += 1;
        }
    }
    assert_eq!(seen, 23, "every robot parameter both FMUs have");
}

#[test]
fn euler_plant_needs_zoh_comp_off() {
    let mut lp = Loop::new(&[("solver", 1.0)], &[]);
    assert_eq!(
        lp.plant.get_integer(plant::vrs().integrator),
        contract::INTEGRATOR_EULER
    );
    let (k, who, _, msg) = lp.run(3).unwrap_err();
    assert_eq!((k, who), (0, "controller"));
    assert!(
        msg.contains("ctrl.zoh_comp = false") && msg.contains("contract.integrator = 1"),
        "{msg}"
    );
    let mut lp = Loop::new(&[("solver", 1.0)], &[("ctrl.zoh_comp", 0.0)]);
    lp.run(20).unwrap();
}

#[test]
fn unknown_integrator_class_is_an_error_and_zero_is_not_checked() {
    let mut c = controller::instantiate();
    c.setup_experiment(None, 0.0, None);
    c.exit_initialization_mode(&mut NoLog).unwrap();
    // nothing connected: every contract input 0, no check
    c.do_step(0.0, 1e-3, &mut NoLog).unwrap();
    c.set_integer(controller::vrs().integrator, 7).unwrap();
    let e = c.do_step(1e-3, 1e-3, &mut NoLog).unwrap_err();
    assert!(
        e.message.contains("contract.integrator = 7"),
        "{}",
        e.message
    );
}

/// Every bit of every group member's default value changes that group's
/// fingerprint (a sign flip of 0.0 is the same value and is skipped).
#[test]
fn fingerprint_changes_with_every_single_bit() {
    let md = plant::description();
    for g in &GROUPS {
        let members = contract::members(md, g);
        let vals: Vec<f64> = members.iter().map(|(n, _)| start(md, n)).collect();
        let base = contract::fingerprint(g.name, &vals);
        for i in 0..vals.len() {
            for bit in 0..64 {
                let mut v = vals.clone();
                v[i] = f64::from_bits(v[i].to_bits() ^ (1u64 << bit));
                if v[i] == 0.0 && vals[i] == 0.0 {
                    continue;
                }
                assert_ne!(
                    contract::fingerprint(g.name, &v),
                    base,
                    "{} bit {bit} of {}",
                    g.name,
                    members[i].0
                );
            }
        }
    }
}

/// Deterministic across builds and machines: FNV-1a's published vector
/// (FNV-1a 64 of "a" is 0xaf63dc4c8601ec8c, folded 0xaf63dc4c ^ 0x8601ec8c),
/// and the plant and the controller compute the same defaults.
#[test]
fn fingerprint_is_fnv1a_and_both_fmus_agree() {
    assert_eq!(contract::fingerprint("a", &[]), 0x2962_30c0);
    let p = plant::description();
    let c = controller::description();
    let pv = spacerobot::fmus::vars::Values::start(&p.variables);
    let cv = spacerobot::fmus::vars::Values::start(&c.variables);
    assert_eq!(
        contract::fingerprints(p, &pv),
        contract::fingerprints(c, &cv)
    );
    let mut lp = Loop::new(&[], &[]);
    let fp = contract::fingerprints(p, &pv);
    for (i, vr) in plant::vrs().contract.iter().enumerate() {
        assert_eq!(lp.plant.get_integer(*vr), fp[i]);
    }
}
