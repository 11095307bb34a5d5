//! The body-by-body evaluation of `M` and `C nu`, kept as the reference the
//! composite-inertia recursion of [`super`] is tested and measured against:
//! [`forward_kinematics`] fills every body's pose, velocity, Jacobian
//! columns and `Jdot nu`, then
//!
//! * `M = sum_k J_k^T diag(m_k I, R_k I_k R_k^T) J_k` over the base and every
//!   body (each body's 6x12 Jacobian, exploiting its structure), and
//! * `C nu = sum_k J_k^T [m_k Jdot_k nu; I_k^w alpha_bias_k + w_k x (I_k^w w_k)]`
//!   (Kane's method).
//!
//! Same signatures and results (to rounding) as the functions of the same
//! names in [`super`]; these also leave every body's kinematics in `data`.

use super::super::kinematics::{forward_kinematics, world_inertia, Configuration};
use super::super::robot::{Data, Matrix12, Matrix6, Model, Vector12};
use super::{acceleration, DynamicsError};
use nalgebra::{Matrix3, Matrix3x6, Vector3, Vector6};

/// The mass matrix `M(cfg) = sum_k J_k^T diag(m_k I, R_k I_k R_k^T) J_k`
/// (12x12, eq. 46; kg, kg m, kg m^2) into `data.mass`, with the kinematics
/// at `(cfg, nu = 0)`.
pub fn assemble_mass_matrix<'a>(
    model: &Model,
    data: &'a mut Data,
    cfg: &Configuration,
) -> &'a Matrix12 {
    forward_kinematics(model, data, cfg, &Vector12::zeros());
    mass_from_kinematics(model, data, true);
    &data.mass
}

/// Only the base rows of `M(cfg)` (`H0 = M_00`, `Hm = M_0q`, and their
/// transposes; eq. 31), all that momentum and the generalized Jacobian need
/// (eqs. 31-33), with the kinematics at `(cfg, nu = 0)`; the joint block
/// `M_qq` of `data.mass` is left as it was.
pub fn assemble_momentum_matrix<'a>(
    model: &Model,
    data: &'a mut Data,
    cfg: &Configuration,
) -> &'a Matrix12 {
    forward_kinematics(model, data, cfg, &Vector12::zeros());
    mass_from_kinematics(model, data, false);
    &data.mass
}

/// The velocity-product term `C(cfg, nu) nu` (12; N, N m) into `data.bias`,
/// with the kinematics at `(cfg, nu)`.
pub fn bias_forces<'a>(
    model: &Model,
    data: &'a mut Data,
    cfg: &Configuration,
    nu: &Vector12,
) -> &'a Vector12 {
    forward_kinematics(model, data, cfg, nu);
    bias_from_kinematics(model, data);
    &data.bias
}

/// Everything the dynamics of one state needs, the kinematics computed
/// once: the kinematics at `(cfg, nu)`, `M(cfg)` ([`assemble_mass_matrix`])
/// and `C(cfg, nu) nu` ([`bias_forces`]). Returns `(M, C nu)`, also left in
/// `data.mass` and `data.bias`.
pub fn dynamics_terms<'a>(
    model: &Model,
    data: &'a mut Data,
    cfg: &Configuration,
    nu: &Vector12,
) -> (&'a Matrix12, &'a Vector12) {
    forward_kinematics(model, data, cfg, nu);
    mass_from_kinematics(model, data, true);
    bias_from_kinematics(model, data);
    (&data.mass, &data.bias)
}

