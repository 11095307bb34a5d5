//! The paper's joint coordinates `q = [phi1, theta1, ..., phi3, theta3]` and the
//! bending coordinates `x = [a1, b1, ...]`, `(a, b) = theta (cos phi, sin phi)`,
//! in which the model is integrated (docs/model.md section 6).
//!
//! `(phi, theta)` is singular at `theta = 0`: there `phi` drops out. The maps
//! here are used only at the interface:
//! * `q -> x` is smooth everywhere;
//! * `x -> q` returns `theta >= 0` and an unwrapped `phi` continued from the
//!   previous value; at a straight segment (`theta < STRAIGHT`) `phi` keeps its
//!   previous value and `phidot = 0`;
//! * joint forces conjugate to `q` map to forces conjugate to `x` by the
//!   transposed inverse Jacobian, with the `phi` force, which does no work at
//!   `theta = 0`, regularized: `tau_x = tau_theta (cos phi, sin phi)
//!   + tau_phi theta/(theta^2 + theta_reg^2) (-sin phi, cos phi)`
//!   (exact `1/theta` when `theta_reg = 0`).

use super::params::SEGMENTS;
use super::robot::Matrix6;
use nalgebra::{Vector2, Vector6};
use std::f64::consts::PI;

/// Below this bending angle a segment counts as straight for the `x -> q` map (rad).
pub const STRAIGHT: f64 = 1e-12;

/// `x` from `q`.
pub fn bending_from_paper(q: &Vector6<f64>) -> Vector6<f64> {
    let mut x = Vector6::zeros();
    for i in 0..SEGMENTS {
        let (s, c) = q[2 * i].sin_cos();
        x[2 * i] = q[2 * i + 1] * c;
        x[2 * i + 1] = q[2 * i + 1] * s;
    }
    x
}

/// `dx/dq` (block diagonal, per segment columns `(phi, theta)`).
pub fn paper_jacobian(q: &Vector6<f64>) -> Matrix6 {
    let mut j = Matrix6::zeros();
    for i in 0..SEGMENTS {
        let (s, c) = q[2 * i].sin_cos();
        let th = q[2 * i + 1];
        j[(2 * i, 2 * i)] = -th * s;
        j[(2 * i + 1, 2 * i)] = th * c;
        j[(2 * i, 2 * i + 1)] = c;
        j[(2 * i + 1, 2 * i + 1)] = s;
    }
    j
}

/// `xdot` from `(q, qdot)`.
pub fn bending_rates_from_paper(q: &Vector6<f64>, qd: &Vector6<f64>) -> Vector6<f64> {
    paper_jacobian(q) * qd
}

/// `d^2 x/dq^2 [qd, qd]`: `xdd = (dx/dq) qdd + this`.
pub fn paper_accel_bias(q: &Vector6<f64>, qd: &Vector6<f64>) -> Vector6<f64> {
    let mut b = Vector6::zeros();
    for i in 0..SEGMENTS {
        let (s, c) = q[2 * i].sin_cos();
        let (th, phd, thd) = (q[2 * i + 1], qd[2 * i], qd[2 * i + 1]);
        b[2 * i] = -2.0 * thd * phd * s - th * phd * phd * c;
        b[2 * i + 1] = 2.0 * thd * phd * c - th * phd * phd * s;
    }
    b
}

/// Nearest angle to `prev` that equals `phi` modulo `2 pi`.
fn unwrap(phi: f64, prev: f64) -> f64 {
    if !prev.is_finite() {
        return phi;
    }
    let k = ((prev - phi) / (2.0 * PI)).round();
    phi + 2.0 * PI * k
}

/// `(q, qdot)` from `(x, xdot)`, `phi` unwrapped from `phi_prev` (previous `q`'s
/// phi entries; any value for the first call). At a straight segment, phi keeps
/// `phi_prev`, `phidot = 0` and `thetadot = |(adot, bdot)|` (the rate at which it
/// leaves straight).
pub fn paper_from_bending(
    x: &Vector6<f64>,
    xd: &Vector6<f64>,
    phi_prev: &[f64; SEGMENTS],
) -> (Vector6<f64>, Vector6<f64>) {
    let mut q = Vector6::zeros();
    let mut qd = Vector6::zeros();
    for i in 0..SEGMENTS {
        let xi = Vector2::new(x[2 * i], x[2 * i + 1]);
        let vi = Vector2::new(xd[2 * i], xd[2 * i + 1]);
        let th = xi.norm();
        if th < STRAIGHT {
            q[2 * i] = phi_prev[i];
            q[2 * i + 1] = th;
            qd[2 * i + 1] = vi.norm();
        } else {
            q[2 * i] = unwrap(xi.y.atan2(xi.x), phi_prev[i]);
            q[2 * i + 1] = th;
            qd[2 * i] = (xi.x * vi.y - xi.y * vi.x) / (th * th);
            qd[2 * i + 1] = xi.dot(&vi) / th;
        }
    }
    (q, qd)
}

