//! Piecewise-constant-curvature kinematics of one segment (paper Section 3.1,
//! eqs. 1-9; docs/model.md section 1), in singularity-free bending coordinates.
//!
//! The paper describes a segment by `(phi, theta)`: the section at arc
//! parameter `s in [0, 1]` sits at `Rz(phi) p(theta, s)`,
//! `p = (l/theta) [1 - cos(s theta), 0, sin(s theta)]`, with orientation
//! `Rz(phi) Ry(s theta) Rz(-phi)`. That orientation is the rotation by `s theta`
//! about `(-sin phi, cos phi, 0)`, i.e. the rotation vector
//! `rho = s E x`, `E = [[0,-1],[1,0],[0,0]]`, in the bending coordinates
//! `x = (a, b) = (theta cos phi, theta sin phi)` (Della Santina et al., RA-L 2020).
//! In `x` everything is an entire function of `w = s^2 (a^2 + b^2)`:
//!
//! * `R = I + c1(w) [rho]x + c2(w) [rho]x^2` (Rodrigues),
//! * `p = l (s^2 c2(w) [a, b, 0] + s c1(w) e_z)`,
//! * angular velocity in the segment's start frame `omega = J_l(rho) s E xdot`,
//!   `J_l = I + c2(w) [rho]x + c3(w) [rho]x^2` (left Jacobian of SO(3)),
//!
//! with `c_k(w) = sum_n (-w)^n / (2n + k)!` (`c1 = sin u/u`, `c2 = (1 - cos u)/u^2`,
//! `c3 = (u - sin u)/u^3`, `u = sqrt w`). The series is used for `w < 1`, so
//! `theta = 0` and tiny `theta` are exact and smooth; closed forms above.

use nalgebra::{Matrix3, Matrix3x2, Vector2, Vector3};

/// `c_k(w)` for k = 1, 2, 3 and their first and second derivatives in `w`.
#[derive(Clone, Copy, Debug, Default)]
pub struct SeriesFns {
    /// `[c1, c2, c3]`
    pub c: [f64; 3],
    /// `[c1', c2', c3']`
    pub d1: [f64; 3],
    /// `[c1'', c2'', c3'']`
    pub d2: [f64; 3],
}

/// Number of series terms for `w < 1`: the first omitted term of `c1` is below 1e-26.
const SERIES_TERMS: usize = 13;

/// `COEF[k-1][n] = (-1)^n / (2n + k)!`.
const COEF: [[f64; SERIES_TERMS]; 3] = {
    let mut t = [[0.0; SERIES_TERMS]; 3];
    let mut k = 1;
    while k <= 3 {
        let mut n = 0;
        while n < SERIES_TERMS {
            let mut f = 1.0;
            let mut i = 2;
            while i <= 2 * n + k {
                f *= i as f64;
                i += 1;
            }
            t[k - 1][n] = if n % 2 == 0 { 1.0 / f } else { -1.0 / f };
            n += 1;
        }
        k += 1;
    }
    t
};

/// Horner coefficients of the `order`-th derivatives of the series:
/// `[k-1][m] = (m+order)!/m! COEF[k-1][m+order]` (the integer factor formed
/// exactly, then one rounding in the product).
const fn derivative_coef<const N: usize>(order: usize) -> [[f64; N]; 3] {
    let mut t = [[0.0; N]; 3];
    let mut k = 0;
    while k < 3 {
        let mut m = 0;
        while m < N {
            let mut factor = 1;
            let mut i = m + 1;
            while i <= m + order {
                factor *= i;
                i += 1;
            }
            t[k][m] = COEF[k][m + order] * factor as f64;
            m += 1;
        }
        k += 1;
    }
    t
}

/// First derivatives: `D1[k-1][m] = (m+1) COEF[k-1][m+1]`.
const D1: [[f64; SERIES_TERMS - 1]; 3] = derivative_coef(1);

/// Second derivatives: `D2[k-1][m] = (m+2)(m+1) COEF[k-1][m+2]`.
const D2: [[f64; SERIES_TERMS - 2]; 3] = derivative_coef(2);

#[inline]
fn horner<const N: usize>(a: &[f64; N], w: f64) -> f64 {
    a.iter().rev().fold(0.0, |acc, c| acc * w + c)
}

/// Evaluates [`SeriesFns`] at `w >= 0`.
pub fn series_fns(w: f64) -> SeriesFns {
    series_fns_to(w, true)
}

