//! Modal collocation: an integrator made for the stiff bending modes.
//!
//! Over one step `[t0, t0 + h]` the joint accelerations are written as
//!
//! `xdd(s) = a(s) + B_x (x(s) - xbar(s))`, `nu0_dot(s) = a0(s) + B_0 (x(s) - xbar(s))`,
//!
//! where `a` and `xbar` are the polynomials through the full dynamics'
//! accelerations and joint positions at the collocation nodes `c_i h`
//! (Lobatto points, `c = 0, 1/2, 1`), and `B = -M^-1 [0; I] K_eff` is the
//! stiff part of the acceleration's Jacobian: `K_eff = K I - d tau_x/dx`,
//! the elastic stiffness less the stiffness of the applied joint force (a
//! held bending torque rotates with the bending plane), frozen at the step's
//! start. `B_x = -A^-1 K_eff` (`A` the base-eliminated joint inertia, eqs.
//! 52-55) has real eigenvalues `-mu_j`: with `A^-1 = L L^T` and
//! `L^T K_eff L = V diag(mu) V^T`, the modes `w = (L V)^-1 (x - xbar)` obey
//! `w'' = -mu w + (L V)^-1 p(s)`, `p = a_x - xbar''` a polynomial, which is
//! solved exactly (the functions `G_n` below). So every bending mode, the
//! fastest near 1.6e3 rad/s included, is propagated exactly in its linear
//! part whatever the step; only the nonlinear remainder (inertia and
//! velocity-product terms along the path) is collocated. The base velocity,
//! position and attitude follow from the same closed forms (`nu0` by one
//! integral, `r0` and the rotation vector by two).
//!
//! The nodes are found by fixed-point iteration (each sweep evaluates the full
//! dynamics at the nodes after the first) from the frozen-forcing prediction.
//! The error estimate is the distance to the same surrogate with linear
//! interpolation (nodes `0, 1` only); steps are sized to keep it below the
//! tolerance, like the Dormand-Prince controller of [`super::integrate`].

use super::dynamics::{assemble_mass_matrix, bias_forces_held, velocity_bias, DynamicsError};
use super::kinematics::Configuration;
use super::momentum::base_velocity_for_momentum;
use super::ode::{
    derivative_slow, rate_with_bias, Factor12, IntegrationError, JointInput, SlowTerms, State,
    StateVec, Workspace, NY,
};
use super::robot::{Matrix12, Matrix6, Model, Vector12};
use nalgebra::{Cholesky, SMatrix, SymmetricEigen, UnitQuaternion, Vector3, Vector6, U6};

/// Collocation nodes (fractions of the step): Lobatto, 3 points.
const NODES: [f64; 4] = [0.0, 0.27639320225002106, 0.7236067977499789, 1.0];
const M: usize = NODES.len();
/// Highest `G_n` needed: `n = M + 3` (double integral of the highest forcing term).
const NG: usize = M + 4;

type Mat12x6 = SMatrix<f64, 12, 6>;

/// The linear part of one step: `B = -M^-1 [0; I] K_eff` and its modes.
#[derive(Clone, Copy, Debug)]
pub struct Modes {
    /// Mode shapes `Phi = L V` (columns) and their inverse.
    phi: Matrix6,
    phi_inv: Matrix6,
    /// `B_0 Phi`: the base rows of `B` (rows 0..6; 6..12 are the joints')
    /// on the modes.
    b0_phi: Matrix6,
    /// `mu_j` (1/s^2): `omega_j^2` of the stable modes.
    mu: Vector6<f64>,
}

/// `G_n(mu, s) = sum_j (-mu)^j s^(2j+n) / (2j+n)!` for `n = 0..NG`:
/// `G_0 = cos(sqrt(mu) s)`, `G_1 = sin(sqrt(mu) s)/sqrt(mu)`, `G_n' = G_(n-1)`,
/// `G_(n+2) = (s^n/n! - G_n)/mu`; the series where `|mu| s^2` is small.
fn g_functions(mu: f64, s: f64) -> [f64; NG + 1] {
    // s^n / n!
    let mut pw = [1.0; NG + 1];
    for n in 1..=NG {
        pw[n] = pw[n - 1] * s / n as f64;
    }
    let mut g = [0.0; NG + 1];
    let z = mu * s * s;
    if z.abs() < 0.25 {
        // the two highest by their series, the rest downward by
        // `G_n = s^n/n! - mu G_(n+2)` (each step damps an error by
        // `|z|/((n+1)(n+2))`)
        for n in NG - 1..=NG {
            // term_0 = s^n/n!, term_(j+1) = term_j (-mu s^2)/((2j+n+1)(2j+n+2))
            let mut term = pw[n];
            let mut sum = term;
            for j in 0..12 {
                let a = (2 * j + n + 1) as f64;
                term *= -z / (a * (a + 1.0));
                sum += term;
                if term.abs() <= 1e-17 * sum.abs() {
                    break;
                }
            }
            g[n] = sum;
        }
        for n in (0..NG - 1).rev() {
            g[n] = pw[n] - mu * g[n + 2];
        }
    } else {
        if mu > 0.0 {
            let w = mu.sqrt();
            let (sn, cs) = (w * s).sin_cos();
            g[0] = cs;
            g[1] = sn / w;
        } else {
            let w = (-mu).sqrt();
            g[0] = (w * s).cosh();
            g[1] = (w * s).sinh() / w;
        }
        for n in 0..NG - 1 {
            g[n + 2] = (pw[n] - g[n]) / mu;
        }
    }
    g
}

/// Monomial coefficients (in `u = s/h`) of the Lagrange basis polynomials of
/// `nodes`: `l_i(u) = sum_k basis[i][k] u^k`.
fn lagrange_basis<const N: usize>(nodes: &[f64; N]) -> [[f64; N]; N] {
    let mut basis = [[0.0; N]; N];
    for i in 0..N {
        let mut poly = [0.0; N];
        poly[0] = 1.0;
        let mut deg = 0;
        for j in 0..N {
            if j == i {
                continue;
            }
            let d = nodes[i] - nodes[j];
            // poly *= (u - c_j)/d
            let mut next = [0.0; N];
            for k in 0..=deg {
                next[k + 1] += poly[k] / d;
                next[k] -= poly[k] * nodes[j] / d;
            }
            poly = next;
            deg += 1;
        }
        basis[i] = poly;
    }
    basis
}

