//! Planner tests (paper Section 5 and 7.1; docs/model.md sections 4-7).
//! Run with `--nocapture` to see every figure.

mod common_control;

use common_control::*;
use nalgebra::Vector6;
use spacerobot::control::laws::registry::{LawRow, PlanGain, PLANNING_LAWS};
use spacerobot::control::laws::{ExplicitTime, FiniteTime, PredefinedTime, RadialLaw};
use spacerobot::control::planner::{
    dls_damping, dls_gain, dls_gain_bound, dls_solve, dls_solve_fast, Feedback, Planner,
    PlannerError, PlannerParam, PlannerParams, TaskParams, MAX_INTERNAL_STEPS, STATE_LEN,
};
use spacerobot::model::{Matrix6, Params};

/// The explicit-time gain `e_c^m/(m T_p)` and bound on `||law(e) - xi||`:
/// `k ||e||^(1-m) + ||V_d||` (`||J_e|| = 1` since `||G(sigma)||/4 <= 1/2` for `||sigma|| <= 1`).
fn rhs_bound(o: &spacerobot::control::planner::PlannerOutput) -> f64 {
    let law = ExplicitTime::new(3.0, 0.25, 5.0).unwrap();
    law.speed(o.e_pose.norm()) + o.ee_d_twist.norm()
}

#[test]
fn dls_damping_closed_form() {
    let (lm, eps) = (0.01, 0.01);
    assert!((dls_damping(0.0, lm, eps) - lm).abs() < 1e-15);
    assert!((dls_damping(0.5 * eps, lm, eps) - 0.5 * lm).abs() < 1e-15);
    assert_eq!(dls_damping(eps, lm, eps), 0.0);
    assert_eq!(dls_damping(2.0 * eps, lm, eps), 0.0);
    // continuous at eps: lambda ~ (lm/2)(pi^2/2)(1 - s/eps)^2
    let below = dls_damping(eps * (1.0 - 1e-6), lm, eps);
    assert!(below < 1e-13, "{below}");
    // gain: 0 at 0, 1/sigma above eps, bounded in between
    assert_eq!(dls_gain(0.0, lm, eps), 0.0);
    assert!((dls_gain(0.02, lm, eps) - 50.0).abs() < 1e-12);
    let b = dls_gain_bound(lm, eps);
    eprintln!("DLS gain bound (lambda_max = eps = 0.01): {b:.2}");
    assert!(b.is_finite() && (100.0..1000.0).contains(&b));
    // DLS of a diagonal matrix is the diagonal of the gains
    let j = Matrix6::from_diagonal(&Vector6::new(1.0, 0.5, 0.02, 0.008, 1e-4, 0.0));
    let y = Vector6::repeat(1.0);
    let (x, smin) = dls_solve(&j, &y, lm, eps);
    assert_eq!(smin, 0.0);
    for i in 0..6 {
        let want = dls_gain(j[(i, i)], lm, eps);
        assert!(
            (x[i] - want).abs() < 1e-9 * want.max(1.0),
            "{i}: {} vs {want}",
            x[i]
        );
    }
    assert_eq!(x[5], 0.0);
}

