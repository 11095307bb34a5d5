//! Explicit-time law (paper Section 3.3, Lemma 1 with `G(y) = y`, eq. 26 and
//! the planner eq. 56; docs/model.md section 4).
//!
//! Vector-norm form (planner, eq. 56): `x_dot = -(x_c^m/(m T)) x / ||x||^m`,
//! i.e. `g(r) = (x_c^m/(m T)) r^(1-m)`, `0 < m < 1/2`. With `V = x^T x / 2`,
//! `V_dot = -(x_c^m/(m T)) (2V)^(1-m/2)` (eq. 58) and the state reaches zero at
//! exactly `T(x0) = T (||x0||/x_c)^m` (eq. 59), at most `T` when `||x0|| <= x_c`.
//!
//! Elementwise form (tracker, eqs. 63-64):
//! `x_dot_i = -(x_c^m/(m T)) sig(x_i)^(1-m)`, each component settling at
//! `T (|x_i0|/x_c)^m`. The tracker's factor `(x_c^m/(m T)) (1-m) |e|^-m`
//! (eq. 65) is `g'(|e|)`, evaluated with the floor `max(|e|, delta)`.

use super::{check, LawError, RadialLaw};

/// Explicit-time law: `g(r) = k r^(1-m)`, `k = x_c^m/(m T)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExplicitTime {
    xc: f64,
    m: f64,
    t: f64,
    k: f64,
}

impl ExplicitTime {
    /// `x_c > 0` (bound of the initial error, units of `x`), `0 < m < 1/2`
    /// (Lemma 1), `T > 0` (s, the convergence time for `||x0|| = x_c`).
    /// Paper values: planner `e_c = 3, m = 0.25, T_p = 5`; tracker
    /// `e_sc = 0.05` (surface), `s_c = 1` (reaching law), `m = 0.3, T_c = 2.5`.
    pub fn new(xc: f64, m: f64, t: f64) -> Result<Self, LawError> {
        check("x_c", xc, "x_c > 0", xc > 0.0)?;
        check("m", m, "0 < m < 1/2", m > 0.0 && m < 0.5)?;
        check("T", t, "T > 0", t > 0.0)?;
        let k = xc.powf(m) / (m * t);
        check("x_c^m/(m T)", k, "finite gain", k > 0.0)?;
        Ok(ExplicitTime { xc, m, t, k })
    }
    /// `x_c`
    pub fn xc(&self) -> f64 {
        self.xc
    }
    /// `m`
    pub fn m(&self) -> f64 {
        self.m
    }
    /// `T` (s)
    pub fn t(&self) -> f64 {
        self.t
    }
    /// The gain `x_c^m/(m T)` (units of `x^m / s`).
    pub fn k(&self) -> f64 {
        self.k
    }
}