/// The base rows of `M` into `data.mass`, and its joint block when
/// `joint_block`, from the kinematics in `data`: summed body by body from
/// the Jacobian products, exploiting the structure of each body's Jacobian
/// (base columns `[I, -[p - r0]x; 0, I]`, joint columns zero beyond the
/// body's segment); only the upper triangle of the joint block is
/// accumulated.
fn mass_from_kinematics(model: &Model, data: &mut Data, joint_block: bool) {
    let p = &model.params;
    let mut mtot = p.base_mass;
    let mut mc = Vector3::zeros();
    let mut i00 = world_inertia(&data.r0, &p.base_inertia);
    let mut mvq = Matrix3x6::zeros();
    let mut mwq = Matrix3x6::zeros();
    let mut mqq = Matrix6::zeros();
    for (body, bd) in model.bodies.iter().zip(data.bodies.iter()) {
        let m = body.mass;
        let rho = bd.p - data.p0;
        let iw = bd.iw;
        mtot += m;
        mc += rho * m;
        i00 += iw + (Matrix3::identity() * rho.norm_squared() - rho * rho.transpose()) * m;
        let nc = bd.ncols;
        let mut iwjw = Matrix3x6::zeros();
        for c in 0..nc {
            let jv = bd.jv.column(c);
            let jw = bd.jw.column(c);
            let ij = iw * jw;
            iwjw.set_column(c, &ij);
            let mjv = jv * m;
            let col_v = mvq.column(c) + mjv;
            mvq.set_column(c, &col_v);
            let col_w = mwq.column(c) + rho.cross(&mjv) + ij;
            mwq.set_column(c, &col_w);
        }
        if joint_block {
            for c in 0..nc {
                let mjv = bd.jv.column(c) * m;
                let ij = iwjw.column(c);
                for r in 0..=c {
                    mqq[(r, c)] += bd.jv.column(r).dot(&mjv) + bd.jw.column(r).dot(&ij);
                }
            }
        }
    }
    let mm = &mut data.mass;
    mm.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * mtot));
    let k = mc.cross_matrix();
    mm.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-k));
    mm.fixed_view_mut::<3, 3>(3, 0).copy_from(&k);
    mm.fixed_view_mut::<3, 3>(3, 3).copy_from(&i00);
    mm.fixed_view_mut::<3, 6>(0, 6).copy_from(&mvq);
    mm.fixed_view_mut::<3, 6>(3, 6).copy_from(&mwq);
    mm.fixed_view_mut::<6, 3>(6, 0).copy_from(&mvq.transpose());
    mm.fixed_view_mut::<6, 3>(6, 3).copy_from(&mwq.transpose());
    if joint_block {
        for c in 0..6 {
            for r in 0..=c {
                mm[(6 + r, 6 + c)] = mqq[(r, c)];
                mm[(6 + c, 6 + r)] = mqq[(r, c)];
            }
        }
    }
}

/// Velocity-product term `C(qbar, nu) nu` into `data.bias` from the
/// kinematics in `data` (Kane's method; equals Lagrange's
/// `Mdot nu - d/dqbar(nu^T M nu)/2` mapped to the quasi-velocities).
fn bias_from_kinematics(model: &Model, data: &mut Data) {
    let p = &model.params;
    let i0 = world_inertia(&data.r0, &p.base_inertia);
    let w0 = data.frames[0].w;
    let mut f_lin = Vector3::zeros();
    let mut f_ang = w0.cross(&(i0 * w0));
    let mut fq = Vector6::zeros();
    for (body, bd) in model.bodies.iter().zip(data.bodies.iter()) {
        let iw = bd.iw;
        let f = bd.a_bias * body.mass;
        let t = iw * bd.alpha_bias + bd.w.cross(&(iw * bd.w));
        f_lin += f;
        f_ang += (bd.p - data.p0).cross(&f) + t;
        for c in 0..bd.ncols {
            fq[c] += bd.jv.column(c).dot(&f) + bd.jw.column(c).dot(&t);
        }
    }
    data.bias.fixed_rows_mut::<3>(0).copy_from(&f_lin);
    data.bias.fixed_rows_mut::<3>(3).copy_from(&f_ang);
    data.bias.fixed_rows_mut::<6>(6).copy_from(&fq);
}

/// [`super::forward_dynamics`] from the reference terms ([`dynamics_terms`]).
pub fn forward_dynamics(
    model: &Model,
    data: &mut Data,
    cfg: &Configuration,
    nu: &Vector12,
    tau: &Vector6<f64>,
    delta: &Vector6<f64>,
) -> Result<Vector12, DynamicsError> {
    let (mass, bias) = dynamics_terms(model, data, cfg, nu);
    acceleration(model, mass, bias, cfg, tau, delta)
}
