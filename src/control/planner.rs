//! Joint-path planner (paper Section 5, eqs. 56-62; comparators of Section 7.1;
//! docs/model.md sections 4-7; docs/interface.md `plan.*`).
//!
//! # What it computes
//!
//! The planner owns a kinematic model of the robot: planned joint angles `q_d`
//! in the paper's coordinates `[phi1, theta1, ..., theta3]` (rad) and the base
//! pose `(r0, quat0)` this model implies. It assumes zero total momentum
//! (docs/interface.md: the paper's `C = 0`), so the base velocity is
//! `V0 = [v0; w0] = -H0^-1 Hm xdot` (eq. 32 with `C = 0`, momentum about the
//! base centre of mass), `xdot = (dx/dq) qdot_d` the bending-coordinate rates.
//!
//! At time `t`, with the desired pose `(p_d, quat_d)` and twist `V_ed = [v_d; w_d]`
//! from the [`TaskTrajectory`]:
//!
//! ```text
//! e      = [p - p_d; sigma(quat_d^-1 (x) quat)]          (eqs. 36-39, MRP with shadow switch)
//! J_e    = blockdiag(I3, G(sigma) R_E^T / 4)                (eq. 35, R_E of the pose used in e)
//! J_g,q  = J_g,x (dx/dq)(q_d)                               (eq. 33 in paper coordinates)
//! J      = J_e J_g,q,   xi = J_e J_0 H0^-1 C - J_e V_ed = -J_e V_ed   (eq. 41, C = 0)
//! qdot_d = DLS(J) (law(e) - xi) = DLS(J) (law(e) + J_e V_ed)           (eqs. 60-61)
//! ```
//!
//! Sign check of `xi`: `e_dot = J_e ([v; w] - [v_d; w_d])` (see
//! [`super::attitude`]) and `[v; w] = J_g,q qdot` at zero momentum, so
//! `e_dot = J qdot - J_e V_ed`, i.e. `xi = -J_e V_ed`; with an invertible `J`
//! the closed loop is exactly `e_dot = law(e)`.
//!
//! `(p, quat)` is the planner model's end-effector pose (`plan.feedback = 0`,
//! Section 7.1) or the measured one (`plan.feedback = 1`, Section 7.3). `J`
//! always comes from the planner's own model.
//!
//! Laws (`plan.method`, the rows of [`PLANNING_LAWS`]), all vector-norm
//! forms ([`super::laws::NormForm`]):
//!
//! | method | law(e) | parameters |
//! |---|---|---|
//! | 1 explicit-time (eq. 56) | `-(e_c^m/(m T_p)) e / ||e||^m` | `Tp, m, ec` |
//! | 2 finite-time (reconstructed, docs/model.md 6) | `-c 2^-alpha ||e||^(2 alpha - 2) e` | `c, alpha` |
//! | 3 proportional | `-K e` | `K` |
//! | 4 DLS only (eq. 74, no pose feedback) | `0` | |
//! | 5 predefined-time (docs/model.md 7) | `-(1/(p T_p)) exp(||e||^p) e / ||e||^p` | `p, Tp` |
//!
//! # Damped least squares (eqs. 61-62, docs/model.md section 5)
//!
//! With the SVD `J = sum_i sigma_i u_i v_i^T`,
//! `DLS(J) = sum_i sigma_i / (sigma_i^2 + lambda_i^2) v_i u_i^T`, where the
//! damping enters **squared** and
//! `lambda_i = (lambda_max/2)(1 + cos(pi sigma_i/eps))` for `sigma_i < eps`,
//! else `0` ([`dls_damping`]). The gain `f(sigma) = sigma/(sigma^2 + lambda^2)`
//! is continuous in `sigma` (at `sigma = eps` the damping is 0 with zero slope,
//! at `sigma = 0` the gain is 0), so `DLS(J)` is a continuous function of `J`
//! and bounded by `max_sigma f(sigma)` ([`dls_gain_bound`]). `eps = 0` turns the
//! damping off (plain pseudo-inverse over the nonzero singular values).
//!
//! The planner evaluates the sum without an SVD ([`dls_solve_fast`]): LU
//! where every `sigma_i > eps`, else `V diag(1/(sigma_i^2 + lambda_i^2)) V^T
//! J^T y` from the symmetric eigendecomposition `J^T J = V diag(sigma_i^2)
//! V^T` ([`dls_solve_eigen`]); the SVD ([`dls_solve`]) stays the reference
//! and the fallback where no damping bounds `sigma^2 + lambda^2` away from 0.
//!
//! # Integration and `qdd_d`
//!
//! [`Planner::advance`] integrates `q_d` and the base pose with explicit Euler
//! (the paper's ode1) in `ceil(h/h_max - 1e-9)` equal internal steps of at most
//! `plan.h_max`; the base attitude is updated by the exact exponential of the
//! held angular velocity, `quat0 <- exp(w0 dt / 2) (x) quat0` (inertial `w0`),
//! `r0 <- r0 + v0 dt`.
//!
//! `qdd_d` is a forward difference along the planner's own Euler step:
//! `qdd_d(t) = (qdot_d(t + dt; state advanced by one Euler step dt) - qdot_d(t)) / dt`
//! with `dt = plan.h_max`. When the communication step equals `plan.h_max`
//! (the paper's scheme) this is exact for the discrete sequence:
//! `qdot_d,k+1 = qdot_d,k + h qdd_d,k`. Its look-ahead pose under
//! `plan.feedback = 1` is the measured pose moved by the planner model's
//! motion over `dt` (below).
//!
//! With `plan.feedback = 1` and a communication step split into several
//! internal steps, the measured pose is only known at the start of the step;
//! inside it the planner uses the measured pose moved by its own model's
//! displacement since the start: `p = p_meas + (p_model(t_i) - p_model(t))`,
//! `quat = quat_model(t_i) (x) quat_model(t)^-1 (x) quat_meas`.
//!
//! `q_d` is integrated as is: it is not wrapped and `theta` is not forced to
//! be nonnegative (a planned path through `theta = 0` keeps a continuous
//! representation; the DLS makes `phi_dot` vanish there, and the planned path
//! does not depend on the representation, since `(phi, theta) -> (phi + pi,
//! -theta)` only flips the sign of a column of `J`). The **outputs** use the
//! interface's representation `theta >= 0`: a segment with `theta < 0` is
//! reported as `(phi + pi, -theta)` with its `theta` rates negated
//! ([`crate::model::coords::align_desired`]), so `phi_d` jumps by `pi` where a
//! planned segment passes through straight (Table 2's path does, segment 3 at
//! about 7.4 s). [`Planner::q_d`] returns the raw internal state.
//!
//! # Bending coordinates ([`PlannerParams::coords`])
//!
//! With [`Coords::Bending`] the planner's joint state is `x_d`, the bending
//! coordinates `[a1, b1, ..., b3]` (`(a, b) = theta (cos phi, sin phi)`), and
//! everything above holds with `x` in place of `q`: the same law on the same
//! pose error, `J = J_e J_g,x` with the generalized Jacobian in `x` as the
//! model computes it (no `dx/dq` factor: `J_g,x = J_g,q (dx/dq)^-1` would be
//! singular where a segment is straight), `xdot_d = DLS(J) (law(e) + J_e V_ed)`,
//! `x_d` integrated by the same Euler steps and `xdd_d` by the same forward
//! difference. A segment passing through straight is then no singularity of
//! the map: where the paper's coordinates lose the `phi` column (and the DLS
//! damps), the `x` columns stay. `q_d, qd_d, qdd_d` are derived from
//! `(x_d, xd_d, xdd_d)` by [`paper_from_bending`] and
//! [`paper_accel_from_bending`] (`theta >= 0`, `phi` continued along the
//! internal steps from the measured `phi` at initialization and held where a
//! segment is straight): the path is smooth in `x`, while its `phi` still
//! turns fast near a straight crossing (it is undefined there).
//! [`Coords::Paper`] (the default) is the paper's planner, unchanged.
//!
//! # State
//!
//! [`Planner::save_state`] / [`Planner::load_state`] write and read
//! [`STATE_LEN`] `f64`s: `[initialized (0/1), joint state (6): q_d or x_d,
//! r0 (3), quat0 (w, x, y, z) (4), task start p (3), task start quat (4),
//! task goal p (3), task goal quat (4), task t0, task T, task accel_frac,
//! coords (1 paper, 2 bending), phi of the q_d output (3, bending only)]`.
//! The task is rebuilt from its stored inputs, so a restored planner is
//! bit-identical to the saved one. A state saved under the other `coords`
//! is refused.
//!
//! The evaluation path allocates nothing (fixed-size `nalgebra` types, the
//! model's preallocated [`Data`]).