/// The linear part at `(t, cfg)` with mass matrix `mass = M(cfg)`: `K_eff`
/// by forward differences of the joint input (cheap: no dynamics),
/// `M^-1 [0; I]` from a Cholesky factor of `M`.
pub fn modes(
    model: &Model,
    mass: &Matrix12,
    t: f64,
    cfg: &Configuration,
    input: &mut dyn JointInput,
) -> Result<Modes, IntegrationError> {
    let chol = Factor12::new(mass).ok_or(IntegrationError::NonFinite { t })?;
    modes_factored(model, &chol, t, cfg, input)
}

/// [`modes`] with the factor `chol` of `M(cfg)` given (the slow terms of
/// the step's start hold it).
pub fn modes_factored(
    model: &Model,
    chol: &Factor12,
    t: f64,
    cfg: &Configuration,
    input: &mut dyn JointInput,
) -> Result<Modes, IntegrationError> {
    let bad = || IntegrationError::NonFinite { t };
    // M^-1 [0; I]: the solves of the six joint unit vectors
    let mut w = Mat12x6::zeros();
    for j in 0..6 {
        let mut e = Vector12::zeros();
        e[6 + j] = 1.0;
        w.set_column(j, &chol.solve(&e));
    }
    let (tau0, _) = input.at(t, cfg);
    let mut keff = Matrix6::identity() * model.stiffness;
    for j in 0..6 {
        let eps = 1e-7 * cfg.x[j].abs().max(1.0);
        let mut c = *cfg;
        c.x[j] += eps;
        let (tau, _) = input.at(t, &c);
        let col = (tau - tau0) / eps;
        for i in 0..6 {
            keff[(i, j)] -= col[i];
        }
    }
    let keff = (keff + keff.transpose()) * 0.5;
    let wx: Matrix6 = w.fixed_view::<6, 6>(6, 0).into_owned();
    let wx = (wx + wx.transpose()) * 0.5;
    let l = Cholesky::<f64, U6>::new(wx).ok_or_else(bad)?.l();
    let s = l.transpose() * keff * l;
    let eig = SymmetricEigen::new((s + s.transpose()) * 0.5);
    let phi = l * eig.eigenvectors;
    let mut l_inv = Matrix6::identity();
    if !l.solve_lower_triangular_mut(&mut l_inv) {
        return Err(bad());
    }
    let phi_inv = eig.eigenvectors.transpose() * l_inv;
    let b = -(w * keff);
    let b0_phi = b.fixed_view::<6, 6>(0, 0) * phi;
    Ok(Modes {
        phi,
        phi_inv,
        b0_phi,
        mu: eig.eigenvalues,
    })
}

impl Modes {
    /// The modes' angular frequencies `sqrt(mu_j)` (rad/s), ascending as
    /// the eigenvalues are sorted (NaN for an unstable mode, `mu_j < 0`).
    pub fn frequencies(&self) -> Vector6<f64> {
        let mut w = [0.0; 6];
        for (o, m) in w.iter_mut().zip(self.mu.iter()) {
            *o = m.sqrt();
        }
        w.sort_by(f64::total_cmp);
        Vector6::from_column_slice(&w)
    }
}

/// The surrogate of one step, built from node values: polynomial
/// coefficients (in `s`, seconds) and the modal initial conditions.
#[derive(Clone, Copy)]
struct Surrogate {
    /// `a(s) = sum_k a[k] s^k` (12: base then joints).
    a: [nalgebra::SVector<f64, 12>; M],
    /// `xbar(s) = sum_k xbar[k] s^k`.
    xbar: [Vector6<f64>; M],
    /// Modal forcing `(L V)^-1 p(s) = sum_k q[k] s^k`.
    q: [Vector6<f64>; M],
    /// `w'(0)`.
    wd0: Vector6<f64>,
}

/// Node values: the joint positions and the generalized accelerations.
#[derive(Clone, Copy)]
struct NodeValues {
    x: Vector6<f64>,
    nud: nalgebra::SVector<f64, 12>,
}

fn node_values(y: &State, f: &StateVec) -> NodeValues {
    NodeValues {
        x: y.0.fixed_rows::<6>(7).into_owned(),
        nud: f.fixed_rows::<12>(13).into_owned(),
    }
}

/// The Lagrange basis of [`NODES`] in `s` (seconds) for the step `h`:
/// `coef[i][k] = basis[i][k] / h^k`, so that the polynomial through node
/// values `v_i` is `sum_k (sum_i v_i coef[i][k]) s^k`.
fn basis_in_seconds(h: f64) -> [[f64; M]; M] {
    let basis = lagrange_basis(&NODES);
    let mut coef = [[0.0; M]; M];
    let mut hk = 1.0;
    for k in 0..M {
        for i in 0..M {
            coef[i][k] = basis[i][k] / hk;
        }
        hk *= h;
    }
    coef
}

/// The surrogate through the node values `vals` (basis `coef` of
/// [`basis_in_seconds`]).
fn build(
    coef: &[[f64; M]; M],
    vals: &[NodeValues; M],
    modes: &Modes,
    xd0: &Vector6<f64>,
) -> Surrogate {
    let mut a = [nalgebra::SVector::<f64, 12>::zeros(); M];
    let mut xbar = [Vector6::zeros(); M];
    for k in 0..M {
        for i in 0..M {
            a[k] += vals[i].nud * coef[i][k];
            xbar[k] += vals[i].x * coef[i][k];
        }
    }
    let mut sg = Surrogate {
        a,
        xbar,
        q: [Vector6::zeros(); M],
        wd0: Vector6::zeros(),
    };
    finish(&mut sg, modes, xd0);
    sg
}

