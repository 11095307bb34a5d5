//! Shared helpers of the model tests: a seeded RNG, random configurations
//! (including straight, nearly straight and nearly folded segments), and
//! finite-difference helpers; the FMUs' model code in process
//! ([`fmu_model`]).
#![allow(dead_code)]

pub mod fmu_model;
pub mod scenarios;

use nalgebra::{Matrix3, UnitQuaternion, Vector3, Vector6};
use spacerobot::model::{Configuration, Vector12};

/// splitmix64: small deterministic generator for test data.
pub struct SplitMix(pub u64);

impl SplitMix {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn vec3(&mut self, a: f64) -> Vector3<f64> {
        Vector3::new(
            self.uniform(-a, a),
            self.uniform(-a, a),
            self.uniform(-a, a),
        )
    }
}

/// Bending coordinates of a segment with bending angle `theta` in plane `phi`.
pub fn seg(theta: f64, phi: f64) -> (f64, f64) {
    (theta * phi.cos(), theta * phi.sin())
}

/// Random configurations plus the special ones the issue names: a straight
/// segment, `theta = 1e-9`, `theta` near pi, all straight.
pub fn test_configurations(rng: &mut SplitMix) -> Vec<Configuration> {
    let mut out = Vec::new();
    let specials: [[f64; 3]; 5] = [
        [0.0, 0.7, 1.2],
        [1e-9, 0.5, 2.0],
        [3.1, 0.4, 3.0],
        [0.0, 0.0, 0.0],
        [0.8, 1e-9, 0.0],
    ];
    for th in specials.iter() {
        let mut x = Vector6::zeros();
        for i in 0..3 {
            let (a, b) = seg(th[i], rng.uniform(-3.0, 3.0));
            x[2 * i] = a;
            x[2 * i + 1] = b;
        }
        out.push(random_base(rng, x));
    }
    for _ in 0..6 {
        let mut x = Vector6::zeros();
        for i in 0..3 {
            let (a, b) = seg(rng.uniform(0.0, 2.5), rng.uniform(-3.0, 3.0));
            x[2 * i] = a;
            x[2 * i + 1] = b;
        }
        out.push(random_base(rng, x));
    }
    out
}

pub fn random_base(rng: &mut SplitMix, x: Vector6<f64>) -> Configuration {
    let axis = rng.vec3(1.0);
    let q0 = UnitQuaternion::from_scaled_axis(axis * 1.5);
    Configuration::new(rng.vec3(0.5), q0, x)
}

pub fn random_nu(rng: &mut SplitMix) -> Vector12 {
    let mut nu = Vector12::zeros();
    for k in 0..12 {
        nu[k] = rng.uniform(-1.0, 1.0);
    }
    nu
}

/// Configuration moved by `h` along the generalized velocity `nu` (base
/// rotation by `exp(h [w0]x)` on the left, since `w0` is inertial).
pub fn advance(cfg: &Configuration, nu: &Vector12, h: f64) -> Configuration {
    let v0 = nu.fixed_rows::<3>(0).into_owned();
    let w0 = nu.fixed_rows::<3>(3).into_owned();
    let xd = nu.fixed_rows::<6>(6).into_owned();
    Configuration::new(
        cfg.r0 + v0 * h,
        UnitQuaternion::from_scaled_axis(w0 * h) * cfg.q0,
        cfg.x + xd * h,
    )
}

/// Angular velocity (inertial) from rotations `ra` at `t - dt/2` and `rb` at `t + dt/2`.
pub fn rotation_rate(ra: &Matrix3<f64>, rb: &Matrix3<f64>, dt: f64) -> Vector3<f64> {
    let d = rb * ra.transpose();
    // (Rotation3::scaled_axis loses digits for small angles; the quaternion does not.)
    UnitQuaternion::from_matrix(&d).scaled_axis() / dt
}

/// `|a - b| <= rel * max(|a|, |b|, 1e-3)`.
pub fn assert_close<const N: usize>(
    a: &nalgebra::SVector<f64, N>,
    b: &nalgebra::SVector<f64, N>,
    rel: f64,
    what: &str,
) {
    let scale = a.norm().max(b.norm()).max(1e-3);
    let d = (a - b).norm();
    assert!(
        d <= rel * scale,
        "{what}: {a:?} vs {b:?} (|diff| = {d:e}, scale {scale:e})"
    );
}

/// Smooth joint torques (N m) that move the plant from Table 2's pose:
/// holding torques `k 0.8` (`k = E Ixx / l`) plus `10 sin(f t)` on theta,
/// `0.02 sin(f t)` on phi, `f = 1 + 0.3 j` for joint `j`.
pub fn smooth_torques(t: f64) -> [f64; 6] {
    let k = 1.05e11 * 3.98e-8 / 0.45;
    let mut u = [0.0; 6];
    for (j, uj) in u.iter_mut().enumerate() {
        let f = 1.0 + 0.3 * j as f64;
        // bending torques: hold plus +-10 N m; bending-plane torques +-0.02 N m
        // (the phi axes carry little inertia: 0.3 N m spins them up to K = 4 J in
        // 2 s, a motion RK4 at 1 ms no longer resolves to 1e-7)
        *uj = if j % 2 == 1 {
            k * 0.8 + 10.0 * (f * t).sin()
        } else {
            0.02 * (f * t).sin()
        };
    }
    u
}