pub use super::attitude::Pose;
use super::attitude::{
    attitude_error_angle, pose_error, pose_error_jacobian, positive_w, quat_from_rotation_matrix,
    to_wxyz,
};
use super::laws::registry::{
    build_planning, Gains, PlanGain, PlanLaw, PlanningLaw, DEFAULT_PLANNING, PLANNING_LAWS,
};
use super::trajectory::{TaskSample, TaskTrajectory, TrajectoryError};
use super::{Coords, SetupError};
use crate::fmtnum::Num;
use crate::model::coords::{
    align_desired, bending_from_paper, paper_accel_bias, paper_accel_from_bending,
    paper_from_bending, paper_jacobian,
};
use crate::model::momentum::{generalized_jacobian_from, momentum_matrices};
use crate::model::params::SEGMENTS;
use crate::model::{
    assemble_momentum_matrix, forward_kinematics, Configuration, Data, Matrix6, Model, Params,
    Vector12,
};
use nalgebra::{
    Cholesky, Matrix3, Quaternion, SymmetricEigen, UnitQuaternion, Vector3, Vector6, SVD,
};
use std::f64::consts::PI;
use std::fmt;
use std::sync::Arc;

/// Most internal Euler steps one `advance` may take (a longer step is an error).
pub const MAX_INTERNAL_STEPS: u64 = 1_000_000;

/// Number of `f64`s of the planner's serialized state (module doc).
pub const STATE_LEN: usize = 1 + 6 + 3 + 4 + 3 + 4 + 3 + 4 + 3 + 1 + 3;

/// Planner law (`plan.method`): a row of the registry's
/// [`PLANNING_LAWS`] ([`super::laws::registry::planning_law`] finds one by its
/// [`super::laws::registry::PlanKind`]).
pub type PlanMethod = &'static PlanLaw;

/// Where the pose in the pose error comes from (`plan.feedback`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feedback {
    /// false: the planner's own kinematic model (Section 7.1).
    Model = 0,
    /// true: the measured end-effector pose (Section 7.3).
    Measured = 1,
}

impl From<bool> for Feedback {
    /// From the interface's Boolean `plan.feedback`.
    fn from(measured: bool) -> Self {
        if measured {
            Self::Measured
        } else {
            Self::Model
        }
    }
}

/// Planner parameters (docs/interface.md names and defaults in the field docs).
#[derive(Clone, Debug, PartialEq)]
pub struct PlannerParams {
    /// `plan.method` (default explicit-time).
    pub method: PlanMethod,
    /// `plan.feedback` (default true, measured pose).
    pub feedback: Feedback,
    /// The gains of every planning law (keyed by [`PlanGain`];
    /// defaults and ranges in [`PLANNING_LAWS`]), each validated whatever
    /// the method.
    pub gains: Gains<PlanGain>,
    /// `plan.lambda_max` (0.01): largest DLS damping.
    pub lambda_max: f64,
    /// `plan.eps` (0.01): singular-value threshold of the damping (0: none).
    pub eps: f64,
    /// `plan.h_max` (1e-3 s): largest internal Euler step.
    pub h_max: f64,
    /// `plan.q_start` (0.8 rad all): joint angles the task's start pose is
    /// computed from (the paper's expected initial state).
    pub q_start: Vector6<f64>,
    /// `plan.coords` (default [`Coords::Paper`]): the coordinates the
    /// planner integrates its joint path in and whose Jacobian the DLS
    /// inverts (module doc, "Bending coordinates").
    pub coords: Coords,
    /// Library only, not an FMU parameter (default false): take the SVD
    /// ([`dls_solve`], the reference) at every evaluation, so that
    /// [`PlannerOutput::sigma_min`] is always known. Otherwise the planner
    /// uses [`dls_solve_fast`]: LU where no damping can act, else the
    /// eigendecomposition of `J^T J` ([`dls_solve_eigen`]); the same rates
    /// to about `1e-16 ||J||^2 / min (sigma^2 + lambda^2)` relative.
    pub report_sigma_min: bool,
}

impl Default for PlannerParams {
    fn default() -> Self {
        Self {
            method: DEFAULT_PLANNING,
            feedback: Feedback::Measured,
            gains: Gains::defaults(PLANNING_LAWS),
            lambda_max: 0.01,
            eps: 0.01,
            h_max: 1e-3,
            q_start: Vector6::repeat(0.8),
            coords: Coords::Paper,
            report_sigma_min: false,
        }
    }
}

