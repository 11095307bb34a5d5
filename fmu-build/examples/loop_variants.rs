//! Runs the combined scenario in several plant/controller settings and prints
//! the figures (developer aid; the tests check the same numbers).
use fmu_build::cosim::{run_loop, LoopSpec};
use fmu_build::mainjob::metrics;
use std::path::PathBuf;

fn main() {
    let dir = PathBuf::from("target/fmu");
    let t_end: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(15.0);
    for (name, pp, cp) in [
        ("RK4 1e-4, zoh, fb1", vec![("h_max", 1e-4)], vec![]),
        (
            "RK4 1e-4, zoh, fb0",
            vec![("h_max", 1e-4)],
            vec![("plan.feedback", 0.0)],
        ),
    ] {
        let spec = LoopSpec {
            plant: dir.join("ContinuumSpaceRobot.fmu"),
            controller: dir.join("ExplicitTimeController.fmu"),
            t_end,
            h: 1e-3,
            plant_params: pp.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            controller_params: cp.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            record_every: 10,
        };
        match run_loop(&spec, |_| {}) {
            Ok(r) => {
                let m = metrics(&r);
                let n = m.pos_err.len() - 1;
                let jmax = m.joint_err.iter().cloned().fold(0.0, f64::max);
                let t = r.column("time").unwrap();
                let at = |tt: f64| m.joint_err[t.iter().position(|x| *x >= tt - 1e-9).unwrap_or(n)];
                println!("{name}: pos {:.3e} m, att {:.3e} deg, joint err max {:.3e}, at 1 s {:.3e}, 2.5 s {:.3e}, end {:.3e}, peak qd {:.3}, peak tau {:.0}, RTF {:.1}",
                    m.pos_err[n], m.att_err_deg[n], jmax, at(1.0), at(2.5), m.joint_err[n], m.peak_joint_speed, m.peak_tau, t_end / r.wall_seconds);
            }
            Err(e) => println!("{name}: error {e}"),
        }
    }
}
