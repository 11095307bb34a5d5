//! The immutable robot model (bodies built once from [`Params`]) and the
//! reusable workspace [`Data`] (Pinocchio's model/data split): every buffer the
//! algorithms need is sized here, so the stepping path does not allocate.

use super::dynamics::Terms;
use super::params::{ParamError, Params, SEGMENTS};
use nalgebra::{Matrix3, Matrix3x6, SMatrix, SVector, Vector3};

/// Number of generalized velocities: base linear and angular velocity, then the
/// six bending-coordinate rates.
pub const NV: usize = 12;
/// Joint coordinates (two bending coordinates per segment).
pub const NQ: usize = 2 * SEGMENTS;

pub type Vector12 = SVector<f64, NV>;
pub type Matrix12 = SMatrix<f64, NV, NV>;
pub type Matrix6 = SMatrix<f64, 6, 6>;

/// A rigid body of the arm: a support disc or a rod element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Segment index, 0-based.
    pub segment: usize,
    /// Arc parameter of the body's section in its segment, `0 < s <= 1`.
    pub s: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Principal inertia in the section frame (kg m^2).
    pub inertia: Vector3<f64>,
}

/// The robot: parameters and its bodies. Immutable once built.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub params: Params,
    /// Arm bodies, grouped by segment (segment 0 first), discs then rod elements.
    pub bodies: Vec<Body>,
    /// `E I_xx / l` (N m/rad).
    pub stiffness: f64,
    /// Total mass (kg).
    pub total_mass: f64,
}

impl Model {
    /// Validates the parameters and lays out the bodies: per segment `disc.n`
    /// discs at `s = j/disc.n` (j = 1..n) and `rod.n` rod elements at
    /// `s = (j + 1/2)/rod.n` (paper eq. 14 discretized, docs/model.md section 2).
    pub fn new(params: Params) -> Result<Self, ParamError> {
        params.validate()?;
        let mut bodies = Vec::with_capacity(SEGMENTS * (params.disc_n + params.rod_n));
        let rod_mass = params.rod_element_mass();
        for segment in 0..SEGMENTS {
            for j in 1..=params.disc_n {
                bodies.push(Body {
                    segment,
                    s: j as f64 / params.disc_n as f64,
                    mass: params.disc_mass,
                    inertia: params.disc_inertia,
                });
            }
            for j in 0..params.rod_n {
                bodies.push(Body {
                    segment,
                    s: (j as f64 + 0.5) / params.rod_n as f64,
                    mass: rod_mass,
                    inertia: params.rod_inertia,
                });
            }
        }
        let total_mass = params.base_mass + bodies.iter().map(|b| b.mass).sum::<f64>();
        Ok(Self {
            stiffness: params.stiffness(),
            total_mass,
            params,
            bodies,
        })
    }
}

/// Kinematic quantities of one body (inertial frame), filled by
/// [`super::kinematics::forward_kinematics`].
#[derive(Clone, Copy, Debug)]
pub struct BodyData {
    /// Position of the body (its section point) (m).
    pub p: Vector3<f64>,
    /// Orientation, body to inertial.
    pub r: Matrix3<f64>,
    /// Joint columns of the linear-velocity Jacobian (columns of segments
    /// after the body's own are zero). The base columns are `[I, -[p - r0]x]`.
    pub jv: Matrix3x6<f64>,
    /// Joint columns of the angular-velocity Jacobian. Base columns `[0, I]`.
    pub jw: Matrix3x6<f64>,
    /// Number of nonzero joint columns, `2 (segment + 1)`.
    pub ncols: usize,
    /// Linear velocity (m/s).
    pub v: Vector3<f64>,
    /// Angular velocity (rad/s).
    pub w: Vector3<f64>,
    /// `Jdot_v * nu`, the linear acceleration at zero generalized acceleration (m/s^2).
    pub a_bias: Vector3<f64>,
    /// `Jdot_w * nu`, the angular acceleration at zero generalized acceleration (rad/s^2).
    pub alpha_bias: Vector3<f64>,
    /// Rotational inertia in the inertial frame, `R I R^T` (kg m^2); filled
    /// by `forward_kinematics` for the bodies (zero for the segment frames).
    pub iw: Matrix3<f64>,
}

impl Default for BodyData {
    fn default() -> Self {
        Self {
            p: Vector3::zeros(),
            r: Matrix3::identity(),
            jv: Matrix3x6::zeros(),
            jw: Matrix3x6::zeros(),
            ncols: 0,
            v: Vector3::zeros(),
            w: Vector3::zeros(),
            a_bias: Vector3::zeros(),
            alpha_bias: Vector3::zeros(),
            iw: Matrix3::zeros(),
        }
    }
}

/// Reusable workspace of the algorithms. Create once per [`Model`]. It holds
/// what the last algorithm computed (each documents what it fills); no
/// algorithm reads what an earlier call left here.
#[derive(Clone, Debug)]
pub struct Data {
    /// Base orientation.
    pub r0: Matrix3<f64>,
    /// Base centre of mass.
    pub p0: Vector3<f64>,
    /// One entry per arm body, same order as [`Model::bodies`]: all of it
    /// filled by `forward_kinematics`, only the positions `p` by
    /// `dynamics_terms` (and the functions built on it).
    pub bodies: Vec<BodyData>,
    /// Start frame of each segment and the end effector (the end frame of the
    /// last segment): `frames[i]` is the start of segment i, `frames[3]` the tip.
    pub frames: [BodyData; SEGMENTS + 1],
    /// Mass matrix `M` (paper eq. 46), generalized velocities `[v0, w0, xdot]`
    /// (filled by `assemble_mass_matrix` and `dynamics_terms`).
    pub mass: Matrix12,
    /// Velocity-product (Coriolis/centrifugal) term `C qbardot` (filled by
    /// `bias_forces` and `dynamics_terms`).
    pub bias: Vector12,
    /// The configuration terms of the dynamics' recursion and the
    /// configuration they are of.
    pub(crate) terms: Terms,
}

impl Data {
    pub fn new(model: &Model) -> Self {
        Self {
            r0: Matrix3::identity(),
            p0: Vector3::zeros(),
            bodies: vec![BodyData::default(); model.bodies.len()],
            frames: [BodyData::default(); SEGMENTS + 1],
            mass: Matrix12::zeros(),
            bias: Vector12::zeros(),
            terms: Terms::new(model),
        }
    }
}
