//! The composite-inertia evaluation of `M` and `C nu` (the equations are in
//! the doc of [`super`]): a configuration pass ([`configure`]) that fills
//! [`Terms`], and a velocity pass ([`velocity_terms`]) that takes them and
//! `nu`.

use super::super::kinematics::{place_pose, section_motion, Configuration, Motion};
use super::super::params::SEGMENTS;
use super::super::pcc::{bias_sparse, section_sparse, series_fns_short, SeriesFns};
use super::super::robot::{BodyData, Data, Matrix12, Model, Vector12};
use nalgebra::{Matrix2, Matrix3, Matrix3x2, Vector2, Vector3};

/// What the configuration pass keeps of one body: its section in the
/// start frame of its segment (start-frame axes, offset from the start
/// point) and the series it was evaluated from.
#[derive(Clone, Copy, Debug, Default)]
struct BodyTerms {
    /// Offset of the body from the segment's start point (m).
    p: Vector3<f64>,
    /// `dp/dx` (m/rad), the segment's two columns.
    dp: Matrix3x2<f64>,
    /// Angular-velocity map (rad/s per rad/s).
    om: Matrix3x2<f64>,
    /// Rotational inertia `R_s I R_s^T` (kg m^2).
    inertia: Matrix3<f64>,
    /// `I om`, per column (kg m^2 per rad/s of a coordinate's rate).
    iom: Matrix3x2<f64>,
    /// `c_k(w)` and derivatives at `w = s^2 |x_i|^2`.
    series: SeriesFns,
}

/// What the configuration pass keeps of one segment.
#[derive(Clone, Copy, Debug, Default)]
struct SegmentTerms {
    /// The series of the end section (`s = 1`).
    end_series: SeriesFns,
    /// `R_i p_end`: the end frame's offset from the start point (m).
    end_offset: Vector3<f64>,
    /// Twist at the base centre of mass `r0` of the end frame per unit rate
    /// of the segment's coordinates: linear (m/s) and angular (rad/s) rows.
    s_v: Matrix3x2<f64>,
    s_w: Matrix3x2<f64>,
    /// The segment's bodies as one rigid body, in the start frame's axes
    /// about its start point: `(m, h, I)` (kg, kg m, kg m^2).
    inertia: Composite,
    /// Their momentum per unit rate of the segment's own coordinates,
    /// `F_d = sum m_k dp_kd` (kg m) and `sum p_k x m_k dp_kd + I_k om_kd`
    /// (kg m^2), same axes and point.
    own_f: Matrix3x2<f64>,
    own_n: Matrix3x2<f64>,
}

/// The configuration-only terms of the last configuration [`configure`]
/// was run at.
#[derive(Clone, Debug)]
pub(crate) struct Terms {
    /// The configuration these terms are of (`None`: none yet).
    pub(crate) at: Option<Configuration>,
    bodies: Vec<BodyTerms>,
    segments: [SegmentTerms; SEGMENTS],
    /// Poses and Jacobian columns of the base frame and the segment frames
    /// (velocity fields unset).
    frames: [BodyData; SEGMENTS + 1],
    /// The base's rotational inertia in the inertial frame (kg m^2).
    base_inertia: Matrix3<f64>,
    /// `R0 mount` (m).
    mount: Vector3<f64>,
    mass: Matrix12,
    /// The velocity forms of the segments at this configuration (`None`:
    /// not built yet; [`velocity_forms`]).
    forms: Option<[SegmentForms; SEGMENTS]>,
}

impl Terms {
    pub(crate) fn new(model: &Model) -> Self {
        Self {
            at: None,
            bodies: vec![BodyTerms::default(); model.bodies.len()],
            segments: [SegmentTerms::default(); SEGMENTS],
            frames: [BodyData::default(); SEGMENTS + 1],
            base_inertia: Matrix3::zeros(),
            mount: Vector3::zeros(),
            mass: Matrix12::zeros(),
            forms: None,
        }
    }
}

