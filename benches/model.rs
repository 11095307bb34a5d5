//! Speed of the robot model at the paper's parameters: one full dynamics
//! evaluation (M, velocity-product term, Cholesky solve) by the reference
//! (kinematics with all body Jacobians, summed body by body) and by the
//! composite-inertia recursion on the same states, each a new
//! configuration, with their ratio; the velocity terms alone; and one 1 ms
//! RK4 plant step (the model's stepping entry
//! point, `Simulation::step`) at rest, one 1 ms step of the default (modal)
//! integrator on a moving state, plus the heap allocations each makes
//! (counted by a wrapping global allocator; the target is zero). Model
//! Exchange (the plant FMU's model code, no C ABI): one state derivative
//! (`fmi2SetContinuousStates` + `fmi2GetDerivatives`), one directional
//! derivative column of the state derivatives, and the full Jacobian of
//! the state derivatives and the Real outputs with respect to the 19 states
//! and 12 inputs (31 columns), each also as a multiple of one dynamics
//! evaluation.
//!
//! Run: `cargo bench --bench model`

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use spacerobot::model::coords::bending_from_paper;
use spacerobot::model::integrate::{Settings, Solver, Stats};
use spacerobot::model::simulation::{Disturbance, Simulation, Start};
use spacerobot::model::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use spacerobot::fmi::ModelLog;

/// The plant's messages are not measured.
struct NoLog;

impl ModelLog for NoLog {
    fn warning(&mut self, _: &str) {}
    fn event(&mut self, _: &str) {}
    fn integrator(&mut self, _: std::fmt::Arguments<'_>) {}
}

/// Model Exchange costs (seconds): one state derivative at a new state,
/// one directional-derivative column of the state derivatives (averaged
/// over the 31 knowns) and one full Jacobian of the state derivatives and
/// every Real output (31 columns).
fn model_exchange_costs() -> (f64, f64, f64) {
    let md = spacerobot::fmus::plant::description();
    let mut m = spacerobot::fmus::plant::instantiate();
    m.set_model_exchange();
    m.setup_experiment(None, 0.0, None);
    m.exit_initialization_mode(&mut NoLog).unwrap();
    let nx = m.continuous_states();
    let mut z0 = vec![0.0; nx];
    m.get_continuous_states(&mut z0).unwrap();
    let moving = |k: usize| -> Vec<f64> {
        let mut z = z0.clone();
        for j in 0..6 {
            z[6 + j] = 0.1 * ((k + j) as f64).sin();
        }
        z
    };
    let zs: Vec<Vec<f64>> = (0..16).map(moving).collect();
    let vr = |i: usize| md.variables[i - 1].value_reference;
    let ms = &md.model_structure;
    let ders: Vec<u32> = ms.derivatives.iter().map(|u| vr(u.index)).collect();
    let mut knowns: Vec<u32> = ms.states.iter().map(|&i| vr(i)).collect();
    knowns.extend(
        md.variables
            .iter()
            .filter(|v| v.causality == model_description::Causality::Input)
            .map(|v| v.value_reference),
    );
    let mut all = ders.clone();
    all.extend(
        md.variables
            .iter()
            .filter(|v| {
                v.causality == model_description::Causality::Output
                    && matches!(v.var_type, model_description::VarType::Real { .. })
            })
            .map(|v| v.value_reference),
    );
    let mut dz = vec![0.0; nx];
    let n = 2_000;
    let mut der = Vec::with_capacity(7);
    for _ in 0..7 {
        let t = Instant::now();
        for i in 0..n {
            m.set_continuous_states(&zs[i % zs.len()]).unwrap();
            m.get_derivatives(&mut dz).unwrap();
        }
        der.push(t.elapsed().as_secs_f64() / n as f64);
    }
    let mut out = vec![0.0; all.len()];
    let (mut col, mut full) = (Vec::with_capacity(7), Vec::with_capacity(7));
    let rounds = 40;
    for _ in 0..7 {
        let t = Instant::now();
        for i in 0..rounds {
            m.set_continuous_states(&zs[i % zs.len()]).unwrap();
            for k in &knowns {
                m.directional_derivative(&ders, &[*k], &[1.0], &mut out[..ders.len()])
                    .unwrap();
            }
        }
        col.push(t.elapsed().as_secs_f64() / (rounds * knowns.len()) as f64);
        let t = Instant::now();
        for i in 0..rounds {
            m.set_continuous_states(&zs[i % zs.len()]).unwrap();
            for k in &knowns {
                m.directional_derivative(&all, &[*k], &[1.0], &mut out)
                    .unwrap();
            }
        }
        full.push(t.elapsed().as_secs_f64() / rounds as f64);
    }
    (median(der), median(col), median(full))
}

struct Counting;
static ALLOCS: AtomicU64 = AtomicU64::new(0);
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        System.dealloc(p, l)
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

/// `n` states near the paper's pose (all angles 0.8 rad, each perturbed),
/// each with its own configuration, joint rates and base twist.
fn states(n: usize) -> Vec<(Configuration, Vector12)> {
    (0..n)
        .map(|j| {
            let f = j as f64;
            let mut q = Vector6::repeat(0.8);
            for k in 0..6 {
                q[k] += 0.3 * (1.7 * f + k as f64).sin();
            }
            let x = bending_from_paper(&q);
            let axis = Vector3::new((0.3 * f).sin(), (0.5 * f).cos(), 0.2);
            let cfg = Configuration::new(
                Vector3::new(0.01 * f, 0.0, 0.0),
                UnitQuaternion::from_scaled_axis(axis),
                x,
            );
            let mut nu = Vector12::zeros();
            for k in 0..12 {
                nu[k] = 0.1 * (k as f64 + 1.0 + f).sin();
            }
            (cfg, nu)
        })
        .collect()
}

type Dynamics = fn(
    &Model,
    &mut Data,
    &Configuration,
    &Vector12,
    &Vector6<f64>,
    &Vector6<f64>,
) -> Result<Vector12, dynamics::DynamicsError>;

/// Seconds per evaluation of `f` over `states` (each a new configuration),
/// one round of `n` evaluations.
fn round(
    f: Dynamics,
    model: &Model,
    data: &mut Data,
    states: &[(Configuration, Vector12)],
    n: usize,
) -> f64 {
    let zero = Vector6::zeros();
    let t = Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        let (cfg, nu) = &states[i % states.len()];
        let tau = cfg.x * model.stiffness;
        acc += f(model, data, cfg, nu, &tau, &zero).unwrap()[6];
    }
    std::hint::black_box(acc);
    t.elapsed().as_secs_f64() / n as f64
}

