//! The planner alone, in the paper's coordinates and in bending coordinates
//! (`PlannerParams::coords`), on the Table 2 task (goal and timing of the
//! combined scenario; docs/model.md section 5, "Planning in bending
//! coordinates").
//!
//! `cargo run --release --example bending_planner [EPS]` (`plan.eps`,
//! default 0.01)
//!
//! Each run: the planner with its own kinematic model (`plan.feedback = 0`,
//! the pose in the error is the planner model's), every other parameter at
//! its default (explicit-time law, `lambda_max = 0.01`, `eps` = 0.01 or the
//! argument, `h_max` = 1 ms),
//! outputs sampled and the planner advanced every 1 ms for 15 s, the SVD taken
//! at every evaluation (so `sigma_min` is known everywhere). Scenarios:
//!
//! * `a 0.8`: the combined scenario's planner start (the plant's default
//!   `q_start` = 0.8 rad all, the task planned from `plan.q_start` = 0.8: no
//!   initial error); segment 3 passes through straight near 7.4 s;
//! * `a 0.83`: the same with the model at 0.83 (Section 7.1's initial error);
//! * `b`: the model at the Table 2 start with segment 3 straight
//!   (`theta3 = 0`), the task from 0.8 (an initial error), same goal;
//! * `b qs`: the same with the task also starting there (`plan.q_start` with
//!   `theta3 = 0`: no initial error);
//! * `c`: the fully straight arm `q = 0`, task from 0.8 (report only);
//! * `c qs`: `q = 0` and the task starting there.
//!
//! Columns: peak `|xd_d|` and `|xdd_d|` (largest entry, rad/s and rad/s^2),
//! peak `|phi rate|` of the `q_d` output (largest of `phidot_1..3`, for
//! information), the time with damping active (`sigma_min < eps`, i.e.
//! `lambda > 0`; count of 1 ms samples times 1 ms) with its first and last
//! sample, the smallest `sigma_min` of the run and its time, the first time
//! `||e|| < 1e-6` ("conv."), the largest position error (m) and attitude
//! error (deg) from then to the end, the final `||e||`, and the largest
//! `|x(q_d) - x_d|` (the outputs' consistency).

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use spacerobot::control::planner::{
    Feedback, Planner, PlannerOutput, PlannerParams, Pose, TaskParams,
};
use spacerobot::control::Coords;
use spacerobot::model::coords::bending_from_paper;
use spacerobot::model::Params;

const H: f64 = 1e-3;
const T_END: f64 = 15.0;
const TOL: f64 = 1e-6;
/// Start of the late window (s): segment 3's straight crossing (about 7.4 s)
/// and after, past the damped window of the Table 2 start.
const LATE: f64 = 5.0;
/// Sampling of the `sigma_min` series (s).
const SERIES_DT: f64 = 0.5;

struct Row {
    peak_xd: f64,
    peak_xdd: f64,
    peak_phid: f64,
    damped: f64,
    damped_span: Option<(f64, f64)>,
    smin: (f64, f64),
    conv: Option<f64>,
    pos_after: f64,
    att_after_deg: f64,
    final_e: f64,
    consistency: f64,
    theta3_min: (f64, f64),
    late_pos: f64,
    late_smin: f64,
    smin_series: Vec<f64>,
}

