//! Task trajectory of the end effector (paper Section 7; docs/interface.md
//! `task.*`; docs/model.md section 6: a 10 s move with 2 s ramps).
//!
//! From a start pose `(p0, q0)` to a goal pose `(pg, qg)` over
//! `[t0, t0 + T]`, both parts following one trapezoidal profile
//! `s(t) in [0, 1]` with acceleration phases of `ta = accel_frac * T` at each
//! end and constant speed between:
//!
//! ```text
//! s_dot_max = 1 / (T (1 - accel_frac)),  s_ddot = +-s_dot_max / ta  in the ramps
//! p(t) = p0 + s(t) (pg - p0)
//! q(t) = q0 (x) exp(s(t) theta u / 2)          u, theta: axis, angle of q0^-1 (x) qg
//! omega(t) = s_dot(t) theta R(q0) u,  omega_dot(t) = s_ddot(t) theta R(q0) u     (inertial)
//! ```
//!
//! The rotation is about the one fixed axis of the relative rotation
//! `q0^-1 (x) qg` (body axis `u`, inertial axis `R(q0) u`, which stays fixed
//! while the body turns about it), taking the shorter way (`theta <= pi`;
//! exactly at `pi` the sign of `qg` as given decides). Quaternions are
//! Hamilton `(w, x, y, z)`, body to inertial (see [`super::attitude`]); the
//! sampled quaternion is continuous in time and ends at `+qg` or `-qg`, not
//! necessarily with `w >= 0` (apply [`super::attitude::positive_w`] for the
//! interface). Before `t0` the start pose at rest, after `t0 + T` the goal
//! pose at rest; a `NaN` time gives the start pose at rest.
//!
//! Units: m, m/s, m/s^2, rad/s, rad/s^2, s.

use super::attitude::{normalize, AttitudeError};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use std::fmt;

/// Invalid task trajectory input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrajectoryError {
    /// `T` is not finite and positive.
    Duration(f64),
    /// `accel_frac` is not in `(0, 0.5]`.
    AccelFrac(f64),
    /// A position or `t0` is not finite (the name of the offending input).
    NonFinite(&'static str),
    /// A quaternion cannot be normalized (the name of the offending input).
    Quaternion(&'static str, AttitudeError),
}

impl fmt::Display for TrajectoryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrajectoryError::Duration(t) => write!(
                f,
                "task duration T = {}: expected a finite T > 0",
                crate::fmtnum::Num(*t)
            ),
            TrajectoryError::AccelFrac(a) => write!(
                f,
                "accel_frac = {}: expected 0 < accel_frac <= 0.5",
                crate::fmtnum::Num(*a)
            ),
            TrajectoryError::NonFinite(n) => write!(f, "{n} is not finite"),
            TrajectoryError::Quaternion(n, e) => write!(f, "{n}: {e}"),
        }
    }
}

impl std::error::Error for TrajectoryError {}

/// Normalized trapezoidal profile `s(tau)`, `tau in [0, T]`, from 0 to 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrapezoidProfile {
    duration: f64,
    ta: f64,
    vmax: f64,
    amax: f64,
}

impl TrapezoidProfile {
    /// `T > 0` (s), `0 < accel_frac <= 0.5` (`0.5`: triangular profile).
    pub fn new(duration: f64, accel_frac: f64) -> Result<Self, TrajectoryError> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(TrajectoryError::Duration(duration));
        }
        if !(accel_frac > 0.0 && accel_frac <= 0.5) {
            return Err(TrajectoryError::AccelFrac(accel_frac));
        }
        let ta = accel_frac * duration;
        let vmax = 1.0 / (duration * (1.0 - accel_frac));
        Ok(TrapezoidProfile {
            duration,
            ta,
            vmax,
            amax: vmax / ta,
        })
    }
    /// `T` (s)
    pub fn duration(&self) -> f64 {
        self.duration
    }
    /// Length of each ramp `accel_frac * T` (s).
    pub fn ramp_time(&self) -> f64 {
        self.ta
    }
    /// Peak rate `1 / (T (1 - accel_frac))` (1/s).
    pub fn peak_rate(&self) -> f64 {
        self.vmax
    }
    /// Ramp acceleration `peak_rate / (accel_frac T)` (1/s^2).
    pub fn accel(&self) -> f64 {
        self.amax
    }
    /// `(s, s_dot, s_ddot)` at local time `tau` (s); `(0, 0, 0)` for `tau <= 0`
    /// or `NaN`, `(1, 0, 0)` for `tau >= T`. `s_ddot` jumps at the phase
    /// boundaries and takes the value of the phase that starts there.
    pub fn eval(&self, tau: f64) -> (f64, f64, f64) {
        let (t, ta, v, a) = (self.duration, self.ta, self.vmax, self.amax);
        if tau.is_nan() || tau <= 0.0 {
            (0.0, 0.0, 0.0)
        } else if tau >= t {
            (1.0, 0.0, 0.0)
        } else if tau < ta {
            (0.5 * a * tau * tau, a * tau, a)
        } else if tau < t - ta {
            (0.5 * a * ta * ta + v * (tau - ta), v, 0.0)
        } else {
            let r = t - tau;
            (1.0 - 0.5 * a * r * r, a * r, -a)
        }
    }
}

