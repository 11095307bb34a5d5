//! Attitude helpers of the planner and the tracker: modified Rodrigues
//! parameters (MRPs), the MRP kinematics matrix `G(sigma)`, the pose error and
//! its Jacobian `J_e`. Rotations themselves are nalgebra's (`UnitQuaternion`,
//! `Rotation3`, `cross_matrix`); the conversions the model shares (Euler
//! angles, rotation matrix to quaternion, the `w >= 0` sign) are in
//! [`crate::model::so3`].
//!
//! # Conventions
//!
//! * Quaternions are Hamilton quaternions written `(w, x, y, z)` (scalar first
//!   in all documentation, in `Quaternion::new(w, x, y, z)` and in [`to_wxyz`]); they are
//!   `nalgebra::Quaternion` / `UnitQuaternion`, whose `*` is the Hamilton
//!   product `(a (x) b)`. Note that `nalgebra` *stores* the coefficients as
//!   `[x, y, z, w]`; never index `coords` directly, use the helpers here.
//! * A unit quaternion `q` describes the orientation of a body frame B in the
//!   inertial frame I and **rotates body to inertial**: `v_I = R(q) v_B`,
//!   `R(q) = q.to_rotation_matrix()`.
//! * Kinematics: `q_dot = q (x) [0; omega_B] / 2 = [0; omega_I] (x) q / 2`,
//!   `omega_I = R(q) omega_B`.
//! * Interface outputs use `w >= 0` ([`positive_w`]); internal quaternions may
//!   have either sign (a sign jump is allowed at the interface).
//!
//! # MRP conventions (paper Section 4.1, eqs. 38-40; docs/model.md section 5)
//!
//! `sigma = q_v / (1 + q_0)`; whenever that would give `||sigma|| > 1`
//! (equivalently `q_0 < 0`) the shadow set `-q_v / (1 - q_0)`, the MRP of
//! `-q`, is used, so `||sigma|| <= 1` and the represented rotation angle is
//! `4 atan ||sigma|| <= pi`.
//!
//! MRP kinematics with the angular velocity **in the body frame** of the
//! rotation that `sigma` describes: `sigma_dot = G(sigma) omega_B / 4`,
//! `G(sigma) = (1 - sigma^T sigma) I + 2 [sigma x] + 2 sigma sigma^T`.
//!
//! # Pose error and `J_e` (paper eqs. 34-41)
//!
//! `e = [p_e - p_ed; sigma_e]`, `sigma_e = mrp(q_ed^-1 (x) q_e)`. The relative
//! quaternion `q_ee = q_ed^-1 (x) q_e` maps E (end-effector) coordinates to D
//! (desired-frame) coordinates, and differentiating it gives
//!
//! ```text
//! q_ee_dot = q_ed^-1 (x) [0; omega_e - omega_ed] (x) q_e / 2          (omegas inertial)
//!          = q_ee (x) [0; R_E^T (omega_e - omega_ed)] / 2
//! ```
//!
//! so the body-frame rate of `q_ee` is `R_E^T (omega_e - omega_ed)` and
//!
//! ```text
//! e_dot = J_e ([v_e; omega_e] - [v_ed; omega_ed]),  J_e = blockdiag(I3, G(sigma_e) R_E^T / 4)
//! ```
//!
//! with **inertial** `v`, `omega` and `R_E = R(q_e)` the *actual* end-effector
//! rotation. This is the paper's `J_e V_e - J_ed V_ed` with `J_ed = J_e`
//! exactly (the paper: "the expression for J_ed is similar").

use nalgebra::{Matrix3, Matrix6, Quaternion, UnitQuaternion, Vector3, Vector6};
use std::fmt;

/// Errors from attitude helpers that take raw numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AttitudeError {
    /// A coefficient is NaN or infinite.
    NonFinite,
    /// The quaternion has (numerically) zero norm and cannot be normalized.
    ZeroNorm,
}

