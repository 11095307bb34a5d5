//! Convergence laws of the planner and the tracking controller.
//!
//! Every law here is *radial*: it is fixed by one scalar speed profile
//! `g(r) >= 0`, `r >= 0`, `g(0) = 0` ([`RadialLaw`]), the speed at which a
//! magnitude `r` decreases, `r_dot = -g(r)`. Two vector forms are built from it:
//!
//! * [`NormForm`] (the planner's laws, paper eq. 56): acts on the whole vector,
//!   `x_dot = -g(||x||) x / ||x||`, so `||x||` obeys `r_dot = -g(r)` and the
//!   direction is kept.
//! * [`Elementwise`] (the tracker's laws, eqs. 63-65): each component on its own,
//!   `x_dot_i = -g(|x_i|) sign(x_i)`, the paper's `sig(.)` notation. The
//!   signed profile `Phi(x) = g(|x|) sign(x)` and its derivative
//!   `Phi'(x) = g'(|x|)` are what sliding surfaces need ([`sliding`]).
//!
//! Both forms implement [`ConvergenceLaw`], generic over the dimension `N`
//! (`N = 6` for the planner's pose error and the six joints), with fixed-size
//! `nalgebra` vectors and no heap allocation.
//!
//! The laws (each module documents its formula and source):
//!
//! | type | `g(r)` | settling time from `r0` |
//! |---|---|---|
//! | [`ExplicitTime`] (Lemma 1, eq. 56) | `(x_c^m/(m T)) r^(1-m)` | `T (r0/x_c)^m` |
//! | [`PredefinedTime`] (refs 13, 22, 24) | `exp(r^p) r^(1-p)/(p T)` | `T (1 - exp(-r0^p)) < T` |
//! | [`FiniteTime`] (refs 26, 27, planner) | `c 2^-alpha r^(2 alpha - 1)` | `V0^(1-alpha)/(c (1-alpha))`, `V0 = r0^2/2` |
//! | [`FiniteTimePower`] (tracker, `rho sig(s)^g`) | `k r^gamma` | `r0^(1-gamma)/(k (1-gamma))` |
//! | [`Proportional`] | `k r` | infinite (exponential) |
//!
//! The planner and the tracker choose among these laws through the
//! [`registry`]: a table of planning laws and one of tracking laws, a row
//! per law with its interface name and value, its gains and its build
//! function. A new law is a file here and a row there.
//!
//! # Numbers
//!
//! Rates are exactly zero at zero (no `0/0`). The factors `g'(r)`, singular at
//! `r = 0` for the finite-time-type laws (`r^-m`), are only ever evaluated
//! with the floor [`floor_abs`]`(r, delta) = max(|r|, delta)`, `delta > 0`
//! (docs/model.md section 7: `|e|_d = max(|e|, delta)`, `delta = 1e-6`).
//! Non-finite inputs give non-finite outputs (no panic); for the
//! predefined-time law `exp(r^p)` overflows to infinity when `r^p > 709`.

mod explicit_time;
mod finite_time;
mod predefined_time;
mod proportional;
pub mod registry;
pub mod sliding;

pub use explicit_time::ExplicitTime;
pub use finite_time::{FiniteTime, FiniteTimePower};
pub use predefined_time::PredefinedTime;
pub use proportional::Proportional;
pub use sliding::{sat, SlidingMode, SlidingSurface};

use nalgebra::SVector;
use std::fmt;

/// A parameter of a law is out of its range (or not finite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawError {
    /// parameter name as in the paper / docs/model.md
    pub name: &'static str,
    /// the value given
    pub value: f64,
    /// the allowed range, e.g. `"0 < m < 1/2"`
    pub expected: &'static str,
}

impl fmt::Display for LawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "gain {} = {} is out of range: expected {}",
            self.name,
            crate::fmtnum::Num(self.value),
            self.expected
        )
    }
}

impl std::error::Error for LawError {}

/// Checks `ok(value)` and that `value` is finite.
pub(crate) fn check(
    name: &'static str,
    value: f64,
    expected: &'static str,
    ok: bool,
) -> Result<(), LawError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(LawError {
            name,
            value,
            expected,
        })
    }
}

