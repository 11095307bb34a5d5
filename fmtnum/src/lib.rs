//! Numbers in messages: [`Num`] prints an `f64` in the shortest form that
//! reads back exactly, in exponent notation for very large and very small
//! magnitudes (`1e300`, `1.5e-12`), plainly otherwise (`0.001`, `5`, `-2.5`);
//! [`Nums`] prints a slice of them as `[a, b, c]`.
//!
//! Rust's `{}` of an `f64` also reads back exactly but never uses an
//! exponent (`1e300` becomes 301 digits); `{:e}` always does (`5e0`). The
//! switch points are those of Python's `repr` (exponent below `1e-4` and from
//! `1e16` on), so a value reads the same in a message and in a Python session.

use std::fmt;

/// An `f64` for messages: shortest exact form (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            f.write_str("NaN")
        } else if x.is_infinite() {
            f.write_str(if x > 0.0 { "inf" } else { "-inf" })
        } else if x == 0.0 || (1e-4..1e16).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// A slice of `f64` for messages: `[1, 0.5, 1e300]`.
#[derive(Clone, Copy, Debug)]
pub struct Nums<'a>(pub &'a [f64]);

impl fmt::Display for Nums<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[")?;
        for (i, &x) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            fmt::Display::fmt(&Num(x), f)?;
        }
        f.write_str("]")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(x: f64) -> String {
        Num(x).to_string()
    }

    #[test]
    fn shortest_forms() {
        assert_eq!(s(1e300), "1e300");
        assert_eq!(s(-1e300), "-1e300");
        assert_eq!(s(1e-12), "1e-12");
        assert_eq!(s(1.5e-12), "1.5e-12");
        assert_eq!(s(0.001), "0.001");
        assert_eq!(s(1e-4), "0.0001");
        assert_eq!(s(9.9e-5), "9.9e-5");
        assert_eq!(s(5.0), "5");
        assert_eq!(s(-2.5), "-2.5");
        assert_eq!(s(0.0), "0");
        assert_eq!(s(-0.0), "-0");
        assert_eq!(s(1e15), "1000000000000000");
        assert_eq!(s(1e16), "1e16");
        assert_eq!(s(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(s(f64::MAX), "1.7976931348623157e308");
        assert_eq!(s(f64::MIN_POSITIVE / 2.0), "1.1125369292536007e-308");
        assert_eq!(s(f64::NAN), "NaN");
        assert_eq!(s(f64::INFINITY), "inf");
        assert_eq!(s(f64::NEG_INFINITY), "-inf");
        assert_eq!(Nums(&[1.0, 1e300, 0.5]).to_string(), "[1, 1e300, 0.5]");
        assert_eq!(Nums(&[]).to_string(), "[]");
    }

    #[test]
    fn reads_back_exactly() {
        let mut x = 1.234_567_890_123e-310_f64;
        while x.is_finite() {
            for v in [x, -x, x * 3.0, x / 7.0] {
                let text = s(v);
                assert_eq!(
                    text.parse::<f64>().unwrap().to_bits(),
                    v.to_bits(),
                    "{text}"
                );
            }
            x *= 10.0;
        }
    }
}
