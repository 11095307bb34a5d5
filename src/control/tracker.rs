//! Model-based sliding-mode tracking controllers (paper Section 6, eqs. 63-65,
//! 72; comparators of Section 7.2; docs/model.md sections 5 and 7;
//! docs/interface.md `ctrl.*`).
//!
//! # Joint-space model (paper coordinates)
//!
//! From the **measured** state (base pose and twist, `q`, `qdot`) the robot
//! model gives `A_x xdd + B_x = tau_x` in bending coordinates
//! ([`crate::model::reduced_dynamics`], stiffness `K x` and velocity terms in
//! `B_x`). With `x = x(q)`, `J_x = dx/dq`, `xdd = J_x qdd + b(q, qdot)`
//! ([`paper_accel_bias`]) and `tau_x = J_x^-T u`:
//!
//! ```text
//! A_q qdd + B_q = u,   A_q = J_x^T A_x J_x,   B_q = J_x^T (A_x b + B_x)     (eq. 55)
//! ```
//!
//! # Laws (elementwise, `sig(x)^a = |x|^a sign(x)`, `|e|_d = max(|e|, delta)`)
//!
//! `e = q - q_d`, `de = qdot - qdot_d`, and every law (a row of
//! [`TRACKING_LAWS`]) gives `u = B_q + A_q v`:
//!
//! | `ctrl.method` | surface `s` | `v` |
//! |---|---|---|
//! | 1 explicit-time (eqs. 63-65, 72) | `de + k1 sig(e)^(1-m)` | `qdd_d - k1 (1-m) |e|_d^-m de - k2 sig(s)^(1-m) - k sat(s/phi)` |
//! | 2 predefined-time | `de + Phi(e)` | `qdd_d - Phi'(e) de - Phi(s) - k sat(s/phi)` |
//! | 3 finite-time | `de + beta sig(e)^g` | `qdd_d - beta g |e|_d^(g-1) de - rho sig(s)^g - k sat(s/phi)` |
//! | 4 conventional | `de + lambda e` | `qdd_d - lambda de - k sat(s/phi)` |
//!
//! `k1 = e_sc^m/(m T_c)`, `k2 = s_c^m/(m T_c)`,
//! `Phi(x) = exp(|x|^p) sig(x)^(1-p)/(p T_c)`; the robust term sits inside the
//! bracket, so `k` is an acceleration (rad/s^2, `k > |D|`). The conventional
//! law has no reaching term besides `k sat(s/phi)` (linear gain `k/phi` inside
//! the boundary layer): with `k = 0` it holds `s` constant and does not converge.
//! `ctrl.method = 0` (off) commands `u = 0` (no torque at all, not even the
//! stiffness compensation) and reports `s = 0`.
//!
//! The `|e|^-m` factor (and `|e|^(g-1)`, and `Phi'`) is singular at `e = 0`
//! while `de != 0`; it is evaluated at `|e|_d = max(|e|, delta)` (continuous,
//! bounded by `k1 (1-m) delta^-m`, [`crate::control::laws::floor_abs`]).
//!
//! # Corrections for the sampled loop (docs/model.md section 7)
//!
//! * `ctrl.zoh_comp`: the torque is held over the next communication step
//!   while the spring force `K theta` keeps changing. Two things follow, and
//!   the correction mends both, given the previous sample ([`Previous`]:
//!   `q_{k-1}` and the step `h` since):
//!   1. The mid-step spring force is predicted: `K (h/2) thetadot_bar` is
//!      added to each bending torque `u_theta` (`K = E I_xx / l`), with
//!      `qdot_bar = (q_k - q_{k-1})/h` (`phi` differences wrapped) the
//!      **mean** rate over the previous step, i.e. `K (theta_k - theta_{k-1})/2`.
//!   2. The law's rate error uses the same mean rate,
//!      `de = qdot_bar - (qdot_d - (h/2) qddot_d)` (both at `t_k - h/2`;
//!      in bending coordinates `xdot_bar = (x_k - x_{k-1})/h`).
//!
//!   Why the mean and not the sampled rate: a held step makes a stiff mode
//!   ripple inside the step, and its sampled velocity is biased. For one mode
//!   `A thetaddot + K theta = u`, `omega^2 = K/A`, a motion at constant mean
//!   rate `c` under a held torque has sampled rate
//!   `c (omega h/2)/tan(omega h/2)` (0.79 c for theta3, whose mode at about
//!   1560 rad/s has `omega h` near pi/2 at 1 ms), which the law takes for a
//!   rate error. With the prediction of item 1, the held-step map of that
//!   mode is, exactly and for every `omega h < pi`,
//!   `d_{k+1} = ((1 - cos)/2) d_k + (sin/omega) thetadot_k`,
//!   `thetadot_{k+1} = (omega sin/2) d_k + cos thetadot_k` (`d_k = theta_k - theta_{k-1}`,
//!   `cos = cos(omega h)`): eigenvalues 1 (constant rate, kept without any
//!   feedback) and `(cos(omega h) - 1)/2` (the ripple, damped). The first
//!   sample has no predecessor: the sampled rate and the first step `h` are
//!   used; so are they when the measured angles equal the previous sample's
//!   (inputs not updated since the step, as when a master reads the outputs
//!   before setting new inputs).
//!   Tests: error norm at 2.5 s with an accurate plant (see `tests/tracker.rs`).
//! * `phi` torque pre-compensation (`phi_comp`, default true): the plant maps
//!   `u_phi` to bending coordinates with `theta/(theta^2 + theta_reg^2)`
//!   instead of the exact `1/theta`. The tracker sends
//!   `u_phi (theta_c^2 + theta_reg^2)/theta_c^2`, `theta_c = max(theta, 10 theta_reg)`,
//!   which makes the applied force exact for `theta >= 10 theta_reg` and keeps
//!   the factor continuous and at most 1.01 below (where the `phi` force is
//!   attenuated as the plant intends). `theta_reg` must equal the plant's.
//! * `ctrl.u_max > 0`: elementwise clamp of the final command to `[-u_max, u_max]`.
//!
//! # Representation of `q_d`
//!
//! `(phi, theta)` and `(phi + pi, -theta)` are the same arm shape. The
//! measured `theta` is nonnegative; a desired segment with `theta_d < 0` is
//! flipped to `(phi_d + pi, -theta_d)` (rates: `thetadot_d`, `thetaddot_d`
//! negated), and `phi` errors are wrapped to `(-pi, pi]`, so the error does not
//! depend on how either side unwrapped its angles. Through a straight segment
//! the `phi` error may jump; there the `phi` direction carries no inertia and
//! its force is scaled by `theta` in the plant.
//!
//! # Near straight (an addition to the paper)
//!
//! `(phi, theta)` is singular at `theta = 0`: a segment passing close to
//! straight has a measured `phidot ~ (lateral speed)/theta` that the joint-space
//! law tries to remove with bounded accelerations, so the arm is driven around
//! the straight pose ever faster (centripetal term `theta phidot^2` in `b`);
//! in the 1 ms loop this diverged within 20 ms on the Table 2 path, whose third
//! segment passes through straight at about 7.37 s. So each segment's command
//! is formed as a bending-coordinate acceleration
//! `xdd_i = w_i (J_x v_q + b)_i + (1 - w_i) v_x,i`, where `v_q` is the paper's
//! law above, `v_x` the **same** law applied elementwise to the bending
//! coordinates (`e_x = x(q) - x(q_d)`, `de_x = xdot - xdot_d`,
//! `xdd_d = J_x(q_d) qdd_d + b(q_d, qdot_d)`), and
//! `w_i = straight_weight(min(theta_i, theta_d,i), theta_lo, theta_hi)`;
//! then `u = J_x^T (A_x xdd + B_x)`. With every `w_i = 1` (all segments bent
//! more than `theta_hi = 0.03 rad`) this is exactly `u = B_q + A_q v_q`.
//! The reported `s` is blended the same way.
//!
//! # Tracking in bending coordinates (`coords`, [`Coords::Bending`])
//!
//! The same law acts elementwise on the bending coordinates of every
//! segment, bent or not (every `w_i = 0` above, but with the desired state
//! given in `x`: [`Tracker::evaluate_x`], or mapped from `q_d` by
//! [`Tracker::evaluate`]):
//!
//! ```text
//! x = x(q),  e = x - x_d,  de = J_x qdot - xd_d,  v = xdd_d - terms(e, de) - k sat(s/phi)
//! f_x = A_x v + B_x                      (a force conjugate to x)
//! u   = J_x^T f_x,  J_x = dx/dq           (exact: u_theta = c f_a + s f_b, u_phi = theta (-s f_a + c f_b))
//! ```
//!
//! (`c, s = cos phi, sin phi`, `phi` the measured one.) With `input =
//! Bending` (`tau.coords = bending` in both FMUs) `u = f_x` itself, which the
//! plant applies as it is: nothing is lost at a straight segment, and the
//! `phi_comp` factor below does not apply. With `input = Paper` `u` is what the
//! plant takes as `tau`, conjugate to `q`; the plant maps it back with
//! [`crate::model::coords::force_to_bending`]:
//! `f_applied = u_theta (c, s) + u_phi theta/(theta^2 + theta_reg^2) (-s, c)`,
//! i.e. the radial part `f_r = c f_a + s f_b` of `f_x` exactly and its
//! tangential part `f_t = -s f_a + c f_b` times
//! `g(theta) = theta^2/(theta^2 + theta_reg^2)`, times the `phi_comp` factor
//! `(theta_c^2 + theta_reg^2)/theta_c^2`: exact for `theta >= 10 theta_reg`
//! (1e-2 rad at the default `theta_reg` = 1e-3), `0.505 f_t` at
//! `theta = theta_reg`, nothing at `theta = 0` (`u_phi = theta f_t = 0`
//! there: a force across the bending plane of a straight segment cannot pass
//! through `tau` in `(phi, theta)`). Measured in closed loop by
//! `cargo run --release --example bending_tracker`.
//!
//! With `zoh_comp` the rates are the means over the previous step,
//! `de = (x_k - x_{k-1})/h - (xd_d - (h/2) xdd_d)`, and the predicted
//! mid-step spring force `K (h/2) xdot_bar` is added to `f_x` (the spring
//! force conjugate to `x` is `K x`, every entry). The reported `e`, `de`,
//! `s` are then in `x`.
//!
//! The evaluation allocates nothing (the model's preallocated [`Data`]).