/// A scalar speed profile `g(r)`, `r >= 0`: the magnitude obeys `r_dot = -g(r)`.
pub trait RadialLaw {
    /// `g(r)` (units of `r` per second); `g(0) = 0`.
    fn speed(&self, r: f64) -> f64;
    /// `g(r) / r` for `r > 0` (1/s), computed without forming `0/0`; the gain
    /// of the vector-norm form `x_dot = -(g(||x||)/||x||) x`. May be infinite
    /// at `r = 0`; callers treat `x = 0` separately.
    fn gain(&self, r: f64) -> f64;
    /// `g'(r)` (1/s), for `r > 0`; singular at `r = 0` for finite-time-type
    /// laws: use [`RadialLaw::speed_derivative_floored`].
    fn speed_derivative(&self, r: f64) -> f64;
    /// `g'(max(|r|, delta))`, finite for `delta > 0` (see [`floor_abs`]).
    fn speed_derivative_floored(&self, r: f64, delta: f64) -> f64 {
        self.speed_derivative(floor_abs(r, delta))
    }
    /// Exact time (s) for the magnitude to fall from `r0` to `r1` under
    /// `r_dot = -g(r)` (`int_{r1}^{r0} dr / g(r)`); 0 if `r1 >= r0`,
    /// `f64::INFINITY` if `r1` is never reached (asymptotic laws, `r1 = 0`).
    fn time_between(&self, r0: f64, r1: f64) -> f64;
    /// Exact settling time (s) from `r0` to zero: `time_between(r0, 0)`.
    fn settling_time(&self, r0: f64) -> f64 {
        self.time_between(r0, 0.0)
    }
}

/// A vector convergence law `x_dot = f(x)` in `R^N`.
pub trait ConvergenceLaw<const N: usize> {
    /// `x_dot = f(x)`; exactly zero at `x = 0`.
    fn rate(&self, x: &SVector<f64, N>) -> SVector<f64, N>;
    /// Exact time (s) at which the solution from `x0` reaches zero
    /// (`f64::INFINITY` for an asymptotic law).
    fn settling_time(&self, x0: &SVector<f64, N>) -> f64;
}

/// `|x|` floored at `delta`: `max(|x|, delta)`. Use it wherever a factor such as
/// `|e|^-m` (singular at 0) must stay finite: with `delta > 0` the factor is
/// bounded by `delta^-m`. `NaN` in gives `NaN` out; a `delta <= 0` or `NaN`
/// gives no floor (plain `|x|`).
#[inline]
pub fn floor_abs(x: f64, delta: f64) -> f64 {
    let a = x.abs();
    if a.is_nan() {
        a
    } else if delta > a {
        delta
    } else {
        a
    }
}

/// `sig(x)^a = |x|^a sign(x)`, with `sig(0)^a = 0` for every `a`.
#[inline]
pub fn sig(x: f64, a: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        x.abs().powf(a).copysign(x)
    }
}

/// The signed profile `Phi(x) = g(|x|) sign(x)`, `Phi(0) = 0`.
#[inline]
pub fn signed_speed<L: RadialLaw + ?Sized>(law: &L, x: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        law.speed(x.abs()).copysign(x)
    }
}

/// The vector-norm form `x_dot = -g(||x||) x / ||x||` of a radial law (paper
/// eq. 56 for [`ExplicitTime`]); `||x||` is the Euclidean norm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormForm<L>(pub L);

impl<L: RadialLaw, const N: usize> ConvergenceLaw<N> for NormForm<L> {
    #[inline]
    fn rate(&self, x: &SVector<f64, N>) -> SVector<f64, N> {
        let r = x.norm();
        if r == 0.0 {
            SVector::zeros()
        } else {
            x * (-self.0.gain(r))
        }
    }
    fn settling_time(&self, x0: &SVector<f64, N>) -> f64 {
        self.0.settling_time(x0.norm())
    }
}

/// The elementwise form `x_dot_i = -g(|x_i|) sign(x_i) = -Phi(x_i)` of a radial
/// law (paper eqs. 63-64 for [`ExplicitTime`]: `-(x_c^m/(m T)) sig(x_i)^(1-m)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elementwise<L>(pub L);