/// Desired end-effector state at one time (inertial frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskSample {
    /// position (m)
    pub p: Vector3<f64>,
    /// velocity (m/s)
    pub v: Vector3<f64>,
    /// acceleration (m/s^2)
    pub a: Vector3<f64>,
    /// attitude, body to inertial, continuous in time (sign not normalized)
    pub q: UnitQuaternion<f64>,
    /// angular velocity, inertial frame (rad/s)
    pub w: Vector3<f64>,
    /// angular acceleration, inertial frame (rad/s^2)
    pub dw: Vector3<f64>,
}

/// Straight-line, fixed-axis task trajectory with trapezoidal profiles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskTrajectory {
    p0: Vector3<f64>,
    pg: Vector3<f64>,
    q0: UnitQuaternion<f64>,
    /// goal quaternion with the sign reached continuously from `q0`
    q_end: UnitQuaternion<f64>,
    /// rotation axis in the start body frame (zero if no rotation)
    axis_body: Vector3<f64>,
    /// rotation axis in the inertial frame (zero if no rotation)
    axis_inertial: Vector3<f64>,
    angle: f64,
    t0: f64,
    profile: TrapezoidProfile,
}

impl TaskTrajectory {
    /// Trajectory from `(p0, q0)` at `t0` to `(pg, qg)` at `t0 + duration`.
    /// Quaternions `(w, x, y, z)` need not be normalized (they are normalized
    /// here); errors for non-finite inputs, a zero quaternion, `duration <= 0`
    /// or `accel_frac` outside `(0, 0.5]`.
    pub fn new(
        p0: Vector3<f64>,
        q0: &Quaternion<f64>,
        pg: Vector3<f64>,
        qg: &Quaternion<f64>,
        t0: f64,
        duration: f64,
        accel_frac: f64,
    ) -> Result<Self, TrajectoryError> {
        if p0.iter().any(|v| !v.is_finite()) {
            return Err(TrajectoryError::NonFinite("p0"));
        }
        if pg.iter().any(|v| !v.is_finite()) {
            return Err(TrajectoryError::NonFinite("pg"));
        }
        if !t0.is_finite() {
            return Err(TrajectoryError::NonFinite("t0"));
        }
        let profile = TrapezoidProfile::new(duration, accel_frac)?;
        let q0 = normalize(q0).map_err(|e| TrajectoryError::Quaternion("q0", e))?;
        let mut qg = normalize(qg).map_err(|e| TrajectoryError::Quaternion("qg", e))?;
        let mut rel = q0.inverse() * qg;
        if rel.w < 0.0 {
            // the shorter way: -qg is the same goal attitude
            rel = UnitQuaternion::new_unchecked(-rel.into_inner());
            qg = UnitQuaternion::new_unchecked(-qg.into_inner());
        }
        let v = rel.imag();
        let sn = v.norm();
        let (axis_body, angle) = if sn > 0.0 {
            (v / sn, 2.0 * sn.atan2(rel.w))
        } else {
            (Vector3::zeros(), 0.0)
        };
        let axis_inertial = q0 * axis_body;
        Ok(TaskTrajectory {
            p0,
            pg,
            q0,
            q_end: qg,
            axis_body,
            axis_inertial,
            angle,
            t0,
            profile,
        })
    }

