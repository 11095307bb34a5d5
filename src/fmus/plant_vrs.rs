//! The plant's variables (docs/interface.md, plant table): the
//! value-reference struct [`PlantVrs`], one field per variable, its blocks
//! and their reserved ranges ([`Block`]), the declarations, and the
//! modelDescription built from them ([`build`]: the feedthrough of `qdd` and
//! each output's initial dependencies).

use super::contract::{self, GROUPS};
use super::plant::MODEL_IDENTIFIER;
use super::robot_params::{self, RobotParamVrs};
use super::vars::{enumeration, Range, Ranges, Table, VecVr, U};
use crate::model::host::NZ;
use crate::model::integrate::Solver;
use crate::model::{holding_torque, Params};
use model_description::{EnumerationType, ModelDescription, ModelStructure, Unknown};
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
    /// The continuous states of Model Exchange, `state.*`.
    pub const STATES: Block = Block::new("continuous states", 2500);
    /// Their derivatives, `der(state.*)`.
    pub const DERIVATIVES: Block = Block::new("state derivatives", 2600);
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
    /// The continuous states (Model Exchange; in Co-Simulation they show the
    /// integrator's state), in the order of the state vector.
    pub states: StateVrs,
    /// Their derivatives, in the same order.
    pub derivatives: StateVrs,
}

/// The value references of the parts of the continuous state vector (or
/// of its derivative), in order: bending coordinates, their rates, the
/// base position, the base attitude quaternion.
#[derive(Clone, Copy, Debug)]
pub struct StateVrs {
    pub x: VecVr<6>,
    pub xd: VecVr<6>,
    pub r0: VecVr<3>,
    pub quat: VecVr<4>,
}

impl StateVrs {
    /// Every element's value reference, in the order of the state vector.
    pub fn vrs(&self) -> [u32; NZ] {
        let mut out = [0; NZ];
        for (o, vr) in out.iter_mut().zip(self.blocks().into_iter().flatten()) {
            *o = *vr;
        }
        out
    }

    /// Whether `vr` is one of the elements (no allocation: it serves every
    /// get and set of a value).
    pub fn contains(&self, vr: u32) -> bool {
        self.blocks().iter().any(|b| b.contains(&vr))
    }

    /// The blocks of [`Self::vrs`], in order.
    fn blocks(&self) -> [&[u32]; 4] {
        [
            self.x.as_slice(),
            self.xd.as_slice(),
            self.r0.as_slice(),
            self.quat.as_slice(),
        ]
    }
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
             default); Co-Simulation only: no role under Model Exchange, where the host \
             integrates (contract.integrator = 3)",
        ),
        h_max: t.within(Range::POSITIVE).real_param(
            "h_max",
            U("s"),
            1e-3,
            "Largest internal step; a communication step is split into ceil(h/h_max - 1e-9) \
             equal steps (solvers 1, 2); Co-Simulation only: no role under Model Exchange, where \
             the host integrates",
        ),
        tol: t.within(Range::open(0.0, 1.0)).real_param(
            "tol",
            U(""),
            DEFAULT_TOL,
            "Relative tolerance of the error-controlled solvers 3 and 4 (the master's tolerance \
             from fmi2SetupExperiment or fmi3EnterInitializationMode wins when given); solver 3 \
             needs about 1e-8 for the accuracy solver 4 has at 1e-5; Co-Simulation only: no role \
             under Model Exchange, where the host integrates",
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
        states: declare_states(t),
        derivatives: declare_derivatives(t),
    }
}

/// The continuous states (block [`blocks::STATES`]).
fn declare_states(t: &mut Table) -> StateVrs {
    t.block(blocks::STATES);
    StateVrs {
        x: t.real_locals(
            "state.x",
            U("rad"),
            "Continuous state: bending coordinates (theta_i cos phi_i, theta_i sin phi_i) of the \
             three segments",
        ),
        xd: t.real_locals(
            "state.xd",
            U("rad/s"),
            "Continuous state: rates of the bending coordinates",
        ),
        r0: t.real_locals(
            "state.r0",
            U("m"),
            "Continuous state: base centre of mass, inertial frame",
        ),
        quat: t.real_locals(
            "state.quat",
            U(""),
            "Continuous state: base attitude quaternion (w, x, y, z), body to inertial, read \
             normalized; its rate keeps its norm",
        ),
    }
}

/// The state derivatives (block [`blocks::DERIVATIVES`]).
fn declare_derivatives(t: &mut Table) -> StateVrs {
    t.block(blocks::DERIVATIVES);
    StateVrs {
        x: t.real_derivatives("state.x", U("rad/s"), "Rate of the bending coordinates"),
        xd: t.real_derivatives(
            "state.xd",
            U("rad/s2"),
            "Bending-coordinate acceleration from the forward dynamics under the inputs",
        ),
        r0: t.real_derivatives(
            "state.r0",
            U("m/s"),
            "Base velocity, from the conserved total momentum",
        ),
        quat: t.real_derivatives(
            "state.quat",
            U(""),
            "Rate of the base attitude quaternion, (0, w0) (x) quat / 2 (unit 1/s)",
        ),
    }
}

