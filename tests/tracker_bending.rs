//! The tracker in bending coordinates (`TrackerParams::coords`,
//! `Coords::Bending`; tracker module doc, "Tracking in bending
//! coordinates"), library-level loops with the plant (no FMI). Run with
//! `--nocapture` for the figures; `cargo run --release --example
//! bending_tracker` prints the side-by-side table.

mod common_control;

use common_control::*;
use nalgebra::Vector6;
use spacerobot::control::tracker::{BaseState, Previous, Tracker, TrackerError, TrackerParams};
use spacerobot::control::Coords;
use spacerobot::model::coords::{bending_from_paper, paper_accel_bias, paper_jacobian};
use spacerobot::model::Params;

#[test]
fn bending_tracker_through_the_straight_crossing() {
    // the combined scenario (Section 7.3 loop, paper's Euler scheme), 15 s:
    // segment 3 passes within 1.2e-5 rad of straight on the paper planner's
    // path near 7.4 s, within 1.3e-2 rad on the bending planner's
    let t_end = 15.0;
    let paper = combined(Coords::Paper, Coords::Paper, t_end);
    let bend = combined(Coords::Bending, Coords::Bending, t_end);
    let mixed = combined(Coords::Paper, Coords::Bending, t_end);
    let pk = |x: &[f64], a: f64, b: f64| LoopRun::peak(x, a, b);
    let pos_late = |r: &CombinedRun| {
        r.out[(5.0 / H) as usize..]
            .iter()
            .map(|o| o.err_pos)
            .fold(0.0, f64::max)
    };
    for (name, r) in [
        ("paper", &paper),
        ("bending", &bend),
        ("paper plan, bending ctrl", &mixed),
    ] {
        eprintln!(
            "{name}: peak |x - x_d| after 5 s {:.3e} rad, peak |q - q_d| after 5 s {:.3e} rad, \
             peak feedback over 6.5-8.5 s {:.3e} N m, max pos. err. on [5, 15] s {:.3e} m, \
             min theta3 {:.3e}, largest force share dropped {:.3e}",
            pk(&r.e_x, 5.0, t_end),
            pk(&r.e_q, 5.0, t_end),
            pk(&r.feedback, 6.5, 8.5),
            pos_late(r),
            r.theta3.iter().cloned().fold(f64::INFINITY, f64::min),
            pk(&r.force_err, 0.0, t_end),
        );
    }
    // the paper's coordinates: the 1e-2 phi error at the crossing
    assert!(pk(&paper.e_q, 6.5, 8.5) > 5e-3);
    // in x: no spike, the joint error stays at the loop's floor
    assert!(
        pk(&bend.e_x, 0.1, t_end) < 1e-6,
        "{}",
        pk(&bend.e_x, 0.1, t_end)
    );
    assert!(pk(&bend.e_q, 5.0, t_end) < 1e-6);
    assert!(pk(&bend.feedback, 6.5, 8.5) < 1e-2);
    // pose after the start's damped window: the paper's 1e-6 m
    assert!(pos_late(&bend) < 1e-6, "{}", pos_late(&bend));
    assert!(pos_late(&paper) > 1e-4);
    // the bending tracker on the paper planner's path: x error small through
    // a crossing at 1.2e-5 rad, where the plant drops < 0.5 % of the force
    assert!(pk(&mixed.e_x, 5.0, t_end) < 1e-5);
    assert!(pk(&mixed.force_err, 0.0, t_end) < 5e-3);
}

#[test]
fn bending_law_from_q_d_equals_evaluate_x() {
    // evaluate under Coords::Bending maps q_d to x_d and calls evaluate_x;
    // the paper default is untouched by the option
    let q = Vector6::new(0.8, 0.8, -0.4, 0.5, 2.0, 5e-3);
    let qd = Vector6::new(0.1, -0.2, 0.05, 0.3, -0.1, 0.2);
    let base = BaseState::rest();
    let q_d = q + Vector6::repeat(0.01);
    let qd_d = qd * 0.5;
    let qdd_d = Vector6::new(0.3, -0.1, 0.2, 0.0, 0.5, -0.4);
    let prev = Previous::after(q - qd * H, H);
    let mut tb = Tracker::new(
        TrackerParams {
            coords: Coords::Bending,
            ..TrackerParams::default()
        },
        Params::default(),
    )
    .unwrap();
    let a = tb
        .evaluate(&q, &qd, &base, &q_d, &qd_d, &qdd_d, &prev)
        .unwrap();
    let j = paper_jacobian(&q_d);
    let b = tb
        .evaluate_x(
            &q,
            &qd,
            &base,
            &bending_from_paper(&q_d),
            &(j * qd_d),
            &(j * qdd_d + paper_accel_bias(&q_d, &qd_d)),
            &prev,
        )
        .unwrap();
    assert_eq!(a, b);
    assert_eq!(a.e, bending_from_paper(&q) - bending_from_paper(&q_d));
    let mut tp = Tracker::new(TrackerParams::default(), Params::default()).unwrap();
    let p = tp
        .evaluate(&q, &qd, &base, &q_d, &qd_d, &qdd_d, &prev)
        .unwrap();
    assert!((p.e - (q - q_d)).amax() < 1e-12);
    assert!((p.u - a.u).amax() > 0.0);
}

#[test]
fn bending_input_sends_f_x_itself() {
    // tau.coords = bending: u is the force conjugate to x, f_x; mapped with
    // J_x^T it is the command of tau.coords = paper (without the paper
    // input's phi_comp factor), and so are the feed-forward and feedback
    let q = Vector6::new(0.8, 0.8, -0.4, 0.5, 2.0, 0.05);
    let qd = Vector6::new(0.1, -0.2, 0.05, 0.3, -0.1, 0.2);
    let base = BaseState::rest();
    let x_d = bending_from_paper(&(q + Vector6::repeat(0.01)));
    let xd_d = Vector6::new(0.02, -0.01, 0.03, 0.0, 0.01, -0.02);
    let xdd_d = Vector6::new(0.3, -0.1, 0.2, 0.0, 0.5, -0.4);
    let prev = Previous::after(q - qd * H, H);
    let params = |input| TrackerParams {
        coords: Coords::Bending,
        input,
        phi_comp: false,
        ..TrackerParams::default()
    };
    let mut tq = Tracker::new(params(Coords::Paper), Params::default()).unwrap();
    let mut tx = Tracker::new(params(Coords::Bending), Params::default()).unwrap();
    let a = tq
        .evaluate_x(&q, &qd, &base, &x_d, &xd_d, &xdd_d, &prev)
        .unwrap();
    let b = tx
        .evaluate_x(&q, &qd, &base, &x_d, &xd_d, &xdd_d, &prev)
        .unwrap();
    let jt = paper_jacobian(&q).transpose();
    for (u_q, f_x) in [(a.u, b.u), (a.u_ff, b.u_ff), (a.feedback, b.feedback)] {
        assert!(
            (u_q - jt * f_x).amax() < 1e-12 * u_q.amax().max(1.0),
            "{u_q} vs {}",
            jt * f_x
        );
    }
    assert!((a.u - b.u).amax() > 1e-3, "the two inputs differ");
    assert_eq!((a.s, a.e), (b.s, b.e));
    // the paper law's force has no image in x at a straight segment: refused
    let err = Tracker::new(
        TrackerParams {
            input: Coords::Bending,
            ..TrackerParams::default()
        },
        Params::default(),
    )
    .unwrap_err();
    assert_eq!(err, TrackerError::InputNeedsBending, "{err}");
}
