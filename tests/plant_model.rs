//! The plant FMU's model code through the `FmuModel` trait (below the C
//! layer): initial outputs, momentum and centre of mass under torque, state
//! serialization, divergence detection, parameter validation.

mod common;

use common::fmu_model::NoLog;
use spacerobot::fmi::{FmuModel, ModelLog, ModelStatus};
use spacerobot::fmus::plant;

fn get(m: &mut dyn FmuModel, name: &str) -> f64 {
    let vr = plant::description()
        .variable_by_name(name)
        .unwrap_or_else(|| panic!("no {name}"))
        .value_reference;
    m.get_real(vr)
}

fn set(m: &mut dyn FmuModel, name: &str, v: f64) {
    m.set_by_name(name, v)
        .unwrap_or_else(|e| panic!("{name}: {}", e.message));
}

fn vec(m: &mut dyn FmuModel, name: &str, n: usize) -> Vec<f64> {
    (1..=n).map(|i| get(m, &format!("{name}[{i}]"))).collect()
}

#[test]
fn initial_outputs_reproduce_model_notes_check() {
    let mut m = plant::instantiate();
    m.setup_experiment(None, 0.0, None);
    m.exit_initialization_mode(&mut NoLog).unwrap();
    let ee = vec(m.as_mut(), "ee.r", 3);
    let quat = vec(m.as_mut(), "ee.quat", 4);
    for (a, b) in ee.iter().zip([1.031, 0.701, 0.880]) {
        assert!((a - b).abs() < 1e-3, "ee.r = {ee:?}");
    }
    for (a, b) in quat.iter().zip([0.362, -0.669, 0.649, 0.0]) {
        assert!((a - b).abs() < 1e-3, "ee.quat = {quat:?}");
    }
    assert_eq!(vec(m.as_mut(), "q", 6), vec![0.8; 6]);
    // at rest under the default tau (the holding torque of this pose): no acceleration
    let qdd = vec(m.as_mut(), "qdd", 6);
    assert!(qdd.iter().all(|a| a.abs() < 1e-6), "held at rest: {qdd:?}");
    // holding nothing: qdd is the stiffness pulling back
    for k in 1..=6 {
        set(m.as_mut(), &format!("tau[{k}]"), 0.0);
    }
    let qdd = vec(m.as_mut(), "qdd", 6);
    assert!(
        qdd[1] < -1.0,
        "theta1 accelerates towards straight: {qdd:?}"
    );
    // torque input changes qdd at once (direct feedthrough)
    let k = 1.05e11 * 3.98e-8 / 0.45;
    for i in 0..3 {
        set(m.as_mut(), &format!("tau[{}]", 2 * i + 2), k * 0.8);
    }
    let qdd = vec(m.as_mut(), "qdd", 6);
    assert!(
        qdd.iter().all(|a| a.abs() < 1e-6),
        "holding torque gives qdd = 0: {qdd:?}"
    );
}

fn run(m: &mut dyn FmuModel, steps: usize, h: f64, torque: impl Fn(f64) -> [f64; 6]) -> (f64, f64) {
    let com0 = vec(m, "com", 3);
    let (mut pmax, mut cmax) = (0.0f64, 0.0f64);
    for i in 0..steps {
        let t = i as f64 * h;
        for (j, tj) in torque(t).iter().enumerate() {
            set(m, &format!("tau[{}]", j + 1), *tj);
        }
        m.do_step(t, h, &mut NoLog).unwrap();
        let p = vec(m, "P", 3);
        let l = vec(m, "L", 3);
        let com = vec(m, "com", 3);
        pmax = pmax.max(p.iter().chain(&l).fold(0.0, |a: f64, b| a.max(b.abs())));
        cmax = cmax.max(
            com.iter()
                .zip(&com0)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max),
        );
    }
    (pmax, cmax)
}

#[test]
fn momentum_stays_zero_and_com_fixed_under_torque() {
    let mut m = plant::instantiate();
    m.setup_experiment(None, 0.0, None);
    m.exit_initialization_mode(&mut NoLog).unwrap();
    let (p, c) = run(m.as_mut(), 2000, 1e-3, common::smooth_torques);
    eprintln!("plant, RK4 1 ms, 2 s: max |P|,|L| = {p:e}, com drift = {c:e} m");
    assert!(p < 1e-7 && c < 1e-8, "momentum {p:e}, com {c:e}");
}

