//! Physical parameters of the robot (paper Table 1, with the two corrections of
//! docs/model.md section 2), validated up front.

use nalgebra::Vector3;
use std::fmt;

/// Largest number of discs or rod elements per segment.
pub const MAX_ELEMENTS: usize = 100;

/// Number of arm segments (fixed by the interface).
pub const SEGMENTS: usize = 3;

/// Robot parameters, SI units. Field docs give the FMU parameter name.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// `base.m`: base mass (kg).
    pub base_mass: f64,
    /// `base.I`: principal inertia of the base about its centre of mass, base frame (kg m^2).
    pub base_inertia: Vector3<f64>,
    /// `base.b`: arm mount point in the base frame, from the base centre of mass (m).
    pub mount: Vector3<f64>,
    /// `seg.l`: length of each segment (m).
    pub seg_length: f64,
    /// `rod.rho`: rod density (kg/m^3).
    pub rod_density: f64,
    /// `rod.E`: rod Young's modulus (N/m^2).
    pub rod_modulus: f64,
    /// `rod.A`: rod cross-section area (m^2).
    pub rod_area: f64,
    /// `rod.Ixx`: rod area moment of inertia (m^4).
    pub rod_area_moment: f64,
    /// `rod.Ir`: principal inertia of one rod element of length `l / rod.n`,
    /// element frame, z along the backbone tangent (kg m^2).
    pub rod_inertia: Vector3<f64>,
    /// `rod.n`: rod elements per segment, at `s = (j + 1/2) / n`.
    pub rod_n: usize,
    /// `disc.m`: mass of one support disc (kg).
    pub disc_mass: f64,
    /// `disc.I`: principal inertia of one disc, section frame, z along the tangent (kg m^2).
    pub disc_inertia: Vector3<f64>,
    /// `disc.n`: discs per segment, at `s = j / n`, `j = 1..n`.
    pub disc_n: usize,
}

impl Default for Params {
    /// Table 1 of the paper with `rod.A = 7.07e-4 m^2` and
    /// `disc.I = diag(5.42, 5.42, 10.64) e-5 kg m^2` (docs/model.md section 2).
    fn default() -> Self {
        Self {
            base_mass: 240.0,
            base_inertia: Vector3::new(104.97, 34.97, 103.34),
            mount: Vector3::new(0.35, 0.0, 0.5),
            seg_length: 0.45,
            rod_density: 4510.0,
            rod_modulus: 1.05e11,
            rod_area: 7.07e-4,
            rod_area_moment: 3.98e-8,
            rod_inertia: Vector3::new(3.23e-5, 3.23e-5, 1.61e-5),
            rod_n: 10,
            disc_mass: 0.117,
            disc_inertia: Vector3::new(5.42e-5, 5.42e-5, 10.64e-5),
            disc_n: 3,
        }
    }
}

/// A robot parameter, as [`ParamError`] names it: a field of [`Params`]
/// and, for a vector, its element (0-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    BaseMass,
    BaseInertia(usize),
    Mount(usize),
    SegLength,
    RodDensity,
    RodModulus,
    RodArea,
    RodAreaMoment,
    RodInertia(usize),
    RodN,
    DiscMass,
    DiscInertia(usize),
    DiscN,
}

impl fmt::Display for Param {
    /// The field of [`Params`] (`rod_modulus`, `base_inertia[1]`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (name, element) = match *self {
            Self::BaseMass => ("base_mass", None),
            Self::BaseInertia(i) => ("base_inertia", Some(i)),
            Self::Mount(i) => ("mount", Some(i)),
            Self::SegLength => ("seg_length", None),
            Self::RodDensity => ("rod_density", None),
            Self::RodModulus => ("rod_modulus", None),
            Self::RodArea => ("rod_area", None),
            Self::RodAreaMoment => ("rod_area_moment", None),
            Self::RodInertia(i) => ("rod_inertia", Some(i)),
            Self::RodN => ("rod_n", None),
            Self::DiscMass => ("disc_mass", None),
            Self::DiscInertia(i) => ("disc_inertia", Some(i)),
            Self::DiscN => ("disc_n", None),
        };
        match element {
            Some(i) => write!(f, "{name}[{i}]"),
            None => f.write_str(name),
        }
    }
}

