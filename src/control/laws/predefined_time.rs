//! Predefined-time law of the Sanchez-Torres class (the paper's references 13,
//! 22, 24; comparator method 5 of the planner and method 2 of the tracker;
//! docs/model.md section 7).
//!
//! `g(r) = exp(r^p) r^(1-p) / (p T)`, `0 < p < 1`:
//!
//! * planner (vector-norm form): `e_dot = -(1/(p T_p)) exp(||e||^p) e / ||e||^p`;
//! * tracker (elementwise): `Phi(x) = exp(|x|^p) sig(x)^(1-p) / (p T_c)`,
//!   `Phi'(x) = exp(|x|^p) (p + (1-p) |x|^-p) / (p T_c)` (floored at `delta`).
//!
//! Settling time: with `u = r^p`, `dt = -T exp(-u) du`, so the magnitude goes
//! from `r0` to `r1` in `T (exp(-r1^p) - exp(-r0^p))` and reaches zero at
//! exactly `T (1 - exp(-r0^p)) < T` from *any* start: `T` is the predefined
//! bound.

use super::{check, LawError, RadialLaw};

/// Predefined-time law: `g(r) = exp(r^p) r^(1-p) / (p T)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PredefinedTime {
    p: f64,
    t: f64,
}

impl PredefinedTime {
    /// `0 < p < 1`, `T > 0` (s, the bound on the settling time). Paper
    /// comparator values (docs/model.md section 7): `p = 0.3`, `T = T_p = 5`
    /// (planner) or `T = T_c = 2.5` (tracker).
    pub fn new(p: f64, t: f64) -> Result<Self, LawError> {
        check("p", p, "0 < p < 1", p > 0.0 && p < 1.0)?;
        check("T", t, "T > 0", t > 0.0)?;
        Ok(PredefinedTime { p, t })
    }
    /// `p`
    pub fn p(&self) -> f64 {
        self.p
    }
    /// `T` (s): every start settles before it.
    pub fn t(&self) -> f64 {
        self.t
    }
    /// The predefined bound `T` on the settling time, valid from any start.
    pub fn settling_bound(&self) -> f64 {
        self.t
    }
}

impl RadialLaw for PredefinedTime {
    /// `exp(r^p) r^(1-p) / (p T)`
    #[inline]
    fn speed(&self, r: f64) -> f64 {
        r.powf(self.p).exp() * r.powf(1.0 - self.p) / (self.p * self.t)
    }
    /// `exp(r^p) r^-p / (p T)`
    #[inline]
    fn gain(&self, r: f64) -> f64 {
        r.powf(self.p).exp() * r.powf(-self.p) / (self.p * self.t)
    }
    /// `exp(r^p) (p + (1-p) r^-p) / (p T)`
    #[inline]
    fn speed_derivative(&self, r: f64) -> f64 {
        r.powf(self.p).exp() * (self.p + (1.0 - self.p) * r.powf(-self.p)) / (self.p * self.t)
    }
    /// `T (exp(-r1^p) - exp(-r0^p))`
    fn time_between(&self, r0: f64, r1: f64) -> f64 {
        if r1 >= r0 {
            return 0.0;
        }
        self.t * ((-r1.max(0.0).powf(self.p)).exp() - (-r0.powf(self.p)).exp())
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::*;
    use super::*;

    #[test]
    fn rejects_bad_parameters() {
        assert!(PredefinedTime::new(0.0, 5.0).is_err());
        assert!(PredefinedTime::new(1.0, 5.0).is_err());
        assert!(PredefinedTime::new(0.3, 0.0).is_err());
        assert!(PredefinedTime::new(f64::NAN, 5.0).is_err());
    }

    #[test]
    fn literal_formulas() {
        let (p, tt) = (0.3, 5.0);
        let law = PredefinedTime::new(p, tt).unwrap();
        let mut rng = Rng(21);
        for k in 0..50 {
            let e: Vector6<f64> = rng.ball(k, 4.0);
            let n = e.norm();
            let lit = -e * (n.powf(p).exp() / (p * tt * n.powf(p)));
            let got = NormForm(law).rate(&e);
            assert!((got - lit).norm() < 1e-13 * (1.0 + lit.norm()));
            let lit_el =
                e.map(|x| x.abs().powf(p).exp() * x.abs().powf(1.0 - p) * x.signum() / (p * tt));
            assert!((Elementwise(law).value(&e) - lit_el).norm() < 1e-13 * (1.0 + lit_el.norm()));
        }
        assert!((law.settling_time(2.0) - tt * (1.0 - (-(2f64.powf(p))).exp())).abs() < 1e-14);
    }

    /// 100 seeded random starts in R^6 with norms up to 20 (far outside any
    /// ball): RK4 with the step capped at 1 % of `r / g(r)` (the right-hand
    /// side is only Hölder at 0); the time to `||e|| < 1e-9` matches
    /// `T (exp(-1e-9^p) - exp(-||e0||^p))` within 1 % and is below `T`.
    #[test]
    fn random_starts_settle_at_the_closed_form_time_before_t() {
        let (p, tt) = (0.3, 5.0);
        let law = PredefinedTime::new(p, tt).unwrap();
        let f = NormForm(law);
        let mut rng = Rng(22);
        for k in 0..100 {
            let e0: Vector6<f64> = rng.ball(k, 20.0);
            let expect = tt * ((-EPS.powf(p)).exp() - (-e0.norm().powf(p)).exp());
            let t = time_to_threshold(
                |x| f.rate(x),
                e0,
                |x| {
                    let r = x.norm();
                    (0.01 * r / law.speed(r)).min(1e-3)
                },
                |x| x.norm(),
                EPS,
                2.0 * tt,
            )
            .expect("did not converge");
            assert!((t - expect).abs() / expect < 0.01, "{t} vs {expect}");
            assert!(t < tt);
            assert!(f.settling_time(&e0) < tt);
        }
    }

    #[test]
    fn elementwise_component_times() {
        let (p, tt) = (0.3, 2.5);
        let law = PredefinedTime::new(p, tt).unwrap();
        let f = Elementwise(law);
        let mut rng = Rng(23);
        for _ in 0..10 {
            let x0 = Vector6::from_fn(|_, _| rng.range(-3.0, 3.0));
            // fixed step small enough for the Hölder point at 1e-9
            let times = component_times(|x| f.rate(x), x0, |_| 2e-5, EPS, 2.0 * tt);
            for i in 0..6 {
                let t = times[i].unwrap();
                let expect = law.time_between(x0[i].abs(), EPS);
                assert!((t - expect).abs() / expect < 0.01, "{t} vs {expect}");
                assert!(t < tt);
            }
            assert!(ConvergenceLaw::<6>::settling_time(&f, &x0) < tt);
        }
    }

    #[test]
    fn phi_derivative_matches_finite_differences() {
        let law = PredefinedTime::new(0.3, 2.5).unwrap();
        let el = Elementwise(law);
        for &x in &[-2.0, -0.05, 1e-4, 0.3, 3.0] {
            let fd = fd(|y| signed_speed(&law, y), x, 1e-7 * x.abs());
            let d = el.derivative(&Vector6::repeat(x), 1e-12)[0];
            assert!((fd - d).abs() < 1e-6 * d.abs(), "{x}: {fd} vs {d}");
        }
        let d0 = el.derivative(&Vector6::zeros(), 1e-6)[0];
        assert!((d0 - law.speed_derivative(1e-6)).abs() < 1e-12 * d0);
    }
}
