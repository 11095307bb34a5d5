//! Attitude helpers: quaternions, modified Rodrigues parameters (MRPs), the MRP
//! kinematics matrix `G(sigma)`, the pose-error Jacobian `J_e`, and 3-2-1 Euler
//! angles.
//!
//! # Conventions
//!
//! * Quaternions are Hamilton quaternions written `(w, x, y, z)` (scalar first
//!   in all documentation and in [`quat_wxyz`] / [`to_wxyz`]); they are
//!   `nalgebra::Quaternion` / `UnitQuaternion`, whose `*` is the Hamilton
//!   product `(a (x) b)`. Note that `nalgebra` *stores* the coefficients as
//!   `[x, y, z, w]`; never index `coords` directly, use the helpers here.
//! * A unit quaternion `q` describes the orientation of a body frame B in the
//!   inertial frame I and **rotates body to inertial**: `v_I = R(q) v_B`,
//!   `R(q) = `[`rotation_matrix`]`(q)`.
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
//!
//! # Euler angles
//!
//! 3-2-1 (yaw-pitch-roll) angles `(phi, theta, psi)` with
//! `R = Rz(psi) Ry(theta) Rx(phi)` (docs/interface.md `base.euler`).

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

/// Quaternion from coefficients in `(w, x, y, z)` order.
#[inline]
pub fn quat_wxyz(w: f64, x: f64, y: f64, z: f64) -> Quaternion<f64> {
    Quaternion::new(w, x, y, z)
}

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

/// Hamilton product `a (x) b` written out (the same as `a * b` in nalgebra):
/// `(a0 b0 - a_v . b_v, a0 b_v + b0 a_v + a_v x b_v)`.
pub fn quat_mul(a: &Quaternion<f64>, b: &Quaternion<f64>) -> Quaternion<f64> {
    let av = a.imag();
    let bv = b.imag();
    let w = a.w * b.w - av.dot(&bv);
    let v = bv * a.w + av * b.w + av.cross(&bv);
    Quaternion::from_parts(w, v)
}

/// Conjugate `(w, -x, -y, -z)`; for a unit quaternion this is the inverse.
#[inline]
pub fn conjugate(q: &Quaternion<f64>) -> Quaternion<f64> {
    Quaternion::new(q.w, -q.i, -q.j, -q.k)
}

/// Inverse `conj(q) / |q|^2`; `None` for the zero quaternion or non-finite input.
pub fn inverse(q: &Quaternion<f64>) -> Option<Quaternion<f64>> {
    let n2 = q.norm_squared();
    if n2 > 0.0 && n2.is_finite() {
        Some(conjugate(q) / n2)
    } else {
        None
    }
}

/// Attitude error quaternion `q_ed^-1 (x) q_e` (paper eq. 38): the rotation
/// from the actual frame E to the desired frame D, expressed so that
/// `R(q_ed) R(err) = R(q_e)`.
#[inline]
pub fn quat_error(q_ed: &UnitQuaternion<f64>, q_e: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    q_ed.inverse() * q_e
}

/// Rotation matrix of a unit quaternion (body to inertial, `v_I = R v_B`):
/// `R = (w^2 - v.v) I + 2 v v^T + 2 w [v x]`.
pub fn rotation_matrix(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
    let w = q.w;
    let v = q.imag();
    Matrix3::identity() * (w * w - v.dot(&v)) + v * v.transpose() * 2.0 + skew(&v) * (2.0 * w)
}

pub use crate::model::so3::quat_from_rotation_matrix;

pub use crate::model::so3::positive_w;

/// Skew-symmetric cross-product matrix: `skew(a) b = a x b`.
#[inline]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Rotation vector (axis times angle, angle in `[0, pi]`) of a unit
/// quaternion, the shorter way (`q` and `-q` give the same result except at
/// exactly 180 deg): the quaternion logarithm times two. Exact near zero (no
/// division by a small sine).
pub fn rotation_vector(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let q = positive_w(q);
    let v = q.imag();
    let s = v.norm();
    if s == 0.0 {
        return Vector3::zeros();
    }
    let angle = 2.0 * s.atan2(q.w);
    v * (angle / s)
}

/// Unit quaternion of a rotation vector `phi` (axis times angle):
/// `(cos(|phi|/2), sin(|phi|/2) phi/|phi|)`, with the series near zero.
pub fn quat_from_rotation_vector(phi: &Vector3<f64>) -> UnitQuaternion<f64> {
    let a = phi.norm();
    let half = 0.5 * a;
    // sin(a/2)/a, series below 1e-4 (error < 1e-18)
    let k = if a < 1e-4 {
        0.5 - a * a / 48.0
    } else {
        half.sin() / a
    };
    UnitQuaternion::new_normalize(Quaternion::from_parts(half.cos(), phi * k))
}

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