/// The plant's modelDescription (GUID included), value references and declared ranges.
pub(super) fn build() -> (ModelDescription, PlantVrs, Ranges) {
    let mut t = Table::default();
    let vrs = declare_plant_variables(&mut t);
    let initial = initial_dependencies(&t, &vrs);
    let model_structure = t.model_structure(output_dependencies(&vrs), initial);
    let model_structure = with_states(&t, &vrs, model_structure);
    let ranges = t.ranges();
    let mut md = t.into_description(
        MODEL_IDENTIFIER,
        "Free-floating satellite with a three-segment cable-driven continuum arm (piecewise \
         constant curvature, Lagrangian dynamics, free base with momentum conservation); Tang et \
         al., Appl. Sci. 2025, 15, 2730",
        model_structure,
    );
    if let Some(de) = md.default_experiment.as_mut() {
        de.tolerance = Some(DEFAULT_TOL);
    }
    let mut me = crate::fmi::model_exchange_capabilities(MODEL_IDENTIFIER);
    // the state derivatives' and outputs' Jacobians (plant::jacobian); under
    // Co-Simulation the outputs' with respect to the inputs
    me.provides_directional_derivative = true;
    md.co_simulation.provides_directional_derivative = true;
    md.model_exchange = Some(me);
    (md.with_guid(), vrs, ranges)
}

/// What each output depends on (`<Outputs>`), element by element: the
/// continuous states it is computed from and, for `qdd` only, the inputs
/// `tau` and `d`. A segment's joint angles and rates are those of its own
/// bending coordinates; positions add the base position's same component;
/// `qdd[k]` has `d[k]` added as it is. The base velocity follows from the
/// conserved momentum for the whole state, so every velocity (and the
/// kinetic energy) depends on every state; the momenta `P`, `L` are that
/// conserved value and depend on none.
fn output_dependencies(v: &PlantVrs) -> impl Fn(u32) -> Vec<u32> {
    let s = v.states;
    let cat = |parts: &[&[u32]]| -> Vec<u32> { parts.concat() };
    let (x, xd, r0, quat) = (s.x.vrs(), s.xd.vrs(), s.r0.vrs(), s.quat.vrs());
    let all = s.vrs().to_vec();
    // the bending coordinates (and rates) of the segment of joint k
    let segment = move |of: &[u32; 6], k: usize| of[2 * (k / 2)..2 * (k / 2) + 2].to_vec();
    let v = *v;
    move |vr: u32| -> Vec<u32> {
        if let Some(k) = v.q.position(vr) {
            segment(&x, k)
        } else if let Some(k) = v.qd.position(vr) {
            cat(&[&segment(&x, k), &segment(&xd, k)])
        } else if let Some(k) = v.qdd.position(vr) {
            cat(&[&all, &v.tau.vrs(), &[v.d.vrs()[k]]])
        } else if let Some(k) = v.base_r.position(vr) {
            vec![r0[k]]
        } else if v.base_quat.contains(vr) || v.base_euler.contains(vr) {
            quat.to_vec()
        } else if let Some(k) = v.ee_r.position(vr).or(v.com.position(vr)) {
            cat(&[&x, &[r0[k]], &quat])
        } else if v.ee_quat.contains(vr) {
            cat(&[&x, &quat])
        } else if vr == v.u {
            x.to_vec()
        } else if v.p.contains(vr)
            || v.l.contains(vr)
            || vr == v.integrator
            || v.contract.contains(&vr)
        {
            vec![]
        } else {
            // base.v, base.w, ee.v, ee.w, K
            all.clone()
        }
    }
}

/// `ms` with the continuous states: `<Derivatives>` (each derivative's
/// dependencies: the states and inputs it is computed from) and the states
/// and derivatives as initial unknowns (after the outputs, as they come
/// after them in `ModelVariables`), with their initial dependencies.
fn with_states(t: &Table, v: &PlantVrs, mut ms: ModelStructure) -> ModelStructure {
    let index = |vr: u32| t.index_of_vr(vr);
    let states = v.states.vrs();
    let all_states: Vec<usize> = states.iter().map(|&s| index(s)).collect();
    let inputs: Vec<usize> = [v.tau.vrs(), v.d.vrs()]
        .concat()
        .into_iter()
        .map(index)
        .collect();
    let der = v.derivatives.vrs();
    for (k, (&s, &d)) in states.iter().zip(&der).enumerate() {
        let mut deps = if v.derivatives.x.contains(d) {
            // der(x) = xd
            vec![index(v.states.xd.vrs()[k])]
        } else if v.derivatives.xd.contains(d) {
            [all_states.clone(), inputs.clone()].concat()
        } else {
            // the base velocity and attitude rate: momentum, configuration, rates
            all_states.clone()
        };
        deps.sort_unstable();
        ms.derivatives.push(Unknown {
            index: index(d),
            dependencies: Some(deps),
        });
        ms.states.push(index(s));
    }
    let initial = initial_dependencies(t, v);
    for vr in states.into_iter().chain(der) {
        let mut deps: Vec<usize> = initial(vr).into_iter().map(index).collect();
        deps.sort_unstable();
        deps.dedup();
        ms.initial_unknowns.push(Unknown {
            index: index(vr),
            dependencies: Some(deps),
        });
    }
    ms
}

