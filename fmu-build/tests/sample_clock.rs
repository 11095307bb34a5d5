//! The controller's sample clock is the integer grid `startTime + k ctrl.Ts`:
//! the loop does not depend on how a master adds up time (`t = t0 + n h` or
//! `t += h`) nor on where the experiment starts, and a master hears (a
//! warning status) when a step jumps over a sample instant or when the
//! outputs come from measured inputs it never set.

mod common;

use common::fmus;
use fmu_build::cosim::{
    run_loop, vector_names, Coupled, LoopResult, LoopSpec, MasterTime, Order, Slave,
};
use fmu_build::mainjob::metrics;

/// The paper's scheme (explicit Euler plant, no held-step correction, no
/// delay prediction): the reference settings of the combined scenario, and
/// fast enough for 15 s runs.
const PAPER_PLANT: [(&str, f64); 1] = [("solver", 1.0)];
const PAPER_CTRL: [(&str, f64); 2] = [("ctrl.zoh_comp", 0.0), ("ctrl.delay", 1.0)];

fn owned(p: &[(&str, f64)]) -> Vec<(String, f64)> {
    p.iter().map(|(k, v)| (k.to_string(), *v)).collect()
}

fn spec(t_start: f64, t_end: f64, h: f64, time: MasterTime, paper: bool) -> LoopSpec {
    let dir = fmus();
    let (plant, ctrl) = if paper {
        (owned(&PAPER_PLANT), owned(&PAPER_CTRL))
    } else {
        (vec![], vec![])
    };
    LoopSpec {
        plant: dir.join("ContinuumSpaceRobot.fmu"),
        controller: dir.join("ExplicitTimeController.fmu"),
        t_start,
        t_end,
        h,
        plant_params: plant,
        controller_params: ctrl,
        // every millisecond (the sample instants)
        record_every: (1e-3 / h).round() as usize,
        order: Order::GaussSeidel,
        time,
    }
}

/// Every recorded value but the time column, as bits.
fn bits(r: &LoopResult) -> Vec<u64> {
    r.rows
        .iter()
        .flat_map(|row| row[1..].iter().map(|v| v.to_bits()))
        .collect()
}

fn column(r: &LoopResult, name: &str) -> usize {
    r.names.iter().position(|n| n == name).expect(name)
}

/// Largest `|q(a) - q(b)|` over the recorded points.
fn max_q_diff(a: &LoopResult, b: &LoopResult) -> f64 {
    assert_eq!(a.rows.len(), b.rows.len());
    let cols: Vec<usize> = vector_names("q", 6).iter().map(|n| column(a, n)).collect();
    a.rows
        .iter()
        .zip(&b.rows)
        .flat_map(|(x, y)| cols.iter().map(move |&c| (x[c] - y[c]).abs()))
        .fold(0.0, f64::max)
}

/// The closed loop (paper's scheme, 15 s, the whole combined scenario)
/// gives the same outputs bit for bit whether the master computes
/// `t0 + n h` or adds `t += h`, at 1 ms and 0.5 ms steps, from startTime 0,
/// 100 and 1000 s, with no warning; started later it is the same loop
/// shifted; its shape error stays below 1e-8 rad after 10.5 s (the drifting
/// clock used to jump to 3e-5 rad at 11.62 s).
#[test]
fn the_loop_is_the_same_for_any_time_arithmetic_and_start() {
    let mut from_zero: Option<LoopResult> = None;
    for t0 in [0.0, 100.0, 1000.0] {
        for h in [1e-3, 5e-4] {
            let t_end = if h < 1e-3 { 12.0 } else { 15.0 };
            let product = run_loop(&spec(t0, t_end, h, MasterTime::Product, true), |_| {}).unwrap();
            let sum = run_loop(&spec(t0, t_end, h, MasterTime::Sum, true), |_| {}).unwrap();
            let (a, b) = (bits(&product), bits(&sum));
            let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
            eprintln!(
                "t0 = {t0} s, h = {h} s: {differ} of {} values differ between t0 + n h and t += h",
                a.len()
            );
            assert_eq!(a.len(), b.len());
            assert_eq!(differ, 0, "t0 = {t0}, h = {h}");
            for r in [&product, &sum] {
                for w in &r.warnings {
                    assert_eq!(w.total(), 0, "t0 = {t0}, h = {h}: {w:?}");
                }
            }
            if h == 1e-3 {
                let m = metrics(&product);
                let late = product
                    .rows
                    .iter()
                    .zip(&m.shape_err)
                    .filter(|(row, _)| row[0] - t0 >= 10.5)
                    .map(|(_, e)| *e)
                    .fold(0.0, f64::max);
                eprintln!("  shape error on [10.5, 15] s: {late:.3e} rad");
                assert!(
                    late < 1e-8,
                    "t0 = {t0}: shape error {late:e} rad after 10.5 s"
                );
                match &from_zero {
                    None => from_zero = Some(product),
                    Some(z) => {
                        let d = max_q_diff(z, &product);
                        eprintln!("  |q| from t0 = {t0} s against from 0, shifted: {d:.3e} rad");
                        assert!(d <= 1e-9, "t0 = {t0}: {d:e} rad");
                    }
                }
            }
        }
    }
}