/// `qddot` from `(x, xdot, xddot)` and the `(q, qdot)` already mapped by
/// [`paper_from_bending`]. At a straight segment `phiddot = 0` and
/// `thetaddot` is the rate of change of `|xdot|` (or `|xddot|` from rest).
pub fn paper_accel_from_bending(
    x: &Vector6<f64>,
    xd: &Vector6<f64>,
    xdd: &Vector6<f64>,
    qd: &Vector6<f64>,
) -> Vector6<f64> {
    let mut qdd = Vector6::zeros();
    for i in 0..SEGMENTS {
        let xi = Vector2::new(x[2 * i], x[2 * i + 1]);
        let vi = Vector2::new(xd[2 * i], xd[2 * i + 1]);
        let ai = Vector2::new(xdd[2 * i], xdd[2 * i + 1]);
        let th = xi.norm();
        let (phd, thd) = (qd[2 * i], qd[2 * i + 1]);
        if th < STRAIGHT {
            let vn = vi.norm();
            qdd[2 * i + 1] = if vn > 0.0 {
                vi.dot(&ai) / vn
            } else {
                ai.norm()
            };
        } else {
            qdd[2 * i + 1] = (vi.norm_squared() + xi.dot(&ai) - thd * thd) / th;
            qdd[2 * i] = (xi.x * ai.y - xi.y * ai.x) / (th * th) - 2.0 * phd * thd / th;
        }
    }
    qdd
}

/// The joint coordinates a part of the controller, or the plant's joint
/// force input, works in (docs/model.md section 5; this module maps between
/// them).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Coords {
    /// The paper's `q = [phi1, theta1, ..., phi3, theta3]` (the default).
    /// `phi` is undefined where a segment is straight (`theta = 0`): there
    /// its Jacobian column vanishes.
    #[default]
    Paper = 1,
    /// The bending coordinates `x = [a1, b1, ..., a3, b3]`,
    /// `(a, b) = theta (cos phi, sin phi)`, smooth through a straight
    /// segment (the coordinates the plant integrates in).
    Bending = 2,
}

/// Joint forces conjugate to `q` (N m) mapped to forces conjugate to `x` at
/// bending coordinates `x`, with the `phi` force regularized near straight
/// (module doc). `phi_last` gives the bending-plane direction at a straight segment.
pub fn force_to_bending(
    x: &Vector6<f64>,
    tau_q: &Vector6<f64>,
    phi_last: &[f64; SEGMENTS],
    theta_reg: f64,
) -> Vector6<f64> {
    let mut t = Vector6::zeros();
    for i in 0..SEGMENTS {
        let xi = Vector2::new(x[2 * i], x[2 * i + 1]);
        let th = xi.norm();
        let (c, s) = if th < STRAIGHT {
            let (s, c) = phi_last[i].sin_cos();
            (c, s)
        } else {
            (xi.x / th, xi.y / th)
        };
        let g = th / (th * th + theta_reg * theta_reg);
        let (tp, tt) = (tau_q[2 * i], tau_q[2 * i + 1]);
        let g = if g.is_finite() { g } else { 0.0 };
        t[2 * i] = tt * c - tp * g * s;
        t[2 * i + 1] = tt * s + tp * g * c;
    }
    t
}

/// Bending-coordinate joint force and disturbance: the joint force `tau`
/// conjugate to `input`'s coordinates, so `tau_x` by [`force_to_bending`] for
/// [`Coords::Paper`] and `tau` itself for [`Coords::Bending`]; the
/// disturbance `d` (rad/s^2 in `q`) as the bending acceleration `(dx/dq) d`,
/// whose joint force `A (dx/dq) d` is the paper's `A(q) d` written in bending
/// coordinates.
pub fn joint_input(
    x: &Vector6<f64>,
    tau: &Vector6<f64>,
    input: Coords,
    d_q: &Vector6<f64>,
    phi_last: &[f64; SEGMENTS],
    theta_reg: f64,
) -> (Vector6<f64>, Vector6<f64>) {
    let tau = match input {
        Coords::Paper => force_to_bending(x, tau, phi_last, theta_reg),
        Coords::Bending => *tau,
    };
    let mut delta = Vector6::zeros();
    for i in 0..SEGMENTS {
        let xi = Vector2::new(x[2 * i], x[2 * i + 1]);
        let th = xi.norm();
        let (c, s) = if th < STRAIGHT {
            (phi_last[i].cos(), phi_last[i].sin())
        } else {
            (xi.x / th, xi.y / th)
        };
        let (dp, dt) = (d_q[2 * i], d_q[2 * i + 1]);
        delta[2 * i] = dt * c - dp * th * s;
        delta[2 * i + 1] = dt * s + dp * th * c;
    }
    (tau, delta)
}

/// A joint state `(q, qdot, qddot)` in the paper's coordinates moved to the
/// representation the plant reports, `theta >= 0`: a segment with
/// `theta < 0` becomes `(phi + pi, -theta)`, its `theta` rates negated (the
/// same arc). Used for the desired state before it is compared with the
/// measured one.
pub fn align_desired(
    q_d: &Vector6<f64>,
    qd_d: &Vector6<f64>,
    qdd_d: &Vector6<f64>,
) -> (Vector6<f64>, Vector6<f64>, Vector6<f64>) {
    let (mut q, mut qd, mut qdd) = (*q_d, *qd_d, *qdd_d);
    for i in 0..3 {
        if q[2 * i + 1] < 0.0 {
            q[2 * i] += PI;
            q[2 * i + 1] = -q[2 * i + 1];
            qd[2 * i + 1] = -qd[2 * i + 1];
            qdd[2 * i + 1] = -qdd[2 * i + 1];
        }
    }
    (q, qd, qdd)
}