/// The modal forcing and initial rate of a surrogate from its polynomials.
fn finish(sg: &mut Surrogate, modes: &Modes, xd0: &Vector6<f64>) {
    for k in 0..M {
        let mut p: Vector6<f64> = sg.a[k].fixed_rows::<6>(6).into_owned();
        if k + 2 < M {
            p -= sg.xbar[k + 2] * ((k + 2) * (k + 1)) as f64;
        }
        sg.q[k] = modes.phi_inv * p;
    }
    sg.wd0 = modes.phi_inv * (xd0 - sg.xbar[1]);
}

/// `G_n(mu_j, s)` of every mode at one time `s` (they depend on the step's
/// modes and node times only, so one table serves every sweep).
type GTable = [[f64; NG + 1]; 6];

fn g_table(modes: &Modes, s: f64) -> GTable {
    let mut t = [[0.0; NG + 1]; 6];
    for (j, tj) in t.iter_mut().enumerate() {
        *tj = g_functions(modes.mu[j], s);
    }
    t
}

/// The surrogate's state at `s` (whose [`g_table`] is `gt`) from the step's
/// start state `y0` (`q0`: its attitude).
fn evaluate(
    sg: &Surrogate,
    modes: &Modes,
    y0: &State,
    q0: &UnitQuaternion<f64>,
    s: f64,
    gt: &GTable,
) -> State {
    // modal solution with w(0) = 0
    let mut w = Vector6::zeros();
    let mut wd = Vector6::zeros();
    let mut w1 = Vector6::zeros();
    let mut w2 = Vector6::zeros();
    for j in 0..6 {
        let g = &gt[j];
        let mut fact = 1.0;
        let (mut a, mut b, mut c, mut d) = (
            g[1] * sg.wd0[j],
            g[0] * sg.wd0[j],
            g[2] * sg.wd0[j],
            g[3] * sg.wd0[j],
        );
        for k in 0..M {
            if k > 0 {
                fact *= k as f64;
            }
            let qk = fact * sg.q[k][j];
            a += qk * g[k + 2];
            b += qk * g[k + 1];
            c += qk * g[k + 3];
            d += qk * g[k + 4];
        }
        w[j] = a;
        wd[j] = b;
        w1[j] = c;
        w2[j] = d;
    }
    let mut xb = Vector6::zeros();
    let mut xbd = Vector6::zeros();
    // int a, int int a of the base rows
    let mut ai = Vector6::zeros();
    let mut aii = Vector6::zeros();
    let mut sk = 1.0; // s^k
    for k in 0..M {
        xb += sg.xbar[k] * sk;
        if k + 1 < M {
            xbd += sg.xbar[k + 1] * ((k + 1) as f64 * sk);
        }
        let a0 = sg.a[k].fixed_rows::<6>(0);
        ai += a0 * (sk * s / (k + 1) as f64);
        aii += a0 * (sk * s * s / ((k + 1) * (k + 2)) as f64);
        sk *= s;
    }
    let x = xb + modes.phi * w;
    let xd = xbd + modes.phi * wd;
    let nu0_start = y0.0.fixed_rows::<6>(13).into_owned();
    let nu0 = nu0_start + ai + modes.b0_phi * w1;
    let disp = nu0_start * s + aii + modes.b0_phi * w2;
    let mut out = y0.0;
    for i in 0..3 {
        out[i] += disp[i];
    }
    let rot: Vector3<f64> = disp.fixed_rows::<3>(3).into_owned();
    let q = UnitQuaternion::from_scaled_axis(rot) * q0;
    out[3] = q.w;
    out[4] = q.i;
    out[5] = q.j;
    out[6] = q.k;
    out.fixed_rows_mut::<6>(7).copy_from(&x);
    out.fixed_rows_mut::<6>(13).copy_from(&nu0);
    out.fixed_rows_mut::<6>(19).copy_from(&xd);
    State(out)
}

/// RMS of `a - b` over `tol (1 + max(|a|, |b|))`, component by component.
pub fn scaled_distance(a: &StateVec, b: &StateVec, tol: f64) -> f64 {
    let mut sum = 0.0;
    for i in 0..NY {
        let sc = tol * (1.0 + a[i].abs().max(b[i].abs()));
        sum += ((a[i] - b[i]) / sc).powi(2);
    }
    (sum / NY as f64).sqrt()
}

/// The start of a step: time, state (momentum restored), its derivative and
/// the slow terms of its dynamics (`M`, `C nu` of that state).
pub struct Start {
    pub t: f64,
    pub y: State,
    pub f: StateVec,
    pub slow: SlowTerms,
}

/// Outcome of one attempted step.
pub struct Attempt {
    /// The end state (momentum restored), its derivative and the slow terms
    /// of its dynamics; the workspace holds the dynamics terms of `y`.
    pub y: State,
    pub f: StateVec,
    pub slow: SlowTerms,
    /// Error estimate in units of the tolerance.
    pub err: f64,
    /// Evaluations of the dynamics at an end (`M`, and `C nu` by a velocity
    /// pass or by the velocity forms).
    pub evaluations: u64,
    /// Velocity passes alone (`C nu` at a configuration held).
    pub partial: u64,
    /// Configuration passes alone (`M` at the middle of the step).
    pub configurations: u64,
    /// Whether the node iteration converged.
    pub converged: bool,
    /// Whether the error estimate is that of the interpolated slow terms
    /// (the collocation error alone is below it): the step by
    /// [`step_nodes`] may pass where this one failed.
    pub slow_limited: bool,
}

/// Most node sweeps per surrogate (each sweep: one acceleration per node
/// after the first, from the slow terms given).
const MAX_SWEEPS: usize = 8;
/// A sweep has converged when it moves no node by more than this (units of
/// the tolerance).
const SWEEP_SETTLED: f64 = 0.05;
/// Most full evaluations at the end per attempt.
const MAX_END_EVALUATIONS: u64 = 6;
/// The end is settled when the slow terms evaluated there move it by at
/// most this (units of the tolerance): then the end evaluated is the result.
const END_SETTLED: f64 = 1e-6;
/// An end iteration that moved the end by at most this (units of the
/// tolerance) ends the iteration: the moved end, evaluated in full, is the
/// result, without a further sweep. The slow terms there would move it
/// again by about the move times their effect on the end (the ratio of the
/// next iteration's move to this one's, under 1e-4 at 1 ms steps of the
/// held-torque scenario, where the first move is 2.5e-3 at the median,
/// 2e-2 at most), so about [`END_SETTLED`] at this bound.
const REUSE_SETTLED: f64 = 0.05;
/// The middle is settled when the correction moves it by at most this
/// (units of the tolerance); else its slow terms are taken again.
const MID_SETTLED: f64 = 0.1;
/// Weight of the slow terms' interpolation error in the step's error: it
/// does not average out over steps as the collocation error does (it drifts
/// the energy of a free swing), so it is held to a tenth of the tolerance.
const SLOW_WEIGHT: f64 = 10.0;

