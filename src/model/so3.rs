//! Rotation helpers shared by the model and its users: 3-2-1 Euler angles
//! `R = Rz(psi) Ry(theta) Rx(phi)` (docs/model.md section 1, docs/interface.md) and
//! the `w >= 0` quaternion sign convention.

use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};

/// Unit quaternion from 3-2-1 Euler angles `[phi, theta, psi]`: `R = Rz(psi) Ry(theta) Rx(phi)`.
pub fn quat_from_euler321(e: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), e.z)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), e.y)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), e.x)
}

/// 3-2-1 Euler angles `[phi, theta, psi]` of a rotation matrix
/// `R = Rz(psi) Ry(theta) Rx(phi)`:
///
/// * `theta = atan2(-R31, hypot(R11, R21))` in `[-pi/2, pi/2]` (accurate
///   near `+-pi/2`, where `asin(-R31)` is not);
/// * `phi = atan2(R32, R33)` in `(-pi, pi]`, or 0 at gimbal lock
///   (`cos theta = hypot(R11, R21) <` 1e-12), where only one combination of
///   `phi` and `psi` is defined;
/// * `psi` from `R Rx(phi)^T = Rz(psi) Ry(theta)`, whose second column is
///   `(-sin psi, cos psi, 0)`: `psi = atan2(s R13 - c R12, c R22 - s R23)`,
///   `(s, c) = (sin phi, cos phi)`. Taking `psi` with the `phi` found makes
///   the angles give back `R` to rounding even near gimbal lock, where
///   `phi` alone is ill-conditioned (`R32`, `R33` are of size `cos theta`).
pub fn euler321_from_matrix(r: &Matrix3<f64>) -> Vector3<f64> {
    let c = r[(0, 0)].hypot(r[(1, 0)]);
    let theta = (-r[(2, 0)]).atan2(c);
    let phi = if c < GIMBAL_LOCK {
        0.0
    } else {
        r[(2, 1)].atan2(r[(2, 2)])
    };
    let (s1, c1) = phi.sin_cos();
    let psi = (s1 * r[(0, 2)] - c1 * r[(0, 1)]).atan2(c1 * r[(1, 1)] - s1 * r[(1, 2)]);
    Vector3::new(phi, theta, psi)
}

/// Below this `cos theta` the 3-2-1 angles are at gimbal lock (see
/// [`euler321_from_matrix`]).
const GIMBAL_LOCK: f64 = 1e-12;

/// `[w, x, y, z]` of `q` with the sign chosen so that `w >= 0`.
pub fn quat_wxyz_positive(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let q: &Quaternion<f64> = q.quaternion();
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

/// Unit quaternion of a rotation matrix (nalgebra's branch-on-the-largest-
/// diagonal conversion, robust for all angles), renormalized, with `w >= 0`.
/// The input is assumed orthonormal.
pub fn quat_from_rotation_matrix(r: &Matrix3<f64>) -> UnitQuaternion<f64> {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    positive_w(&UnitQuaternion::new_normalize(q.into_inner()))
}

/// Sign convention of the interface: returns `q` or `-q` (the same rotation)
/// with `w >= 0`. A quaternion with `w == 0` (a 180 deg rotation) is returned
/// unchanged.
#[inline]
pub fn positive_w(q: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    if q.w < 0.0 {
        UnitQuaternion::new_unchecked(-q.into_inner())
    } else {
        *q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Deterministic angles on a grid inside `(-a, a)`.
    fn grid(a: f64, n: usize) -> impl Iterator<Item = f64> {
        (0..n).map(move |k| a * (2.0 * (k as f64 + 0.5) / n as f64 - 1.0))
    }

    #[test]
    fn euler_321_matches_elementary_rotations_and_round_trips() {
        for phi in grid(PI, 7) {
            for theta in grid(PI / 2.0 - 1e-3, 7) {
                for psi in grid(PI, 7) {
                    let e = Vector3::new(phi, theta, psi);
                    let r = quat_from_euler321(&e).to_rotation_matrix().into_inner();
                    // R = Rz(psi) Ry(theta) Rx(phi), and its explicit entries
                    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), psi);
                    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), theta);
                    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), phi);
                    assert!(((rz * ry * rx).into_inner() - r).amax() < 1e-14);
                    let (sf, cf) = phi.sin_cos();
                    let (st, ct) = theta.sin_cos();
                    let (sp, cp) = psi.sin_cos();
                    assert!((r[(2, 0)] + st).abs() < 1e-15);
                    assert!((r[(0, 0)] - cp * ct).abs() < 1e-15);
                    assert!((r[(2, 1)] - ct * sf).abs() < 1e-15);
                    assert!((r[(1, 2)] - (sp * st * cf - cp * sf)).abs() < 1e-15);
                    assert!((euler321_from_matrix(&r) - e).norm() < 1e-9);
                }
            }
        }
    }

    #[test]
    fn euler_321_at_and_near_gimbal_lock() {
        for th in [PI / 2.0, -PI / 2.0] {
            for d in [0.0, 1e-14, 1e-9, 1e-6] {
                let theta = th - d * th.signum();
                let e = Vector3::new(0.4, theta, -1.1);
                let r = quat_from_euler321(&e).to_rotation_matrix().into_inner();
                let back = euler321_from_matrix(&r);
                let r2 = quat_from_euler321(&back).to_rotation_matrix().into_inner();
                // the rotation comes back, and so does theta
                assert!((r2 - r).amax() < 1e-12, "theta {theta}: {back}");
                assert!((back.y - theta).abs() < 1e-12, "theta {theta}: {back}");
                assert!(back.iter().all(|a| a.abs() <= PI));
            }
        }
    }

    #[test]
    fn rotation_matrix_to_quaternion_all_branches() {
        // rotations near 180 deg about each axis hit every branch of the conversion
        for axis in [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            Vector3::new(1.0, 1.0, 1.0),
        ] {
            for &a in &[0.0, 0.5, 3.0, PI] {
                let q = UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(axis), a);
                let r = q.to_rotation_matrix().into_inner();
                let q2 = quat_from_rotation_matrix(&r);
                assert!((q2.to_rotation_matrix().into_inner() - r).amax() < 1e-14);
                assert!((q2.norm() - 1.0).abs() < 1e-15);
                assert!(q2.w >= 0.0);
                let w = quat_wxyz_positive(&q);
                if q.w.abs() > 1e-12 {
                    assert!(
                        (Quaternion::new(w[0], w[1], w[2], w[3]) - q2.into_inner()).norm() < 1e-14
                    );
                }
            }
        }
    }
}