use super::laws::registry::{
    build_tracking, Gains, TrackGain, TrackLaw, TrackingLaw, DEFAULT_TRACKING, TRACKING_LAWS,
};
use super::laws::sat;
use super::{Coords, SetupError};
use crate::fmtnum::Num;
use crate::model::coords::{align_desired, bending_from_paper, paper_accel_bias, paper_jacobian};
use crate::model::simulation::Simulation;
use crate::model::{
    reduced_dynamics, Configuration, Data, Matrix12, Matrix6, Model, Params, Vector12,
};
use nalgebra::{UnitQuaternion, Vector3, Vector6};
use std::f64::consts::PI;
use std::fmt;
use std::sync::Arc;

/// Tracking law (`ctrl.method`): a row of the registry's
/// [`TRACKING_LAWS`] ([`super::laws::registry::tracking_law`] finds one by its
/// [`super::laws::registry::TrackKind`]).
pub type TrackMethod = &'static TrackLaw;

/// Tracker parameters (docs/interface.md names and defaults in the field docs).
#[derive(Clone, Debug, PartialEq)]
pub struct TrackerParams {
    /// `ctrl.method` (default explicit-time).
    pub method: TrackMethod,
    /// `ctrl.zoh_comp` (true): the held-step correction (module doc).
    pub zoh_comp: bool,
    /// The gains of every tracking law (keyed by [`TrackGain`];
    /// defaults and ranges in [`TRACKING_LAWS`]), each validated whatever
    /// the method.
    pub gains: Gains<TrackGain>,
    /// `ctrl.k` (45 rad/s^2): robust gain (0 = no robust term).
    pub k: f64,
    /// `ctrl.phi` (0.05 rad/s): boundary layer.
    pub phi: f64,
    /// `ctrl.delta` (1e-6 rad): floor of `|e|` in the singular factors.
    pub delta: f64,
    /// `ctrl.u_max` (0 = no saturation, N m).
    pub u_max: f64,
    /// `theta_reg` (1e-3 rad): the plant's regularization of the `phi` force.
    pub theta_reg: f64,
    /// Pre-compensate the plant's `phi`-force regularization (true; module doc).
    pub phi_comp: bool,
    /// Below this bending angle (rad, default 0.01) a segment is tracked in
    /// bending coordinates (module doc, "Near straight").
    pub theta_lo: f64,
    /// Above this bending angle (rad, default 0.03) a segment is tracked by the
    /// paper's `(phi, theta)` law; blended in between.
    pub theta_hi: f64,
    /// `ctrl.coords` (default [`Coords::Paper`]): the coordinates the law
    /// acts in (module doc, "Tracking in bending coordinates").
    pub coords: Coords,
    /// `tau.coords` (default [`Coords::Paper`]): the coordinates the command
    /// `u` is conjugate to, as the plant takes it; [`Coords::Bending`] needs
    /// `coords = Bending` (module doc).
    pub input: Coords,
}