#[inline]
fn seg2(v: &[f64], i: usize) -> Vector2<f64> {
    Vector2::new(v[2 * i], v[2 * i + 1])
}

/// A wrench (N, N m about `r0`) or a spatial inertia's action on a twist.
#[derive(Clone, Copy, Debug, Default)]
struct Composite {
    /// Mass (kg).
    m: f64,
    /// First moment about the reference point, `sum m_k r_k` (kg m).
    h: Vector3<f64>,
    /// Rotational inertia about the reference point (kg m^2).
    i: Matrix3<f64>,
}

impl Composite {
    /// Momentum `(f, n about the point)` of the bodies moving rigidly with
    /// the twist `(v at the point, w)`.
    #[inline]
    fn apply(&self, v: &Vector3<f64>, w: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        (v * self.m + w.cross(&self.h), self.h.cross(v) + self.i * w)
    }

    /// The same bodies with axes turned by `r` and the reference point
    /// moved by `-d` (the old point sits at `d` from the new one).
    #[inline]
    fn moved(&self, r: &Matrix3<f64>, d: &Vector3<f64>) -> Self {
        let h = r * self.h;
        let i = r * self.i * r.transpose();
        let (hx, dx) = (h.cross_matrix(), d.cross_matrix());
        let i = i - hx * dx - dx * hx - dx * dx * self.m;
        Self {
            m: self.m,
            h: h + d * self.m,
            // symmetric to the last bit
            i: (i + i.transpose()) * 0.5,
        }
    }

    #[inline]
    fn add(&mut self, o: &Self) {
        self.m += o.m;
        self.h += o.h;
        self.i += o.i;
    }
}

/// Rotational inertia `r diag(d) r^T` (symmetric, kg m^2); for `d.x = d.y`
/// (a disc or rod element), `d.x I + (d.z - d.x) z z^T` with `z = r e_z`.
#[inline]
fn rotated_inertia(r: &Matrix3<f64>, d: &Vector3<f64>) -> Matrix3<f64> {
    if d.x == d.y {
        let z = r.column(2);
        return Matrix3::from_diagonal_element(d.x) + z * z.transpose() * (d.z - d.x);
    }
    let mut rd = *r;
    for c in 0..3 {
        let mut col = rd.column_mut(c);
        col *= d[c];
    }
    let mut out = Matrix3::zeros();
    for a in 0..3 {
        for b in a..3 {
            let v = rd.row(a).dot(&r.row(b));
            out[(a, b)] = v;
            out[(b, a)] = v;
        }
    }
    out
}

