//! The controller's one-sample prediction (`ctrl.delay = auto`, the
//! default) is computed only where it is used: when an output is read at a
//! sample instant while the measured inputs are still those of the last
//! sample (a Jacobi-order master), never after the master set new measured
//! inputs first (Gauss-Seidel). Reading outputs changes no later value of a
//! Gauss-Seidel loop. Both FMUs' model code in process (below the C layer),
//! 1 ms steps, every controller input connected to the plant output of the
//! same name.

mod common;

use common::fmu_model::{vr, Log};
use nalgebra::Vector6;
use spacerobot::control::planner::{PlannerParams, TaskParams};
use spacerobot::control::predictor::{Measured, Predictor, TOL};
use spacerobot::control::sampled::{
    Delay, Measurement, ModelStart, SampleError, SampledController, Sampling,
};
use spacerobot::control::tracker::TrackerParams;
use spacerobot::fmi::FmuModel;
use spacerobot::fmus::controller::{Controller, MEASURED};
use spacerobot::fmus::plant;
use spacerobot::model::{Data, Model, Params};

/// When a master reads every controller output, besides the `tau` it passes
/// on after setting the measured inputs.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Reads {
    /// Never.
    None,
    /// After the measured inputs are set, before `tau` goes to the plant
    /// (twice, in both orders, and through `update_outputs`).
    AfterSet,
    /// Also before the measured inputs are set: to the controller that is
    /// the read of a Jacobi master.
    BeforeSet,
}

/// A Gauss-Seidel loop (plant outputs -> controller inputs, then `tau` ->
/// plant, then both steps) of `n` steps of 1 ms; returns, per step, the bits
/// of the plant's `q, qd` after the step and of every controller output at
/// the exchange (after the set), the controller's prediction count and the
/// number of failed predictions it logged.
fn gauss_seidel(n: usize, reads: Reads, delay: Option<i32>) -> (Vec<Vec<u64>>, u64, usize) {
    let mut plant = plant::instantiate();
    let mut ctrl = Controller::new();
    let (mut plant_log, mut ctrl_log) = (Log::default(), Log::default());
    fn names(base: &'static str, n: usize) -> impl Iterator<Item = String> {
        (1..=n).map(move |i| format!("{base}[{i}]"))
    }
    let reals: Vec<(u32, u32)> = MEASURED
        .iter()
        .flat_map(|(n, k)| names(n, *k))
        .map(|n| (vr(plant.as_ref(), &n), vr(&ctrl, &n)))
        .collect();
    let ints: Vec<(u32, u32)> = plant
        .description()
        .variables
        .iter()
        .filter(|v| v.name.starts_with("contract."))
        .map(|v| (v.value_reference, vr(&ctrl, &v.name)))
        .collect();
    let tau: Vec<(u32, u32)> = names("tau", 6)
        .map(|n| (vr(&ctrl, &n), vr(plant.as_ref(), &n)))
        .collect();
    let outputs: Vec<u32> = ctrl
        .description()
        .variables
        .iter()
        .filter(|v| v.causality == model_description::Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    let state: Vec<u32> = names("q", 6)
        .chain(names("qd", 6))
        .map(|n| vr(plant.as_ref(), &n))
        .collect();
    plant.setup_experiment(None, 0.0, Some(15.0));
    ctrl.setup_experiment(None, 0.0, Some(15.0));
    if let Some(d) = delay {
        ctrl.set_integer(vr(&ctrl, "ctrl.delay"), d).unwrap();
    }
    plant.exit_initialization_mode(&mut plant_log).unwrap();
    let set_measured = |plant: &mut Box<dyn FmuModel>, ctrl: &mut Controller| {
        for &(p, c) in &reals {
            let v = plant.get_real(p);
            ctrl.set_real(c, v).unwrap();
        }
        for &(p, c) in &ints {
            let v = plant.get_integer(p);
            ctrl.set_integer(c, v).unwrap();
        }
    };
    let read_all = |ctrl: &mut Controller, log: &mut Log| -> Vec<u64> {
        ctrl.update_outputs(&outputs, log).unwrap();
        let fwd: Vec<u64> = outputs
            .iter()
            .map(|&v| ctrl.get_real(v).to_bits())
            .collect();
        let back: Vec<u64> = outputs
            .iter()
            .rev()
            .map(|&v| ctrl.get_real(v).to_bits())
            .collect();
        assert!(fwd.iter().eq(back.iter().rev()), "reads agree");
        fwd
    };
    set_measured(&mut plant, &mut ctrl);
    ctrl.exit_initialization_mode(&mut ctrl_log).unwrap();
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let t = k as f64 * 1e-3;
        if reads == Reads::BeforeSet {
            read_all(&mut ctrl, &mut ctrl_log);
        }
        set_measured(&mut plant, &mut ctrl);
        let mut row = match reads {
            Reads::None => Vec::new(),
            _ => read_all(&mut ctrl, &mut ctrl_log),
        };
        for &(c, p) in &tau {
            let u = ctrl.get_real(c);
            plant.set_real(p, u).unwrap();
        }
        if reads == Reads::None {
            // what the other loops read, read here only after the step's
            // torque went to the plant
            row = outputs
                .iter()
                .map(|&v| ctrl.get_real(v).to_bits())
                .collect();
        }
        plant.do_step(t, 1e-3, &mut plant_log).unwrap();
        ctrl.do_step(t, 1e-3, &mut ctrl_log).unwrap();
        row.extend(state.iter().map(|&v| plant.get_real(v).to_bits()));
        out.push(row);
    }
    ctrl.terminate(&mut ctrl_log);
    let predictions = ctrl.predictions();
    (out, predictions, ctrl_log.failed_predictions().len())
}

