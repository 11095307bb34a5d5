//! Control library: attitude helpers, convergence laws and the task
//! trajectory, planner and tracking controller of Tang et al. (2025). Knows
//! nothing about FMI.
//!
//! * [`attitude`]: Hamilton quaternions `(w, x, y, z)` (body to inertial),
//!   modified Rodrigues parameters with the shadow-set switch, `G(sigma)`,
//!   the pose error and its Jacobian `J_e` (paper eqs. 34-40), 3-2-1 Euler
//!   angles.
//! * [`laws`]: convergence laws sharing [`laws::RadialLaw`] /
//!   [`laws::ConvergenceLaw`]: explicit-time (Lemma 1, eq. 56),
//!   predefined-time, finite-time, proportional, and the sliding surfaces of
//!   the tracking controllers (eqs. 63-65, docs/model.md section 7);
//!   [`laws::registry`]: the planning and tracking laws the interface offers,
//!   one row each (name, value, gains, how to build it).
//! * [`trajectory`]: the task: straight-line position and fixed-axis rotation
//!   with trapezoidal velocity profiles.
//!
//! * [`planner`]: the joint-path planner (Section 5, eqs. 56-62) with its own
//!   free-floating kinematic model at zero momentum, and the comparators of
//!   Section 7.1.
//! * [`predictor`]: the state one sample ahead of a late measurement, on
//!   the controller's own robot model (for a Jacobi-order master).
//! * [`sampled`]: the sampled-data controller: the planner and the tracker
//!   at the instants of a fixed sample grid, held in between, with the
//!   one-sample prediction for a late measurement.
//! * [`tracker`]: the model-based sliding-mode tracking controllers (Section 6,
//!   eqs. 63-65, 72) and the comparators of Section 7.2.
//!
//! The planner and the tracker use the robot model ([`crate::model`]); the
//! other modules do not. Both report invalid parameters as a [`SetupError`].

pub mod attitude;
pub mod laws;
pub mod planner;
pub mod predictor;
pub mod sampled;
pub mod tracker;
pub mod trajectory;

use crate::model::params::ParamError;
use laws::LawError;
use std::fmt;

pub use crate::model::coords::Coords;

/// Why a part of the controller (the planner or the tracker) cannot be set
/// up from its parameters: the part of [`planner::PlannerError`] and
/// [`tracker::TrackerError`] they share.
#[derive(Clone, Debug, PartialEq)]
pub enum SetupError {
    /// A robot parameter is invalid.
    Model(ParamError),
    /// A law's gain is invalid (name as in docs/interface.md).
    Law(LawError),
    /// A parameter outside its range: (name, value).
    Param(&'static str, f64),
    /// Parameters valid one by one that do not go together (the reason).
    Combination(&'static str),
}

impl SetupError {
    /// The message, for the part named `part` (`"planner"`, `"tracker"`).
    pub(crate) fn write(&self, part: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Model(e) => write!(f, "the {part}'s robot model: {e}"),
            Self::Law(e) => write!(f, "{part} {e}"),
            Self::Param(n, v) => write!(
                f,
                "{part} parameter {n} = {} is out of range",
                crate::fmtnum::Num(*v)
            ),
            Self::Combination(why) => {
                write!(f, "the {part}'s parameters do not go together: {why}")
            }
        }
    }
}

impl From<LawError> for SetupError {
    fn from(e: LawError) -> Self {
        Self::Law(e)
    }
}
impl From<ParamError> for SetupError {
    fn from(e: ParamError) -> Self {
        Self::Model(e)
    }
}