/// Task parameters (docs/interface.md `task.*`): the goal and timing; the start is
/// the forward kinematics at `plan.q_start` with the measured base.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskParams {
    /// `task.r_goal` (m), default `[0.85, 0.48, 0.38]`.
    pub r_goal: Vector3<f64>,
    /// `task.quat_goal` (w, x, y, z), default `[0.22, -0.67, 0.71, 0.00]`
    /// (normalized when the trajectory is built).
    pub quat_goal: Quaternion<f64>,
    /// `task.t0` (0 s).
    pub t0: f64,
    /// `task.T` (10 s).
    pub duration: f64,
    /// `task.accel_frac` (0.2).
    pub accel_frac: f64,
}

impl Default for TaskParams {
    fn default() -> Self {
        Self {
            r_goal: Vector3::new(0.85, 0.48, 0.38),
            quat_goal: Quaternion::new(0.22, -0.67, 0.71, 0.0),
            t0: 0.0,
            duration: 10.0,
            accel_frac: 0.2,
        }
    }
}

/// What the planner outputs at one time (docs/interface.md controller outputs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlannerOutput {
    /// Planned joint angles `[phi1, theta1, ...]` (rad), `theta >= 0` (module doc).
    pub q_d: Vector6<f64>,
    /// Planned joint rates (rad/s), eq. 61.
    pub qd_d: Vector6<f64>,
    /// Planned joint accelerations (rad/s^2), forward difference (module doc).
    pub qdd_d: Vector6<f64>,
    /// Planned bending coordinates `x_d` (rad): the planner's state under
    /// [`Coords::Bending`], `x(q_d)` under [`Coords::Paper`].
    pub x_d: Vector6<f64>,
    /// Planned bending-coordinate rates (rad/s): the DLS solution under
    /// [`Coords::Bending`], `(dx/dq) qd_d` under [`Coords::Paper`].
    pub xd_d: Vector6<f64>,
    /// Planned bending-coordinate accelerations (rad/s^2): the forward
    /// difference of `xd_d` under [`Coords::Bending`],
    /// `(dx/dq) qdd_d + d^2x/dq^2 [qd_d, qd_d]` under [`Coords::Paper`].
    pub xdd_d: Vector6<f64>,
    /// Pose error `[p - p_d; sigma]` (m, MRP).
    pub e_pose: Vector6<f64>,
    /// Desired end-effector pose at `t` (quaternion with `w >= 0`).
    pub ee_d: Pose,
    /// Desired end-effector twist `[v_d; w_d]` at `t` (m/s, rad/s, inertial).
    pub ee_d_twist: Vector6<f64>,
    /// The planner model's end-effector pose at `t`.
    pub ee_model: Pose,
    /// `||p - p_d||` (m).
    pub err_pos: f64,
    /// Attitude error angle `4 atan ||sigma||` (rad).
    pub err_att: f64,
    /// Smallest singular value of `J = J_e J_g,q` (`J_e J_g,x` under
    /// [`Coords::Bending`]); NaN where not computed (every singular value
    /// above `plan.eps`, see [`PlannerParams::report_sigma_min`]).
    pub sigma_min: f64,
}

/// A planner parameter an error names ([`PlannerError::Param`]): a field of
/// [`PlannerParams`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlannerParam {
    /// [`PlannerParams::lambda_max`].
    LambdaMax,
    /// [`PlannerParams::eps`].
    Eps,
    /// [`PlannerParams::h_max`].
    HMax,
    /// [`PlannerParams::q_start`].
    QStart,
}

impl PlannerParam {
    /// The field's name in [`PlannerParams`] (`lambda_max`).
    pub fn field(self) -> &'static str {
        match self {
            Self::LambdaMax => "lambda_max",
            Self::Eps => "eps",
            Self::HMax => "h_max",
            Self::QStart => "q_start",
        }
    }
}

/// Why the planner has no answer.
#[derive(Clone, Debug, PartialEq)]
pub enum PlannerError {
    /// A robot parameter, a gain or another parameter is invalid.
    Setup(SetupError),
    /// A planner parameter outside its range: (parameter, value).
    Param(PlannerParam, f64),
    /// A communication step that needs more than [`MAX_INTERNAL_STEPS`]
    /// internal steps of `h_max`: the number needed.
    Steps(f64),
    /// The task cannot be built.
    Trajectory(TrajectoryError),
    /// `outputs_at`/`advance` before `init`.
    NotInitialized,
    /// The base inertia block `H0` is not positive definite (non-finite state).
    Singular,
    /// A result is NaN or infinite.
    NonFinite,
    /// A serialized state of the wrong length or with non-finite entries.
    BadState,
}

impl fmt::Display for PlannerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.named(PlannerParam::field).fmt(f)
    }
}

impl std::error::Error for PlannerError {}

impl PlannerError {
    /// The message with each planner parameter called by `name` (an
    /// interface names it by its own variable); [`fmt::Display`] calls it
    /// by its field.
    pub fn named(&self, name: fn(PlannerParam) -> &'static str) -> impl fmt::Display + '_ {
        NamedPlanner(self, name)
    }
}

/// A [`PlannerError`]'s message with the parameters called by the names given.
struct NamedPlanner<'a>(&'a PlannerError, fn(PlannerParam) -> &'static str);

impl fmt::Display for NamedPlanner<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = self.1;
        match self.0 {
            PlannerError::Setup(e) => e.write("planner", f),
            PlannerError::Param(p, v) => write!(
                f,
                "planner parameter {} = {} is out of range",
                name(*p),
                Num(*v)
            ),
            PlannerError::Steps(n) => write!(
                f,
                "planner parameter {} (internal steps per communication step) = {} is out of range",
                name(PlannerParam::HMax),
                Num(*n)
            ),
            PlannerError::Trajectory(e) => write!(f, "planner task: {e}"),
            PlannerError::NotInitialized => {
                write!(f, "the planner was used before its initialization")
            }
            PlannerError::Singular => write!(
                f,
                "the base inertia matrix H0 of the planner's model is not positive definite (the measured state is not finite or not physical)"
            ),
            PlannerError::NonFinite => write!(f, "the planner's result is NaN or infinite"),
            PlannerError::BadState => {
                write!(f, "the planner state has the wrong length or is not finite")
            }
        }
    }
}

impl From<SetupError> for PlannerError {
    fn from(e: SetupError) -> Self {
        Self::Setup(e)
    }
}
impl From<super::laws::LawError> for PlannerError {
    fn from(e: super::laws::LawError) -> Self {
        Self::Setup(SetupError::Law(e))
    }
}
impl From<crate::model::params::ParamError> for PlannerError {
    fn from(e: crate::model::params::ParamError) -> Self {
        Self::Setup(SetupError::Model(e))
    }
}
impl From<TrajectoryError> for PlannerError {
    fn from(e: TrajectoryError) -> Self {
        Self::Trajectory(e)
    }
}

