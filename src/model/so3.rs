//! Rotation helpers shared by the model and its users: 3-2-1 Euler angles
//! `R = Rz(psi) Ry(theta) Rx(phi)` (docs/model.md section 1, docs/interface.md) and
//! the `w >= 0` quaternion sign convention.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Unit quaternion from 3-2-1 Euler angles `[phi, theta, psi]`: `R = Rz(psi) Ry(theta) Rx(phi)`.
pub fn quat_from_euler321(e: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), e.z)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), e.y)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), e.x)
}

/// 3-2-1 Euler angles `[phi, theta, psi]` of a rotation matrix (theta in [-pi/2, pi/2]).
pub fn euler321_from_matrix(r: &Matrix3<f64>) -> Vector3<f64> {
    let theta = (-r[(2, 0)]).clamp(-1.0, 1.0).asin();
    let phi = r[(2, 1)].atan2(r[(2, 2)]);
    let psi = r[(1, 0)].atan2(r[(0, 0)]);
    Vector3::new(phi, theta, psi)
}

/// `[w, x, y, z]` of `q` with the sign chosen so that `w >= 0`.
pub fn quat_wxyz_positive(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let q: &Quaternion<f64> = q.quaternion();
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

/// Unit quaternion of a rotation matrix (Shepperd's method, numerically robust
/// for all angles). The input is assumed orthonormal; the result is
/// renormalized. Returns `w >= 0`.
pub fn quat_from_rotation_matrix(r: &Matrix3<f64>) -> UnitQuaternion<f64> {
    let tr = r[(0, 0)] + r[(1, 1)] + r[(2, 2)];
    let q = if tr >= r[(0, 0)] && tr >= r[(1, 1)] && tr >= r[(2, 2)] {
        let s = 2.0 * (1.0 + tr).max(0.0).sqrt();
        Quaternion::new(
            0.25 * s,
            (r[(2, 1)] - r[(1, 2)]) / s,
            (r[(0, 2)] - r[(2, 0)]) / s,
            (r[(1, 0)] - r[(0, 1)]) / s,
        )
    } else if r[(0, 0)] >= r[(1, 1)] && r[(0, 0)] >= r[(2, 2)] {
        let s = 2.0 * (1.0 + r[(0, 0)] - r[(1, 1)] - r[(2, 2)]).max(0.0).sqrt();
        Quaternion::new(
            (r[(2, 1)] - r[(1, 2)]) / s,
            0.25 * s,
            (r[(0, 1)] + r[(1, 0)]) / s,
            (r[(0, 2)] + r[(2, 0)]) / s,
        )
    } else if r[(1, 1)] >= r[(2, 2)] {
        let s = 2.0 * (1.0 + r[(1, 1)] - r[(0, 0)] - r[(2, 2)]).max(0.0).sqrt();
        Quaternion::new(
            (r[(0, 2)] - r[(2, 0)]) / s,
            (r[(0, 1)] + r[(1, 0)]) / s,
            0.25 * s,
            (r[(1, 2)] + r[(2, 1)]) / s,
        )
    } else {
        let s = 2.0 * (1.0 + r[(2, 2)] - r[(0, 0)] - r[(1, 1)]).max(0.0).sqrt();
        Quaternion::new(
            (r[(1, 0)] - r[(0, 1)]) / s,
            (r[(0, 2)] + r[(2, 0)]) / s,
            (r[(1, 2)] + r[(2, 1)]) / s,
            0.25 * s,
        )
    };
    positive_w(&UnitQuaternion::new_normalize(q))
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