impl Default for TrackerParams {
    fn default() -> Self {
        Self {
            method: DEFAULT_TRACKING,
            zoh_comp: true,
            gains: Gains::defaults(TRACKING_LAWS),
            k: 45.0,
            phi: 0.05,
            delta: 1e-6,
            u_max: 0.0,
            theta_reg: 1e-3,
            phi_comp: true,
            theta_lo: 0.01,
            theta_hi: 0.03,
            coords: Coords::Paper,
            input: Coords::Paper,
        }
    }
}

/// Measured base state (inertial frame): centre of mass (m), attitude (body
/// to inertial), CoM velocity (m/s), angular velocity (rad/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BaseState {
    pub r: Vector3<f64>,
    pub q: UnitQuaternion<f64>,
    pub v: Vector3<f64>,
    pub w: Vector3<f64>,
}

impl BaseState {
    /// At rest at the origin with identity attitude.
    pub fn rest() -> Self {
        Self {
            r: Vector3::zeros(),
            q: UnitQuaternion::identity(),
            v: Vector3::zeros(),
            w: Vector3::zeros(),
        }
    }

    /// The base state of a stepped robot now (what the plant measures).
    pub fn of(sim: &Simulation) -> Self {
        let cfg = sim.configuration();
        let nu = sim.nu();
        Self {
            r: cfg.r0,
            q: cfg.q0,
            v: nu.fixed_rows::<3>(0).into_owned(),
            w: nu.fixed_rows::<3>(3).into_owned(),
        }
    }
}

