//! Free-floating Lagrangian dynamics (paper Section 4.2, eqs. 42-55;
//! docs/model.md section 3):
//!
//! `M(qbar) nu_dot + C(qbar, nu) nu + [0; K x] = [0; tau]`, base free (`tau0 = 0`),
//! `M = sum_k J_k^T diag(m_k I, R_k I_k R_k^T) J_k` over the base and every body
//! (paper eqs. 16-21, 46), the velocity-product term by Kane's method
//! `C nu = sum_k J_k^T [m_k Jdot_k nu; I_k^w alpha_bias_k + w_k x (I_k^w w_k)]`,
//! and the elastic force `K x` with `K = E I_xx / l` per bending coordinate
//! (`U = sum (K/2) theta_i^2 = sum (K/2)(a_i^2 + b_i^2)`).
//!
//! Every public function takes the state it is about (`cfg`, `nu`) or the
//! terms it needs (`M`, `C nu`) in its signature: none relies on an earlier
//! call. Those that take `data` compute the kinematics they need into it
//! and leave their results there (`data.mass`, `data.bias`, the bodies and
//! frames) as well as returning them. [`dynamics_terms`] is the one entry
//! point for several quantities of one state: it computes the kinematics
//! once.

use super::coords::{bending_from_paper, Coords};
use super::kinematics::{forward_kinematics, world_inertia, Configuration};
use super::params::Params;
use super::robot::{Data, Matrix12, Matrix6, Model, Vector12};
use nalgebra::{Cholesky, Matrix3, Matrix3x6, Vector3, Vector6, U12, U6};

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

/// Why a dynamics evaluation has no answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DynamicsError {
    /// `M` is not numerically positive definite (non-finite state or parameters).
    SingularMass,
    /// The acceleration is not finite.
    NonFinite,
}

impl std::fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            DynamicsError::SingularMass => {
                "the mass matrix became singular (not positive definite)"
            }
            DynamicsError::NonFinite => "the acceleration became NaN or infinite",
        })
    }
}

impl std::error::Error for DynamicsError {}

/// Forward dynamics of the free-floating robot at `(cfg, nu)`: the
/// generalized acceleration `nu_dot` (m/s^2, rad/s^2) for joint forces `tau`
/// (conjugate to the bending coordinates, N m) and the joint-acceleration
/// disturbance `delta` (rad/s^2), by [`dynamics_terms`] then
/// [`acceleration`].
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

/// The generalized acceleration from the terms `mass = M(cfg)` and
/// `bias = C nu` of a state: `M nu_dot = [0; tau - K x] - C nu` (eqs.
/// 46-51, base free), the elastic force `-K x` added to the joint forces
/// `tau` (N m), and a joint-acceleration disturbance `delta` (rad/s^2)
/// entering as the internal joint force `A delta` (so the joint acceleration
/// gains exactly `delta`, and momentum is kept).
pub fn acceleration(
    model: &Model,
    mass: &Matrix12,
    bias: &Vector12,
    cfg: &Configuration,
    tau: &Vector6<f64>,
    delta: &Vector6<f64>,
) -> Result<Vector12, DynamicsError> {
    let joint_force = tau - cfg.x * model.stiffness;
    let mut rhs = -bias;
    let mut jr = rhs.fixed_rows_mut::<6>(6);
    jr += joint_force;
    let chol = Cholesky::<f64, U12>::new(*mass).ok_or(DynamicsError::SingularMass)?;
    let mut nu_dot = chol.solve(&rhs);
    if delta.iter().any(|d| *d != 0.0) {
        // Joint force A delta: x_dd += delta, base += -M00^-1 M0q delta.
        let m00 = mass.fixed_view::<6, 6>(0, 0).into_owned();
        let m0q = mass.fixed_view::<6, 6>(0, 6).into_owned();
        let c00 = Cholesky::<f64, U6>::new(m00).ok_or(DynamicsError::SingularMass)?;
        let base = c00.solve(&(m0q * delta));
        let mut b = nu_dot.fixed_rows_mut::<6>(0);
        b -= base;
        let mut j = nu_dot.fixed_rows_mut::<6>(6);
        j += delta;
    }
    if nu_dot.iter().any(|v| !v.is_finite()) {
        return Err(DynamicsError::NonFinite);
    }
    Ok(nu_dot)
}

/// Reduced joint-space model with the base eliminated (paper eqs. 52-55):
/// `A xdd + B = tau`, `A = M_qq - M_q0 M_00^-1 M_0q`,
/// `B = C_q + K x - M_q0 M_00^-1 C_0` (bending coordinates; kg m^2, N m) at
/// `(cfg, nu)`, from [`dynamics_terms`].
pub fn reduced_dynamics(
    model: &Model,
    data: &mut Data,
    cfg: &Configuration,
    nu: &Vector12,
) -> Result<(Matrix6, Vector6<f64>), DynamicsError> {
    let (mass, bias) = dynamics_terms(model, data, cfg, nu);
    let m00 = mass.fixed_view::<6, 6>(0, 0).into_owned();
    let m0q = mass.fixed_view::<6, 6>(0, 6).into_owned();
    let mqq = mass.fixed_view::<6, 6>(6, 6).into_owned();
    let c0 = bias.fixed_rows::<6>(0).into_owned();
    let cq = bias.fixed_rows::<6>(6).into_owned();
    let chol = Cholesky::<f64, U6>::new(m00).ok_or(DynamicsError::SingularMass)?;
    let x = chol.solve(&m0q); // M00^-1 M0q
    let y = chol.solve(&c0);
    let a = mqq - m0q.transpose() * x;
    let b = cq + cfg.x * model.stiffness - m0q.transpose() * y;
    Ok((a, b))
}

/// Kinetic energy `K = nu^T M nu / 2` (J) for `mass = M`.
pub fn kinetic_energy(mass: &Matrix12, nu: &Vector12) -> f64 {
    0.5 * nu.dot(&(mass * nu))
}

/// Elastic potential energy `U = sum (E I_xx / 2 l) theta_i^2` (J).
pub fn potential_energy(model: &Model, cfg: &Configuration) -> f64 {
    0.5 * model.stiffness * cfg.x.norm_squared()
}

/// The joint torque (paper coordinates, N m) that holds the arm at rest at
/// `q`: `K theta_i` on each theta joint, nothing on the phi joints.
pub fn holding_torque(params: &Params, q: &Vector6<f64>) -> [f64; 6] {
    let k = params.stiffness();
    let mut tau = [0.0; 6];
    for i in 0..3 {
        tau[2 * i + 1] = k * q[2 * i + 1];
    }
    tau
}

/// [`holding_torque`] in the coordinates `input` of the joint force: in
/// bending coordinates the spring force `K x(q)`, every entry.
pub fn holding_force(params: &Params, q: &Vector6<f64>, input: Coords) -> [f64; 6] {
    match input {
        Coords::Paper => holding_torque(params, q),
        Coords::Bending => {
            let f = bending_from_paper(q) * params.stiffness();
            [f[0], f[1], f[2], f[3], f[4], f[5]]
        }
    }
}