/// What each output's initial value (after `fmi2ExitInitializationMode`, and
/// read in Initialization Mode) depends on: the start state and the robot
/// parameters the quantity is computed from; only `qdd` also on the inputs
/// `tau` and `d` (so a master that connects the controller's `tau` to the
/// plant sees no algebraic loop at initialization). The integrator settings
/// (`solver`, `h_max`, `tol`) and the disturbance (`dist.*`) enter no initial
/// output, except `solver` the integrator class; the disturbance enters the
/// initial bending acceleration `der(state.xd)` (Model Exchange).
fn initial_dependencies(t: &Table, v: &PlantVrs) -> impl Fn(u32) -> Vec<u32> {
    let of = |names: &[&str]| t.vrs_of(names);
    let geometry = of(GROUPS[0].params);
    let inertia = of(GROUPS[1].params);
    let stiffness = of(GROUPS[2].params);
    let theta_reg = of(GROUPS[3].params);
    let cat = |parts: &[&[u32]]| -> Vec<u32> { parts.concat() };
    let q_start = of(&["q_start"]);
    let qd_start = of(&["qd_start"]);
    let r_start = of(&["base.r_start"]);
    let euler_start = of(&["base.euler_start"]);
    let v_start = of(&["base.v_start", "base.w_start", "zero_momentum"]);
    let pose = cat(&[&q_start, &r_start, &euler_start, &geometry]);
    // the base velocity makes the momentum zero (or is given): every mass,
    // the whole configuration and the joint rates
    let velocity = cat(&[&pose, &qd_start, &v_start, &inertia]);
    let accel = cat(&[&velocity, &stiffness, &theta_reg, &of(&["tau", "d"])]);
    let accel_dist = cat(&[&accel, &of(&["dist.amp", "dist.seed"])]);
    let com = cat(&[&pose, &inertia]);
    let energy = cat(&[&q_start, &stiffness, &of(&["seg.l"])]);
    let qd = cat(&[&q_start, &qd_start]);
    let rot = euler_start.clone();
    let solver = vec![v.solver];
    let (v, groups) = (*v, [geometry, inertia, stiffness, theta_reg]);
    move |vr: u32| -> Vec<u32> {
        if v.q.contains(vr) || v.states.x.contains(vr) {
            q_start.clone()
        } else if v.qd.contains(vr) || v.states.xd.contains(vr) || v.derivatives.x.contains(vr) {
            qd.clone()
        } else if v.qdd.contains(vr) {
            accel.clone()
        } else if v.derivatives.xd.contains(vr) {
            // the derivative at the start time includes the disturbance
            accel_dist.clone()
        } else if v.base_r.contains(vr) || v.states.r0.contains(vr) {
            r_start.clone()
        } else if v.base_quat.contains(vr)
            || v.base_euler.contains(vr)
            || v.states.quat.contains(vr)
        {
            rot.clone()
        } else if v.ee_r.contains(vr) || v.ee_quat.contains(vr) {
            pose.clone()
        } else if v.com.contains(vr) {
            com.clone()
        } else if vr == v.u {
            energy.clone()
        } else if let Some(i) = v.contract.iter().position(|c| *c == vr) {
            groups[i].clone()
        } else if vr == v.integrator {
            solver.clone()
        } else {
            // base.v, base.w, ee.v, ee.w, P, L, K, der(state.r0), der(state.quat)
            velocity.clone()
        }
    }
}

/// Default tolerance of the error-controlled integrators (`tol`, and the
/// `DefaultExperiment`): with the modal method it keeps the plant within
/// about 1e-7 rad of a converged run under held torque (benches/integrators.rs).
pub const DEFAULT_TOL: f64 = 1e-5;

/// Default `q_start` (the paper's Table 2 pose).
pub(super) const Q_START: [f64; 6] = [0.8; 6];

/// The items of `solver`'s Enumeration type: the integrator, and the item's
/// name, value and description.
const SOLVERS: [(Solver, &str, i32, &str); 4] = [
    (
        Solver::Euler,
        "euler",
        1,
        "explicit Euler (the paper's ode1)",
    ),
    (Solver::Rk4, "rk4", 2, "classic Runge-Kutta 4"),
    (
        Solver::Adaptive,
        "dormand_prince",
        3,
        "adaptive Dormand-Prince 5(4)",
    ),
    (
        Solver::Modal,
        "modal",
        4,
        "modal collocation with error control",
    ),
];

/// The Enumeration type of `solver`.
fn solver_type() -> EnumerationType {
    let items = SOLVERS.map(|(_, name, value, description)| (name, value, description));
    enumeration("Solver", "Integrator of the plant", &items)
}

/// The integrator that the `solver` value `value` names (`None`: no item has it).
pub(super) fn solver(value: i32) -> Option<Solver> {
    SOLVERS.iter().find(|s| s.2 == value).map(|s| s.0)
}