/// The slow terms at one node after the first: `M` (factored) and `C nu`,
/// the latter, when `velocity`, an offset to the velocity pass at the
/// configuration the workspace holds (at the node's own velocity).
#[derive(Clone, Copy)]
struct NodeTerms {
    slow: SlowTerms,
    velocity: bool,
}

impl NodeTerms {
    /// None yet: a placeholder for [`combined`].
    const NONE: Self = Self {
        slow: SlowTerms::NONE,
        velocity: false,
    };
}

/// The slow terms the node accelerations of a sweep are taken with.
#[derive(Clone, Copy)]
enum Slow<'a> {
    /// Those of the step's start at every node.
    Frozen(&'a SlowTerms),
    /// Per node after the first (node `i` at `[i - 1]`): the factor of
    /// `M` and `C nu` (`M` itself, for the disturbance's share, the
    /// start's).
    Factors(&'a SlowTerms, &'a [Factor12; M - 1], &'a [Vector12; M - 1]),
    /// Per node after the first (node `i` at `[i - 1]`).
    Nodes(&'a [NodeTerms; M - 1]),
}

impl Slow<'_> {
    /// The slow terms of node `i >= 1` (the factor of `M`, `M`, `C nu`)
    /// and whether their `C nu` is an offset to the node's velocity pass.
    fn node(&self, i: usize) -> (&Factor12, &Matrix12, &Vector12, bool) {
        match self {
            Slow::Frozen(t0) => (&t0.chol, &t0.mass, &t0.bias, false),
            Slow::Factors(t0, chol, bias) => (&chol[i - 1], &t0.mass, &bias[i - 1], false),
            Slow::Nodes(n) => {
                let st = &n[i - 1].slow;
                (&st.chol, &st.mass, &st.bias, n[i - 1].velocity)
            }
        }
    }
}

/// Node terms for weights `l(c)` per node after the first, into `out`:
/// `M = sum_k l_k(c_i) M_k`, its factor taken as `L = sum_k l_k(c_i) L_k`
/// (the factor of `L L^T`, as near the interpolated `M` as it is to the
/// true one: no factorization per node), and the `C nu` (or offset)
/// `sum_k l_k(c_i) C_k`.
fn combined(
    out: &mut [NodeTerms; M - 1],
    parts: &[(&SlowTerms, &Vector12)],
    weights: impl Fn(f64) -> [f64; 3],
    velocity: bool,
    t: f64,
) -> Result<(), IntegrationError> {
    for (n, node) in out.iter_mut().enumerate() {
        let l = weights(NODES[n + 1]);
        let st = &mut node.slow;
        for (k, (p, b)) in parts.iter().enumerate() {
            let (out, m) = (st.mass.as_mut_slice(), p.mass.as_slice());
            let (outb, b) = (st.bias.as_mut_slice(), b.as_slice());
            if k == 0 {
                for j in 0..144 {
                    out[j] = m[j] * l[k];
                }
                for j in 0..12 {
                    outb[j] = b[j] * l[k];
                }
            } else {
                for j in 0..144 {
                    out[j] += m[j] * l[k];
                }
                for j in 0..12 {
                    outb[j] += b[j] * l[k];
                }
            }
        }
        node.velocity = velocity;
        let mut factors = [(&parts[0].0.chol, 0.0); 3];
        for (f, ((p, _), lk)) in factors.iter_mut().zip(parts.iter().zip(l)) {
            *f = (&p.chol, lk);
        }
        if !st.chol.blend(&factors[..parts.len()]) {
            return Err(IntegrationError::NonFinite { t });
        }
    }
    Ok(())
}

/// The quadratic Lagrange basis of the nodes `0, 1/2, 1` at `c`.
fn quadratic(c: f64) -> [f64; 3] {
    [
        2.0 * (c - 0.5) * (c - 1.0),
        -4.0 * c * (c - 1.0),
        2.0 * c * (c - 0.5),
    ]
}

/// The slow terms at the predicted middle of the step: the state they are
/// of, `M` (and its factor) and `C nu`.
struct Middle {
    y: State,
    slow: SlowTerms,
}

/// [`Middle`] at `y`: the configuration pass, then the velocity pass there
/// (the workspace then holds `y`'s configuration).
fn middle(
    model: &Model,
    ws: &mut Workspace,
    y: &State,
    t: f64,
) -> Result<Middle, IntegrationError> {
    let mass = *assemble_mass_matrix(model, ws.data, &y.configuration());
    ws.terms_at = None;
    let bias = held_velocity_bias(model, ws, &y.nu(), t)?;
    let slow = SlowTerms::new(&mass, &bias).ok_or(IntegrationError::NonFinite { t })?;
    Ok(Middle { y: *y, slow })
}

/// `C(q_held, nu) nu`: the velocity pass at the configuration `ws` holds.
fn held_velocity_bias(
    model: &Model,
    ws: &Workspace,
    nu: &Vector12,
    t: f64,
) -> Result<Vector12, IntegrationError> {
    velocity_bias(model, ws.data, nu).ok_or(IntegrationError::NonFinite { t })
}

/// [`held_velocity_bias`] where the configuration held serves several
/// velocities (the end's: the start's, the middle's and every node's):
/// by the velocity forms, built at the first ([`bias_forces_held`]).
fn repeated_velocity_bias(
    model: &Model,
    ws: &mut Workspace,
    nu: &Vector12,
    t: f64,
) -> Result<Vector12, IntegrationError> {
    bias_forces_held(model, ws.data, nu).ok_or(IntegrationError::NonFinite { t })
}

/// What the node iteration works on: the step's start, modes, size,
/// tolerance, the Lagrange basis of the nodes and the `G_n` tables of the
/// nodes.
struct Frame<'a> {
    start: &'a Start,
    modes: &'a Modes,
    h: f64,
    tol: f64,
    coef: [[f64; M]; M],
    gts: [GTable; M],
    xd0: Vector6<f64>,
    /// The start's attitude.
    q0: UnitQuaternion<f64>,
}

