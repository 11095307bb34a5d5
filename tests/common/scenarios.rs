//! The plant's integration scenarios, shared by the accuracy tests and the
//! integrator benchmark: the robot at Table 2's pose (`q = 0.8` everywhere),
//! at rest, zero momentum, stepped at a fixed communication step with the joint
//! torque held over each step through the model's stepping entry point
//! ([`Simulation`], the plant FMU's own path).
//!
//! - held torque: `tau = K theta0` on the theta joints (the holding torque of
//!   the start pose) plus `30 sin(f t)` N m on them and `0.02 sin(f t)` N m on
//!   the phi joints, `f = 1 + 0.3 j` rad/s for joint `j`;
//! - free swing: no torque; the arm springs from the start pose and swings
//!   through straight.

use nalgebra::{Vector3, Vector6};
use spacerobot::model::integrate::{Settings, Solver};
use spacerobot::model::momentum::momentum;
use spacerobot::model::simulation::{Disturbance, Simulation, Start, StepError};
use spacerobot::model::{kinetic_energy, potential_energy, Model, Params};
use std::time::Instant;

/// What one run recorded at every communication point.
pub struct Record {
    pub t: Vec<f64>,
    /// Joint angles in the paper's coordinates (phi unwrapped as the plant does).
    pub q: Vec<Vector6<f64>>,
    /// End-effector position (m).
    pub ee: Vec<Vector3<f64>>,
    /// Largest |P| (kg m/s).
    pub p_max: f64,
    /// Largest |E(t) - E(0)| / E(0) (only meaningful without torque).
    pub energy_drift: f64,
    pub evaluations: u64,
    /// Velocity passes and configuration passes alone (modal method).
    pub partial: u64,
    pub configurations: u64,
    pub steps: u64,
    pub rejected: u64,
    /// Wall time of the integration calls (s).
    pub wall: f64,
}

/// Torque of the held-torque scenario at `t` (paper coordinates, N m).
pub fn held_torque(model: &Model, t: f64) -> Vector6<f64> {
    let mut u = Vector6::zeros();
    for j in 0..6 {
        let f = 1.0 + 0.3 * j as f64;
        u[j] = if j % 2 == 1 {
            model.stiffness * 0.8 + 30.0 * (f * t).sin()
        } else {
            0.02 * (f * t).sin()
        };
    }
    u
}

/// Steps the plant from Table 2's pose over `[0, t_end]` at communication
/// step `h`, the torque `torque(t_k)` held over each step (the model's
/// [`Simulation`], as the plant FMU steps it, `theta_reg = 1e-3`).
pub fn run(
    settings: &Settings,
    h: f64,
    t_end: f64,
    torque: &dyn Fn(&Model, f64) -> Vector6<f64>,
) -> Result<Record, StepError> {
    let q0 = Vector6::repeat(0.8);
    let mut sim = Simulation::new(Params::default(), 1e-3, *settings, &Start::at_rest(q0))
        .expect("valid start");
    let e0 = potential_energy(sim.model(), &sim.configuration());
    let n = (t_end / h).round() as usize;
    let mut rec = Record {
        t: vec![0.0],
        q: vec![q0],
        ee: vec![],
        p_max: 0.0,
        energy_drift: 0.0,
        evaluations: 0,
        partial: 0,
        configurations: 0,
        steps: 0,
        rejected: 0,
        wall: 0.0,
    };
    let observe = |sim: &mut Simulation, rec: &mut Record| {
        let cfg = sim.configuration();
        let nu = sim.nu();
        let (model, data) = sim.evaluate();
        rec.ee.push(data.frames[3].p);
        let (p, _) = momentum(&data.mass, &cfg.r0, &nu);
        rec.p_max = rec.p_max.max(p.norm());
        let e = kinetic_energy(&data.mass, &nu) + potential_energy(model, &cfg);
        rec.energy_drift = rec.energy_drift.max(((e - e0) / e0).abs());
    };
    observe(&mut sim, &mut rec);
    for k in 0..n {
        let t = k as f64 * h;
        let tau_q = torque(sim.model(), t);
        let start = Instant::now();
        let stats = sim.step(t, h, &tau_q, &Vector6::zeros(), &Disturbance::NONE)?;
        rec.wall += start.elapsed().as_secs_f64();
        rec.evaluations += stats.evaluations;
        rec.partial += stats.partial;
        rec.configurations += stats.configurations;
        rec.steps += stats.steps;
        rec.rejected += stats.rejected;
        rec.t.push((k + 1) as f64 * h);
        rec.q.push(sim.paper_state().0);
        observe(&mut sim, &mut rec);
    }
    Ok(rec)
}

/// The converged reference: RK4 at 2e-6 s.
pub fn converged() -> Settings {
    Settings {
        solver: Solver::Rk4,
        h_max: 2e-6,
        ..Settings::default()
    }
}

/// Largest joint-angle difference (phi wrapped to (-pi, pi]) and largest
/// end-effector distance between two records of the same time grid.
pub fn distance(a: &Record, b: &Record) -> (f64, f64) {
    let mut dq: f64 = 0.0;
    for (qa, qb) in a.q.iter().zip(&b.q) {
        for j in 0..6 {
            let mut d = qa[j] - qb[j];
            if j % 2 == 0 {
                d = (d + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
                    - std::f64::consts::PI;
            }
            dq = dq.max(d.abs());
        }
    }
    let de =
        a.ee.iter()
            .zip(&b.ee)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max);
    (dq, de)
}
