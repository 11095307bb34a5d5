//! The plant is accurate by default: with every integrator parameter at the
//! FMU's start value (no tolerance from the master), under a torque held over
//! each communication step it stays within 1e-6 rad and 1e-7 m of a converged
//! run (RK4 at 2e-6 s) at 1 ms and 10 ms steps, with |P| <= 1e-8 kg m/s; with
//! no torque (the arm springs from Table 2 and swings through straight) the
//! energy drifts by at most 1e-6 of itself in 1 s and |P| stays <= 1e-6.

mod common;

use common::scenarios::{converged, distance, held_torque, run};
use spacerobot::fmus::plant;
use spacerobot::model::integrate::{Settings, Solver};

/// The integrator settings of the plant's start values.
fn defaults() -> Settings {
    let md = plant::description();
    let start = |name: &str| md.variable_by_name(name).unwrap().start_as_f64().unwrap();
    assert_eq!(
        start("solver"),
        4.0,
        "the default integrator is the modal method"
    );
    Settings {
        solver: Solver::Modal,
        h_max: start("h_max"),
        tol: start("tol"),
        // the simulation conserves the momentum of its start (zero here)
        ..Settings::default()
    }
}

fn held(h: f64, t_end: f64) {
    let reference = run(&converged(), h, t_end, &held_torque).unwrap();
    let r = run(&defaults(), h, t_end, &held_torque).unwrap();
    let (dq, de) = distance(&r, &reference);
    eprintln!(
        "held torque, h = {h} s, {t_end} s: max dq {dq:.3e} rad, max dee {de:.3e} m, max |P| {:.3e}, {:.2} evaluations/ms (and {:.2} velocity, {:.2} configuration passes alone)",
        r.p_max,
        r.evaluations as f64 / (t_end * 1e3),
        r.partial as f64 / (t_end * 1e3),
        r.configurations as f64 / (t_end * 1e3)
    );
    assert!(dq <= 1e-6, "joint angles {dq:e} rad from the converged run");
    assert!(de <= 1e-7, "end effector {de:e} m from the converged run");
    assert!(r.p_max <= 1e-8, "|P| = {:e}", r.p_max);
    // the converged run itself keeps the momentum: the comparison is fair
    assert!(
        reference.p_max <= 1e-8,
        "reference |P| = {:e}",
        reference.p_max
    );
}

#[test]
fn held_torque_1ms_steps_by_default() {
    held(1e-3, 2.0);
}

#[test]
fn held_torque_10ms_steps_by_default() {
    held(1e-2, 1.0);
}

#[test]
fn free_swing_keeps_energy_and_momentum_by_default() {
    let r = run(&defaults(), 1e-3, 1.0, &|_, _| nalgebra::Vector6::zeros()).unwrap();
    eprintln!(
        "free swing: energy drift {:.3e}, max |P| {:.3e}, {:.1} evaluations/ms (and {:.1} velocity, {:.1} configuration passes alone)",
        r.energy_drift,
        r.p_max,
        r.evaluations as f64 / 1e3,
        r.partial as f64 / 1e3,
        r.configurations as f64 / 1e3
    );
    assert!(r.energy_drift <= 1e-6, "energy drift {:e}", r.energy_drift);
    assert!(r.p_max <= 1e-6, "|P| = {:e}", r.p_max);
    // the swing is large: it passes through straight
    let min_theta =
        r.q.iter()
            .map(|q| q[1].min(q[3]).min(q[5]))
            .fold(f64::INFINITY, f64::min);
    assert!(
        min_theta < 0.1,
        "no large swing: smallest theta {min_theta}"
    );
}

/// The modal integrator follows a tightened tolerance (where its
/// interpolated slow terms limit the step it evaluates them at every node):
/// on 0.3 s of the held-torque scenario at 1 ms steps the distance to the
/// converged run shrinks with the tolerance down to 1e-11, where it is at
/// the converged run's own level (1e-12 rad, 1e-13 m).
#[test]
fn held_torque_follows_a_tight_tolerance() {
    let reference = run(&converged(), 1e-3, 0.3, &held_torque).unwrap();
    let mut last = f64::INFINITY;
    for tol in [1e-7, 1e-9, 1e-11] {
        let s = Settings { tol, ..defaults() };
        let r = run(&s, 1e-3, 0.3, &held_torque).unwrap();
        let (dq, de) = distance(&r, &reference);
        eprintln!(
            "tol {tol:e}: max dq {dq:.3e} rad, max dee {de:.3e} m, {:.2} evaluations/ms",
            r.evaluations as f64 / 300.0
        );
        assert!(
            dq < last || dq <= 1e-12,
            "tol {tol:e}: dq {dq:e} after {last:e}"
        );
        last = dq;
    }
    assert!(last <= 1e-12, "tol 1e-11: dq {last:e} rad");
}
