//! A run of a [`Simulation`](super::simulation::Simulation) as it is
//! reported: its integrator (the [`fmt::Display`] of [`Settings`]), a failed
//! step ([`StepFailure`]) and the integrator's work summed over the steps
//! ([`RunStats`]). Numbers print in the shortest form that reads back
//! exactly ([`Num`]).

use super::integrate::{IntegrationError, Settings, Solver, Stats};
use super::simulation::StepError;
use crate::fmtnum::Num;
use std::fmt;

impl fmt::Display for Settings {
    /// The method, its `solver` value and `h_max` (and `tol` for the
    /// error-controlled methods).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let h_max = Num(self.h_max);
        match self.solver {
            Solver::Euler => write!(f, "explicit Euler (solver = 1) at h_max = {h_max} s"),
            Solver::Rk4 => write!(f, "RK4 (solver = 2) at h_max = {h_max} s"),
            Solver::Adaptive => write!(
                f,
                "the adaptive Dormand-Prince 5(4) solver (solver = 3) with h_max = {h_max} s, tol = {}",
                Num(self.tol)
            ),
            Solver::Modal => write!(
                f,
                "modal collocation (solver = 4) with h_max = {h_max} s, tol = {}",
                Num(self.tol)
            ),
        }
    }
}

/// `n` and `what`, plural unless `n` is 1.
struct Count(u64, &'static str);

impl fmt::Display for Count {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = if self.0 == 1 { "" } else { "s" };
        write!(f, "{} {}{s}", self.0, self.1)
    }
}

/// What to try when the state runs away.
const DIVERGED_HINT: &str =
    "try a smaller h_max, or the adaptive solver (solver = 3), and check the inputs tau and d";

/// A failed [`Simulation::step`](super::simulation::Simulation::step) from
/// `t` (s) with `settings`: its message says what happened, when, with which
/// integrator, and what to try.
#[derive(Clone, Debug, PartialEq)]
pub struct StepFailure {
    pub error: StepError,
    pub settings: Settings,
    pub t: f64,
}

impl fmt::Display for StepFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let solver = &self.settings;
        match self.error {
            StepError::Integration(ref e) => write_integration(f, e, solver),
            StepError::Diverged { x_max, nu_max } => write!(
                f,
                "the state diverged (largest bending angle {} rad, largest generalized speed {}) with {solver}; the values stay those at t = {} s; {DIVERGED_HINT}",
                Num(x_max),
                Num(nu_max),
                Num(self.t)
            ),
        }
    }
}

impl std::error::Error for StepFailure {}

/// The message of a failed integration over the step with `solver`.
fn write_integration(
    f: &mut fmt::Formatter<'_>,
    e: &IntegrationError,
    solver: &Settings,
) -> fmt::Result {
    match *e {
        IntegrationError::NonFinite { t } => write!(
            f,
            "the state became NaN or infinite (diverged) at t = {} s with {solver}; {DIVERGED_HINT}",
            Num(t)
        ),
        IntegrationError::Dynamics { t, error } => write!(
            f,
            "{error} at t = {} s with {solver}, the state has probably diverged; {DIVERGED_HINT}",
            Num(t)
        ),
        IntegrationError::StepSizeCollapse { t, h } => write!(
            f,
            "the internal step size collapsed to {} s at t = {} s with {solver}: the motion is too fast for this tolerance or diverged; try a larger tol or a shorter communication step, and check the inputs tau and d",
            Num(h),
            Num(t)
        ),
        IntegrationError::TooManySteps { needed, max_steps } => write!(
            f,
            "the communication step needs {} internal steps with {solver}, more than the internal step limit of {max_steps}; use a shorter communication step or a larger h_max",
            Num(needed)
        ),
        IntegrationError::BadStep { h } => write!(
            f,
            "the step size {} s is not positive and finite ({solver}); use a positive, finite communication step and h_max",
            Num(h)
        ),
    }
}

/// The integrator's work summed over the steps of a run (communication
/// steps, for an FMU).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunStats {
    /// Steps done.
    pub comm_steps: u64,
    /// Internal steps accepted and rejected, and full evaluations of the
    /// dynamics.
    pub steps: u64,
    pub rejected: u64,
    pub evaluations: u64,
    /// Velocity passes and configuration passes alone ([`Stats`]).
    pub partial: u64,
    pub configurations: u64,
    /// The most internal steps (accepted and rejected) of one step, and the
    /// time (s) that step started from.
    pub busiest: u64,
    pub busiest_t: f64,
    /// End of the last step (s).
    pub t_end: f64,
}

impl RunStats {
    /// Counts the step from `t` over `h` (s) that took `s`.
    pub fn add(&mut self, t: f64, h: f64, s: &Stats) {
        self.comm_steps += 1;
        self.steps += s.steps;
        self.rejected += s.rejected;
        self.evaluations += s.evaluations;
        self.partial += s.partial;
        self.configurations += s.configurations;
        let tried = s.steps + s.rejected;
        if tried > self.busiest {
            self.busiest = tried;
            self.busiest_t = t;
        }
        self.t_end = t + h;
    }

    /// The summary of the run that started at `t_start` (s).
    pub fn summary(&self, t_start: f64) -> String {
        if self.comm_steps == 0 {
            return format!(
                "no communication step since the initialization at t = {} s",
                Num(t_start)
            );
        }
        format!(
            "{} from t = {} s to {} s: {} ({:.2} per communication step), \
             {} rejected, {} evaluations of the dynamics ({:.2} per communication step; \
             besides, {} velocity passes and {} configuration passes alone); the most in one \
             communication step: {}, rejected ones included, in the one from t = {} s",
            Count(self.comm_steps, "communication step"),
            Num(t_start),
            Num(self.t_end),
            Count(self.steps, "internal step"),
            self.steps as f64 / self.comm_steps as f64,
            self.rejected,
            self.evaluations,
            self.evaluations as f64 / self.comm_steps as f64,
            self.partial,
            self.configurations,
            Count(self.busiest, "internal step"),
            Num(self.busiest_t)
        )
    }
}
