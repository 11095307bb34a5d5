//! The robot model: the paper's continuum free-floating space robot (Sections
//! 3.1, 3.2, 4; eqs. 1-55), read with docs/model.md. Knows nothing about FMI.
//!
//! Pinocchio-style split: an immutable [`Model`] built from validated
//! [`Params`], a reusable [`Data`] workspace, and algorithms as free functions
//! ([`forward_kinematics`], [`assemble_mass_matrix`], [`bias_forces`], [`forward_dynamics`],
//! [`reduced_dynamics`], ...), each with the state it is about in its
//! signature ([`dynamics_terms`]: kinematics, `M` and `C nu` of one state at
//! once). The arm is integrated in the singularity-free
//! bending coordinates of [`pcc`]; [`coords`] maps to the paper's `(phi, theta)`.

pub mod coords;
pub mod disturbance;
pub mod dynamics;
pub mod host;
pub mod integrate;
pub mod kinematics;
pub mod modal;
pub mod momentum;
pub mod ode;
pub mod params;
pub mod pcc;
pub mod robot;
pub mod run;
pub mod simulation;
pub mod so3;

pub use dynamics::{
    acceleration, assemble_mass_matrix, assemble_momentum_matrix, bias_forces, dynamics_terms,
    forward_dynamics, holding_force, holding_torque, kinetic_energy, potential_energy,
    reduced_dynamics,
};
pub use kinematics::{forward_kinematics, Configuration};
pub use params::{Param, ParamError, Params};
pub use robot::{Data, Matrix12, Matrix6, Model, Vector12, NQ, NV};