impl<L: RadialLaw> Elementwise<L> {
    /// `Phi(x)` elementwise, `Phi(x_i) = g(|x_i|) sign(x_i)` (so `rate = -Phi`).
    #[inline]
    pub fn value<const N: usize>(&self, x: &SVector<f64, N>) -> SVector<f64, N> {
        x.map(|xi| signed_speed(&self.0, xi))
    }
    /// `Phi'(x_i) = g'(max(|x_i|, delta))` elementwise (the diagonal of the
    /// Jacobian of `Phi`, floored, see [`floor_abs`]).
    #[inline]
    pub fn derivative<const N: usize>(&self, x: &SVector<f64, N>, delta: f64) -> SVector<f64, N> {
        x.map(|xi| self.0.speed_derivative_floored(xi, delta))
    }
    /// Each component's exact settling time `settling_time(|x_i0|)` (s).
    pub fn component_settling_times<const N: usize>(
        &self,
        x0: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        x0.map(|xi| self.0.settling_time(xi.abs()))
    }
}

impl<L: RadialLaw, const N: usize> ConvergenceLaw<N> for Elementwise<L> {
    #[inline]
    fn rate(&self, x: &SVector<f64, N>) -> SVector<f64, N> {
        x.map(|xi| -signed_speed(&self.0, xi))
    }
    /// The largest component settling time.
    fn settling_time(&self, x0: &SVector<f64, N>) -> f64 {
        self.component_settling_times(x0)
            .iter()
            .fold(0.0, |a: f64, &b| a.max(b))
    }
}

#[cfg(test)]
pub(crate) mod testutil {
    //! Seeded RNG, integrators and common imports for the law tests.
    use super::*;
    pub use super::{signed_speed, ConvergenceLaw, Elementwise, NormForm};
    pub use nalgebra::Vector6;

    /// Tolerance of the settling-time comparisons.
    pub const EPS: f64 = 1e-9;

