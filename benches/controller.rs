//! Cost of one controller communication step through its FMU model code:
//! set the 32 measured inputs, read every output, `do_step` of 1 ms (the FMI
//! layer adds well under 1 us on top, see `benches/fmi_step.rs`), in
//! Gauss-Seidel order and in Jacobi order (where `ctrl.delay` predicts the
//! state one sample ahead), side by side.
//!
//! Then the pieces of one controller step along the same kind of run,
//! timed in the same run as one dynamics evaluation `E` (forward dynamics
//! at the measured states) and printed in units of it: the planner (outputs
//! and advance), the tracker, the whole step without prediction
//! ([`SampledController`] outputs and step, Gauss-Seidel) and the
//! one-sample prediction. Last, the planner's DLS alone (eq. 61) on the
//! planner's Jacobians at the same samples: the SVD, the symmetric
//! eigendecomposition of `J^T J`, the planner's path (LU where no damping
//! acts, else the eigendecomposition) and, as the reference line, the path
//! it replaced (LU, else the SVD).
//!
//! Run: `cargo bench --bench controller`

use nalgebra::Vector6;
use spacerobot::control::planner::{dls_solve, dls_solve_eigen, dls_solve_fast, Planner};
use spacerobot::control::planner::{PlannerOutput, PlannerParams, Pose, TaskParams};
use spacerobot::control::predictor::{Measured, Predictor};
use spacerobot::control::sampled::{Delay, Measurement, ModelStart, SampledController, Sampling};
use spacerobot::control::tracker::{Previous, Tracker, TrackerParams};
use spacerobot::fmi::ModelLog;
use spacerobot::fmus::{controller, plant};
use spacerobot::model::coords::{bending_from_paper, paper_jacobian};
use spacerobot::model::Matrix6;
use spacerobot::model::{forward_dynamics, Configuration, Data, Model, Params, Vector12};
use std::time::Instant;