impl<'a> Frame<'a> {
    /// The frame of a step from `start` over `h` with the modes `modes`.
    fn new(start: &'a Start, modes: &'a Modes, h: f64, tol: f64) -> Self {
        let mut gts = [[[0.0; NG + 1]; 6]; M];
        for i in 1..M {
            gts[i] = g_table(modes, NODES[i] * h);
        }
        Self {
            start,
            modes,
            h,
            tol,
            coef: basis_in_seconds(h),
            gts,
            xd0: start.y.0.fixed_rows::<6>(19).into_owned(),
            q0: start.y.configuration().q0,
        }
    }

    /// The surrogate through the node values `vals`.
    fn build(&self, vals: &[NodeValues; M]) -> Surrogate {
        build(&self.coef, vals, self.modes, &self.xd0)
    }

    /// The state of the surrogate `sg` at node `i`.
    fn at_node(&self, sg: &Surrogate, i: usize) -> State {
        self.at(sg, NODES[i] * self.h, &self.gts[i])
    }

    /// The state of the surrogate `sg` at `s` (whose [`g_table`] is `gt`).
    fn at(&self, sg: &Surrogate, s: f64, gt: &GTable) -> State {
        evaluate(sg, self.modes, &self.start.y, &self.q0, s, gt)
    }

    /// The node states of the frozen-forcing prediction (every node's
    /// values equal to the start's).
    fn predicted(&self) -> [State; M] {
        let v0 = node_values(&self.start.y, &self.start.f);
        let sg = self.build(&[v0; M]);
        let mut states = [self.start.y; M];
        for (i, st) in states.iter_mut().enumerate().skip(1) {
            *st = self.at_node(&sg, i);
        }
        states
    }
}

/// A converged node iteration: the surrogate, and per node the values it
/// was built from.
struct Swept {
    sg: Surrogate,
    vals: [NodeValues; M],
}

/// Node sweeps from the node states `states` with the slow terms `slow` at
/// the nodes: each sweep takes the accelerations at the nodes (the joint
/// input and the elastic force at the node's state, `M` and `C nu` from
/// `slow`), builds the surrogate and moves the nodes onto it, until no node
/// moves by more than `settled` (units of the tolerance). Where `C nu` is
/// an offset to a velocity pass, the pass is taken at each node's state.
/// Returns the converged iteration (`None`: it did not converge in
/// [`MAX_SWEEPS`]) and the velocity passes made.
#[allow(clippy::too_many_arguments)]
fn sweeps(
    model: &Model,
    ws: &mut Workspace,
    fr: &Frame,
    slow: Slow,
    states: &mut [State; M],
    settled: f64,
    input: &mut dyn JointInput,
) -> Result<(Option<Swept>, u64), IntegrationError> {
    let mut vals = [node_values(&fr.start.y, &fr.start.f); M];
    let mut partial = 0;
    for _ in 0..MAX_SWEEPS {
        for i in 1..M {
            let ti = fr.start.t + NODES[i] * fr.h;
            let (chol, mass, node_bias, offset) = slow.node(i);
            let f = if offset {
                partial += 1;
                let bias = node_bias + repeated_velocity_bias(model, ws, &states[i].nu(), ti)?;
                rate_with_bias(model, chol, mass, &bias, ti, &states[i], input)?
            } else {
                rate_with_bias(model, chol, mass, node_bias, ti, &states[i], input)?
            };
            vals[i] = node_values(&states[i], &f);
        }
        let sg = fr.build(&vals);
        let mut change: f64 = 0.0;
        for (i, st) in states.iter_mut().enumerate().skip(1) {
            let next = fr.at_node(&sg, i);
            change = change.max(scaled_distance(&next.0, &st.0, fr.tol));
            *st = next;
        }
        if change <= settled {
            let sw = Swept { sg, vals };
            return Ok((Some(sw), partial));
        }
    }
    Ok((None, partial))
}

/// The node iteration from the frozen-forcing prediction (every node's
/// values the start's) with the slow terms frozen at the start: the
/// converged iteration (`None`: not converged), the node states and the
/// velocity passes made.
fn frozen_sweeps(
    model: &Model,
    ws: &mut Workspace,
    fr: &Frame,
    input: &mut dyn JointInput,
) -> Result<(Option<Swept>, [State; M], u64), IntegrationError> {
    let mut states = fr.predicted();
    let frozen = Slow::Frozen(&fr.start.slow);
    let (sw, partial) = sweeps(model, ws, fr, frozen, &mut states, SWEEP_SETTLED, input)?;
    Ok((sw, states, partial))
}

/// The error of the slow terms' interpolation: how far the end `end` of
/// the converged correction `sw` moves when its node accelerations `a`,
/// taken with the quadratics `quad` through the start, the middle and the
/// end (`masses`: `M` there, `offsets`: the start's and the middle's `C nu`
/// offsets, the end's zero), are taken with the lines through the ends
/// instead (units of the tolerance). To first order in the difference
/// `dM`, `dC` of the quadratic less the linear interpolation, a node's
/// acceleration moves by `M_q^-1 (dC + dM a)` (the disturbance's share
/// through `M` left out). The quadratics are used; the size of their middle
/// terms bounds their error.
fn interpolation_error(
    fr: &Frame,
    sw: &Swept,
    end: &State,
    quad: &[NodeTerms; M - 1],
    masses: [&Matrix12; 3],
    offsets: [&Vector12; 2],
) -> f64 {
    let mut vals = sw.vals;
    for (i, v) in vals.iter_mut().enumerate().skip(1) {
        let c = NODES[i];
        let q = quadratic(c);
        let w = [q[0] - (1.0 - c), q[1], q[2] - c];
        let mut r = offsets[0] * w[0] + offsets[1] * w[1];
        for (m, wk) in masses.iter().zip(w) {
            r.gemv(wk, m, &v.nud, 1.0);
        }
        v.nud += quad[i - 1].slow.chol.solve(&r);
    }
    let lin = fr.build(&vals);
    let b = fr.at_node(&lin, M - 1);
    scaled_distance(&end.0, &b.0, fr.tol)
}

