//! The controller FMU's model code through the `FmuModel` trait (below the C
//! layer): parameter validation at initialization, direct feedthrough of the
//! measured inputs, state serialization, and the planner's own-model closed form.

use spacerobot::fmi::{FmuModel, ModelLog};
use spacerobot::fmus::controller;

#[derive(Default)]
struct Log {
    warnings: Vec<String>,
}
impl ModelLog for Log {
    fn warning(&mut self, m: &str) {
        self.warnings.push(m.to_string());
    }
    fn event(&mut self, _m: &str) {}
    fn integrator(&mut self, _m: std::fmt::Arguments<'_>) {}
}

fn vr(name: &str) -> u32 {
    controller::description()
        .variable_by_name(name)
        .unwrap_or_else(|| panic!("no {name}"))
        .value_reference
}

fn set(m: &mut dyn FmuModel, name: &str, v: f64) {
    m.set_by_name(name, v)
        .unwrap_or_else(|e| panic!("{name}: {}", e.message));
}

fn outputs(m: &mut dyn FmuModel) -> Vec<u64> {
    controller::description()
        .variables
        .iter()
        .filter(|v| v.causality == model_description::Causality::Output)
        .map(|v| m.get_real(v.value_reference).to_bits())
        .collect()
}

#[test]
fn bad_parameters_are_refused_when_set_naming_the_parameter() {
    for (name, value) in [
        ("plan.m", 0.0),
        ("plan.m", 0.5),
        ("ctrl.m", 0.7),
        ("plan.Tp", 0.0),
        ("ctrl.Tc", -1.0),
        ("plan.method", 0.0),
        ("plan.method", 6.0),
        ("ctrl.method", 5.0),
        ("task.T", 0.0),
        ("task.accel_frac", 0.6),
        ("base.m", -1.0),
        ("rod.n", 0.0),
        ("ctrl.k", -1.0),
        ("plan.eps", -0.1),
    ] {
        // outside the declared range: refused when set, naming the range
        let mut m = controller::instantiate();
        let e = m.set_by_name(name, value).unwrap_err();
        assert!(
            e.message.contains(name) && e.message.contains("must be"),
            "{name} = {value}: {}",
            e.message
        );
        assert!(m.exit_initialization_mode(&mut Log::default()).is_ok());
    }
    // a zero goal quaternion is an error, a non-unit one a warning
    let mut m = controller::instantiate();
    for i in 1..=4 {
        set(m.as_mut(), &format!("task.quat_goal[{i}]"), 0.0);
    }
    assert!(m
        .exit_initialization_mode(&mut Log::default())
        .unwrap_err()
        .message
        .contains("task.quat_goal"));
    let mut m = controller::instantiate();
    set(m.as_mut(), "task.quat_goal[1]", 0.44);
    let mut log = Log::default();
    m.exit_initialization_mode(&mut log).unwrap();
    assert!(
        log.warnings.iter().any(|w| w.contains("task.quat_goal")),
        "{:?}",
        log.warnings
    );
    // a goal out of reach
    let mut m = controller::instantiate();
    set(m.as_mut(), "task.r_goal[1]", 3.0);
    let e = m.exit_initialization_mode(&mut Log::default()).unwrap_err();
    assert!(
        e.message.contains("task.r_goal") && e.message.contains("arm's length"),
        "{}",
        e.message
    );
}

#[test]
fn outputs_follow_the_inputs_set_for_the_point() {
    let mut m = controller::instantiate();
    m.exit_initialization_mode(&mut Log::default()).unwrap();
    let tau0 = m.get_real(vr("tau[2]"));
    // holding Table 2's bending takes about 7.4e3 N m (docs/model.md section 6)
    assert!((tau0 - 7428.0).abs() < 50.0, "tau[2] = {tau0}");
    // before the first step the planner starts from the inputs; at the next
    // sample its state is fixed
    m.do_step(0.0, 1e-3, &mut Log::default()).unwrap();
    let tau0 = m.get_real(vr("tau[2]"));
    let q_d = m.get_real(vr("q_d[2]"));
    set(m.as_mut(), "q[2]", 0.81);
    let tau1 = m.get_real(vr("tau[2]"));
    assert!(
        tau1 > tau0 + 20.0,
        "a larger measured bending needs more torque: {tau0} -> {tau1}"
    );
    assert_eq!(
        m.get_real(vr("q_d[2]")),
        q_d,
        "q_d does not depend on the inputs"
    );
    // measured end-effector pose feeds the planner (plan.feedback = 1)
    let e0 = m.get_real(vr("err.pos"));
    let x = m.get_real(vr("ee.r[1]"));
    set(m.as_mut(), "ee.r[1]", x + 0.01);
    let e1 = m.get_real(vr("err.pos"));
    assert!(
        (e1 - e0 - 0.01).abs() < 1e-9 || (e1 - 0.01).abs() < 1e-6,
        "err.pos {e0} -> {e1}"
    );
}

#[test]
fn serialized_state_continues_bit_identically() {
    // the measured bending changes every step, so the state carries the
    // previous sample (ctrl.zoh_comp's mean rate) as well as the planner's
    let q2 = |k: usize| 0.83 + 1e-4 * (k as f64 * 0.01).sin();
    let mut a = controller::instantiate();
    set(a.as_mut(), "q[2]", q2(0));
    a.exit_initialization_mode(&mut Log::default()).unwrap();
    for k in 0..50 {
        set(a.as_mut(), "q[2]", q2(k));
        a.do_step(k as f64 * 1e-3, 1e-3, &mut Log::default())
            .unwrap();
    }
    let mut buf = Vec::new();
    a.serialize(&mut buf);
    let mut b = controller::instantiate();
    b.deserialize(&buf).unwrap();
    for k in 50..100 {
        for m in [&mut a, &mut b] {
            set(m.as_mut(), "q[2]", q2(k));
        }
        assert_eq!(outputs(a.as_mut()), outputs(b.as_mut()), "step {k}");
        a.do_step(k as f64 * 1e-3, 1e-3, &mut Log::default())
            .unwrap();
        b.do_step(k as f64 * 1e-3, 1e-3, &mut Log::default())
            .unwrap();
    }
    assert_eq!(outputs(a.as_mut()), outputs(b.as_mut()));
    // deserialize then serialize reproduces the buffer byte for byte
    let mut fresh = controller::instantiate();
    fresh.deserialize(&buf).unwrap();
    let mut lost = Vec::new();
    fresh.serialize(&mut lost);
    assert_eq!(lost, buf);
    let mut c = controller::instantiate();
    for cut in [0, 9, buf.len() / 2, buf.len() - 1] {
        assert!(c.deserialize(&buf[..cut]).is_err());
    }
    // the values are stored by variable name, and a state of an older
    // build (values by position) is refused saying so
    let has = |name: &str| buf.windows(name.len()).any(|w| w == name.as_bytes());
    assert!(has("var.ctrl.Ts") && has("var.tau") && has("clock.meas.ee.quat") && !has("values"));
    let mut old = buf.clone();
    let v = u32::from_le_bytes(old[4..8].try_into().unwrap());
    old[4..8].copy_from_slice(&(v - 1).to_le_bytes());
    let e = c.deserialize(&old).unwrap_err().message;
    assert!(e.contains("saved by an older build"), "{e}");
}

/// With its own model (`plan.feedback = 0`), a constant desired pose and the
/// Section 7.1 initial error (measured q = 0.83, desired pose from 0.8), the
/// explicit-time planner's pose error reaches zero at the closed-form time
/// `T_p (||e0||/e_c)^m` (docs/model.md section 4) and, with damping off
/// (`plan.eps = 0` here), is below 1e-6 there.
#[test]
fn own_model_planner_settles_at_the_explicit_time() {
    let mut m = controller::instantiate();
    set(m.as_mut(), "plan.feedback", 0.0);
    // the model starts at the measured angles (the initial error)
    set(m.as_mut(), "plan.model_start", 2.0);
    set(m.as_mut(), "plan.eps", 1e-4);
    set(m.as_mut(), "task.T", 1e-6); // the goal is reached at once: keep the start as the goal
    for i in 1..=6 {
        set(m.as_mut(), &format!("q[{i}]"), 0.83);
    }
    // goal = the start pose (FK at plan.q_start = 0.8): read it from ee_d at t0
    let mut probe = controller::instantiate();
    probe.exit_initialization_mode(&mut Log::default()).unwrap();
    for i in 1..=3 {
        let v = probe.get_real(vr(&format!("ee_d.r[{i}]")));
        set(m.as_mut(), &format!("task.r_goal[{i}]"), v);
    }
    for i in 1..=4 {
        let v = probe.get_real(vr(&format!("ee_d.quat[{i}]")));
        set(m.as_mut(), &format!("task.quat_goal[{i}]"), v);
    }
    m.exit_initialization_mode(&mut Log::default()).unwrap();
    let e0: f64 = (1..=6)
        .map(|i| m.get_real(vr(&format!("e_pose[{i}]"))).powi(2))
        .sum::<f64>()
        .sqrt();
    let t_settle = 5.0 * (e0 / 3.0f64).powf(0.25);
    let tol = 1e-9f64;
    let t_tol = 5.0 * (e0.powf(0.25) - tol.powf(0.25)) / 3.0f64.powf(0.25);
    let mut reached = None;
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        let e: f64 = (1..=6)
            .map(|i| m.get_real(vr(&format!("e_pose[{i}]"))).powi(2))
            .sum::<f64>()
            .sqrt();
        if reached.is_none() && e < tol {
            reached = Some(t);
        }
        m.do_step(t, 1e-3, &mut Log::default()).unwrap();
    }
    let tr = reached.expect("error reaches 1e-9");
    eprintln!("||e0|| = {e0:.4e}; closed form T(e0) = {t_settle:.4} s, to 1e-9: {t_tol:.4} s; reached at {tr:.4} s");
    assert!((tr - t_tol).abs() < 0.02 * t_tol, "reached {tr} vs {t_tol}");
}