/// Sweeps a configuration through the damping threshold: `qd_d` stays within
/// the DLS bound and is continuous (the largest jump between neighbouring
/// samples shrinks in proportion to the sample spacing).
fn sweep(name: &str, config: impl Fn(f64) -> Vector6<f64>, a: f64, b: f64, eps: f64) {
    let task = TaskParams::default();
    let eval_with = |n: usize, eps: f64, report: bool| {
        let mut pl = planner(plan_law(PlanKind::ExplicitTime), Feedback::Model, eps);
        if !report {
            pl = Planner::new(
                PlannerParams {
                    report_sigma_min: false,
                    ..pl.params().clone()
                },
                Params::default(),
            )
            .unwrap();
        }
        let mut out = Vec::with_capacity(n + 1);
        for i in 0..=n {
            let c = a + (b - a) * i as f64 / n as f64;
            pl.init(&base0(), &config(c), &task).unwrap();
            // t = 3 s: desired pose moving, and an error from config != q_start
            out.push(pl.outputs_at(3.0, &base0()).unwrap());
        }
        out
    };
    let eval = |n: usize, eps: f64| eval_with(n, eps, true);
    let bound = dls_gain_bound(0.01, eps);
    let max_jump = |o: &[spacerobot::control::planner::PlannerOutput]| {
        o.windows(2)
            .map(|w| (w[1].qd_d - w[0].qd_d).norm())
            .fold(0.0, f64::max)
    };
    let coarse = eval(200, eps);
    let fine = eval(800, eps);
    let smin = fine
        .iter()
        .map(|o| o.sigma_min)
        .fold(f64::INFINITY, f64::min);
    let smax = fine.iter().map(|o| o.sigma_min).fold(0.0, f64::max);
    let peak = fine.iter().map(|o| o.qd_d.norm()).fold(0.0, f64::max);
    for o in &fine {
        assert!(o.qd_d.norm() <= bound * rhs_bound(o) * (1.0 + 1e-9));
    }
    let (jc, jf) = (max_jump(&coarse), max_jump(&fine));
    // the FMU's path (LU where every singular value exceeds eps, else the
    // eigendecomposition of J^T J) gives the same rates, and computes
    // sigma_min exactly where damping can act (the eigen path's, measured
    // within 1e-16 of the SVD's here)
    let fast = eval_with(800, eps, false);
    let mut skipped = 0;
    let mut ds: f64 = 0.0;
    for (f, o) in fast.iter().zip(&fine) {
        assert!((f.qd_d - o.qd_d).norm() <= 1e-11 * o.qd_d.norm().max(1e-3));
        if f.sigma_min.is_nan() {
            skipped += 1;
            assert!(o.sigma_min > eps);
        } else {
            ds = ds.max((f.sigma_min - o.sigma_min).abs());
        }
    }
    eprintln!("{name}: sigma_min of the eigen path within {ds:.1e} of the SVD's");
    assert!(ds < 1e-13);
    assert!(skipped > 0 && skipped < fast.len());
    // the undamped pseudo-inverse over the same sweep
    let undamped = eval(800, 0.0);
    let peak_u = undamped.iter().map(|o| o.qd_d.norm()).fold(0.0, f64::max);
    eprintln!(
        "{name}: sigma_min in [{smin:.3e}, {smax:.3e}], eps {eps}: peak ||qd_d|| {peak:.4} rad/s (undamped {peak_u:.4e}), \
         largest jump {jc:.3e} (200 samples) -> {jf:.3e} (800 samples), ratio {:.2}",
        jc / jf
    );
    assert!(
        smin < eps && smax > eps,
        "the sweep must cross eps: [{smin}, {smax}]"
    );
    assert!(jc / jf > 3.0, "qd_d jumps: not continuous");
    assert!(
        peak_u > 10.0 * peak,
        "the sweep must reach the singular regime"
    );
}

#[test]
fn dls_bounded_and_continuous_through_straight_arm() {
    // straight arm at c = 0; segments bent by c, 2c, 1.5c in distinct planes
    sweep(
        "straight arm, theta = (c, 2c, 1.5c)",
        |c| Vector6::new(0.3, c, 1.2, 2.0 * c, -0.7, 1.5 * c),
        0.0,
        0.5,
        0.01,
    );
}

#[test]
fn dls_bounded_and_continuous_through_equal_joints() {
    // Table 2 start (all 0.8) with theta3 = 0.8 + c: rank lost at c = 0 for the
    // fixed-base arm; sigma_min crosses eps on both sides
    sweep(
        "all joints 0.8, theta3 = 0.8 + c",
        |c| {
            let mut q = Vector6::repeat(0.8);
            q[5] += c;
            q
        },
        -0.4,
        0.4,
        0.01,
    );
}

