//! Control library: attitude helpers, convergence laws and the task
//! trajectory of Tang et al. (2025). Knows nothing about FMI and does not
//! depend on the robot model.
//!
//! * [`attitude`]: Hamilton quaternions `(w, x, y, z)` (body to inertial),
//!   modified Rodrigues parameters with the shadow-set switch, `G(sigma)`,
//!   the pose error and its Jacobian `J_e` (paper eqs. 34-40), 3-2-1 Euler
//!   angles.
//! * [`laws`]: convergence laws sharing [`laws::RadialLaw`] /
//!   [`laws::ConvergenceLaw`]: explicit-time (Lemma 1, eq. 56),
//!   predefined-time, finite-time, proportional, and the sliding surfaces of
//!   the tracking controllers (eqs. 63-65, MODEL-NOTES.md section 7).
//! * [`trajectory`]: the task: straight-line position and fixed-axis rotation
//!   with trapezoidal velocity profiles.
//!
//! The planner and the tracking controller, which need the robot model, are
//! built on top of these elsewhere.

pub mod attitude;
pub mod laws;
pub mod trajectory;