/// The collocation error of a surrogate: what the highest-degree term of the
/// node polynomials adds to the end state (units of the tolerance).
fn collocation_error(fr: &Frame, sg: &Surrogate, y: &State) -> f64 {
    let mut low = *sg;
    low.a[M - 1] = nalgebra::SVector::zeros();
    low.xbar[M - 1] = Vector6::zeros();
    finish(&mut low, fr.modes, &fr.xd0);
    let y_low = fr.at_node(&low, M - 1);
    scaled_distance(&y.0, &y_low.0, fr.tol)
}

/// The end of a surrogate as a result: the quaternion normalized, the
/// momentum `(p, l)` restored with `M` at the end's configuration (eq. 32),
/// then the full dynamics there. Returns the state and its derivative, its
/// slow terms into `slow` (the workspace holds them too).
fn end_state(
    model: &Model,
    ws: &mut Workspace,
    t: f64,
    y: &State,
    momentum: &(Vector3<f64>, Vector3<f64>),
    input: &mut dyn JointInput,
    slow: &mut SlowTerms,
) -> Result<(State, StateVec), IntegrationError> {
    let y = projected_end(model, ws, t, y, momentum)?;
    let f = derivative_slow(model, ws, t, &y, input, slow)?;
    Ok((y, f))
}

/// The end `y` of a surrogate made a state: the quaternion normalized,
/// the configuration pass there (`M` into the workspace, which then holds
/// the configuration, not the terms), the momentum `(p, l)` restored with
/// that `M` (eq. 32).
fn projected_end(
    model: &Model,
    ws: &mut Workspace,
    t: f64,
    y: &State,
    momentum: &(Vector3<f64>, Vector3<f64>),
) -> Result<State, IntegrationError> {
    let mut y = *y;
    y.normalize_quaternion();
    if !y.is_finite() {
        return Err(IntegrationError::NonFinite { t });
    }
    // the configuration pass alone (nu = 0 costs no velocity pass)
    assemble_mass_matrix(model, ws.data, &y.configuration());
    ws.terms_at = None;
    Ok(project_momentum(
        &ws.data.mass,
        &y,
        &momentum.0,
        &momentum.1,
    ))
}

/// The slow terms at the end `y` of a surrogate that is not the result
/// (yet): the quaternion normalized and the momentum restored as by
/// [`end_state`], then `M` by the configuration pass, factored, into
/// `slow`; its `C nu` is not computed (NaN): the node iteration that
/// follows takes the end's `C nu` at every node's velocity by the velocity
/// forms at this configuration, with no offset. Returns the state. The
/// workspace holds the configuration, not the terms of `y`: where this end
/// becomes the result, [`derivative_slow`] completes them.
fn end_terms(
    model: &Model,
    ws: &mut Workspace,
    t: f64,
    y: &State,
    momentum: &(Vector3<f64>, Vector3<f64>),
    slow: &mut SlowTerms,
) -> Result<State, IntegrationError> {
    let y = projected_end(model, ws, t, y, momentum)?;
    if !slow.set(&ws.data.mass, &Vector12::from_element(f64::NAN)) {
        return Err(IntegrationError::Dynamics {
            t,
            error: DynamicsError::SingularMass,
        });
    }
    Ok(y)
}

/// `y` with the base velocity `V0 = H0^-1 ([P; L - r0 x P] - Hm xdot)` of the
/// momentum `(p, l)` (eq. 32; `mass`: `M` at the configuration of `y`).
pub fn project_momentum(mass: &Matrix12, y: &State, p: &Vector3<f64>, l: &Vector3<f64>) -> State {
    let xd = y.0.fixed_rows::<6>(19).into_owned();
    let r0 = y.0.fixed_rows::<3>(0).into_owned();
    match base_velocity_for_momentum(mass, &r0, p, l, &xd) {
        Some(v0) if v0.as_slice().iter().all(|v| v.is_finite()) => {
            let mut out = *y;
            out.0.fixed_rows_mut::<6>(13).copy_from(&v0);
            out
        }
        _ => *y,
    }
}

