//! The combined scenario (Section 7.3) closed at library level with the
//! planner and the tracker each in the paper's or in bending coordinates
//! (`PlannerParams::coords`, `TrackerParams::coords`; docs/model.md
//! section 5, "Tracking in bending coordinates").
//!
//! `cargo run --release --example bending_tracker`
//!
//! The loop (tests/common_control `combined`): plant at rest at `q = 0.8`,
//! explicit Euler at 1 ms (the paper's scheme, `ctrl.zoh_comp = false`),
//! explicit-time planner with measured pose feedback and explicit-time
//! tracker, Gauss-Seidel at 1 ms, 15 s, no disturbance. Columns: peak
//! `|xd_d|`, `|xdd_d|` (largest entry), the time with damping active
//! (`sigma_min < plan.eps`), the first time `||e_pose|| < 1e-6` and the
//! largest position (m) and attitude (deg) errors from then on (the loop
//! starts at the task's start: 0 s) and on [5, 15] s (past the Table 2
//! start's damped window), peak feedback
//! torque `|A (v - qdd_d)|` (N m, after 0.1 s, and over the crossing window
//! 6.5-8.5 s), peak joint tracking error in `x` (`|x(q) - x_d|`, rad) and in
//! `q` (`|q - q_d|`, `phi` wrapped) after 2 Tc = 5 s, the smallest measured
//! `theta3`, and the largest share of the tracker's force the plant's
//! `theta_reg` regularization drops (per segment `|f_applied - f_meant| / |f_meant|`,
//! and the absolute `|f_applied - f_meant|`).

#[path = "../tests/common_control/mod.rs"]
mod common_control;

use common_control::{combined, CombinedRun, H};
use spacerobot::control::Coords;

const TOL: f64 = 1e-6;

fn peak(x: &[f64], from: f64, to: f64) -> f64 {
    let (a, b) = ((from / H).round() as usize, (to / H).round() as usize);
    x[a..=b.min(x.len() - 1)]
        .iter()
        .cloned()
        .fold(0.0, f64::max)
}

fn row(plan: Coords, ctrl: Coords, r: &CombinedRun) {
    let out = &r.out;
    let amax = |f: &dyn Fn(&spacerobot::control::planner::PlannerOutput) -> f64| {
        out.iter().map(f).fold(0.0, f64::max)
    };
    let eps = spacerobot::control::planner::PlannerParams::default().eps;
    let damped = out.iter().filter(|o| o.sigma_min < eps).count() as f64 * H;
    let kc = out.iter().position(|o| o.e_pose.norm() < TOL);
    let after = kc.map_or(&out[..0], |k| &out[k..]);
    let pos = after.iter().map(|o| o.err_pos).fold(0.0, f64::max);
    let att = after
        .iter()
        .map(|o| o.err_att.to_degrees())
        .fold(0.0, f64::max);
    let t_end = (out.len() - 1) as f64 * H;
    let late = &out[(5.0 / H).round() as usize..];
    let late_pos = late.iter().map(|o| o.err_pos).fold(0.0, f64::max);
    let late_att = late
        .iter()
        .map(|o| o.err_att.to_degrees())
        .fold(0.0, f64::max);
    let th3 = r.theta3.iter().cloned().fold(f64::INFINITY, f64::min);
    println!(
        "| {plan:?} | {ctrl:?} | {:.3} | {:.3} | {:.3} | {} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} ({:.2e} N m) |",
        amax(&|o| o.xd_d.amax()),
        amax(&|o| o.xdd_d.amax()),
        damped,
        kc.map_or("never".into(), |k| format!("{:.3}", k as f64 * H)),
        pos,
        att,
        late_pos,
        late_att,
        peak(&r.feedback, 0.1, t_end),
        peak(&r.feedback, 6.5, 8.5),
        peak(&r.e_x, 5.0, t_end),
        peak(&r.e_q, 5.0, t_end),
        r.e_x.last().unwrap(),
        th3,
        peak(&r.force_err, 0.0, t_end),
        peak(&r.force_miss, 0.0, t_end),
    );
}

fn main() {
    println!("combined scenario, library loop: Euler plant at 1 ms from q = 0.8, explicit-time planner (measured pose) and tracker (zoh_comp false), 15 s");
    println!();
    println!("| plan | ctrl | peak \\|xd_d\\| | peak \\|xdd_d\\| | damped (s) | conv. (s) | max pos. err. after (m) | max att. err. after (deg) | max pos. err. on [5, 15] s (m) | max att. err. on [5, 15] s (deg) | peak feedback (N m) | peak feedback 6.5-8.5 s | peak \\|x - x_d\\| after 5 s | peak \\|q - q_d\\| after 5 s | \\|x - x_d\\| at 15 s | min theta3 | max force share dropped |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (plan, ctrl) in [
        (Coords::Paper, Coords::Paper),
        (Coords::Bending, Coords::Bending),
        (Coords::Paper, Coords::Bending),
        (Coords::Bending, Coords::Paper),
    ] {
        let r = combined(plan, ctrl, 15.0);
        row(plan, ctrl, &r);
    }
}
