//! Time integration of the full free-floating state: explicit Euler (the
//! paper's ode1), classic RK4, and the embedded Dormand-Prince 5(4) pair with
//! error control.
//!
//! The state, its derivative and the settings are those of [`super::ode`]
//! (re-exported here); the modal method is [`super::modal`]. The quaternion
//! is renormalized after each internal step. Open loop, the stiff bending
//! modes (about 1.6e3 rad/s) make explicit Euler unstable at any practical
//! step and limit RK4 to about 1 ms; the adaptive method resolves them to
//! its tolerance.

use super::dynamics::assemble_mass_matrix;
use super::modal;
use super::momentum::momentum;
pub use super::ode::{
    derivative, IntegrationError, JointInput, Settings, Solver, State, StateVec, Stats, Workspace,
    NY,
};
use super::ode::{derivative_slow, SlowTerms};
use super::robot::Model;

fn checked(y: State, t: f64) -> Result<State, IntegrationError> {
    if y.is_finite() {
        Ok(y)
    } else {
        Err(IntegrationError::NonFinite { t })
    }
}

/// One step of a fixed-step method from `y` at `t` over `h`: explicit Euler
/// `y + h k1`, or classic RK4 `y + (k1 + 2 k2 + 2 k3 + k4) h/6`; then the
/// base quaternion is renormalized.
fn fixed_step(
    solver: Solver,
    model: &Model,
    ws: &mut Workspace,
    t: f64,
    y: &State,
    h: f64,
    input: &mut dyn JointInput,
) -> Result<State, IntegrationError> {
    let k1 = derivative(model, ws, t, y, input)?;
    let mut out = if solver == Solver::Euler {
        State(y.0 + k1 * h)
    } else {
        // the derivative at the half step along the slope `k`
        let mut mid = |k| derivative(model, ws, t + 0.5 * h, &State(y.0 + k * (0.5 * h)), input);
        let k2 = mid(k1)?;
        let k3 = mid(k2)?;
        let k4 = derivative(model, ws, t + h, &State(y.0 + k3 * h), input)?;
        State(y.0 + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0))
    };
    out.normalize_quaternion();
    checked(out, t + h)
}

// Dormand-Prince 5(4) tableau (Dormand & Prince 1980).
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights minus fourth-order weights (error estimate).
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// One attempted Dormand-Prince step: the fifth-order result and the error norm
/// (RMS of the error over `tol (1 + max(|y|, |y_new|))`). The last stage is
/// evaluated at the fifth-order result (first same as last when the
/// normalization moves no bit).
fn dp_step(
    model: &Model,
    ws: &mut Workspace,
    t: f64,
    y: &State,
    h: f64,
    tol: f64,
    input: &mut dyn JointInput,
) -> Result<(State, f64), IntegrationError> {
    let mut k = [StateVec::zeros(); 7];
    k[0] = derivative(model, ws, t, y, input)?;
    for s in 1..7 {
        let mut ys = y.0;
        for (j, kj) in k.iter().enumerate().take(s) {
            if A[s][j] != 0.0 {
                ys += kj * (h * A[s][j]);
            }
        }
        k[s] = derivative(model, ws, t + C[s] * h, &State(ys), input)?;
    }
    let mut y5 = y.0;
    let mut err = StateVec::zeros();
    for s in 0..6 {
        if A[6][s] != 0.0 {
            y5 += k[s] * (h * A[6][s]);
        }
    }
    for s in 0..7 {
        if E[s] != 0.0 {
            err += k[s] * (h * E[s]);
        }
    }
    let mut sum = 0.0;
    for i in 0..NY {
        let sc = tol * (1.0 + y.0[i].abs().max(y5[i].abs()));
        sum += (err[i] / sc).powi(2);
    }
    let norm = (sum / NY as f64).sqrt();
    Ok((State(y5), norm))
}

/// The first internal step of an error-controlled call: the proposal carried
/// from the last call (`default` when there is none), at most `h_max`; an
/// error at once when `h` needs more than `max_steps` steps of `h_max`.
fn first_step_size(
    h: f64,
    settings: &Settings,
    h_adapt: f64,
    default: f64,
) -> Result<f64, IntegrationError> {
    let needed = (h / settings.h_max - 1e-9).ceil();
    if needed.is_nan() || needed > settings.max_steps as f64 {
        return Err(IntegrationError::TooManySteps {
            needed,
            max_steps: settings.max_steps,
        });
    }
    Ok(if h_adapt > 0.0 { h_adapt } else { default }.min(settings.h_max))
}

