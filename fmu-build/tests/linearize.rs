//! `fmu-build linearize` against the modal integrator: at states at rest
//! under their holding torque, the frequencies of the bending modes from
//! the eigenvalues of `A` (linearized through the plant archive's Model
//! Exchange interface and its directional derivatives) equal to 1e-6
//! relative the frequencies `sqrt(mu_j)` of `-A^-1 K_eff` that the modal
//! integrator propagates at the same state
//! (`Simulation::bending_frequencies`). With the joint force in the paper's
//! coordinates the holding torque turns with each bending plane, so the
//! three modes across the planes are neutral (`K_eff` about 0 there): both
//! give them below 1/100 of the slowest stiff mode (the modal integrator's
//! `K_eff` by forward differences puts them near 0.5 rad/s, the
//! linearization near 1e-3 rad/s). The matrices' files and shapes are checked
//! too.

mod common;

use common::fmus;
use fmu_build::linearize::{linearize, write, Spec};
use nalgebra::Vector6;
use spacerobot::model::coords::Coords;
use spacerobot::model::integrate::Settings;
use spacerobot::model::simulation::{Disturbance, Simulation, Start};
use spacerobot::model::{holding_torque, Params};

/// The plant's default `theta_reg` (its start value).
fn theta_reg() -> f64 {
    let md = spacerobot::fmus::plant::description();
    match md.variable_by_name("theta_reg").unwrap().var_type {
        model_description::VarType::Real { start, .. } => start.unwrap(),
        _ => unreachable!(),
    }
}

/// The modal integrator's frequencies at rest at `q` under its holding torque.
fn modal_frequencies(q: [f64; 6]) -> Vector6<f64> {
    let q = Vector6::from_column_slice(&q);
    let params = Params::default();
    let tau = Vector6::from_column_slice(&holding_torque(&params, &q));
    let mut sim = Simulation::with_input(
        params,
        theta_reg(),
        Settings::default(),
        &Start::at_rest(q),
        Coords::Paper,
    )
    .unwrap();
    sim.bending_frequencies(0.0, &tau, &Vector6::zeros(), &Disturbance::NONE)
        .unwrap()
}

#[test]
fn bending_frequencies_equal_the_modal_integrators() {
    let fmu = fmus().join("ContinuumSpaceRobot.fmu");
    for q in [[0.8; 6], [0.3, 0.6, -1.2, 0.9, 2.0, 0.4]] {
        let mut spec = Spec::new(fmu.clone());
        spec.q = q;
        let lin = linearize(&spec).unwrap();
        assert_eq!(lin.a.shape(), (19, 19));
        assert_eq!(lin.b.shape(), (19, 6));
        assert_eq!(lin.c.shape(), (lin.outputs.len(), 19));
        assert_eq!(lin.outputs.len(), 6 + 6 + 3 + 4);
        let modal = modal_frequencies(q);
        // the positive imaginary parts: the three stiff modes on top
        let lin_w = lin.frequencies(0.0);
        let stiff: Vec<f64> = lin_w[lin_w.len() - 3..].to_vec();
        let mut worst: f64 = 0.0;
        for (k, w) in stiff.iter().enumerate() {
            let m = modal[3 + k];
            let rel = (w - m).abs() / m;
            worst = worst.max(rel);
            assert!(
                rel <= 1e-6,
                "q = {q:?}: mode {k}: {w} rad/s vs modal {m} ({rel:e})"
            );
        }
        // the neutral modes: every other eigenvalue and the modal's three
        // smallest are near zero
        let largest_other = lin
            .eigenvalues
            .iter()
            .map(|e| e.norm())
            .filter(|n| *n < stiff[0] * 0.5)
            .fold(0.0, f64::max);
        let neutral: Vec<f64> = modal.iter().take(3).copied().collect();
        eprintln!(
            "q = {q:?}: stiff modes {stiff:?} rad/s, worst relative difference to the modal integrator {worst:.1e}; neutral: eigenvalues up to {largest_other:.1e}, modal {neutral:?}"
        );
        assert!(largest_other < 1e-2 * stiff[0], "{largest_other}");
        for m in neutral {
            assert!(m.is_nan() || m < 1e-2 * stiff[0], "{modal}");
        }
    }
    let dir = std::env::temp_dir().join(format!("linearize-test-{}", std::process::id()));
    let lin = linearize(&Spec::new(fmu)).unwrap();
    let files = write(&lin, &dir).unwrap();
    assert_eq!(files.len(), 5);
    let a = std::fs::read_to_string(dir.join("A.csv")).unwrap();
    assert!(a.starts_with("row,state.x[1],"));
    assert_eq!(a.lines().count(), 20);
    assert!(a.lines().nth(1).unwrap().starts_with("der(state.x[1]),"));
    let _ = std::fs::remove_dir_all(&dir);
}
