//! The robot's ODE for an integrator outside the model (a host tool's
//! solver): the continuous state, its layout and the pure parts of its
//! right-hand side. [`super::simulation::Simulation::set_host_state`] and
//! [`super::simulation::Simulation::host_derivative`] evaluate it with the
//! model's dynamics functions; nothing here integrates.
//!
//! The state `z` (19): `[x (6), xdot (6), r0 (3), quat0 (w, x, y, z) (4)]`,
//! the bending coordinates and their rates, the base centre of mass and the
//! base attitude (body to inertial). The base velocity is no state: at every
//! evaluation it is the one the conserved total momentum gives for the
//! joint rates (eq. 32), so the momentum stays at its start value whatever
//! the host's solver does. The attitude is a quaternion whose rate
//! `quat0_dot = (0, w0) (x) quat0 / 2` (`w0` inertial) is orthogonal to
//! `quat0`, so the exact flow keeps its norm; the model reads it normalized,
//! so a host's slow drift of the norm changes nothing but the norm.

use super::integrate::State;
use super::kinematics::Configuration;
use nalgebra::{Quaternion, SVector, UnitQuaternion, Vector3};

/// Number of continuous states.
pub const NZ: usize = 19;
/// The host's state vector.
pub type HostVec = SVector<f64, NZ>;

/// Offsets of the parts of `z`.
pub const X: usize = 0;
pub const XD: usize = 6;
pub const R0: usize = 12;
pub const QUAT: usize = 15;

/// Why a host state cannot be evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HostError {
    /// The attitude quaternion is (numerically) zero: no attitude.
    ZeroQuaternion { norm: f64 },
    /// A bending angle or rate beyond what the model takes (the step's
    /// divergence bound): the largest `|(a_i, b_i)|` and `|xdot_k|`.
    OutOfRange { x_max: f64, xd_max: f64 },
    /// The base block `H0` of the mass matrix is not positive definite, so
    /// no base velocity has the conserved momentum.
    SingularBaseInertia,
}

impl std::fmt::Display for HostError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            HostError::ZeroQuaternion { norm } => write!(
                f,
                "the base attitude quaternion has norm {norm:e}, too small to give an attitude"
            ),
            HostError::OutOfRange { x_max, xd_max } => write!(
                f,
                "the arm's state is beyond the model's range (largest bending angle {x_max:e} \
                 rad, largest bending rate {xd_max:e} rad/s; the bound is {:e})",
                super::simulation::DIVERGED
            ),
            HostError::SingularBaseInertia => {
                f.write_str("the base momentum matrix H0 is singular")
            }
        }
    }
}

impl std::error::Error for HostError {}

/// Smallest quaternion norm read as an attitude.
const MIN_QUAT_NORM: f64 = 1e-6;

/// The raw attitude quaternion `(w, x, y, z)` of `z`.
pub fn quaternion(z: &HostVec) -> [f64; 4] {
    [z[QUAT], z[QUAT + 1], z[QUAT + 2], z[QUAT + 3]]
}

/// The configuration of `z` (its quaternion normalized), checked against
/// the model's range.
pub fn configuration(z: &HostVec) -> Result<Configuration, HostError> {
    let [w, i, j, k] = quaternion(z);
    let norm = (w * w + i * i + j * j + k * k).sqrt();
    if norm.is_nan() || norm < MIN_QUAT_NORM {
        return Err(HostError::ZeroQuaternion { norm });
    }
    let x = z.fixed_rows::<6>(X).into_owned();
    let xd = z.fixed_rows::<6>(XD).into_owned();
    let x_max = (0..3)
        .map(|s| x[2 * s].hypot(x[2 * s + 1]))
        .fold(0.0, f64::max);
    let xd_max = xd.amax();
    let bound = super::simulation::DIVERGED;
    if !(x_max < bound && xd_max < bound) {
        return Err(HostError::OutOfRange { x_max, xd_max });
    }
    Ok(Configuration {
        r0: z.fixed_rows::<3>(R0).into_owned(),
        q0: UnitQuaternion::from_quaternion(Quaternion::new(w, i, j, k)),
        x,
    })
}

/// The host state of the packed state `y` (its quaternion as it is).
pub fn from_state(y: &State) -> HostVec {
    let s = &y.0;
    let mut z = HostVec::zeros();
    z.fixed_rows_mut::<6>(X).copy_from(&s.fixed_rows::<6>(7));
    z.fixed_rows_mut::<6>(XD).copy_from(&s.fixed_rows::<6>(19));
    z.fixed_rows_mut::<3>(R0).copy_from(&s.fixed_rows::<3>(0));
    z.fixed_rows_mut::<4>(QUAT).copy_from(&s.fixed_rows::<4>(3));
    z
}

/// `(0, w0) (x) q / 2` for the quaternion `q = (w, x, y, z)` as it is
/// (not normalized) and the inertial angular velocity `w0`: orthogonal to
/// `q`, so it keeps `|q|`.
pub fn quaternion_rate(q: &[f64; 4], w0: &Vector3<f64>) -> [f64; 4] {
    let qv = Vector3::new(q[1], q[2], q[3]);
    let v = (w0 * q[0] + w0.cross(&qv)) * 0.5;
    [-0.5 * w0.dot(&qv), v.x, v.y, v.z]
}

/// Nominal magnitudes of the states (for a host's error weights): 1 rad for
/// the bending coordinates, 10 rad/s for their rates (the bending modes'
/// amplitude times frequency under the joint forces of the paper), 1 m for
/// the base position, 1 for the quaternion.
pub fn nominals() -> HostVec {
    let mut n = HostVec::from_element(1.0);
    n.fixed_rows_mut::<6>(XD).fill(10.0);
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternion_rate_is_orthogonal_to_the_quaternion() {
        let q = [0.9, -0.2, 0.3, 0.4];
        let r = quaternion_rate(&q, &Vector3::new(0.3, -1.2, 2.0));
        let dot: f64 = q.iter().zip(&r).map(|(a, b)| a * b).sum();
        assert!(dot.abs() < 1e-15, "{dot}");
    }

    #[test]
    fn a_zero_quaternion_or_a_diverged_arm_is_refused() {
        let mut z = HostVec::zeros();
        assert!(matches!(
            configuration(&z),
            Err(HostError::ZeroQuaternion { .. })
        ));
        z[QUAT] = 2.0;
        let cfg = configuration(&z).unwrap();
        assert_eq!(cfg.q0.w, 1.0);
        z[XD + 2] = 1e7;
        assert!(matches!(
            configuration(&z),
            Err(HostError::OutOfRange { .. })
        ));
    }
}