/// The previous communication step, for `ctrl.zoh_comp` (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Previous {
    /// Measured joint angles at the previous point (rad); `None` at the first.
    pub q: Option<Vector6<f64>>,
    /// Step from the previous point to this one (s); at the first point the
    /// step expected (the torque is read before the step is known).
    pub h: f64,
}

impl Previous {
    /// The first point: no predecessor, step `h` expected.
    pub fn first(h: f64) -> Self {
        Self { q: None, h }
    }
    /// After a step `h` from a point where the measured angles were `q`.
    pub fn after(q: Vector6<f64>, h: f64) -> Self {
        Self { q: Some(q), h }
    }
}

/// Everything one tracker evaluation computes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackerOutput {
    /// Joint force command (N m), conjugate to `q`, or to `x` under
    /// [`TrackerParams::input`] = [`Coords::Bending`] (as are `u_ff` and `feedback`).
    pub u: Vector6<f64>,
    /// Sliding variable (rad/s).
    pub s: Vector6<f64>,
    /// Joint error `q - q_d` (rad, `phi` wrapped, module doc); under
    /// [`Coords::Bending`] `x - x_d`.
    pub e: Vector6<f64>,
    /// Joint-rate error (rad/s), of `x` under [`Coords::Bending`].
    pub de: Vector6<f64>,
    /// Model feed-forward `B_q + A_q qdd_d` (N m).
    pub u_ff: Vector6<f64>,
    /// Feedback part `A_q (v - qdd_d)` (N m), before the sampled-loop
    /// corrections and saturation.
    pub feedback: Vector6<f64>,
}

/// A tracker parameter an error names ([`TrackerError::Param`],
/// [`TrackerError::InputNeedsBending`]): a field of [`TrackerParams`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackerParam {
    /// [`TrackerParams::k`].
    K,
    /// [`TrackerParams::phi`].
    Phi,
    /// [`TrackerParams::u_max`].
    UMax,
    /// [`TrackerParams::theta_reg`].
    ThetaReg,
    /// [`TrackerParams::theta_lo`].
    ThetaLo,
    /// [`TrackerParams::theta_hi`].
    ThetaHi,
    /// [`TrackerParams::coords`].
    Coords,
    /// [`TrackerParams::input`].
    Input,
}

