//! Shared helpers of the planner and tracker tests: planner runs, a
//! library-level closed loop (no FMI) around the model's stepping entry point
//! ([`Simulation`]), and small statistics.
#![allow(dead_code)]

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use spacerobot::control::laws::registry::{planning_law, tracking_law};
pub use spacerobot::control::laws::registry::{PlanKind, TrackKind};
use spacerobot::control::planner::{
    Feedback, PlanMethod, Planner, PlannerOutput, PlannerParams, Pose, TaskParams,
};
use spacerobot::model::Params;

/// The planning law `kind`.
pub fn plan_law(kind: PlanKind) -> PlanMethod {
    planning_law(kind).expect("a registered planning law")
}

/// The tracking law `kind`.
pub fn track_law(kind: TrackKind) -> TrackMethod {
    tracking_law(kind).expect("a registered tracking law")
}

/// Communication / sampling step of every loop here (s): the paper's 1 ms.
pub const H: f64 = 1e-3;

/// Base of the plant's default initial state (Table 2): origin, identity attitude.
pub fn base0() -> Pose {
    Pose::new(Vector3::zeros(), UnitQuaternion::identity())
}

/// A planner with the given method, feedback and `eps`, other parameters
/// default, reporting `sigma_min` at every evaluation (the SVD path).
pub fn planner(method: PlanMethod, feedback: Feedback, eps: f64) -> Planner {
    let p = PlannerParams {
        method,
        feedback,
        eps,
        report_sigma_min: true,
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

// ---------------------------------------------------------------------------
// Library-level closed loop (no FMI): the plant, the disturbance, the loop.

use spacerobot::control::tracker::{BaseState, Previous, TrackMethod, Tracker, TrackerParams};
use spacerobot::model::coords::bending_from_paper;
use spacerobot::model::integrate::{Settings, Solver};
use spacerobot::model::simulation::{Disturbance, Simulation, Start};
use std::sync::OnceLock;

/// The paper's disturbance `D = amp (sin t + r)` (eq. 71) with seed `seed`:
/// the plant FMU's own counter-hash disturbance, from `t_start = 0`.
pub fn disturbance(amp: f64, seed: u64) -> Disturbance {
    Disturbance {
        amp,
        seed: seed as i32,
        t_start: 0.0,
    }
}

/// The plant, as the plant FMU steps it: at rest (zero momentum) at joint
/// angles `q0`, base at the origin, integrated by `solver` with internal step
/// `h_max`, the `phi` force regularized by `theta_reg`.
pub fn plant(q0: &Vector6<f64>, solver: Solver, h_max: f64, theta_reg: f64) -> Simulation {
    let settings = Settings {
        solver,
        h_max,
        ..Settings::default()
    };
    Simulation::new(Params::default(), theta_reg, settings, &Start::at_rest(*q0))
        .expect("valid plant start")
}

/// Measured joint and base state.
#[derive(Clone, Copy, Debug)]
pub struct Meas {
    pub q: Vector6<f64>,
    pub qd: Vector6<f64>,
    pub base: BaseState,
}

/// What the plant's outputs report: `(q, qd)` in paper coordinates and the base.
pub fn measure(plant: &Simulation) -> Meas {
    let (q, qd) = plant.paper_state();
    Meas {
        q,
        qd,
        base: BaseState::of(plant),
    }
}

/// Section 7.2's planned path: from `plan.q_start = 0.8` with the planner's own
/// model (feedback 0), explicit-time method, default parameters, 15 s at 1 ms.
pub fn planned_path() -> &'static PlanRun {
    static PATH: OnceLock<PlanRun> = OnceLock::new();
    PATH.get_or_init(|| plan_table2(plan_law(PlanKind::ExplicitTime), 0.01, 0.8, 15.0))
}

/// Record of one closed-loop run, sampled at every `t_k = k H`.
pub struct LoopRun {
    /// joint error norm `||q - q_d||` (phi wrapped)
    pub e: Vec<f64>,
    /// shape error `||x(q) - x(q_d)||` in bending coordinates (representation-free)
    pub e_x: Vec<f64>,
    /// sliding variable norm
    pub s: Vec<f64>,
    /// `max_i |u_i|`
    pub u_abs: Vec<f64>,
    /// `max_i |A_q (v - qdd_d)|_i`
    pub feedback: Vec<f64>,
    /// `max_i |u_i(t_k) - u_i(t_{k-1})|`
    pub du: Vec<f64>,
}

impl LoopRun {
    pub fn at(&self, t: f64) -> usize {
        (t / H).round() as usize
    }
    /// First time after which `x` stays below `bound` to the end (s), if any.
    pub fn settle(x: &[f64], bound: f64) -> Option<f64> {
        let last_bad = x.iter().rposition(|v| *v >= bound);
        match last_bad {
            None => Some(0.0),
            Some(k) if k + 1 < x.len() => Some((k + 1) as f64 * H),
            _ => None,
        }
    }
    pub fn peak(x: &[f64], from: f64, to: f64) -> f64 {
        let (a, b) = ((from / H).round() as usize, (to / H).round() as usize);
        x[a..=b.min(x.len() - 1)]
            .iter()
            .cloned()
            .fold(0.0, f64::max)
    }
    pub fn rms(x: &[f64], from: f64, to: f64) -> f64 {
        let (a, b) = ((from / H).round() as usize, (to / H).round() as usize);
        let s = &x[a..=b.min(x.len() - 1)];
        (s.iter().map(|v| v * v).sum::<f64>() / s.len() as f64).sqrt()
    }
}

/// Tracker parameters for a method with robust gain `k` and `zoh_comp`.
pub fn tracker_params(method: TrackMethod, k: f64, zoh_comp: bool) -> TrackerParams {
    TrackerParams {
        method,
        k,
        zoh_comp,
        ..TrackerParams::default()
    }
}

/// Robot starting at `q = 0.83` (at rest) tracking [`planned_path`] to `t_end`:
/// sampled every `H`, torque held over each step, plant integrated by
/// `solver` with internal step `h_max`; `dist`: the disturbance's
/// `(amp, seed)`.
pub fn closed_loop(
    tp: TrackerParams,
    solver: Solver,
    h_max: f64,
    t_end: f64,
    dist: Option<(f64, u64)>,
) -> LoopRun {
    let path = planned_path();
    let mut tr = Tracker::new(tp, Params::default()).unwrap();
    let mut plant = plant(&Vector6::repeat(0.83), solver, h_max, tr.params().theta_reg);
    let dist = dist.map_or(Disturbance::NONE, |(amp, seed)| disturbance(amp, seed));
    let n = (t_end / H).round() as usize;
    let mut run = LoopRun {
        e: Vec::with_capacity(n + 1),
        e_x: Vec::with_capacity(n + 1),
        s: Vec::with_capacity(n + 1),
        u_abs: Vec::with_capacity(n + 1),
        feedback: Vec::with_capacity(n + 1),
        du: Vec::with_capacity(n + 1),
    };
    let mut u_prev: Option<Vector6<f64>> = None;
    let mut prev = Previous::first(H);
    for k in 0..=n {
        let t = k as f64 * H;
        let m = measure(&plant);
        let p = &path.out[k];
        let o = tr
            .evaluate(&m.q, &m.qd, &m.base, &p.q_d, &p.qd_d, &p.qdd_d, &prev)
            .expect("tracker");
        prev = Previous::after(m.q, H);
        run.e.push(o.e.norm());
        run.e_x
            .push((bending_from_paper(&m.q) - bending_from_paper(&p.q_d)).norm());
        run.s.push(o.s.norm());
        run.u_abs.push(o.u.amax());
        run.feedback.push(o.feedback.amax());
        run.du.push(u_prev.map_or(0.0, |up| (o.u - up).amax()));
        u_prev = Some(o.u);
        if k < n {
            plant
                .step(t, H, &o.u, &Vector6::zeros(), &dist)
                .expect("plant step");
        }
    }
    run
}

// ---------------------------------------------------------------------------
// The combined scenario (Section 7.3) at library level: planner with
// measured pose feedback and tracker, Gauss-Seidel at 1 ms.

use spacerobot::control::Coords;
use spacerobot::model::coords::force_to_bending;
use spacerobot::model::so3;

/// Every sample of a combined run.
pub struct CombinedRun {
    pub out: Vec<PlannerOutput>,
    /// `max_i |x(q) - x_d|_i` (rad), measured against the planner's `x_d`.
    pub e_x: Vec<f64>,
    /// `max_i |q - q_d|_i` (rad, phi wrapped; the paper's joint error).
    pub e_q: Vec<f64>,
    /// `max_i |feedback|_i` (N m).
    pub feedback: Vec<f64>,
    /// Measured `theta3` (rad).
    pub theta3: Vec<f64>,
    /// How much of the force the tracker means the plant misses: per
    /// segment `|f_applied - f_meant| / |f_meant|`, the largest. `f_meant`:
    /// the command without its `phi_comp` factor mapped with the exact
    /// `1/theta` (the `J_x^-T` of `u = J_x^T f_x`, so `f_x` itself under
    /// `ctrl.coords = bending`); `f_applied`: the command as the plant maps
    /// it (`theta_reg`).
    pub force_err: Vec<f64>,
    /// The same, absolute: `max |f_applied - f_meant|` (N m).
    pub force_miss: Vec<f64>,
}

/// The measured end-effector pose of a plant.
pub fn ee_pose(plant: &mut Simulation) -> Pose {
    let (_, data) = plant.evaluate();
    let ee = data.frames[3];
    Pose::new(ee.p, so3::quat_from_rotation_matrix(&ee.r))
}

/// Section 7.3's loop: the plant at rest at `q = 0.8` (its default start),
/// explicit Euler at the 1 ms step (the paper's scheme, `zoh_comp = false`),
/// the explicit-time planner with measured pose feedback (coordinates
/// `plan`) and tracker (coordinates `ctrl`), every other parameter default,
/// to `t_end`.
pub fn combined(plan: Coords, ctrl: Coords, t_end: f64) -> CombinedRun {
    let pp = PlannerParams {
        coords: plan,
        report_sigma_min: true,
        ..PlannerParams::default()
    };
    let tp = TrackerParams {
        coords: ctrl,
        zoh_comp: false,
        ..TrackerParams::default()
    };
    let theta_reg = tp.theta_reg;
    let mut pl = Planner::new(pp, Params::default()).unwrap();
    let mut tr = Tracker::new(tp, Params::default()).unwrap();
    let mut sim = plant(&Vector6::repeat(0.8), Solver::Euler, H, theta_reg);
    let m0 = measure(&sim);
    pl.init(
        &Pose::new(m0.base.r, m0.base.q),
        &m0.q,
        &TaskParams::default(),
    )
    .unwrap();
    let n = (t_end / H).round() as usize;
    let mut run = CombinedRun {
        out: Vec::with_capacity(n + 1),
        e_x: Vec::with_capacity(n + 1),
        e_q: Vec::with_capacity(n + 1),
        feedback: Vec::with_capacity(n + 1),
        theta3: Vec::with_capacity(n + 1),
        force_err: Vec::with_capacity(n + 1),
        force_miss: Vec::with_capacity(n + 1),
    };
    let mut prev = Previous::first(H);
    for k in 0..=n {
        let t = k as f64 * H;
        let m = measure(&sim);
        let ee = ee_pose(&mut sim);
        let po = pl.outputs_at(t, &ee).expect("planner output");
        let o = match ctrl {
            Coords::Paper => tr.evaluate(&m.q, &m.qd, &m.base, &po.q_d, &po.qd_d, &po.qdd_d, &prev),
            Coords::Bending => {
                tr.evaluate_x(&m.q, &m.qd, &m.base, &po.x_d, &po.xd_d, &po.xdd_d, &prev)
            }
        }
        .expect("tracker");
        prev = Previous::after(m.q, H);
        let x = bending_from_paper(&m.q);
        run.e_x.push((x - po.x_d).amax());
        let (q_d, _, _) = spacerobot::model::coords::align_desired(&po.q_d, &po.qd_d, &po.qdd_d);
        let mut eq = m.q - q_d;
        for i in 0..3 {
            eq[2 * i] = (eq[2 * i] + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
                - std::f64::consts::PI;
        }
        run.e_q.push(eq.amax());
        run.feedback.push(o.feedback.amax());
        run.theta3.push(m.q[5]);
        // what the plant applies against what the tracker meant (the
        // command's phi entries without the phi_comp factor are theta f_t)
        let phi = sim.phi_last();
        let applied = force_to_bending(&x, &o.u, &phi, theta_reg);
        let mut u_raw = o.u;
        for i in 0..3 {
            let tc = m.q[2 * i + 1].abs().max(10.0 * theta_reg);
            u_raw[2 * i] /= (tc * tc + theta_reg * theta_reg) / (tc * tc);
        }
        let meant = force_to_bending(&x, &u_raw, &phi, 0.0);
        let mut worst: f64 = 0.0;
        let mut miss: f64 = 0.0;
        for i in 0..3 {
            let d = ((applied[2 * i] - meant[2 * i]).powi(2)
                + (applied[2 * i + 1] - meant[2 * i + 1]).powi(2))
            .sqrt();
            let r = (meant[2 * i].powi(2) + meant[2 * i + 1].powi(2)).sqrt();
            miss = miss.max(d);
            if r > 0.0 {
                worst = worst.max(d / r);
            }
        }
        run.force_err.push(worst);
        run.force_miss.push(miss);
        run.out.push(po);
        if k < n {
            sim.step(t, H, &o.u, &Vector6::zeros(), &Disturbance::NONE)
                .expect("plant step");
            pl.advance(t, H, &ee).expect("planner step");
        }
    }
    run
}
