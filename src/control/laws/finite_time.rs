//! Finite-time laws (the paper's references 26, 27; planner comparator
//! method 2 and tracker comparator method 3; docs/model.md sections 6 and 7).
//!
//! * [`FiniteTime`], the planner's form (reconstructed, docs/model.md
//!   section 6): `e_dot = -c 2^-alpha ||e||^(2 alpha - 2) e`, i.e.
//!   `g(r) = c 2^-alpha r^(2 alpha - 1)`, which gives `V_dot = -c V^alpha` for
//!   `V = ||e||^2 / 2` and the exact settling time `V0^(1-alpha)/(c (1-alpha))`.
//!   Paper values `alpha = 0.7, c = 0.2`.
//! * [`FiniteTimePower`], the tracker's power terms `k sig(x)^gamma`
//!   (reaching term `rho sig(s)^g`, `rho = 2`, and surface `beta sig(e)^g`,
//!   `beta = 1`, `g = 0.5`): `g(r) = k r^gamma`, settling time
//!   `r0^(1-gamma)/(k (1-gamma))`, derivative `k gamma r^(gamma-1)` (floored).

use super::{check, LawError, RadialLaw};

/// Planner finite-time law: `g(r) = c 2^-alpha r^(2 alpha - 1)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FiniteTime {
    c: f64,
    alpha: f64,
    k: f64,
}

impl FiniteTime {
    /// `c > 0` (units `V^(1-alpha)/s`), `1/2 < alpha < 1`.
    pub fn new(c: f64, alpha: f64) -> Result<Self, LawError> {
        check("c", c, "c > 0", c > 0.0)?;
        check(
            "alpha",
            alpha,
            "1/2 < alpha < 1",
            alpha > 0.5 && alpha < 1.0,
        )?;
        Ok(FiniteTime {
            c,
            alpha,
            k: c * 2f64.powf(-alpha),
        })
    }
    /// `c`
    pub fn c(&self) -> f64 {
        self.c
    }
    /// `alpha`
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
}

impl RadialLaw for FiniteTime {
    /// `c 2^-alpha r^(2 alpha - 1)`
    #[inline]
    fn speed(&self, r: f64) -> f64 {
        self.k * r.powf(2.0 * self.alpha - 1.0)
    }
    /// `c 2^-alpha r^(2 alpha - 2)`
    #[inline]
    fn gain(&self, r: f64) -> f64 {
        self.k * r.powf(2.0 * self.alpha - 2.0)
    }
    /// `c 2^-alpha (2 alpha - 1) r^(2 alpha - 2)`
    #[inline]
    fn speed_derivative(&self, r: f64) -> f64 {
        self.k * (2.0 * self.alpha - 1.0) * r.powf(2.0 * self.alpha - 2.0)
    }
    /// `(V0^(1-alpha) - V1^(1-alpha)) / (c (1-alpha))`, `V = r^2/2`
    fn time_between(&self, r0: f64, r1: f64) -> f64 {
        if r1 >= r0 {
            return 0.0;
        }
        let e = 1.0 - self.alpha;
        let v0 = r0 * r0 / 2.0;
        let v1 = r1.max(0.0).powi(2) / 2.0;
        (v0.powf(e) - v1.powf(e)) / (self.c * e)
    }
}

/// Power term `k sig(x)^gamma`: `g(r) = k r^gamma`, `0 < gamma < 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FiniteTimePower {
    k: f64,
    gamma: f64,
}

impl FiniteTimePower {
    /// `k > 0` (units `x^(1-gamma)/s`), `0 < gamma < 1`.
    pub fn new(k: f64, gamma: f64) -> Result<Self, LawError> {
        check("k", k, "k > 0", k > 0.0)?;
        check("gamma", gamma, "0 < gamma < 1", gamma > 0.0 && gamma < 1.0)?;
        Ok(FiniteTimePower { k, gamma })
    }
    /// `k`
    pub fn k(&self) -> f64 {
        self.k
    }
    /// `gamma`
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
}

