//! Cost and accuracy of the plant's integrators on the scenarios of
//! `tests/common/scenarios.rs`: per method, dynamics evaluations per simulated
//! millisecond, microseconds per 1 ms communication step, and the distance to
//! a converged run (RK4 at 2e-6 s) under the same held torque; for the free
//! swing, the relative energy drift and the largest |P|.
//!
//! Run: `cargo bench --bench integrators` (`-- quick` skips the 10 ms case)

#[path = "../tests/common/scenarios.rs"]
mod scenarios;

use scenarios::{converged, distance, held_torque, run};
use spacerobot::model::integrate::{Settings, Solver};

fn main() {
    let quick = std::env::args().any(|a| a == "quick");
    let t_end: f64 = std::env::var("T_END")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2.0);
    let methods: Vec<(&str, Settings)> = vec![
        (
            "rk4 h_max=1e-3",
            Settings {
                solver: Solver::Rk4,
                h_max: 1e-3,
                ..Settings::default()
            },
        ),
        (
            "rk4 h_max=1e-4",
            Settings {
                solver: Solver::Rk4,
                h_max: 1e-4,
                ..Settings::default()
            },
        ),
        (
            "dp5 tol=1e-8",
            Settings {
                solver: Solver::Adaptive,
                h_max: 1e-3,
                tol: 1e-8,
                ..Settings::default()
            },
        ),
        (
            "modal tol=1e-8",
            Settings {
                solver: Solver::Modal,
                h_max: 1e-3,
                tol: 1e-8,
                ..Settings::default()
            },
        ),
        (
            "modal tol=1e-10",
            Settings {
                solver: Solver::Modal,
                h_max: 1e-3,
                tol: 1e-10,
                ..Settings::default()
            },
        ),
        (
            "dp5 tol=1e-10",
            Settings {
                solver: Solver::Adaptive,
                h_max: 1e-3,
                tol: 1e-10,
                ..Settings::default()
            },
        ),
    ];
    let mut methods = methods;
    let extra = std::env::var("MODAL_TOLS").unwrap_or_default();
    for t in extra.split(',').filter(|t| !t.is_empty()) {
        let (tol, hmax) = t.split_once('@').unwrap_or((t, "1e-3"));
        let name: &'static str =
            Box::leak(format!("modal tol={tol} h_max={hmax}").into_boxed_str());
        methods.push((
            name,
            Settings {
                solver: Solver::Modal,
                h_max: hmax.parse().unwrap(),
                tol: tol.parse().unwrap(),
                ..Settings::default()
            },
        ));
    }
    let only = std::env::var("METHODS").unwrap_or_default();
    let methods: Vec<_> = methods
        .into_iter()
        .filter(|(n, _)| only.is_empty() || only.split(',').any(|o| n.starts_with(o)))
        .collect();
    let comm_env: Vec<f64> = std::env::var("COMMS")
        .unwrap_or_default()
        .split(',')
        .filter_map(|v| v.parse().ok())
        .collect();
    let comms: &[f64] = if !comm_env.is_empty() {
        &comm_env
    } else if quick {
        &[1e-3]
    } else {
        &[1e-3, 1e-2]
    };
    for &h in comms {
        let reference = run(&converged(), h, t_end, &held_torque).unwrap();
        println!("held torque, {t_end} s, communication step {h} s (reference: RK4 at 2e-6 s)");
        println!(
            "{:<22} {:>10} {:>10} {:>12} {:>12} {:>12}",
            "method", "evals/ms", "us/1ms", "max dq rad", "max dee m", "max |P|"
        );
        for (name, s) in &methods {
            match run(s, h, t_end, &held_torque) {
                Ok(r) => {
                    let (dq, de) = distance(&r, &reference);
                    let ms = t_end * 1e3;
                    println!(
                        "{:<22} {:>10.2} {:>10.2} {:>12.3e} {:>12.3e} {:>12.3e}",
                        name,
                        r.evaluations as f64 / ms,
                        r.wall / ms * 1e6,
                        dq,
                        de,
                        r.p_max
                    );
                }
                Err(e) => println!("{name:<22} failed: {e}"),
            }
        }
    }
    println!("free swing (no torque), 1 s, communication step 1e-3 s");
    println!(
        "{:<22} {:>10} {:>10} {:>12} {:>12}",
        "method", "evals/ms", "us/1ms", "energy drift", "max |P|"
    );
    for (name, s) in &methods {
        match run(s, 1e-3, 1.0, &|_, _| nalgebra::Vector6::zeros()) {
            Ok(r) => println!(
                "{:<22} {:>10.2} {:>10.2} {:>12.3e} {:>12.3e}",
                name,
                r.evaluations as f64 / 1e3,
                r.wall / 1e3 * 1e6,
                r.energy_drift,
                r.p_max
            ),
            Err(e) => println!("{name:<22} failed: {e}"),
        }
    }
}