const N: usize = 400;

/// Reading every output after the measured inputs are set computes no
/// prediction and leaves the loop bit-identical; `ctrl.delay = auto` and
/// `off` give the same loop.
#[test]
fn gauss_seidel_reads_compute_no_prediction_and_change_nothing() {
    let (plain, p0, f0) = gauss_seidel(N, Reads::None, None);
    let (read, p1, f1) = gauss_seidel(N, Reads::AfterSet, None);
    let (off, p2, f2) = gauss_seidel(N, Reads::AfterSet, Some(1));
    eprintln!(
        "Gauss-Seidel, {N} steps: predictions {p0} (plain), {p1} (every output read), {p2} (off)"
    );
    assert_eq!((p0, p1, p2), (0, 0, 0), "predictions computed");
    assert_eq!((f0, f1, f2), (0, 0, 0), "failed predictions");
    let differs = plain.iter().zip(&read).position(|(a, b)| a != b);
    assert_eq!(
        differs, None,
        "the loop with reads differs from step {differs:?} on"
    );
    let differs = plain.iter().zip(&off).position(|(a, b)| a != b);
    assert_eq!(
        differs, None,
        "auto and off differ from step {differs:?} on"
    );
}

/// A read before the measured inputs are set is a Jacobi master's read (the
/// controller cannot tell the two orders apart by anything else): it gets
/// the predicted state's outputs, one prediction per sample instant after
/// the first however often it reads, and the torque of that first read is
/// taken as held. This plant holds the torque of the set inputs instead,
/// so these predictions drift and some fail (each reported); the
/// Gauss-Seidel loop around them (the plant's state, the outputs after the
/// set) is still bit-identical.
#[test]
fn reads_before_the_set_predict_once_per_sample_and_leave_the_loop_unchanged() {
    let (plain, _, _) = gauss_seidel(N, Reads::None, None);
    let (early, predictions, failed) = gauss_seidel(N, Reads::BeforeSet, None);
    eprintln!(
        "Gauss-Seidel with reads before the set, {N} steps: {predictions} predictions, {failed} failed"
    );
    assert_eq!(predictions, N as u64 - 1);
    let differs = plain.iter().zip(&early).position(|(a, b)| a != b);
    assert_eq!(differs, None, "the loop differs from step {differs:?} on");
}

/// The plant's `q` after every step of a loop of `n` steps of 1 ms in
/// Gauss-Seidel or Jacobi order (the torque read before the measured inputs
/// are set, as a Jacobi master passes it on).
fn plant_q(n: usize, jacobi: bool) -> Vec<[f64; 6]> {
    let mut plant = plant::instantiate();
    let mut ctrl = Controller::new();
    let (mut plant_log, mut ctrl_log) = (Log::default(), Log::default());
    let names = |base: &'static str, n: usize| (1..=n).map(move |i| format!("{base}[{i}]"));
    let reals: Vec<(u32, u32)> = MEASURED
        .iter()
        .flat_map(|(n, k)| names(n, *k))
        .map(|n| (vr(plant.as_ref(), &n), vr(&ctrl, &n)))
        .collect();
    let tau: Vec<(u32, u32)> = names("tau", 6)
        .map(|n| (vr(&ctrl, &n), vr(plant.as_ref(), &n)))
        .collect();
    let q: Vec<u32> = names("q", 6).map(|n| vr(plant.as_ref(), &n)).collect();
    plant.setup_experiment(None, 0.0, Some(15.0));
    ctrl.setup_experiment(None, 0.0, Some(15.0));
    plant.exit_initialization_mode(&mut plant_log).unwrap();
    let set = |plant: &mut Box<dyn FmuModel>, ctrl: &mut Controller| {
        for &(p, c) in &reals {
            let v = plant.get_real(p);
            ctrl.set_real(c, v).unwrap();
        }
    };
    set(&mut plant, &mut ctrl);
    ctrl.exit_initialization_mode(&mut ctrl_log).unwrap();
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let t = k as f64 * 1e-3;
        let early: Option<Vec<f64>> =
            jacobi.then(|| tau.iter().map(|&(c, _)| ctrl.get_real(c)).collect());
        set(&mut plant, &mut ctrl);
        let held = early.unwrap_or_else(|| tau.iter().map(|&(c, _)| ctrl.get_real(c)).collect());
        for (&(_, p), u) in tau.iter().zip(&held) {
            plant.set_real(p, *u).unwrap();
        }
        plant.do_step(t, 1e-3, &mut plant_log).unwrap();
        ctrl.do_step(t, 1e-3, &mut ctrl_log).unwrap();
        out.push(std::array::from_fn(|i| plant.get_real(q[i])));
    }
    ctrl.terminate(&mut ctrl_log);
    assert_eq!(ctrl_log.failed_predictions(), Vec::<&String>::new());
    out
}