#[test]
fn serialized_state_continues_bit_identically() {
    let mut a = plant::instantiate();
    a.setup_experiment(None, 0.0, None);
    set(a.as_mut(), "dist.amp", 20.0);
    a.exit_initialization_mode(&mut NoLog).unwrap();
    run(a.as_mut(), 100, 1e-3, common::smooth_torques);
    let mut buf = Vec::new();
    a.serialize(&mut buf);
    let mut b = plant::instantiate();
    b.deserialize(&buf).unwrap();
    let t0 = 0.1;
    for i in 0..50 {
        let t = t0 + i as f64 * 1e-3;
        for m in [&mut a, &mut b] {
            for (j, tj) in common::smooth_torques(t).iter().enumerate() {
                set(m.as_mut(), &format!("tau[{}]", j + 1), *tj);
            }
            m.do_step(t, 1e-3, &mut NoLog).unwrap();
        }
    }
    for vr in plant::description()
        .variables
        .iter()
        .map(|v| v.value_reference)
    {
        assert_eq!(
            a.get_real(vr).to_bits(),
            b.get_real(vr).to_bits(),
            "vr {vr}"
        );
    }
    // truncated buffers are errors and change nothing
    let mut c = plant::instantiate();
    for cut in [0, 7, buf.len() / 2, buf.len() - 1] {
        assert!(c.deserialize(&buf[..cut]).is_err());
    }
    // a state of another model-state version is refused, naming both
    let mut other = buf.clone();
    assert_eq!(&other[..4], b"FLDS");
    let v = u32::from_le_bytes(other[4..8].try_into().unwrap());
    other[4..8].copy_from_slice(&(v + 1).to_le_bytes());
    let e = c.deserialize(&other).unwrap_err().message;
    assert_eq!(
        e,
        format!(
            "the plant state is of version {}; this FMU reads version {v}",
            v + 1
        )
    );
    // one saved by an older build (values by position) is refused saying so
    other[4..8].copy_from_slice(&(v - 1).to_le_bytes());
    let e = c.deserialize(&other).unwrap_err().message;
    assert!(
        e.starts_with(&format!(
            "the plant state was saved by an older build of this FMU (state version {}",
            v - 1
        )) && e.contains("save the state again"),
        "{e}"
    );
    // a parameter outside its declared range is refused (the first 1e-3 in
    // the values is a parameter that must not be negative: theta_reg or h_max)
    let mut bad = plant::instantiate();
    bad.deserialize(&buf).unwrap();
    let mut w = Vec::new();
    bad.serialize(&mut w);
    let pos = w
        .windows(8)
        .position(|x| x == 1e-3f64.to_le_bytes())
        .expect("a 1e-3 parameter is in the state");
    w[pos..pos + 8].copy_from_slice(&(-1.0f64).to_le_bytes());
    let e = c.deserialize(&w).unwrap_err().message;
    assert!(e.contains("must be >"), "{e}");
}

/// Keeps the `logEvents` and `logIntegrator` lines.
#[derive(Default)]
struct Lines {
    events: Vec<String>,
    integrator: Vec<String>,
}
impl ModelLog for Lines {
    fn warning(&mut self, _m: &str) {}
    fn event(&mut self, m: &str) {
        self.events.push(m.to_string());
    }
    fn integrator(&mut self, m: std::fmt::Arguments<'_>) {
        self.integrator.push(m.to_string());
    }
}

/// The summary `terminate` sends (its one `logEvents` line).
fn summary(m: &mut dyn FmuModel) -> String {
    let mut log = Lines::default();
    m.terminate(&mut log);
    assert_eq!(log.events.len(), 1, "{:?}", log.events);
    assert!(log.integrator.is_empty());
    log.events.pop().unwrap()
}

/// The run's statistics are part of the FMU state: a plant restored from a
/// serialized state (or a copy) reports the run up to the saved point and
/// goes on counting from there; `fmi2Reset` and a new initialization start
/// from zero. Each communication step sends one `logIntegrator` line and no
/// `logEvents` line.
#[test]
fn the_run_summary_is_part_of_the_fmu_state() {
    let mut a = plant::instantiate();
    a.setup_experiment(None, 0.0, None);
    a.exit_initialization_mode(&mut NoLog).unwrap();
    assert_eq!(
        summary(a.as_mut()),
        "no communication step since the initialization at t = 0 s"
    );
    let step = |m: &mut dyn FmuModel, k: usize, log: &mut Lines| {
        let t = k as f64 * 1e-3;
        for (j, tj) in common::smooth_torques(t).iter().enumerate() {
            set(m, &format!("tau[{}]", j + 1), *tj);
        }
        m.do_step(t, 1e-3, log).unwrap();
    };
    let mut log = Lines::default();
    for k in 0..30 {
        step(a.as_mut(), k, &mut log);
    }
    assert!(log.events.is_empty(), "{:?}", log.events);
    assert_eq!(log.integrator.len(), 30);
    assert!(
        log.integrator[29].starts_with("at t = 0.029, h = 0.001: "),
        "{:?}",
        log.integrator[29]
    );
    let at30 = summary(a.as_mut());
    assert!(
        at30.starts_with("30 communication steps from t = 0 s to 0.03"),
        "{at30}"
    );

    let mut buf = Vec::new();
    a.serialize(&mut buf);
    let copy = a.clone_model();
    for k in 30..50 {
        step(a.as_mut(), k, &mut Lines::default());
    }
    let at50 = summary(a.as_mut());
    assert!(
        at50.starts_with("50 communication steps from t = 0 s to 0.05"),
        "{at50}"
    );
    let mut b = plant::instantiate();
    b.deserialize(&buf).unwrap();
    assert_eq!(summary(b.as_mut()), at30);
    for mut m in [b, copy] {
        assert_eq!(summary(m.as_mut()), at30);
        for k in 30..50 {
            step(m.as_mut(), k, &mut Lines::default());
        }
        assert_eq!(summary(m.as_mut()), at50);
    }
    // a restored state before the initialization has no run to summarize
    let fresh = plant::instantiate();
    let mut before = Vec::new();
    fresh.serialize(&mut before);
    a.deserialize(&before).unwrap();
    let mut log = Lines::default();
    a.terminate(&mut log);
    assert!(log.events.is_empty(), "{:?}", log.events);
    // a new run counts from zero
    a.reset();
    a.setup_experiment(None, 0.0, None);
    a.exit_initialization_mode(&mut NoLog).unwrap();
    step(a.as_mut(), 0, &mut Lines::default());
    assert!(
        summary(a.as_mut())
            .starts_with("1 communication step from t = 0 s to 0.001 s: 1 internal step ("),
        "after reset"
    );
}