#[test]
fn explicit_time_closed_form_with_own_model() {
    let mut pl = planner(plan_law(PlanKind::ExplicitTime), Feedback::Model, 1e-4);
    let start = pl.forward_pose(&base0(), &Vector6::repeat(0.8));
    pl.init_with_poses(
        &base0(),
        &Vector6::repeat(0.83),
        &start,
        &start,
        0.0,
        10.0,
        0.2,
    )
    .unwrap();
    let run = run_initialized(&mut pl, 4.0);
    let e0 = run.out[0].e_pose.norm();
    let (m, ec, tp, tol) = (0.25f64, 3.0f64, 5.0, 1e-9f64);
    let t_pred = tp * (e0.powf(m) - tol.powf(m)) / ec.powf(m);
    let k = run
        .out
        .iter()
        .position(|o| o.e_pose.norm() < tol)
        .expect("reaches 1e-9");
    // interpolate the crossing in log |e| within the step
    let (a, b) = (run.out[k - 1].e_pose.norm(), run.out[k].e_pose.norm());
    let t_hit = PlanRun::t(k - 1) + H * (a.ln() - tol.ln()) / (a.ln() - b.ln());
    let after = run.out[k..]
        .iter()
        .map(|o| o.e_pose.norm())
        .fold(0.0, f64::max);
    let smin = run
        .out
        .iter()
        .map(|o| o.sigma_min)
        .fold(f64::INFINITY, f64::min);
    eprintln!(
        "closed form: ||e0|| {e0:.4e}, predicted {t_pred:.4} s, reached 1e-9 at {t_hit:.4} s \
         (rel. {:.2e}), max ||e|| afterwards {after:.2e}, min sigma_min {smin:.3e}",
        (t_hit - t_pred).abs() / t_pred
    );
    assert!(e0 > 0.01, "the initial error must be there");
    assert!((t_hit - t_pred).abs() < 0.02 * t_pred);
    assert!(after < tol);
}

#[test]
fn table2_methods() {
    let mut rows = Vec::new();
    for q0 in [0.8, 0.83] {
        for m in [1, 2, 3, 4, 5] {
            let run = plan_table2(
                LawRow::with_value(PLANNING_LAWS, m).unwrap(),
                0.01,
                q0,
                15.0,
            );
            let l = *run.last();
            let (ts, smin) = run.sigma_min();
            let peak = run.peak_joint_speed();
            eprintln!(
                "Table 2, q(0) = {q0}, method {m}: peak |qd_d| {peak:.4} rad/s, final pos {:.3e} m, \
                 att {:.3e} deg, ||e|| {:.3e}, min sigma_min {smin:.3e} at {ts:.3} s, final sigma_min {:.3e}",
                l.err_pos,
                l.err_att.to_degrees(),
                l.e_pose.norm(),
                l.sigma_min
            );
            rows.push((q0, m, peak, l));
        }
    }
    for q0 in [0.8, 0.83] {
        let get = |m: i32| rows.iter().find(|r| r.0 == q0 && r.1 == m).unwrap();
        let (et, ft, pt, dls) = (get(1), get(2), get(5), get(4));
        // the explicit-time planner's joint speeds are the lowest of the
        // finite-time-type planners (paper Fig. 10; docs/model.md section 6)
        assert!(et.2 < ft.2, "q0 {q0}: ET {} vs FT {}", et.2, ft.2);
        assert!(et.2 < pt.2, "q0 {q0}: ET {} vs PT {}", et.2, pt.2);
        // DLS only keeps its error; the feedback planners remove it
        assert!(dls.3.e_pose.norm() > 3.0 * et.3.e_pose.norm());
        for m in [1, 2, 3, 5] {
            let r = get(m);
            // at the end of this path sigma_min > eps (no damping active), so
            // each feedback law converges to its own discrete-time floor:
            // the paper's 1e-6 m / 1e-3 deg is met by all of them
            assert!(r.3.sigma_min > 0.01);
            assert!(
                r.3.err_pos < 1e-6 && r.3.err_att.to_degrees() < 1e-3,
                "method {m}"
            );
            assert!(r.3.e_pose.norm() * 100.0 < dls.3.e_pose.norm());
        }
        // Why the feedback planners' final residuals are not within 3x of
        // each other (as one might expect): undamped, the pose error obeys
        // e_{k+1} = e_k - h g(||e_k||) e_k/||e_k||, and a finite-time-type law
        // (g(r) ~ r^b, b < 1) ends in the 2-cycle ||e|| = a with
        // 2 a = h g(a). The floors differ by orders of magnitude because the
        // exponents do (explicit-time b = 1 - m = 0.75, predefined-time
        // 1 - p = 0.7, finite-time 2 alpha - 1 = 0.4); each residual is its
        // own floor within 3x.
        let p = PlannerParams::default();
        let g = |key: PlanGain| p.gains.get(key);
        let floors: [(i32, Box<dyn RadialLaw>); 3] = [
            (
                1,
                Box::new(
                    ExplicitTime::new(g(PlanGain::Ec), g(PlanGain::M), g(PlanGain::Tp)).unwrap(),
                ),
            ),
            (
                2,
                Box::new(FiniteTime::new(g(PlanGain::C), g(PlanGain::Alpha)).unwrap()),
            ),
            (
                5,
                Box::new(PredefinedTime::new(g(PlanGain::P), g(PlanGain::Tp)).unwrap()),
            ),
        ];
        for (m, law) in &floors {
            let a = two_cycle_amplitude(law.as_ref(), p.h_max);
            let got = get(*m).3.e_pose.norm();
            eprintln!("q0 {q0}, method {m}: final ||e|| {got:.3e}, Euler 2-cycle floor {a:.3e}");
            assert!(
                got < 3.0 * a && got > a / 3.0,
                "method {m}: {got} vs floor {a}"
            );
        }
    }
}