/// [`series_fns`] without the second derivatives (`d2` left zero) when
/// `second` is false: all that positions and Jacobians need.
pub fn series_fns_to(w: f64, second: bool) -> SeriesFns {
    let mut out = SeriesFns::default();
    if w < 1.0 {
        for k in 0..3 {
            out.c[k] = horner(&COEF[k], w);
            out.d1[k] = horner(&D1[k], w);
            if second {
                out.d2[k] = horner(&D2[k], w);
            }
        }
    } else {
        let u = w.sqrt();
        let (s, co) = u.sin_cos();
        let c0 = co;
        let c1 = s / u;
        let c2 = (1.0 - co) / w;
        let c3 = (1.0 - c1) / w;
        // c_k' = (c_{k-1} - k c_k) / (2w),  c_k'' = (c_{k-1}' - (k+2) c_k') / (2w)
        let c0d = -0.5 * c1;
        let c1d = (c0 - c1) / (2.0 * w);
        let c2d = (c1 - 2.0 * c2) / (2.0 * w);
        let c3d = (c2 - 3.0 * c3) / (2.0 * w);
        out.c = [c1, c2, c3];
        out.d1 = [c1d, c2d, c3d];
        out.d2 = [
            (c0d - 3.0 * c1d) / (2.0 * w),
            (c1d - 4.0 * c2d) / (2.0 * w),
            (c2d - 5.0 * c3d) / (2.0 * w),
        ];
    }
    out
}

/// Terms enough for `w < 1`: the omitted tail of every `c_k`, `c_k'` and
/// `c_k''` is below 2e-18 of its value at `w = 1`.
const SHORT_TERMS: usize = 9;

/// `COEF`, `D1` and `D2` cut to [`SHORT_TERMS`].
const fn cut<const N: usize>(a: &[[f64; N]; 3]) -> [[f64; SHORT_TERMS]; 3] {
    let mut t = [[0.0; SHORT_TERMS]; 3];
    let mut k = 0;
    while k < 3 {
        let mut m = 0;
        while m < SHORT_TERMS {
            t[k][m] = a[k][m];
            m += 1;
        }
        k += 1;
    }
    t
}
const COEF_SHORT: [[f64; SHORT_TERMS]; 3] = cut(&COEF);
const D1_SHORT: [[f64; SHORT_TERMS]; 3] = cut(&D1);
const D2_SHORT: [[f64; SHORT_TERMS]; 3] = cut(&D2);

/// [`series_fns`] with the series cut to the terms that count in double
/// precision, and without `c3''` (`d2[2]` left zero), which no section
/// quantity uses: the same values to rounding, for the dynamics' recursion.
pub(crate) fn series_fns_short(w: f64) -> SeriesFns {
    if w < 1.0 {
        SeriesFns {
            c: [
                horner(&COEF_SHORT[0], w),
                horner(&COEF_SHORT[1], w),
                horner(&COEF_SHORT[2], w),
            ],
            d1: [
                horner(&D1_SHORT[0], w),
                horner(&D1_SHORT[1], w),
                horner(&D1_SHORT[2], w),
            ],
            d2: [horner(&D2_SHORT[0], w), horner(&D2_SHORT[1], w), 0.0],
        }
    } else {
        let u = w.sqrt();
        let (s, co) = u.sin_cos();
        let h = 0.5 / w;
        let c1 = s / u;
        let c2 = (1.0 - co) / w;
        let c3 = (1.0 - c1) / w;
        let c0d = -0.5 * c1;
        let c1d = (co - c1) * h;
        let c2d = (c1 - 2.0 * c2) * h;
        let c3d = (c2 - 3.0 * c3) * h;
        SeriesFns {
            c: [c1, c2, c3],
            d1: [c1d, c2d, c3d],
            d2: [(c0d - 3.0 * c1d) * h, (c1d - 4.0 * c2d) * h, 0.0],
        }
    }
}

/// Kinematics of the section at arc parameter `s` of one segment, in the
/// segment's start frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct Section {
    /// Position of the section (m).
    pub p: Vector3<f64>,
    /// Orientation of the section frame.
    pub r: Matrix3<f64>,
    /// `dp/dx` (m per unit bending coordinate), columns `(a, b)`.
    pub dp: Matrix3x2<f64>,
    /// Angular-velocity map: `omega = om * xdot` (rad/s, start frame).
    pub om: Matrix3x2<f64>,
}

/// Velocity-product terms of a section for a bending rate `xd` (with `xdd = 0`).
#[derive(Clone, Copy, Debug)]
pub struct SectionBias {
    /// `d^2 p/dx^2 [xd, xd]` (m/s^2).
    pub p: Vector3<f64>,
    /// `(d om/dt) xd` (rad/s^2).
    pub om: Vector3<f64>,
}