/// With every default (the modal plant, `ctrl.zoh_comp`, `ctrl.delay =
/// auto`), started at 100 s the loop equals the one started at 0 shifted:
/// the task starts at startTime + task.t0.
#[test]
fn the_default_loop_follows_the_start_time() {
    let zero = run_loop(&spec(0.0, 2.0, 1e-3, MasterTime::Product, false), |_| {}).unwrap();
    let later = run_loop(&spec(100.0, 2.0, 1e-3, MasterTime::Sum, false), |_| {}).unwrap();
    let d = max_q_diff(&zero, &later);
    eprintln!("default loop from 100 s (t += h) against from 0 s: {d:.3e} rad");
    assert!(d <= 1e-9, "{d:e} rad");
    let m = metrics(&later);
    let worst = later
        .rows
        .iter()
        .zip(&m.shape_err)
        .filter(|(row, _)| row[0] - 100.0 >= 0.5)
        .map(|(_, e)| *e)
        .fold(0.0, f64::max);
    assert!(worst < 1e-5, "shape error from 100 s: {worst:e} rad");
}

/// The plant and controller started and stepped by hand (Gauss-Seidel).
fn coupled(t0: f64, t_end: f64, ctrl: &[(&str, f64)]) -> Coupled {
    let dir = fmus();
    Coupled::start(
        &dir.join("ContinuumSpaceRobot.fmu"),
        &dir.join("ExplicitTimeController.fmu"),
        (t0, t_end),
        &[],
        &owned(ctrl),
    )
    .unwrap()
}

/// Steps of the given lengths: the first that jumps over a sample instant
/// answers fmi2Warning, later ones are counted, fmi2Terminate reports the
/// count with a warning status.
fn off_grid_warnings(steps: &[f64]) -> (u64, u64, usize) {
    let total: f64 = steps.iter().sum();
    let mut lp = coupled(0.0, total + 1.0, &PAPER_CTRL);
    let mut t = 0.0;
    for &h in steps {
        lp.exchange().unwrap();
        lp.step(t, h).unwrap();
        t += h;
    }
    lp.ctrl.terminate().unwrap();
    let w = lp.ctrl.warnings;
    (w.do_step, w.terminate, steps.len())
}