impl TrackerParam {
    /// The field's name in [`TrackerParams`] (`u_max`).
    pub fn field(self) -> &'static str {
        match self {
            Self::K => "k",
            Self::Phi => "phi",
            Self::UMax => "u_max",
            Self::ThetaReg => "theta_reg",
            Self::ThetaLo => "theta_lo",
            Self::ThetaHi => "theta_hi",
            Self::Coords => "coords",
            Self::Input => "input",
        }
    }
}

/// Why the tracker has no answer.
#[derive(Clone, Debug, PartialEq)]
pub enum TrackerError {
    /// A robot parameter, a gain or another parameter is invalid.
    Setup(SetupError),
    /// A tracker parameter outside its range: (parameter, value).
    Param(TrackerParam, f64),
    /// A command conjugate to the bending coordinates
    /// (`input = Bending`) from the paper's law (`coords = Paper`).
    InputNeedsBending,
    /// The measured state gives no dynamics (non-finite or singular mass matrix).
    Dynamics,
    /// The command is not finite.
    NonFinite,
}

impl fmt::Display for TrackerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.named(TrackerParam::field).fmt(f)
    }
}

impl std::error::Error for TrackerError {}

impl TrackerError {
    /// The message with each tracker parameter called by `name` (an
    /// interface names it by its own variable); [`fmt::Display`] calls it
    /// by its field.
    pub fn named(&self, name: fn(TrackerParam) -> &'static str) -> impl fmt::Display + '_ {
        NamedTracker(self, name)
    }
}

/// A [`TrackerError`]'s message with the parameters called by the names given.
struct NamedTracker<'a>(&'a TrackerError, fn(TrackerParam) -> &'static str);

impl fmt::Display for NamedTracker<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = self.1;
        match self.0 {
            TrackerError::Setup(e) => e.write("tracker", f),
            TrackerError::Param(p, v) => write!(
                f,
                "tracker parameter {} = {} is out of range",
                name(*p),
                Num(*v)
            ),
            TrackerError::InputNeedsBending => write!(
                f,
                "the tracker's parameters do not go together: {} = bending needs {} = bending (the paper law's \
                 force conjugate to q has no image in x where a segment is straight)",
                name(TrackerParam::Input),
                name(TrackerParam::Coords)
            ),
            TrackerError::Dynamics => write!(
                f,
                "the measured state gives the tracker no dynamics (its mass matrix is singular or not finite)"
            ),
            TrackerError::NonFinite => write!(f, "the tracker's command is NaN or infinite"),
        }
    }
}

impl From<SetupError> for TrackerError {
    fn from(e: SetupError) -> Self {
        Self::Setup(e)
    }
}
impl From<super::laws::LawError> for TrackerError {
    fn from(e: super::laws::LawError) -> Self {
        Self::Setup(SetupError::Law(e))
    }
}
impl From<crate::model::params::ParamError> for TrackerError {
    fn from(e: crate::model::params::ParamError) -> Self {
        Self::Setup(SetupError::Model(e))
    }
}

impl TrackerOutput {
    /// The law off (`ctrl.method = off`): no force at all.
    fn off(e: Vector6<f64>, de: Vector6<f64>) -> Self {
        Self {
            u: Vector6::zeros(),
            s: Vector6::zeros(),
            e,
            de,
            u_ff: Vector6::zeros(),
            feedback: Vector6::zeros(),
        }
    }
}

/// Pre-compensates the plant's `phi`-force regularization in a command
/// conjugate to `q` (module doc): each `u_phi` times
/// `(theta_c^2 + theta_reg^2)/theta_c^2`, `theta_c = max(|theta|, 10 theta_reg)`.
fn compensate_phi(u: &mut Vector6<f64>, q: &Vector6<f64>, theta_reg: f64) {
    for i in 0..3 {
        let tc = q[2 * i + 1].abs().max(10.0 * theta_reg);
        if tc > 0.0 {
            u[2 * i] *= (tc * tc + theta_reg * theta_reg) / (tc * tc);
        }
    }
}