/// DLS damping of eq. 62: `lambda = (lambda_max/2)(1 + cos(pi sigma/eps))` for
/// `0 <= sigma < eps`, else 0 (also 0 for `eps <= 0`).
#[inline]
pub fn dls_damping(sigma: f64, lambda_max: f64, eps: f64) -> f64 {
    if eps > 0.0 && sigma < eps {
        0.5 * lambda_max * (1.0 + (PI * sigma.max(0.0) / eps).cos())
    } else {
        0.0
    }
}

/// The DLS gain of one singular value, `sigma / (sigma^2 + lambda(sigma)^2)`
/// (eq. 61, the damping squared); 0 at `sigma = 0`.
#[inline]
pub fn dls_gain(sigma: f64, lambda_max: f64, eps: f64) -> f64 {
    let l = dls_damping(sigma, lambda_max, eps);
    let d = sigma * sigma + l * l;
    if d > 0.0 {
        sigma / d
    } else {
        0.0
    }
}

/// `sup_sigma dls_gain(sigma)` over `sigma > 0` (numerically, 2000 samples
/// of `[0, eps]` plus the undamped value `1/eps` at the threshold): the bound
/// `||DLS(J) y|| <= dls_gain_bound ||y||`. Infinite when `eps <= 0` or
/// `lambda_max <= 0` (no damping, unbounded gain near `sigma = 0`).
pub fn dls_gain_bound(lambda_max: f64, eps: f64) -> f64 {
    if !(eps > 0.0 && lambda_max > 0.0) {
        return f64::INFINITY;
    }
    let mut best = 1.0 / eps;
    for i in 1..=2000 {
        let s = eps * i as f64 / 2000.0;
        best = best.max(dls_gain(s, lambda_max, eps));
    }
    best
}

/// Most iterations of the SVD (nalgebra's `SVD::new` does not stop on a
/// non-finite matrix); 6x6 Jacobians converge in a few dozen.
const SVD_MAX_ITERATIONS: usize = 1000;

/// `DLS(J) y` (eq. 61) and the smallest singular value of `J`. A non-finite
/// `J` or `y`, or an SVD that does not converge, gives NaN (the caller reports
/// a non-finite result).
pub fn dls_solve(j: &Matrix6, y: &Vector6<f64>, lambda_max: f64, eps: f64) -> (Vector6<f64>, f64) {
    let nan = (Vector6::repeat(f64::NAN), f64::NAN);
    if j.iter().chain(y.iter()).any(|v| !v.is_finite()) {
        return nan;
    }
    let Some(svd) = SVD::try_new(*j, true, true, f64::EPSILON, SVD_MAX_ITERATIONS) else {
        return nan;
    };
    let (Some(u), Some(vt)) = (svd.u, svd.v_t) else {
        return nan;
    };
    let mut out = Vector6::zeros();
    let mut smin = f64::INFINITY;
    for i in 0..6 {
        let s = svd.singular_values[i];
        smin = smin.min(s);
        let g = dls_gain(s, lambda_max, eps);
        if g != 0.0 {
            let c = u.column(i).dot(y) * g;
            out += vt.row(i).transpose() * c;
        }
    }
    (out, smin)
}

/// Most sweeps of the symmetric eigensolver of [`dls_solve_eigen`] (as
/// [`SVD_MAX_ITERATIONS`]).
const EIGEN_MAX_ITERATIONS: usize = 1000;

/// Smallest `(sigma_i^2 + lambda_i^2) / ||J||^2` [`dls_solve_eigen`] accepts.
/// Its relative error is about `1e-16 ||J||^2 / (sigma^2 + lambda^2)`, so at
/// most about 1e-10 here (5e-12 at the defaults, `||J|| ~ 1`,
/// `min (sigma^2 + lambda^2) = 4.8e-5`); below (no damping near a singular
/// `J`, or a tiny `lambda_max`) the SVD is needed.
const EIGEN_MIN_DENOM: f64 = 1e-6;

/// `DLS(J) y` (eq. 61) and the smallest singular value of `J` without an SVD:
/// with `J^T J = V diag(s_i^2) V^T` (symmetric eigendecomposition, `sigma_i =
/// sqrt(max(s_i^2, 0))`), `DLS(J) y = V diag(1/(sigma_i^2 + lambda_i^2)) V^T
/// J^T y`, the same sum as [`dls_solve`] since `J^T u_i = sigma_i v_i`.
/// Squaring the condition number costs a relative error of about
/// `1e-16 ||J||^2 / min_i (sigma_i^2 + lambda_i^2)`: `None` where that
/// exceeds about 1e-10 (`EIGEN_MIN_DENOM`), for the caller to take the SVD.
/// The smallest singular value is `||J v_min||` (the eigenvector of the
/// smallest eigenvalue), accurate to about `1e-16 ||J||` like the SVD's
/// (`sqrt(s_min^2)` itself is off by up to `1e-8 ||J||` near 0), except
/// where the two smallest squared singular values lie within about
/// `1e-16 ||J||^2` of each other: then up to about `1e-8 ||J||`; 0 where
/// `J` has a zero column, as the SVD gives there. A
/// non-finite `J` or `y`, or an eigensolver that does not converge, gives
/// NaN.
pub fn dls_solve_eigen(
    j: &Matrix6,
    y: &Vector6<f64>,
    lambda_max: f64,
    eps: f64,
) -> Option<(Vector6<f64>, f64)> {
    if j.iter().chain(y.iter()).any(|v| !v.is_finite()) {
        return Some((Vector6::repeat(f64::NAN), f64::NAN));
    }
    dls_eigen_of(j, &j.tr_mul(j), y, lambda_max, eps)
}

/// [`dls_solve_eigen`] of finite `J`, `y` with `a = J^T J`.
fn dls_eigen_of(
    j: &Matrix6,
    a: &Matrix6,
    y: &Vector6<f64>,
    lambda_max: f64,
    eps: f64,
) -> Option<(Vector6<f64>, f64)> {
    let Some(eig) = SymmetricEigen::try_new(*a, f64::EPSILON, EIGEN_MAX_ITERATIONS) else {
        return Some((Vector6::repeat(f64::NAN), f64::NAN));
    };
    let (s2, v) = (&eig.eigenvalues, &eig.eigenvectors);
    let floor = EIGEN_MIN_DENOM * s2.amax();
    let mut c = v.tr_mul(&j.tr_mul(y));
    let mut imin = 0;
    for i in 0..6 {
        let s2i = s2[i].max(0.0);
        let l = dls_damping(s2i.sqrt(), lambda_max, eps);
        let d = s2i + l * l;
        if !(d > 0.0 && d >= floor) {
            return None;
        }
        c[i] /= d;
        if s2[i] < s2[imin] {
            imin = i;
        }
    }
    // an exactly zero column (a straight segment's phi): exactly singular
    let zero_column = j.column_iter().any(|c| c.iter().all(|&x| x == 0.0));
    let smin = if zero_column {
        0.0
    } else {
        (j * v.column(imin)).norm()
    };
    Some((v * c, smin))
}

