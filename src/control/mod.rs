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
//!   the tracking controllers (eqs. 63-65, docs/model.md section 7).
//! * [`trajectory`]: the task: straight-line position and fixed-axis rotation
//!   with trapezoidal velocity profiles.
//!
//! * [`planner`]: the joint-path planner (Section 5, eqs. 56-62) with its own
//!   free-floating kinematic model at zero momentum, and the comparators of
//!   Section 7.1.
//! * [`predictor`]: the state one sample ahead of a late measurement, on
//!   the controller's own robot model (for a Jacobi-order master).
//! * [`tracker`]: the model-based sliding-mode tracking controllers (Section 6,
//!   eqs. 63-65, 72) and the comparators of Section 7.2.
//!
//! The planner and the tracker use the robot model ([`crate::model`]); the
//! other modules do not.

pub mod attitude;
pub mod laws;
pub mod planner;
pub mod predictor;
pub mod tracker;
pub mod trajectory;