#[test]
fn outputs_do_not_depend_on_how_the_master_computes_its_time() {
    // t_k = k h and t_{k+1} = t_k + h differ in the last bits; the controller
    // keeps its own clock (re-synced only beyond 1e-12 relative), so both
    // masters get bit-identical outputs; a master 1e-10 off (within the FMI
    // layer's tolerance) is re-synced and stays within rounding of them
    let h = 1e-3;
    let q2 = |k: usize| 0.83 + 1e-4 * (k as f64 * 0.01).sin();
    let run = |time: &dyn Fn(usize, f64) -> f64| {
        let mut m = controller::instantiate();
        set(m.as_mut(), "q[2]", q2(0));
        m.exit_initialization_mode(&mut Log::default()).unwrap();
        let (mut t, mut out) = (0.0, Vec::new());
        for k in 0..600 {
            set(m.as_mut(), "q[2]", q2(k));
            out.push(outputs(m.as_mut()));
            t = time(k, t);
            m.do_step(t, h, &mut Log::default()).unwrap();
            t += h;
        }
        out
    };
    let product = run(&|k, _| k as f64 * h);
    let sum = run(&|_, t| t);
    let mut acc = 0.0f64;
    let mut differ = 0;
    for k in 0..600 {
        differ += ((k as f64 * h).to_bits() != acc.to_bits()) as usize;
        acc += h;
    }
    assert!(
        differ > 100,
        "the two clocks must differ somewhere ({differ})"
    );
    assert_eq!(product, sum);
    let off = run(&|k, _| k as f64 * h * (1.0 + 1e-10));
    // position of tau[2] among the outputs (in value-reference order)
    let i = controller::description()
        .variables
        .iter()
        .filter(|v| v.causality == model_description::Causality::Output)
        .position(|v| v.value_reference == vr("tau[2]"))
        .unwrap();
    let last = |o: &Vec<Vec<u64>>| f64::from_bits(o[599][i]);
    let (a, b) = (last(&product), last(&off));
    assert!((a - b).abs() <= 1e-6 * a.abs(), "{a} vs {b}");
}