impl RadialLaw for FiniteTimePower {
    /// `k r^gamma`
    #[inline]
    fn speed(&self, r: f64) -> f64 {
        self.k * r.powf(self.gamma)
    }
    /// `k r^(gamma - 1)`
    #[inline]
    fn gain(&self, r: f64) -> f64 {
        self.k * r.powf(self.gamma - 1.0)
    }
    /// `k gamma r^(gamma - 1)`
    #[inline]
    fn speed_derivative(&self, r: f64) -> f64 {
        self.k * self.gamma * r.powf(self.gamma - 1.0)
    }
    /// `(r0^(1-gamma) - r1^(1-gamma)) / (k (1-gamma))`
    fn time_between(&self, r0: f64, r1: f64) -> f64 {
        if r1 >= r0 {
            return 0.0;
        }
        let e = 1.0 - self.gamma;
        (r0.powf(e) - r1.max(0.0).powf(e)) / (self.k * e)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::*;
    use super::*;

    #[test]
    fn rejects_bad_parameters() {
        assert!(FiniteTime::new(0.2, 0.5).is_err());
        assert!(FiniteTime::new(0.2, 1.0).is_err());
        assert!(FiniteTime::new(-0.2, 0.7).is_err());
        assert!(FiniteTimePower::new(2.0, 1.0).is_err());
        assert!(FiniteTimePower::new(0.0, 0.5).is_err());
        assert!(FiniteTimePower::new(2.0, f64::NAN).is_err());
    }

    #[test]
    fn planner_form_gives_vdot_minus_c_v_alpha() {
        let (c, a) = (0.2, 0.7);
        let f = NormForm(FiniteTime::new(c, a).unwrap());
        let mut rng = Rng(31);
        for k in 0..50 {
            let e: Vector6<f64> = rng.ball(k, 3.0);
            let lit = -e * (c * 2f64.powf(-a) * e.norm().powf(2.0 * a - 2.0));
            let r = f.rate(&e);
            assert!((r - lit).norm() < 1e-13 * (1.0 + lit.norm()));
            let v = e.norm_squared() / 2.0;
            let vdot = e.dot(&r);
            assert!((vdot + c * v.powf(a)).abs() < 1e-13 * (1.0 + vdot.abs()));
        }
    }

    /// 100 seeded random starts with `||e0|| <= 3`, RK4 with the step capped at
    /// 1 % of `r / g(r)`: the time to `||e|| < 1e-9` matches
    /// `(V0^(1-alpha) - V_eps^(1-alpha)) / (c (1-alpha))` within 1 %.
    #[test]
    fn random_starts_settle_at_the_closed_form_time() {
        let (c, a) = (0.2, 0.7);
        let law = FiniteTime::new(c, a).unwrap();
        let f = NormForm(law);
        let mut rng = Rng(32);
        for k in 0..100 {
            let e0: Vector6<f64> = rng.ball(k, 3.0);
            let v0 = e0.norm_squared() / 2.0;
            let veps = EPS * EPS / 2.0;
            let expect = (v0.powf(1.0 - a) - veps.powf(1.0 - a)) / (c * (1.0 - a));
            let t = time_to_threshold(
                |x| f.rate(x),
                e0,
                |x| {
                    let r = x.norm();
                    (0.01 * r / law.speed(r)).min(1e-2)
                },
                |x| x.norm(),
                EPS,
                2.0 * expect + 1.0,
            )
            .expect("did not converge");
            assert!((t - expect).abs() / expect < 0.01, "{t} vs {expect}");
            let exact = v0.powf(1.0 - a) / (c * (1.0 - a));
            assert!((f.settling_time(&e0) - exact).abs() < 1e-12 * exact);
        }
    }

    #[test]
    fn power_term_component_times_and_derivative() {
        let law = FiniteTimePower::new(2.0, 0.5).unwrap();
        let f = Elementwise(law);
        let mut rng = Rng(33);
        for _ in 0..10 {
            let x0 = Vector6::from_fn(|_, _| rng.range(-2.0, 2.0));
            // exponent 1/2: g(r)/r = 2 r^-1/2 is 6.3e4 at 1e-9, so the step
            // is capped at 1 % of r / g(r) of the unsettled components
            let times = component_times(
                |x| f.rate(x),
                x0,
                |r| (0.01 * r / law.speed(r)).min(1e-3),
                EPS,
                3.0,
            );
            for i in 0..6 {
                let t = times[i].unwrap();
                let expect = law.time_between(x0[i].abs(), EPS);
                assert!((t - expect).abs() / expect < 0.01, "{t} vs {expect}");
                let exact = x0[i].abs().sqrt() / (2.0 * 0.5);
                assert!((f.component_settling_times(&x0)[i] - exact).abs() < 1e-12);
            }
            let lit = x0.map(|v| -2.0 * v.abs().sqrt() * v.signum());
            assert!((ConvergenceLaw::<6>::rate(&f, &x0) - lit).norm() < 1e-13);
        }
        for &x in &[-1.0, -1e-3, 0.2, 2.0] {
            let fd = fd(|y| signed_speed(&law, y), x, 1e-7 * x.abs());
            let d = f.derivative(&Vector6::repeat(x), 1e-12)[0];
            assert!((fd - d).abs() < 1e-6 * d.abs());
        }
        // floored: beta g |e|_d^(g-1) at e = 0
        let d0 = f.derivative(&Vector6::zeros(), 1e-6)[0];
        assert!((d0 - 2.0 * 0.5 * 1e-6f64.powf(-0.5)).abs() < 1e-9);
    }
}
