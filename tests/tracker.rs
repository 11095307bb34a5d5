//! Tracking-controller tests (paper Sections 6 and 7.2; docs/model.md
//! section 7), library-level loops without FMI: sampled every 1 ms, torque
//! held over each step. Run with `--nocapture` to see every figure.

mod common_control;

use common_control::*;
use nalgebra::Vector6;
use spacerobot::control::laws::{ExplicitTime, RadialLaw};
use spacerobot::control::tracker::{
    BaseState, Previous, TrackMethod, Tracker, TrackerError, TrackerParam, TrackerParams,
};
use spacerobot::control::Coords;
use spacerobot::model::coords::{bending_from_paper, force_to_bending};
use spacerobot::model::integrate::Solver;
use spacerobot::model::Params;

const TC: f64 = 2.5;
/// Bounds of "converged" in the paper's Euler loop: the loop's own floor is
/// set by the plant integrating the bending coordinates (Euler in `x` is not
/// Euler in `q`: an O(h^2) mismatch per step) and lies near 3-8e-6 rad/s for
/// `s` and 2-5e-7 rad for `e` with `k = 0` (see the printed figures).
const S_BOUND: f64 = 2e-5;
const E_BOUND: f64 = 1e-6;

fn name(m: TrackMethod) -> String {
    format!("{:?}", m.kind)
}

#[test]
fn no_robust_term_explicit_time_settles_within_2tc_with_least_effort() {
    let t_end = 2.0 * TC;
    let mut effort = Vec::new();
    for m in [
        track_law(TrackKind::ExplicitTime),
        track_law(TrackKind::PredefinedTime),
        track_law(TrackKind::FiniteTime),
    ] {
        let r = closed_loop(tracker_params(m, 0.0, false), Solver::Euler, H, t_end, None);
        let ts = LoopRun::settle(&r.s, S_BOUND);
        let te = LoopRun::settle(&r.e, E_BOUND);
        let fb = LoopRun::peak(&r.feedback, 0.0, t_end);
        let du = LoopRun::peak(&r.du, 0.001, t_end);
        eprintln!(
            "k = 0, {}: ||s|| < {S_BOUND:e} from {ts:?} s, ||e|| < {E_BOUND:e} from {te:?} s, \
             ||e(2Tc)|| {:.3e}, ||s(2Tc)|| {:.3e}, peak feedback |u - (B + A qdd_d)| {fb:.4} N m, \
             peak |u| {:.1} N m, largest step change of u {du:.3} N m",
            name(m),
            r.e.last().unwrap(),
            r.s.last().unwrap(),
            LoopRun::peak(&r.u_abs, 0.0, t_end)
        );
        if m == track_law(TrackKind::ExplicitTime) {
            // paper's bound: reaching <= Tc (|s0|/s_c)^m per joint, sliding <= Tc
            let s0 = r.s[0];
            let e0 = 0.03f64;
            let reach = ExplicitTime::new(1.0, 0.3, TC).unwrap().settling_time(s0);
            let slide = ExplicitTime::new(0.05, 0.3, TC).unwrap().settling_time(e0);
            eprintln!(
                "explicit-time bounds: ||s0|| {s0:.4}, reaching <= {reach:.3} s, sliding <= {slide:.3} s"
            );
            let (ts, te) = (ts.expect("s settles"), te.expect("e settles"));
            assert!(ts <= te, "s first, then e");
            assert!(te <= 2.0 * TC);
        }
        effort.push(fb);
    }
    assert!(
        effort[0] < effort[1],
        "ET {} vs PT {}",
        effort[0],
        effort[1]
    );
    assert!(
        effort[0] < effort[2],
        "ET {} vs FT {}",
        effort[0],
        effort[2]
    );
}

#[test]
fn conventional_converges_only_exponentially() {
    // the conventional law's only reaching term is k sat(s/phi), so it runs
    // with the robust term (k = 45); on s = 0 the error obeys de = -lambda e
    let t_end = 2.0 * TC;
    let r = closed_loop(
        tracker_params(track_law(TrackKind::Conventional), 45.0, false),
        Solver::Euler,
        H,
        t_end,
        None,
    );
    let et = closed_loop(
        tracker_params(track_law(TrackKind::ExplicitTime), 45.0, false),
        Solver::Euler,
        H,
        t_end,
        None,
    );
    let (e2, e3, e5) = (r.e[r.at(2.0)], r.e[r.at(3.0)], r.e[r.at(t_end)]);
    let rate = (e2 / e3).ln();
    eprintln!(
        "conventional (k = 45): ||e|| at 2, 3, 5 s: {e2:.3e}, {e3:.3e}, {e5:.3e}; decay rate {rate:.3} 1/s \
         (lambda = 2); explicit-time (k = 45) ||e(2Tc)|| {:.3e}, ||e(Tc)|| {:.3e}",
        et.e[et.at(t_end)],
        et.e[et.at(TC)]
    );
    assert!((rate - 2.0).abs() < 0.2, "exponential at rate lambda");
    assert!(e5 > E_BOUND && e5 > 5.0 * et.e[et.at(t_end)]);
}

