//! Whole-robot kinematics (paper Section 3.2, eqs. 10-26): pose, velocity,
//! Jacobians and velocity-product accelerations of every body, propagated
//! segment by segment from the free-floating base.
//!
//! Generalized velocity `nu = [v0, w0, xdot]` (12): velocity of the base
//! centre of mass, base angular velocity (both inertial frame), and the rates
//! of the bending coordinates `x = [a1, b1, a2, b2, a3, b3]` (see [`super::pcc`]).
//! For a body at `p`, `v = v0 + w0 x (p - r0) + Jv xdot`, `w = w0 + Jw xdot`.

use super::params::SEGMENTS;
use super::pcc::{section, section_and_bias, Section, SectionBias};
use super::robot::{BodyData, Data, Model, Vector12};
use nalgebra::{Matrix3, Matrix3x6, UnitQuaternion, Vector2, Vector3, Vector6};

/// Configuration of the robot: base pose and bending coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Configuration {
    /// Base centre of mass, inertial frame (m).
    pub r0: Vector3<f64>,
    /// Base attitude, body to inertial.
    pub q0: UnitQuaternion<f64>,
    /// Bending coordinates `[a1, b1, a2, b2, a3, b3]` (rad).
    pub x: Vector6<f64>,
}

impl Configuration {
    /// Base at `r0` with attitude `q0`, arm at bending coordinates `x`.
    pub fn new(r0: Vector3<f64>, q0: UnitQuaternion<f64>, x: Vector6<f64>) -> Self {
        Self { r0, q0, x }
    }
}

#[inline]
fn seg2(v: &Vector6<f64>, i: usize) -> Vector2<f64> {
    Vector2::new(v[2 * i], v[2 * i + 1])
}

/// Places the body of section `s` of segment `i` relative to its start frame
/// `f`; `moving = false` (all velocities zero) skips the velocity terms.
#[inline]
#[allow(clippy::too_many_arguments)]
fn propagate(
    l: f64,
    f: &BodyData,
    i: usize,
    xi: &Vector2<f64>,
    xdi: &Vector2<f64>,
    s: f64,
    moving: bool,
    out: &mut BodyData,
) {
    if moving {
        let (sec, bias) = section_and_bias(l, xi, xdi, s);
        let rho = place_pose(f, i, &sec, out);
        place_motion(f, i, &bias, xdi, &rho, out);
    } else {
        place_pose(f, i, &section(l, xi, s), out);
        set_at_rest(out);
    }
}

/// The pose and Jacobian columns of a section `sec` of segment `i` (in the
/// segment's start frame) placed after the start frame `f` (inertial
/// frame) into `out`; returns the offset `rho = R_f p_sec` (m).
#[inline]
pub(crate) fn place_pose(
    f: &BodyData,
    i: usize,
    sec: &Section,
    out: &mut BodyData,
) -> Vector3<f64> {
    let ri = &f.r;
    let rho = ri * sec.p;
    out.p = f.p + rho;
    out.r = ri * sec.r;
    let c0 = 2 * i;
    for c in 0..c0 {
        let jw = f.jw.column(c).into_owned();
        out.jv.set_column(c, &(f.jv.column(c) + jw.cross(&rho)));
        out.jw.set_column(c, &jw);
    }
    let dp = ri * sec.dp;
    let om = ri * sec.om;
    out.jv.fixed_view_mut::<3, 2>(0, c0).copy_from(&dp);
    out.jw.fixed_view_mut::<3, 2>(0, c0).copy_from(&om);
    for c in c0 + 2..6 {
        out.jv.set_column(c, &Vector3::zeros());
        out.jw.set_column(c, &Vector3::zeros());
    }
    out.ncols = c0 + 2;
    rho
}

/// Zero velocity and velocity-product acceleration.
#[inline]
pub(crate) fn set_at_rest(out: &mut BodyData) {
    out.v = Vector3::zeros();
    out.w = Vector3::zeros();
    out.a_bias = Vector3::zeros();
    out.alpha_bias = Vector3::zeros();
}

/// The velocity and `Jdot nu` of a section of segment `i` whose pose `out`
/// holds ([`place_pose`], offset `rho` from the start frame `f`), for the
/// segment's bending rates `xdi` and its velocity-product terms `bias`
/// (start-frame axes).
#[inline]
pub(crate) fn place_motion(
    f: &BodyData,
    i: usize,
    bias: &SectionBias,
    xdi: &Vector2<f64>,
    rho: &Vector3<f64>,
    out: &mut BodyData,
) {
    let m = section_motion(f, &Motion::of(f), i, bias, xdi, rho, out);
    m.set(out);
}

/// The velocity fields of a frame: linear and angular velocity (m/s,
/// rad/s) and `Jdot nu` (m/s^2, rad/s^2), as in [`BodyData`].
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Motion {
    pub(crate) v: Vector3<f64>,
    pub(crate) w: Vector3<f64>,
    pub(crate) a_bias: Vector3<f64>,
    pub(crate) alpha_bias: Vector3<f64>,
}

impl Motion {
    /// The velocity fields of `b`.
    #[inline]
    pub(crate) fn of(b: &BodyData) -> Self {
        Self {
            v: b.v,
            w: b.w,
            a_bias: b.a_bias,
            alpha_bias: b.alpha_bias,
        }
    }

