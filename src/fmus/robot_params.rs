//! The robot's model parameters as FMU variables, shared by both FMUs (same
//! names and defaults: the controller's model-based law uses the same robot).

use super::vars::{enumeration, Block, Range, Table, Values, VecVr, U};
use crate::control::Coords;
use crate::fmi::ModelError;
use crate::model::params::{check_count, Param, ParamError};
use crate::model::Params;
use model_description::EnumerationType;
use nalgebra::Vector3;

/// The robot parameters' block: 22 value references at r23, later ones from 1000 (both FMUs).
pub const BLOCK: Block = Block::frozen("robot parameters", 22, 1000);

/// The joint input's block (`tau.coords`, declared last in both FMUs): later ones from 1100.
pub const JOINT_INPUT: Block = Block::frozen("joint input", 1, 1100);

/// Value references of the robot parameters (the same names and defaults in both FMUs).
#[derive(Clone, Copy, Debug)]
pub struct RobotParamVrs {
    pub base_m: u32,
    pub base_i: VecVr<3>,
    pub base_b: VecVr<3>,
    pub seg_l: u32,
    pub rod_rho: u32,
    pub rod_e: u32,
    pub rod_a: u32,
    pub rod_ixx: u32,
    pub rod_ir: VecVr<3>,
    pub rod_n: u32,
    pub disc_m: u32,
    pub disc_i: VecVr<3>,
    pub disc_n: u32,
    pub theta_reg: u32,
}

/// Declares the robot parameters with the defaults of [`Params::default`], as block [`BLOCK`].
pub fn declare(t: &mut Table) -> RobotParamVrs {
    let p = Params::default();
    let v3 = |v: Vector3<f64>| [v.x, v.y, v.z];
    let kg = U("kg");
    let kg_m2 = U("kg.m2");
    t.block(BLOCK);
    RobotParamVrs {
        base_m: t
            .within(Range::POSITIVE)
            .real_param("base.m", kg, p.base_mass, "Base mass"),
        base_i: t.within(Range::POSITIVE).real_params(
            "base.I",
            kg_m2,
            &v3(p.base_inertia),
            "Principal inertia of the base about its centre of mass, base frame",
        ),
        base_b: t.real_params(
            "base.b",
            U("m"),
            &v3(p.mount),
            "Arm mount point in the base frame, from the base centre of mass",
        ),
        seg_l: t.within(Range::POSITIVE).real_param(
            "seg.l",
            U("m"),
            p.seg_length,
            "Length of each of the 3 segments",
        ),
        rod_rho: t.within(Range::POSITIVE).real_param(
            "rod.rho",
            U("kg/m3"),
            p.rod_density,
            "Elastic rod density",
        ),
        rod_e: t.within(Range::POSITIVE).real_param(
            "rod.E",
            U("N/m2"),
            p.rod_modulus,
            "Elastic rod Young's modulus",
        ),
        rod_a: t.within(Range::POSITIVE).real_param(
            "rod.A",
            U("m2"),
            p.rod_area,
            "Elastic rod cross-section area (Table 1 prints 0.07; 7.07e-4 is consistent with \
             Ixx and Ir)",
        ),
        rod_ixx: t.within(Range::POSITIVE).real_param(
            "rod.Ixx",
            U("m4"),
            p.rod_area_moment,
            "Elastic rod area moment of inertia; bending stiffness E Ixx / l per segment",
        ),
        rod_ir: t.within(Range::POSITIVE).real_params(
            "rod.Ir",
            kg_m2,
            &v3(p.rod_inertia),
            "Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)",
        ),
        rod_n: t.int_param(
            "rod.n",
            p.rod_n as i32,
            1,
            100,
            "Rod elements per segment, at s = (j + 1/2)/rod.n",
        ),
        disc_m: t.within(Range::POSITIVE).real_param(
            "disc.m",
            kg,
            p.disc_mass,
            "Mass of one support disc",
        ),
        disc_i: t.within(Range::POSITIVE).real_params(
            "disc.I",
            kg_m2,
            &v3(p.disc_inertia),
            "Principal inertia of one support disc (z along the backbone)",
        ),
        disc_n: t.int_param(
            "disc.n",
            p.disc_n as i32,
            1,
            100,
            "Support discs per segment, at s = j/disc.n",
        ),
        theta_reg: t.within(Range::NON_NEGATIVE).real_param(
            "theta_reg",
            U("rad"),
            1e-3,
            "Regularization of the phi joint force near a straight segment: mapped as \
             tau_phi*theta/(theta^2 + theta_reg^2)",
        ),
    }
}

/// Reads and validates the robot parameters; the error names the parameter and value.
pub fn params(vals: &Values, v: &RobotParamVrs) -> Result<(Params, f64), ModelError> {
    let count = |param: Param, vr: u32| check_count(param, vals.get(vr) as i64);
    let read = || -> Result<Params, ParamError> {
        let p = Params {
            base_mass: vals.get(v.base_m),
            base_inertia: v.base_i.get(vals),
            mount: v.base_b.get(vals),
            seg_length: vals.get(v.seg_l),
            rod_density: vals.get(v.rod_rho),
            rod_modulus: vals.get(v.rod_e),
            rod_area: vals.get(v.rod_a),
            rod_area_moment: vals.get(v.rod_ixx),
            rod_inertia: v.rod_ir.get(vals),
            rod_n: count(Param::RodN, v.rod_n)?,
            disc_mass: vals.get(v.disc_m),
            disc_inertia: v.disc_i.get(vals),
            disc_n: count(Param::DiscN, v.disc_n)?,
        };
        p.validate()?;
        Ok(p)
    };
    let p = read().map_err(|e| param_error(&e))?;
    // theta_reg >= 0 is its declared range (checked at fmi2Set*)
    let theta_reg = vals.get(v.theta_reg);
    Ok((p, theta_reg))
}

