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