#[test]
fn straight_start_simulates() {
    let mut m = plant::instantiate();
    for i in 1..=6 {
        set(m.as_mut(), &format!("q_start[{i}]"), 0.0);
    }
    // (at h_max = 1e-3 the momentum error of this run is 3.4e-7: the fast
    // bending modes are excited from rest; 0.5 ms resolves them)
    set(m.as_mut(), "h_max", 5e-4);
    m.exit_initialization_mode(&mut NoLog).unwrap();
    // a bending torque from straight, swing through straight
    // Bend the straight arm out with non-negative theta torques (a theta force
    // at theta = 0 has a discontinuous direction). No phi torque: near straight
    // it is amplified up to 1/(2 theta_reg) and spins the bending plane, a
    // motion that needs a finer step than 1 ms (momentum error 5e-5 at 1 ms,
    // 1.8e-7 at 0.125 ms with +-0.01 N m).
    let (p, _) = run(m.as_mut(), 1000, 1e-3, |t| {
        let r = 1.0 - t.cos();
        [0.0, 200.0 * r, 0.0, 100.0 * r, 0.0, 50.0 * r]
    });
    assert!(p < 1e-7, "{p:e}");
    let q = vec(m.as_mut(), "q", 6);
    assert!(q.iter().all(|v| v.is_finite()));
}

#[test]
fn divergence_is_an_error_and_keeps_the_state() {
    let mut m = plant::instantiate();
    set(m.as_mut(), "solver", 1.0);
    set(m.as_mut(), "h_max", 1e-2);
    m.exit_initialization_mode(&mut NoLog).unwrap();
    for i in 1..=6 {
        set(m.as_mut(), &format!("tau[{i}]"), 1e6);
    }
    let mut failed = None;
    for i in 0..1000 {
        let before: Vec<f64> = (0..20).map(|vr| m.get_real(vr)).collect();
        match m.do_step(i as f64 * 1e-2, 1e-2, &mut NoLog) {
            Ok(()) => {}
            Err(e) => {
                assert_eq!(e.status, ModelStatus::Discard);
                assert!(
                    e.message.contains("diverged") || e.message.contains("non-finite"),
                    "{}",
                    e.message
                );
                let after: Vec<f64> = (0..20).map(|vr| m.get_real(vr)).collect();
                assert_eq!(before, after, "a failed step keeps outputs");
                failed = Some(i);
                break;
            }
        }
        for vr in plant::description()
            .variables
            .iter()
            .map(|v| v.value_reference)
        {
            assert!(m.get_real(vr).is_finite());
        }
    }
    assert!(failed.is_some(), "Euler at 10 ms with 1e6 N m must blow up");
}

#[test]
fn bad_parameters_are_rejected_naming_the_parameter() {
    for (name, value, expect) in [
        ("base.m", -1.0, "base.m"),
        ("rod.n", 0.0, "rod.n"),
        ("disc.n", 101.0, "disc.n"),
        ("solver", 5.0, "solver"),
        ("h_max", 0.0, "h_max"),
        ("tol", 0.0, "tol"),
        ("q_start[2]", -0.1, "q_start[2]"),
        ("theta_reg", -1.0, "theta_reg"),
    ] {
        // refused when set (outside the declared range), else at initialization
        let mut m = plant::instantiate();
        let e = match m.set_by_name(name, value) {
            Err(e) => e,
            Ok(()) => m.exit_initialization_mode(&mut NoLog).unwrap_err(),
        };
        assert!(e.message.contains(expect), "{name}: {}", e.message);
    }
}

#[test]
fn a_huge_step_is_an_error_not_a_hang() {
    let mut m = plant::instantiate();
    m.exit_initialization_mode(&mut NoLog).unwrap();
    let e = m.do_step(0.0, 1e6, &mut NoLog).unwrap_err();
    assert!(e.message.contains("internal step limit"), "{}", e.message);
}