/// Runs the configuration pass at `cfg` into `data.terms` unless they are
/// of `cfg` already: every body's section, the segment frames' poses and
/// Jacobian columns, every body's position (`data.bodies[k].p`) and `M`.
pub(crate) fn configure(model: &Model, data: &mut Data, cfg: &Configuration) {
    if data.terms.at.as_ref() == Some(cfg) {
        return;
    }
    let t = &mut data.terms;
    let l = model.params.seg_length;
    let r0 = cfg.q0.to_rotation_matrix().into_inner();
    let p0 = cfg.r0;
    t.base_inertia = rotated_inertia(&r0, &model.params.base_inertia);
    t.mount = r0 * model.params.mount;
    let f0 = &mut t.frames[0];
    f0.p = p0 + t.mount;
    f0.r = r0;
    f0.jv = nalgebra::Matrix3x6::zeros();
    f0.jw = nalgebra::Matrix3x6::zeros();
    f0.ncols = 0;
    let mut seg_inertia = [Composite::default(); SEGMENTS];
    // the segment's own columns: momentum (f, n about r0) and the block of M
    let mut own_f = [Matrix3x2::<f64>::zeros(); SEGMENTS];
    let mut own_n = [Matrix3x2::<f64>::zeros(); SEGMENTS];
    let mut own_m = [Matrix2::<f64>::zeros(); SEGMENTS];
    let mut k = 0;
    for i in 0..SEGMENTS {
        let xi = seg2(cfg.x.as_slice(), i);
        let x2 = xi.norm_squared();
        let (done, next) = t.frames.split_at_mut(i + 1);
        let (f, fe) = (&done[i], &mut next[0]);
        let mut comp = Composite::default();
        let mut fo = Matrix3x2::zeros();
        let mut no = Matrix3x2::zeros();
        let mut mo = Matrix2::zeros();
        while k < model.bodies.len() && model.bodies[k].segment == i {
            let body = &model.bodies[k];
            let s = body.s;
            let series = series_fns_short(s * s * x2);
            let sec = section_sparse(l, &xi, s, &series);
            let il = rotated_inertia(&sec.r, &body.inertia);
            let m = body.mass;
            let p = sec.p;
            comp.m += m;
            comp.h += p * m;
            comp.i +=
                il + (Matrix3::from_diagonal_element(p.norm_squared()) - p * p.transpose()) * m;
            let mut iom = Matrix3x2::zeros();
            for d in 0..2 {
                let fv = sec.dp.column(d) * m;
                let ij = il * sec.om.column(d);
                fo.set_column(d, &(fo.column(d) + fv));
                no.set_column(d, &(no.column(d) + p.cross(&fv) + ij));
                iom.set_column(d, &ij);
            }
            for d in 0..2 {
                for c in 0..=d {
                    mo[(c, d)] += sec.dp.column(c).dot(&sec.dp.column(d)) * m
                        + sec.om.column(c).dot(&iom.column(d));
                }
            }
            data.bodies[k].p = f.p + f.r * p;
            t.bodies[k] = BodyTerms {
                p,
                dp: sec.dp,
                om: sec.om,
                inertia: il,
                iom,
                series,
            };
            k += 1;
        }
        let end_series = series_fns_short(x2);
        let end = section_sparse(l, &xi, 1.0, &end_series);
        let end_offset = place_pose(f, i, &end, fe);
        let c0 = 2 * i;
        let s_w = fe.jw.fixed_view::<3, 2>(0, c0).into_owned();
        let mut s_v = fe.jv.fixed_view::<3, 2>(0, c0).into_owned();
        let back = p0 - fe.p;
        for d in 0..2 {
            let col = s_v.column(d) + s_w.column(d).cross(&back);
            s_v.set_column(d, &col);
        }
        t.segments[i] = SegmentTerms {
            end_series,
            end_offset,
            s_v,
            s_w,
            inertia: comp,
            own_f: fo,
            own_n: no,
        };
        // to inertial axes about r0
        let d = f.p - p0;
        seg_inertia[i] = comp.moved(&f.r, &d);
        let fw = f.r * fo;
        let mut nw = f.r * no;
        for c in 0..2 {
            let col = nw.column(c) + d.cross(&fw.column(c));
            nw.set_column(c, &col);
        }
        own_f[i] = fw;
        own_n[i] = nw;
        own_m[i] = mo;
    }
    // tip to base: the composite of the segments after j acts on j's columns
    let mm = &mut t.mass;
    let mut after = Composite::default();
    let mut col_f = [Matrix3x2::<f64>::zeros(); SEGMENTS];
    let mut col_n = [Matrix3x2::<f64>::zeros(); SEGMENTS];
    for j in (0..SEGMENTS).rev() {
        let sg = &t.segments[j];
        let mut g_f = Matrix3x2::zeros();
        let mut g_n = Matrix3x2::zeros();
        for d in 0..2 {
            let (gf, gn) = after.apply(
                &sg.s_v.column(d).into_owned(),
                &sg.s_w.column(d).into_owned(),
            );
            g_f.set_column(d, &gf);
            g_n.set_column(d, &gn);
        }
        col_f[j] = own_f[j] + g_f;
        col_n[j] = own_n[j] + g_n;
        for d in 0..2 {
            for c in 0..=d {
                let v = own_m[j][(c, d)]
                    + sg.s_v.column(c).dot(&g_f.column(d))
                    + sg.s_w.column(c).dot(&g_n.column(d));
                mm[(6 + 2 * j + c, 6 + 2 * j + d)] = v;
                mm[(6 + 2 * j + d, 6 + 2 * j + c)] = v;
            }
        }
        for (i, si) in t.segments.iter().enumerate().take(j) {
            for c in 0..2 {
                for d in 0..2 {
                    let v = si.s_v.column(c).dot(&col_f[j].column(d))
                        + si.s_w.column(c).dot(&col_n[j].column(d));
                    mm[(6 + 2 * i + c, 6 + 2 * j + d)] = v;
                    mm[(6 + 2 * j + d, 6 + 2 * i + c)] = v;
                }
            }
        }
        for d in 0..2 {
            for r in 0..3 {
                mm[(r, 6 + 2 * j + d)] = col_f[j][(r, d)];
                mm[(6 + 2 * j + d, r)] = col_f[j][(r, d)];
                mm[(3 + r, 6 + 2 * j + d)] = col_n[j][(r, d)];
                mm[(6 + 2 * j + d, 3 + r)] = col_n[j][(r, d)];
            }
        }
        after.add(&seg_inertia[j]);
    }
    let mtot = after.m + model.params.base_mass;
    let hx = after.h.cross_matrix();
    mm.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * mtot));
    mm.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hx));
    mm.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx);
    mm.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(after.i + t.base_inertia));
    t.at = Some(*cfg);
    t.forms = None;
}