/// The command as sent: clamped elementwise to `[-u_max, u_max]` when
/// `u_max > 0`; an error if not finite.
fn saturated(u: Vector6<f64>, u_max: f64) -> Result<Vector6<f64>, TrackerError> {
    let u = if u_max > 0.0 {
        u.map(|v| v.clamp(-u_max, u_max))
    } else {
        u
    };
    if u.iter().any(|v| !v.is_finite()) {
        return Err(TrackerError::NonFinite);
    }
    Ok(u)
}

/// Wraps an angle to `(-pi, pi]`.
#[inline]
fn wrap(a: f64) -> f64 {
    a - 2.0 * PI * ((a + PI) / (2.0 * PI)).ceil() + 2.0 * PI
}

/// Weight of the `(phi, theta)` law for a segment bent by `theta` (rad):
/// 0 below `lo`, 1 above `hi`, the C1 smoothstep `3 x^2 - 2 x^3` between.
#[inline]
pub fn straight_weight(theta: f64, lo: f64, hi: f64) -> f64 {
    if theta >= hi {
        1.0
    } else if theta <= lo {
        0.0
    } else {
        let x = (theta - lo) / (hi - lo);
        x * x * (3.0 - 2.0 * x)
    }
}

/// `(A_x, B_x, J_x, b)` at a measured state: the reduced model in bending
/// coordinates, `dx/dq` and `xdd - J_x qdd`. `data` is left holding `M` and
/// `C nu` at the state's `(cfg, nu)`, which `terms_at` records.
fn bending_model(
    model: &Model,
    data: &mut Data,
    terms_at: &mut Option<(Configuration, Vector12)>,
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
    base: &BaseState,
) -> Result<(Matrix6, Vector6<f64>, Matrix6, Vector6<f64>), TrackerError> {
    let jx = paper_jacobian(q);
    let cfg = Configuration::new(base.r, base.q, bending_from_paper(q));
    let mut nu = Vector12::zeros();
    nu.fixed_rows_mut::<3>(0).copy_from(&base.v);
    nu.fixed_rows_mut::<3>(3).copy_from(&base.w);
    nu.fixed_rows_mut::<6>(6).copy_from(&(jx * qd));
    let reduced = reduced_dynamics(model, data, &cfg, &nu);
    *terms_at = Some((cfg, nu));
    let (ax, bx) = reduced.map_err(|_| TrackerError::Dynamics)?;
    Ok((ax, bx, jx, paper_accel_bias(q, qd)))
}

/// The dynamics terms `M` (12x12) and `C nu` (12) a tracker evaluation
/// computed at the configuration `cfg` and velocity `nu` of its measured
/// state ([`Tracker::terms`]), for another computation at that same state.
#[derive(Clone, Copy, Debug)]
pub struct TermsAt<'a> {
    pub cfg: &'a Configuration,
    pub nu: &'a Vector12,
    pub mass: &'a Matrix12,
    pub bias: &'a Vector12,
}

/// The tracking controller (module doc).
#[derive(Clone, Debug)]
pub struct Tracker {
    params: TrackerParams,
    model: Model,
    data: Data,
    /// The chosen law; `None`: off (no torque).
    law: Option<Arc<dyn TrackingLaw>>,
    /// The `(cfg, nu)` whose `M` and `C nu` `data` holds (the last measured
    /// state evaluated); a pure memo.
    terms_at: Option<(Configuration, Vector12)>,
}

impl Tracker {
    /// Validates every gain (whatever the method) and builds the model.
    pub fn new(params: TrackerParams, model_params: Params) -> Result<Self, TrackerError> {
        let law = build_tracking(params.method, &params.gains, params.delta)?;
        if params.input == Coords::Bending && params.coords == Coords::Paper {
            return Err(TrackerError::InputNeedsBending);
        }
        for (param, v, ok) in [
            (TrackerParam::K, params.k, params.k >= 0.0),
            (TrackerParam::Phi, params.phi, params.phi > 0.0),
            (TrackerParam::UMax, params.u_max, params.u_max >= 0.0),
            (
                TrackerParam::ThetaReg,
                params.theta_reg,
                params.theta_reg >= 0.0,
            ),
            (
                TrackerParam::ThetaLo,
                params.theta_lo,
                params.theta_lo >= 0.0,
            ),
            (
                TrackerParam::ThetaHi,
                params.theta_hi,
                params.theta_hi > params.theta_lo,
            ),
        ] {
            if !(v.is_finite() && ok) {
                return Err(TrackerError::Param(param, v));
            }
        }
        let model = Model::new(model_params)?;
        let data = Data::new(&model);
        Ok(Self {
            params,
            model,
            data,
            law,
            terms_at: None,
        })
    }