struct NoLog;
impl ModelLog for NoLog {
    fn warning(&mut self, _: &str) {}
    fn event(&mut self, _: &str) {}
    fn integrator(&mut self, _: std::fmt::Arguments<'_>) {}
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn main() {
    let pd = plant::description();
    let cd = controller::description();
    let names: Vec<String> = [
        "q",
        "qd",
        "base.r",
        "base.quat",
        "base.v",
        "base.w",
        "ee.r",
        "ee.quat",
    ]
    .iter()
    .zip([6, 6, 3, 4, 3, 3, 3, 4])
    .flat_map(|(n, k)| (1..=k).map(move |i| format!("{n}[{i}]")))
    .collect();
    let pv: Vec<u32> = names
        .iter()
        .map(|n| pd.variable_by_name(n).unwrap().value_reference)
        .collect();
    let cv: Vec<u32> = names
        .iter()
        .map(|n| cd.variable_by_name(n).unwrap().value_reference)
        .collect();
    let tau_c: Vec<u32> = (1..=6)
        .map(|i| {
            cd.variable_by_name(&format!("tau[{i}]"))
                .unwrap()
                .value_reference
        })
        .collect();
    let tau_p: Vec<u32> = (1..=6)
        .map(|i| {
            pd.variable_by_name(&format!("tau[{i}]"))
                .unwrap()
                .value_reference
        })
        .collect();
    let outs: Vec<u32> = cd
        .variables
        .iter()
        .filter(|v| v.causality == model_description::Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    let delay_vr = cd.variable_by_name("ctrl.delay").unwrap().value_reference;
    let io = Io {
        pv,
        cv,
        tau_c,
        tau_p,
        outs,
    };
    // side by side in one run (the machine is shared): Gauss-Seidel order
    // with the prediction off and at its default (auto: the reads come
    // after the set, so nothing is predicted), Jacobi order with auto (the
    // read before the set predicts) and with the prediction off
    let cases = [
        ("Gauss-Seidel, ctrl.delay = off ", false, 1),
        ("Gauss-Seidel, ctrl.delay = auto", false, 3),
        ("Jacobi,       ctrl.delay = auto", true, 3),
        ("Jacobi,       ctrl.delay = off ", true, 1),
    ];
    let mut times = vec![Vec::new(); cases.len()];
    let mut plant_times = Vec::new();
    for _round in 0..5 {
        for (i, (_, jacobi, delay)) in cases.iter().enumerate() {
            let (tc, tp) = run(&io, delay_vr, *delay, *jacobi);
            times[i].push(tc);
            plant_times.push(tp);
        }
    }
    println!(
        "controller communication step (set {} inputs, get {} outputs, do_step 1 ms), default plant (modal), 300 steps from the Table 2 start, median of 5 rounds:",
        io.cv.len(),
        io.outs.len()
    );
    for ((name, _, _), t) in cases.iter().zip(times) {
        println!("  {name}: {:7.2} us", median(t) * 1e6);
    }
    println!(
        "plant do_step 1 ms (default, modal), same runs:  {:7.2} us",
        median(plant_times) * 1e6
    );
    pieces();
}

/// Ts and the communication step of the pieces (s).
const H: f64 = 1e-3;
/// Samples of the pieces' run, and its rounds.
const SAMPLES: usize = 300;
const ROUNDS: usize = 15;

/// One sample of the pieces' run: the measurement, the planner's outputs,
/// the torque and the previous sample.
struct Sample {
    t: f64,
    /// The next sample's time.
    t_next: f64,
    m: Measured,
    po: PlannerOutput,
    u: Vector6<f64>,
    prev: Previous,
}

/// The default plant's start (all angles 0.8 rad, at rest), measured.
fn start() -> Measured {
    let model = Model::new(Params::default()).expect("default parameters are valid");
    Measured::at_rest(&model, &mut Data::new(&model), &Vector6::repeat(0.8))
}

fn sampled_controller(delay: Delay) -> SampledController {
    let sampling = Sampling {
        ts: H,
        t0: 0.0,
        delay,
        model_start: ModelStart::QStart,
    };
    SampledController::new(
        &Params::default(),
        PlannerParams::default(),
        TaskParams::default(),
        TrackerParams::default(),
        sampling,
    )
    .unwrap()
}

fn measurement(m: &Measured) -> Measurement<spacerobot::control::sampled::SampleError> {
    Measurement {
        q: m.q,
        qd: m.qd,
        base: Ok(m.base),
        ee: Ok(m.ee),
    }
}

/// The Gauss-Seidel loop of the controller (no prediction) on its own model
/// of the plant (the plant's default integrator); `SAMPLES` samples.
fn run_samples(ctl: &mut SampledController) -> Vec<Sample> {
    let tp = TrackerParams::default();
    let mut plant = Predictor::new(Params::default(), tp.theta_reg, tp.input).unwrap();
    let mut m = start();
    let mut prev = Previous::first(H);
    let mut out = Vec::with_capacity(SAMPLES);
    for k in 0..SAMPLES {
        let t = k as f64 * H;
        let (po, to) = ctl.outputs(measurement(&m)).unwrap().unwrap();
        ctl.step(m, to.u, t, H, &mut Vec::new()).unwrap();
        out.push(Sample {
            t,
            t_next: (k + 1) as f64 * H,
            m,
            po,
            u: to.u,
            prev,
        });
        prev = Previous::after(m.q, H);
        m = plant.predict(t, &m, &to.u, H).unwrap();
    }
    out
}

/// The planner at its defaults, started at the measured base of `m0`.
fn started_planner(params: &Params, m0: &Measured) -> Planner {
    let mut planner = Planner::new(PlannerParams::default(), params.clone()).unwrap();
    planner
        .init(
            &Pose::new(m0.base.r, m0.base.q),
            &PlannerParams::default().q_start,
            &TaskParams::default(),
        )
        .unwrap();
    planner
}

/// Mean time (s) of `f` over the samples.
fn per_sample(samples: &[Sample], mut f: impl FnMut(&Sample) -> f64) -> f64 {
    let s = Instant::now();
    let mut acc = 0.0;
    for x in samples {
        acc += f(x);
    }
    std::hint::black_box(acc);
    s.elapsed().as_secs_f64() / samples.len() as f64
}

/// The pieces of the controller step, each timed along the same samples,
/// in rounds (the machine is shared), side by side with `E`.
fn pieces() {
    let samples = run_samples(&mut sampled_controller(Delay::Off));
    let params = Params::default();
    let model = Model::new(params.clone()).unwrap();
    let mut data = Data::new(&model);
    let tp = TrackerParams::default();
    let mut tracker = Tracker::new(tp.clone(), params.clone()).unwrap();
    let mut predictor = Predictor::new(params.clone(), tp.theta_reg, tp.input).unwrap();
    let names = [
        "E: one dynamics evaluation (forward dynamics)",
        "planner outputs + advance",
        "tracker evaluate",
        "controller step, no prediction (outputs + step)",
        "prediction (one sample, from scratch)",
        "controller step, Jacobi order (read, set, read, step)",
    ];
    let mut times = vec![Vec::new(); names.len()];
    // the planner's DLS systems at the samples, as the first evaluation of
    // its outputs has them
    let systems: Vec<(Matrix6, Vector6<f64>)> = {
        let mut planner = started_planner(&params, &samples[0].m);
        samples
            .iter()
            .map(|x| {
                let sys = planner.dls_system(x.t, &x.m.ee).unwrap();
                planner.advance(x.t, H, &x.m.ee).unwrap();
                sys
            })
            .collect()
    };
    let (lm, eps) = (
        PlannerParams::default().lambda_max,
        PlannerParams::default().eps,
    );
    let damped = systems
        .iter()
        .filter(|(j, y)| dls_solve_fast(j, y, lm, eps).1.is_some())
        .count();
    let dls_names = [
        "DLS: SVD (dls_solve)",
        "DLS: eigendecomposition of J^T J (dls_solve_eigen)",
        "DLS: the planner's (LU, else eigen: dls_solve_fast)",
        "DLS: before (LU, else SVD), the reference",
    ];
    let mut dls_times = vec![Vec::new(); dls_names.len()];
    let per_system = |f: &dyn Fn(&Matrix6, &Vector6<f64>) -> f64| {
        let s = Instant::now();
        let mut acc = 0.0;
        for (j, y) in &systems {
            acc += f(j, y);
        }
        std::hint::black_box(acc);
        s.elapsed().as_secs_f64() / systems.len() as f64
    };
    for _round in 0..ROUNDS {
        dls_times[0].push(per_system(&|j, y| dls_solve(j, y, lm, eps).0[0]));
        dls_times[1].push(per_system(&|j, y| {
            dls_solve_eigen(j, y, lm, eps).map_or(f64::NAN, |r| r.0[0])
        }));
        dls_times[2].push(per_system(&|j, y| dls_solve_fast(j, y, lm, eps).0[0]));
        dls_times[3].push(per_system(&|j, y| dls_before(j, y, lm, eps)[0]));
    }
    for _round in 0..ROUNDS {
        times[0].push(per_sample(&samples, |x| {
            let m = &x.m;
            let cfg = Configuration::new(m.base.r, m.base.q, bending_from_paper(&m.q));
            let mut nu = Vector12::zeros();
            nu.fixed_rows_mut::<3>(0).copy_from(&m.base.v);
            nu.fixed_rows_mut::<3>(3).copy_from(&m.base.w);
            nu.fixed_rows_mut::<6>(6)
                .copy_from(&(paper_jacobian(&m.q) * m.qd));
            forward_dynamics(&model, &mut data, &cfg, &nu, &x.u, &Vector6::zeros()).unwrap()[6]
        }));
        let mut planner = started_planner(&params, &samples[0].m);
        times[1].push(per_sample(&samples, |x| {
            // the look-ahead at the next instant, as the controller has it
            let po = planner.outputs_ahead(x.t, x.t_next, &x.m.ee).unwrap();
            planner.advance(x.t, H, &x.m.ee).unwrap();
            po.qdd_d[0]
        }));
        times[2].push(per_sample(&samples, |x| {
            let (po, m) = (&x.po, &x.m);
            tracker
                .evaluate(&m.q, &m.qd, &m.base, &po.q_d, &po.qd_d, &po.qdd_d, &x.prev)
                .unwrap()
                .u[0]
        }));
        let mut ctl = sampled_controller(Delay::Off);
        times[3].push(per_sample(&samples, |x| {
            let (_, to) = ctl.outputs(measurement(&x.m)).unwrap().unwrap();
            ctl.step(x.m, to.u, x.t, H, &mut Vec::new()).unwrap();
            to.u[0]
        }));
        times[4].push(per_sample(&samples, |x| {
            predictor.predict(x.t, &x.m, &x.u, H).unwrap().q[0]
        }));
        // a Jacobi master: the outputs read before the inputs are set (the
        // state predicted from the last sample, whose dynamics the tracker
        // computed at its measured state), then after
        let mut ctl = sampled_controller(Delay::Auto);
        let mut last = samples[0].m;
        times[5].push(per_sample(&samples, |x| {
            let (_, early) = ctl.outputs(measurement(&last)).unwrap().unwrap();
            ctl.measured_input_set();
            let (_, to) = ctl.outputs(measurement(&x.m)).unwrap().unwrap();
            ctl.step(x.m, to.u, x.t, H, &mut Vec::new()).unwrap();
            last = x.m;
            early.u[0]
        }));
    }
    println!(
        "pieces of the controller step along {SAMPLES} samples of 1 ms (Gauss-Seidel, the controller's own plant model), fastest of {ROUNDS} rounds:"
    );
    // the fastest round of each: the machine is shared, and a round slowed
    // by other work tells nothing about the code
    let best: Vec<f64> = times
        .into_iter()
        .map(|t| t.into_iter().fold(f64::INFINITY, f64::min))
        .collect();
    let e = best[0];
    for (name, t) in names.iter().zip(&best) {
        println!("  {name:54}: {:7.2} us = {:5.2} E", t * 1e6, t / e);
    }
    println!(
        "  the planner's DLS alone on its Jacobians at the same samples (damping active at {damped} of {}):",
        systems.len()
    );
    for (name, t) in dls_names.iter().zip(dls_times) {
        let t = t.into_iter().fold(f64::INFINITY, f64::min);
        println!("  {name:54}: {:7.2} us = {:5.2} E", t * 1e6, t / e);
    }
    let (gs, jacobi) = (best[3], best[5]);
    println!(
        "  (one-step predictions left to the error-controlled integrator: {})\n  the prediction in the Jacobi step (its excess over the Gauss-Seidel step, less one tracker evaluation): {:.2} E",
        predictor.fallbacks(),
        (jacobi - gs - best[2]) / e
    );
}

/// The planner's DLS before the eigendecomposition path, kept as the
/// benchmark's reference: LU where `J^T J - eps^2 (1 + 1e-9) I` has a
/// Cholesky factor, else the SVD.
fn dls_before(j: &Matrix6, y: &Vector6<f64>, lambda_max: f64, eps: f64) -> Vector6<f64> {
    let margin = eps.max(0.0).powi(2) * (1.0 + 1e-9);
    let shifted = j.transpose() * j - Matrix6::identity() * margin;
    if nalgebra::Cholesky::new(shifted).is_some() {
        if let Some(x) = j.lu().solve(y).filter(|x| x.iter().all(|v| v.is_finite())) {
            return x;
        }
    }
    dls_solve(j, y, lambda_max, eps).0
}

struct Io {
    pv: Vec<u32>,
    cv: Vec<u32>,
    tau_c: Vec<u32>,
    tau_p: Vec<u32>,
    outs: Vec<u32>,
}

/// Mean controller and plant time per step (s) of 300 steps of the closed
/// loop; in Jacobi order `tau` (and every output) is read before the
/// measured inputs are set.
fn run(io: &Io, delay_vr: u32, delay: i32, jacobi: bool) -> (f64, f64) {
    let mut p = plant::instantiate();
    p.exit_initialization_mode(&mut NoLog).unwrap();
    let mut c = controller::instantiate();
    c.set_integer(delay_vr, delay).unwrap();
    for (a, b) in io.pv.iter().zip(&io.cv) {
        let v = p.get_real(*a);
        c.set_real(*b, v).unwrap();
    }
    c.exit_initialization_mode(&mut NoLog).unwrap();
    let h = 1e-3;
    let n = 300;
    let (mut tc, mut tp) = (0.0, 0.0);
    for k in 0..n {
        let t = k as f64 * h;
        let meas: Vec<f64> = io.pv.iter().map(|vr| p.get_real(*vr)).collect();
        let s = Instant::now();
        let read = |c: &mut Box<dyn spacerobot::fmi::FmuModel>| {
            let mut acc = 0.0;
            for vr in &io.outs {
                acc += c.get_real(*vr);
            }
            std::hint::black_box(acc);
            io.tau_c
                .iter()
                .map(|vr| c.get_real(*vr))
                .collect::<Vec<f64>>()
        };
        let mut tau = Vec::new();
        if jacobi {
            tau = read(&mut c);
        }
        for (vr, v) in io.cv.iter().zip(&meas) {
            c.set_real(*vr, *v).unwrap();
        }
        if !jacobi {
            tau = read(&mut c);
        }
        c.do_step(t, h, &mut NoLog).unwrap();
        tc += s.elapsed().as_secs_f64();
        for (b, u) in io.tau_p.iter().zip(&tau) {
            p.set_real(*b, *u).unwrap();
        }
        let s = Instant::now();
        p.do_step(t, h, &mut NoLog).unwrap();
        tp += s.elapsed().as_secs_f64();
    }
    (tc / n as f64, tp / n as f64)
}
