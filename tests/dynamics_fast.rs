//! The composite-inertia dynamics against the body-by-body reference
//! (`model::dynamics::reference`) on 1,000 seeded random states: `M`,
//! `C nu`, the accelerations, the frames and the body positions agree to
//! 1e-12 relative; `M` is symmetric positive definite; a new `nu` at the
//! same configuration gives what a fresh evaluation gives.

use nalgebra::{DMatrix, Vector6};
use spacerobot::model::dynamics::reference;
use spacerobot::model::*;

mod common;
use common::*;

/// `|a - b|_max / (|b|_max + floor)`.
fn rel(a: &[f64], b: &[f64], floor: f64) -> f64 {
    let d = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let n = b.iter().map(|y| y.abs()).fold(0.0, f64::max);
    d / (n + floor)
}

/// A random state: bending angles in [0, 3.1] (one in eight segments
/// straight or nearly so), random bending plane, base pose and twist, joint
/// rates and forces.
fn random_state(rng: &mut SplitMix) -> (Configuration, Vector12, Vector6<f64>) {
    let mut x = Vector6::zeros();
    for i in 0..3 {
        let theta = match rng.next_u64() % 16 {
            0 => 0.0,
            1 => 1e-9 * rng.uniform(0.0, 1.0),
            _ => rng.uniform(0.0, 3.1),
        };
        let (a, b) = seg(theta, rng.uniform(-3.2, 3.2));
        x[2 * i] = a;
        x[2 * i + 1] = b;
    }
    let cfg = random_base(rng, x);
    let mut nu = random_nu(rng);
    nu *= rng.uniform(0.0, 3.0);
    let mut tau = Vector6::zeros();
    for t in tau.iter_mut() {
        *t = rng.uniform(-20.0, 20.0);
    }
    (cfg, nu, tau)
}

#[test]
fn composite_dynamics_equal_the_reference() {
    let model = Model::new(Params::default()).unwrap();
    let mut fast = Data::new(&model);
    let mut refd = Data::new(&model);
    let mut rng = SplitMix(2025);
    let (mut e_m, mut e_c, mut e_a, mut e_f) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for n in 0..1000 {
        let (cfg, nu, tau) = random_state(&mut rng);
        let delta = if n % 4 == 0 {
            random_nu(&mut rng).fixed_rows::<6>(6).into_owned()
        } else {
            Vector6::zeros()
        };
        let (m_ref, c_ref) = {
            let (m, c) = reference::dynamics_terms(&model, &mut refd, &cfg, &nu);
            (*m, *c)
        };
        let (m, c) = {
            let (m, c) = dynamics_terms(&model, &mut fast, &cfg, &nu);
            (*m, *c)
        };
        e_m = e_m.max(rel(m.as_slice(), m_ref.as_slice(), 0.0));
        e_c = e_c.max(rel(c.as_slice(), c_ref.as_slice(), 1e-12));
        assert_eq!(m, m.transpose(), "M not symmetric at {cfg:?}");
        let eig = DMatrix::from_column_slice(12, 12, m.as_slice())
            .symmetric_eigen()
            .eigenvalues;
        assert!(eig.min() > 0.0, "M not positive definite at {cfg:?}");
        // frames and body positions as the reference kinematics leaves them
        for (a, b) in fast.frames.iter().zip(&refd.frames) {
            for (u, v) in [
                (a.p.as_slice(), b.p.as_slice()),
                (a.r.as_slice(), b.r.as_slice()),
                (a.jv.as_slice(), b.jv.as_slice()),
                (a.jw.as_slice(), b.jw.as_slice()),
                (a.v.as_slice(), b.v.as_slice()),
                (a.w.as_slice(), b.w.as_slice()),
                (a.a_bias.as_slice(), b.a_bias.as_slice()),
                (a.alpha_bias.as_slice(), b.alpha_bias.as_slice()),
            ] {
                e_f = e_f.max(rel(u, v, 1e-12));
            }
        }
        for (a, b) in fast.bodies.iter().zip(&refd.bodies) {
            e_f = e_f.max(rel(a.p.as_slice(), b.p.as_slice(), 1e-12));
        }
        let a_ref =
            reference::forward_dynamics(&model, &mut refd, &cfg, &nu, &tau, &delta).unwrap();
        let a = forward_dynamics(&model, &mut fast, &cfg, &nu, &tau, &delta).unwrap();
        e_a = e_a.max(rel(a.as_slice(), a_ref.as_slice(), 1e-12));
    }
    println!(
        "max relative difference: M {e_m:.2e}, C nu {e_c:.2e}, nu_dot {e_a:.2e}, frames {e_f:.2e}"
    );
    assert!(e_m <= 1e-12, "M: {e_m:e}");
    assert!(e_c <= 1e-12, "C nu: {e_c:e}");
    assert!(e_a <= 1e-12, "nu_dot: {e_a:e}");
    assert!(e_f <= 1e-12, "frames: {e_f:e}");
}

#[test]
fn a_new_velocity_at_the_same_configuration_is_a_fresh_evaluation() {
    let model = Model::new(Params::default()).unwrap();
    let mut kept = Data::new(&model);
    let mut fresh = Data::new(&model);
    let mut rng = SplitMix(7);
    for _ in 0..50 {
        let (cfg, nu, _) = random_state(&mut rng);
        dynamics_terms(&model, &mut kept, &cfg, &nu);
        let nu2 = random_nu(&mut rng);
        let (m, c) = {
            let (m, c) = dynamics_terms(&model, &mut kept, &cfg, &nu2);
            (*m, *c)
        };
        let (mf, cf) = dynamics_terms(&model, &mut fresh, &cfg, &nu2);
        assert_eq!((m, c), (*mf, *cf));
        // the reference writing into the same data does not disturb it
        reference::dynamics_terms(&model, &mut kept, &cfg, &nu);
        let (m3, c3) = dynamics_terms(&model, &mut kept, &cfg, &nu2);
        assert_eq!((m, c), (*m3, *c3));
        assert_eq!(kept.frames[3].v, fresh.frames[3].v);
    }
}

#[test]
fn the_velocity_forms_equal_the_velocity_pass() {
    // `C nu` by the segments' velocity forms (built once per configuration,
    // then reused for every velocity) against the velocity pass, several
    // velocities per configuration, at rest and moving
    let model = Model::new(Params::default()).unwrap();
    let mut held = Data::new(&model);
    let mut fresh = Data::new(&model);
    let mut rng = SplitMix(11);
    let mut e_c = 0.0f64;
    for _ in 0..1000 {
        let (cfg, _, _) = random_state(&mut rng);
        assemble_mass_matrix(&model, &mut held, &cfg);
        for j in 0..4 {
            let mut nu = random_nu(&mut rng) * rng.uniform(0.0, 3.0);
            if j == 3 {
                nu = Vector12::zeros();
            }
            let c = dynamics::bias_forces_held(&model, &mut held, &nu).unwrap();
            let c_ref = *bias_forces(&model, &mut fresh, &cfg, &nu);
            e_c = e_c.max(rel(c.as_slice(), c_ref.as_slice(), 1e-12));
        }
    }
    println!("velocity forms vs the velocity pass: C nu max relative difference {e_c:.2e}");
    assert!(e_c <= 1e-12, "C nu: {e_c:e}");
}