/// `DLS(J) y` (eq. 61) without an SVD. When `J^T J - eps^2 (1 + 1e-9) I` has
/// a Cholesky factor, every singular value of `J` exceeds `eps`, so every
/// `lambda_i` is 0 (eq. 62) and `DLS(J) y = J^-1 y`, solved by LU with
/// partial pivoting (the smallest singular value not computed: `None`).
/// Otherwise [`dls_solve_eigen`], and [`dls_solve`] where that declines or
/// the LU solve fails. The SVD-based [`dls_solve`] stays the reference
/// ([`PlannerParams::report_sigma_min`], the tests).
pub fn dls_solve_fast(
    j: &Matrix6,
    y: &Vector6<f64>,
    lambda_max: f64,
    eps: f64,
) -> (Vector6<f64>, Option<f64>) {
    if j.iter().chain(y.iter()).all(|v| v.is_finite()) {
        let a = j.tr_mul(j);
        let margin = eps.max(0.0).powi(2) * (1.0 + 1e-9);
        if Cholesky::new(a - Matrix6::identity() * margin).is_some() {
            if let Some(x) = j.lu().solve(y).filter(|x| x.iter().all(|v| v.is_finite())) {
                return (x, None);
            }
        } else if let Some((x, s)) = dls_eigen_of(j, &a, y, lambda_max, eps) {
            return (x, Some(s));
        }
    }
    let (x, s) = dls_solve(j, y, lambda_max, eps);
    (x, Some(s))
}

/// The planner's integrated state.
#[derive(Clone, Copy, Debug, PartialEq)]
struct PlanState {
    /// The planned joint state in the planner's coordinates: `q_d`
    /// ([`Coords::Paper`]) or `x_d` ([`Coords::Bending`]).
    j: Vector6<f64>,
    /// [`Coords::Bending`] only (zeros otherwise): the `phi` of each segment
    /// for the `q_d` output, continued along the internal steps and held
    /// where the segment is straight ([`paper_from_bending`]).
    phi: [f64; SEGMENTS],
    r0: Vector3<f64>,
    quat0: UnitQuaternion<f64>,
}

/// Stored inputs of the task trajectory (to rebuild it from a saved state).
#[derive(Clone, Copy, Debug, PartialEq)]
struct TaskInputs {
    p0: Vector3<f64>,
    q0: Quaternion<f64>,
    pg: Vector3<f64>,
    qg: Quaternion<f64>,
    t0: f64,
    duration: f64,
    accel_frac: f64,
}

impl TaskInputs {
    fn build(&self) -> Result<TaskTrajectory, TrajectoryError> {
        TaskTrajectory::new(
            self.p0,
            &self.q0,
            self.pg,
            &self.qg,
            self.t0,
            self.duration,
            self.accel_frac,
        )
    }
}

/// One evaluation of eq. 61 at a planner state.
#[derive(Clone, Copy, Debug)]
struct Eval {
    /// The joint rates in the planner's coordinates (`qd_d` or `xd_d`).
    qd: Vector6<f64>,
    /// base twist `[v0; w0]` at zero momentum
    v0: Vector6<f64>,
    e: Vector6<f64>,
    model_pose: Pose,
    sample: TaskSample,
    sigma_min: f64,
}

/// The DLS system of eq. 61 at one state and time: the model's [`Kin`],
/// the task sample, the pose error `e`, `J = J_e J_g` and `rhs = law(e) -
/// xi = law(e) + J_e V_ed`.
struct System {
    kin: Kin,
    sample: TaskSample,
    e: Vector6<f64>,
    j: Matrix6,
    rhs: Vector6<f64>,
}

/// What eq. 61 needs of the planner's model at one state (no time, no pose
/// error): `J_x = dx/dq`, `J_g,q = J_g J_x`, `H0^-1 Hm` (base motion at zero
/// momentum), the model's end-effector pose and rotation matrix. Under
/// [`Coords::Bending`], `J_x = I` and `jg` is `J_g` itself (in `x`).
#[derive(Clone, Copy, Debug)]
struct Kin {
    jx: Matrix6,
    jg: Matrix6,
    h0_inv_hm: Matrix6,
    model_pose: Pose,
    model_r: Matrix3<f64>,
}

/// One memoized evaluation: state, time, pose fed back, result.
type MemoEntry = (PlanState, f64, Option<Pose>, Eval);

/// The joint-path planner (module doc). `Clone` snapshots it completely.
#[derive(Clone, Debug)]
pub struct Planner {
    params: PlannerParams,
    model: Model,
    data: Data,
    /// The chosen law as a vector field `e -> e_dot`; `None`: zero (DLS only).
    law: Option<Arc<dyn PlanningLaw>>,
    state: Option<(PlanState, TaskInputs, TaskTrajectory)>,
    /// The last two evaluations, keyed by (state, time, pose fed back): a
    /// communication step evaluates the same point in `outputs_at` and in
    /// `advance`, and the look-ahead point again at the next step. A pure
    /// memo: results are bit-identical with or without it.
    memo: [Option<MemoEntry>; 2],
    /// The model quantities of the last two states evaluated: the look-ahead
    /// state is the next point's state, and a point whose outputs are
    /// computed twice (a Jacobi master's read before the measured inputs are
    /// set, then the step's for the inputs) evaluates the point's state and
    /// its look-ahead state twice (a pure memo, like `memo`).
    kin_memo: [Option<(PlanState, Kin)>; 2],
}

impl Planner {
    /// Validates the parameters (every gain, whatever the method) and builds
    /// the planner's robot model.
    pub fn new(params: PlannerParams, model_params: Params) -> Result<Self, PlannerError> {
        let law = build_planning(params.method, &params.gains)?;
        if !(params.lambda_max.is_finite() && params.lambda_max >= 0.0) {
            return Err(PlannerError::Param(
                PlannerParam::LambdaMax,
                params.lambda_max,
            ));
        }
        if !(params.eps.is_finite() && params.eps >= 0.0) {
            return Err(PlannerError::Param(PlannerParam::Eps, params.eps));
        }
        if !(params.h_max.is_finite() && params.h_max > 0.0) {
            return Err(PlannerError::Param(PlannerParam::HMax, params.h_max));
        }
        if let Some(v) = params.q_start.iter().find(|v| !v.is_finite()) {
            return Err(PlannerError::Param(PlannerParam::QStart, *v));
        }
        let model = Model::new(model_params)?;
        let data = Data::new(&model);
        Ok(Self {
            params,
            model,
            data,
            law,
            state: None,
            memo: [None, None],
            kin_memo: [None, None],
        })
    }