/// MRP of the quaternion `q` without the shadow switch (`q_v / (1 + q_0)`),
/// whose norm exceeds 1 when `q_0 < 0`; infinite at `q_0 = -1`.
#[inline]
pub fn mrp_from_quat_unswitched(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    q.imag() / (1.0 + q.w)
}

/// Shadow set `-sigma / ||sigma||^2` (represents the same rotation); the zero
/// vector maps to infinity, so it returns `None` for `sigma = 0`.
#[inline]
pub fn mrp_shadow(sigma: &Vector3<f64>) -> Option<Vector3<f64>> {
    let n2 = sigma.norm_squared();
    if n2 > 0.0 {
        Some(-sigma / n2)
    } else {
        None
    }
}

/// Applies the shadow-set switch to an MRP vector: returns the shadow set
/// when `||sigma|| > 1`, else `sigma` (so the result has norm <= 1).
#[inline]
pub fn mrp_switch(sigma: &Vector3<f64>) -> Vector3<f64> {
    let n2 = sigma.norm_squared();
    if n2 > 1.0 {
        -sigma / n2
    } else {
        *sigma
    }
}

/// Unit quaternion of an MRP vector (any finite `sigma`):
/// `q_0 = (1 - s^2)/(1 + s^2)`, `q_v = 2 sigma/(1 + s^2)`, `s^2 = sigma^T sigma`.
pub fn quat_from_mrp(sigma: &Vector3<f64>) -> UnitQuaternion<f64> {
    let s2 = sigma.norm_squared();
    let d = 1.0 + s2;
    UnitQuaternion::new_normalize(Quaternion::from_parts((1.0 - s2) / d, sigma * (2.0 / d)))
}

/// Rotation matrix of an MRP vector (via [`quat_from_mrp`]).
#[inline]
pub fn mrp_rotation_matrix(sigma: &Vector3<f64>) -> Matrix3<f64> {
    rotation_matrix(&quat_from_mrp(sigma))
}

/// MRP kinematics matrix (paper eq. 35):
/// `G(sigma) = (1 - sigma^T sigma) I3 + 2 [sigma x] + 2 sigma sigma^T`.
#[inline]
pub fn mrp_g(sigma: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() * (1.0 - sigma.norm_squared())
        + skew(sigma) * 2.0
        + sigma * sigma.transpose() * 2.0
}

/// MRP rate (paper eq. 40): `sigma_dot = G(sigma) omega_B / 4`, `omega_B` the
/// angular velocity in the body frame of the rotation `sigma` describes (rad/s).
#[inline]
pub fn mrp_rate(sigma: &Vector3<f64>, omega_body: &Vector3<f64>) -> Vector3<f64> {
    mrp_g(sigma) * omega_body * 0.25
}