    /// `M` and `C nu` at the last measured state the tracker evaluated
    /// (none before the first).
    pub fn terms(&self) -> Option<TermsAt<'_>> {
        self.terms_at.as_ref().map(|(cfg, nu)| TermsAt {
            cfg,
            nu,
            mass: &self.data.mass,
            bias: &self.data.bias,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &TrackerParams {
        &self.params
    }

    /// `(A_q, B_q)` of eq. 55 in paper coordinates at a measured state.
    pub fn joint_space_model(
        &mut self,
        q: &Vector6<f64>,
        qd: &Vector6<f64>,
        base: &BaseState,
    ) -> Result<(Matrix6, Vector6<f64>), TrackerError> {
        let (ax, bx, jx, b) =
            bending_model(&self.model, &mut self.data, &mut self.terms_at, q, qd, base)?;
        Ok((jx.transpose() * ax * jx, jx.transpose() * (ax * b + bx)))
    }

    /// The full evaluation at a measured state; `prev` is the previous
    /// communication step (for `zoh_comp`; ignored without it). Only the
    /// scratch workspace changes.
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(
        &mut self,
        q: &Vector6<f64>,
        qd: &Vector6<f64>,
        base: &BaseState,
        q_d: &Vector6<f64>,
        qd_d: &Vector6<f64>,
        qdd_d: &Vector6<f64>,
        prev: &Previous,
    ) -> Result<TrackerOutput, TrackerError> {
        if self.params.coords == Coords::Bending {
            let jxd = paper_jacobian(q_d);
            return self.evaluate_x(
                q,
                qd,
                base,
                &bending_from_paper(q_d),
                &(jxd * qd_d),
                &(jxd * qdd_d + paper_accel_bias(q_d, qd_d)),
                prev,
            );
        }
        let (q_d, qd_d, qdd_d) = align_desired(q_d, qd_d, qdd_d);
        let mut e = q - q_d;
        for i in 0..3 {
            e[2 * i] = wrap(e[2 * i]);
        }
        let h = prev.h;
        let zoh = self.params.zoh_comp && h > 0.0;
        // the law's rates: sampled, or with zoh_comp the means over the
        // previous step (module doc)
        // a previous sample equal to this one means the inputs were not
        // updated since the step (a Jacobi-type master reading the outputs
        // before setting new inputs): then the sampled rates, which belong
        // to those inputs, are used
        let q_prev = prev.q.filter(|qp| zoh && qp != q);
        let (qd_law, qd_d_law) = match &q_prev {
            Some(qp) => {
                let mut r = q - qp;
                for i in 0..3 {
                    r[2 * i] = wrap(r[2 * i]);
                }
                (r / h, qd_d - qdd_d * (0.5 * h))
            }
            None => (*qd, qd_d),
        };
        let de = qd_law - qd_d_law;
        let Some(law) = self.law.as_deref() else {
            return Ok(TrackerOutput::off(e, de));
        };
        let (ax, bx, jx, b) =
            bending_model(&self.model, &mut self.data, &mut self.terms_at, q, qd, base)?;
        let p = &self.params;
        // the paper's law in (phi, theta): commanded qdd = v_q
        let (s_q, terms_q) = law.terms(&e, &de);
        let v_q = qdd_d - terms_q - sat(&s_q, p.phi) * p.k;
        // as a bending-coordinate acceleration
        let mut xdd = jx * v_q + b;
        let mut s = s_q;
        // near-straight segments: the same law on the bending coordinates
        let w = Vector3::from_fn(|i, _| {
            straight_weight(q[2 * i + 1].min(q_d[2 * i + 1]), p.theta_lo, p.theta_hi)
        });
        if w.iter().any(|wi| *wi < 1.0) {
            let jxd = paper_jacobian(&q_d);
            let e_x = bending_from_paper(q) - bending_from_paper(&q_d);
            let xdd_d = jxd * qdd_d + paper_accel_bias(&q_d, &qd_d);
            let de_x = match &q_prev {
                Some(qp) => {
                    (bending_from_paper(q) - bending_from_paper(qp)) / h
                        - (jxd * qd_d - xdd_d * (0.5 * h))
                }
                None => jx * qd - jxd * qd_d,
            };
            let (s_x, terms_x) = law.terms(&e_x, &de_x);
            let v_x = xdd_d - terms_x - sat(&s_x, p.phi) * p.k;
            for i in 0..3 {
                for j in [2 * i, 2 * i + 1] {
                    xdd[j] = w[i] * xdd[j] + (1.0 - w[i]) * v_x[j];
                    s[j] = w[i] * s_q[j] + (1.0 - w[i]) * s_x[j];
                }
            }
        }
        let jt = jx.transpose();
        let u_ff = jt * (ax * (jx * qdd_d + b) + bx);
        let mut u = jt * (ax * xdd + bx);
        let feedback = u - u_ff;
        if zoh {
            for i in 0..3 {
                u[2 * i + 1] += self.model.stiffness * 0.5 * h * qd_law[2 * i + 1];
            }
        }
        if p.phi_comp {
            compensate_phi(&mut u, q, p.theta_reg);
        }
        Ok(TrackerOutput {
            u: saturated(u, p.u_max)?,
            s,
            e,
            de,
            u_ff,
            feedback,
        })
    }
}

impl Tracker {
    /// The law in bending coordinates (module doc, "Tracking in bending
    /// coordinates"), whatever [`TrackerParams::coords`]: the desired state
    /// `(x_d, xd_d, xdd_d)` in `x`, the measured one in `q`. The command `u`
    /// is conjugate to [`TrackerParams::input`], as the plant takes it.
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate_x(
        &mut self,
        q: &Vector6<f64>,
        qd: &Vector6<f64>,
        base: &BaseState,
        x_d: &Vector6<f64>,
        xd_d: &Vector6<f64>,
        xdd_d: &Vector6<f64>,
        prev: &Previous,
    ) -> Result<TrackerOutput, TrackerError> {
        let x = bending_from_paper(q);
        let e = x - x_d;
        let h = prev.h;
        let zoh = self.params.zoh_comp && h > 0.0;
        let q_prev = prev.q.filter(|qp| zoh && qp != q);
        let (xd_law, xd_d_law) = match &q_prev {
            Some(qp) => ((x - bending_from_paper(qp)) / h, xd_d - xdd_d * (0.5 * h)),
            None => (paper_jacobian(q) * qd, *xd_d),
        };
        let de = xd_law - xd_d_law;
        let Some(law) = self.law.as_deref() else {
            return Ok(TrackerOutput::off(e, de));
        };
        let (ax, bx, jx, _) =
            bending_model(&self.model, &mut self.data, &mut self.terms_at, q, qd, base)?;
        let p = &self.params;
        let (s, terms) = law.terms(&e, &de);
        let v = xdd_d - terms - sat(&s, p.phi) * p.k;
        // the command in the plant's input coordinates
        let jt = jx.transpose();
        let to_input = |f: Vector6<f64>| match p.input {
            Coords::Paper => jt * f,
            Coords::Bending => f,
        };
        let f_ff = ax * xdd_d + bx;
        let mut f = ax * v + bx;
        let u_ff = to_input(f_ff);
        let feedback = to_input(f - f_ff);
        if zoh {
            f += xd_law * (self.model.stiffness * 0.5 * h);
        }
        let mut u = to_input(f);
        if p.phi_comp && p.input == Coords::Paper {
            compensate_phi(&mut u, q, p.theta_reg);
        }
        Ok(TrackerOutput {
            u: saturated(u, p.u_max)?,
            s,
            e,
            de,
            u_ff,
            feedback,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_and_align() {
        for a in [-7.0, -PI, -1.0, 0.0, 1.0, PI, 4.0, 10.0] {
            let w = wrap(a);
            assert!(w > -PI - 1e-12 && w <= PI + 1e-12);
            let k = (a - w) / (2.0 * PI);
            assert!((k - k.round()).abs() < 1e-12);
        }
        let q = Vector6::new(0.2, -0.3, 0.0, 0.5, 1.0, -1e-3);
        let (qa, _, _) = align_desired(&q, &q, &q);
        assert_eq!(
            bending_from_paper(&qa).map(|v| (v * 1e12).round()),
            bending_from_paper(&q).map(|v| (v * 1e12).round())
        );
        assert!(qa[1] >= 0.0 && qa[5] >= 0.0);
    }
}
