//! Dynamics of the robot model against physics: symmetry and definiteness of
//! M, Lagrange's equations in true coordinates, the reduced model, momentum,
//! centre of mass and energy conservation, and parameter validation.

use nalgebra::{Matrix3, SMatrix, SVector, UnitQuaternion, Vector3, Vector6};
use spacerobot::model::coords::bending_from_paper;
use spacerobot::model::integrate::{integrate, Settings, Solver, State, Workspace};
use spacerobot::model::momentum::{center_of_mass, momentum};
use spacerobot::model::*;

mod common;
use common::*;

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    let mut rng = SplitMix(11);
    for cfg in test_configurations(&mut rng) {
        let m = *assemble_mass_matrix(&model, &mut data, &cfg);
        assert!((m - m.transpose()).norm() <= 1e-14 * m.norm());
        let eig = m.symmetric_eigen().eigenvalues;
        assert!(
            eig.min() > 0.0,
            "M not positive definite: {eig:?} at {cfg:?}"
        );
        // kinetic energy from M equals the sum of the bodies' energies
        let nu = random_nu(&mut rng);
        dynamics_terms(&model, &mut data, &cfg, &nu);
        // the bodies' velocities: dynamics_terms fills only their positions
        forward_kinematics(&model, &mut data, &cfg, &nu);
        let mut k = 0.5 * model.params.base_mass * nu.fixed_rows::<3>(0).norm_squared();
        let w0 = nu.fixed_rows::<3>(3).into_owned();
        let i0 = data.r0 * Matrix3::from_diagonal(&model.params.base_inertia) * data.r0.transpose();
        k += 0.5 * w0.dot(&(i0 * w0));
        for (b, bd) in model.bodies.iter().zip(&data.bodies) {
            let iw = bd.r * Matrix3::from_diagonal(&b.inertia) * bd.r.transpose();
            k += 0.5 * b.mass * bd.v.norm_squared() + 0.5 * bd.w.dot(&(iw * bd.w));
        }
        let km = kinetic_energy(&data.mass, &nu);
        assert!(
            (k - km).abs() <= 1e-12 * k,
            "K = {k} vs nu^T M nu / 2 = {km}"
        );
    }
}

/// True coordinates: `Q = [r0, (phi0, theta0, psi0), x]`, `R0 = Rz(psi) Ry(theta) Rx(phi)`.
type Vec12 = SVector<f64, 12>;

fn config_of(qt: &Vec12) -> Configuration {
    let e = Vector3::new(qt[3], qt[4], qt[5]);
    Configuration::new(
        qt.fixed_rows::<3>(0).into_owned(),
        so3::quat_from_euler321(&e),
        qt.fixed_rows::<6>(6).into_owned(),
    )
}

/// `nu = T(Q) Qdot`: identity except `w0 = E(euler) euler_dot`.
fn t_matrix(qt: &Vec12) -> SMatrix<f64, 12, 12> {
    let (phi, theta, psi) = (qt[3], qt[4], qt[5]);
    let _ = phi;
    let rz = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), psi);
    let ry = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), theta);
    let mut t = SMatrix::<f64, 12, 12>::identity();
    let ex = rz * ry * Vector3::x();
    let ey = rz * Vector3::y();
    let ez = Vector3::z();
    for r in 0..3 {
        t[(3 + r, 3)] = ex[r];
        t[(3 + r, 4)] = ey[r];
        t[(3 + r, 5)] = ez[r];
    }
    t
}

fn m_true(model: &Model, data: &mut Data, qt: &Vec12) -> SMatrix<f64, 12, 12> {
    let t = t_matrix(qt);
    t.transpose() * assemble_mass_matrix(model, data, &config_of(qt)) * t
}