/// The velocity-product wrench of one segment's bodies as forms in the
/// motion of its start frame (start-frame axes, about its start point):
/// with that frame's angular velocity `w`, `Jdot nu` (`a`, `alpha`) and the
/// segment's rates `xd`, the sums of the velocity pass over the bodies,
/// `B = (f, n) = sum (f_k, p_k x f_k + t_k)` and `C_own = sum dp_k^T f_k +
/// om_k^T t_k`, are
///
/// * `f = m a + alpha x h + w x (w x h) + 2 w x (F xd) + Tf(xd)`,
/// * `n = h x a + I alpha + w x (I w) + sum_d xd_d B_d w + Tn(xd)`,
/// * `C_own,c = F_c . a + N_c . alpha + w^T Q_c w + (xd_1, -xd_0)_c (w . u) + Tc(xd)`,
///
/// where `(m, h, I)` is the segment's rigid inertia, `F_d = sum m dp_d`,
/// `N_d = sum p x m dp_d + I_k om_d` (the own momentum columns), and, with
/// `P_d = sum m dp_d p^T`, `g_d = tr P_d`, `Y_d = sum I_k om_d`,
/// `S_d = sum Z + Z^T` (`Z = [om_d]x I_k`):
/// `B_d = 2 g_d 1 - 2 P_d + S_d - [Y_d]x`, `Q_c = P_c - S_c/2 - g_c 1`,
/// `u = sum 2 m dp_1 x dp_0 + om_1 x I om_0 - om_0 x I om_1 + I (om_0 x om_1)`;
/// `T(xd)` are the terms quadratic in `xd` alone (the sections' `d2p`,
/// `omdot` and `w_rel x I w_rel`), kept per monomial `xd_0^2`, `xd_0 xd_1`,
/// `xd_1^2`. Everything the bodies contribute is summed once per
/// configuration; each velocity is then a few dozen operations per segment.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct SegmentForms {
    b: [Matrix3<f64>; 2],
    q: [Matrix3<f64>; 2],
    u: Vector3<f64>,
    tf: [Vector3<f64>; 3],
    tn: [Vector3<f64>; 3],
    tc: [Vector2<f64>; 3],
}

/// The monomials `(xd_0^2, xd_0 xd_1, xd_1^2)`.
#[inline]
fn monomials(xd: &Vector2<f64>) -> [f64; 3] {
    [xd.x * xd.x, xd.x * xd.y, xd.y * xd.y]
}

