//! The paper's joint disturbance (eq. 71, Section 7.2): `D = amp (sin t + r)`,
//! `r` uniform in [0, 1), drawn independently per joint and per millisecond of
//! simulated time from a counter-based hash of `(seed, joint, index)`,
//! `index = floor((t - t_start)/1e-3)`, so a run does not depend on how a
//! master cuts its communication steps.

/// Length of one disturbance sample interval (s).
pub const SAMPLE: f64 = 1e-3;

#[inline]
fn mix(mut z: u64) -> u64 {
    // splitmix64 finalizer
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Uniform number in [0, 1) for `(seed, joint, index)`.
pub fn uniform(seed: i32, joint: usize, index: i64) -> f64 {
    let key = mix((seed as u32 as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x5851_F42D_4C95_7F2D)
        ^ mix((joint as u64 + 1).wrapping_mul(0xC2B2_AE3D_27D4_EB4F))
        ^ (index as u64).wrapping_mul(0x1656_67B1_9E37_79F9);
    (mix(key) >> 11) as f64 / (1u64 << 53) as f64
}

/// Sample index of time `t` (a tiny allowance makes `t = t_start + k 1e-3`,
/// computed in floating point, land in interval `k`).
pub fn index(t: f64, t_start: f64) -> i64 {
    ((t - t_start) / SAMPLE + 1e-9).floor() as i64
}

/// `D_j(t) = amp (sin t + r_j)` for the six joints.
pub fn disturbance(amp: f64, seed: i32, t: f64, t_start: f64) -> [f64; 6] {
    let mut d = [0.0; 6];
    if amp == 0.0 {
        return d;
    }
    let k = index(t, t_start);
    let st = t.sin();
    for (j, dj) in d.iter_mut().enumerate() {
        *dj = amp * (st + uniform(seed, j, k));
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_is_uniform_and_independent() {
        let n = 20000;
        let mut sum = 0.0;
        let mut sum2 = 0.0;
        let mut corr = 0.0;
        for k in 0..n {
            let a = uniform(7, 0, k);
            let b = uniform(7, 1, k);
            assert!((0.0..1.0).contains(&a));
            sum += a;
            sum2 += a * a;
            corr += (a - 0.5) * (b - 0.5);
        }
        let mean = sum / n as f64;
        let var = sum2 / n as f64 - mean * mean;
        assert!((mean - 0.5).abs() < 0.01, "mean {mean}");
        assert!((var - 1.0 / 12.0).abs() < 0.005, "var {var}");
        assert!((corr / n as f64).abs() < 0.005, "joint correlation");
        assert_ne!(uniform(1, 0, 5), uniform(2, 0, 5));
    }

    #[test]
    fn index_is_robust_at_sample_boundaries() {
        for k in 0..5000i64 {
            let t = k as f64 * 1e-3;
            assert_eq!(index(t, 0.0), k);
            assert_eq!(index(t + 0.5e-3, 0.0), k);
        }
    }
}
