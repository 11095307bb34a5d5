//! The combined scenario's closed loop in one process, through the FMUs'
//! model code (no C ABI, no importer, no start-up): a target for a
//! profiler, which sees every frame of the plant and the controller with
//! their symbols (the FMU binaries a master loads are unpacked to a
//! temporary directory and gone when the profile is read).
//!
//! ```text
//! cargo build --release --example profile_loop   # CARGO_PROFILE_RELEASE_DEBUG=true for line info
//! perf record -g target/release/examples/profile_loop [gs|jacobi|plant] [T]
//! ```
//!
//! `gs` (default): Gauss-Seidel order, every parameter at its default, `T`
//! model seconds (default 15) at 1 ms; `jacobi`: the controller's outputs
//! read before its inputs are set (the one-sample prediction at every
//! sample); `plant`: the plant alone under its holding torque plus
//! `30 sin` N m on the theta joints (the held-torque scenario of
//! `tests/plant_accuracy.rs`). Prints the wall time per step.

use nalgebra::Vector6;
use spacerobot::fmi::{FmuModel, ModelLog};
use spacerobot::fmus::{controller, plant};
use spacerobot::model::integrate::{Settings, Solver};
use spacerobot::model::simulation::{Disturbance, Simulation, Start};
use spacerobot::model::{Model, Params};
use std::time::Instant;

struct NoLog;
impl ModelLog for NoLog {
    fn warning(&mut self, _: &str) {}
    fn event(&mut self, _: &str) {}
    fn integrator(&mut self, _: std::fmt::Arguments<'_>) {}
}

/// The value references of `names` (with their element counts) in `vr`.
fn vrs(names: &[(&str, usize)], vr: impl Fn(&str) -> u32) -> Vec<u32> {
    names
        .iter()
        .flat_map(|(n, k)| (1..=*k).map(move |i| format!("{n}[{i}]")))
        .map(|n| vr(&n))
        .collect()
}

fn plant_alone(steps: usize) -> f64 {
    let settings = Settings {
        solver: Solver::Modal,
        h_max: 1e-3,
        tol: plant::DEFAULT_TOL,
        ..Settings::default()
    };
    let q0 = Vector6::repeat(0.8);
    let mut sim = Simulation::new(Params::default(), 1e-3, settings, &Start::at_rest(q0)).unwrap();
    let k = Model::new(Params::default()).unwrap().stiffness;
    let s = Instant::now();
    for i in 0..steps {
        let t = i as f64 * 1e-3;
        let u = Vector6::from_fn(|j, _| {
            let wave = ((1.0 + 0.3 * j as f64) * t).sin();
            if j % 2 == 1 {
                k * 0.8 + 30.0 * wave
            } else {
                0.02 * wave
            }
        });
        sim.step(t, 1e-3, &u, &Vector6::zeros(), &Disturbance::NONE)
            .unwrap();
    }
    s.elapsed().as_secs_f64()
}

fn closed_loop(steps: usize, jacobi: bool) -> f64 {
    let (pd, cd) = (plant::description(), controller::description());
    let measured = controller::MEASURED;
    let pv = vrs(&measured, |n| {
        pd.variable_by_name(n).unwrap().value_reference
    });
    let cv = vrs(&measured, |n| {
        cd.variable_by_name(n).unwrap().value_reference
    });
    let tau_c = vrs(&[("tau", 6)], |n| {
        cd.variable_by_name(n).unwrap().value_reference
    });
    let tau_p = vrs(&[("tau", 6)], |n| {
        pd.variable_by_name(n).unwrap().value_reference
    });
    let mut p = plant::instantiate();
    p.exit_initialization_mode(&mut NoLog).unwrap();
    let mut c = controller::instantiate();
    for (a, b) in pv.iter().zip(&cv) {
        c.set_real(*b, p.get_real(*a)).unwrap();
    }
    c.exit_initialization_mode(&mut NoLog).unwrap();
    let read = |c: &mut Box<dyn FmuModel>| -> Vec<f64> {
        tau_c.iter().map(|vr| c.get_real(*vr)).collect()
    };
    let s = Instant::now();
    for k in 0..steps {
        let t = k as f64 * 1e-3;
        let meas: Vec<f64> = pv.iter().map(|vr| p.get_real(*vr)).collect();
        let early = jacobi.then(|| read(&mut c));
        for (vr, v) in cv.iter().zip(&meas) {
            c.set_real(*vr, *v).unwrap();
        }
        let tau = early.unwrap_or_else(|| read(&mut c));
        c.do_step(t, 1e-3, &mut NoLog).unwrap();
        for (vr, u) in tau_p.iter().zip(&tau) {
            p.set_real(*vr, *u).unwrap();
        }
        p.do_step(t, 1e-3, &mut NoLog).unwrap();
    }
    s.elapsed().as_secs_f64()
}

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_else(|| "gs".into());
    let t_end: f64 = std::env::args()
        .nth(2)
        .map(|s| s.parse().expect("T: model seconds"))
        .unwrap_or(15.0);
    let steps = (t_end / 1e-3).round() as usize;
    let wall = match mode.as_str() {
        "plant" => plant_alone(steps),
        "gs" => closed_loop(steps, false),
        "jacobi" => closed_loop(steps, true),
        m => panic!("mode {m}: gs, jacobi or plant"),
    };
    println!(
        "{mode}: {steps} steps of 1 ms, {:.2} us per step, real-time factor {:.1}",
        wall / steps as f64 * 1e6,
        t_end / wall
    );
}