    /// The parameters.
    pub fn params(&self) -> &PlannerParams {
        &self.params
    }

    /// The planner's robot model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// End-effector pose by forward kinematics at joint angles `q` (paper
    /// coordinates) with the base at `base` (its centre of mass and attitude).
    pub fn forward_pose(&mut self, base: &Pose, q: &Vector6<f64>) -> Pose {
        let cfg = Configuration::new(base.p, base.q, bending_from_paper(q));
        forward_kinematics(&self.model, &mut self.data, &cfg, &Vector12::zeros());
        let f = &self.data.frames[3];
        Pose::new(f.p, quat_from_rotation_matrix(&f.r))
    }

    /// Initializes from the measured base pose and joint angles: the task
    /// starts at the forward kinematics at `plan.q_start` with the measured
    /// base and moves to `task`'s goal; the planner's own model starts at the
    /// measured `q` and base pose (so a difference between `q` and
    /// `plan.q_start` is an initial pose error, Section 7.1).
    pub fn init(
        &mut self,
        base: &Pose,
        q_meas: &Vector6<f64>,
        task: &TaskParams,
    ) -> Result<(), PlannerError> {
        let q_start = self.params.q_start;
        let start = self.forward_pose(base, &q_start);
        let inputs = TaskInputs {
            p0: start.p,
            q0: start.q.into_inner(),
            pg: task.r_goal,
            qg: task.quat_goal,
            t0: task.t0,
            duration: task.duration,
            accel_frac: task.accel_frac,
        };
        self.init_with_task(base, q_meas, inputs)
    }

    /// Like [`Planner::init`] with an explicit task: from `start` to `goal`
    /// over `[t0, t0 + duration]` (goal = start gives a constant desired pose).
    #[allow(clippy::too_many_arguments)]
    pub fn init_with_poses(
        &mut self,
        base: &Pose,
        q_meas: &Vector6<f64>,
        start: &Pose,
        goal: &Pose,
        t0: f64,
        duration: f64,
        accel_frac: f64,
    ) -> Result<(), PlannerError> {
        let inputs = TaskInputs {
            p0: start.p,
            q0: start.q.into_inner(),
            pg: goal.p,
            qg: goal.q.into_inner(),
            t0,
            duration,
            accel_frac,
        };
        self.init_with_task(base, q_meas, inputs)
    }

    fn init_with_task(
        &mut self,
        base: &Pose,
        q_meas: &Vector6<f64>,
        inputs: TaskInputs,
    ) -> Result<(), PlannerError> {
        if q_meas.iter().chain(base.p.iter()).any(|v| !v.is_finite()) {
            return Err(PlannerError::NonFinite);
        }
        let traj = inputs.build()?;
        let st = match self.params.coords {
            Coords::Paper => PlanState {
                j: *q_meas,
                phi: [0.0; SEGMENTS],
                r0: base.p,
                quat0: base.q,
            },
            Coords::Bending => {
                let x = bending_from_paper(q_meas);
                let phi_meas = [q_meas[0], q_meas[2], q_meas[4]];
                PlanState {
                    j: x,
                    phi: Self::phi_of(&x, &phi_meas),
                    r0: base.p,
                    quat0: base.q,
                }
            }
        };
        self.state = Some((st, inputs, traj));
        self.memo = [None, None];
        self.kin_memo = [None, None];
        Ok(())
    }

    /// Whether [`Planner::init`] (or a state load) has run.
    pub fn is_initialized(&self) -> bool {
        self.state.is_some()
    }

    /// The task trajectory (after initialization).
    pub fn trajectory(&self) -> Option<&TaskTrajectory> {
        self.state.as_ref().map(|s| &s.2)
    }

    /// Planned joint angles (after initialization): under [`Coords::Paper`]
    /// the raw internal state (`theta` may be negative, module doc), under
    /// [`Coords::Bending`] `x_d` mapped by [`paper_from_bending`] (`theta >= 0`).
    pub fn q_d(&self) -> Option<Vector6<f64>> {
        self.state.as_ref().map(|s| match self.params.coords {
            Coords::Paper => s.0.j,
            Coords::Bending => paper_from_bending(&s.0.j, &Vector6::zeros(), &s.0.phi).0,
        })
    }

    /// Planned bending coordinates (after initialization): the internal state
    /// under [`Coords::Bending`], `x(q_d)` under [`Coords::Paper`].
    pub fn x_d(&self) -> Option<Vector6<f64>> {
        self.state.as_ref().map(|s| match self.params.coords {
            Coords::Paper => bending_from_paper(&s.0.j),
            Coords::Bending => s.0.j,
        })
    }

    /// The `phi` of each segment of `x`, continued from `prev` (held where
    /// the segment is straight).
    fn phi_of(x: &Vector6<f64>, prev: &[f64; SEGMENTS]) -> [f64; SEGMENTS] {
        let q = paper_from_bending(x, &Vector6::zeros(), prev).0;
        [q[0], q[2], q[4]]
    }

    /// The planner model's base pose (after initialization).
    pub fn base_pose(&self) -> Option<Pose> {
        self.state.as_ref().map(|s| Pose::new(s.0.r0, s.0.quat0))
    }

    /// Eq. 61 at state `st`, time `t`; `pose` replaces the model pose in the
    /// error when given (measured feedback).
    fn eval(
        &mut self,
        traj: &TaskTrajectory,
        st: &PlanState,
        t: f64,
        pose: Option<&Pose>,
    ) -> Result<Eval, PlannerError> {
        let key = (st, t.to_bits(), pose.copied());
        for (mst, mt, mpose, ev) in self.memo.iter().flatten() {
            if mst == key.0 && mt.to_bits() == key.1 && *mpose == key.2 {
                return Ok(*ev);
            }
        }
        let System {
            kin,
            sample,
            e,
            j,
            rhs,
        } = self.system(traj, st, t, pose)?;
        let Kin {
            jx,
            h0_inv_hm,
            model_pose,
            ..
        } = kin;
        let (lambda_max, eps) = (self.params.lambda_max, self.params.eps);
        let (qd, sigma_min) = if self.params.report_sigma_min {
            dls_solve(&j, &rhs, lambda_max, eps)
        } else {
            let (qd, s) = dls_solve_fast(&j, &rhs, lambda_max, eps);
            (qd, s.unwrap_or(f64::NAN))
        };
        // base twist at zero momentum (eq. 32 with P = L = 0)
        let v0 = -(h0_inv_hm * (jx * qd));
        if qd.iter().chain(v0.iter()).any(|v| !v.is_finite()) {
            return Err(PlannerError::NonFinite);
        }
        let ev = Eval {
            qd,
            v0,
            e,
            model_pose,
            sample,
            sigma_min,
        };
        self.memo[1] = self.memo[0].take();
        self.memo[0] = Some((*st, t, pose.copied(), ev));
        Ok(ev)
    }