/// `[a]x b` for every column `b` of `m`: `[a]x m` (3x3).
#[inline]
fn cross_columns(a: &Vector3<f64>, m: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::from_columns(&[
        a.cross(&m.column(0).into_owned()),
        a.cross(&m.column(1).into_owned()),
        a.cross(&m.column(2).into_owned()),
    ])
}

/// [`SegmentForms`] of every segment from the configuration terms `t` of
/// `cfg` (run [`configure`] first).
fn velocity_forms(model: &Model, t: &Terms, cfg: &Configuration) -> [SegmentForms; SEGMENTS] {
    let l = model.params.seg_length;
    let mut out = [SegmentForms::default(); SEGMENTS];
    let mut k = 0;
    for (i, sf) in out.iter_mut().enumerate() {
        let x = seg2(cfg.x.as_slice(), i);
        let mut pd = [Matrix3::<f64>::zeros(); 2];
        let mut sd = [Matrix3::<f64>::zeros(); 2];
        let mut yd = [Vector3::<f64>::zeros(); 2];
        let mut u = Vector3::zeros();
        // The terms quadratic in xd alone. With `dw = 2 s^2 x . xd`,
        // `ddw = 2 s^2 |xd|^2`, `zeta = x_0 xd_1 - x_1 xd_0`
        // (pcc::bias_sparse), per monomial `mo` of xd: the section's
        // `d2p = (a1 X2 + a2 D) xh + 2 a2 v + (g1 X2 + g2 D) e_z` and
        // `omdot = Z (r xh + sg e_z) + ta w` with the segment's
        // `xh = (x, 0)`, `X2 = (x_0^2, 2 x_0 x_1, x_1^2)`, `D = (1, 0, 1)`,
        // `Z = (-x_0 x_1, x_0^2 - x_1^2, x_0 x_1)`, the vectors `v`, `w` of
        // the monomial, and the body's scalars `a1 = 4 s^6 l c2''`,
        // `a2 = 2 s^4 l c2'`, `g1 = 4 s^5 l c1''`, `g2 = 2 s^3 l c1'`,
        // `r = 2 s^5 c3'`, `sg = 2 s^4 c2'`, `ta = s^3 c3`: the bodies' sums
        // weight a few vectors and matrices by those scalars, and
        // `w_rel x I w_rel` has `om_c . (...) = +-(om_0 x om_1) . I om_d`.
        let (mut sa1, mut sa2, mut sg1, mut sg2) = (0.0, 0.0, 0.0, 0.0);
        let mut pa = [Vector3::<f64>::zeros(); 4];
        let mut ir = [Matrix3::<f64>::zeros(); 3];
        let mut gyro = [Vector3::<f64>::zeros(); 3];
        let mut dx = [[0.0f64; 4]; 2];
        let mut dv = [Vector2::<f64>::zeros(); 2];
        let mut yr = [0.0f64; 2];
        let mut yt = [Vector2::<f64>::zeros(); 2];
        let mut ny = [0.0f64; 2];
        while k < model.bodies.len() && model.bodies[k].segment == i {
            let body = &model.bodies[k];
            let bt = &t.bodies[k];
            let (m, p, il) = (body.mass, bt.p, &bt.inertia);
            let mp = p * m;
            let (dp0, dp1) = (bt.dp.column(0).into_owned(), bt.dp.column(1).into_owned());
            let (om0, om1) = (bt.om.column(0).into_owned(), bt.om.column(1).into_owned());
            let (y0, y1) = (bt.iom.column(0).into_owned(), bt.iom.column(1).into_owned());
            for (d, (dpd, omd)) in [(&dp0, &om0), (&dp1, &om1)].into_iter().enumerate() {
                pd[d] += dpd * mp.transpose();
                let z = cross_columns(omd, il);
                sd[d] += z + z.transpose();
            }
            yd[0] += y0;
            yd[1] += y1;
            let n = om0.cross(&om1);
            let (c01, c10) = (om0.cross(&y1), om1.cross(&y0));
            u += dp1.cross(&dp0) * (2.0 * m) + c10 - c01 + il * n;
            gyro[0] += om0.cross(&y0);
            gyro[1] += c01 + c10;
            gyro[2] += om1.cross(&y1);
            ny[0] += n.dot(&y0);
            ny[1] += n.dot(&y1);
            let f = &bt.series;
            let s = body.s;
            let s2 = s * s;
            let s3 = s2 * s;
            let s4 = s2 * s2;
            let ma1 = m * 4.0 * s4 * s2 * l * f.d2[1];
            let ma2 = m * 2.0 * s4 * l * f.d1[1];
            let mg1 = m * 4.0 * s4 * s * l * f.d2[0];
            let mg2 = m * 2.0 * s3 * l * f.d1[0];
            let (r, sg, ta) = (2.0 * s4 * s * f.d1[2], 2.0 * s4 * f.d1[1], s3 * f.c[2]);
            sa1 += ma1;
            sa2 += ma2;
            sg1 += mg1;
            sg2 += mg2;
            pa[0] += p * ma1;
            pa[1] += p * ma2;
            pa[2] += p * mg1;
            pa[3] += p * mg2;
            ir[0] += il * r;
            ir[1] += il * sg;
            ir[2] += il * ta;
            for (c, (dpc, yc)) in [(&dp0, &y0), (&dp1, &y1)].into_iter().enumerate() {
                let dxh = dpc.x * x.x + dpc.y * x.y;
                dx[c][0] += ma1 * dxh;
                dx[c][1] += ma2 * dxh;
                dx[c][2] += mg1 * dpc.z;
                dx[c][3] += mg2 * dpc.z;
                dv[c] += Vector2::new(dpc.x, dpc.y) * ma2;
                yr[c] += r * (yc.x * x.x + yc.y * x.y) + sg * yc.z;
                yt[c] += Vector2::new(yc.x, yc.y) * ta;
            }
            k += 1;
        }
        for d in 0..2 {
            let g = pd[d].trace();
            let e = Matrix3::from_diagonal_element(g);
            sf.b[d] = e * 2.0 - pd[d] * 2.0 + sd[d] - yd[d].cross_matrix();
            sf.q[d] = pd[d] - sd[d] * 0.5 - e;
        }
        sf.u = u;
        let xh = Vector3::new(x.x, x.y, 0.0);
        let ez = Vector3::z();
        let x2 = [x.x * x.x, 2.0 * x.x * x.y, x.y * x.y];
        let dd = [1.0, 0.0, 1.0];
        let zz = [-x.x * x.y, x.x * x.x - x.y * x.y, x.x * x.y];
        let v = [
            Vector2::new(x.x, 0.0),
            Vector2::new(x.y, x.x),
            Vector2::new(0.0, x.y),
        ];
        let w = [
            Vector2::new(-x.y, 0.0),
            Vector2::new(x.x, -x.y),
            Vector2::new(0.0, x.x),
        ];
        let ir_dir = ir[0] * xh + ir[1] * ez;
        for mo in 0..3 {
            let (v3, w3) = (
                Vector3::new(v[mo].x, v[mo].y, 0.0),
                Vector3::new(w[mo].x, w[mo].y, 0.0),
            );
            let (cx, cz) = (x2[mo], dd[mo]);
            sf.tf[mo] = xh * (sa1 * cx + sa2 * cz) + v3 * (2.0 * sa2) + ez * (sg1 * cx + sg2 * cz);
            sf.tn[mo] = (pa[0] * cx + pa[1] * cz).cross(&xh)
                + (pa[1] * 2.0).cross(&v3)
                + (pa[2] * cx + pa[3] * cz).cross(&ez)
                + ir_dir * zz[mo]
                + ir[2] * w3
                + gyro[mo];
            for c in 0..2 {
                sf.tc[mo][c] = dx[c][0] * cx
                    + dx[c][1] * cz
                    + 2.0 * dv[c].dot(&v[mo])
                    + dx[c][2] * cx
                    + dx[c][3] * cz
                    + yr[c] * zz[mo]
                    + yt[c].dot(&w[mo]);
            }
        }
        // w_rel x I w_rel seen by the own columns
        sf.tc[1][0] += ny[0];
        sf.tc[2][0] += ny[1];
        sf.tc[0][1] -= ny[0];
        sf.tc[1][1] -= ny[1];
    }
    out
}

