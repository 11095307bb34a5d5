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
//! # How `M` and `C nu` are computed
//!
//! Not body by body (that is [`reference`], which the tests and the bench
//! compare with) but by a composite-inertia recursion over the three
//! segments. Column `d` of segment `j` (a bending rate `xdot_d`) moves the
//! bodies of segment `j` each in its own way (`dp_kd`, `om_kd` of its
//! section), and everything after segment `j` rigidly with the twist
//! `S_d = (v_d, w_d)` of segment `j`'s end frame (`v_d` the velocity of the
//! point at the base centre of mass `r0`, m/s and rad/s per rad/s). All
//! wrenches are taken about `r0` in inertial axes.
//!
//! *Configuration pass* (per configuration): for every body, in its
//! segment's start frame `F_j` (offset `p_k` from the start point, m), the
//! section (`p_k`, `dp_k`, `om_k`), `I_k = R_s diag(I) R_s^T` (kg m^2), and
//! its sums over the segment, turned to inertial axes about `r0` once per
//! segment (`R_j`, offset `d_j = p_Fj - r0`):
//!
//! * the segment's spatial inertia `(m_j, h_j = sum m_k r_k, I_j = sum I_k
//!   - m_k [r_k]x^2)` (kg, kg m, kg m^2; `r_k` from `r0`), moved from the
//!   start point by `h -> R h + m d`,
//!   `I -> R I R^T - [h]x[d]x - [d]x[h]x - m [d]x^2` (`h` turned);
//! * the momentum of the segment's bodies per own column,
//!   `F_d = (f, n) = sum_k (m_k dp_kd, r_k x m_k dp_kd + I_k om_kd)`
//!   (kg m, kg m^2: momentum per unit rate);
//! * the own block `Mown_cd = sum_k m_k dp_kc . dp_kd + om_kc . I_k om_kd`
//!   (kg m^2).
//!
//! Then from the tip to the base, with `Ic_{j+1}` the composite inertia of
//! the segments after `j` (`Ic_3 = 0`) and `Ic (v, w) = (m v + w x h,
//! h x v + I w)`:
//!
//! * `G_d = Ic_{j+1} S_d`, the column's momentum `F_d + G_d` is the base
//!   rows `M_0d` (`[f; n]`),
//! * `M_cd = Mown_cd + S_c . G_d` within segment `j`, and
//!   `M_cd = S_c . (F_d + G_d)` for `c` of an earlier segment (its `S_c`),
//! * `Ic_j = Ic_{j+1} + (m_j, h_j, I_j)`;
//!
//! the base block is the whole robot's: `M_00 = [m I, -[h]x; [h]x, I + I_0]`.
//!
//! *Velocity pass* (per `nu`): the start frame's `w`, `Jdot nu` (`a`,
//! `alpha`) turned into its axes, then per body (m/s^2, rad/s^2)
//! `a_k = a + alpha x p_k + w x (w x p_k) + 2 w x dp_k xdot + d2p_k[xdot, xdot]`,
//! `alpha_k = alpha + w x om_k xdot + omdot_k xdot`, `w_k = w + om_k xdot`,
//! the inertial wrench `(f_k, t_k) = (m_k a_k, I_k alpha_k + w_k x I_k w_k)`
//! (N, N m), summed per segment as `B_j = sum (f_k, r_k x f_k + t_k)` and
//! projected on the own columns `Cown_d = sum dp_kd . f_k + om_kd . t_k`;
//! from the tip, `C_d = Cown_d + S_d . sum_{i > j} B_i` and the base rows
//! `sum_i B_i + [0; w0 x I_0 w0]`.
//!
//! The configuration pass is kept in `data` with the configuration it is
//! of: [`dynamics_terms`] at a configuration `data` holds it for (a new
//! `nu` only, as the momentum projection of the modal integrator makes) runs
//! the velocity pass alone.
//!
//! *Velocity forms* (for many velocities at one configuration,
//! [`bias_forces_held`]): every term of a segment's `B_j` and `Cown` is
//! linear in its start frame's `a`, `alpha` or bilinear/quadratic in
//! `(w, xdot)`, so the sums over its bodies can be taken once per
//! configuration as matrices and vectors (the segment's inertia and own
//! columns for `a`, `alpha`; 3x3 forms for `w x xdot` and `w w`; one vector
//! per monomial of `xdot`); a velocity then costs the recursion over the
//! three segment frames and a few dozen operations per segment, not per
//! body (the forms cost about two velocity passes to build and a fifth of
//! one per use, `cargo bench --bench model`).
//!
//! The frames (`data.frames`) come out as
//! [`super::kinematics::forward_kinematics`] gives them; of the bodies only
//! the positions (`data.bodies[k].p`) are filled.
//!
//! Every public function takes the state it is about (`cfg`, `nu`) or the
//! terms it needs (`M`, `C nu`) in its signature: none relies on an earlier
//! call. Those that take `data` compute what they need into it and leave
//! their results there (`data.mass`, `data.bias`, the frames) as well as
//! returning them. [`dynamics_terms`] is the one entry point for several
//! quantities of one state.