impl RadialLaw for ExplicitTime {
    /// `k r^(1-m)`
    #[inline]
    fn speed(&self, r: f64) -> f64 {
        self.k * r.powf(1.0 - self.m)
    }
    /// `k r^-m`
    #[inline]
    fn gain(&self, r: f64) -> f64 {
        self.k * r.powf(-self.m)
    }
    /// `k (1-m) r^-m`
    #[inline]
    fn speed_derivative(&self, r: f64) -> f64 {
        self.k * (1.0 - self.m) * r.powf(-self.m)
    }
    /// `T (r0^m - r1^m) / x_c^m`
    fn time_between(&self, r0: f64, r1: f64) -> f64 {
        if r1 >= r0 {
            return 0.0;
        }
        (r0.powf(self.m) - r1.max(0.0).powf(self.m)) / (self.k * self.m)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::*;
    use super::*;

    #[test]
    fn rejects_bad_parameters() {
        assert!(ExplicitTime::new(3.0, 0.5, 5.0).is_err());
        assert!(ExplicitTime::new(3.0, 0.0, 5.0).is_err());
        assert!(ExplicitTime::new(0.0, 0.25, 5.0).is_err());
        assert!(ExplicitTime::new(3.0, 0.25, -1.0).is_err());
        assert!(ExplicitTime::new(f64::NAN, 0.25, 5.0).is_err());
        assert!(ExplicitTime::new(3.0, 0.25, f64::INFINITY).is_err());
        let e = ExplicitTime::new(3.0, 0.25, 5.0).unwrap();
        assert!((e.k() - 3f64.powf(0.25) / 1.25).abs() < 1e-15);
    }

    #[test]
    fn norm_form_is_the_literal_formula() {
        let law = ExplicitTime::new(3.0, 0.25, 5.0).unwrap();
        let f = NormForm(law);
        let mut rng = Rng(11);
        for k in 0..50 {
            let x: Vector6<f64> = rng.ball(k, 5.0);
            let lit = -x * (3f64.powf(0.25) / (0.25 * 5.0)) / x.norm().powf(0.25);
            assert!((f.rate(&x) - lit).norm() < 1e-14 * (1.0 + lit.norm()));
            // V_dot = -(x_c^m/(m T)) (2V)^(1-m/2)  (eq. 58)
            let v = x.norm_squared() / 2.0;
            let vdot = x.dot(&f.rate(&x));
            let expect = -(3f64.powf(0.25) / 1.25) * (2.0 * v).powf(1.0 - 0.125);
            assert!((vdot - expect).abs() < 1e-13 * (1.0 + expect.abs()));
        }
    }

    #[test]
    fn settling_time_formula() {
        let law = ExplicitTime::new(3.0, 0.25, 5.0).unwrap();
        assert!((law.settling_time(3.0) - 5.0).abs() < 1e-14);
        assert!((law.settling_time(3.0 / 16.0) - 2.5).abs() < 1e-14);
        assert_eq!(law.time_between(1.0, 2.0), 0.0);
        let x0 = Vector6::new(1.0, -2.0, 0.5, 0.0, 0.3, -0.1);
        let t = NormForm(law).settling_time(&x0);
        assert!((t - 5.0 * (x0.norm() / 3.0).powf(0.25)).abs() < 1e-14);
    }

    /// 100 seeded random starts with `||x0|| <= x_c` in R^6, fixed-step RK4
    /// (h = 1e-4 s): the time to `||x|| < 1e-9` matches
    /// `T ((||x0||^m - 1e-9^m) / x_c^m)` within 1 % and never exceeds `T`.
    #[test]
    fn random_starts_settle_at_the_closed_form_time() {
        let (xc, m, tt) = (3.0, 0.25, 5.0);
        let law = ExplicitTime::new(xc, m, tt).unwrap();
        let f = NormForm(law);
        let mut rng = Rng(12);
        let mut worst: f64 = 0.0;
        for k in 0..100 {
            let x0: Vector6<f64> = rng.ball(k, xc);
            let expect = tt * (x0.norm().powf(m) - EPS.powf(m)) / xc.powf(m);
            assert!((law.time_between(x0.norm(), EPS) - expect).abs() < 1e-12);
            let t = time_to_threshold(|x| f.rate(x), x0, |_| 1e-4, |x| x.norm(), EPS, 2.0 * tt)
                .expect("did not converge");
            let rel = (t - expect).abs() / expect;
            worst = worst.max(rel);
            assert!(rel < 0.01, "x0 = {x0}: t = {t}, closed form {expect}");
            assert!(t <= tt, "settled after T: {t}");
        }
        // RK4 at this step is far better than the 1 % asked for
        assert!(worst < 1e-3, "worst relative error {worst}");
    }

    /// Different `m` and `x_c`, including a start outside the ball: still the
    /// closed form (then above `T`).
    #[test]
    fn other_parameters_and_outside_start() {
        for &(xc, m, tt) in &[(0.05, 0.3, 2.5), (1.0, 0.1, 1.0), (1.0, 0.45, 3.0)] {
            let law = ExplicitTime::new(xc, m, tt).unwrap();
            let f = NormForm(law);
            let x0 = Vector6::new(1.0, -1.0, 0.5, 0.2, 0.0, -0.3) * (2.0 * xc);
            let expect = law.time_between(x0.norm(), EPS);
            let step = 1e-4 * tt;
            let t = time_to_threshold(|x| f.rate(x), x0, |_| step, |x| x.norm(), EPS, 4.0 * tt)
                .unwrap();
            assert!((t - expect).abs() / expect < 0.01, "m {m}: {t} vs {expect}");
            // outside the ball the exact settling time exceeds T
            assert!(law.settling_time(x0.norm()) > tt);
        }
    }

    /// Elementwise form: every component settles at its own
    /// `T (|x_i0|^m - 1e-9^m)/x_c^m`, none after `T` when `|x_i0| <= x_c`.
    #[test]
    fn elementwise_component_settling_times() {
        let (xc, m, tt) = (1.0, 0.3, 2.5);
        let law = ExplicitTime::new(xc, m, tt).unwrap();
        let f = Elementwise(law);
        let mut rng = Rng(13);
        for _ in 0..20 {
            let x0 = Vector6::from_fn(|_, _| rng.range(-xc, xc));
            let times = component_times(|x| f.rate(x), x0, |_| 1e-4, EPS, 2.0 * tt);
            let closed = f.component_settling_times(&x0);
            for i in 0..6 {
                let t = times[i].expect("component did not settle");
                let expect = law.time_between(x0[i].abs(), EPS);
                assert!((t - expect).abs() / expect < 0.01, "{i}: {t} vs {expect}");
                assert!(t <= tt);
                assert!((closed[i] - tt * (x0[i].abs() / xc).powf(m)).abs() < 1e-12);
            }
            let tmax = ConvergenceLaw::<6>::settling_time(&f, &x0);
            assert_eq!(tmax, closed.max());
            // the literal elementwise formula
            let lit = x0.map(|v| -(xc.powf(m) / (m * tt)) * v.abs().powf(1.0 - m) * v.signum());
            assert!((f.rate(&x0) - lit).norm() < 1e-13);
        }
    }

    #[test]
    fn derivative_matches_finite_differences_and_floor() {
        let law = ExplicitTime::new(0.05, 0.3, 2.5).unwrap();
        let el = Elementwise(law);
        for &x in &[-0.7, -1e-3, 2e-4, 0.04, 1.5] {
            let fd = fd(|y| super::super::signed_speed(&law, y), x, 1e-7 * x.abs());
            let d = el.derivative(&Vector6::repeat(x), 1e-12)[0];
            assert!((fd - d).abs() < 1e-6 * d.abs(), "{x}: {fd} vs {d}");
        }
        // the floor caps the singular factor at k (1-m) delta^-m
        let d = el.derivative(&Vector6::new(0.0, 1e-9, -1e-7, 1e-6, 1e-3, 0.0), 1e-6);
        let cap = law.k() * 0.7 * 1e-6f64.powf(-0.3);
        assert!((d[0] - cap).abs() < 1e-12 * cap);
        assert!((d[1] - cap).abs() < 1e-12 * cap);
        assert!((d[2] - cap).abs() < 1e-12 * cap);
        assert!((d[3] - cap).abs() < 1e-12 * cap);
        assert!(d[4] < cap);
    }
}