/// `C(cfg, nu) nu` at the configuration whose terms `data` holds (`None`
/// when it holds none) by the segments' velocity forms, built at the first
/// call at a configuration ([`SegmentForms`]; equal to the velocity pass to
/// rounding): for many velocities at one configuration. `data`'s frames,
/// `M` and `C nu` are left as they were.
pub(crate) fn velocity_bias_by_forms(
    model: &Model,
    data: &mut Data,
    nu: &Vector12,
) -> Option<Vector12> {
    let cfg = data.terms.at?;
    if data.terms.forms.is_none() {
        data.terms.forms = Some(velocity_forms(model, &data.terms, &cfg));
    }
    let t = &data.terms;
    let mut motion = [Motion::default(); SEGMENTS + 1];
    Some(velocity_pass(
        model,
        t,
        &cfg,
        nu,
        &mut motion,
        t.forms.as_ref(),
    ))
}

/// The velocity pass at `(cfg, nu)` from the configuration terms of `cfg`
/// (run [`configure`] first): the frames' poses and velocities into
/// `data.frames`, `C nu` into `data.bias`, and `M` into `data.mass`.
pub(crate) fn velocity_terms(model: &Model, data: &mut Data, cfg: &Configuration, nu: &Vector12) {
    let mut motion = [Motion::default(); SEGMENTS + 1];
    let bias = velocity_pass(model, &data.terms, cfg, nu, &mut motion, None);
    let t = &data.terms;
    data.mass = t.mass;
    data.r0 = t.frames[0].r;
    data.p0 = cfg.r0;
    data.frames = t.frames;
    for (f, m) in data.frames.iter_mut().zip(motion.iter()) {
        m.set(f);
    }
    data.bias = bias;
}

