//! Momentum of the free-floating system (paper Section 4.1, eqs. 31-33;
//! docs/model.md section 3).
//!
//! With `nu = [v0, w0, xdot]` taken at the base centre of mass `r0`, the base
//! rows of `M nu` are `[P; L_r0] = H0 V0 + Hm xdot` (eq. 31), `H0 = M_00`,
//! `Hm = M_0q`; about the inertial origin `L = L_r0 + r0 x P`.

use super::kinematics::body_jacobian;
use super::robot::{Data, Matrix6, Model, Vector12};
use nalgebra::{Cholesky, SMatrix, Vector3, Vector6, U6};

/// Total linear momentum `P` (kg m/s) and angular momentum about the inertial
/// origin `L` (kg m^2/s). Needs [`super::dynamics::assemble_mass_matrix`].
pub fn momentum(data: &Data, nu: &Vector12) -> (Vector3<f64>, Vector3<f64>) {
    let h = data.mass.fixed_rows::<6>(0) * nu;
    let p = h.fixed_rows::<3>(0).into_owned();
    let l_r0 = h.fixed_rows::<3>(3).into_owned();
    (p, l_r0 + data.p0.cross(&p))
}

/// System centre of mass (m). Needs [`super::kinematics::forward_kinematics`].
pub fn center_of_mass(model: &Model, data: &Data) -> Vector3<f64> {
    let mut s = data.p0 * model.params.base_mass;
    for (b, bd) in model.bodies.iter().zip(&data.bodies) {
        s += bd.p * b.mass;
    }
    s / model.total_mass
}

/// `(H0, Hm)` of eq. 31 (momentum about `r0`). Needs [`super::dynamics::assemble_mass_matrix`].
pub fn momentum_matrices(data: &Data) -> (Matrix6, Matrix6) {
    (
        data.mass.fixed_view::<6, 6>(0, 0).into_owned(),
        data.mass.fixed_view::<6, 6>(0, 6).into_owned(),
    )
}

/// Base velocity `V0 = [v0; w0] = H0^-1 ([P; L_r0] - Hm xdot)` that a total
/// momentum (`p`, `l` about the inertial origin) implies for joint rates `xd` (eq. 32).
pub fn base_velocity_for_momentum(
    data: &Data,
    p: &Vector3<f64>,
    l: &Vector3<f64>,
    xd: &Vector6<f64>,
) -> Option<Vector6<f64>> {
    let (h0, hm) = momentum_matrices(data);
    let mut c = Vector6::zeros();
    c.fixed_rows_mut::<3>(0).copy_from(p);
    c.fixed_rows_mut::<3>(3).copy_from(&(l - data.p0.cross(p)));
    Cholesky::<f64, U6>::new(h0).map(|ch| ch.solve(&(c - hm * xd)))
}

/// Generalized Jacobian of the end effector (eq. 33), `J_g = J_m - J_0 H0^-1 Hm`
/// (6x6, rows `[v; w]`, columns the bending-coordinate rates): the end-effector
/// twist for joint rates at zero total momentum. Needs `assemble_mass_matrix` and
/// `forward_kinematics` (any `nu`).
pub fn generalized_jacobian(data: &Data) -> Option<Matrix6> {
    let (h0, hm) = momentum_matrices(data);
    let ch = Cholesky::<f64, U6>::new(h0)?;
    Some(generalized_jacobian_from(data, &ch.solve(&hm)))
}

/// [`generalized_jacobian`] given `H0^-1 Hm` (for callers that also need it).
pub fn generalized_jacobian_from(data: &Data, h0_inv_hm: &Matrix6) -> Matrix6 {
    let j = body_jacobian(&data.frames[3], &data.p0);
    let j0: Matrix6 = j.fixed_view::<6, 6>(0, 0).into_owned();
    let jm: Matrix6 = j.fixed_view::<6, 6>(0, 6).into_owned();
    jm - j0 * h0_inv_hm
}

/// `J_0 H0^-1`: maps a momentum `[P; L_r0]` to the end-effector twist part
/// `J_0 V0` it causes at zero joint rate (the paper's `xi` term, eq. 59).
pub fn momentum_to_ee_twist(data: &Data) -> Option<SMatrix<f64, 6, 6>> {
    let j = body_jacobian(&data.frames[3], &data.p0);
    let j0: Matrix6 = j.fixed_view::<6, 6>(0, 0).into_owned();
    let ch = Cholesky::<f64, U6>::new(momentum_matrices(data).0)?;
    Some(j0 * ch.inverse())
}
