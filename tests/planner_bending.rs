//! The planner in bending coordinates (`PlannerParams::coords =
//! Coords::Bending`; src/control/planner.rs, "Bending coordinates") against
//! the paper's coordinates on the Table 2 task. Run with `--nocapture` to see
//! the figures; `cargo run --release --example bending_planner` prints the
//! full comparison.

mod common_control;

use common_control::*;
use nalgebra::Vector6;
use spacerobot::control::planner::{Feedback, Planner, PlannerParams, TaskParams};
use spacerobot::control::Coords;
use spacerobot::model::coords::bending_from_paper;
use spacerobot::model::Params;

/// The explicit-time planner with its own model (feedback 0), SVD at every
/// evaluation, in `coords` with threshold `eps`.
fn planner_in(coords: Coords, eps: f64) -> Planner {
    let p = PlannerParams {
        coords,
        ..planner(plan_law(PlanKind::ExplicitTime), Feedback::Model, eps)
            .params()
            .clone()
    };
    Planner::new(p, Params::default()).unwrap()
}

/// The Table 2 task planned from `q0` for 15 s.
fn run(coords: Coords, eps: f64, q0: &Vector6<f64>) -> PlanRun {
    let mut pl = planner_in(coords, eps);
    pl.init(&base0(), q0, &TaskParams::default()).unwrap();
    run_initialized(&mut pl, 15.0)
}

/// Samples from `t` (s) on.
fn from(r: &PlanRun, t: f64) -> &[spacerobot::control::planner::PlannerOutput] {
    &r.out[(t / H).round() as usize..]
}

/// First sample with `||e|| < tol`.
fn first_below(r: &PlanRun, tol: f64) -> Option<usize> {
    r.out.iter().position(|o| o.e_pose.norm() < tol)
}

fn max_of(
    o: &[spacerobot::control::planner::PlannerOutput],
    f: impl Fn(&spacerobot::control::planner::PlannerOutput) -> f64,
) -> f64 {
    o.iter().map(f).fold(0.0, f64::max)
}

#[test]
fn bending_planner_converges_like_the_paper_planner() {
    for q0 in [0.8, 0.83] {
        let q0 = Vector6::repeat(q0);
        let paper = run(Coords::Paper, 0.01, &q0);
        let bend = run(Coords::Bending, 0.01, &q0);
        let (lp, lb) = (paper.last(), bend.last());
        eprintln!(
            "q(0) = {}: final ||e|| paper {:.3e}, bending {:.3e}; final pos {:.3e} / {:.3e} m, att {:.3e} / {:.3e} deg",
            q0[0],
            lp.e_pose.norm(),
            lb.e_pose.norm(),
            lp.err_pos,
            lb.err_pos,
            lp.err_att.to_degrees(),
            lb.err_att.to_degrees()
        );
        assert!(lb.err_pos < 1e-6 && lb.err_att.to_degrees() < 1e-3);
        // the same discrete-time floor of the explicit-time law
        let ratio = lb.e_pose.norm() / lp.e_pose.norm();
        assert!((1.0 / 3.0..3.0).contains(&ratio), "{ratio}");
        if q0[0] == 0.83 {
            // first convergence at the same time to within the start's damping
            let (kp, kb) = (
                first_below(&paper, 1e-6).unwrap(),
                first_below(&bend, 1e-6).unwrap(),
            );
            eprintln!(
                "first ||e|| < 1e-6: paper {:.3} s, bending {:.3} s",
                PlanRun::t(kp),
                PlanRun::t(kb)
            );
            assert!((PlanRun::t(kp) - PlanRun::t(kb)).abs() < 1.0);
        }
    }
}

#[test]
fn bending_outputs_are_consistent() {
    let q0 = Vector6::repeat(0.83);
    for coords in [Coords::Paper, Coords::Bending] {
        let r = run(coords, 0.01, &q0);
        let (mut dx, mut dv, mut da, mut neg) = (0.0f64, 0.0f64, 0.0f64, false);
        for w in r.out.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            dx = dx.max((bending_from_paper(&a.q_d) - a.x_d).amax());
            // one Euler step per sample (plan.h_max = H): x_d and xd_d advance
            // by exactly the reported rate and acceleration
            dv = dv.max((b.x_d - a.x_d - a.xd_d * H).amax());
            da = da.max((b.xd_d - a.xd_d - a.xdd_d * H).amax());
            neg |= (0..3).any(|i| a.q_d[2 * i + 1] < 0.0);
        }
        eprintln!("{coords:?}: max |x(q_d) - x_d| {dx:.2e}, |x_d' - x_d - h xd_d| {dv:.2e}, |xd_d' - xd_d - h xdd_d| {da:.2e}");
        assert!(dx < 1e-12 && !neg);
        match coords {
            // the state itself
            Coords::Bending => assert!(dv < 1e-15 && da < 1e-12),
            // derived from (q, qd, qdd): to first order in h
            Coords::Paper => assert!(dv < 1e-6 && da < 1e-3),
        }
    }
}