/// The variable of the robot parameter `p` (`rod.E`, `base.I[2]`), as [`declare`] names it.
pub fn param_name(p: Param) -> String {
    let (name, element) = match p {
        Param::BaseMass => ("base.m", None),
        Param::BaseInertia(i) => ("base.I", Some(i)),
        Param::Mount(i) => ("base.b", Some(i)),
        Param::SegLength => ("seg.l", None),
        Param::RodDensity => ("rod.rho", None),
        Param::RodModulus => ("rod.E", None),
        Param::RodArea => ("rod.A", None),
        Param::RodAreaMoment => ("rod.Ixx", None),
        Param::RodInertia(i) => ("rod.Ir", Some(i)),
        Param::RodN => ("rod.n", None),
        Param::DiscMass => ("disc.m", None),
        Param::DiscInertia(i) => ("disc.I", Some(i)),
        Param::DiscN => ("disc.n", None),
    };
    match element {
        Some(i) => format!("{name}[{}]", i + 1),
        None => name.to_string(),
    }
}

/// A robot parameter's error as the FMUs report it: the parameter named by its variable.
pub fn param_error(e: &ParamError) -> ModelError {
    ModelError::error(e.named(&param_name(e.param())).to_string())
}

/// The Enumeration type of `tau.coords`, `plan.coords` and `ctrl.coords`
/// (values of [`Coords`]).
pub fn coords_type() -> EnumerationType {
    enumeration(
        "Coords",
        "Joint coordinates",
        &[
            (
                "paper",
                Coords::Paper as i32,
                "the paper's q = [phi1, theta1, ..., phi3, theta3]",
            ),
            (
                "bending",
                Coords::Bending as i32,
                "bending coordinates x = [a1, b1, ..., a3, b3], (a, b) = theta (cos phi, sin phi)",
            ),
        ],
    )
}

/// The [`Coords`] of the Enumeration parameter `name` (value reference `vr`).
pub fn coords(vals: &Values, vr: u32, name: &str) -> Result<Coords, ModelError> {
    let c = vals.int(vr);
    [Coords::Paper, Coords::Bending]
        .into_iter()
        .find(|k| *k as i32 == c)
        .ok_or_else(|| {
            ModelError::error(format!(
                "internal error: parameter {name} = {c} is no item of its Enumeration type"
            ))
        })
}

/// Declares `tau.coords`, the coordinates of the joint force (the plant's
/// input `tau`, the controller's output `tau`): the same parameter in both
/// FMUs, declared last in each as block [`JOINT_INPUT`], in the parameter
/// contract's joint-input group.
pub fn declare_tau_coords(t: &mut Table) -> u32 {
    t.block(JOINT_INPUT).enum_param(
        "tau.coords",
        &coords_type(),
        "paper",
        "Coordinates the joint force tau is conjugate to: paper q = [phi1, theta1, ...] (the phi \
         force mapped as tau_phi*theta/(theta^2 + theta_reg^2), so no force across the bending \
         plane passes where a segment is straight) or bending x = [a1, b1, ...], (a, b) = theta \
         (cos phi, sin phi) (applied as it is; needs the controller's ctrl.coords = bending); the \
         same value in both FMUs",
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmus::{controller, plant};

    /// Every parameter's name is a variable of both FMUs, with the start
    /// value of its field in [`Params::default`].
    #[test]
    fn every_param_names_its_variable() {
        let p = Params::default();
        let v3 = |v: Vector3<f64>, i: usize| v[i];
        let mut params = vec![
            (Param::BaseMass, p.base_mass),
            (Param::SegLength, p.seg_length),
            (Param::RodDensity, p.rod_density),
            (Param::RodModulus, p.rod_modulus),
            (Param::RodArea, p.rod_area),
            (Param::RodAreaMoment, p.rod_area_moment),
            (Param::RodN, p.rod_n as f64),
            (Param::DiscMass, p.disc_mass),
            (Param::DiscN, p.disc_n as f64),
        ];
        for i in 0..3 {
            params.push((Param::BaseInertia(i), v3(p.base_inertia, i)));
            params.push((Param::Mount(i), v3(p.mount, i)));
            params.push((Param::RodInertia(i), v3(p.rod_inertia, i)));
            params.push((Param::DiscInertia(i), v3(p.disc_inertia, i)));
        }
        for md in [plant::description(), controller::description()] {
            for (param, start) in &params {
                let name = param_name(*param);
                let var = md
                    .variable_by_name(&name)
                    .unwrap_or_else(|| panic!("{param}: no variable {name}"));
                assert_eq!(var.start_as_f64(), Some(*start), "{name}");
            }
        }
    }

    /// The message names the variable, as the model's own names it by field.
    #[test]
    fn param_error_names_the_variable() {
        let e = ParamError::NotPositive {
            param: Param::RodInertia(1),
            value: -1.0,
        };
        assert_eq!(
            param_error(&e).message,
            "parameter rod.Ir[2] = -1 must be positive"
        );
        assert_eq!(
            e.to_string(),
            "parameter rod_inertia[1] = -1 must be positive"
        );
        let p = Params {
            rod_modulus: 0.0,
            ..Params::default()
        };
        let e = p.validate().unwrap_err();
        assert_eq!(
            param_error(&e).message,
            "parameter rod.E = 0 must be positive"
        );
    }
}
