//! Momentum of the free-floating system (paper Section 4.1, eqs. 31-33;
//! docs/model.md section 3).
//!
//! With `nu = [v0, w0, xdot]` taken at the base centre of mass `r0`, the base
//! rows of `M nu` are `[P; L_r0] = H0 V0 + Hm xdot` (eq. 31), `H0 = M_00`,
//! `Hm = M_0q`; about the inertial origin `L = L_r0 + r0 x P`.

use super::dynamics::assemble_momentum_matrix;
use super::kinematics::{body_jacobian, Configuration};
use super::robot::{BodyData, Data, Matrix12, Matrix6, Model, Vector12};
use nalgebra::{Cholesky, SMatrix, Vector3, Vector6, U6};

/// Total linear momentum `P` (kg m/s) and angular momentum about the inertial
/// origin `L` (kg m^2/s), `[P; L_r0] = M_0 nu` (eq. 31), `L = L_r0 + r0 x P`,
/// for `mass = M` (at least its base rows) with the base at `r0` (m).
pub fn momentum(mass: &Matrix12, r0: &Vector3<f64>, nu: &Vector12) -> (Vector3<f64>, Vector3<f64>) {
    let h = mass.fixed_rows::<6>(0) * nu;
    let p = h.fixed_rows::<3>(0).into_owned();
    let l_r0 = h.fixed_rows::<3>(3).into_owned();
    (p, l_r0 + r0.cross(&p))
}

/// System centre of mass (m) from the body positions in `data` (as
/// [`super::kinematics::forward_kinematics`] leaves them).
pub fn center_of_mass(model: &Model, data: &Data) -> Vector3<f64> {
    let mut s = data.p0 * model.params.base_mass;
    for (b, bd) in model.bodies.iter().zip(&data.bodies) {
        s += bd.p * b.mass;
    }
    s / model.total_mass
}

/// `(H0, Hm)` of eq. 31 (momentum about `r0`): the base rows of `mass = M`.
pub fn momentum_matrices(mass: &Matrix12) -> (Matrix6, Matrix6) {
    (
        mass.fixed_view::<6, 6>(0, 0).into_owned(),
        mass.fixed_view::<6, 6>(0, 6).into_owned(),
    )
}

/// Base velocity `V0 = [v0; w0] = H0^-1 ([P; L_r0] - Hm xdot)` that a total
/// momentum (`p`, `l` about the inertial origin) implies for joint rates `xd`
/// (eq. 32), `mass = M` (its base rows) with the base at `r0`.
pub fn base_velocity_for_momentum(
    mass: &Matrix12,
    r0: &Vector3<f64>,
    p: &Vector3<f64>,
    l: &Vector3<f64>,
    xd: &Vector6<f64>,
) -> Option<Vector6<f64>> {
    let (h0, hm) = momentum_matrices(mass);
    let mut c = Vector6::zeros();
    c.fixed_rows_mut::<3>(0).copy_from(p);
    c.fixed_rows_mut::<3>(3).copy_from(&(l - r0.cross(p)));
    Cholesky::<f64, U6>::new(h0).map(|ch| ch.solve(&(c - hm * xd)))
}

/// Generalized Jacobian of the end effector (eq. 33), `J_g = J_m - J_0 H0^-1 Hm`
/// (6x6, rows `[v; w]`, columns the bending-coordinate rates): the end-effector
/// twist for joint rates at zero total momentum, at `cfg`
/// ([`assemble_momentum_matrix`] into `data`).
pub fn generalized_jacobian(
    model: &Model,
    data: &mut Data,
    cfg: &Configuration,
) -> Option<Matrix6> {
    let (h0, hm) = momentum_matrices(assemble_momentum_matrix(model, data, cfg));
    let ch = Cholesky::<f64, U6>::new(h0)?;
    Some(generalized_jacobian_from(
        &data.frames[3],
        &cfg.r0,
        &ch.solve(&hm),
    ))
}

/// [`generalized_jacobian`] given the end-effector frame `ee` (as
/// [`super::kinematics::forward_kinematics`] gives it), the base position
/// `r0` and `H0^-1 Hm` (for callers that also need them).
pub fn generalized_jacobian_from(ee: &BodyData, r0: &Vector3<f64>, h0_inv_hm: &Matrix6) -> Matrix6 {
    let j = body_jacobian(ee, r0);
    let j0: Matrix6 = j.fixed_view::<6, 6>(0, 0).into_owned();
    let jm: Matrix6 = j.fixed_view::<6, 6>(0, 6).into_owned();
    jm - j0 * h0_inv_hm
}

/// `J_0 H0^-1`: maps a momentum `[P; L_r0]` to the end-effector twist part
/// `J_0 V0` it causes at zero joint rate (the paper's `xi` term, eq. 59), at
/// `cfg` ([`assemble_momentum_matrix`] into `data`).
pub fn momentum_to_ee_twist(
    model: &Model,
    data: &mut Data,
    cfg: &Configuration,
) -> Option<SMatrix<f64, 6, 6>> {
    let h0 = momentum_matrices(assemble_momentum_matrix(model, data, cfg)).0;
    let j = body_jacobian(&data.frames[3], &cfg.r0);
    let j0: Matrix6 = j.fixed_view::<6, 6>(0, 0).into_owned();
    let ch = Cholesky::<f64, U6>::new(h0)?;
    Some(j0 * ch.inverse())
}