#[test]
fn disturbance_rms_and_peak_input() {
    let t_end = 15.0;
    for m in [
        track_law(TrackKind::ExplicitTime),
        track_law(TrackKind::PredefinedTime),
        track_law(TrackKind::FiniteTime),
        track_law(TrackKind::Conventional),
    ] {
        let r = closed_loop(
            tracker_params(m, 45.0, false),
            Solver::Euler,
            H,
            t_end,
            Some((20.0, 7)),
        );
        let rms = LoopRun::rms(&r.e, 2.0 * TC, t_end);
        let peak_e = LoopRun::peak(&r.e, 2.0 * TC, t_end);
        let rms_x = LoopRun::rms(&r.e_x, 2.0 * TC, t_end);
        let peak_x = LoopRun::peak(&r.e_x, 2.0 * TC, t_end);
        eprintln!(
            "D = 20 (sin t + r), k = 45, phi = 0.05, {}: over [2Tc, 15 s] RMS ||q - q_d|| {rms:.3e} rad \
             (peak {peak_e:.3e}), RMS ||x - x_d|| {rms_x:.3e} rad (peak {peak_x:.3e}), peak |u| {:.1} N m, \
             peak feedback {:.2} N m, largest step change of u {:.2} N m",
            name(m),
            LoopRun::peak(&r.u_abs, 0.0, t_end),
            LoopRun::peak(&r.feedback, 0.0, t_end),
            LoopRun::peak(&r.du, 0.001, t_end),
        );
        // boundary layer: |s_i| settles near phi |D_i|/k <= phi 40/45; on the
        // explicit-time surface that is |e_i| ~ (phi (40/45)/k1)^(1/(1-m)),
        // about 0.028 rad; over six joints sqrt(6) times that. The shape error
        // is used (the phi error is meaningless at the straight crossing, 7.4 s).
        let k1 = 0.05f64.powf(0.3) / (0.3 * TC);
        let layer = 6f64.sqrt() * (0.05 * 40.0 / 45.0 / k1).powf(1.0 / 0.7);
        assert!(rms_x.is_finite() && rms_x < layer, "{rms_x} vs {layer}");
    }
}

#[test]
fn zoh_compensation_with_accurate_plant() {
    // RK4 plant at 0.1 ms, torque held over 1 ms steps, k = 45
    let mut res = Vec::new();
    for comp in [false, true] {
        let r = closed_loop(
            tracker_params(track_law(TrackKind::ExplicitTime), 45.0, comp),
            Solver::Rk4,
            1e-4,
            TC,
            None,
        );
        let e = *r.e.last().unwrap();
        eprintln!(
            "RK4 plant (0.1 ms), torque held 1 ms, zoh_comp {comp}: ||e(2.5 s)|| {e:.3e} rad"
        );
        res.push(e);
    }
    // docs/model.md section 7 reports 7e-3 uncorrected; the mean-rate
    // correction (tracker module doc) keeps a constant-rate motion of every
    // mode exactly, so what is left is the planner path's curvature
    assert!(res[0] > 3e-3, "uncorrected {}", res[0]);
    assert!(res[1] < 3e-4, "corrected {}", res[1]);
}

#[test]
fn zoh_compensation_through_the_straight_crossing() {
    // the whole 15 s path (segment 3 passes straight near 7.37 s), the plant
    // at the FMU's default (RK4, h_max = 1 ms) and finer
    for h_max in [1e-3, 1e-4] {
        let r = closed_loop(
            tracker_params(track_law(TrackKind::ExplicitTime), 45.0, true),
            Solver::Rk4,
            h_max,
            15.0,
            None,
        );
        let peak_x = LoopRun::peak(&r.e_x, TC, 15.0);
        let e_end = *r.e.last().unwrap();
        eprintln!(
            "zoh_comp, RK4 plant h_max {h_max:e}: peak shape error after Tc {peak_x:.3e} rad, \
             ||e(15 s)|| {e_end:.3e} rad, peak |u| {:.1} N m",
            LoopRun::peak(&r.u_abs, 0.0, 15.0)
        );
        // RK4 at 1 ms mis-integrates theta3's mode (omega h ~ 1.56), which the
        // correction takes as exact: the error decays, but slowly
        assert!(e_end < 1e-8, "{e_end}");
        if h_max < 1e-3 {
            assert!(peak_x < 1e-3, "{peak_x}");
        }
    }
}