impl fmt::Display for AttitudeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AttitudeError::NonFinite => write!(f, "quaternion has a non-finite coefficient"),
            AttitudeError::ZeroNorm => write!(f, "quaternion has zero norm"),
        }
    }
}

impl std::error::Error for AttitudeError {}

/// Coefficients of `q` in `(w, x, y, z)` order.
#[inline]
pub fn to_wxyz(q: &Quaternion<f64>) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

/// Normalizes `q` to a unit quaternion; errors if a coefficient is not finite
/// or the norm is below `1e-12` (no silent NaN).
pub fn normalize(q: &Quaternion<f64>) -> Result<UnitQuaternion<f64>, AttitudeError> {
    let c = to_wxyz(q);
    if c.iter().any(|v| !v.is_finite()) {
        return Err(AttitudeError::NonFinite);
    }
    let n = q.norm();
    if !n.is_finite() || n <= 1e-12 {
        return Err(AttitudeError::ZeroNorm);
    }
    Ok(UnitQuaternion::new_unchecked(q / n))
}

pub use crate::model::so3::{positive_w, quat_from_rotation_matrix};

/// Modified Rodrigues parameters of a unit quaternion (paper eq. 39),
/// `||sigma|| <= 1` always: `q_v / (1 + q_0)` for `q_0 >= 0`, else the shadow
/// set `-q_v / (1 - q_0)` (the MRP of `-q`). The switch at `q_0 < 0` is the
/// same as switching when `||q_v/(1+q_0)|| > 1`, since
/// `||q_v / (1 + q_0)||^2 = (1 - q_0)/(1 + q_0)`; it never divides by less
/// than one.
#[inline]
pub fn mrp_from_quat(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let v = q.imag();
    if q.w >= 0.0 {
        v / (1.0 + q.w)
    } else {
        -v / (1.0 - q.w)
    }
}

/// MRP kinematics matrix (paper eq. 35):
/// `G(sigma) = (1 - sigma^T sigma) I3 + 2 [sigma x] + 2 sigma sigma^T`.
#[inline]
pub fn mrp_g(sigma: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() * (1.0 - sigma.norm_squared())
        + sigma.cross_matrix() * 2.0
        + sigma * sigma.transpose() * 2.0
}

/// A pose: position (m) and attitude (body to inertial).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub p: Vector3<f64>,
    pub q: UnitQuaternion<f64>,
}

impl Pose {
    pub fn new(p: Vector3<f64>, q: UnitQuaternion<f64>) -> Self {
        Self { p, q }
    }
    pub fn identity() -> Self {
        Self::new(Vector3::zeros(), UnitQuaternion::identity())
    }
}

/// Pose error `e = [p_e - p_ed; mrp(q_ed^-1 (x) q_e)]` (paper eqs. 36-39) of
/// the actual pose `(p_e, q_e)` from the desired `(p_ed, q_ed)`, m and
/// dimensionless MRP.
pub fn pose_error(actual: &Pose, desired: &Pose) -> Vector6<f64> {
    let s = mrp_from_quat(&(desired.q.inverse() * actual.q));
    let d = actual.p - desired.p;
    Vector6::new(d.x, d.y, d.z, s.x, s.y, s.z)
}

/// Pose-error Jacobian (paper eq. 35):
/// `J_e = blockdiag(I3, G(sigma) R_E^T / 4)`, so that
/// `e_dot = J_e ([v_e; omega_e] - [v_ed; omega_ed])` with inertial velocities and
/// `R_E` the actual end-effector rotation (see the module documentation).
pub fn pose_error_jacobian(sigma: &Vector3<f64>, r_e: &Matrix3<f64>) -> Matrix6<f64> {
    let mut j = Matrix6::identity();
    let b = mrp_g(sigma) * r_e.transpose() * 0.25;
    j.fixed_view_mut::<3, 3>(3, 3).copy_from(&b);
    j
}

