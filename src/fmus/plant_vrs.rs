//! The plant's variables (docs/interface.md, plant table): the
//! value-reference struct [`PlantVrs`], one field per variable, its blocks
//! and their reserved ranges ([`Block`]), and the declarations.

use super::contract::{self, GROUPS};
use super::plant::{holding_torque, solver_type, DEFAULT_TOL, Q_START};
use super::robot_params::{self, RobotParamVrs};
use super::vars::{Range, Table, VecVr, U};
use crate::model::Params;
use nalgebra::Vector6;

/// The plant's blocks: the value references each had at r23 (frozen) and
/// where the ones added later go (see [`super::vars::Block`]); the robot parameters and
/// `tau.coords` are [`robot_params::BLOCK`] and [`robot_params::JOINT_INPUT`].
pub mod blocks {
    use crate::fmus::vars::Block;

    /// `tau`, `d`.
    pub const INPUTS: Block = Block::frozen("inputs", 12, 2000);
    /// `q` .. `U`.
    pub const OUTPUTS: Block = Block::frozen("outputs", 58, 2100);
    /// `q_start` .. `zero_momentum`.
    pub const START: Block = Block::frozen("start values", 25, 2200);
    /// `solver` .. `dist.seed`.
    pub const SETTINGS: Block = Block::frozen("settings", 5, 2300);
    /// `contract.*`.
    pub const CONTRACT: Block = Block::frozen("contract", 5, 2400);
}

/// Value references of the plant's variables, one field per variable (a
/// vector's handle: [`VecVr`]), the robot parameters as a child block.
#[derive(Clone, Copy, Debug)]
pub struct PlantVrs {
    pub tau: VecVr<6>,
    pub d: VecVr<6>,
    pub q: VecVr<6>,
    pub qd: VecVr<6>,
    pub qdd: VecVr<6>,
    pub base_r: VecVr<3>,
    pub base_quat: VecVr<4>,
    pub base_euler: VecVr<3>,
    pub base_v: VecVr<3>,
    pub base_w: VecVr<3>,
    pub ee_r: VecVr<3>,
    pub ee_quat: VecVr<4>,
    pub ee_v: VecVr<3>,
    pub ee_w: VecVr<3>,
    pub p: VecVr<3>,
    pub l: VecVr<3>,
    pub com: VecVr<3>,
    pub k: u32,
    pub u: u32,
    pub robot: RobotParamVrs,
    pub q_start: VecVr<6>,
    pub qd_start: VecVr<6>,
    pub base_r_start: VecVr<3>,
    pub base_euler_start: VecVr<3>,
    pub base_v_start: VecVr<3>,
    pub base_w_start: VecVr<3>,
    pub zero_momentum: u32,
    pub solver: u32,
    pub h_max: u32,
    pub tol: u32,
    pub dist_amp: u32,
    pub dist_seed: u32,
    /// The parameter contract's fingerprints, in [`contract::GROUPS`] order.
    pub contract: [u32; 4],
    /// `contract.integrator`.
    pub integrator: u32,
    pub tau_coords: u32,
}