#[test]
fn velocity_product_term_equals_lagrange_in_true_coordinates() {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    let mut rng = SplitMix(5);
    let mut worst: f64 = 0.0;
    for cfg in test_configurations(&mut rng) {
        // true coordinates of this configuration
        let e = so3::euler321_from_matrix(&cfg.q0.to_rotation_matrix().into_inner());
        let mut qt = Vec12::zeros();
        qt.fixed_rows_mut::<3>(0).copy_from(&cfg.r0);
        qt.fixed_rows_mut::<3>(3).copy_from(&e);
        qt.fixed_rows_mut::<6>(6).copy_from(&cfg.x);
        let mut qtd = Vec12::zeros();
        for k in 0..12 {
            qtd[k] = rng.uniform(-1.0, 1.0);
        }
        // Lagrange: c_true = Mdot Qdot - d/dQ (Qdot^T M Qdot) / 2, by central differences
        let h = 1e-5;
        let mdot = (m_true(&model, &mut data, &(qt + qtd * h))
            - m_true(&model, &mut data, &(qt - qtd * h)))
            / (2.0 * h);
        let mut grad = Vec12::zeros();
        for k in 0..12 {
            let mut dq = Vec12::zeros();
            dq[k] = h;
            let kp = qtd.dot(&(m_true(&model, &mut data, &(qt + dq)) * qtd));
            let km = qtd.dot(&(m_true(&model, &mut data, &(qt - dq)) * qtd));
            grad[k] = (kp - km) / (2.0 * h);
        }
        let c_true = mdot * qtd - grad * 0.5;
        // ours: c_true = T^T (M Tdot Qdot + C nu)
        let t = t_matrix(&qt);
        let tdot_qd = (t_matrix(&(qt + qtd * h)) - t_matrix(&(qt - qtd * h))) / (2.0 * h) * qtd;
        let nu = t * qtd;
        let cfg = config_of(&qt);
        let (mass, bias) = dynamics_terms(&model, &mut data, &cfg, &nu);
        let ours = t.transpose() * (mass * tdot_qd + bias);
        let rel = (ours - c_true).norm() / c_true.norm();
        worst = worst.max(rel);
        assert!(
            rel < 1e-6,
            "C nu differs from Lagrange by {rel:e}: {ours:?} vs {c_true:?}"
        );
    }
    eprintln!("worst relative difference Kane vs Lagrange: {worst:e}");
}

#[test]
fn reduced_model_equals_full_forward_dynamics() {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    let mut rng = SplitMix(3);
    for cfg in test_configurations(&mut rng) {
        let nu = random_nu(&mut rng);
        let mut u = Vector6::zeros();
        for k in 0..6 {
            u[k] = rng.uniform(-50.0, 50.0);
        }
        let (a, b) = reduced_dynamics(&model, &mut data, &cfg, &nu).unwrap();
        let xdd = a.cholesky().unwrap().solve(&(u - b));
        let full = forward_dynamics(&model, &mut data, &cfg, &nu, &u, &Vector6::zeros()).unwrap();
        let fj = full.fixed_rows::<6>(6).into_owned();
        assert_close(&xdd, &fj, 1e-9, "A^-1 (u - B) vs full forward dynamics");
        // the disturbance delta enters as the joint force A delta
        let delta = Vector6::new(1.0, -2.0, 0.5, 3.0, -1.0, 0.25);
        let with_d = forward_dynamics(&model, &mut data, &cfg, &nu, &u, &delta).unwrap();
        let u_ad = u + a * delta;
        let with_ad = forward_dynamics(&model, &mut data, &cfg, &nu, &u_ad, &Vector6::zeros());
        let with_ad = with_ad.unwrap();
        assert_close(&with_d, &with_ad, 1e-9, "delta vs A delta");
    }
}

/// Smooth joint torques: hold the Table 2 bending against the stiffness, plus sums of sines.
fn smooth_torque(
    model: &Model,
    x_hold: Vector6<f64>,
) -> impl FnMut(f64, &Configuration) -> (Vector6<f64>, Vector6<f64>) {
    let k = model.stiffness;
    move |t: f64, _cfg: &Configuration| {
        let mut tau = x_hold * k;
        for j in 0..6 {
            let f = 1.0 + 0.3 * j as f64;
            tau[j] += 20.0 * (f * t).sin()
                + 8.0 * (2.7 * f * t).sin()
                + 200.0 * (0.5 * f * t).sin().powi(2);
        }
        (tau, Vector6::zeros())
    }
}

