//! Shared helpers of the planner and tracker tests: planner runs, a
//! library-level plant loop (no FMI), and small statistics.
#![allow(dead_code)]

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use spacerobot::control::planner::{
    Feedback, PlanMethod, Planner, PlannerOutput, PlannerParams, Pose, TaskParams,
};
use spacerobot::model::Params;

/// Communication / sampling step of every loop here (s): the paper's 1 ms.
pub const H: f64 = 1e-3;

/// Base of the plant's default initial state (Table 2): origin, identity attitude.
pub fn base0() -> Pose {
    Pose::new(Vector3::zeros(), UnitQuaternion::identity())
}

/// A planner with the given method, feedback and `eps`, other parameters default.
pub fn planner(method: PlanMethod, feedback: Feedback, eps: f64) -> Planner {
    let p = PlannerParams {
        method,
        feedback,
        eps,
        ..PlannerParams::default()
    };
    Planner::new(p, Params::default()).expect("valid planner parameters")
}

/// One planner run with its own model (feedback 0): outputs at `t_k = k H`,
/// `k = 0..=n`.
pub struct PlanRun {
    pub out: Vec<PlannerOutput>,
}

impl PlanRun {
    pub fn t(k: usize) -> f64 {
        k as f64 * H
    }
    /// Largest `|qd_d,i|` over the run (rad/s).
    pub fn peak_joint_speed(&self) -> f64 {
        self.out.iter().map(|o| o.qd_d.amax()).fold(0.0, f64::max)
    }
    /// Time (s) and value of the smallest `sigma_min` of the run.
    pub fn sigma_min(&self) -> (f64, f64) {
        let mut best = (0.0, f64::INFINITY);
        for (k, o) in self.out.iter().enumerate() {
            if o.sigma_min < best.1 {
                best = (Self::t(k), o.sigma_min);
            }
        }
        best
    }
    pub fn last(&self) -> &PlannerOutput {
        self.out.last().unwrap()
    }
}

/// Runs an initialized planner with feedback 0 from `t = 0` to `t_end` at step `H`.
pub fn run_initialized(pl: &mut Planner, t_end: f64) -> PlanRun {
    let n = (t_end / H).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    let dummy = base0();
    for k in 0..=n {
        let t = PlanRun::t(k);
        out.push(pl.outputs_at(t, &dummy).expect("planner output"));
        if k < n {
            pl.advance(t, H, &dummy).expect("planner step");
        }
    }
    PlanRun { out }
}

/// The Table 2 task planned with the planner's own model from joint angles `q0`.
pub fn plan_table2(method: PlanMethod, eps: f64, q0: f64, t_end: f64) -> PlanRun {
    let mut pl = planner(method, Feedback::Model, eps);
    pl.init(&base0(), &Vector6::repeat(q0), &TaskParams::default())
        .expect("init");
    run_initialized(&mut pl, t_end)
}
