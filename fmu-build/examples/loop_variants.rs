//! The combined scenario in several plant/controller settings, side by side:
//! the paper's scheme (plant explicit Euler at 1 ms, `ctrl.zoh_comp = false`)
//! against the accurate plant (RK4 at 0.1 ms) with and without the
//! controller's zero-order-hold correction, RK4 at 1 ms, and both FMUs on
//! their defaults (the modal plant). Prints the figures and writes
//! `out/variants/sampled_data.png` (shape tracking error and end-effector error
//! over time), which shows what the sampled-data effect costs and what the
//! correction recovers.
//!
//! Run: `cargo run --release -p fmu-build --example loop_variants -- [T_END]`
use fmu_build::cosim::{run_loop, LoopSpec};
use fmu_build::mainjob::metrics;
use fmu_build::plot::{plot_panels, Panel, Series};
use std::path::PathBuf;

fn series(v: &[(String, Vec<f64>)]) -> Vec<Series<'_>> {
    v.iter()
        .map(|(n, y)| Series {
            label: n.clone(),
            y,
        })
        .collect()
}

/// A setting: its name, plant parameters, controller parameters.
type Variant = (
    &'static str,
    Vec<(&'static str, f64)>,
    Vec<(&'static str, f64)>,
);

fn main() {
    let dir = PathBuf::from("target/fmu");
    let t_end: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(15.0);
    let variants: [Variant; 5] = [
        (
            "paper: Euler 1 ms, no zoh_comp",
            vec![("solver", 1.0)],
            vec![("ctrl.zoh_comp", 0.0)],
        ),
        (
            "RK4 0.1 ms, no zoh_comp",
            vec![("solver", 2.0), ("h_max", 1e-4)],
            vec![("ctrl.zoh_comp", 0.0)],
        ),
        (
            "RK4 0.1 ms, zoh_comp",
            vec![("solver", 2.0), ("h_max", 1e-4)],
            vec![],
        ),
        ("RK4 1 ms, zoh_comp", vec![("solver", 2.0)], vec![]),
        ("defaults: modal, zoh_comp", vec![], vec![]),
    ];
    let mut t = Vec::new();
    let mut shape = Vec::new();
    let mut pos = Vec::new();
    for (name, pp, cp) in &variants {
        let spec = LoopSpec {
            plant: dir.join("ContinuumSpaceRobot.fmu"),
            controller: dir.join("ExplicitTimeController.fmu"),
            t_start: 0.0,
            t_end,
            h: 1e-3,
            plant_params: pp.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            controller_params: cp.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            record_every: 10,
            time: Default::default(),
            order: Default::default(),
        };
        match run_loop(&spec, |_| {}) {
            Ok(r) => {
                let m = metrics(&r);
                let n = m.pos_err.len() - 1;
                let tt = r.column("time").unwrap();
                let at = |x: f64| m.shape_err[tt.iter().position(|v| *v >= x - 1e-9).unwrap_or(n)];
                let smax = m.shape_err.iter().cloned().fold(0.0, f64::max);
                println!(
                    "{name}: final pos {:.3e} m, att {:.3e} deg; shape error max {smax:.3e}, at 1 s {:.3e}, 2.5 s {:.3e}, end {:.3e} rad; \
                     peak bending speed {:.3}, peak tau {:.0}, RTF {:.1}",
                    m.pos_err[n], m.att_err_deg[n], at(1.0), at(2.5), m.shape_err[n], m.peak_bending_speed, m.peak_tau, t_end / r.wall_seconds
                );
                t = tt;
                shape.push((name.to_string(), m.shape_err));
                pos.push((name.to_string(), m.pos_err));
            }
            Err(e) => println!("{name}: error {e}"),
        }
    }
    let out = PathBuf::from("out/variants");
    std::fs::create_dir_all(&out).unwrap();
    let panels = [
        Panel {
            title: "Shape tracking error |x(q) - x(q_d)|".into(),
            y_label: "rad".into(),
            log_y: true,
            series: series(&shape),
        },
        Panel {
            title: "End-effector position error".into(),
            y_label: "m".into(),
            log_y: true,
            series: series(&pos),
        },
    ];
    let png = out.join("sampled_data.png");
    plot_panels(&png, &t, &panels).unwrap();
    println!("wrote {}", png.display());
}