/// Momentum error and centre-of-mass motion over `t_end` with RK4 at step `h`.
fn momentum_run(h: f64, t_end: f64) -> (f64, f64) {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    let x0 = bending_from_paper(&Vector6::repeat(0.8));
    let cfg = Configuration::new(Vector3::zeros(), UnitQuaternion::identity(), x0);
    let mut y = State::new(&cfg, &Vector12::zeros());
    forward_kinematics(&model, &mut data, &cfg, &Vector12::zeros());
    let com0 = center_of_mass(&model, &data);
    let settings = Settings {
        solver: Solver::Rk4,
        h_max: h,
        ..Settings::default()
    };
    let mut input = smooth_torque(&model, x0);
    let n = (t_end / h).round() as usize;
    let (mut pmax, mut cmax) = (0.0f64, 0.0f64);
    let mut ha = 0.0;
    for i in 0..n {
        integrate(
            &model,
            &mut Workspace::new(&mut data),
            &mut y,
            i as f64 * h,
            h,
            &settings,
            &mut ha,
            &mut input,
        )
        .unwrap();
        let (cfg, nu) = (y.configuration(), y.nu());
        let (mass, _) = dynamics_terms(&model, &mut data, &cfg, &nu);
        let (p, l) = momentum(mass, &cfg.r0, &nu);
        pmax = pmax.max(p.norm()).max(l.norm());
        cmax = cmax.max((center_of_mass(&model, &data) - com0).norm());
    }
    (pmax, cmax)
}

#[test]
fn momentum_and_centre_of_mass_are_conserved_with_fourth_order_convergence() {
    let (p1, c1) = momentum_run(1e-3, 5.0);
    eprintln!("h=1e-3: max |momentum| {p1:e}, com drift {c1:e} m");
    assert!(p1 < 1e-7, "momentum {p1:e}");
    assert!(c1 < 1e-8, "com drift {c1:e}");
    // convergence order on a shorter horizon
    let (e1, _) = momentum_run(5e-4, 1.0);
    let (e2, _) = momentum_run(2.5e-4, 1.0);
    let (e3, _) = momentum_run(1.25e-4, 1.0);
    eprintln!("momentum error at h = 5e-4, 2.5e-4, 1.25e-4: {e1:e} {e2:e} {e3:e}");
    let (r1, r2) = (e1 / e2, e2 / e3);
    assert!(
        (10.0..24.0).contains(&r1) && (10.0..24.0).contains(&r2),
        "ratios {r1} {r2}"
    );
}

#[test]
fn energy_is_conserved_through_straight_with_adaptive_integrator() {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    // bent in different planes, released from rest with zero torque: every
    // segment swings through theta = 0 (x = 0) about every 2 ms.
    let mut x0 = Vector6::zeros();
    for (i, (th, ph)) in [(0.05, 0.3), (0.04, 2.0), (0.06, -1.0)].iter().enumerate() {
        x0[2 * i] = th * f64::cos(*ph);
        x0[2 * i + 1] = th * f64::sin(*ph);
    }
    let cfg = Configuration::new(Vector3::zeros(), UnitQuaternion::identity(), x0);
    let mut y = State::new(&cfg, &Vector12::zeros());
    let e0 = potential_energy(&model, &cfg);
    let settings = Settings {
        solver: Solver::Adaptive,
        h_max: 1e-3,
        tol: 1e-12,
        max_steps: 10_000_000,
        momentum: None,
    };
    let mut zero = |_t: f64, _c: &Configuration| (Vector6::zeros(), Vector6::zeros());
    let mut ha = 0.0;
    let mut worst: f64 = 0.0;
    let mut crossings = 0;
    let mut prev_sign = x0[0].signum();
    let h = 1e-3;
    for i in 0..2000 {
        integrate(
            &model,
            &mut Workspace::new(&mut data),
            &mut y,
            i as f64 * h,
            h,
            &settings,
            &mut ha,
            &mut zero,
        )
        .unwrap();
        let (cfg, nu) = (y.configuration(), y.nu());
        let (mass, _) = dynamics_terms(&model, &mut data, &cfg, &nu);
        let e = kinetic_energy(mass, &nu) + potential_energy(&model, &cfg);
        worst = worst.max(((e - e0) / e0).abs());
        if cfg.x[0].signum() != prev_sign {
            crossings += 1;
            prev_sign = cfg.x[0].signum();
        }
    }
    eprintln!("energy drift over 2 s (DP5(4), tol 1e-12): {worst:e}; segment-1 sign changes of a: {crossings}");
    assert!(
        crossings > 50,
        "the arm should swing through straight repeatedly ({crossings})"
    );
    assert!(worst < 1e-8, "relative energy drift {worst:e}");
}

/// A change of the parameters and the error it must give.
type BadCase = (Box<dyn Fn(&mut Params)>, ParamError);