    /// The DLS system of eq. 61 at state `st`, time `t`.
    fn system(
        &mut self,
        traj: &TaskTrajectory,
        st: &PlanState,
        t: f64,
        pose: Option<&Pose>,
    ) -> Result<System, PlannerError> {
        let kin = self.kin(st)?;
        let (p, q, r_e) = match pose {
            Some(ps) => (ps.p, ps.q, ps.q.to_rotation_matrix().into_inner()),
            None => (kin.model_pose.p, kin.model_pose.q, kin.model_r),
        };
        let sample = traj.sample(t);
        let e = pose_error(&Pose::new(p, q), &Pose::new(sample.p, sample.q));
        let sigma = Vector3::new(e[3], e[4], e[5]);
        let je = pose_error_jacobian(&sigma, &r_e);
        let j = je * kin.jg;
        let vd = Vector6::new(
            sample.v.x, sample.v.y, sample.v.z, sample.w.x, sample.w.y, sample.w.z,
        );
        // xi = -J_e V_ed (C = 0), rhs = law(e) - xi
        let rate = match &self.law {
            Some(law) => law.rate(&e),
            None => Vector6::zeros(),
        };
        Ok(System {
            kin,
            sample,
            e,
            j,
            rhs: rate + je * vd,
        })
    }

    /// The DLS system `(J, law(e) - xi)` (eq. 61) that [`Self::outputs_at`]
    /// solves first at time `t` (s) for the current state; `measured` as
    /// there. For checking a DLS against another (tests, benchmarks).
    pub fn dls_system(
        &mut self,
        t: f64,
        measured: &Pose,
    ) -> Result<(Matrix6, Vector6<f64>), PlannerError> {
        let (st, _, traj) = self.state.ok_or(PlannerError::NotInitialized)?;
        let fb = self.params.feedback == Feedback::Measured;
        let sys = self.system(&traj, &st, t, fb.then_some(measured))?;
        Ok((sys.j, sys.rhs))
    }

    /// [`Kin`] at `st`, memoized for the last state.
    fn kin(&mut self, st: &PlanState) -> Result<Kin, PlannerError> {
        for (mst, k) in self.kin_memo.iter().flatten() {
            if mst == st {
                return Ok(*k);
            }
        }
        let bending = self.params.coords == Coords::Bending;
        let x = if bending {
            st.j
        } else {
            bending_from_paper(&st.j)
        };
        let cfg = Configuration::new(st.r0, st.quat0, x);
        let mass = assemble_momentum_matrix(&self.model, &mut self.data, &cfg);
        let jx = if bending {
            Matrix6::identity()
        } else {
            paper_jacobian(&st.j)
        };
        let (h0, hm) = momentum_matrices(mass);
        let h0_inv_hm = Cholesky::new(h0).ok_or(PlannerError::Singular)?.solve(&hm);
        let jg_x = generalized_jacobian_from(&self.data.frames[3], &cfg.r0, &h0_inv_hm);
        // J_g in x as it is under Coords::Bending: not J_g,q (dx/dq)^-1,
        // which is singular where a segment is straight
        let jg = if bending { jg_x } else { jg_x * jx };
        let f = &self.data.frames[3];
        let k = Kin {
            jx,
            jg,
            h0_inv_hm,
            model_pose: Pose::new(f.p, quat_from_rotation_matrix(&f.r)),
            model_r: f.r,
        };
        self.kin_memo[1] = self.kin_memo[0].take();
        self.kin_memo[0] = Some((*st, k));
        Ok(k)
    }

    /// One explicit Euler step of length `dt` with rates `ev` (the `phi` of
    /// the `q_d` output continued under [`Coords::Bending`]).
    fn euler(&self, st: &PlanState, ev: &Eval, dt: f64) -> PlanState {
        let w0 = Vector3::new(ev.v0[3], ev.v0[4], ev.v0[5]);
        let v0 = Vector3::new(ev.v0[0], ev.v0[1], ev.v0[2]);
        let j = st.j + ev.qd * dt;
        let phi = match self.params.coords {
            Coords::Paper => st.phi,
            Coords::Bending => Self::phi_of(&j, &st.phi),
        };
        PlanState {
            j,
            phi,
            r0: st.r0 + v0 * dt,
            quat0: UnitQuaternion::from_scaled_axis(w0 * dt) * st.quat0,
        }
    }

    /// Measured pose moved by the model's motion from `from` to `to` (module doc).
    fn propagate(meas: &Pose, from: &Pose, to: &Pose) -> Pose {
        Pose::new(meas.p + (to.p - from.p), to.q * from.q.inverse() * meas.q)
    }

    /// The outputs at time `t` (s) for the current state; `measured` is the
    /// measured end-effector pose (used only with `plan.feedback = 1`). Does not
    /// advance the planner (only its scratch workspace changes).
    pub fn outputs_at(&mut self, t: f64, measured: &Pose) -> Result<PlannerOutput, PlannerError> {
        self.outputs_ahead(t, t + self.params.h_max, measured)
    }