fn table2_state() -> (Vector6<f64>, Vector6<f64>, BaseState) {
    let q = Vector6::repeat(0.8);
    let qd = Vector6::new(0.1, -0.2, 0.05, 0.3, -0.1, 0.2);
    (q, qd, BaseState::rest())
}

#[test]
fn singular_factor_is_floored_and_continuous() {
    // e(t) = 1e-3 sin(t) on every joint through e = 0 at t = 0, de constant
    let (q, qd, base) = table2_state();
    let p = TrackerParams {
        zoh_comp: false,
        phi_comp: false,
        k: 0.0,
        ..TrackerParams::default()
    };
    let mut tr = Tracker::new(p.clone(), Params::default()).unwrap();
    let de = Vector6::repeat(0.01);
    let qd_d = qd - de;
    let qdd_d = Vector6::zeros();
    let (aq, _) = tr.joint_space_model(&q, &qd, &base).unwrap();
    let run = |tr: &mut Tracker, n: usize| {
        let mut out = Vec::with_capacity(n + 1);
        for i in 0..=n {
            let t = -0.01 + 0.02 * i as f64 / n as f64;
            let e = Vector6::repeat(1e-3 * t.sin());
            out.push(
                tr.evaluate(&q, &qd, &base, &(q - e), &qd_d, &qdd_d, &Previous::first(H))
                    .unwrap(),
            );
        }
        out
    };
    let jump = |o: &[spacerobot::control::tracker::TrackerOutput]| {
        o.windows(2)
            .map(|w| (w[1].u - w[0].u).amax())
            .fold(0.0, f64::max)
    };
    let coarse = run(&mut tr, 250);
    let fine = run(&mut tr, 2000);
    // the sweep passes exactly through e = 0 (i = n/2)
    assert_eq!(fine[1000].e.amax(), 0.0);
    // bound: |A (v - qdd_d)| <= ||A||_inf (k1 (1-m) delta^-m |de| + k2 max|s|^(1-m))
    let k1 = 0.05f64.powf(0.3) / (0.3 * TC);
    let k2 = 1.0 / (0.3 * TC);
    let smax = fine.iter().map(|o| o.s.amax()).fold(0.0, f64::max);
    let a_inf = (0..6).map(|r| aq.row(r).abs().sum()).fold(0.0, f64::max);
    let bound = a_inf * (k1 * 0.7 * p.delta.powf(-0.3) * 0.01 + k2 * smax.powf(0.7));
    let peak = fine.iter().map(|o| o.feedback.amax()).fold(0.0, f64::max);
    let (jc, jf) = (jump(&coarse), jump(&fine));
    eprintln!(
        "|e|^-m floor: peak feedback {peak:.4e} N m (bound {bound:.4e}), largest step in u \
         {jc:.3e} (250 samples) -> {jf:.3e} (2000 samples), ratio {:.2}",
        jc / jf
    );
    assert!(fine.iter().all(|o| o.u.iter().all(|v| v.is_finite())));
    assert!(peak <= bound * (1.0 + 1e-9));
    // continuous: Hoelder-0.7 terms shrink by 8^0.7 = 4.3 for 8x refinement
    assert!(jc / jf > 3.0);
}

#[test]
fn phi_precompensation_makes_the_applied_force_exact() {
    let (q, qd, base) = table2_state();
    let mut on = Tracker::new(TrackerParams::default(), Params::default()).unwrap();
    let mut off = Tracker::new(
        TrackerParams {
            phi_comp: false,
            ..TrackerParams::default()
        },
        Params::default(),
    )
    .unwrap();
    let q_d = q - Vector6::repeat(0.01);
    let z = Vector6::zeros();
    let u_on = on
        .evaluate(&q, &qd, &base, &q_d, &z, &z, &Previous::first(H))
        .unwrap()
        .u;
    let u_off = off
        .evaluate(&q, &qd, &base, &q_d, &z, &z, &Previous::first(H))
        .unwrap()
        .u;
    let x = bending_from_paper(&q);
    let phi = [q[0], q[2], q[4]];
    let applied = force_to_bending(&x, &u_on, &phi, 1e-3);
    let exact = force_to_bending(&x, &u_off, &phi, 0.0);
    let err = (applied - exact).amax() / exact.amax();
    let raw = (force_to_bending(&x, &u_off, &phi, 1e-3) - exact).amax() / exact.amax();
    eprintln!("phi pre-compensation: relative force error {err:.2e} (without: {raw:.2e})");
    assert!(err < 1e-12 && raw > 1e-9);
}

