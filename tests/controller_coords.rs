//! `plan.coords` and `ctrl.coords` of the controller FMU (model code below
//! the C layer): the combinations refused at initialization, and the
//! outputs `x_d`, `xd_d` against `q_d`, `qd_d`.

use nalgebra::Vector6;
use spacerobot::fmi::{FmuModel, ModelLog};
use spacerobot::fmus::controller;
use spacerobot::model::coords::{bending_from_paper, paper_jacobian};

#[derive(Default)]
struct Log;
impl ModelLog for Log {
    fn warning(&mut self, _m: &str) {}
    fn event(&mut self, _m: &str) {}
}

fn vec6(m: &mut dyn FmuModel, name: &str) -> Vector6<f64> {
    Vector6::from_fn(|i, _| {
        let vr = controller::description()
            .variable_by_name(&format!("{name}[{}]", i + 1))
            .unwrap()
            .value_reference;
        m.get_real(vr)
    })
}

fn instance(plan: f64, ctrl: f64) -> Box<dyn FmuModel> {
    let mut m = controller::instantiate();
    m.set_by_name("plan.coords", plan).unwrap();
    m.set_by_name("ctrl.coords", ctrl).unwrap();
    m
}

#[test]
fn the_paper_tracker_with_the_bending_planner_is_refused() {
    // 1 paper, 2 bending
    for (plan, ctrl, ok) in [
        (1.0, 1.0, true),
        (2.0, 2.0, true),
        (1.0, 2.0, true),
        (2.0, 1.0, false),
    ] {
        let mut m = instance(plan, ctrl);
        let r = m.exit_initialization_mode(&mut Log);
        assert_eq!(r.is_ok(), ok, "plan.coords {plan}, ctrl.coords {ctrl}");
        if let Err(e) = r {
            assert!(
                e.message.contains("plan.coords = bending")
                    && e.message.contains("ctrl.coords = paper"),
                "{}",
                e.message
            );
        }
    }
    for bad in [0.0, 3.0] {
        let mut m = controller::instantiate();
        assert!(m.set_by_name("ctrl.coords", bad).is_err());
        assert!(m.set_by_name("plan.coords", bad).is_err());
    }
}

#[test]
fn x_d_and_xd_d_follow_q_d() {
    // the measured inputs at their start values (q = 0.8 at rest), 200 steps
    for (plan, ctrl) in [(1.0, 1.0), (2.0, 2.0), (1.0, 2.0)] {
        let mut m = instance(plan, ctrl);
        m.exit_initialization_mode(&mut Log).unwrap();
        let h = 1e-3;
        for k in 0..200 {
            m.do_step(k as f64 * h, h, &mut Log).unwrap();
            let q_d = vec6(m.as_mut(), "q_d");
            let qd_d = vec6(m.as_mut(), "qd_d");
            let x_d = vec6(m.as_mut(), "x_d");
            let xd_d = vec6(m.as_mut(), "xd_d");
            assert!(
                (bending_from_paper(&q_d) - x_d).amax() < 1e-12,
                "{plan} {ctrl} step {k}"
            );
            assert!(
                (paper_jacobian(&q_d) * qd_d - xd_d).amax() < 1e-12,
                "{plan} {ctrl} step {k}"
            );
            assert!(vec6(m.as_mut(), "tau").iter().all(|v| v.is_finite()));
        }
        assert!(vec6(m.as_mut(), "xd_d").amax() > 0.0);
    }
}