#[inline]
fn e_map(v: &Vector2<f64>) -> Vector3<f64> {
    Vector3::new(-v.y, v.x, 0.0)
}

/// Pose, `dp/dx` and the angular-velocity map of the section at `s` (paper
/// eqs. 1-5 rewritten in bending coordinates; module doc).
pub fn section(l: f64, x: &Vector2<f64>, s: f64) -> Section {
    section_from(l, x, s, &series_fns_to(s * s * x.norm_squared(), false))
}

/// [`section`] and [`section_bias`] sharing one series evaluation.
pub fn section_and_bias(
    l: f64,
    x: &Vector2<f64>,
    xd: &Vector2<f64>,
    s: f64,
) -> (Section, SectionBias) {
    let f = series_fns(s * s * x.norm_squared());
    (section_from(l, x, s, &f), bias_from(l, x, xd, s, &f))
}

/// [`section`] from the series `f` at `w = s^2 |x|^2`.
pub(crate) fn section_from(l: f64, x: &Vector2<f64>, s: f64, f: &SeriesFns) -> Section {
    let [c1, c2, c3] = f.c;
    let rho = e_map(x) * s;
    let k = rho.cross_matrix();
    let k2 = k * k;
    let r = Matrix3::identity() + k * c1 + k2 * c2;
    let v = Vector3::new(x.x, x.y, 0.0);
    let ez = Vector3::z();
    let p = (v * (s * s * c2) + ez * (s * c1)) * l;
    let mut dp = Matrix3x2::zeros();
    for j in 0..2 {
        let dw = 2.0 * s * s * x[j];
        let mut ej = Vector3::zeros();
        ej[j] = 1.0;
        let col = (v * (s * s * f.d1[1] * dw) + ej * (s * s * c2) + ez * (s * f.d1[0] * dw)) * l;
        dp.set_column(j, &col);
    }
    let jl = Matrix3::identity() + k * c2 + k2 * c3;
    // s E = s [[0,-1],[1,0],[0,0]]
    let mut om = Matrix3x2::zeros();
    om.set_column(0, &(jl.column(1) * s));
    om.set_column(1, &(-jl.column(0) * s));
    Section { p, r, dp, om }
}

/// [`section_from`] written out for the rotation vector's zero third
/// component (`rho = s (-b, a, 0)`, `[rho]x^2 = rho rho^T - |rho|^2 I`):
/// the same values to rounding in fewer operations.
pub(crate) fn section_sparse(l: f64, x: &Vector2<f64>, s: f64, f: &SeriesFns) -> Section {
    let [c1, c2, c3] = f.c;
    let (r1, r2) = (-s * x.y, s * x.x);
    let (q11, q12, q22) = (r1 * r1, r1 * r2, r2 * r2);
    let nn = q11 + q22;
    // I + ca [rho]x + cb [rho]x^2
    let rod = |ca: f64, cb: f64| {
        Matrix3::new(
            1.0 - cb * q22,
            cb * q12,
            ca * r2,
            cb * q12,
            1.0 - cb * q11,
            -ca * r1,
            -ca * r2,
            ca * r1,
            1.0 - cb * nn,
        )
    };
    let r = rod(c1, c2);
    let jl = rod(c2, c3);
    let s2 = s * s;
    let p = Vector3::new(l * s2 * c2 * x.x, l * s2 * c2 * x.y, l * s * c1);
    let g1 = 2.0 * s2 * s2 * f.d1[1] * l;
    let g0 = 2.0 * s2 * s * f.d1[0] * l;
    let e = l * s2 * c2;
    let dp = Matrix3x2::new(
        g1 * x.x * x.x + e,
        g1 * x.x * x.y,
        g1 * x.y * x.x,
        g1 * x.y * x.y + e,
        g0 * x.x,
        g0 * x.y,
    );
    let om = Matrix3x2::new(
        jl[(0, 1)] * s,
        -jl[(0, 0)] * s,
        jl[(1, 1)] * s,
        -jl[(1, 0)] * s,
        jl[(2, 1)] * s,
        -jl[(2, 0)] * s,
    );
    Section { p, r, dp, om }
}

/// Velocity-product terms of the section at `s` for bending rates `xd`.
pub fn section_bias(l: f64, x: &Vector2<f64>, xd: &Vector2<f64>, s: f64) -> SectionBias {
    bias_from(l, x, xd, s, &series_fns(s * s * x.norm_squared()))
}