    /// Writes these velocity fields into `b`.
    #[inline]
    pub(crate) fn set(&self, b: &mut BodyData) {
        b.v = self.v;
        b.w = self.w;
        b.a_bias = self.a_bias;
        b.alpha_bias = self.alpha_bias;
    }
}

/// [`place_motion`] with the start frame's pose `f` and velocity `fm` held
/// apart: the velocity and `Jdot nu` of the section of segment `i` whose
/// pose `pose` holds (offset `rho` from `f`), for the rates `xdi` and the
/// section's velocity-product terms `bias` (start-frame axes).
#[inline]
pub(crate) fn section_motion(
    f: &BodyData,
    fm: &Motion,
    i: usize,
    bias: &SectionBias,
    xdi: &Vector2<f64>,
    rho: &Vector3<f64>,
    pose: &BodyData,
) -> Motion {
    let ri = &f.r;
    let c0 = 2 * i;
    let v_rel = pose.jv.fixed_view::<3, 2>(0, c0) * xdi;
    let w_rel = pose.jw.fixed_view::<3, 2>(0, c0) * xdi;
    Motion {
        v: fm.v + fm.w.cross(rho) + v_rel,
        w: fm.w + w_rel,
        a_bias: fm.a_bias
            + fm.alpha_bias.cross(rho)
            + fm.w.cross(&fm.w.cross(rho))
            + fm.w.cross(&v_rel) * 2.0
            + ri * bias.p,
        alpha_bias: fm.alpha_bias + fm.w.cross(&w_rel) + ri * bias.om,
    }
}

/// Rotational inertia `R diag(i) R^T` in the inertial frame (kg m^2).
#[inline]
pub fn world_inertia(r: &Matrix3<f64>, i: &Vector3<f64>) -> Matrix3<f64> {
    r * Matrix3::from_diagonal(i) * r.transpose()
}

/// Fills `data` with the pose, velocity, joint Jacobian columns and
/// `Jdot nu` of the base frame, every body and every segment frame (the
/// end effector is `data.frames[3]`) at `(cfg, nu)` (eqs. 10-26).
pub fn forward_kinematics(model: &Model, data: &mut Data, cfg: &Configuration, nu: &Vector12) {
    let l = model.params.seg_length;
    data.frames[0] = base_frame(model, cfg, nu);
    data.r0 = data.frames[0].r;
    data.p0 = cfg.r0;
    let xd = nu.fixed_rows::<6>(6).into_owned();
    let moving = nu.iter().any(|v| *v != 0.0);
    let mut k = 0;
    for i in 0..SEGMENTS {
        let xi = seg2(&cfg.x, i);
        let xdi = seg2(&xd, i);
        let f = data.frames[i];
        while k < model.bodies.len() && model.bodies[k].segment == i {
            propagate(
                l,
                &f,
                i,
                &xi,
                &xdi,
                model.bodies[k].s,
                moving,
                &mut data.bodies[k],
            );
            data.bodies[k].iw = world_inertia(&data.bodies[k].r, &model.bodies[k].inertia);
            k += 1;
        }
        let mut end = BodyData::default();
        propagate(l, &f, i, &xi, &xdi, 1.0, moving, &mut end);
        data.frames[i + 1] = end;
    }
}

/// The base frame (the arm's mount, base attitude) at `(cfg, nu)`.
fn base_frame(model: &Model, cfg: &Configuration, nu: &Vector12) -> BodyData {
    let r0 = cfg.q0.to_rotation_matrix().into_inner();
    let v0 = nu.fixed_rows::<3>(0).into_owned();
    let w0 = nu.fixed_rows::<3>(3).into_owned();
    let mount = r0 * model.params.mount;
    BodyData {
        p: cfg.r0 + mount,
        r: r0,
        jv: Matrix3x6::zeros(),
        jw: Matrix3x6::zeros(),
        ncols: 0,
        v: v0 + w0.cross(&mount),
        w: w0,
        a_bias: w0.cross(&w0.cross(&mount)),
        alpha_bias: Vector3::zeros(),
        ..BodyData::default()
    }
}

/// The end-effector frame (the last segment's end, at rest) at `cfg`: the
/// segment ends alone, none of the bodies; what [`forward_kinematics`]
/// gives as `data.frames[3]` at zero velocity, bit for bit.
pub fn end_effector_frame(model: &Model, cfg: &Configuration) -> BodyData {
    let l = model.params.seg_length;
    let mut f = base_frame(model, cfg, &Vector12::zeros());
    for i in 0..SEGMENTS {
        let mut end = BodyData::default();
        propagate(
            l,
            &f,
            i,
            &seg2(&cfg.x, i),
            &Vector2::zeros(),
            1.0,
            false,
            &mut end,
        );
        f = end;
    }
    f
}

/// Full 6x12 Jacobian `[v; w] = J nu` of a point-and-frame with kinematic
/// data `b` (filled by [`forward_kinematics`]), base at `p0`.
pub fn body_jacobian(b: &BodyData, p0: &Vector3<f64>) -> nalgebra::SMatrix<f64, 6, 12> {
    let mut j = nalgebra::SMatrix::<f64, 6, 12>::zeros();
    j.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    j.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-(b.p - p0).cross_matrix()));
    j.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&Matrix3::identity());
    j.fixed_view_mut::<3, 6>(0, 6).copy_from(&b.jv);
    j.fixed_view_mut::<3, 6>(3, 6).copy_from(&b.jw);
    j
}