/// Pose error `e = [p_e - p_ed; mrp(q_ed^-1 (x) q_e)]` (paper eqs. 36-39), m and
/// dimensionless MRP.
pub fn pose_error(
    p_e: &Vector3<f64>,
    q_e: &UnitQuaternion<f64>,
    p_ed: &Vector3<f64>,
    q_ed: &UnitQuaternion<f64>,
) -> Vector6<f64> {
    let s = mrp_from_quat(&quat_error(q_ed, q_e));
    let d = p_e - p_ed;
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

/// Elementary rotation about x: `Rx(a) = [[1,0,0],[0,c,-s],[0,s,c]]`.
pub fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Elementary rotation about y: `Ry(a) = [[c,0,s],[0,1,0],[-s,0,c]]`.
pub fn rot_y(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Elementary rotation about z: `Rz(a) = [[c,-s,0],[s,c,0],[0,0,1]]`.
pub fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// 3-2-1 Euler angles `[phi, theta, psi]` (roll, pitch, yaw, rad).
pub type Euler321 = Vector3<f64>;

/// Rotation matrix of 3-2-1 Euler angles: `R = Rz(psi) Ry(theta) Rx(phi)`.
pub fn rotation_from_euler321(e: &Euler321) -> Matrix3<f64> {
    rot_z(e.z) * rot_y(e.y) * rot_x(e.x)
}

/// Unit quaternion of 3-2-1 Euler angles: `q = qz(psi) (x) qy(theta) (x) qx(phi)`.
pub fn quat_from_euler321(e: &Euler321) -> UnitQuaternion<f64> {
    let (sx, cx) = (0.5 * e.x).sin_cos();
    let (sy, cy) = (0.5 * e.y).sin_cos();
    let (sz, cz) = (0.5 * e.z).sin_cos();
    let qx = Quaternion::new(cx, sx, 0.0, 0.0);
    let qy = Quaternion::new(cy, 0.0, sy, 0.0);
    let qz = Quaternion::new(cz, 0.0, 0.0, sz);
    UnitQuaternion::new_normalize(qz * qy * qx)
}

/// 3-2-1 Euler angles of a rotation matrix, `theta in [-pi/2, pi/2]`,
/// `phi, psi in (-pi, pi]`:
/// `theta = atan2(-R31, hypot(R11, R21))`, `phi = atan2(R32, R33)`,
/// `psi = atan2(R21, R11)`. At gimbal lock (`cos theta < 1e-12`) only
/// `psi -/+ phi` is defined; this returns `phi = 0`, `psi = atan2(-R12, R22)`.
pub fn euler321_from_rotation(r: &Matrix3<f64>) -> Euler321 {
    let c = r[(0, 0)].hypot(r[(1, 0)]);
    let theta = (-r[(2, 0)]).atan2(c);
    if c < 1e-12 {
        let psi = (-r[(0, 1)]).atan2(r[(1, 1)]);
        Vector3::new(0.0, theta, psi)
    } else {
        let phi = r[(2, 1)].atan2(r[(2, 2)]);
        let psi = r[(1, 0)].atan2(r[(0, 0)]);
        Vector3::new(phi, theta, psi)
    }
}

/// 3-2-1 Euler angles of a unit quaternion (via its rotation matrix).
#[inline]
pub fn euler321_from_quat(q: &UnitQuaternion<f64>) -> Euler321 {
    euler321_from_rotation(&rotation_matrix(q))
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

    fn same_rotation(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>, tol: f64) -> bool {
        (rotation_matrix(a) - rotation_matrix(b)).amax() < tol
    }

    #[test]
    fn hamilton_product_matches_nalgebra_and_rotation_composition() {
        let mut rng = Rng(1);
        for _ in 0..50 {
            let a = rng.quat();
            let b = rng.quat();
            let p = quat_mul(a.quaternion(), b.quaternion());
            assert!((p - a.into_inner() * b.into_inner()).norm() < 1e-14);
            // R(a b) = R(a) R(b)
            let ab = UnitQuaternion::new_unchecked(p);
            assert!(
                (rotation_matrix(&ab) - rotation_matrix(&a) * rotation_matrix(&b)).amax() < 1e-13
            );
            // rotation matrix agrees with q (x) [0, v] (x) q^-1
            let v = rng.vec3(1.0);
            let qv = quat_mul(
                &quat_mul(a.quaternion(), &Quaternion::from_parts(0.0, v)),
                &conjugate(a.quaternion()),
            );
            assert!((qv.imag() - rotation_matrix(&a) * v).norm() < 1e-14);
            assert!(rotation_matrix(&a).determinant() > 0.999_999_999);
            // inverse
            let inv = inverse(&(a.into_inner() * 2.0)).unwrap();
            assert!(
                (quat_mul(&inv, &(a.into_inner() * 2.0)) - Quaternion::identity()).norm() < 1e-14
            );
        }
        // i j = k (Hamilton)
        let k = quat_mul(
            &quat_wxyz(0.0, 1.0, 0.0, 0.0),
            &quat_wxyz(0.0, 0.0, 1.0, 0.0),
        );
        assert_eq!(to_wxyz(&k), [0.0, 0.0, 0.0, 1.0]);
        assert!(inverse(&Quaternion::new(0.0, 0.0, 0.0, 0.0)).is_none());
    }

    #[test]
    fn body_to_inertial_convention() {
        // 90 deg about z: body x axis points along inertial y
        let q = axis_angle(Vector3::z(), PI / 2.0);
        let r = rotation_matrix(&q);
        assert!((r * Vector3::x() - Vector3::y()).norm() < 1e-15);
        assert!((r - rot_z(PI / 2.0)).amax() < 1e-15);
    }

    #[test]
    fn normalize_rejects_bad_input() {
        assert_eq!(
            normalize(&quat_wxyz(0.0, 0.0, 0.0, 0.0)),
            Err(AttitudeError::ZeroNorm)
        );
        assert_eq!(
            normalize(&quat_wxyz(f64::NAN, 0.0, 0.0, 1.0)),
            Err(AttitudeError::NonFinite)
        );
        assert_eq!(
            normalize(&quat_wxyz(f64::INFINITY, 0.0, 0.0, 1.0)),
            Err(AttitudeError::NonFinite)
        );
        let q = normalize(&quat_wxyz(0.22, -0.67, 0.71, 0.0)).unwrap();
        assert!((q.norm() - 1.0).abs() < 1e-15);
        assert!(
            (q.w - 0.22 / (0.22f64.powi(2) + 0.67f64.powi(2) + 0.71f64.powi(2)).sqrt()).abs()
                < 1e-15
        );
    }

    #[test]
    fn positive_w_keeps_rotation() {
        let mut rng = Rng(2);
        for _ in 0..50 {
            let q = rng.quat();
            let p = positive_w(&q);
            assert!(p.w >= 0.0);
            assert!(same_rotation(&p, &q, 1e-14));
        }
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
    fn mrp_roundtrip_and_shadow_sets() {
        let mut rng = Rng(4);
        for _ in 0..200 {
            let q = rng.quat();
            let s = mrp_from_quat(&q);
            assert!(s.norm() <= 1.0 + 1e-15);
            assert!(same_rotation(&quat_from_mrp(&s), &q, 1e-13));
            // the switched result is the MRP of -q whenever q0 < 0
            let minus_q = UnitQuaternion::new_unchecked(-q.into_inner());
            if q.w < 0.0 {
                assert!(mrp_from_quat_unswitched(&q).norm() > 1.0);
                assert!((s - mrp_from_quat_unswitched(&minus_q)).norm() < 1e-14);
            } else {
                assert!((s - mrp_from_quat_unswitched(&q)).norm() < 1e-14);
            }
            // both sets give the same rotation, and the shadow of the shadow is sigma
            let sh = mrp_shadow(&s).unwrap();
            assert!(same_rotation(
                &quat_from_mrp(&sh),
                &quat_from_mrp(&s),
                1e-12
            ));
            assert!((mrp_shadow(&sh).unwrap() - s).norm() < 1e-12);
            assert!((mrp_switch(&sh) - s).norm() < 1e-12);
        }
        assert!(mrp_shadow(&Vector3::zeros()).is_none());
    }

    #[test]
    fn shadow_switch_is_continuous_in_rotation() {
        // sweep 0 .. 2 pi about a fixed axis: q0 crosses zero at pi, sigma jumps
        // from u to -u (both of norm 1), the rotation stays continuous.
        let u = Vector3::new(0.3, -0.5, 0.8).normalize();
        let n = 20_000;
        let mut prev_r = rotation_matrix(&quat_from_mrp(&mrp_from_quat(&axis_angle(u, 0.0))));
        let mut prev_s = Vector3::zeros();
        let mut jumps = 0;
        let dth = 2.0 * PI / n as f64;
        for k in 1..=n {
            let a = k as f64 * dth;
            let q = axis_angle(u, a);
            let s = mrp_from_quat(&q);
            assert!(s.norm() <= 1.0 + 1e-12);
            let r = rotation_matrix(&quat_from_mrp(&s));
            // the rotation moves by about dth per sample, never jumps
            assert!((r - prev_r).amax() < 2.0 * dth);
            assert!((r - rotation_matrix(&q)).amax() < 1e-12);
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
        // q(t) = q0 (x) exp(omega_B t / 2) rotates with the constant body rate omega_B
        let mut rng = Rng(5);
        let h = 1e-5;
        for _ in 0..100 {
            let q0 = rng.quat();
            let w_b = rng.vec3(2.0);
            let t = rng.range(0.0, 1.0);
            let q_at = |t: f64| q0 * quat_from_rotation_vector(&(w_b * t));
            let s = mrp_from_quat(&q_at(t));
            if s.norm() > 0.99 {
                continue; // too close to the shadow switch for a central difference
            }
            let fd = (mrp_from_quat(&q_at(t + h)) - mrp_from_quat(&q_at(t - h))) / (2.0 * h);
            let an = mrp_rate(&s, &w_b);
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
                quat_from_rotation_vector(&(ae * t)) * qe0 * quat_from_rotation_vector(&(be * t))
            };
            let qd = |t: f64| {
                quat_from_rotation_vector(&(ad * t)) * qd0 * quat_from_rotation_vector(&(bd * t))
            };
            let e = |t: f64| pose_error(&(pe0 + ve * t), &qe(t), &(pd0 + vd * t), &qd(t));
            let t = rng.range(0.0, 1.0);
            let e0 = e(t);
            let sigma = Vector3::new(e0[3], e0[4], e0[5]);
            if sigma.norm() > 0.99 {
                continue;
            }
            checked += 1;
            let fd = (e(t + h) - e(t - h)) / (2.0 * h);
            let re = rotation_matrix(&qe(t));
            let we = ae + re * be;
            let wd = ad + rotation_matrix(&qd(t)) * bd;
            let dv = ve - vd;
            let dw = we - wd;
            let vel = Vector6::new(dv.x, dv.y, dv.z, dw.x, dw.y, dw.z);
            let an = pose_error_jacobian(&sigma, &re) * vel;
            assert!(
                (fd - an).norm() < 1e-8 * (1.0 + an.norm()),
                "fd {fd} an {an}"
            );
            // the angular block alone: G sigma R_E^T (w_e - w_d) / 4
            let ang = mrp_rate(&sigma, &(re.transpose() * dw));
            assert!((Vector3::new(an[3], an[4], an[5]) - ang).norm() < 1e-14);
        }
        assert!(checked > 50);
    }

    #[test]
    fn quaternion_error_composes_back() {
        let mut rng = Rng(7);
        for _ in 0..50 {
            let (qe, qd) = (rng.quat(), rng.quat());
            let err = quat_error(&qd, &qe);
            assert!(same_rotation(&(qd * err), &qe, 1e-13));
            let angle = attitude_error_angle(&mrp_from_quat(&err));
            let r_rel = rotation_matrix(&qd).transpose() * rotation_matrix(&qe);
            let expect = ((r_rel.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
            assert!((angle - expect).abs() < 1e-6);
        }
    }

    #[test]
    fn rotation_vector_roundtrip() {
        let mut rng = Rng(8);
        for _ in 0..100 {
            let phi = rng.vec3(1.0).normalize() * rng.range(0.0, PI * 0.999);
            let q = quat_from_rotation_vector(&phi);
            assert!((rotation_vector(&q) - phi).norm() < 1e-12);
            let minus_q = UnitQuaternion::new_unchecked(-q.into_inner());
            assert!((rotation_vector(&minus_q) - phi).norm() < 1e-12);
        }
        let tiny = Vector3::new(1e-9, -2e-9, 3e-10);
        assert!((rotation_vector(&quat_from_rotation_vector(&tiny)) - tiny).norm() < 1e-22);
        assert_eq!(
            rotation_vector(&UnitQuaternion::identity()),
            Vector3::zeros()
        );
    }

    #[test]
    fn euler_321_roundtrips() {
        let mut rng = Rng(9);
        for _ in 0..200 {
            let e = Vector3::new(
                rng.range(-PI, PI),
                rng.range(-PI / 2.0 + 1e-3, PI / 2.0 - 1e-3),
                rng.range(-PI, PI),
            );
            let r = rotation_from_euler321(&e);
            // explicit matrix entries of Rz Ry Rx
            let (sf, cf) = e.x.sin_cos();
            let (st, ct) = e.y.sin_cos();
            let (sp, cp) = e.z.sin_cos();
            assert!((r[(2, 0)] + st).abs() < 1e-15);
            assert!((r[(0, 0)] - cp * ct).abs() < 1e-15);
            assert!((r[(2, 1)] - ct * sf).abs() < 1e-15);
            assert!((r[(1, 2)] - (sp * st * cf - cp * sf)).abs() < 1e-15);
            let q = quat_from_euler321(&e);
            assert!((rotation_matrix(&q) - r).amax() < 1e-14);
            assert!((euler321_from_rotation(&r) - e).norm() < 1e-9);
            assert!((euler321_from_quat(&q) - e).norm() < 1e-9);
            let q2 = quat_from_rotation_matrix(&r);
            assert!(q2.w >= 0.0);
            assert!(same_rotation(&q2, &q, 1e-14));
            assert!((q2.into_inner() - positive_w(&q).into_inner()).norm() < 1e-14);
        }
        // gimbal lock: the rotation still round-trips
        for &th in &[PI / 2.0, -PI / 2.0] {
            let e = Vector3::new(0.4, th, -1.1);
            let r = rotation_from_euler321(&e);
            let back = euler321_from_rotation(&r);
            assert!((rotation_from_euler321(&back) - r).amax() < 1e-12);
            assert!((back.y - th).abs() < 1e-7);
        }
    }

    #[test]
    fn rotation_matrix_to_quaternion_all_branches() {
        // rotations near 180 deg about each axis hit every branch of Shepperd's method
        for axis in [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            Vector3::new(1.0, 1.0, 1.0),
        ] {
            for &a in &[0.0, 0.5, 3.0, PI] {
                let q = axis_angle(axis, a);
                let q2 = quat_from_rotation_matrix(&rotation_matrix(&q));
                assert!(same_rotation(&q, &q2, 1e-14));
                assert!((q2.norm() - 1.0).abs() < 1e-15);
            }
        }
    }
}