/// One attempted step from `start` over `h` (`modes`: the linear part at the
/// start), keeping the momentum `(P, L about the origin)`.
///
/// The slow terms `M`, `C nu` are evaluated at the step's start, its
/// predicted middle (a configuration pass and a velocity pass) and its end;
/// at the nodes inside they are interpolated in time (`M` and `C nu` by
/// the Lagrange weights, the factor of `M` as the same blend of the
/// Cholesky factors), while the joint input and the elastic force are
/// taken at each node's own state. First the nodes are iterated with the
/// slow terms frozen at the start, then on the lines through the start and
/// the middle; at the end so found `M` is evaluated (the configuration
/// pass, [`end_terms`]); then the nodes are iterated again with the slow
/// terms on the quadratics through the start, the middle and that end,
/// `C nu` as its velocity pass at the end's configuration at each node's
/// velocity plus the interpolated offsets of the start and the middle
/// (the end's own `C nu` enters through that pass alone: no full velocity
/// pass at an end that is not the result). When that moves the end by at
/// most [`END_SETTLED`] the evaluated end, its terms completed, is the
/// result; after a move of at most [`REUSE_SETTLED`] the moved end,
/// evaluated in full, is; else `M` is evaluated at the moved end and the
/// iteration repeats (at most [`MAX_END_EVALUATIONS`]). The error estimate
/// is the larger of the collocation error and the interpolation error of
/// the slow terms
/// (the quadratics against the lines through the ends, weighted by
/// `SLOW_WEIGHT`).
#[allow(clippy::too_many_arguments)]
pub fn step(
    model: &Model,
    ws: &mut Workspace,
    start: &Start,
    modes: &Modes,
    h: f64,
    tol: f64,
    momentum: &(Vector3<f64>, Vector3<f64>),
    input: &mut dyn JointInput,
) -> Result<Attempt, IntegrationError> {
    let t1 = start.t + h;
    let fr = Frame::new(start, modes, h, tol);
    let not_converged = |evaluations, partial, configurations| Attempt {
        y: start.y,
        f: start.f,
        slow: start.slow,
        err: f64::INFINITY,
        evaluations,
        partial,
        configurations,
        converged: false,
        slow_limited: true,
    };
    // the prediction: the slow terms frozen at the start
    let t0 = &start.slow;
    let nu0 = start.y.nu();
    let (pred, mut states, mut partial) = frozen_sweeps(model, ws, &fr, input)?;
    let Some(pred) = pred else {
        return Ok(not_converged(0, partial, 0));
    };
    let gt_mid = g_table(modes, 0.5 * h);
    let at_mid = fr.at(&pred.sg, 0.5 * h, &gt_mid);
    let mut mid = middle(model, ws, &at_mid, t1)?;
    let mut configurations = 1;
    partial += 1;
    // the prediction again, the slow terms on the lines through the start
    // and the middle: `C nu`, and for `M` the line through the factors
    // (`L L^T` as near `M` as `M`'s line, without a factorization per node)
    let mut line = [Vector12::zeros(); M - 1];
    let mut line_chol = [Factor12::NONE; M - 1];
    for n in 0..M - 1 {
        let w = [1.0 - 2.0 * NODES[n + 1], 2.0 * NODES[n + 1]];
        line[n] = t0.bias * w[0] + mid.slow.bias * w[1];
        if !line_chol[n].blend(&[(&t0.chol, w[0]), (&mid.slow.chol, w[1])]) {
            return Err(IntegrationError::NonFinite { t: t1 });
        }
    }
    let (pred2, _) = sweeps(
        model,
        ws,
        &fr,
        Slow::Factors(t0, &line_chol, &line),
        &mut states,
        SWEEP_SETTLED,
        input,
    )?;
    let mut sg = pred2.map_or(pred.sg, |p| p.sg);
    let mut y_raw = states[M - 1];
    let mut evaluations = 0;
    let mut t_end = SlowTerms::NONE;
    let mut nodes = [NodeTerms::NONE; M - 1];
    // the error estimate of a correction whose moved end is the result
    // once evaluated (see REUSE_SETTLED)
    let mut settled: Option<(f64, bool)> = None;
    loop {
        if evaluations >= MAX_END_EVALUATIONS {
            return Ok(not_converged(evaluations, partial, configurations));
        }
        if let Some((err, slow_limited)) = settled {
            let (y, f) = end_state(model, ws, t1, &y_raw, momentum, input, &mut t_end)?;
            evaluations += 1;
            return Ok(Attempt {
                y,
                f,
                slow: t_end,
                err,
                evaluations,
                partial,
                configurations,
                converged: true,
                slow_limited,
            });
        }
        let y = end_terms(model, ws, t1, &y_raw, momentum, &mut t_end)?;
        evaluations += 1;
        // the end's configuration at the start's and the middle's velocities
        let c0 = repeated_velocity_bias(model, ws, &nu0, t1)?;
        let cm = repeated_velocity_bias(model, ws, &mid.y.nu(), t1)?;
        partial += 2;
        let (o0, om) = (t0.bias - c0, mid.slow.bias - cm);
        let zero = Vector12::zeros();
        combined(
            &mut nodes,
            &[(t0, &o0), (&mid.slow, &om), (&t_end, &zero)],
            quadratic,
            true,
            t1,
        )?;
        let (corr, p) = sweeps(
            model,
            ws,
            &fr,
            Slow::Nodes(&nodes),
            &mut states,
            SWEEP_SETTLED,
            input,
        )?;
        partial += p;
        let Some(corr) = corr else {
            return Ok(not_converged(evaluations, partial, configurations));
        };
        let change = scaled_distance(&states[M - 1].0, &y_raw.0, tol);
        let mid_now = fr.at(&corr.sg, 0.5 * h, &gt_mid);
        let mid_change = scaled_distance(&mid_now.0, &mid.y.0, tol);
        if change <= REUSE_SETTLED && mid_change <= MID_SETTLED {
            let e_slow = interpolation_error(
                &fr,
                &corr,
                &states[M - 1],
                &nodes,
                [&t0.mass, &mid.slow.mass, &t_end.mass],
                [&o0, &om],
            );
            let e_coll = collocation_error(&fr, &sg, &y_raw);
            let est = (
                e_coll.max(e_slow * SLOW_WEIGHT),
                e_slow * SLOW_WEIGHT > e_coll,
            );
            if change <= END_SETTLED {
                // the evaluated end is the result: its terms in full
                let f = derivative_slow(model, ws, t1, &y, input, &mut t_end)?;
                partial += 1;
                return Ok(Attempt {
                    y,
                    f,
                    slow: t_end,
                    err: est.0,
                    evaluations,
                    partial,
                    configurations,
                    converged: true,
                    slow_limited: est.1,
                });
            }
            // the moved end, evaluated, is the result: the slow terms there
            // would move it again by about 1e-4 of this move (at most
            // END_SETTLED x 5 at this bound), below what a further sweep
            // resolves
            settled = Some(est);
            y_raw = states[M - 1];
            continue;
        }
        if mid_change > MID_SETTLED {
            mid = middle(model, ws, &mid_now, t1)?;
            configurations += 1;
            partial += 1;
        }
        sg = corr.sg;
        y_raw = states[M - 1];
    }
}