fn run(coords: Coords, q_meas: &Vector6<f64>, q_start: &Vector6<f64>, eps: f64) -> Row {
    let params = PlannerParams {
        feedback: Feedback::Model,
        coords,
        eps,
        q_start: *q_start,
        report_sigma_min: true,
        ..PlannerParams::default()
    };
    let mut pl = Planner::new(params, Params::default()).expect("planner");
    let base = Pose::new(Vector3::zeros(), UnitQuaternion::identity());
    pl.init(&base, q_meas, &TaskParams::default())
        .expect("init");
    let n = (T_END / H).round() as usize;
    let mut out: Vec<PlannerOutput> = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let t = k as f64 * H;
        out.push(pl.outputs_at(t, &base).expect("planner output"));
        if k < n {
            pl.advance(t, H, &base).expect("planner step");
        }
    }
    let t = |k: usize| k as f64 * H;
    let amax = |f: &dyn Fn(&PlannerOutput) -> f64| out.iter().map(f).fold(0.0, f64::max);
    let damped: Vec<usize> = (0..out.len()).filter(|&k| out[k].sigma_min < eps).collect();
    let mut smin = (0.0, f64::INFINITY);
    for (k, o) in out.iter().enumerate() {
        if o.sigma_min < smin.1 {
            smin = (t(k), o.sigma_min);
        }
    }
    let kc = out.iter().position(|o| o.e_pose.norm() < TOL);
    let late = &out[(LATE / H).round() as usize..];
    let mut theta3_min = (0.0, f64::INFINITY);
    for (k, o) in out.iter().enumerate() {
        if o.q_d[5] < theta3_min.1 {
            theta3_min = (t(k), o.q_d[5]);
        }
    }
    let after = kc.map_or(&out[..0], |k| &out[k..]);
    Row {
        peak_xd: amax(&|o| o.xd_d.amax()),
        peak_xdd: amax(&|o| o.xdd_d.amax()),
        peak_phid: amax(&|o| o.qd_d[0].abs().max(o.qd_d[2].abs()).max(o.qd_d[4].abs())),
        damped: damped.len() as f64 * H,
        damped_span: damped.first().map(|&a| (t(a), t(*damped.last().unwrap()))),
        smin,
        conv: kc.map(t),
        pos_after: after.iter().map(|o| o.err_pos).fold(0.0, f64::max),
        att_after_deg: after
            .iter()
            .map(|o| o.err_att.to_degrees())
            .fold(0.0, f64::max),
        final_e: out.last().unwrap().e_pose.norm(),
        consistency: amax(&|o| (bending_from_paper(&o.q_d) - o.x_d).amax()),
        theta3_min,
        late_pos: late.iter().map(|o| o.err_pos).fold(0.0, f64::max),
        late_smin: late
            .iter()
            .map(|o| o.sigma_min)
            .fold(f64::INFINITY, f64::min),
        smin_series: out
            .iter()
            .step_by((SERIES_DT / H).round() as usize)
            .map(|o| o.sigma_min)
            .collect(),
    }
}

fn main() {
    let eps: f64 = std::env::args()
        .nth(1)
        .map_or(PlannerParams::default().eps, |s| s.parse().expect("eps"));
    let table2 = Vector6::repeat(0.8);
    let mut seg3_straight = table2;
    seg3_straight[5] = 0.0;
    let straight = Vector6::zeros();
    let scenarios: [(&str, Vector6<f64>, Vector6<f64>); 6] = [
        ("a 0.8", table2, table2),
        ("a 0.83", Vector6::repeat(0.83), table2),
        ("b", seg3_straight, table2),
        ("b qs", seg3_straight, seg3_straight),
        ("c", straight, table2),
        ("c qs", straight, straight),
    ];
    println!(
        "planner alone (own model), explicit-time, lambda_max = 0.01, eps = {eps}, 1 ms, 15 s; conv.: first ||e|| < {TOL:e}"
    );
    println!();
    println!(
        "| scenario | coords | peak \\|xd_d\\| | peak \\|xdd_d\\| | peak \\|phid\\| | min theta3 (at s) | damped (s) | damped from-to (s) | min sigma_min (at s) | min sigma_min on [{LATE}, 15] s | conv. (s) | max pos. err. after (m) | max att. err. after (deg) | max pos. err. on [{LATE}, 15] s (m) | final \\|\\|e\\|\\| | max \\|x(q_d) - x_d\\| |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut series = Vec::new();
    for (name, q_meas, q_start) in &scenarios {
        for coords in [Coords::Paper, Coords::Bending] {
            let r = run(coords, q_meas, q_start, eps);
            let span = r
                .damped_span
                .map_or("-".to_string(), |(a, b)| format!("{a:.3}-{b:.3}"));
            let conv = r.conv.map_or("never".to_string(), |t| format!("{t:.3}"));
            let after = |v: f64| {
                if r.conv.is_some() {
                    format!("{v:.2e}")
                } else {
                    "-".to_string()
                }
            };
            println!(
                "| {name} | {coords:?} | {:.3} | {:.3} | {:.3} | {:.2e} ({:.3}) | {:.3} | {span} | {:.2e} ({:.3}) | {:.2e} | {conv} | {} | {} | {:.2e} | {:.2e} | {:.1e} |",
                r.peak_xd,
                r.peak_xdd,
                r.peak_phid,
                r.theta3_min.1,
                r.theta3_min.0,
                r.damped,
                r.smin.1,
                r.smin.0,
                r.late_smin,
                after(r.pos_after),
                after(r.att_after_deg),
                r.late_pos,
                r.final_e,
                r.consistency,
            );
            series.push((format!("{name} {coords:?}"), r.smin_series));
        }
    }
    println!();
    println!("sigma_min of J = J_e J_g over time (every {SERIES_DT} s)");
    println!();
    let head: Vec<&str> = series.iter().map(|s| s.0.as_str()).collect();
    println!("| t (s) | {} |", head.join(" | "));
    println!("|---|{}", "---|".repeat(head.len()));
    for k in 0..series[0].1.len() {
        let vals: Vec<String> = series.iter().map(|s| format!("{:.2e}", s.1[k])).collect();
        println!("| {:.1} | {} |", k as f64 * SERIES_DT, vals.join(" | "));
    }
}