/// The next attempt of an error-controlled call at `tc` with proposal `hc`:
/// its size (the rest of the call when that is within `hc`) and whether it
/// is the last; an error when the step limit is reached or the size collapses.
fn next_step(
    stats: &Stats,
    settings: &Settings,
    tc: f64,
    t_end: f64,
    hc: f64,
) -> Result<(f64, bool), IntegrationError> {
    if stats.steps + stats.rejected >= settings.max_steps {
        return Err(IntegrationError::TooManySteps {
            needed: (stats.steps + stats.rejected + 1) as f64,
            max_steps: settings.max_steps,
        });
    }
    let last = t_end - tc <= hc * (1.0 + 1e-12);
    let hs = if last { t_end - tc } else { hc };
    if hs <= 16.0 * f64::EPSILON * tc.abs().max(1.0) && !last {
        return Err(IntegrationError::StepSizeCollapse { t: tc, h: hs });
    }
    Ok((hs, last))
}

/// Counts an accepted step of `hs` (error norm `err`, tried as `hc`) and
/// returns the next trial size `min(hs grow_factor(err), h_max)`, which
/// also becomes the next call's first-step `proposal` unless this was a
/// short last step (`last` and `hs < hc/2`).
fn accepted(
    stats: &mut Stats,
    err: f64,
    hs: f64,
    hc: f64,
    last: bool,
    h_max: f64,
    proposal: &mut f64,
) -> f64 {
    stats.steps += 1;
    let hn = (hs * grow_factor(err)).min(h_max);
    if !last || hs >= 0.5 * hc {
        *proposal = hn;
    }
    hn
}