/// `C(cfg, nu) nu` (12; N, N m) from the configuration terms `t` of `cfg`,
/// and the velocity and `Jdot nu` of the base and segment frames into
/// `motion`: the velocity pass alone, nothing else written. With `forms`
/// (the segments' velocity forms at `cfg`) each segment's share comes from
/// them instead of body by body.
pub(crate) fn velocity_pass(
    model: &Model,
    t: &Terms,
    cfg: &Configuration,
    nu: &Vector12,
    motion: &mut [Motion; SEGMENTS + 1],
    forms: Option<&[SegmentForms; SEGMENTS]>,
) -> Vector12 {
    let mut bias = Vector12::zeros();
    if nu.as_slice().iter().all(|v| *v == 0.0) {
        *motion = [Motion::default(); SEGMENTS + 1];
        return bias;
    }
    let l = model.params.seg_length;
    let p0 = cfg.r0;
    let v0 = nu.fixed_rows::<3>(0).into_owned();
    let w0 = nu.fixed_rows::<3>(3).into_owned();
    let xd = nu.fixed_rows::<6>(6).into_owned();
    motion[0] = Motion {
        v: v0 + w0.cross(&t.mount),
        w: w0,
        a_bias: w0.cross(&w0.cross(&t.mount)),
        alpha_bias: Vector3::zeros(),
    };
    // bias momentum (f, n about r0) of each segment's bodies, and their
    // share of the segment's own rows
    let mut seg_f = [Vector3::<f64>::zeros(); SEGMENTS];
    let mut seg_n = [Vector3::<f64>::zeros(); SEGMENTS];
    let mut own = [Vector2::<f64>::zeros(); SEGMENTS];
    let mut k = 0;
    for i in 0..SEGMENTS {
        let xi = seg2(cfg.x.as_slice(), i);
        let xdi = seg2(xd.as_slice(), i);
        let f = &t.frames[i];
        let fm = motion[i];
        let rt = f.r.transpose();
        let wl = rt * fm.w;
        let al = rt * fm.a_bias;
        let alphal = rt * fm.alpha_bias;
        let mut fb = Vector3::zeros();
        let mut nb = Vector3::zeros();
        let mut cq = Vector2::zeros();
        if let Some(forms) = forms {
            let (sf, sg) = (&forms[i], &t.segments[i]);
            let (c, own_f, own_n) = (&sg.inertia, &sg.own_f, &sg.own_n);
            let mo = monomials(&xdi);
            fb = al * c.m
                + alphal.cross(&c.h)
                + wl.cross(&wl.cross(&c.h))
                + wl.cross(&(own_f * xdi)) * 2.0;
            nb = c.h.cross(&al)
                + c.i * alphal
                + wl.cross(&(c.i * wl))
                + sf.b[0] * (wl * xdi.x)
                + sf.b[1] * (wl * xdi.y);
            let wu = wl.dot(&sf.u);
            cq = own_f.tr_mul(&al)
                + own_n.tr_mul(&alphal)
                + Vector2::new(
                    wl.dot(&(sf.q[0] * wl)) + xdi.y * wu,
                    wl.dot(&(sf.q[1] * wl)) - xdi.x * wu,
                );
            for (j, m) in mo.iter().enumerate() {
                fb += sf.tf[j] * *m;
                nb += sf.tn[j] * *m;
                cq += sf.tc[j] * *m;
            }
            k += model.bodies[k..]
                .iter()
                .take_while(|b| b.segment == i)
                .count();
        }
        while k < model.bodies.len() && model.bodies[k].segment == i {
            let body = &model.bodies[k];
            let bt = &t.bodies[k];
            let b = bias_sparse(l, &xi, &xdi, body.s, &bt.series);
            let p = bt.p;
            let v_rel = bt.dp * xdi;
            let w_rel = bt.om * xdi;
            let wk = wl + w_rel;
            let ak = al + alphal.cross(&p) + wl.cross(&wl.cross(&p)) + wl.cross(&v_rel) * 2.0 + b.p;
            let alphak = alphal + wl.cross(&w_rel) + b.om;
            let fk = ak * body.mass;
            let tk = bt.inertia * alphak + wk.cross(&(bt.inertia * wk));
            fb += fk;
            nb += p.cross(&fk) + tk;
            cq += bt.dp.tr_mul(&fk) + bt.om.tr_mul(&tk);
            k += 1;
        }
        let sg = &t.segments[i];
        let eb = bias_sparse(l, &xi, &xdi, 1.0, &sg.end_series);
        motion[i + 1] = section_motion(f, &fm, i, &eb, &xdi, &sg.end_offset, &t.frames[i + 1]);
        let fw = f.r * fb;
        seg_f[i] = fw;
        seg_n[i] = f.r * nb + (f.p - p0).cross(&fw);
        own[i] = cq;
    }
    let mut after_f = Vector3::zeros();
    let mut after_n = Vector3::zeros();
    for j in (0..SEGMENTS).rev() {
        let sg = &t.segments[j];
        let c = own[j] + sg.s_v.tr_mul(&after_f) + sg.s_w.tr_mul(&after_n);
        bias[6 + 2 * j] = c[0];
        bias[7 + 2 * j] = c[1];
        after_f += seg_f[j];
        after_n += seg_n[j];
    }
    let i0 = t.base_inertia;
    bias.fixed_rows_mut::<3>(0).copy_from(&after_f);
    bias.fixed_rows_mut::<3>(3)
        .copy_from(&(after_n + w0.cross(&(i0 * w0))));
    bias
}