/// A parameter that cannot describe a robot.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// NaN or infinite.
    NotFinite { param: Param, value: f64 },
    /// Zero or negative where a positive value is required.
    NotPositive { param: Param, value: f64 },
    /// An element count outside `1..=MAX_ELEMENTS`.
    CountOutOfRange { param: Param, value: i64 },
}

impl ParamError {
    /// The parameter at fault.
    pub fn param(&self) -> Param {
        match *self {
            Self::NotFinite { param, .. }
            | Self::NotPositive { param, .. }
            | Self::CountOutOfRange { param, .. } => param,
        }
    }

    /// The message with the parameter called `name` (an interface names it
    /// by its own variable).
    pub fn named<'a>(&'a self, name: &'a dyn fmt::Display) -> impl fmt::Display + 'a {
        Named(self, name)
    }
}

/// A [`ParamError`]'s message with the parameter called by the name given.
struct Named<'a>(&'a ParamError, &'a dyn fmt::Display);

impl fmt::Display for Named<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = self.1;
        match self.0 {
            ParamError::NotFinite { value, .. } => {
                write!(f, "parameter {name} = {value} is not finite")
            }
            ParamError::NotPositive { value, .. } => {
                write!(f, "parameter {name} = {value} must be positive")
            }
            ParamError::CountOutOfRange { value, .. } => {
                write!(
                    f,
                    "parameter {name} = {value} must be in 1..={MAX_ELEMENTS}"
                )
            }
        }
    }
}

impl fmt::Display for ParamError {
    /// The message with the parameter named by its field of [`Params`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.named(&self.param()).fmt(f)
    }
}

impl std::error::Error for ParamError {}

/// A finite number, else [`ParamError::NotFinite`].
pub fn check_finite(param: Param, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParamError::NotFinite { param, value })
    }
}

/// A finite positive number, else the matching [`ParamError`].
pub fn check_positive(param: Param, value: f64) -> Result<f64, ParamError> {
    check_finite(param, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ParamError::NotPositive { param, value })
    }
}

/// An element count in `1..=MAX_ELEMENTS`.
pub fn check_count(param: Param, value: i64) -> Result<usize, ParamError> {
    if (1..=MAX_ELEMENTS as i64).contains(&value) {
        Ok(value as usize)
    } else {
        Err(ParamError::CountOutOfRange { param, value })
    }
}

impl Params {
    /// Checks every parameter; the first bad one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        use Param::*;
        check_positive(BaseMass, self.base_mass)?;
        for (i, &x) in self.base_inertia.iter().enumerate() {
            check_positive(BaseInertia(i), x)?;
        }
        for (i, &x) in self.mount.iter().enumerate() {
            check_finite(Mount(i), x)?;
        }
        check_positive(SegLength, self.seg_length)?;
        check_positive(RodDensity, self.rod_density)?;
        check_positive(RodModulus, self.rod_modulus)?;
        check_positive(RodArea, self.rod_area)?;
        check_positive(RodAreaMoment, self.rod_area_moment)?;
        for (i, &x) in self.rod_inertia.iter().enumerate() {
            check_positive(RodInertia(i), x)?;
        }
        check_count(RodN, self.rod_n as i64)?;
        check_positive(DiscMass, self.disc_mass)?;
        for (i, &x) in self.disc_inertia.iter().enumerate() {
            check_positive(DiscInertia(i), x)?;
        }
        check_count(DiscN, self.disc_n as i64)?;
        Ok(())
    }

    /// Bending stiffness of one segment, `E I_xx / l` (N m/rad): `U = sum (k/2) theta_i^2`.
    pub fn stiffness(&self) -> f64 {
        self.rod_modulus * self.rod_area_moment / self.seg_length
    }

    /// Mass of one rod element, `rho A l / rod.n` (kg).
    pub fn rod_element_mass(&self) -> f64 {
        self.rod_density * self.rod_area * self.seg_length / self.rod_n as f64
    }

    /// Total mass of the robot (kg).
    pub fn total_mass(&self) -> f64 {
        self.base_mass
            + SEGMENTS as f64
                * (self.disc_n as f64 * self.disc_mass
                    + self.rod_density * self.rod_area * self.seg_length)
    }

    /// Length of the arm, `3 l` (m).
    pub fn arm_length(&self) -> f64 {
        SEGMENTS as f64 * self.seg_length
    }
}