/// A step of one configuration pass (a prediction's, not an
/// integrator's): the nodes iterated with the slow terms frozen at the
/// start; `M` evaluated once at that end; the nodes iterated again with `M`
/// (its factor blended) on the line from the start to that end and `C nu`
/// as the velocity pass at that end's configuration at each node's velocity
/// plus the start's offset to it, shrinking along the line (the velocity
/// dependence is what varies fast along a step: the bending modes' rates);
/// the base velocity of the result restored to the momentum `(P, L)` with
/// `M` of the evaluated end. One configuration pass, the velocity forms
/// there, one velocity by the forms for the offset and one per node and
/// sweep (one sweep on slow motion). Returns the end and its error estimate
/// (units of `tol`): the larger of the collocation error and how far the
/// line moved the end from the frozen one (the error of the line itself,
/// the slow terms' curvature over the step, is a fraction of that move);
/// `None` where a node iteration does not converge.
#[allow(clippy::too_many_arguments)]
pub fn step_linear(
    model: &Model,
    ws: &mut Workspace,
    start: &Start,
    modes: &Modes,
    h: f64,
    tol: f64,
    momentum: &(Vector3<f64>, Vector3<f64>),
    input: &mut dyn JointInput,
) -> Result<Option<(State, f64)>, IntegrationError> {
    let t1 = start.t + h;
    let fr = Frame::new(start, modes, h, tol);
    let t0 = &start.slow;
    let (pred, mut states, _) = frozen_sweeps(model, ws, &fr, input)?;
    if pred.is_none() {
        return Ok(None);
    }
    let y_frozen = states[M - 1];
    let mut t_end = SlowTerms::NONE;
    end_terms(model, ws, t1, &y_frozen, momentum, &mut t_end)?;
    // the workspace holds the end's configuration: C nu there at the
    // start's velocity gives the start's offset
    let c0 = repeated_velocity_bias(model, ws, &start.y.nu(), t1)?;
    let o0 = t0.bias - c0;
    let zero = Vector12::zeros();
    let mut nodes = [NodeTerms::NONE; M - 1];
    let line = |c: f64| [1.0 - c, c, 0.0];
    combined(&mut nodes, &[(t0, &o0), (&t_end, &zero)], line, true, t1)?;
    let slow = Slow::Nodes(&nodes);
    let (corr, _) = sweeps(model, ws, &fr, slow, &mut states, SWEEP_SETTLED, input)?;
    let Some(corr) = corr else {
        return Ok(None);
    };
    let y_raw = states[M - 1];
    let err =
        scaled_distance(&y_raw.0, &y_frozen.0, tol).max(collocation_error(&fr, &corr.sg, &y_raw));
    let mut y = y_raw;
    y.normalize_quaternion();
    let y = project_momentum(&t_end.mass, &y, &momentum.0, &momentum.1);
    Ok(Some((y, err)))
}

/// One attempted step as [`step`], with the full dynamics evaluated at
/// every node of every sweep instead of interpolated slow terms: about
/// three times the evaluations of [`step`] on slow motion, and the higher
/// order where the tolerance is tight or the motion fast (the integrator
/// takes it where [`step`] failed by its slow terms). The error estimate is
/// the collocation error.
#[allow(clippy::too_many_arguments)]
pub fn step_nodes(
    model: &Model,
    ws: &mut Workspace,
    start: &Start,
    modes: &Modes,
    h: f64,
    tol: f64,
    momentum: &(Vector3<f64>, Vector3<f64>),
    input: &mut dyn JointInput,
) -> Result<Attempt, IntegrationError> {
    let fr = Frame::new(start, modes, h, tol);
    let v0 = node_values(&start.y, &start.f);
    let mut vals = [v0; M];
    // prediction: frozen forcing (every node equal to the start)
    let mut sg = fr.build(&vals);
    let mut states = fr.predicted();
    let mut evaluations = 0;
    let mut converged = false;
    let mut slow = SlowTerms::NONE;
    for _ in 0..MAX_SWEEPS {
        for i in 1..M {
            let ti = start.t + NODES[i] * h;
            let f = derivative_slow(model, ws, ti, &states[i], input, &mut slow)?;
            evaluations += 1;
            vals[i] = node_values(&states[i], &f);
        }
        sg = fr.build(&vals);
        let mut change: f64 = 0.0;
        for (i, st) in states.iter_mut().enumerate().skip(1) {
            let next = fr.at_node(&sg, i);
            change = change.max(scaled_distance(&next.0, &st.0, tol));
            *st = next;
        }
        if change <= SWEEP_SETTLED {
            converged = true;
            break;
        }
    }
    let y_raw = fr.at_node(&sg, M - 1);
    let err = collocation_error(&fr, &sg, &y_raw);
    let (y, f) = end_state(model, ws, start.t + h, &y_raw, momentum, input, &mut slow)?;
    Ok(Attempt {
        y,
        f,
        slow,
        err,
        evaluations: evaluations + 1,
        partial: 0,
        configurations: 0,
        converged,
        slow_limited: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn factorial(n: usize) -> f64 {
        (1..=n).fold(1.0, |a, k| a * k as f64)
    }

    #[test]
    fn g_functions_match_closed_forms_and_series() {
        for &mu in &[2.5e6, 1.0e4, 3.0, 0.0, -40.0, -1.0e5] {
            for &s in &[1e-5, 3e-4, 1e-3] {
                let g = g_functions(mu, s);
                // G_n'' = G_(n-2) - ... check the defining identity G_n = s^n/n! - mu G_(n+2)
                for n in 0..NG - 1 {
                    let lhs = g[n];
                    let rhs = s.powi(n as i32) / factorial(n) - mu * g[n + 2];
                    assert!(
                        (lhs - rhs).abs() <= 1e-12 * lhs.abs().max(s.powi(n as i32) / factorial(n)),
                        "mu {mu}, s {s}, n {n}: {lhs} vs {rhs}"
                    );
                }
                if mu > 0.0 {
                    let w = mu.sqrt();
                    assert!((g[0] - (w * s).cos()).abs() < 1e-13);
                }
            }
        }
    }

    #[test]
    fn lagrange_basis_interpolates_the_nodes() {
        let b = lagrange_basis(&NODES);
        for (i, bi) in b.iter().enumerate() {
            for (j, &c) in NODES.iter().enumerate() {
                let v: f64 = (0..M).map(|k| bi[k] * c.powi(k as i32)).sum();
                assert!((v - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14);
            }
        }
    }
}