#[test]
fn no_damping_at_the_straight_crossing_in_bending_coordinates() {
    // Section 7.1's start (q = 0.83, task from 0.8): segment 3 passes near
    // straight at about 7.37 s
    let q0 = Vector6::repeat(0.83);
    let eps = 0.01;
    let paper = run(Coords::Paper, eps, &q0);
    let bend = run(Coords::Bending, eps, &q0);
    let late = 5.0;
    let (lp, lb) = (from(&paper, late), from(&bend, late));
    let theta3_min = lb.iter().map(|o| o.q_d[5]).fold(f64::INFINITY, f64::min);
    let smin_p = lp.iter().map(|o| o.sigma_min).fold(f64::INFINITY, f64::min);
    let smin_b = lb.iter().map(|o| o.sigma_min).fold(f64::INFINITY, f64::min);
    let (pos_p, pos_b) = (max_of(lp, |o| o.err_pos), max_of(lb, |o| o.err_pos));
    let kb = first_below(&bend, 1e-6).unwrap();
    let after_b = max_of(&bend.out[kb..], |o| o.err_pos);
    let xdd_b = max_of(lb, |o| o.xdd_d.amax());
    let xdd_p = max_of(lp, |o| o.xdd_d.amax());
    eprintln!(
        "from {late} s: min theta3 {theta3_min:.3e} rad; min sigma_min paper {smin_p:.3e}, bending {smin_b:.3e}; \
         max pos. err. paper {pos_p:.3e} m, bending {pos_b:.3e} m (from first convergence {after_b:.3e} m); \
         peak |xdd_d| paper {xdd_p:.3} bending {xdd_b:.3} rad/s^2"
    );
    // the path does pass close to straight
    assert!(theta3_min < 0.02);
    // paper: the phi3 column vanishes there and the DLS damps
    assert!(smin_p < 1e-5 && pos_p > 1e-4);
    // bending: no singular value near eps, no damping, the error stays at its floor
    assert!(smin_b > 2.0 * eps, "{smin_b}");
    assert!(pos_b < 1e-6 && after_b < 1e-6);
    // smooth in x: the planned accelerations stay small through the crossing
    // (the desired trajectory's own profile corners at 8 s and 10 s are steps
    // of the acceleration, so no bound on its rate of change is claimed)
    assert!(xdd_b < 0.1 && xdd_b < xdd_p, "{xdd_b} {xdd_p}");
}

#[test]
fn bending_planner_with_eps_below_the_start_singularity_never_damps() {
    // The Table 2 start itself has sigma_min 2.7e-3 (bending) / 2.2e-3 (paper),
    // below the default eps = 0.01, in both coordinates. With eps = 0.002 the
    // bending planner does not damp anywhere on the combined scenario's path
    // (q = 0.8, no initial error) and keeps the error at the law's floor;
    // the paper planner still damps at the straight crossing.
    let q0 = Vector6::repeat(0.8);
    let eps = 0.002;
    let bend = run(Coords::Bending, eps, &q0);
    let paper = run(Coords::Paper, eps, &q0);
    let damped = |r: &PlanRun| r.out.iter().filter(|o| o.sigma_min < eps).count();
    let (db, dp) = (damped(&bend), damped(&paper));
    let pos_b = max_of(&bend.out, |o| o.err_pos);
    let pos_p = max_of(&paper.out, |o| o.err_pos);
    eprintln!(
        "eps {eps}, q = 0.8: damped samples paper {dp}, bending {db}; max pos. err. paper {pos_p:.3e} m, bending {pos_b:.3e} m"
    );
    assert_eq!(db, 0);
    assert!(pos_b < 1e-6);
    assert!(dp > 100 && pos_p > 1e-4);
}

#[test]
fn bending_state_roundtrip() {
    let mut pl = planner_in(Coords::Bending, 0.01);
    pl.init(&base0(), &Vector6::repeat(0.83), &TaskParams::default())
        .unwrap();
    for k in 0..7400 {
        pl.advance(k as f64 * H, H, &base0()).unwrap();
    }
    let saved = pl.state_vec();
    let t = 7.4;
    let a = pl.outputs_at(t, &base0()).unwrap();
    let mut other = planner_in(Coords::Bending, 0.01);
    other.load_state(&saved).unwrap();
    assert_eq!(other.outputs_at(t, &base0()).unwrap(), a);
    assert_eq!(other.x_d(), pl.x_d());
    assert_eq!(other.q_d(), pl.q_d());
    // and on: advancing both gives the same, bit for bit
    pl.advance(t, 0.05, &base0()).unwrap();
    other.advance(t, 0.05, &base0()).unwrap();
    assert_eq!(pl.state_vec(), other.state_vec());
    // a state of the other coordinates is refused, and the planner unchanged
    let mut paper = planner_in(Coords::Paper, 0.01);
    assert!(paper.load_state(&saved).is_err());
    assert!(!paper.is_initialized());
    paper
        .init(&base0(), &Vector6::repeat(0.83), &TaskParams::default())
        .unwrap();
    assert!(other.load_state(&paper.state_vec()).is_err());
}