    /// splitmix64.
    pub struct Rng(pub u64);
    impl Rng {
        pub fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        /// uniform in [0, 1)
        pub fn uniform(&mut self) -> f64 {
            (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
        }
        pub fn range(&mut self, a: f64, b: f64) -> f64 {
            a + (b - a) * self.uniform()
        }
        /// standard normal (Box-Muller)
        pub fn normal(&mut self) -> f64 {
            let u1 = 1.0 - self.uniform();
            let u2 = self.uniform();
            (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
        }
        /// uniformly distributed direction in R^N
        pub fn direction<const N: usize>(&mut self) -> SVector<f64, N> {
            loop {
                let v = SVector::<f64, N>::from_fn(|_, _| self.normal());
                let n = v.norm();
                if n > 1e-6 {
                    return v / n;
                }
            }
        }
        /// random vectors of norm in (0, r_max]: even draws uniform in the
        /// norm, odd draws log-uniform over four decades
        pub fn ball<const N: usize>(&mut self, k: usize, r_max: f64) -> SVector<f64, N> {
            let r = if k.is_multiple_of(2) {
                r_max * (1.0 - self.uniform())
            } else {
                r_max * 10f64.powf(-4.0 * self.uniform())
            };
            self.direction::<N>() * r
        }
    }

    pub fn rk4_step<const N: usize>(
        f: &impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
        x: &SVector<f64, N>,
        h: f64,
    ) -> SVector<f64, N> {
        let k1 = f(x);
        let k2 = f(&(x + k1 * (h / 2.0)));
        let k3 = f(&(x + k2 * (h / 2.0)));
        let k4 = f(&(x + k3 * h));
        x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
    }

    /// Integrates `x_dot = f(x)` with RK4 from `x0`, step `step(x)` (fixed or
    /// state-dependent), until `measure(x) < eps`; returns the crossing time
    /// (linearly interpolated within the last step), or `None` after `t_max`.
    pub fn time_to_threshold<const N: usize>(
        f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
        x0: SVector<f64, N>,
        step: impl Fn(&SVector<f64, N>) -> f64,
        measure: impl Fn(&SVector<f64, N>) -> f64,
        eps: f64,
        t_max: f64,
    ) -> Option<f64> {
        let mut x = x0;
        let mut t = 0.0;
        let mut m = measure(&x);
        if m < eps {
            return Some(0.0);
        }
        while t < t_max {
            let h = step(&x);
            let xn = rk4_step(&f, &x, h);
            let mn = measure(&xn);
            if mn < eps {
                return Some(t + h * (m - eps) / (m - mn));
            }
            x = xn;
            m = mn;
            t += h;
        }
        None
    }

    /// RK4 integration of `x_dot = f(x)`, recording the first time each
    /// component satisfies `|x_i| < eps`; the step is the smallest
    /// `step(|x_i|)` over the components not yet settled (a constant for a
    /// fixed step).
    pub fn component_times<const N: usize>(
        f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
        x0: SVector<f64, N>,
        step: impl Fn(f64) -> f64,
        eps: f64,
        t_max: f64,
    ) -> [Option<f64>; N] {
        let mut out = [None; N];
        let mut x = x0;
        let mut t = 0.0;
        for i in 0..N {
            if x[i].abs() < eps {
                out[i] = Some(0.0);
            }
        }
        while t < t_max && out.iter().any(|o| o.is_none()) {
            let h = (0..N)
                .filter(|&i| out[i].is_none())
                .map(|i| step(x[i].abs()))
                .fold(f64::INFINITY, f64::min);
            let xn = rk4_step(&f, &x, h);
            for i in 0..N {
                if out[i].is_none() && xn[i].abs() < eps {
                    let (a, b) = (x[i].abs(), xn[i].abs());
                    out[i] = Some(t + h * (a - eps) / (a - b));
                }
            }
            x = xn;
            t += h;
        }
        out
    }

    /// central finite difference of a scalar function
    pub fn fd(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
        (f(x + h) - f(x - h)) / (2.0 * h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector6;

    #[test]
    fn floor_and_sig_helpers() {
        assert_eq!(floor_abs(0.0, 1e-6), 1e-6);
        assert_eq!(floor_abs(-3.0, 1e-6), 3.0);
        assert_eq!(floor_abs(-1e-9, 1e-6), 1e-6);
        assert!(floor_abs(f64::NAN, 1e-6).is_nan());
        assert_eq!(floor_abs(-2e-7, 0.0), 2e-7);
        assert_eq!(sig(0.0, 0.7), 0.0);
        assert_eq!(sig(0.0, 0.0), 0.0);
        assert!((sig(-4.0, 0.5) + 2.0).abs() < 1e-15);
        assert!((sig(8.0, 1.0 / 3.0) - 2.0).abs() < 1e-15);
    }

    #[test]
    fn zero_state_gives_zero_rate_for_every_law() {
        let z = Vector6::<f64>::zeros();
        let et = ExplicitTime::new(3.0, 0.25, 5.0).unwrap();
        let pt = PredefinedTime::new(0.3, 5.0).unwrap();
        let ft = FiniteTime::new(0.2, 0.7).unwrap();
        let fp = FiniteTimePower::new(2.0, 0.5).unwrap();
        let pr = Proportional::new(3.0).unwrap();
        macro_rules! both {
            ($l:expr) => {{
                let a = ConvergenceLaw::<6>::rate(&NormForm($l), &z);
                let b = ConvergenceLaw::<6>::rate(&Elementwise($l), &z);
                assert_eq!(a, z);
                assert_eq!(b, z);
                assert_eq!(ConvergenceLaw::<6>::settling_time(&NormForm($l), &z), 0.0);
                // the smallest positive number gives a finite rate
                let tiny = Vector6::new(f64::MIN_POSITIVE * 1e-10, 0.0, 0.0, 0.0, 0.0, 0.0);
                let a = ConvergenceLaw::<6>::rate(&NormForm($l), &tiny);
                let b = ConvergenceLaw::<6>::rate(&Elementwise($l), &tiny);
                assert!(a.iter().all(|v| v.is_finite()));
                assert!(b.iter().all(|v| v.is_finite()));
                assert!(a[0] <= 0.0 && b[0] <= 0.0);
                // floored derivative is finite at zero
                let d = Elementwise($l).derivative(&z, 1e-6);
                assert!(d.iter().all(|v| v.is_finite() && *v > 0.0));
            }};
        }
        both!(et);
        both!(pt);
        both!(ft);
        both!(fp);
        both!(pr);
    }

    #[test]
    fn nan_propagates_without_panic() {
        let et = NormForm(ExplicitTime::new(3.0, 0.25, 5.0).unwrap());
        let x = Vector6::new(f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0);
        assert!(et.rate(&x).iter().any(|v| v.is_nan()));
        let el = Elementwise(ExplicitTime::new(3.0, 0.25, 5.0).unwrap());
        assert!(el.rate(&x)[0].is_nan());
    }
}