/// Attitude error angle `4 atan ||sigma||` (rad), in `[0, pi]` for a switched MRP.
#[inline]
pub fn attitude_error_angle(sigma: &Vector3<f64>) -> f64 {
    4.0 * sigma.norm().atan()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// splitmix64, for reproducible test inputs.
    struct Rng(u64);
    impl Rng {
        fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        fn uniform(&mut self) -> f64 {
            (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
        }
        fn range(&mut self, a: f64, b: f64) -> f64 {
            a + (b - a) * self.uniform()
        }
        fn vec3(&mut self, a: f64) -> Vector3<f64> {
            Vector3::new(self.range(-a, a), self.range(-a, a), self.range(-a, a))
        }
        fn quat(&mut self) -> UnitQuaternion<f64> {
            loop {
                let q = Quaternion::new(
                    self.range(-1.0, 1.0),
                    self.range(-1.0, 1.0),
                    self.range(-1.0, 1.0),
                    self.range(-1.0, 1.0),
                );
                let n = q.norm();
                if n > 0.1 && n <= 1.0 {
                    return UnitQuaternion::new_unchecked(q / n);
                }
            }
        }
    }

    fn axis_angle(axis: Vector3<f64>, angle: f64) -> UnitQuaternion<f64> {
        let u = axis.normalize();
        UnitQuaternion::new_unchecked(Quaternion::from_parts(
            (0.5 * angle).cos(),
            u * (0.5 * angle).sin(),
        ))
    }

    fn rot(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
        q.to_rotation_matrix().into_inner()
    }

    fn same_rotation(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>, tol: f64) -> bool {
        (rot(a) - rot(b)).amax() < tol
    }

    /// The rotation an MRP vector describes (any finite `sigma`, either set):
    /// `q_0 = (1 - s^2)/(1 + s^2)`, `q_v = 2 sigma/(1 + s^2)`.
    fn quat_from_mrp(sigma: &Vector3<f64>) -> UnitQuaternion<f64> {
        let s2 = sigma.norm_squared();
        let d = 1.0 + s2;
        UnitQuaternion::new_normalize(Quaternion::from_parts((1.0 - s2) / d, sigma * (2.0 / d)))
    }

    #[test]
    fn body_to_inertial_convention() {
        // 90 deg about z: body x axis points along inertial y
        let q = axis_angle(Vector3::z(), PI / 2.0);
        assert!((rot(&q) * Vector3::x() - Vector3::y()).norm() < 1e-15);
        // R(q) v = q (x) [0, v] (x) q^-1, and the cross-product matrix
        let mut rng = Rng(1);
        for _ in 0..50 {
            let (a, v, w) = (rng.quat(), rng.vec3(1.0), rng.vec3(1.0));
            let qv = a.into_inner() * Quaternion::from_parts(0.0, v) * a.into_inner().conjugate();
            assert!((qv.imag() - rot(&a) * v).norm() < 1e-14);
            assert_eq!(v.cross_matrix() * w, v.cross(&w));
        }
        // i j = k (Hamilton)
        let k = Quaternion::new(0.0, 1.0, 0.0, 0.0) * Quaternion::new(0.0, 0.0, 1.0, 0.0);
        assert_eq!(to_wxyz(&k), [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn normalize_rejects_bad_input() {
        assert_eq!(
            normalize(&Quaternion::new(0.0, 0.0, 0.0, 0.0)),
            Err(AttitudeError::ZeroNorm)
        );
        assert_eq!(
            normalize(&Quaternion::new(f64::NAN, 0.0, 0.0, 1.0)),
            Err(AttitudeError::NonFinite)
        );
        assert_eq!(
            normalize(&Quaternion::new(f64::INFINITY, 0.0, 0.0, 1.0)),
            Err(AttitudeError::NonFinite)
        );
        let q = normalize(&Quaternion::new(0.22, -0.67, 0.71, 0.0)).unwrap();
        assert!((q.norm() - 1.0).abs() < 1e-15);
        assert!(
            (q.w - 0.22 / (0.22f64.powi(2) + 0.67f64.powi(2) + 0.71f64.powi(2)).sqrt()).abs()
                < 1e-15
        );
    }

    #[test]
    fn mrp_of_known_rotation() {
        let q = axis_angle(Vector3::z(), PI / 2.0);
        let s = mrp_from_quat(&q);
        let expect = (PI / 8.0).tan();
        assert!((s - Vector3::new(0.0, 0.0, expect)).norm() < 1e-15);
        assert!((attitude_error_angle(&s) - PI / 2.0).abs() < 1e-14);
        // general axis-angle: sigma = u tan(angle/4)
        let mut rng = Rng(3);
        for _ in 0..50 {
            let u = rng.vec3(1.0).normalize();
            let a = rng.range(0.0, PI);
            let s = mrp_from_quat(&axis_angle(u, a));
            assert!((s - u * (a / 4.0).tan()).norm() < 1e-14);
            assert!((attitude_error_angle(&s) - a).abs() < 1e-12);
            // a rotation by more than pi is represented by its shorter angle
            let s2 = mrp_from_quat(&axis_angle(u, 2.0 * PI - a));
            assert!((attitude_error_angle(&s2) - a).abs() < 1e-12);
        }
    }

    #[test]
    fn mrp_is_the_switched_set_of_the_same_rotation() {
        let mut rng = Rng(4);
        for _ in 0..200 {
            let q = rng.quat();
            let s = mrp_from_quat(&q);
            assert!(s.norm() <= 1.0 + 1e-15);
            assert!(same_rotation(&quat_from_mrp(&s), &q, 1e-13));
            // q and -q have the same MRP; the unswitched set of the one with
            // w >= 0 (the same rotation) is it
            let p = positive_w(&q);
            assert!(p.w >= 0.0 && same_rotation(&p, &q, 1e-14));
            assert!((s - p.imag() / (1.0 + p.w)).norm() < 1e-14);
            let minus_q = UnitQuaternion::new_unchecked(-q.into_inner());
            assert!((mrp_from_quat(&minus_q) - s).norm() < 1e-14);
            // the shadow set -sigma/|sigma|^2 is the same rotation
            if s.norm() > 1e-3 {
                let shadow = -s / s.norm_squared();
                assert!(same_rotation(&quat_from_mrp(&shadow), &q, 1e-12));
            }
        }
    }

    #[test]
    fn shadow_switch_is_continuous_in_rotation() {
        // sweep 0 .. 2 pi about a fixed axis: q0 crosses zero at pi, sigma jumps
        // from u to -u (both of norm 1), the rotation stays continuous.
        let u = Vector3::new(0.3, -0.5, 0.8).normalize();
        let n = 20_000;
        let mut prev_r = rot(&quat_from_mrp(&mrp_from_quat(&axis_angle(u, 0.0))));
        let mut prev_s = Vector3::zeros();
        let mut jumps = 0;
        let dth = 2.0 * PI / n as f64;
        for k in 1..=n {
            let a = k as f64 * dth;
            let q = axis_angle(u, a);
            let s = mrp_from_quat(&q);
            assert!(s.norm() <= 1.0 + 1e-12);
            let r = rot(&quat_from_mrp(&s));
            // the rotation moves by about dth per sample, never jumps
            assert!((r - prev_r).amax() < 2.0 * dth);
            assert!((r - rot(&q)).amax() < 1e-12);
            if (s - prev_s).norm() > 0.5 {
                jumps += 1;
                // the jump happens at the 180 deg point, between the two sets
                assert!((a - PI).abs() < 2.0 * dth);
                assert!((s + prev_s).norm() < 1e-3);
            }
            prev_r = r;
            prev_s = s;
        }
        assert_eq!(jumps, 1);
    }

    #[test]
    fn mrp_kinematics_matches_finite_differences() {
        // q(t) = q0 (x) exp(omega_B t / 2) rotates with the constant body rate
        // omega_B; sigma_dot = G(sigma) omega_B / 4
        let mut rng = Rng(5);
        let h = 1e-5;
        for _ in 0..100 {
            let q0 = rng.quat();
            let w_b = rng.vec3(2.0);
            let t = rng.range(0.0, 1.0);
            let q_at = |t: f64| q0 * UnitQuaternion::from_scaled_axis(w_b * t);
            let s = mrp_from_quat(&q_at(t));
            if s.norm() > 0.99 {
                continue; // too close to the shadow switch for a central difference
            }
            let fd = (mrp_from_quat(&q_at(t + h)) - mrp_from_quat(&q_at(t - h))) / (2.0 * h);
            let an = mrp_g(&s) * w_b * 0.25;
            assert!(
                (fd - an).norm() < 1e-8 * (1.0 + an.norm()),
                "fd {fd} an {an}"
            );
        }
    }

    #[test]
    fn pose_error_jacobian_matches_finite_differences() {
        // both frames moving, each with inertial and body rotation components:
        // q(t) = exp(a t) (x) q0 (x) exp(b t)  =>  omega_I = a + R(q(t)) b
        let mut rng = Rng(6);
        let h = 1e-5;
        let mut checked = 0;
        for _ in 0..100 {
            let (qe0, qd0) = (rng.quat(), rng.quat());
            let (ae, be, ad, bd) = (rng.vec3(1.0), rng.vec3(1.0), rng.vec3(1.0), rng.vec3(1.0));
            let (pe0, ve, pd0, vd) = (rng.vec3(1.0), rng.vec3(1.0), rng.vec3(1.0), rng.vec3(1.0));
            let qe = |t: f64| {
                UnitQuaternion::from_scaled_axis(ae * t)
                    * qe0
                    * UnitQuaternion::from_scaled_axis(be * t)
            };
            let qd = |t: f64| {
                UnitQuaternion::from_scaled_axis(ad * t)
                    * qd0
                    * UnitQuaternion::from_scaled_axis(bd * t)
            };
            let e = |t: f64| {
                pose_error(
                    &Pose::new(pe0 + ve * t, qe(t)),
                    &Pose::new(pd0 + vd * t, qd(t)),
                )
            };
            let t = rng.range(0.0, 1.0);
            let e0 = e(t);
            let sigma = Vector3::new(e0[3], e0[4], e0[5]);
            if sigma.norm() > 0.99 {
                continue;
            }
            checked += 1;
            let fd = (e(t + h) - e(t - h)) / (2.0 * h);
            let re = rot(&qe(t));
            let we = ae + re * be;
            let wd = ad + rot(&qd(t)) * bd;
            let dv = ve - vd;
            let dw = we - wd;
            let vel = Vector6::new(dv.x, dv.y, dv.z, dw.x, dw.y, dw.z);
            let an = pose_error_jacobian(&sigma, &re) * vel;
            assert!(
                (fd - an).norm() < 1e-8 * (1.0 + an.norm()),
                "fd {fd} an {an}"
            );
        }
        assert!(checked > 50);
    }

    #[test]
    fn attitude_error_is_the_relative_rotation() {
        // R(q_d) R(err) = R(q_e), and its angle is that of R_d^T R_e
        let mut rng = Rng(7);
        for _ in 0..50 {
            let (qe, qd) = (rng.quat(), rng.quat());
            let e = pose_error(
                &Pose::new(Vector3::zeros(), qe),
                &Pose::new(Vector3::zeros(), qd),
            );
            let err = quat_from_mrp(&Vector3::new(e[3], e[4], e[5]));
            assert!(same_rotation(&(qd * err), &qe, 1e-13));
            let angle = attitude_error_angle(&Vector3::new(e[3], e[4], e[5]));
            let r_rel = rot(&qd).transpose() * rot(&qe);
            let expect = ((r_rel.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
            assert!((angle - expect).abs() < 1e-6);
        }
    }
}