/// Declares the plant's variables, block by block, in the order of the
/// modelDescription (a struct expression evaluates its fields in order).
pub(super) fn declare_plant_variables(t: &mut Table) -> PlantVrs {
    let z3 = [0.0; 3];
    let z6 = [0.0; 6];
    let tau_start = holding_torque(&Params::default(), &Vector6::from_column_slice(&Q_START));
    PlantVrs {
        tau: t.block(blocks::INPUTS).real_inputs(
            "tau",
            U("N.m"),
            &tau_start,
            "Generalized joint forces conjugate to q = [phi1, theta1, ..., theta3] \
             (tau.coords = paper) or to the bending coordinates x (tau.coords = bending); \
             the start values hold the default start pose at rest in q",
        ),
        d: t.real_inputs(
            "d",
            U("rad/s2"),
            &z6,
            "Joint-acceleration disturbance, enters as the internal joint force A(q) d",
        ),
        q: t.block(blocks::OUTPUTS).real_outputs(
            "q",
            U("rad"),
            "Joint angles [phi1, theta1, phi2, theta2, phi3, theta3]; theta >= 0, phi unwrapped",
        ),
        qd: t.real_outputs("qd", U("rad/s"), "Joint rates"),
        qdd: t.real_outputs(
            "qdd",
            U("rad/s2"),
            "Joint accelerations from the forward dynamics under the current inputs",
        ),
        base_r: t.real_outputs("base.r", U("m"), "Base centre of mass, inertial frame"),
        base_quat: t.real_outputs(
            "base.quat",
            U(""),
            "Base attitude quaternion (w, x, y, z), body to inertial, w >= 0",
        ),
        base_euler: t.real_outputs(
            "base.euler",
            U("rad"),
            "Base 3-2-1 Euler angles [phi0, theta0, psi0], R0 = Rz(psi0) Ry(theta0) Rx(phi0)",
        ),
        base_v: t.real_outputs("base.v", U("m/s"), "Velocity of the base centre of mass"),
        base_w: t.real_outputs(
            "base.w",
            U("rad/s"),
            "Base angular velocity, inertial frame",
        ),
        ee_r: t.real_outputs("ee.r", U("m"), "End-effector position (tip of segment 3)"),
        ee_quat: t.real_outputs(
            "ee.quat",
            U(""),
            "End-effector attitude quaternion (w, x, y, z), w >= 0",
        ),
        ee_v: t.real_outputs("ee.v", U("m/s"), "End-effector linear velocity"),
        ee_w: t.real_outputs("ee.w", U("rad/s"), "End-effector angular velocity"),
        p: t.real_outputs("P", U("kg.m/s"), "Total linear momentum"),
        l: t.real_outputs(
            "L",
            U("kg.m2/s"),
            "Total angular momentum about the inertial origin",
        ),
        com: t.real_outputs("com", U("m"), "System centre of mass"),
        k: t.real_output("K", U("J"), "Kinetic energy"),
        u: t.real_output("U", U("J"), "Elastic potential energy"),
        robot: robot_params::declare(t),
        q_start: t.block(blocks::START).real_params(
            "q_start",
            U("rad"),
            &Q_START,
            "Initial joint angles (Table 2)",
        ),
        qd_start: t.real_params("qd_start", U("rad/s"), &z6, "Initial joint rates"),
        base_r_start: t.real_params("base.r_start", U("m"), &z3, "Initial base position"),
        base_euler_start: t.real_params(
            "base.euler_start",
            U("rad"),
            &z3,
            "Initial base 3-2-1 Euler angles",
        ),
        base_v_start: t.real_params(
            "base.v_start",
            U("m/s"),
            &z3,
            "Initial base velocity (used when zero_momentum = false)",
        ),
        base_w_start: t.real_params(
            "base.w_start",
            U("rad/s"),
            &z3,
            "Initial base angular velocity (used when zero_momentum = false)",
        ),
        zero_momentum: t.bool_param(
            "zero_momentum",
            true,
            "Choose the initial base velocity so that the total momentum is zero",
        ),
        solver: t.block(blocks::SETTINGS).enum_param(
            "solver",
            &solver_type(),
            "modal",
            "Integrator: 1 explicit Euler (paper's ode1), 2 classic RK4, 3 adaptive \
             Dormand-Prince 5(4), 4 modal collocation with error control (exact bending modes; \
             default)",
        ),
        h_max: t.within(Range::POSITIVE).real_param(
            "h_max",
            U("s"),
            1e-3,
            "Largest internal step; a communication step is split into ceil(h/h_max - 1e-9) \
             equal steps (solvers 1, 2)",
        ),
        tol: t.within(Range::open(0.0, 1.0)).real_param(
            "tol",
            U(""),
            DEFAULT_TOL,
            "Relative tolerance of the error-controlled solvers 3 and 4 (the master's tolerance \
             from fmi2SetupExperiment or fmi3EnterInitializationMode wins when given); solver 3 \
             needs about 1e-8 for the accuracy solver 4 has at 1e-5",
        ),
        dist_amp: t.real_param(
            "dist.amp",
            U("rad/s2"),
            0.0,
            "Amplitude of the paper's disturbance D = amp (sin t + r), added to d",
        ),
        dist_seed: t.int_param(
            "dist.seed",
            1,
            i32::MIN,
            i32::MAX,
            "Seed of the disturbance's counter-based random numbers",
        ),
        contract: {
            t.block(blocks::CONTRACT);
            GROUPS
                .each_ref()
                .map(|g| t.int_output(g.name, &contract::description(g)))
        },
        integrator: t.int_output(contract::INTEGRATOR, contract::INTEGRATOR_DESCRIPTION),
        tau_coords: robot_params::declare_tau_coords(t),
    }
}
