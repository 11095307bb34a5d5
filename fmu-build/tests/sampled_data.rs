//! The sampled-data effect through the two FMUs and the Rust runner (issue
//! 5): the torque is held over each 1 ms communication step while the plant
//! integrates accurately (RK4, `h_max = 1e-4`). Without `ctrl.zoh_comp` the
//! loop loses tracking; with it the shape tracking error at 2.5 s is far
//! below the library-level bound (3e-4 rad), as in
//! `tests/tracker.rs`, now with the previous sample kept across fmi2DoStep.

mod common;

use common::fmus;
use fmu_build::cosim::{run_loop, LoopSpec};
use fmu_build::mainjob::metrics;

fn shape_error_at_end(zoh_comp: bool) -> f64 {
    let dir = fmus();
    let spec = LoopSpec {
        plant: dir.join("ContinuumSpaceRobot.fmu"),
        controller: dir.join("ExplicitTimeController.fmu"),
        t_start: 0.0,
        t_end: 2.5,
        h: 1e-3,
        plant_params: vec![("solver".into(), 2.0), ("h_max".into(), 1e-4)],
        controller_params: vec![("ctrl.zoh_comp".into(), zoh_comp as i32 as f64)],
        record_every: 100,
        time: Default::default(),
        order: Default::default(),
    };
    let r = run_loop(&spec, |_| {}).unwrap();
    *metrics(&r).shape_err.last().unwrap()
}

#[test]
fn zoh_comp_recovers_tracking_with_an_accurate_plant() {
    let (off, on) = (shape_error_at_end(false), shape_error_at_end(true));
    eprintln!("RK4 plant at 0.1 ms, torque held 1 ms: |x(q) - x(q_d)| at 2.5 s {off:.3e} rad without ctrl.zoh_comp, {on:.3e} rad with it");
    assert!(off > 3e-3, "{off}");
    assert!(on < 3e-5, "{on}");
}