mod composite;
pub mod reference;

pub(crate) use composite::Terms;

use super::coords::{bending_from_paper, Coords};
use super::kinematics::{Configuration, Motion};
use super::params::Params;
use super::params::SEGMENTS;
use super::robot::{Data, Matrix12, Matrix6, Model, Vector12};
use nalgebra::{Cholesky, Vector6, U12, U6};

/// The mass matrix `M(cfg)` (12x12, eq. 46; kg, kg m, kg m^2) into
/// `data.mass`, with the frames at `(cfg, nu = 0)`.
pub fn assemble_mass_matrix<'a>(
    model: &Model,
    data: &'a mut Data,
    cfg: &Configuration,
) -> &'a Matrix12 {
    dynamics_terms(model, data, cfg, &Vector12::zeros()).0
}

/// The base rows of `M(cfg)` (`H0 = M_00`, `Hm = M_0q`, and their
/// transposes; eq. 31), all that momentum and the generalized Jacobian need
/// (eqs. 31-33), with the frames at `(cfg, nu = 0)`. The recursion forms
/// them with the joint block, so this is [`assemble_mass_matrix`].
pub fn assemble_momentum_matrix<'a>(
    model: &Model,
    data: &'a mut Data,
    cfg: &Configuration,
) -> &'a Matrix12 {
    assemble_mass_matrix(model, data, cfg)
}

/// The velocity-product term `C(cfg, nu) nu` (12; N, N m) into `data.bias`,
/// with the frames at `(cfg, nu)`.
pub fn bias_forces<'a>(
    model: &Model,
    data: &'a mut Data,
    cfg: &Configuration,
    nu: &Vector12,
) -> &'a Vector12 {
    dynamics_terms(model, data, cfg, nu).1
}

/// Everything the dynamics of one state needs: the frames at `(cfg, nu)`
/// (`data.frames`, `data.r0`, `data.p0`), the body positions
/// (`data.bodies[k].p`), `M(cfg)` and `C(cfg, nu) nu`. Returns `(M, C nu)`,
/// also left in `data.mass` and `data.bias`. The configuration pass is
/// skipped when `data` holds it for `cfg` already (a new `nu` at the same
/// configuration costs only the velocity pass).
pub fn dynamics_terms<'a>(
    model: &Model,
    data: &'a mut Data,
    cfg: &Configuration,
    nu: &Vector12,
) -> (&'a Matrix12, &'a Vector12) {
    composite::configure(model, data, cfg);
    composite::velocity_terms(model, data, cfg, nu);
    (&data.mass, &data.bias)
}

/// The velocity-product term `C(cfg, nu) nu` at the configuration `data`
/// holds the configuration pass of (`None` when it holds none): the
/// velocity pass alone; `data`'s frames, `M` and `C nu` are left as they
/// were.
pub(crate) fn velocity_bias(model: &Model, data: &Data, nu: &Vector12) -> Option<Vector12> {
    let cfg = data.terms.at?;
    let mut motion = [Motion::default(); SEGMENTS + 1];
    Some(composite::velocity_pass(
        model,
        &data.terms,
        &cfg,
        nu,
        &mut motion,
        None,
    ))
}

/// [`velocity_bias`] for many velocities at one configuration: the
/// velocity forms of the segments (every body's share of `C nu` summed
/// into forms in the segments' motion) are built at the first call at the
/// configuration `data` holds, each call then costs about a fifth of a
/// velocity pass (`None` when `data` holds no configuration). Equal to
/// [`bias_forces`] to rounding; `data`'s frames, `M` and `C nu` are left
/// as they were.
pub fn bias_forces_held(model: &Model, data: &mut Data, nu: &Vector12) -> Option<Vector12> {
    composite::velocity_bias_by_forms(model, data, nu)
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
    let chol = Cholesky::<f64, U12>::new(*mass).ok_or(DynamicsError::SingularMass)?;
    acceleration_factored(model, &chol, mass, bias, cfg, tau, delta)
}

/// [`acceleration`] with the Cholesky factor `chol` of `mass` given (a
/// mass matrix that serves several states factored once).
pub fn acceleration_factored(
    model: &Model,
    chol: &Cholesky<f64, U12>,
    mass: &Matrix12,
    bias: &Vector12,
    cfg: &Configuration,
    tau: &Vector6<f64>,
    delta: &Vector6<f64>,
) -> Result<Vector12, DynamicsError> {
    acceleration_solved(model, |r| chol.solve(r), mass, bias, cfg, tau, delta)
}

/// [`acceleration`] with `solve(r) = mass^-1 r` given (a factor of `mass`
/// of any kind).
pub(crate) fn acceleration_solved(
    model: &Model,
    solve: impl FnOnce(&Vector12) -> Vector12,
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
    let mut nu_dot = solve(&rhs);
    if delta.as_slice().iter().any(|d| *d != 0.0) {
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
    if nu_dot.as_slice().iter().any(|v| !v.is_finite()) {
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