#[test]
fn feed_forward_matches_joint_space_model_and_off_is_zero() {
    let (q, qd, base) = table2_state();
    let mut tr = Tracker::new(TrackerParams::default(), Params::default()).unwrap();
    let qdd_d = Vector6::new(0.3, -0.1, 0.2, 0.0, 0.5, -0.4);
    let q_d = q + Vector6::repeat(0.02);
    let o = tr
        .evaluate(&q, &qd, &base, &q_d, &qd, &qdd_d, &Previous::first(H))
        .unwrap();
    let (aq, bq) = tr.joint_space_model(&q, &qd, &base).unwrap();
    let ff = bq + aq * qdd_d;
    assert!((o.u_ff - ff).amax() < 1e-9 * ff.amax());
    // stiffness: the theta entries of B hold K theta (no velocity at rest)
    let (_, b0) = tr.joint_space_model(&q, &Vector6::zeros(), &base).unwrap();
    assert!((b0[1] - 9286.666 * 0.8).abs() < 1.0, "{}", b0[1]);
    let mut off = Tracker::new(
        TrackerParams {
            method: track_law(TrackKind::Off),
            ..TrackerParams::default()
        },
        Params::default(),
    )
    .unwrap();
    let o = off
        .evaluate(&q, &qd, &base, &q_d, &qd, &qdd_d, &Previous::first(H))
        .unwrap();
    assert_eq!((o.u, o.s), (Vector6::zeros(), Vector6::zeros()));
    // saturation clamps elementwise
    let mut sat = Tracker::new(
        TrackerParams {
            u_max: 100.0,
            ..TrackerParams::default()
        },
        Params::default(),
    )
    .unwrap();
    let u = sat
        .evaluate(&q, &qd, &base, &q_d, &qd, &qdd_d, &Previous::first(H))
        .unwrap()
        .u;
    assert!(u.amax() <= 100.0 && u[1] == 100.0);
}

#[test]
fn zoh_mean_rate_needs_a_new_sample() {
    // with zoh_comp the law uses (q - q_prev)/h; a previous sample equal to
    // the current one (inputs not updated since the step) falls back to the
    // sampled rates, exactly as at the first point
    let (q, qd, base) = table2_state();
    let mut tr = Tracker::new(TrackerParams::default(), Params::default()).unwrap();
    let q_d = q + Vector6::repeat(0.01);
    let z = Vector6::zeros();
    let first = tr
        .evaluate(&q, &qd, &base, &q_d, &z, &z, &Previous::first(H))
        .unwrap();
    let stale = tr
        .evaluate(&q, &qd, &base, &q_d, &z, &z, &Previous::after(q, H))
        .unwrap();
    assert_eq!(first, stale);
    // a real previous sample: the mean rate replaces the sampled one (here
    // three times the mean) in the rate error; without zoh_comp it does not
    let q_prev = q - qd * H;
    let de_with = |zoh_comp: bool| {
        Tracker::new(
            TrackerParams {
                zoh_comp,
                ..TrackerParams::default()
            },
            Params::default(),
        )
        .unwrap()
        .evaluate(
            &q,
            &(qd * 3.0),
            &base,
            &q_d,
            &z,
            &z,
            &Previous::after(q_prev, H),
        )
        .unwrap()
        .de
    };
    let mean = de_with(true);
    assert!((mean - qd).amax() < 1e-9, "{mean:?}");
    assert_eq!(de_with(false), qd * 3.0);
}

#[test]
fn bad_parameters_are_named_by_their_fields() {
    let refused = |p: TrackerParams| Tracker::new(p, Params::default()).unwrap_err();
    let e = refused(TrackerParams {
        u_max: -1.0,
        ..TrackerParams::default()
    });
    assert_eq!(e, TrackerError::Param(TrackerParam::UMax, -1.0));
    assert_eq!(
        e.to_string(),
        "tracker parameter u_max = -1 is out of range"
    );
    assert_eq!(
        e.named(|_| "ctrl.u_max").to_string(),
        "tracker parameter ctrl.u_max = -1 is out of range"
    );
    let e = refused(TrackerParams {
        theta_hi: 0.01,
        ..TrackerParams::default()
    });
    assert_eq!(e, TrackerError::Param(TrackerParam::ThetaHi, 0.01));
    // a command conjugate to x needs the law in x
    let e = refused(TrackerParams {
        input: Coords::Bending,
        ..TrackerParams::default()
    });
    assert_eq!(e, TrackerError::InputNeedsBending);
    assert_eq!(
        e.to_string(),
        "the tracker's parameters do not go together: input = bending needs coords = bending \
         (the paper law's force conjugate to q has no image in x where a segment is straight)"
    );
}