/// The Jacobi loop (the plant holding the predicted state's torque) follows
/// the Gauss-Seidel loop to 1e-9 rad over 3 s of the combined scenario
/// (measured 4e-13 rad). Over 15 s the two loops part at about 7.37 s by
/// some 4e-6 rad, with this prediction as with one integrated to the plant's
/// tolerance: a point of the scenario that magnifies any difference.
#[test]
fn jacobi_follows_gauss_seidel_to_1e_9_rad() {
    let n = 3000;
    let gs = plant_q(n, false);
    let jac = plant_q(n, true);
    let (mut worst, mut at) = (0.0f64, 0);
    for (k, (a, b)) in gs.iter().zip(&jac).enumerate() {
        let d = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        if d > worst || d.is_nan() {
            (worst, at) = (d, k);
        }
    }
    eprintln!(
        "Jacobi vs Gauss-Seidel over {n} ms: largest |q_J - q_GS| {worst:e} rad at step {at}"
    );
    assert!(worst <= 1e-9, "{worst} rad at step {at}");
}

/// The largest differences `(q, qd, ee.r)` (rad, rad/s, m) between two
/// predictions.
fn distance(a: &Measured, b: &Measured) -> [f64; 3] {
    [
        (a.q - b.q).amax(),
        (a.qd - b.qd).amax(),
        (a.ee.p - b.ee.p).amax(),
    ]
}

/// The one-step prediction the controller computes against the converged
/// prediction (the plant's modal integrator at tolerance 1e-11), from the
/// measured states and held torques of 3 s of the combined scenario (every
/// 10th sample; the controller in Gauss-Seidel order on its own model of the
/// plant): within 2e-11 rad, 2e-8 rad/s and 5e-12 m (measured: 8.0e-12 rad,
/// 1.4e-8 rad/s, 2.2e-12 m), and at most twice as far as the plant's default
/// integrator (tolerance 1e-5) is from it; its error estimate is within
/// that tolerance everywhere (no prediction falls back to the
/// error-controlled integrator).
#[test]
fn one_step_prediction_is_close_to_the_converged_one() {
    let params = Params::default();
    let tp = TrackerParams::default();
    let sampling = Sampling {
        ts: 1e-3,
        t0: 0.0,
        delay: Delay::Off,
        model_start: ModelStart::QStart,
    };
    let mut ctl = SampledController::new(
        &params,
        PlannerParams::default(),
        TaskParams::default(),
        tp.clone(),
        sampling,
    )
    .unwrap();
    let mut plant = Predictor::integrated(params.clone(), tp.theta_reg, tp.input, TOL).unwrap();
    let mut fast = Predictor::new(params.clone(), tp.theta_reg, tp.input).unwrap();
    let mut converged =
        Predictor::integrated(params.clone(), tp.theta_reg, tp.input, 1e-11).unwrap();
    let mut m = start();
    let (mut worst, mut worst_plant) = ([0.0f64; 3], [0.0f64; 3]);
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        let (_, to) = ctl
            .outputs(Measurement::<SampleError> {
                q: m.q,
                qd: m.qd,
                base: Ok(m.base),
                ee: Ok(m.ee),
            })
            .unwrap()
            .unwrap();
        ctl.step(m, to.u, t, 1e-3, &mut Vec::new()).unwrap();
        let next = plant.predict(t, &m, &to.u, 1e-3).unwrap();
        if k % 10 == 0 {
            let c = converged.predict(t, &m, &to.u, 1e-3).unwrap();
            let f = fast.predict(t, &m, &to.u, 1e-3).unwrap();
            for (w, d) in worst.iter_mut().zip(distance(&f, &c)) {
                *w = w.max(d);
            }
            for (w, d) in worst_plant.iter_mut().zip(distance(&next, &c)) {
                *w = w.max(d);
            }
        }
        m = next;
    }
    eprintln!(
        "vs the converged prediction, largest |dq| rad, |dqd| rad/s, |d ee.r| m: one step {:?}, the plant's default integrator {:?}",
        worst, worst_plant
    );
    eprintln!(
        "one-step predictions integrated with error control instead: {}",
        fast.fallbacks()
    );
    assert_eq!(fast.fallbacks(), 0);
    for ((w, p), bound) in worst.iter().zip(worst_plant).zip([2e-11, 2e-8, 5e-12]) {
        assert!(*w <= bound && *w <= 2.0 * p, "{worst:?} vs {worst_plant:?}");
    }
}

/// The default plant's start (all angles 0.8 rad, at rest), measured.
fn start() -> Measured {
    let model = Model::new(Params::default()).expect("default parameters are valid");
    Measured::at_rest(&model, &mut Data::new(&model), &Vector6::repeat(0.8))
}
