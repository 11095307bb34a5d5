//! Sliding surfaces of the tracking controllers (paper eqs. 63-65, 72;
//! docs/model.md section 7), elementwise over the joints:
//!
//! `s = de + Phi(e)`, `Phi(e_i) = g(|e_i|) sign(e_i)` for a [`RadialLaw`] `g`,
//! and its time derivative `s_dot = dde + Phi'(e) de`, with
//! `Phi'(e_i) = g'(max(|e_i|, delta))` (floored, see [`super::floor_abs`]).
//! On the surface `s = 0` the error obeys the law's elementwise form
//! `de = -Phi(e)`.
//!
//! | controller | law `g` | `s` | `Phi'(e) de` |
//! |---|---|---|---|
//! | explicit-time (eq. 63) | [`super::ExplicitTime`]`(e_sc, m, T_c)` | `de + k1 sig(e)^(1-m)` | `k1 (1-m) |e|_d^-m de` |
//! | predefined-time | [`super::PredefinedTime`]`(p, T_c)` | `de + Phi(e)` | `Phi'(e) de` |
//! | finite-time | [`super::FiniteTimePower`]`(beta, g)` | `de + beta sig(e)^g` | `beta g |e|_d^(g-1) de` |
//! | conventional | [`super::Proportional`]`(lambda)` ([`SlidingSurface::linear`]) | `de + lambda e` | `lambda de` |
//!
//! `k1 = e_sc^m/(m T_c)`, `|e|_d = max(|e|, delta)`, `delta = 1e-6`. The
//! robust term uses [`sat`].

use super::registry::TrackingLaw;
use super::{floor_abs, signed_speed, Elementwise, LawError, Proportional, RadialLaw};
use nalgebra::{SVector, Vector6};
use std::fmt;

/// Elementwise sliding surface `s = de + Phi(e)` with derivative floor `delta`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingSurface<L> {
    law: L,
    delta: f64,
}

impl<L: RadialLaw> SlidingSurface<L> {
    /// Surface from a law and the floor `delta > 0` of `|e|` in `Phi'(e)`.
    pub fn new(law: L, delta: f64) -> Result<Self, LawError> {
        super::check("delta", delta, "delta > 0", delta > 0.0)?;
        Ok(SlidingSurface { law, delta })
    }
    /// The surface's law.
    pub fn law(&self) -> &L {
        &self.law
    }
    /// The floor `delta`.
    pub fn delta(&self) -> f64 {
        self.delta
    }
    /// `Phi(e)` elementwise.
    #[inline]
    pub fn phi<const N: usize>(&self, e: &SVector<f64, N>) -> SVector<f64, N> {
        e.map(|x| signed_speed(&self.law, x))
    }
    /// `s = de + Phi(e)` (units of `de`, rad/s for joints).
    #[inline]
    pub fn surface<const N: usize>(
        &self,
        e: &SVector<f64, N>,
        de: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        de + self.phi(e)
    }
    /// `Phi'(e)` elementwise, floored: `g'(max(|e_i|, delta))` (1/s).
    #[inline]
    pub fn phi_derivative<const N: usize>(&self, e: &SVector<f64, N>) -> SVector<f64, N> {
        e.map(|x| self.law.speed_derivative(floor_abs(x, self.delta)))
    }
    /// `d Phi(e)/dt = Phi'(e) de` elementwise, the term the controller
    /// subtracts from `qdd_d` (rad/s^2 for joints); with the floor this is
    /// bounded by `g'(delta) |de|`.
    #[inline]
    pub fn phi_rate<const N: usize>(
        &self,
        e: &SVector<f64, N>,
        de: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        self.phi_derivative(e).component_mul(de)
    }
}

/// A sliding-mode tracking law: the surface `s = de + Phi(e)` and the
/// reaching law `Phi_r(s)` ([`Elementwise::value`]), so that the commanded
/// acceleration is `qdd_d - Phi'(e) de - Phi_r(s)` (less the robust term).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingMode<S, R> {
    pub surface: SlidingSurface<S>,
    pub reaching: Elementwise<R>,
}