/// Step-size factor after an accepted step with error norm `err` (both
/// error-controlled methods' estimates are of local order 5).
fn grow_factor(err: f64) -> f64 {
    if err == 0.0 {
        5.0
    } else {
        (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
    }
}

/// Step-size factor after a rejected step (`usable`: the error norm means
/// something; else a fixed cut).
fn shrink_factor(err: f64, usable: bool) -> f64 {
    if usable && err.is_finite() {
        (0.9 * err.powf(-0.2)).clamp(0.1, 0.9)
    } else if usable {
        0.1
    } else {
        0.5
    }
}

/// Advances `y` from `t` over `h`. `h_adapt` carries the error-controlled
/// methods' step-size proposal from call to call (ignored by fixed-step
/// methods; `0` lets them choose). `ws`: the workspace and the state whose
/// terms it holds ([`Workspace`]), which the call keeps up to date. On
/// error `y` and `h_adapt` are unchanged.
#[allow(clippy::too_many_arguments)]
pub fn integrate(
    model: &Model,
    ws: &mut Workspace,
    y: &mut State,
    t: f64,
    h: f64,
    settings: &Settings,
    h_adapt: &mut f64,
    input: &mut dyn JointInput,
) -> Result<Stats, IntegrationError> {
    if !(h > 0.0 && h.is_finite()) {
        return Err(IntegrationError::BadStep { h });
    }
    let mut stats = Stats::default();
    let mut cur = *y;
    match settings.solver {
        Solver::Euler | Solver::Rk4 => {
            let needed = (h / settings.h_max - 1e-9).ceil().max(1.0);
            if needed.is_nan() || needed > settings.max_steps as f64 {
                return Err(IntegrationError::TooManySteps {
                    needed,
                    max_steps: settings.max_steps,
                });
            }
            let n = needed as u64;
            let hs = h / n as f64;
            for i in 0..n {
                let ti = t + i as f64 * hs;
                cur = fixed_step(settings.solver, model, ws, ti, &cur, hs, input)?;
                stats.steps += 1;
            }
            stats.evaluations = stats.steps
                * if settings.solver == Solver::Euler {
                    1
                } else {
                    4
                };
        }
        Solver::Adaptive => {
            // steps never exceed h_max: refuse at once what cannot fit
            let t_end = t + h;
            let mut tc = t;
            let mut hc = first_step_size(h, settings, *h_adapt, settings.h_max.min(1e-4))?;
            let mut proposal = hc;
            while tc < t_end {
                let (hs, last) = next_step(&stats, settings, tc, t_end, hc)?;
                let (ynew, err) = dp_step(model, ws, tc, &cur, hs, settings.tol, input)?;
                stats.evaluations += 6;
                if err.is_finite() && err <= 1.0 {
                    let mut ynew = ynew;
                    ynew.normalize_quaternion();
                    cur = checked(ynew, tc + hs)?;
                    tc = if last { t_end } else { tc + hs };
                    hc = accepted(&mut stats, err, hs, hc, last, settings.h_max, &mut proposal);
                } else {
                    stats.rejected += 1;
                    let fac = shrink_factor(err, true);
                    hc = hs * fac;
                    if hc <= 16.0 * f64::EPSILON * tc.abs().max(1.0) {
                        return Err(IntegrationError::StepSizeCollapse { t: tc, h: hc });
                    }
                }
            }
            *h_adapt = proposal;
        }
        Solver::Modal => {
            let t_end = t + h;
            let mut tc = t;
            let mut hc = first_step_size(h, settings, *h_adapt, settings.h_max)?;
            let mut proposal = hc;
            // the start: `M` at its configuration (held, or by the
            // configuration pass), the momentum every step is projected
            // back onto (no external force acts), then the derivative at the
            // projected state (from the held terms when the projection moved
            // no bit)
            let cfg = cur.configuration();
            if !ws.terms_at.is_some_and(|at| at.same_point(&cur)) {
                assemble_mass_matrix(model, ws.data, &cfg);
                ws.terms_at = None;
            }
            let momentum_ref = settings
                .momentum
                .unwrap_or_else(|| momentum(&ws.data.mass, &cfg.r0, &cur.nu()));
            cur = modal::project_momentum(&ws.data.mass, &cur, &momentum_ref.0, &momentum_ref.1);
            let held = ws.terms_at.is_some_and(|at| at.same_point(&cur));
            let mut slow = SlowTerms::NONE;
            let f0 = derivative_slow(model, ws, tc, &cur, input, &mut slow)?;
            if !held {
                stats.evaluations += 1;
            }
            let mut start = modal::Start {
                t: tc,
                y: cur,
                f: f0,
                slow,
            };
            let mut modes = modal::modes_factored(model, &start.slow.chol, tc, &cfg, input)?;
            // once a step failed by its interpolated slow terms (a tight
            // tolerance, fast motion), the rest of the call evaluates them
            // at every node
            let mut nodes = false;
            while tc < t_end {
                let (hs, last) = next_step(&stats, settings, tc, t_end, hc)?;
                let (tol, mref) = (settings.tol, &momentum_ref);
                let mut att = if nodes {
                    modal::step_nodes(model, ws, &start, &modes, hs, tol, mref, input)?
                } else {
                    modal::step(model, ws, &start, &modes, hs, tol, mref, input)?
                };
                if !nodes && att.slow_limited && !(att.converged && att.err <= 1.0) {
                    count(&mut stats, &att);
                    nodes = true;
                    att = modal::step_nodes(model, ws, &start, &modes, hs, tol, mref, input)?;
                }
                count(&mut stats, &att);
                let err = att.err;
                if att.converged && err.is_finite() && err <= 1.0 {
                    tc = if last { t_end } else { tc + hs };
                    // the end (momentum restored, its dynamics evaluated)
                    // starts the next step
                    cur = att.y;
                    start = modal::Start {
                        t: tc,
                        y: cur,
                        f: att.f,
                        slow: att.slow,
                    };
                    hc = accepted(&mut stats, err, hs, hc, last, settings.h_max, &mut proposal);
                    if tc < t_end {
                        let cfg = cur.configuration();
                        modes = modal::modes_factored(model, &start.slow.chol, tc, &cfg, input)?;
                    }
                } else {
                    stats.rejected += 1;
                    let fac = shrink_factor(err, att.converged);
                    hc = hs * fac;
                    if hc <= 16.0 * f64::EPSILON * tc.abs().max(1.0) {
                        return Err(IntegrationError::StepSizeCollapse { t: tc, h: hc });
                    }
                }
            }
            *h_adapt = proposal;
        }
    }
    *y = cur;
    Ok(stats)
}

/// Adds the dynamics work of a modal attempt to `stats`.
fn count(stats: &mut Stats, att: &modal::Attempt) {
    stats.evaluations += att.evaluations;
    stats.partial += att.partial;
    stats.configurations += att.configurations;
}