#[test]
fn steps_over_sample_instants_answer_a_warning() {
    // random steps in [0.5, 1.5] ms (a fixed sequence)
    let mut z: u64 = 0x2545_F491_4F6C_DD1D;
    let random: Vec<f64> = (0..400)
        .map(|_| {
            z ^= z << 13;
            z ^= z >> 7;
            z ^= z << 17;
            5e-4 + 1e-3 * (z >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect();
    for (what, steps) in [
        ("random 0.5-1.5 ms", random),
        ("10 ms", vec![1e-2; 30]),
        ("1 ms", vec![1e-3; 300]),
        ("0.5 ms", vec![5e-4; 600]),
    ] {
        let (do_step, terminate, n) = off_grid_warnings(&steps);
        eprintln!("{what}: {do_step} warning steps of {n}, fmi2Terminate warnings {terminate}");
        if what.ends_with("ms") && (what.starts_with("1 ") || what.starts_with("0.5")) {
            assert_eq!((do_step, terminate), (0, 0), "{what}");
        } else {
            // only the first off-grid step answers fmi2Warning
            assert_eq!((do_step, terminate), (1, 1), "{what}");
        }
    }
}

/// The plant's initial outputs (the controller's measured inputs).
fn plant_outputs() -> (Vec<String>, Vec<f64>) {
    let dir = fmus();
    let mut p = Slave::load(&dir.join("ContinuumSpaceRobot.fmu"), "plant").unwrap();
    p.initialize(0.0, 20.0, &[]).unwrap();
    p.exit_initialization().unwrap();
    let names = Coupled::measured_names();
    let vrs = p.real_vrs(&names).unwrap();
    let mut v = vec![0.0; vrs.len()];
    p.get_reals(&vrs, &mut v).unwrap();
    (names, v)
}

/// The controller alone, its measured inputs set at every step to the
/// plant's initial outputs, for `seconds` at steps `h` from `t0`, the
/// master's time computed as `time` says: every output at every sample
/// instant, and the warnings.
fn controller_alone(
    t0: f64,
    seconds: f64,
    h: f64,
    time: MasterTime,
    inputs: &(Vec<String>, Vec<f64>),
) -> (Vec<u64>, u64) {
    let dir = fmus();
    let mut c = Slave::load(&dir.join("ExplicitTimeController.fmu"), "controller").unwrap();
    c.initialize(t0, t0 + seconds + 1.0, &[]).unwrap();
    let in_vrs = c.real_vrs(&inputs.0).unwrap();
    c.set_reals(&in_vrs, &inputs.1).unwrap();
    c.exit_initialization().unwrap();
    let out_names: Vec<String> = ["tau", "q_d", "qd_d", "qdd_d", "s", "e_pose"]
        .iter()
        .flat_map(|n| vector_names(n, 6))
        .collect();
    let out_vrs = c.real_vrs(&out_names).unwrap();
    let mut out = vec![0.0; out_vrs.len()];
    let n = (seconds / h).round() as usize;
    let every = (1e-3 / h).round() as usize;
    let mut bits = Vec::new();
    let mut t = t0;
    for i in 0..n {
        if time == MasterTime::Product {
            t = t0 + i as f64 * h;
        }
        c.set_reals(&in_vrs, &inputs.1).unwrap();
        if i % every == 0 {
            c.get_reals(&out_vrs, &mut out).unwrap();
            bits.extend(out.iter().map(|v| v.to_bits()));
        }
        c.do_step(t, h).unwrap();
        t += h;
    }
    c.terminate().unwrap();
    (bits, c.warnings.total())
}

/// The controller alone gives the same outputs bit for bit for both time
/// arithmetics, at 1 ms and 0.5 ms, from 0, 100 and 1000 s, with no warning
/// (12 s: the drifting clock parted the two after about 8 s from 0).
#[test]
fn the_controller_alone_is_the_same_for_any_time_arithmetic() {
    let inputs = plant_outputs();
    for t0 in [0.0, 100.0, 1000.0] {
        for h in [1e-3, 5e-4] {
            let (a, wa) = controller_alone(t0, 12.0, h, MasterTime::Product, &inputs);
            let (b, wb) = controller_alone(t0, 12.0, h, MasterTime::Sum, &inputs);
            let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
            eprintln!(
                "controller alone, t0 = {t0} s, h = {h} s: {differ} of {} values differ",
                a.len()
            );
            assert_eq!(a.len(), b.len());
            assert_eq!(differ, 0, "t0 = {t0}, h = {h}");
            assert_eq!((wa, wb), (0, 0), "t0 = {t0}, h = {h}");
        }
    }
}

/// Until every measured input was set, each output read and each step
/// answers fmi2Warning (the message is logged once); then none does.
#[test]
fn outputs_from_inputs_never_set_answer_a_warning() {
    let dir = fmus();
    let (names, values) = plant_outputs();
    let mut c = Slave::load(&dir.join("ExplicitTimeController.fmu"), "controller").unwrap();
    c.initialize(0.0, 1.0, &[]).unwrap();
    c.exit_initialization().unwrap();
    let tau = c.real_vrs(&vector_names("tau", 6)).unwrap();
    let ts = c.real_vrs(&["ctrl.Ts".to_string()]).unwrap();
    let mut out = [0.0; 6];
    let mut one = [0.0];
    // a parameter is no output: no warning
    c.get_reals(&ts, &mut one).unwrap();
    assert_eq!(c.warnings.total(), 0);
    c.get_reals(&tau, &mut out).unwrap();
    c.get_reals(&tau, &mut out).unwrap();
    assert_eq!(c.warnings.get_real, 2);
    c.do_step(0.0, 1e-3).unwrap();
    assert_eq!(c.warnings.do_step, 1);
    // all but one element set: still warned
    let vrs = c.real_vrs(&names).unwrap();
    c.set_reals(&vrs[..vrs.len() - 1], &values[..values.len() - 1])
        .unwrap();
    c.get_reals(&tau, &mut out).unwrap();
    c.do_step(1e-3, 1e-3).unwrap();
    assert_eq!((c.warnings.get_real, c.warnings.do_step), (3, 2));
    // every one set: no more warnings
    c.set_reals(&vrs, &values).unwrap();
    c.get_reals(&tau, &mut out).unwrap();
    c.do_step(2e-3, 1e-3).unwrap();
    c.get_reals(&tau, &mut out).unwrap();
    assert_eq!((c.warnings.get_real, c.warnings.do_step), (3, 2));
}

/// A Jacobi master that does not pass the plant's outputs in Initialization
/// Mode reads the first `tau` from never-set inputs: warned. One that does
/// (and a Gauss-Seidel master) is not.
#[test]
fn jacobi_masters_hear_of_inputs_never_set() {
    let dir = fmus();
    for controller_first in [true, false] {
        let mut lp = Coupled::start_in_order(
            &dir.join("ContinuumSpaceRobot.fmu"),
            &dir.join("ExplicitTimeController.fmu"),
            (0.0, 1.0),
            &[],
            &[],
            controller_first,
        )
        .unwrap();
        for k in 0..5 {
            lp.exchange_jacobi().unwrap();
            lp.step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let w = lp.ctrl.warnings;
        eprintln!("controller first {controller_first}: {w:?}");
        if controller_first {
            assert_eq!((w.get_real, w.do_step), (1, 0), "{w:?}");
        } else {
            assert_eq!(w.total(), 0, "{w:?}");
        }
    }
}

#[test]
fn a_negative_task_start_is_refused() {
    let dir = fmus();
    let mut c = Slave::load(&dir.join("ExplicitTimeController.fmu"), "controller").unwrap();
    c.initialize(0.0, 1.0, &[]).unwrap();
    let e = c.set("task.t0", -0.5).unwrap_err().to_string();
    assert!(e.contains("task.t0"), "{e}");
}