    /// [`Self::outputs_at`] with the look-ahead point (one Euler step of
    /// `h_max` from the state at `t`) evaluated at the time `t_ahead` (s), `t +
    /// h_max` to rounding: a sampled-data caller passes its next sample
    /// instant, which the next call then evaluates at the same state and
    /// time (the memo's hit) when the advance between is one step of `h_max`.
    pub fn outputs_ahead(
        &mut self,
        t: f64,
        t_ahead: f64,
        measured: &Pose,
    ) -> Result<PlannerOutput, PlannerError> {
        let (st, _, traj) = self.state.ok_or(PlannerError::NotInitialized)?;
        let fb = self.params.feedback == Feedback::Measured;
        let ev = self.eval(&traj, &st, t, fb.then_some(measured))?;
        let dt = self.params.h_max;
        let st1 = self.euler(&st, &ev, dt);
        let meas1 = if fb {
            // model pose after the look-ahead step
            let m1 = self.kin(&st1)?.model_pose;
            Some(Self::propagate(measured, &ev.model_pose, &m1))
        } else {
            None
        };
        let ev1 = self.eval(&traj, &st1, t_ahead, meas1.as_ref())?;
        let qdd = (ev1.qd - ev.qd) / dt;
        let (q_out, qd_out, qdd_out, x_out, xd_out, xdd_out) = match self.params.coords {
            Coords::Paper => {
                let (q, qd) = (&st.j, &ev.qd);
                let jx = paper_jacobian(q);
                let (q_out, qd_out, qdd_out) = align_desired(q, qd, &qdd);
                let x = bending_from_paper(q);
                let xdd = jx * qdd + paper_accel_bias(q, qd);
                (q_out, qd_out, qdd_out, x, jx * qd, xdd)
            }
            Coords::Bending => {
                let (x, xd, xdd) = (&st.j, &ev.qd, &qdd);
                let (q, qd) = paper_from_bending(x, xd, &st.phi);
                let qdd_q = paper_accel_from_bending(x, xd, xdd, &qd);
                (q, qd, qdd_q, *x, *xd, *xdd)
            }
        };
        let s = &ev.sample;
        let sigma = Vector3::new(ev.e[3], ev.e[4], ev.e[5]);
        Ok(PlannerOutput {
            q_d: q_out,
            qd_d: qd_out,
            qdd_d: qdd_out,
            x_d: x_out,
            xd_d: xd_out,
            xdd_d: xdd_out,
            e_pose: ev.e,
            ee_d: Pose::new(s.p, positive_w(&s.q)),
            ee_d_twist: Vector6::new(s.v.x, s.v.y, s.v.z, s.w.x, s.w.y, s.w.z),
            ee_model: ev.model_pose,
            err_pos: Vector3::new(ev.e[0], ev.e[1], ev.e[2]).norm(),
            err_att: attitude_error_angle(&sigma),
            sigma_min: ev.sigma_min,
        })
    }

    /// Advances the planner from `t` over a communication step `h` (s) in
    /// `ceil(h/h_max - 1e-9)` equal explicit Euler steps; `measured` is the
    /// measured end-effector pose at `t` (used only with `plan.feedback = 1`).
    /// On error the state is unchanged.
    pub fn advance(&mut self, t: f64, h: f64, measured: &Pose) -> Result<(), PlannerError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(SetupError::Param("step size", h).into());
        }
        let (mut st, inputs, traj) = self.state.ok_or(PlannerError::NotInitialized)?;
        let fb = self.params.feedback == Feedback::Measured;
        let needed = (h / self.params.h_max - 1e-9).ceil().max(1.0);
        if needed.is_nan() || needed > MAX_INTERNAL_STEPS as f64 {
            return Err(PlannerError::Steps(needed));
        }
        let n = needed as u64;
        let dt = h / n as f64;
        let mut model0: Option<Pose> = None;
        for i in 0..n {
            let ti = t + i as f64 * dt;
            let ev = if fb {
                match model0 {
                    None => {
                        let ev = self.eval(&traj, &st, ti, Some(measured))?;
                        model0 = Some(ev.model_pose);
                        ev
                    }
                    Some(m0) => {
                        let mi = self.kin(&st)?.model_pose;
                        let pi = Self::propagate(measured, &m0, &mi);
                        self.eval(&traj, &st, ti, Some(&pi))?
                    }
                }
            } else {
                self.eval(&traj, &st, ti, None)?
            };
            st = self.euler(&st, &ev, dt);
        }
        self.state = Some((st, inputs, traj));
        Ok(())
    }

    /// Writes the state (module doc) into `out[..STATE_LEN]`.
    pub fn save_state(&self, out: &mut [f64]) -> Result<(), PlannerError> {
        if out.len() < STATE_LEN {
            return Err(PlannerError::BadState);
        }
        out[..STATE_LEN].fill(0.0);
        if let Some((st, ti, _)) = &self.state {
            out[0] = 1.0;
            out[1..7].copy_from_slice(st.j.as_slice());
            out[7..10].copy_from_slice(st.r0.as_slice());
            out[10..14].copy_from_slice(&to_wxyz(st.quat0.quaternion()));
            out[14..17].copy_from_slice(ti.p0.as_slice());
            out[17..21].copy_from_slice(&to_wxyz(&ti.q0));
            out[21..24].copy_from_slice(ti.pg.as_slice());
            out[24..28].copy_from_slice(&to_wxyz(&ti.qg));
            out[28] = ti.t0;
            out[29] = ti.duration;
            out[30] = ti.accel_frac;
            out[31] = self.params.coords as i32 as f64;
            out[32..35].copy_from_slice(&st.phi);
        }
        Ok(())
    }

    /// The state as a vector of [`STATE_LEN`] `f64`s.
    pub fn state_vec(&self) -> Vec<f64> {
        let mut v = vec![0.0; STATE_LEN];
        self.save_state(&mut v).expect("length is STATE_LEN");
        v
    }

    /// Restores a state written by [`Planner::save_state`] (parameters are
    /// not part of the state). On error the planner is unchanged.
    pub fn load_state(&mut self, s: &[f64]) -> Result<(), PlannerError> {
        if s.len() < STATE_LEN || s[..STATE_LEN].iter().any(|v| !v.is_finite()) {
            return Err(PlannerError::BadState);
        }
        if s[0] == 0.0 {
            self.state = None;
            self.memo = [None, None];
            self.kin_memo = [None, None];
            return Ok(());
        }
        let v3 = |k: usize| Vector3::new(s[k], s[k + 1], s[k + 2]);
        let qt = |k: usize| Quaternion::new(s[k], s[k + 1], s[k + 2], s[k + 3]);
        let q0 = qt(10);
        if (q0.norm() - 1.0).abs() > 1e-6 || s[31] != self.params.coords as i32 as f64 {
            return Err(PlannerError::BadState);
        }
        let st = PlanState {
            j: Vector6::from_column_slice(&s[1..7]),
            phi: [s[32], s[33], s[34]],
            r0: v3(7),
            quat0: UnitQuaternion::new_unchecked(q0),
        };
        let ti = TaskInputs {
            p0: v3(14),
            q0: qt(17),
            pg: v3(21),
            qg: qt(24),
            t0: s[28],
            duration: s[29],
            accel_frac: s[30],
        };
        let traj = ti.build()?;
        self.state = Some((st, ti, traj));
        self.memo = [None, None];
        self.kin_memo = [None, None];
        Ok(())
    }
}