fn main() {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    let states = states(64);
    let n = 20_000;
    // the reference (body by body) and the composite-inertia recursion on
    // the same states, rounds interleaved
    let (mut evals_ref, mut evals) = (Vec::with_capacity(7), Vec::with_capacity(7));
    let mut data_ref = Data::new(&model);
    let a0 = ALLOCS.load(Ordering::Relaxed);
    for _ in 0..7 {
        evals_ref.push(round(
            dynamics::reference::forward_dynamics,
            &model,
            &mut data_ref,
            &states,
            n,
        ));
        evals.push(round(forward_dynamics, &model, &mut data, &states, n));
    }
    let a_eval = ALLOCS.load(Ordering::Relaxed) - a0;
    // C nu alone: a new nu at the configuration the data holds
    let mut vel = Vec::with_capacity(7);
    let (cfg, _) = states[0];
    for _ in 0..7 {
        let t = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            let nu = &states[i % states.len()].1;
            acc += dynamics_terms(&model, &mut data, &cfg, nu).1[6];
        }
        std::hint::black_box(acc);
        vel.push(t.elapsed().as_secs_f64() / n as f64);
    }
    // C nu by the velocity forms: at each new configuration its pass alone,
    // then the pass with the forms' build and one use; then the forms
    // alone for new nu at a configuration held
    let (mut conf, mut forms_build, mut forms_vel) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..7 {
        let per_state = |f: &mut dyn FnMut(usize) -> f64| {
            let t = Instant::now();
            let acc: f64 = (0..n).map(|i| f(i % states.len())).sum();
            std::hint::black_box(acc);
            t.elapsed().as_secs_f64() / n as f64
        };
        let c = per_state(&mut |i| assemble_mass_matrix(&model, &mut data, &states[i].0)[(0, 0)]);
        let b = per_state(&mut |i| {
            let (cfg, nu) = &states[i];
            assemble_mass_matrix(&model, &mut data, cfg);
            dynamics::bias_forces_held(&model, &mut data, nu).unwrap()[6]
        });
        assemble_mass_matrix(&model, &mut data, &states[0].0);
        let v = per_state(&mut |i| {
            dynamics::bias_forces_held(&model, &mut data, &states[i].1).unwrap()[6]
        });
        conf.push(c);
        forms_build.push(b - c - v);
        forms_vel.push(v);
    }
    // a plant step through the model's stepping entry point: at rest at the
    // same pose, its holding torque held (paper coordinates)
    let mut sim = Simulation::new(
        Params::default(),
        1e-3,
        Settings::default(),
        &Start::at_rest(Vector6::repeat(0.8)),
    )
    .unwrap();
    let mut hold = Vector6::zeros();
    for i in 0..3 {
        hold[2 * i + 1] = model.stiffness * 0.8;
    }
    let mut steps = Vec::with_capacity(7);
    let m = 2_000;
    let a1 = ALLOCS.load(Ordering::Relaxed);
    for r in 0..7 {
        let t = Instant::now();
        for i in 0..m {
            sim.step(
                (r * m + i) as f64 * 1e-3,
                1e-3,
                &hold,
                &Vector6::zeros(),
                &Disturbance::NONE,
            )
            .unwrap();
        }
        steps.push(t.elapsed().as_secs_f64() / m as f64);
    }
    let a_step = ALLOCS.load(Ordering::Relaxed) - a1;
    // the plant's default integrator (modal, its start values) on a moving
    // state: the holding torque plus 30 sin(f t) N m on the theta joints
    // (the held-torque scenario of tests/plant_accuracy.rs), 1 ms steps
    let modal = Settings {
        solver: Solver::Modal,
        h_max: 1e-3,
        tol: spacerobot::fmus::plant::DEFAULT_TOL,
        ..Settings::default()
    };
    let mut sim = Simulation::new(
        Params::default(),
        1e-3,
        modal,
        &Start::at_rest(Vector6::repeat(0.8)),
    )
    .unwrap();
    let moving = |t: f64| {
        let mut u = hold;
        for j in 0..6 {
            u[j] += if j % 2 == 1 { 30.0 } else { 0.02 } * ((1.0 + 0.3 * j as f64) * t).sin();
        }
        u
    };
    let mut modal_steps = Vec::with_capacity(7);
    let mut stats = Stats::default();
    let a2 = ALLOCS.load(Ordering::Relaxed);
    for r in 0..7 {
        let t = Instant::now();
        for i in 0..m {
            let ts = (r * m + i) as f64 * 1e-3;
            let s = sim
                .step(ts, 1e-3, &moving(ts), &Vector6::zeros(), &Disturbance::NONE)
                .unwrap();
            stats.evaluations += s.evaluations;
            stats.partial += s.partial;
            stats.configurations += s.configurations;
        }
        modal_steps.push(t.elapsed().as_secs_f64() / m as f64);
    }
    let a_modal = ALLOCS.load(Ordering::Relaxed) - a2;
    println!("bodies: {} arm + base", model.bodies.len());
    let (t_ref, t_new) = (median(evals_ref), median(evals));
    println!(
        "dynamics evaluation, reference (FK + Jacobians + M + C + solve): {:.2} us (median of 7 x {n})",
        t_ref * 1e6
    );
    println!(
        "dynamics evaluation, composite inertia (M + C + solve):          {:.2} us (median of 7 x {n})",
        t_new * 1e6
    );
    println!("ratio new / reference: {:.3}", t_new / t_ref);
    println!(
        "velocity terms alone (C nu, new nu at a held configuration):    {:.2} us (median of 7 x {n})",
        median(vel) * 1e6
    );
    println!(
        "configuration pass alone (M):                                   {:.2} us (median of 7 x {n})\n\
         C nu by the velocity forms: their build at a configuration {:.2} us, then per new nu {:.2} us (median of 7 x {n})",
        median(conf) * 1e6,
        median(forms_build) * 1e6,
        median(forms_vel) * 1e6
    );
    println!(
        "one 1 ms RK4 step (4 evaluations):                       {:.2} us (median of 7 x {m})",
        median(steps) * 1e6
    );
    let per = |c: u64| c as f64 / (7 * m) as f64;
    println!(
        "one 1 ms modal step, moving (default integrator):        {:.2} us (median of 7 x {m}; \
         per step {:.2} evaluations, {:.2} velocity passes, {:.2} configuration passes)",
        median(modal_steps) * 1e6,
        per(stats.evaluations),
        per(stats.partial),
        per(stats.configurations)
    );
    let (t_der, t_col, t_full) = model_exchange_costs();
    println!(
        "Model Exchange, one state derivative (set states + derivatives): {:.2} us = {:.2} dynamics evaluations",
        t_der * 1e6,
        t_der / t_new
    );
    println!(
        "Model Exchange, one directional derivative column of der(states): {:.2} us = {:.2} dynamics evaluations (mean over the 31 knowns)",
        t_col * 1e6,
        t_col / t_new
    );
    println!(
        "Model Exchange, full Jacobian (der(states) and Real outputs, 31 columns): {:.1} us = {:.1} dynamics evaluations",
        t_full * 1e6,
        t_full / t_new
    );
    println!(
        "heap allocations: {a_eval} in {} evaluations, {a_step} in {} RK4 steps, {a_modal} in {} modal steps",
        14 * n,
        7 * m,
        7 * m
    );
}