/// [`section_bias`] from the series `f` at `w = s^2 |x|^2`.
pub(crate) fn bias_from(
    l: f64,
    x: &Vector2<f64>,
    xd: &Vector2<f64>,
    s: f64,
    f: &SeriesFns,
) -> SectionBias {
    let s2 = s * s;
    let dw = 2.0 * s2 * x.dot(xd);
    let ddw = 2.0 * s2 * xd.norm_squared();
    let v = Vector3::new(x.x, x.y, 0.0);
    let vd = Vector3::new(xd.x, xd.y, 0.0);
    let ez = Vector3::z();
    let p = (v * (s2 * (f.d2[1] * dw * dw + f.d1[1] * ddw))
        + vd * (2.0 * s2 * f.d1[1] * dw)
        + ez * (s * (f.d2[0] * dw * dw + f.d1[0] * ddw)))
        * l;
    let rho = e_map(x) * s;
    let rhod = e_map(xd) * s;
    let rxd = rho.cross(&rhod);
    // d/dt(J_l) rhod = c2' dw (rho x rhod) + c3' dw rho x (rho x rhod) + c3 rhod x (rho x rhod)
    let om = rxd * (f.d1[1] * dw) + rho.cross(&rxd) * (f.d1[2] * dw) + rhod.cross(&rxd) * f.c[2];
    SectionBias { p, om }
}

/// [`bias_from`] written out for the zero third components of `rho` and
/// `rhod` (`rho x rhod` is along `e_z`): the same values to rounding in
/// fewer operations.
pub(crate) fn bias_sparse(
    l: f64,
    x: &Vector2<f64>,
    xd: &Vector2<f64>,
    s: f64,
    f: &SeriesFns,
) -> SectionBias {
    let s2 = s * s;
    let dw = 2.0 * s2 * x.dot(xd);
    let ddw = 2.0 * s2 * xd.norm_squared();
    let gv = s2 * (f.d2[1] * dw * dw + f.d1[1] * ddw) * l;
    let gd = 2.0 * s2 * f.d1[1] * dw * l;
    let gz = s * (f.d2[0] * dw * dw + f.d1[0] * ddw) * l;
    let p = Vector3::new(x.x * gv + xd.x * gd, x.y * gv + xd.y * gd, gz);
    let (r1, r2) = (-s * x.y, s * x.x);
    let (q1, q2) = (-s * xd.y, s * xd.x);
    let z = r1 * q2 - r2 * q1;
    let e = f.d1[2] * dw;
    let c3 = f.c[2];
    let om = Vector3::new(
        z * (r2 * e + q2 * c3),
        -z * (r1 * e + q1 * c3),
        z * (f.d1[1] * dw),
    );
    SectionBias { p, om }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn closed(w: f64) -> [f64; 3] {
        let u = w.sqrt();
        [u.sin() / u, (1.0 - u.cos()) / w, (u - u.sin()) / (u * w)]
    }

    #[test]
    fn series_matches_closed_form_and_is_continuous() {
        for &w in &[0.3, 0.7, 0.999999, 1.0, 1.000001, 2.0, 9.8] {
            let f = series_fns(w);
            let c = closed(w);
            for (k, (a, b)) in f.c.iter().zip(c.iter()).enumerate() {
                assert!((a - b).abs() < 1e-14, "w={w} k={k}");
            }
            // derivatives against central differences of the values
            let h = 1e-5;
            let (fp, fm) = (series_fns(w + h), series_fns(w - h));
            for k in 0..3 {
                let d1 = (fp.c[k] - fm.c[k]) / (2.0 * h);
                let d2 = (fp.d1[k] - fm.d1[k]) / (2.0 * h);
                assert!(
                    (d1 - f.d1[k]).abs() < 1e-9,
                    "d1 w={w} k={k}: {d1} vs {}",
                    f.d1[k]
                );
                assert!(
                    (d2 - f.d2[k]).abs() < 1e-9,
                    "d2 w={w} k={k}: {d2} vs {}",
                    f.d2[k]
                );
            }
        }
        let z = series_fns(0.0);
        assert_eq!(z.c, [1.0, 0.5, 1.0 / 6.0]);
        assert_eq!(z.d1, [-1.0 / 6.0, -1.0 / 24.0, -1.0 / 120.0]);
    }

    #[test]
    fn section_matches_paper_form() {
        let l = 0.45;
        for &(phi, theta, s) in &[
            (0.8f64, 0.8f64, 1.0f64),
            (-2.0, 2.9, 0.35),
            (1.0, 1e-3, 0.7),
        ] {
            let x = Vector2::new(theta * phi.cos(), theta * phi.sin());
            let sec = section(l, &x, s);
            let rz =
                |a: f64| Matrix3::new(a.cos(), -a.sin(), 0.0, a.sin(), a.cos(), 0.0, 0.0, 0.0, 1.0);
            let ry =
                |a: f64| Matrix3::new(a.cos(), 0.0, a.sin(), 0.0, 1.0, 0.0, -a.sin(), 0.0, a.cos());
            let p = rz(phi)
                * Vector3::new(1.0 - (s * theta).cos(), 0.0, (s * theta).sin())
                * (l / theta);
            let r = rz(phi) * ry(s * theta) * rz(-phi);
            assert!((sec.p - p).norm() < 1e-12);
            assert!((sec.r - r).norm() < 1e-12);
        }
        let straight = section(l, &Vector2::zeros(), 0.5);
        assert_eq!(straight.p, Vector3::new(0.0, 0.0, 0.225));
        assert_eq!(straight.r, Matrix3::identity());
    }
}

