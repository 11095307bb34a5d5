//! The ODE of the free-floating robot, shared by the integrators
//! ([`super::integrate`], [`super::modal`]): the packed state, its
//! right-hand side, the joint input, the settings and the errors.
//!
//! State vector `y` (25): `[r0 (3), quat0 (w, x, y, z) (4), x (6), v0 (3), w0 (3), xdot (6)]`,
//! `r0_dot = v0`, `quat0_dot = (0, w0) (x) quat0 / 2` (w0 inertial), `x_dot = xdot`,
//! `nu_dot` from the forward dynamics (paper eqs. 46-51, [`acceleration`]).

use super::dynamics::{acceleration, acceleration_solved, dynamics_terms, DynamicsError};
use super::kinematics::Configuration;
use super::robot::{Data, Matrix12, Model, Vector12};
use nalgebra::{ArrayStorage, Quaternion, SVector, UnitQuaternion, Vector3, Vector6};
use std::fmt;

/// Length of the state vector.
pub const NY: usize = 25;
pub type StateVec = SVector<f64, NY>;

/// Position and velocity of the robot, packed as described in the module doc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State(pub StateVec);

impl State {
    pub fn new(cfg: &Configuration, nu: &Vector12) -> Self {
        let mut y = StateVec::zeros();
        y.fixed_rows_mut::<3>(0).copy_from(&cfg.r0);
        let q = cfg.q0.quaternion();
        y[3] = q.w;
        y[4] = q.i;
        y[5] = q.j;
        y[6] = q.k;
        y.fixed_rows_mut::<6>(7).copy_from(&cfg.x);
        y.fixed_rows_mut::<12>(13).copy_from(nu);
        State(y)
    }
    pub fn configuration(&self) -> Configuration {
        let y = &self.0;
        Configuration {
            r0: y.fixed_rows::<3>(0).into_owned(),
            q0: UnitQuaternion::from_quaternion(Quaternion::new(y[3], y[4], y[5], y[6])),
            x: y.fixed_rows::<6>(7).into_owned(),
        }
    }
    pub fn nu(&self) -> Vector12 {
        self.0.fixed_rows::<12>(13).into_owned()
    }
    pub fn is_finite(&self) -> bool {
        self.0.as_slice().iter().all(|v| v.is_finite())
    }
    /// Whether `self` and `other` have the same configuration and `nu` bit
    /// for bit (the quaternion as [`Self::configuration`] normalizes it):
    /// then every result computed at one holds for the other.
    pub fn same_point(&self, other: &State) -> bool {
        fn bits(s: &State) -> [u64; NY] {
            let q = s.configuration().q0.into_inner();
            let mut out = [0u64; NY];
            for (k, v) in out.iter_mut().zip(s.0.as_slice()) {
                *k = v.to_bits();
            }
            for (k, v) in [q.w, q.i, q.j, q.k].into_iter().enumerate() {
                out[3 + k] = v.to_bits();
            }
            out
        }
        bits(self) == bits(other)
    }
    /// Divides the base quaternion `y[3..7]` by its norm.
    pub(crate) fn normalize_quaternion(&mut self) {
        let n = (self.0[3] * self.0[3]
            + self.0[4] * self.0[4]
            + self.0[5] * self.0[5]
            + self.0[6] * self.0[6])
            .sqrt();
        for k in 3..7 {
            self.0[k] /= n;
        }
    }
}

/// Joint forces acting during integration, evaluated at every stage.
pub trait JointInput {
    /// `(tau_x, delta)` at time `t` and configuration `cfg`: joint forces
    /// conjugate to the bending coordinates (without the elastic force) and the
    /// joint-acceleration disturbance (see [`acceleration`]).
    fn at(&mut self, t: f64, cfg: &Configuration) -> (Vector6<f64>, Vector6<f64>);
}

impl<F: FnMut(f64, &Configuration) -> (Vector6<f64>, Vector6<f64>)> JointInput for F {
    fn at(&mut self, t: f64, cfg: &Configuration) -> (Vector6<f64>, Vector6<f64>) {
        self(t, cfg)
    }
}

/// Integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solver {
    /// Explicit Euler (MATLAB ode1, the paper's scheme).
    Euler,
    /// Classic fourth-order Runge-Kutta.
    Rk4,
    /// Dormand-Prince 5(4) with error control.
    Adaptive,
    /// Modal collocation with error control ([`super::modal`]).
    Modal,
}

