//! The closed loop under Jacobi order (every output read, then every input
//! set: libcosim's and any parallel master's order). The plant then holds
//! over `[t_k, t_k+1)` a torque the controller gives before the
//! measurement at `t_k` reached it. With `ctrl.delay = auto` (the default)
//! the controller predicts the state at `t_k` from its last sample, its
//! robot model and the torque held since; the acceptance is the
//! Gauss-Seidel run's figures within a factor 10: the largest shape error
//! `|x(q) - x(q_d)|` on [0.5 s, end] and the final end-effector error.

mod common;

use common::fmus;
use fmu_build::cosim::{run_loop, vector_names, Coupled, LoopResult, LoopSpec, Order};

const T_END: f64 = 3.0;

fn run(order: Order, ctrl: &[(&str, f64)]) -> LoopResult {
    let dir = fmus();
    let spec = LoopSpec {
        plant: dir.join("ContinuumSpaceRobot.fmu"),
        controller: dir.join("ExplicitTimeController.fmu"),
        t_start: 0.0,
        t_end: T_END,
        h: 1e-3,
        plant_params: vec![],
        controller_params: ctrl.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
        record_every: 10,
        time: Default::default(),
        order,
    };
    run_loop(&spec, |_| {}).unwrap()
}

/// `(max shape error on [0.5 s, end] in rad, final err.pos in m)`.
fn figures(r: &LoopResult) -> (f64, f64) {
    let t = r.column("time").unwrap();
    let q: Vec<Vec<f64>> = vector_names("q", 6)
        .iter()
        .map(|n| r.column(n).unwrap())
        .collect();
    let qd: Vec<Vec<f64>> = vector_names("q_d", 6)
        .iter()
        .map(|n| r.column(n).unwrap())
        .collect();
    let mut shape: f64 = 0.0;
    for k in 0..t.len() {
        if t[k] < 0.5 {
            continue;
        }
        let mut s = 0.0;
        for seg in 0..3 {
            let (ph, th) = (q[2 * seg][k], q[2 * seg + 1][k]);
            let (phd, thd) = (qd[2 * seg][k], qd[2 * seg + 1][k]);
            s += (th * ph.cos() - thd * phd.cos()).powi(2)
                + (th * ph.sin() - thd * phd.sin()).powi(2);
        }
        shape = shape.max(s.sqrt());
    }
    (shape, *r.column("err.pos").unwrap().last().unwrap())
}

const OFF: f64 = 1.0;
const ON: f64 = 2.0;

#[test]
fn jacobi_order_with_the_prediction_is_within_10x_of_gauss_seidel() {
    let (gs_shape, gs_end) = figures(&run(Order::GaussSeidel, &[]));
    eprintln!("Gauss-Seidel: shape error {gs_shape:.3e} rad, final position error {gs_end:.3e} m");
    for (name, delay) in [("auto", None), ("on", Some(ON))] {
        let ctrl: Vec<(&str, f64)> = delay.map(|d| ("ctrl.delay", d)).into_iter().collect();
        let (shape, end) = figures(&run(Order::Jacobi, &ctrl));
        eprintln!("Jacobi, ctrl.delay = {name}: shape error {shape:.3e} rad, final position error {end:.3e} m");
        assert!(
            shape <= 10.0 * gs_shape,
            "{name}: {shape:e} vs {gs_shape:e}"
        );
        assert!(end <= 10.0 * gs_end, "{name}: {end:e} vs {gs_end:e}");
    }
    // without the prediction the delay shows: the bound is not slack
    let (shape, end) = figures(&run(Order::Jacobi, &[("ctrl.delay", OFF)]));
    eprintln!(
        "Jacobi, ctrl.delay = off: shape error {shape:.3e} rad, final position error {end:.3e} m"
    );
    assert!(shape > 10.0 * gs_shape && end > 10.0 * gs_end);
}

/// `q` every 10 ms over 0.3 s of a loop whose master does `exchange` at
/// every communication point (controller parameters `ctrl`).
fn q_every_10ms(ctrl: &[(&str, f64)], mut exchange: impl FnMut(&mut Coupled)) -> Vec<[f64; 6]> {
    let dir = fmus();
    let params: Vec<(String, f64)> = ctrl.iter().map(|(k, v)| (k.to_string(), *v)).collect();
    let mut lp = Coupled::start(
        &dir.join("ContinuumSpaceRobot.fmu"),
        &dir.join("ExplicitTimeController.fmu"),
        (0.0, 0.31),
        &[],
        &params,
    )
    .unwrap();
    let q_vrs = lp.plant.real_vrs(&vector_names("q", 6)).unwrap();
    let mut out = Vec::new();
    for k in 0..300 {
        exchange(&mut lp);
        if k % 10 == 0 {
            let mut q = [0.0; 6];
            lp.plant.get_reals(&q_vrs, &mut q).unwrap();
            out.push(q);
        }
        lp.step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    out
}

/// Reads the controller's `tau` (and drops it).
fn read_tau(lp: &mut Coupled) {
    let vrs = lp.ctrl.real_vrs(&vector_names("tau", 6)).unwrap();
    let mut u = [0.0; 6];
    lp.ctrl.get_reals(&vrs, &mut u).unwrap();
}

/// A Gauss-Seidel loop; with `read_first` the master also reads `tau`
/// before it sets the measured inputs, as fmpy's `simulate_fmu` records
/// outputs first.
fn gauss_seidel(ctrl: &[(&str, f64)], read_first: bool) -> Vec<[f64; 6]> {
    q_every_10ms(ctrl, |lp| {
        if read_first {
            read_tau(lp);
        }
        lp.exchange().unwrap();
    })
}

#[test]
fn gauss_seidel_is_the_same_with_auto_off_and_early_reads() {
    let auto = gauss_seidel(&[], false);
    assert_eq!(auto, gauss_seidel(&[("ctrl.delay", OFF)], false));
    // the early read predicts (and the controller then takes its torque as
    // held, for its next prediction only), the read after the inputs are
    // set gives the Gauss-Seidel torque: the plant runs the same
    assert_eq!(auto, gauss_seidel(&[], true));
    // with the prediction always on, a Gauss-Seidel master's fresh inputs
    // are taken as one sample late: another loop (the test can fail)
    assert_ne!(auto, gauss_seidel(&[("ctrl.delay", ON)], false));
}

/// Reading an output changes nothing: a Jacobi loop whose master also reads
/// `tau` after setting the measured inputs (the Gauss-Seidel torque, which
/// it does not pass on) runs bit for bit as one that does not. The torque
/// the controller assumes held is the one its outputs were first computed
/// with at the sample (here the early read's), not the last one read.
#[test]
fn extra_reads_do_not_change_a_jacobi_loop() {
    let run = |extra_read: bool| {
        q_every_10ms(&[], |lp| {
            lp.exchange_jacobi().unwrap();
            if extra_read {
                read_tau(lp);
            }
        })
    };
    assert_eq!(run(false), run(true));
}