#[cfg(test)]
mod short_tests {
    use super::*;

    #[test]
    fn short_series_and_sparse_forms_equal_the_full_ones() {
        let l = 0.45;
        for j in 0..400 {
            let w = j as f64 * 0.025;
            let (a, b) = (series_fns(w), series_fns_short(w));
            for k in 0..3 {
                assert!((a.c[k] - b.c[k]).abs() <= 4e-16 * a.c[k].abs(), "c w={w}");
                assert!(
                    (a.d1[k] - b.d1[k]).abs() <= 1e-15 * a.d1[k].abs(),
                    "d1 w={w}"
                );
            }
            for k in 0..2 {
                assert!(
                    (a.d2[k] - b.d2[k]).abs() <= 1e-14 * a.d2[k].abs(),
                    "d2 w={w}"
                );
            }
        }
        for &(x, s) in &[
            (Vector2::new(0.3, -0.5), 0.6),
            (Vector2::new(1e-9, 0.0), 1.0),
            (Vector2::new(0.0, 0.0), 0.5),
            (Vector2::new(-2.0, 2.2), 1.0),
            (Vector2::new(1.1, 0.4), 0.35),
        ] {
            let f = series_fns(s * s * x.norm_squared());
            let xd = Vector2::new(0.7 - x.y, -0.4 + 0.5 * x.x);
            let (a, b) = (bias_from(l, &x, &xd, s, &f), bias_sparse(l, &x, &xd, s, &f));
            assert!((a.p - b.p).amax() <= 1e-15 * (1.0 + a.p.amax()));
            assert!((a.om - b.om).amax() <= 1e-15 * (1.0 + a.om.amax()));
            let (a, b) = (section_from(l, &x, s, &f), section_sparse(l, &x, s, &f));
            assert!((a.p - b.p).amax() <= 1e-16);
            assert!((a.r - b.r).amax() <= 1e-15);
            assert!((a.dp - b.dp).amax() <= 1e-15);
            assert!((a.om - b.om).amax() <= 1e-15);
        }
    }
}

#[cfg(test)]
mod fd_tests {
    use super::*;

    #[test]
    fn section_derivatives_match_finite_differences() {
        let l = 0.45;
        // `a` equals the finite difference `fd` to `tol` relative to `1 + |fd|`
        let close = |a: Vector3<f64>, fd: Vector3<f64>, tol: f64, what: &str| {
            assert!(
                (a - fd).norm() < tol * (1.0 + fd.norm()),
                "{what}: {a} vs {fd}"
            );
        };
        for &(x, xd, s) in &[
            (Vector2::new(0.3, -0.5), Vector2::new(0.7, 0.2), 0.6),
            (Vector2::new(1e-9, 0.0), Vector2::new(0.7, -0.4), 1.0),
            (Vector2::new(0.0, 0.0), Vector2::new(0.7, -0.4), 0.5),
            (Vector2::new(-2.0, 2.2), Vector2::new(-0.3, 0.9), 1.0),
        ] {
            let h = 1e-6;
            let sec = section(l, &x, s);
            let (sp, sm) = (section(l, &(x + xd * h), s), section(l, &(x - xd * h), s));
            close(sec.dp * xd, (sp.p - sm.p) / (2.0 * h), 1e-8, "dp");
            let d = sp.r * sm.r.transpose();
            let w_fd = nalgebra::UnitQuaternion::from_matrix(&d).scaled_axis() / (2.0 * h);
            close(sec.om * xd, w_fd, 1e-8, "om");
            let b = section_bias(l, &x, &xd, s);
            close(b.p, (sp.dp * xd - sm.dp * xd) / (2.0 * h), 1e-7, "p bias");
            close(b.om, (sp.om * xd - sm.om * xd) / (2.0 * h), 1e-7, "om bias");
        }
    }
}