/// Settings of [`super::integrate::integrate`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub solver: Solver,
    /// Largest internal step (s); fixed-step methods split a step into
    /// `ceil(h/h_max - 1e-9)` equal internal steps.
    pub h_max: f64,
    /// Relative and absolute tolerance of the adaptive method.
    pub tol: f64,
    /// Most internal steps one call may take.
    pub max_steps: u64,
    /// The conserved momentum `(P, L about the origin)` that the modal method
    /// projects the base velocity onto at each internal step and each call's
    /// start (`None`: the momentum at the call's start).
    pub momentum: Option<(Vector3<f64>, Vector3<f64>)>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            solver: Solver::Rk4,
            h_max: 1e-3,
            tol: 1e-8,
            max_steps: 1_000_000,
            momentum: None,
        }
    }
}

/// Why an integration call produced no result (the state is left unchanged).
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrationError {
    /// The state or its derivative became NaN or infinite at time `t`.
    NonFinite { t: f64 },
    /// The mass matrix could not be factorized at time `t`.
    Dynamics { t: f64, error: DynamicsError },
    /// The adaptive step size fell below what `t` can resolve.
    StepSizeCollapse { t: f64, h: f64 },
    /// More than `max_steps` internal steps would be needed.
    TooManySteps { needed: f64, max_steps: u64 },
    /// A step size that is not positive and finite.
    BadStep { h: f64 },
}

impl fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { t } => {
                write!(f, "the state became non-finite at t = {t} s (diverged)")
            }
            Self::Dynamics { t, error } => write!(f, "dynamics failed at t = {t} s: {error}"),
            Self::StepSizeCollapse { t, h } => {
                write!(f, "adaptive step size collapsed to {h:e} s at t = {t} s")
            }
            Self::TooManySteps { needed, max_steps } => {
                write!(
                    f,
                    "the step needs {needed} internal steps, more than the limit {max_steps}"
                )
            }
            Self::BadStep { h } => write!(f, "step size {h} is not positive and finite"),
        }
    }
}

impl std::error::Error for IntegrationError {}

/// Counters of one [`super::integrate::integrate`] call.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    pub steps: u64,
    pub rejected: u64,
    /// Full evaluations of the dynamics ([`derivative`] calls: `M` and `C nu`
    /// computed).
    pub evaluations: u64,
    /// Velocity passes alone (`C nu` at a configuration whose pass is held;
    /// about 0.3 of a full evaluation).
    pub partial: u64,
    /// Configuration passes alone (`M`; about 0.7 of a full evaluation).
    pub configurations: u64,
}

/// The workspace of a run of evaluations: the algorithms' [`Data`] and the
/// state whose dynamics terms `data.mass`, `data.bias` (and kinematics) it
/// holds, as [`dynamics_terms`] left them (`None`: unknown). The terms are
/// a function of the state alone, so an evaluation at that same state (a
/// stage that did not move, a step that starts where the last one was
/// evaluated) reuses them with the same result.
pub struct Workspace<'a> {
    pub data: &'a mut Data,
    pub terms_at: Option<State>,
}

impl<'a> Workspace<'a> {
    /// `data`, holding the terms of no known state.
    pub fn new(data: &'a mut Data) -> Self {
        Self {
            data,
            terms_at: None,
        }
    }
}

/// `dy/dt` at `(t, y)`: the dynamics terms `M`, `C nu` of `y` (reused when
/// `ws` holds them, else computed into it by [`dynamics_terms`]), then
/// `nu_dot` by [`acceleration`] under the joint input at `(t, y)`, the rest
/// by the kinematic relations of the module doc.
pub fn derivative(
    model: &Model,
    ws: &mut Workspace,
    t: f64,
    y: &State,
    input: &mut dyn JointInput,
) -> Result<StateVec, IntegrationError> {
    let cfg = y.configuration();
    let nu = y.nu();
    if !ws.terms_at.is_some_and(|at| at.same_point(y)) {
        dynamics_terms(model, ws.data, &cfg, &nu);
        ws.terms_at = Some(*y);
    }
    rate(model, &ws.data.mass, &ws.data.bias, t, &cfg, &nu, input)
}

/// `dy/dt` at `(t, cfg, nu)` from the terms `mass = M`, `bias = C nu` of
/// that state: `nu_dot` by [`acceleration`] under the joint input at
/// `(t, cfg)`, the rest by the kinematic relations of the module doc.
#[allow(clippy::too_many_arguments)]
fn rate(
    model: &Model,
    mass: &Matrix12,
    bias: &Vector12,
    t: f64,
    cfg: &Configuration,
    nu: &Vector12,
    input: &mut dyn JointInput,
) -> Result<StateVec, IntegrationError> {
    let (tau, delta) = input.at(t, cfg);
    let nud =
        acceleration(model, mass, bias, cfg, &tau, &delta).map_err(|e| dynamics_error(e, t))?;
    Ok(pack(cfg, nu, &nud))
}

