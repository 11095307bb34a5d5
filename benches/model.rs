//! Speed of the robot model at the paper's parameters: one full dynamics
//! evaluation (kinematics with all body Jacobians, M, velocity-product term,
//! Cholesky solve) and one 1 ms RK4 plant step (the model's stepping entry
//! point, `Simulation::step`), plus the heap allocations each makes
//! (counted by a wrapping global allocator; the target is zero).
//!
//! Run: `cargo bench --bench model`

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use spacerobot::model::coords::bending_from_paper;
use spacerobot::model::integrate::Settings;
use spacerobot::model::simulation::{Disturbance, Simulation, Start};
use spacerobot::model::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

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

fn main() {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    let x = bending_from_paper(&Vector6::repeat(0.8));
    let cfg = Configuration::new(Vector3::zeros(), UnitQuaternion::identity(), x);
    let mut nu = Vector12::zeros();
    for k in 0..12 {
        nu[k] = 0.1 * (k as f64 + 1.0).sin();
    }
    let tau = x * model.stiffness;
    let n = 20_000;
    let mut evals = Vec::with_capacity(7);
    let a0 = ALLOCS.load(Ordering::Relaxed);
    for _ in 0..7 {
        let t = Instant::now();
        let mut acc = 0.0;
        for _ in 0..n {
            let zero = Vector6::zeros();
            acc += forward_dynamics(&model, &mut data, &cfg, &nu, &tau, &zero).unwrap()[6];
        }
        std::hint::black_box(acc);
        evals.push(t.elapsed().as_secs_f64() / n as f64);
    }
    let a_eval = ALLOCS.load(Ordering::Relaxed) - a0;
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
    println!("bodies: {} arm + base", model.bodies.len());
    println!(
        "full dynamics evaluation (FK + Jacobians + M + C + solve): {:.2} us (median of 7 x {n})",
        median(evals) * 1e6
    );
    println!(
        "one 1 ms RK4 step (4 evaluations):                       {:.2} us (median of 7 x {m})",
        median(steps) * 1e6
    );
    println!(
        "heap allocations: {a_eval} in {} evaluations, {a_step} in {} RK4 steps",
        7 * n,
        7 * m
    );
}