/// The `a > 0` with `2 a = h g(a)` (bisection on a log scale), the amplitude
/// of the Euler 2-cycle of `r_dot = -g(r)` for a law with `g(r)/r -> inf` at 0.
fn two_cycle_amplitude(law: &dyn RadialLaw, h: f64) -> f64 {
    let (mut lo, mut hi) = (1e-30f64, 1.0f64);
    for _ in 0..200 {
        let mid = (lo * hi).sqrt();
        if h * law.speed(mid) > 2.0 * mid {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (lo * hi).sqrt()
}

#[test]
fn state_roundtrip_and_clone() {
    let mut pl = planner(plan_law(PlanKind::ExplicitTime), Feedback::Measured, 0.01);
    let mut st = vec![0.0; STATE_LEN];
    pl.save_state(&mut st).unwrap();
    assert_eq!(st[0], 0.0);
    pl.init(&base0(), &Vector6::repeat(0.83), &TaskParams::default())
        .unwrap();
    let meas = pl.forward_pose(&base0(), &Vector6::repeat(0.83));
    for k in 0..300 {
        pl.advance(k as f64 * H, H, &meas).unwrap();
    }
    let saved = pl.state_vec();
    let snap = pl.clone();
    let t = 0.3;
    let a = pl.outputs_at(t, &meas).unwrap();
    // a fresh planner loaded from the numbers gives the same outputs, bit for bit
    let mut other = Planner::new(pl.params().clone(), Params::default()).unwrap();
    other.load_state(&saved).unwrap();
    let b = other.outputs_at(t, &meas).unwrap();
    assert_eq!(a, b);
    // advancing the original does not change the clone
    pl.advance(t, 0.01, &meas).unwrap();
    let mut snap = snap;
    assert_eq!(snap.outputs_at(t, &meas).unwrap(), a);
    assert_ne!(pl.state_vec(), saved);
    // bad states are refused
    assert!(other.load_state(&saved[..STATE_LEN - 1]).is_err());
    let mut bad = saved.clone();
    bad[3] = f64::NAN;
    assert!(other.load_state(&bad).is_err());
    let mut params = PlannerParams::default();
    assert!(params.gains.set(PlanGain::M, 0.6));
    assert_eq!(
        Planner::new(params, Params::default())
            .unwrap_err()
            .to_string(),
        "planner gain m = 0.6 is out of range: expected 0 < m < 1/2"
    );
    // a planner parameter is named by its field, the key says which
    let params = PlannerParams {
        h_max: 0.0,
        ..PlannerParams::default()
    };
    let e = Planner::new(params, Params::default()).unwrap_err();
    assert_eq!(e, PlannerError::Param(PlannerParam::HMax, 0.0));
    assert_eq!(e.to_string(), "planner parameter h_max = 0 is out of range");
    assert_eq!(
        e.named(|_| "plan.h_max").to_string(),
        "planner parameter plan.h_max = 0 is out of range"
    );
    // a step of more internal steps than MAX_INTERNAL_STEPS
    let params = PlannerParams {
        h_max: 1e-9,
        ..PlannerParams::default()
    };
    let mut pl = Planner::new(params, Params::default()).unwrap();
    let q = Vector6::repeat(0.83);
    pl.init(&base0(), &q, &TaskParams::default()).unwrap();
    let meas = pl.forward_pose(&base0(), &q);
    let e = pl.advance(0.0, 0.01, &meas).unwrap_err();
    assert!(
        matches!(e, PlannerError::Steps(n) if n > MAX_INTERNAL_STEPS as f64),
        "{e}"
    );
    assert!(e
        .to_string()
        .starts_with("planner parameter h_max (internal steps per communication step) = "));
}

#[test]
fn advance_splits_into_internal_steps() {
    // one 10 ms step equals ten 1 ms steps (feedback 0)
    let mut a = planner(plan_law(PlanKind::ExplicitTime), Feedback::Model, 0.01);
    a.init(&base0(), &Vector6::repeat(0.83), &TaskParams::default())
        .unwrap();
    let mut b = a.clone();
    a.advance(1.0, 0.01, &base0()).unwrap();
    for i in 0..10 {
        b.advance(1.0 + i as f64 * 1e-3, 1e-3, &base0()).unwrap();
    }
    let d = (a.q_d().unwrap() - b.q_d().unwrap()).amax();
    assert!(d < 1e-12, "{d}");
}

#[test]
fn fast_dls_equals_svd_dls() {
    // J = U diag(sigma) V^T with sigma_min swept through eps: the LU path is
    // taken only above eps and agrees with the SVD there to rounding
    let eps = 0.01;
    let a = Matrix6::from_fn(|i, j| ((i * 7 + j * 3) as f64 * 0.37).sin());
    let b = Matrix6::from_fn(|i, j| ((i * 5 + j * 11) as f64 * 0.23).cos());
    let u = a.qr().q();
    let v = b.qr().q();
    let y = Vector6::new(0.3, -0.2, 0.1, 0.05, -0.4, 0.25);
    let (mut fast_taken, mut svd_taken) = (0, 0);
    for k in 0..=400 {
        let smin = eps * (0.5 + k as f64 / 400.0);
        let sigma = Vector6::new(1.3, 0.9, 0.5, 0.2, 0.05, smin);
        let j = u * Matrix6::from_diagonal(&sigma) * v.transpose();
        let (x_svd, s_svd) = dls_solve(&j, &y, 0.01, eps);
        let (x_fast, s_fast) = dls_solve_fast(&j, &y, 0.01, eps);
        assert!((s_svd - smin).abs() < 1e-12);
        assert!(
            (x_fast - x_svd).norm() <= 1e-11 * x_svd.norm(),
            "sigma_min {smin}: {}",
            (x_fast - x_svd).norm()
        );
        match s_fast {
            None => {
                assert!(smin > eps);
                fast_taken += 1;
            }
            Some(s) => {
                assert!((s - s_svd).abs() < 1e-14, "{s} vs {s_svd}");
                svd_taken += 1;
            }
        }
    }
    eprintln!("fast DLS: LU path {fast_taken}, eigen path {svd_taken} of 401");
    assert!(fast_taken > 150 && svd_taken > 150);
    // non-finite input: NaN, never a panic
    let mut bad = Matrix6::identity();
    bad[(2, 3)] = f64::NAN;
    assert!(dls_solve_fast(&bad, &y, 0.01, eps).0[0].is_nan());
}

#[test]
fn fast_dls_planner_run_equals_svd_run() {
    // the Table 2 task, 15 s: the FMU's path against the SVD at every step
    let svd = plan_table2(plan_law(PlanKind::ExplicitTime), 0.01, 0.83, 15.0);
    let mut pl = Planner::new(
        PlannerParams {
            report_sigma_min: false,
            ..planner(plan_law(PlanKind::ExplicitTime), Feedback::Model, 0.01)
                .params()
                .clone()
        },
        Params::default(),
    )
    .unwrap();
    pl.init(&base0(), &Vector6::repeat(0.83), &TaskParams::default())
        .unwrap();
    let fast = run_initialized(&mut pl, 15.0);
    let worst = svd
        .out
        .iter()
        .zip(&fast.out)
        .map(|(a, b)| (a.q_d - b.q_d).amax())
        .fold(0.0, f64::max);
    let skipped = fast.out.iter().filter(|o| o.sigma_min.is_nan()).count();
    eprintln!(
        "fast DLS over the Table 2 run: largest |q_d difference| {worst:.2e} rad; SVD skipped at {skipped} of {} points",
        fast.out.len()
    );
    assert!(worst < 1e-9 && skipped > 0);
}