/// The Cholesky factor `L` (`M = L L^T`) of a symmetric positive definite
/// 12x12 matrix, rows of `L` stored with the reciprocals of its diagonal:
/// a factorization and solves written out for the one size (the modal
/// integrator factors several interpolated mass matrices per step).
#[derive(Clone, Copy, Debug)]
pub struct Factor12 {
    /// `l[i][j]`, `j <= i` (the rest zero).
    l: [[f64; 12]; 12],
    /// `1 / l[i][i]`.
    inv_diag: [f64; 12],
}

impl Factor12 {
    /// No factor (all zero): a placeholder where a factorization failed.
    pub(crate) const NONE: Self = Self {
        l: [[0.0; 12]; 12],
        inv_diag: [0.0; 12],
    };

    /// The factor of `m` (its lower triangle read), by rows (Cholesky-
    /// Banachiewicz); `None` when a pivot is not positive (or not finite).
    pub fn new(m: &Matrix12) -> Option<Self> {
        let mut f = Self::NONE;
        f.factor(m).then_some(f)
    }

    /// [`Self::new`] into `self`: `false` (and `self` not a factor) when a
    /// pivot is not positive (or not finite).
    pub(crate) fn factor(&mut self, m: &Matrix12) -> bool {
        let (l, inv_diag) = (&mut self.l, &mut self.inv_diag);
        for i in 0..12 {
            for j in 0..=i {
                let mut s = m[(i, j)];
                for (a, b) in l[i][..j].iter().zip(&l[j][..j]) {
                    s -= a * b;
                }
                if i == j {
                    if !(s > 0.0 && s.is_finite()) {
                        return false;
                    }
                    let d = s.sqrt();
                    l[i][i] = d;
                    inv_diag[i] = 1.0 / d;
                } else {
                    l[i][j] = s * inv_diag[j];
                }
            }
        }
        true
    }

    /// The lower triangular `L = sum_k w_k L_k` of the factors `parts`
    /// into `self` (the factor of `L L^T`, a matrix between theirs):
    /// `false` when a diagonal entry is not positive (or not finite).
    pub(crate) fn blend(&mut self, parts: &[(&Factor12, f64)]) -> bool {
        for i in 0..12 {
            for j in 0..=i {
                self.l[i][j] = parts.iter().map(|(f, w)| f.l[i][j] * w).sum();
            }
            let d = self.l[i][i];
            if !(d > 0.0 && d.is_finite()) {
                return false;
            }
            self.inv_diag[i] = 1.0 / d;
        }
        true
    }

    /// `M^-1 b`: `L y = b` forward, then `L^T x = y` backward.
    pub fn solve(&self, b: &Vector12) -> Vector12 {
        let mut y = [0.0; 12];
        for i in 0..12 {
            let mut s = b[i];
            for (lk, yk) in self.l[i][..i].iter().zip(&y[..i]) {
                s -= lk * yk;
            }
            y[i] = s * self.inv_diag[i];
        }
        for i in (0..12).rev() {
            let xi = y[i] * self.inv_diag[i];
            y[i] = xi;
            for (yk, lk) in y[..i].iter_mut().zip(&self.l[i][..i]) {
                *yk -= lk * xi;
            }
        }
        Vector12::from_column_slice(&y)
    }
}

/// The slow terms of the dynamics: the mass matrix `M` (with its Cholesky
/// factor) and the velocity-product term `C nu`, of one state or
/// interpolated between states.
#[derive(Clone, Copy, Debug)]
pub struct SlowTerms {
    pub mass: Matrix12,
    pub chol: Factor12,
    pub bias: Vector12,
}

impl SlowTerms {
    /// None: zero terms, no factor (a placeholder to be set).
    pub(crate) const NONE: Self = Self {
        mass: Matrix12::from_array_storage(ArrayStorage([[0.0; 12]; 12])),
        chol: Factor12::NONE,
        bias: Vector12::from_array_storage(ArrayStorage([[0.0; 12]; 1])),
    };

    /// `mass`, factored, and `bias`; `None` when `mass` is not positive
    /// definite.
    pub fn new(mass: &Matrix12, bias: &Vector12) -> Option<Self> {
        let mut t = Self::NONE;
        t.set(mass, bias).then_some(t)
    }

    /// [`Self::new`] into `self`: `false` when `mass` is not positive
    /// definite.
    pub(crate) fn set(&mut self, mass: &Matrix12, bias: &Vector12) -> bool {
        self.mass = *mass;
        self.bias = *bias;
        self.chol.factor(mass)
    }
}