impl<S, R> TrackingLaw for SlidingMode<S, R>
where
    S: RadialLaw + fmt::Debug + Send + Sync,
    R: RadialLaw + fmt::Debug + Send + Sync,
{
    #[inline]
    fn terms(&self, e: &Vector6<f64>, de: &Vector6<f64>) -> (Vector6<f64>, Vector6<f64>) {
        let s = self.surface.surface(e, de);
        (s, self.surface.phi_rate(e, de) + self.reaching.value(&s))
    }
}

/// A surface alone is a tracking law without reaching term (the
/// conventional law: only the robust term `k sat(s/phi)` reaches `s = 0`).
impl<S: RadialLaw + fmt::Debug + Send + Sync> TrackingLaw for SlidingSurface<S> {
    #[inline]
    fn terms(&self, e: &Vector6<f64>, de: &Vector6<f64>) -> (Vector6<f64>, Vector6<f64>) {
        (self.surface(e, de), self.phi_rate(e, de))
    }
}

/// Boundary-layer saturation of the robust term `k sat(s/phi)` (paper eq. 72,
/// docs/model.md section 7, `phi = 0.05`): elementwise `clamp(s_i/phi, -1, 1)`.
/// `phi <= 0` (or `NaN`) gives the discontinuous `sign(s_i)` (0 at 0); a `NaN`
/// component stays `NaN`.
pub fn sat<const N: usize>(s: &SVector<f64, N>, phi: f64) -> SVector<f64, N> {
    s.map(|x| {
        if x.is_nan() {
            x
        } else if phi > 0.0 {
            (x / phi).clamp(-1.0, 1.0)
        } else if x == 0.0 {
            0.0
        } else {
            x.signum()
        }
    })
}