#[test]
fn bad_parameters_are_typed_errors() {
    let cases: Vec<BadCase> = vec![
        (
            Box::new(|p| p.base_mass = f64::NAN),
            ParamError::NotFinite {
                param: Param::BaseMass,
                value: f64::NAN,
            },
        ),
        (
            Box::new(|p| p.base_mass = 0.0),
            ParamError::NotPositive {
                param: Param::BaseMass,
                value: 0.0,
            },
        ),
        (
            Box::new(|p| p.seg_length = -0.45),
            ParamError::NotPositive {
                param: Param::SegLength,
                value: -0.45,
            },
        ),
        (
            Box::new(|p| p.base_inertia.y = -1.0),
            ParamError::NotPositive {
                param: Param::BaseInertia(1),
                value: -1.0,
            },
        ),
        (
            Box::new(|p| p.rod_modulus = f64::INFINITY),
            ParamError::NotFinite {
                param: Param::RodModulus,
                value: f64::INFINITY,
            },
        ),
        (
            Box::new(|p| p.rod_area = 0.0),
            ParamError::NotPositive {
                param: Param::RodArea,
                value: 0.0,
            },
        ),
        (
            Box::new(|p| p.rod_n = 0),
            ParamError::CountOutOfRange {
                param: Param::RodN,
                value: 0,
            },
        ),
        (
            Box::new(|p| p.disc_n = 101),
            ParamError::CountOutOfRange {
                param: Param::DiscN,
                value: 101,
            },
        ),
        (
            Box::new(|p| p.disc_mass = -0.1),
            ParamError::NotPositive {
                param: Param::DiscMass,
                value: -0.1,
            },
        ),
        (
            Box::new(|p| p.mount.z = f64::NEG_INFINITY),
            ParamError::NotFinite {
                param: Param::Mount(2),
                value: f64::NEG_INFINITY,
            },
        ),
    ];
    for (f, expected) in cases {
        let mut p = Params::default();
        f(&mut p);
        let err = Model::new(p).unwrap_err();
        match (&err, &expected) {
            (
                ParamError::NotFinite {
                    param: a,
                    value: va,
                },
                ParamError::NotFinite {
                    param: b,
                    value: vb,
                },
            ) => {
                assert_eq!(a, b);
                assert!(va.to_bits() == vb.to_bits() || (va.is_nan() && vb.is_nan()));
            }
            _ => assert_eq!(err, expected),
        }
        assert!(err.to_string().contains("parameter"), "{err}");
    }
}

#[test]
fn bending_input_is_the_force_conjugate_to_x() {
    use spacerobot::model::coords::{force_to_bending, Coords};
    use spacerobot::model::simulation::{Disturbance, Simulation, Start};
    let settings = Settings {
        solver: Solver::Euler,
        h_max: 1e-3,
        tol: 1e-6,
        max_steps: 1000,
        momentum: None,
    };
    let new = |q: Vector6<f64>, input| {
        let mut s = Simulation::new(Params::default(), 1e-3, settings, &Start::at_rest(q)).unwrap();
        s.set_input_coords(input);
        s
    };
    // bent arm: tau_q and its image f_x = force_to_bending(tau_q) give the
    // same dynamics, bit for bit
    let q = Vector6::new(0.8, 0.8, -0.4, 0.5, 2.0, 0.3);
    let tau_q = Vector6::new(0.5, 60.0, -0.2, 40.0, 0.3, 20.0);
    let mut a = new(q, Coords::Paper);
    let mut b = new(q, Coords::Bending);
    let x = a.configuration().x;
    let f_x = force_to_bending(&x, &tau_q, &a.phi_last(), a.theta_reg());
    let d = Vector6::zeros();
    assert_eq!(
        a.paper_acceleration(&tau_q, &d).unwrap(),
        b.paper_acceleration(&f_x, &d).unwrap()
    );
    // straight arm at rest: a phi force moves nothing (it has no direction
    // there), the force across the bending plane bends segment 3 that way
    let mut a = new(Vector6::zeros(), Coords::Paper);
    let mut b = new(Vector6::zeros(), Coords::Bending);
    let push = Vector6::new(0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    let across = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    for _ in 0..10 {
        a.step(0.0, 1e-3, &push, &d, &Disturbance::NONE).unwrap();
        b.step(0.0, 1e-3, &across, &d, &Disturbance::NONE).unwrap();
    }
    assert_eq!(a.configuration().x.amax(), 0.0);
    let xb = b.configuration().x;
    assert!(xb[5] > 1e-8, "{xb}");
    // (the arm reacts; a trace across the plane through the base's offset mount)
    assert!(xb[4].abs() < 1e-3 * xb[5], "{xb}");
    assert_eq!(b.input_coords(), Coords::Bending);
}
