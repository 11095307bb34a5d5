//! Proportional law (planner comparator method 3, Section 7.1; docs/model.md
//! section 5): `e_dot = -K e`, `g(r) = K r`, `K = 3` in the paper. Asymptotic:
//! the magnitude falls from `r0` to `r1` in `ln(r0/r1)/K` and never reaches 0.
//! `K = 0` is allowed and means no feedback (planner method 4, DLS only).
//! It is also the surface function of the conventional linear sliding
//! surface `s = de + lambda e` (see [`super::sliding`]).

use super::{check, LawError, RadialLaw};

/// Proportional law: `g(r) = K r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Proportional {
    k: f64,
}

impl Proportional {
    /// `K >= 0` (1/s).
    pub fn new(k: f64) -> Result<Self, LawError> {
        check("K", k, "K >= 0", k >= 0.0)?;
        Ok(Proportional { k })
    }
    /// `K` (1/s)
    pub fn k(&self) -> f64 {
        self.k
    }
}

impl RadialLaw for Proportional {
    /// `K r`
    #[inline]
    fn speed(&self, r: f64) -> f64 {
        self.k * r
    }
    /// `K`
    #[inline]
    fn gain(&self, _r: f64) -> f64 {
        self.k
    }
    /// `K`
    #[inline]
    fn speed_derivative(&self, _r: f64) -> f64 {
        self.k
    }
    /// `ln(r0/r1)/K`; infinite for `r1 = 0 < r0` or `K = 0`.
    fn time_between(&self, r0: f64, r1: f64) -> f64 {
        if r1 >= r0 {
            0.0
        } else if r1 <= 0.0 || self.k == 0.0 {
            f64::INFINITY
        } else {
            (r0 / r1).ln() / self.k
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::*;
    use super::*;

    #[test]
    fn exponential_decay() {
        let k = 3.0;
        let law = Proportional::new(k).unwrap();
        assert!(Proportional::new(-1.0).is_err());
        let f = NormForm(law);
        let mut rng = Rng(41);
        for i in 0..20 {
            let e0: Vector6<f64> = rng.ball(i, 3.0);
            assert_eq!(f.rate(&e0), -e0 * k);
            assert_eq!(f.settling_time(&e0), f64::INFINITY);
            let eps = 1e-9;
            let expect = (e0.norm() / eps).ln() / k;
            assert!((law.time_between(e0.norm(), eps) - expect).abs() < 1e-12);
            let t =
                time_to_threshold(|x| f.rate(x), e0, |_| 1e-3, |x| x.norm(), eps, 20.0).unwrap();
            assert!((t - expect).abs() / expect < 0.01, "{t} vs {expect}");
        }
        let off = NormForm(Proportional::new(0.0).unwrap());
        assert_eq!(off.rate(&Vector6::repeat(1.0)), Vector6::zeros());
        assert_eq!(
            Proportional::new(0.0).unwrap().time_between(1.0, 0.5),
            f64::INFINITY
        );
    }
}
