//! The plant's initial outputs in Initialization Mode: computed once, reused
//! until a value or the experiment is set, the same as a fresh instance's.

use super::*;

struct NoLog;

impl ModelLog for NoLog {
    fn warning(&mut self, _m: &str) {}
    fn event(&mut self, _m: &str) {}
    fn integrator(&mut self, _m: std::fmt::Arguments<'_>) {}
}

fn builds() -> u64 {
    INITIAL_BUILDS.with(|n| n.get())
}

/// Every output's value, as a read of `vr` in Initialization Mode gives it.
fn outputs(m: &mut Plant, vr: u32) -> (ModelResult, Vec<u64>) {
    let result = m.update_outputs(&[vr], &mut NoLog);
    let values = description()
        .variables
        .iter()
        .filter(|var| var.causality == Causality::Output)
        .map(|var| m.get_real(var.value_reference).to_bits())
        .collect();
    (result, values)
}

#[test]
fn initial_outputs_are_computed_once_per_change() {
    let v = *vrs();
    let mut m = Plant::new();
    m.setup_experiment(None, 0.0, None);
    let before = builds();
    let first = outputs(&mut m, v.q.first());
    // a parameter, an output, a parameter again: no rebuild
    let again = outputs(&mut m, v.robot.rod_e);
    let third = outputs(&mut m, v.ee_r.first());
    assert_eq!(builds() - before, 1, "one rebuild for three reads");
    assert!(first.0.is_ok());
    assert_eq!(first, again);
    assert_eq!(first, third);

    // a start value set between reads: the outputs of a fresh instance with it
    m.set_real(v.q_start.vrs()[1], 0.5).unwrap();
    let changed = outputs(&mut m, v.q.first());
    assert_eq!(builds() - before, 2);
    assert_ne!(changed.1, first.1);
    let mut fresh = Plant::new();
    fresh.setup_experiment(None, 0.0, None);
    fresh.set_real(v.q_start.vrs()[1], 0.5).unwrap();
    assert_eq!(outputs(&mut fresh, v.q.first()), changed);

    // the experiment's tolerance, an Integer and a Boolean set: computed again
    m.setup_experiment(Some(1e-6), 0.0, None);
    assert!(outputs(&mut m, v.q.first()).0.is_ok());
    m.set_integer(v.robot.rod_n, 10).unwrap();
    assert!(outputs(&mut m, v.q.first()).0.is_ok());
    m.set_boolean(v.zero_momentum, true).unwrap();
    assert!(outputs(&mut m, v.q.first()).0.is_ok());
    assert_eq!(builds() - before, 6);
}

#[test]
fn a_failed_initial_computation_warns_at_every_read() {
    let v = *vrs();
    let mut m = Plant::new();
    m.setup_experiment(None, 0.0, None);
    let good = outputs(&mut m, v.q.first());
    // a negative bending angle: no robot, the outputs keep their values
    m.set_real(v.q_start.vrs()[1], -0.5).unwrap();
    let before = builds();
    let bad = outputs(&mut m, v.q.first());
    let e = bad.0.clone().unwrap_err();
    assert_eq!(e.status, crate::fmi::ModelStatus::Warning);
    assert_eq!(
        e.message,
        "outputs not computed in initialization mode: parameter q_start[2] = -0.5 is a bending \
         angle theta and must be >= 0"
    );
    assert_eq!(bad.1, good.1);
    assert_eq!(outputs(&mut m, v.q.first()), bad);
    assert_eq!(builds() - before, 1);
    // the restored value: the first outputs again
    m.set_real(v.q_start.vrs()[1], 0.8).unwrap();
    assert_eq!(outputs(&mut m, v.q.first()), good);
}