/// `dy/dt` at `(t, y)` with the slow terms `slow` given, not evaluated:
/// `M nu_dot = [0; tau(t, cfg) - K x] - C nu` with `M`, `C nu` from `slow`
/// and the joint input and the elastic force at `y` itself. No dynamics
/// evaluation: a solve with the factor of `slow`.
pub fn rate_with(
    model: &Model,
    slow: &SlowTerms,
    t: f64,
    y: &State,
    input: &mut dyn JointInput,
) -> Result<StateVec, IntegrationError> {
    rate_with_bias(model, &slow.chol, &slow.mass, &slow.bias, t, y, input)
}

/// [`rate_with`] from `M = mass` with its factor `chol` and `C nu = bias`.
pub(crate) fn rate_with_bias(
    model: &Model,
    chol: &Factor12,
    mass: &Matrix12,
    bias: &Vector12,
    t: f64,
    y: &State,
    input: &mut dyn JointInput,
) -> Result<StateVec, IntegrationError> {
    let cfg = y.configuration();
    let nu = y.nu();
    let (tau, delta) = input.at(t, &cfg);
    let nud = acceleration_solved(model, |r| chol.solve(r), mass, bias, &cfg, &tau, &delta)
        .map_err(|e| dynamics_error(e, t))?;
    Ok(pack(&cfg, &nu, &nud))
}

/// `dy/dt` at `(t, y)` as [`derivative`] gives it, with `M` factored by
/// [`Factor12`]: the dynamics terms of `y` (reused when `ws` holds them)
/// into `slow` (`M` factored, `C nu`) and, with their factor, `nu_dot` under
/// the joint input at `(t, y)`.
pub fn derivative_slow(
    model: &Model,
    ws: &mut Workspace,
    t: f64,
    y: &State,
    input: &mut dyn JointInput,
    slow: &mut SlowTerms,
) -> Result<StateVec, IntegrationError> {
    if !ws.terms_at.is_some_and(|at| at.same_point(y)) {
        dynamics_terms(model, ws.data, &y.configuration(), &y.nu());
        ws.terms_at = Some(*y);
    }
    if !slow.set(&ws.data.mass, &ws.data.bias) {
        return Err(IntegrationError::Dynamics {
            t,
            error: DynamicsError::SingularMass,
        });
    }
    rate_with(model, slow, t, y, input)
}

fn dynamics_error(error: DynamicsError, t: f64) -> IntegrationError {
    match error {
        DynamicsError::NonFinite => IntegrationError::NonFinite { t },
        error => IntegrationError::Dynamics { t, error },
    }
}

/// `dy/dt` from the state and the generalized acceleration `nud`.
fn pack(cfg: &Configuration, nu: &Vector12, nud: &Vector12) -> StateVec {
    let mut yd = StateVec::zeros();
    let v0 = nu.fixed_rows::<3>(0);
    let w0: Vector3<f64> = nu.fixed_rows::<3>(3).into_owned();
    yd.fixed_rows_mut::<3>(0).copy_from(&v0);
    let (qw, qv) = (cfg.q0.w, cfg.q0.imag());
    yd[3] = -0.5 * w0.dot(&qv);
    yd.fixed_rows_mut::<3>(4)
        .copy_from(&((w0 * qw + w0.cross(&qv)) * 0.5));
    yd.fixed_rows_mut::<6>(7).copy_from(&nu.fixed_rows::<6>(6));
    yd.fixed_rows_mut::<12>(13).copy_from(nud);
    yd
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factor12_solves_a_mass_matrix() {
        // a symmetric positive definite matrix with a wide spread of scales
        let mut a = Matrix12::zeros();
        for i in 0..12 {
            for j in 0..12 {
                a[(i, j)] = ((i * 7 + j * 3) % 5) as f64 * 0.1 + 0.05 * (i + j) as f64;
            }
        }
        let mut m = a * a.transpose();
        for i in 0..12 {
            m[(i, i)] += 10f64.powi(i as i32 % 4 - 1);
        }
        let f = Factor12::new(&m).unwrap();
        let b = Vector12::from_fn(|i, _| (i as f64 * 0.7).sin());
        let x = f.solve(&b);
        let r = m * x - b;
        assert!(r.norm() <= 1e-12 * b.norm(), "residual {:e}", r.norm());
        let mut bad = m;
        bad[(5, 5)] = -1.0;
        assert!(Factor12::new(&bad).is_none());
        bad[(5, 5)] = f64::NAN;
        assert!(Factor12::new(&bad).is_none());
    }
}
