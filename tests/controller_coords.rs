//! `plan.coords` and `ctrl.coords` of the controller FMU (model code below
//! the C layer): the combinations refused at initialization, and the
//! outputs `x_d`, `xd_d` against `q_d`, `qd_d`; `tau_fb` (the feedback part
//! of `tau`) and `plan.sigma_min`.

mod common;

use common::fmu_model::NoLog;
use nalgebra::Vector6;
use spacerobot::fmi::FmuModel;
use spacerobot::fmus::controller;
use spacerobot::model::coords::{bending_from_paper, paper_jacobian};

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
        let r = m.exit_initialization_mode(&mut NoLog);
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
        m.exit_initialization_mode(&mut NoLog).unwrap();
        let h = 1e-3;
        for k in 0..200 {
            m.do_step(k as f64 * h, h, &mut NoLog).unwrap();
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

fn real(m: &mut dyn FmuModel, name: &str) -> f64 {
    m.get_real(
        controller::description()
            .variable_by_name(name)
            .unwrap()
            .value_reference,
    )
}

#[test]
fn tau_fb_is_the_feedback_part_and_sigma_min_the_damped_singular_value() {
    // measured inputs held at q = 0.8 at rest (no plant, taken as they are:
    // ctrl.delay = off). The robust term
    // k sat(s/phi) is feedback only: the change of tau between ctrl.k = 45
    // and ctrl.k = 0 is the change of tau_fb (the held-step correction off;
    // the phi-force scaling at theta = 0.8 is 1 + 2e-6). The Table 2 start is
    // near-singular: smallest singular value about 2.7e-3 < plan.eps = 0.01.
    let h = 1e-3;
    for (plan, ctrl) in [(1.0, 1.0), (2.0, 2.0), (1.0, 2.0)] {
        let run = |k: f64, u_max: f64| {
            let mut m = instance(plan, ctrl);
            m.set_by_name("ctrl.k", k).unwrap();
            m.set_by_name("ctrl.u_max", u_max).unwrap();
            m.set_by_name("ctrl.zoh_comp", 0.0).unwrap();
            // inputs as they are (no prediction from the held torque)
            m.set_by_name("ctrl.delay", 1.0).unwrap();
            m.exit_initialization_mode(&mut NoLog).unwrap();
            for i in 0..50 {
                m.do_step(i as f64 * h, h, &mut NoLog).unwrap();
            }
            let sigma = real(m.as_mut(), "plan.sigma_min");
            (vec6(m.as_mut(), "tau"), vec6(m.as_mut(), "tau_fb"), sigma)
        };
        let (tau_a, fb_a, sigma) = run(45.0, 0.0);
        let (tau_b, fb_b, _) = run(0.0, 0.0);
        let d_fb = fb_a - fb_b;
        assert!(d_fb.amax() > 1e-3, "{plan} {ctrl}: {d_fb}");
        assert!(
            ((tau_a - tau_b) - d_fb).amax() < 1e-5 * d_fb.amax(),
            "{plan} {ctrl}: {} vs {d_fb}",
            tau_a - tau_b
        );
        assert!(sigma > 1e-4 && sigma < 1e-2, "{plan} {ctrl}: {sigma}");
        // ctrl.u_max clamps tau, not tau_fb
        let u_max = 0.5 * fb_a.amax();
        let (tau_c, fb_c, _) = run(45.0, u_max);
        assert!(tau_c.amax() <= u_max, "{plan} {ctrl}: {tau_c}");
        assert!(fb_c.amax() > u_max, "{plan} {ctrl}: {fb_c}");
    }
    // plan.eps below the start's smallest singular value: no SVD, eps reported
    let mut m = instance(2.0, 2.0);
    m.set_by_name("plan.eps", 1e-3).unwrap();
    m.exit_initialization_mode(&mut NoLog).unwrap();
    m.do_step(0.0, h, &mut NoLog).unwrap();
    assert_eq!(real(m.as_mut(), "plan.sigma_min"), 1e-3);
    assert!(vec6(m.as_mut(), "xdd_d").iter().all(|v| v.is_finite()));
}

#[test]
fn tau_coords_bending_needs_the_bending_tracker() {
    for (ctrl, ok) in [(1.0, false), (2.0, true)] {
        let mut m = instance(1.0, ctrl);
        m.set_by_name("tau.coords", 2.0).unwrap();
        let r = m.exit_initialization_mode(&mut NoLog);
        assert_eq!(r.is_ok(), ok, "ctrl.coords {ctrl}");
        if let Err(e) = r {
            assert!(
                e.message.contains("tau.coords = bending")
                    && e.message.contains("ctrl.coords = paper"),
                "{}",
                e.message
            );
        }
    }
    // f_x sent as it is: with the same measured inputs and ctrl.delay = off,
    // tau under tau.coords = paper is (dx/dq)^T times tau under bending
    let h = 1e-3;
    let run = |tau_coords: f64| {
        let mut m = instance(2.0, 2.0);
        m.set_by_name("tau.coords", tau_coords).unwrap();
        m.set_by_name("ctrl.delay", 1.0).unwrap();
        m.exit_initialization_mode(&mut NoLog).unwrap();
        for k in 0..20 {
            m.do_step(k as f64 * h, h, &mut NoLog).unwrap();
        }
        (vec6(m.as_mut(), "tau"), vec6(m.as_mut(), "q"))
    };
    let (tau_q, q) = run(1.0);
    let (f_x, _) = run(2.0);
    let mapped = paper_jacobian(&q).transpose() * f_x;
    // the paper input's phi_comp factor at theta = 0.8 is 1 + 1.6e-6
    assert!(
        (tau_q - mapped).amax() < 1e-5 * tau_q.amax(),
        "{tau_q} vs {mapped}"
    );
}