impl SlidingSurface<Proportional> {
    /// The conventional linear surface `s = de + lambda e`, `lambda >= 0`
    /// (1/s; `lambda = 2` in docs/model.md section 7), whose `Phi'(e) = lambda`.
    pub fn linear(lambda: f64) -> Result<Self, LawError> {
        SlidingSurface::new(Proportional::new(lambda)?, 1e-6)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::*;
    use super::super::{ExplicitTime, FiniteTimePower, PredefinedTime};
    use super::*;

    /// `d/dt Phi(e(t)) = Phi'(e) de` against central differences along a smooth
    /// error trajectory away from zero, for each surface.
    fn check_rate<L: RadialLaw + Copy>(surf: SlidingSurface<L>) {
        let a = Vector6::new(0.3, -0.2, 0.5, -0.6, 0.1, 0.4);
        let w = Vector6::new(1.0, 2.0, 0.7, 1.3, 0.4, 2.2);
        let e = |t: f64| Vector6::from_fn(|i, _| a[i] * (w[i] * t).cos() + 0.05 * (i as f64 + 1.0));
        let de = |t: f64| Vector6::from_fn(|i, _| -a[i] * w[i] * (w[i] * t).sin());
        let mut rng = Rng(51);
        let h = 1e-6;
        for _ in 0..50 {
            let t = rng.range(0.0, 5.0);
            let (e0, de0) = (e(t), de(t));
            if e0.iter().any(|x| x.abs() < 1e-2) {
                continue;
            }
            let fd = (surf.phi(&e(t + h)) - surf.phi(&e(t - h))) / (2.0 * h);
            let an = surf.phi_rate(&e0, &de0);
            assert!((fd - an).norm() < 1e-6 * (1.0 + an.norm()), "{fd} vs {an}");
            assert_eq!(surf.surface(&e0, &de0), de0 + surf.phi(&e0));
        }
    }

    #[test]
    fn surface_rates_match_finite_differences() {
        check_rate(SlidingSurface::new(ExplicitTime::new(0.05, 0.3, 2.5).unwrap(), 1e-6).unwrap());
        check_rate(SlidingSurface::new(PredefinedTime::new(0.3, 2.5).unwrap(), 1e-6).unwrap());
        check_rate(SlidingSurface::new(FiniteTimePower::new(1.0, 0.5).unwrap(), 1e-6).unwrap());
        check_rate(SlidingSurface::linear(2.0).unwrap());
    }

    #[test]
    fn explicit_time_surface_is_the_paper_form() {
        let (esc, m, tc): (f64, f64, f64) = (0.05, 0.3, 2.5);
        let s = SlidingSurface::new(ExplicitTime::new(esc, m, tc).unwrap(), 1e-6).unwrap();
        let k1 = esc.powf(m) / (m * tc);
        let e = Vector6::<f64>::new(0.1, -0.02, 1e-8, 0.0, -0.5, 3e-3);
        let de = Vector6::new(0.3, 0.1, -0.2, 0.5, 0.0, -1.0);
        let lit_s = de + e.map(|x| k1 * x.abs().powf(1.0 - m) * x.signum());
        assert!((s.surface(&e, &de) - lit_s).norm() < 1e-14);
        let lit_rate =
            Vector6::from_fn(|i, _| k1 * (1.0 - m) * e[i].abs().max(1e-6).powf(-m) * de[i]);
        assert!((s.phi_rate(&e, &de) - lit_rate).norm() < 1e-12 * lit_rate.norm());
        // bounded at e = 0 by g'(delta) |de|
        let bound = k1 * (1.0 - m) * 1e-6f64.powf(-m);
        assert!((s.phi_rate(&e, &de)[3] - bound * 0.5).abs() < 1e-9);
        assert!(s.phi_rate(&e, &de).iter().all(|v| v.is_finite()));
    }

    #[test]
    fn saturation() {
        let s = Vector6::new(-1.0, -0.05, -0.01, 0.0, 0.02, 0.3);
        let out = sat(&s, 0.05);
        let expect = Vector6::new(-1.0, -1.0, -0.2, 0.0, 0.4, 1.0);
        assert!((out - expect).norm() < 1e-15);
        assert_eq!(sat(&s, 0.0), Vector6::new(-1.0, -1.0, -1.0, 0.0, 1.0, 1.0));
        assert!(sat(&Vector6::repeat(f64::NAN), 0.05)[0].is_nan());
    }

    #[test]
    fn linear_surface() {
        let s = SlidingSurface::linear(2.0).unwrap();
        let e = Vector6::new(0.1, -0.2, 0.0, 0.4, -0.5, 0.6);
        let de = Vector6::new(1.0, 0.0, -1.0, 0.5, 0.2, -0.3);
        assert!((s.surface(&e, &de) - (de + e * 2.0)).norm() < 1e-15);
        assert!((s.phi_rate(&e, &de) - de * 2.0).norm() < 1e-15);
        assert!(SlidingSurface::linear(-1.0).is_err());
        assert!(SlidingSurface::new(Proportional::new(1.0).unwrap(), 0.0).is_err());
    }

    /// On the surface (`de = -Phi(e)`), the explicit-time error settles at
    /// `T_c (|e0|/e_sc)^m` per joint: the sliding phase of Proposition 2.
    #[test]
    fn sliding_phase_settles_at_the_closed_form() {
        let law = ExplicitTime::new(0.05, 0.3, 2.5).unwrap();
        let s = SlidingSurface::new(law, 1e-6).unwrap();
        let e0 = Vector6::new(0.05, -0.03, 0.01, -0.002, 0.04, 0.0005);
        let times = component_times(|e| -s.phi(e), e0, |_| 1e-4, 1e-9, 5.0);
        for i in 0..6 {
            let expect = law.time_between(e0[i].abs(), 1e-9);
            let t = times[i].unwrap();
            assert!((t - expect).abs() / expect < 0.01);
            assert!(t <= 2.5);
        }
    }
}