    /// Desired state at time `t` (s).
    pub fn sample(&self, t: f64) -> TaskSample {
        let (s, sd, sdd) = self.profile.eval(t - self.t0);
        let d = self.pg - self.p0;
        let (p, q) = if s == 0.0 {
            (self.p0, self.q0)
        } else if s == 1.0 {
            (self.pg, self.q_end)
        } else {
            let half = 0.5 * s * self.angle;
            let step = UnitQuaternion::new_unchecked(Quaternion::from_parts(
                half.cos(),
                self.axis_body * half.sin(),
            ));
            (self.p0 + d * s, self.q0 * step)
        };
        TaskSample {
            p,
            v: d * sd,
            a: d * sdd,
            q,
            w: self.axis_inertial * (sd * self.angle),
            dw: self.axis_inertial * (sdd * self.angle),
        }
    }

    /// The velocity profile.
    pub fn profile(&self) -> &TrapezoidProfile {
        &self.profile
    }
    /// Start time `t0` (s).
    pub fn t0(&self) -> f64 {
        self.t0
    }
    /// End time `t0 + T` (s).
    pub fn t_end(&self) -> f64 {
        self.t0 + self.profile.duration
    }
    /// Start pose `(p0, q0)` (normalized).
    pub fn start(&self) -> (Vector3<f64>, UnitQuaternion<f64>) {
        (self.p0, self.q0)
    }
    /// Goal pose `(pg, +-qg)`, with the sign the trajectory ends at.
    pub fn goal(&self) -> (Vector3<f64>, UnitQuaternion<f64>) {
        (self.pg, self.q_end)
    }
    /// Straight-line distance `||pg - p0||` (m).
    pub fn distance(&self) -> f64 {
        (self.pg - self.p0).norm()
    }
    /// Rotation angle, in `[0, pi]` (rad).
    pub fn angle(&self) -> f64 {
        self.angle
    }
    /// Unit rotation axis in the inertial frame (zero if `angle == 0`).
    pub fn axis(&self) -> Vector3<f64> {
        self.axis_inertial
    }
    /// Peak linear speed `distance / (T (1 - accel_frac))` (m/s).
    pub fn peak_speed(&self) -> f64 {
        self.distance() * self.profile.vmax
    }
    /// Peak angular speed `angle / (T (1 - accel_frac))` (rad/s).
    pub fn peak_angular_speed(&self) -> f64 {
        self.angle * self.profile.vmax
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    /// Quaternion from `(w, x, y, z)`.
    fn quat_wxyz(w: f64, x: f64, y: f64, z: f64) -> Quaternion<f64> {
        Quaternion::new(w, x, y, z)
    }

    fn rotation_matrix(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
        q.to_rotation_matrix().into_inner()
    }

    fn paper_task() -> TaskTrajectory {
        // Table 2 start pose, docs/interface.md task defaults
        TaskTrajectory::new(
            Vector3::new(1.031, 0.701, 0.880),
            &quat_wxyz(0.362, -0.669, 0.649, 0.0),
            Vector3::new(0.85, 0.48, 0.38),
            &quat_wxyz(0.22, -0.67, 0.71, 0.0),
            0.5,
            10.0,
            0.2,
        )
        .unwrap()
    }

    /// a task whose goal quaternion is given with the far sign, rotating by
    /// more than 90 deg
    fn far_sign_task() -> TaskTrajectory {
        TaskTrajectory::new(
            Vector3::new(0.0, 0.0, 0.0),
            &quat_wxyz(0.9, 0.1, -0.3, 0.2),
            Vector3::new(-1.0, 2.0, 0.5),
            &quat_wxyz(-0.2, 0.5, 0.7, -0.4),
            -1.0,
            4.0,
            0.5,
        )
        .unwrap()
    }

    fn rot_dist(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
        (rotation_matrix(a) - rotation_matrix(b)).amax()
    }

    #[test]
    fn rejects_bad_inputs() {
        let q = quat_wxyz(1.0, 0.0, 0.0, 0.0);
        let z = Vector3::zeros();
        let mk = |p0: Vector3<f64>, q0: Quaternion<f64>, t0: f64, tt: f64, f: f64| {
            TaskTrajectory::new(p0, &q0, z, &q, t0, tt, f)
        };
        assert_eq!(mk(z, q, 0.0, 0.0, 0.2), Err(TrajectoryError::Duration(0.0)));
        assert!(matches!(
            mk(z, q, 0.0, f64::NAN, 0.2),
            Err(TrajectoryError::Duration(_))
        ));
        assert!(matches!(
            mk(z, q, 0.0, f64::INFINITY, 0.2),
            Err(TrajectoryError::Duration(_))
        ));
        assert_eq!(
            mk(z, q, 0.0, 1.0, 0.0),
            Err(TrajectoryError::AccelFrac(0.0))
        );
        assert_eq!(
            mk(z, q, 0.0, 1.0, 0.6),
            Err(TrajectoryError::AccelFrac(0.6))
        );
        assert!(matches!(
            mk(z, q, 0.0, 1.0, f64::NAN),
            Err(TrajectoryError::AccelFrac(_))
        ));
        assert!(mk(z, q, 0.0, 1.0, 0.5).is_ok());
        assert_eq!(
            mk(z, q, f64::NAN, 1.0, 0.2),
            Err(TrajectoryError::NonFinite("t0"))
        );
        assert_eq!(
            mk(Vector3::new(f64::NAN, 0.0, 0.0), q, 0.0, 1.0, 0.2),
            Err(TrajectoryError::NonFinite("p0"))
        );
        assert_eq!(
            mk(z, quat_wxyz(0.0, 0.0, 0.0, 0.0), 0.0, 1.0, 0.2),
            Err(TrajectoryError::Quaternion("q0", AttitudeError::ZeroNorm))
        );
    }

    #[test]
    fn endpoints_exact_and_at_rest_outside() {
        for task in [paper_task(), far_sign_task()] {
            let (pg, qg) = task.goal();
            let before = [task.t0() - 5.0, task.t0(), f64::NAN, f64::NEG_INFINITY];
            let after = [task.t_end(), task.t_end() + 3.0, f64::INFINITY];
            for (times, (p, q)) in [(&before[..], task.start()), (&after[..], task.goal())] {
                for &t in times {
                    let s = task.sample(t);
                    assert_eq!(s.p, p);
                    assert_eq!(s.q, q);
                    let z = Vector3::zeros();
                    assert_eq!((s.v, s.a, s.w, s.dw), (z, z, z, z));
                }
            }
            // just before the end the pose is within O(h^2) of the goal
            let s = task.sample(task.t_end() - 1e-6);
            assert!((s.p - pg).norm() < 1e-9);
            assert!((s.q.into_inner() - qg.into_inner()).norm() < 1e-9);
        }
        // the goal is the requested attitude (either sign)
        let task = far_sign_task();
        let qg = normalize(&quat_wxyz(-0.2, 0.5, 0.7, -0.4)).unwrap();
        assert!(rot_dist(&task.goal().1, &qg) < 1e-15);
    }

    #[test]
    fn shorter_way() {
        let task = far_sign_task();
        let (_, q0) = task.start();
        let qg = normalize(&quat_wxyz(-0.2, 0.5, 0.7, -0.4)).unwrap();
        let r_rel = rotation_matrix(&q0).transpose() * rotation_matrix(&qg);
        let expect = ((r_rel.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
        assert!((task.angle() - expect).abs() < 1e-7);
        assert!(task.angle() <= std::f64::consts::PI);
        // rotating about the inertial axis by the angle maps start to goal
        let rot = UnitQuaternion::from_scaled_axis(task.axis() * task.angle());
        assert!(rot_dist(&(rot * q0), &qg) < 1e-12);
    }

    #[test]
    fn position_and_velocity_are_continuous() {
        for task in [paper_task(), far_sign_task()] {
            let pr = task.profile();
            let t0 = task.t0();
            let vmax = task.peak_speed();
            let amax = task.distance() * pr.accel();
            let d = 1e-9;
            for tb in [
                t0,
                t0 + pr.ramp_time(),
                task.t_end() - pr.ramp_time(),
                task.t_end(),
            ] {
                let (a, b) = (task.sample(tb - d), task.sample(tb + d));
                assert!((a.p - b.p).norm() <= 2.0 * d * vmax * (1.0 + 1e-6) + 1e-15);
                assert!((a.v - b.v).norm() <= 2.0 * d * amax * (1.0 + 1e-6) + 1e-15);
                assert!(
                    (a.w - b.w).norm()
                        <= 2.0 * d * task.angle() * pr.accel() * (1.0 + 1e-6) + 1e-15
                );
                assert!((a.q.into_inner() - b.q.into_inner()).norm() < 1e-8);
            }
            // dense grid: Lipschitz bounds hold everywhere, quaternion has no sign jump
            let h = 1e-3;
            let mut prev = task.sample(t0 - 0.1);
            let mut t = t0 - 0.1 + h;
            while t < task.t_end() + 0.1 {
                let s = task.sample(t);
                assert!((s.p - prev.p).norm() <= h * vmax * (1.0 + 1e-9) + 1e-15);
                assert!((s.v - prev.v).norm() <= h * amax * (1.0 + 1e-9) + 1e-15);
                assert!(
                    (s.q.into_inner() - prev.q.into_inner()).norm()
                        <= h * task.peak_angular_speed() * 0.5 * (1.0 + 1e-6) + 1e-15
                );
                prev = s;
                t += h;
            }
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for task in [paper_task(), far_sign_task()] {
            let pr = task.profile();
            let h = 1e-6;
            let n = 400;
            for k in 0..n {
                let t = task.t0() + pr.duration() * (k as f64 + 0.5) / n as f64;
                let s = task.sample(t);
                let (sm, sp) = (task.sample(t - h), task.sample(t + h));
                // velocity: the position is C1 everywhere
                let fd_v = (sp.p - sm.p) / (2.0 * h);
                assert!((fd_v - s.v).norm() < 1e-7, "t {t}");
                // angular velocity via log(q(t-h)^-1 q(t+h)) (body frame), to inertial
                let wb = (sm.q.inverse() * sp.q).scaled_axis() / (2.0 * h);
                assert!((rotation_matrix(&s.q) * wb - s.w).norm() < 1e-7, "t {t}");
                // and via R_dot R^T = [w x]
                let rd = (rotation_matrix(&sp.q) - rotation_matrix(&sm.q)) / (2.0 * h);
                assert!(
                    (rd * rotation_matrix(&s.q).transpose() - s.w.cross_matrix()).amax() < 1e-7
                );
                // accelerations away from the jumps of s_ddot
                let near = [pr.ramp_time(), pr.duration() - pr.ramp_time()]
                    .iter()
                    .any(|&b| (t - task.t0() - b).abs() < 2.0 * h);
                if !near {
                    assert!(((sp.v - sm.v) / (2.0 * h) - s.a).norm() < 1e-6);
                    assert!(((sp.w - sm.w) / (2.0 * h) - s.dw).norm() < 1e-6);
                }
            }
        }
    }

    #[test]
    fn peak_speed_is_the_trapezoid_formula() {
        for task in [paper_task(), far_sign_task()] {
            let pr = task.profile();
            let f = pr.ramp_time() / pr.duration();
            let expect = task.distance() / (pr.duration() * (1.0 - f));
            assert!((task.peak_speed() - expect).abs() < 1e-15);
            let expect_w = task.angle() / (pr.duration() * (1.0 - f));
            let mut vmax: f64 = 0.0;
            let mut wmax: f64 = 0.0;
            for k in 0..=10_000 {
                let s = task.sample(task.t0() + pr.duration() * k as f64 / 10_000.0);
                vmax = vmax.max(s.v.norm());
                wmax = wmax.max(s.w.norm());
            }
            assert!((vmax - expect).abs() < 1e-12 * expect);
            assert!((wmax - expect_w).abs() < 1e-12 * expect_w);
            // the integral of the speed is the distance (midpoint rule)
            let n = 100_000;
            let dt = pr.duration() / n as f64;
            let travelled: f64 = (0..n)
                .map(|k| task.sample(task.t0() + (k as f64 + 0.5) * dt).v.norm() * dt)
                .sum();
            assert!((travelled - task.distance()).abs() < 1e-6 * task.distance());
        }
    }

    #[test]
    fn no_rotation_and_no_translation() {
        let q = quat_wxyz(0.5, 0.5, 0.5, 0.5);
        let p = Vector3::new(1.0, 2.0, 3.0);
        let task = TaskTrajectory::new(p, &q, p, &(q * 2.0), 0.0, 1.0, 0.25).unwrap();
        assert_eq!(task.angle(), 0.0);
        for k in 0..=20 {
            let s = task.sample(k as f64 * 0.06);
            assert!(s.w.iter().chain(s.v.iter()).all(|v| *v == 0.0));
            assert!(rot_dist(&s.q, &normalize(&q).unwrap()) < 1e-15);
            assert_eq!(s.p, p);
        }
    }
}
