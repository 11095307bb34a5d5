//! The controller is a sampled-data system with period `ctrl.Ts`: it samples
//! at `t0 + k Ts` and holds its outputs in between, so the closed loop does
//! not depend on how the master cuts time between sample instants. With a
//! plant whose internal steps divide every step (RK4 at 0.1 ms), 1 ms steps,
//! 0.5 ms steps and a mixed sequence that lands on the sample instants give
//! the same loop to 1e-9 rad; steps that jump over sample instants still run.

mod common;

use common::fmus;
use fmu_build::cosim::{vector_names, Coupled};

const T_END: f64 = 0.3;

/// Runs the loop with the given step pattern (repeated) and returns `q` at
/// every `every_ms` milliseconds.
fn run_every(pattern: &[f64], plant: &[(&str, f64)], every_ms: usize) -> Vec<[f64; 6]> {
    let dir = fmus();
    let params: Vec<(String, f64)> = plant.iter().map(|(k, v)| (k.to_string(), *v)).collect();
    let mut lp = Coupled::start(
        &dir.join("ContinuumSpaceRobot.fmu"),
        &dir.join("ExplicitTimeController.fmu"),
        (0.0, T_END + 0.01),
        &params,
        &[],
    )
    .unwrap();
    let q_vrs = lp.plant.real_vrs(&vector_names("q", 6)).unwrap();
    let mut out = Vec::new();
    let mut t = 0.0;
    let mut k = 0usize;
    let mut i = 0usize;
    while t < T_END - 1e-12 {
        let h = pattern[i % pattern.len()];
        i += 1;
        lp.exchange().unwrap();
        if (t * 1e3 - (k * every_ms) as f64).abs() < 1e-6 {
            let mut q = [0.0; 6];
            lp.plant.get_reals(&q_vrs, &mut q).unwrap();
            out.push(q);
            k += 1;
        }
        lp.step(t, h).unwrap();
        t += h;
    }
    out
}

fn run(pattern: &[f64], plant: &[(&str, f64)]) -> Vec<[f64; 6]> {
    run_every(pattern, plant, 1)
}

fn max_diff(a: &[[f64; 6]], b: &[[f64; 6]]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn steps_between_sample_instants_do_not_change_the_loop() {
    let rk4 = [("solver", 2.0), ("h_max", 1e-4)];
    let ms = run(&[1e-3], &rk4);
    let half = run(&[5e-4], &rk4);
    let mixed = run(&[5e-4, 5e-4, 1e-3, 2e-4, 3e-4, 5e-4], &rk4);
    let (d_half, d_mixed) = (max_diff(&ms, &half), max_diff(&ms, &mixed));
    eprintln!("max |q| difference to 1 ms steps: 0.5 ms {d_half:.3e} rad, mixed {d_mixed:.3e} rad ({} points)", ms.len());
    assert!(ms.len() >= 300);
    assert!(d_half <= 1e-9, "0.5 ms steps: {d_half:e}");
    assert!(d_mixed <= 1e-9, "mixed steps: {d_mixed:e}");
    // the comparison can fail: without the hold the controller would sample
    // at 0.5 ms; a loop at another sample period differs
    let ts2 = {
        let dir = fmus();
        let mut lp = Coupled::start(
            &dir.join("ContinuumSpaceRobot.fmu"),
            &dir.join("ExplicitTimeController.fmu"),
            (0.0, T_END + 0.01),
            &[("solver".to_string(), 2.0), ("h_max".to_string(), 1e-4)],
            &[("ctrl.Ts".to_string(), 5e-4)],
        )
        .unwrap();
        let q_vrs = lp.plant.real_vrs(&vector_names("q", 6)).unwrap();
        let mut out = Vec::new();
        for k in 0..(T_END / 5e-4).round() as usize {
            lp.exchange().unwrap();
            if k % 2 == 0 {
                let mut q = [0.0; 6];
                lp.plant.get_reals(&q_vrs, &mut q).unwrap();
                out.push(q);
            }
            lp.step(k as f64 * 5e-4, 5e-4).unwrap();
        }
        out
    };
    let d_ts = max_diff(&ms, &ts2);
    eprintln!("Ts = 0.5 ms instead: {d_ts:.3e} rad");
    assert!(
        d_ts > 1e-7,
        "a different sample period gave the same loop: {d_ts:e}"
    );
}

#[test]
fn the_default_plant_is_within_its_accuracy_at_any_aligned_steps() {
    let ms = run(&[1e-3], &[]);
    let mixed = run(&[5e-4, 5e-4, 1e-3, 2e-4, 3e-4, 5e-4], &[]);
    let d = max_diff(&ms, &mixed);
    eprintln!("default plant, mixed vs 1 ms steps: {d:.3e} rad");
    assert!(d <= 1e-6, "{d:e}");
}

#[test]
fn steps_that_jump_over_sample_instants_still_run() {
    // 0.7 ms steps: most jump over a sample instant; the loop keeps tracking
    let rk4 = [("solver", 2.0), ("h_max", 1e-4)];
    let odd = run_every(&[7e-4], &rk4, 7);
    let ms = run_every(&[1e-3], &rk4, 7);
    let n = odd.len().min(ms.len());
    assert!(n >= 40, "{n} points");
    let d = max_diff(&ms[..n], &odd[..n]);
    eprintln!("0.7 ms steps vs 1 ms, every 7 ms: {d:.3e} rad ({n} points)");
    assert!(d > 0.0 && d < 1e-2, "{d:e}");
}

/// Initialized before or after its inputs are set, the controller gives the
/// same Gauss-Seidel run, bit for bit: its planner starts from its first
/// sample. The plant starts away from `plan.q_start` so that the start matters.
#[test]
fn initialization_order_does_not_matter() {
    let dir = fmus();
    let plant = [
        ("q_start[2]".to_string(), 0.83),
        ("q_start[4]".to_string(), 0.78),
    ];
    let run = |controller_first: bool| {
        let mut lp = Coupled::start_in_order(
            &dir.join("ContinuumSpaceRobot.fmu"),
            &dir.join("ExplicitTimeController.fmu"),
            (0.0, 0.31),
            &plant,
            &[],
            controller_first,
        )
        .unwrap();
        let names: Vec<String> = vector_names("q", 6)
            .into_iter()
            .chain(vector_names("ee.r", 3))
            .collect();
        let vrs = lp.plant.real_vrs(&names).unwrap();
        let mut out = Vec::new();
        for k in 0..300 {
            lp.exchange().unwrap();
            out.extend(lp.tau.iter().map(|v| v.to_bits()));
            lp.step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let mut end = vec![0.0; names.len()];
        lp.plant.get_reals(&vrs, &mut end).unwrap();
        out.extend(end.iter().map(|v| v.to_bits()));
        out
    };
    let (after, first) = (run(false), run(true));
    assert_eq!(after.len(), first.len());
    let differ = after.iter().zip(&first).filter(|(a, b)| a != b).count();
    assert_eq!(differ, 0, "{differ} of {} values differ", after.len());
}
