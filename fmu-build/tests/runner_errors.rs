//! The runner's error texts carry what the FMU logged: a bad parameter stops
//! the run with an error that names the instance, the FMI call, the
//! parameter and its value.

mod common;

use common::fmus;
use fmu_build::cosim::{run_loop, LoopSpec};

fn spec(plant: &[(&str, f64)], ctrl: &[(&str, f64)]) -> LoopSpec {
    let dir = fmus();
    LoopSpec {
        plant: dir.join("ContinuumSpaceRobot.fmu"),
        controller: dir.join("ExplicitTimeController.fmu"),
        t_start: 0.0,
        t_end: 0.01,
        h: 1e-3,
        plant_params: plant.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
        controller_params: ctrl.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
        record_every: 1,
        time: Default::default(),
        order: Default::default(),
    }
}

#[test]
fn bad_parameters_are_reported_with_the_fmus_message() {
    let e = run_loop(&spec(&[], &[("ctrl.m", 0.7)]), |_| {})
        .unwrap_err()
        .to_string();
    eprintln!("{e}");
    // outside its declared range: refused when the runner sets it
    assert!(e.starts_with("controller: setting ctrl.m = 0.7"), "{e}");
    assert!(
        e.contains("the FMU logged") && e.contains("ctrl.m = 0.7 must be in (0, 0.5)"),
        "{e}"
    );
    let e = run_loop(&spec(&[("h_max", -1.0)], &[]), |_| {})
        .unwrap_err()
        .to_string();
    eprintln!("{e}");
    assert!(e.starts_with("plant: setting h_max = -1"), "{e}");
    assert!(e.contains("h_max = -1 must be > 0"), "{e}");
    // a check across parameters stays at initialization: a negative start bending angle
    let e = run_loop(&spec(&[("q_start[2]", -0.1)], &[]), |_| {})
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("plant: fmi2ExitInitializationMode"), "{e}");
    assert!(e.contains("q_start[2] = -0.1"), "{e}");
    // a good run afterwards: no stale message is attached to anything
    let r = run_loop(&spec(&[], &[]), |_| {}).unwrap();
    assert_eq!(r.steps, 10);
}
