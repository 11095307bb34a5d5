//! Kinematics of the robot model against docs/model.md section 1 and finite differences.

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use spacerobot::model::coords::bending_from_paper;
use spacerobot::model::kinematics::body_jacobian;
use spacerobot::model::robot::BodyData;
use spacerobot::model::*;

mod common;
use common::*;

fn ee_pose(model: &Model, q: f64) -> (Vector3<f64>, [f64; 4]) {
    let mut data = Data::new(model);
    let cfg = Configuration::new(
        Vector3::zeros(),
        UnitQuaternion::identity(),
        bending_from_paper(&Vector6::repeat(q)),
    );
    forward_kinematics(model, &mut data, &cfg, &Vector12::zeros());
    let ee = &data.frames[3];
    let qe = UnitQuaternion::from_matrix(&ee.r);
    (ee.p, so3::quat_wxyz_positive(&qe))
}

#[test]
fn forward_kinematics_reproduces_table2_checks() {
    let model = Model::new(Params::default()).unwrap();
    for (q, p, quat) in [
        (0.8, [1.031, 0.701, 0.880], [0.362, -0.669, 0.649, 0.000]),
        (0.83, [1.007, 0.718, 0.829], [0.320, -0.699, 0.639, 0.000]),
    ] {
        let (pe, qe) = ee_pose(&model, q);
        for k in 0..3 {
            assert!(
                (pe[k] - p[k]).abs() < 1e-3,
                "q={q}: p = {pe:?}, expected {p:?}"
            );
        }
        for k in 0..4 {
            assert!(
                (qe[k] - quat[k]).abs() < 1e-3,
                "q={q}: quat = {qe:?}, expected {quat:?}"
            );
        }
    }
}

/// Body data of every body (base excluded) plus the four frames, in one list.
fn all_bodies(data: &Data) -> Vec<BodyData> {
    let mut v = data.bodies.clone();
    v.extend_from_slice(&data.frames);
    v
}

#[test]
fn jacobians_match_finite_differences() {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    let mut rng = SplitMix(7);
    for cfg in test_configurations(&mut rng) {
        let nu = random_nu(&mut rng);
        forward_kinematics(&model, &mut data, &cfg, &nu);
        let bodies = all_bodies(&data);
        let p0 = data.p0;
        // Velocity via the analytic Jacobian vs. central differences of the pose along nu.
        let h = 1e-6;
        let mut dp = Data::new(&model);
        let mut dm = Data::new(&model);
        forward_kinematics(&model, &mut dp, &advance(&cfg, &nu, h), &nu);
        forward_kinematics(&model, &mut dm, &advance(&cfg, &nu, -h), &nu);
        let (bp, bm) = (all_bodies(&dp), all_bodies(&dm));
        for (k, b) in bodies.iter().enumerate() {
            let j = body_jacobian(b, &p0);
            let tw = j * nu;
            let v_fd = (bp[k].p - bm[k].p) / (2.0 * h);
            let w_fd = rotation_rate(&bm[k].r, &bp[k].r, 2.0 * h);
            assert_close(
                &tw.fixed_rows::<3>(0).into_owned(),
                &v_fd,
                1e-6,
                "linear velocity",
            );
            assert_close(
                &tw.fixed_rows::<3>(3).into_owned(),
                &w_fd,
                1e-6,
                "angular velocity",
            );
            assert_close(&b.v, &v_fd, 1e-6, "stored v");
            assert_close(&b.w, &w_fd, 1e-6, "stored w");
            // Jdot nu against the central difference of J nu along the motion.
            let jp = body_jacobian(&bp[k], &dp.p0) * nu;
            let jm = body_jacobian(&bm[k], &dm.p0) * nu;
            let jd = (jp - jm) / (2.0 * h);
            assert_close(
                &b.a_bias,
                &jd.fixed_rows::<3>(0).into_owned(),
                1e-6,
                "Jdot_v nu",
            );
            assert_close(
                &b.alpha_bias,
                &jd.fixed_rows::<3>(3).into_owned(),
                1e-6,
                "Jdot_w nu",
            );
        }
    }
}

/// The end-effector frame alone is the last segment frame of the whole
/// forward kinematics, bit for bit (pose and Jacobian columns), at moving
/// base poses and bent, straight and mixed arms.
#[test]
fn end_effector_frame_is_that_of_the_whole_kinematics() {
    let model = Model::new(Params::default()).unwrap();
    let mut data = Data::new(&model);
    for (k, x) in [
        [0.3, -0.2, 0.5, 0.1, -0.4, 0.25],
        [0.0; 6],
        [1e-9, 0.0, 0.0, 0.7, -1.2, 1e-6],
    ]
    .iter()
    .enumerate()
    {
        let cfg = Configuration::new(
            Vector3::new(0.1, -0.3, 2.0 + k as f64),
            UnitQuaternion::from_euler_angles(0.2, -0.4 * k as f64, 1.1),
            Vector6::from_row_slice(x),
        );
        forward_kinematics(&model, &mut data, &cfg, &Vector12::zeros());
        let whole = &data.frames[3];
        let alone = spacerobot::model::kinematics::end_effector_frame(&model, &cfg);
        let bits = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        assert!(bits(alone.p.as_slice(), whole.p.as_slice()), "p at {x:?}");
        assert!(bits(alone.r.as_slice(), whole.r.as_slice()), "R at {x:?}");
        assert!(
            bits(alone.jv.as_slice(), whole.jv.as_slice()),
            "Jv at {x:?}"
        );
        assert!(
            bits(alone.jw.as_slice(), whole.jw.as_slice()),
            "Jw at {x:?}"
        );
    }
}
