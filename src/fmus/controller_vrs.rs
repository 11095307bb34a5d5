//! The controller's variables (docs/interface.md, controller table): the
//! value-reference struct [`ControllerVrs`], one field per variable, its
//! blocks and their reserved ranges ([`Block`]), the declarations and the
//! model structure ([`build`]: the dependencies of the outputs).

use super::contract::{self, GROUPS};
use super::controller::laws::LawNames;
use super::controller::{DELAY_ITEMS, MODEL_IDENTIFIER, MODEL_START_ITEMS};
use super::robot_params::{self, RobotParamVrs};
use super::vars::{enumeration, Block, Range, Ranges, Table, Values, VecVr, RESERVED_LEN, U};
use crate::control::laws::registry::{
    Gains, LawKind, LawRow, PlanKind, TrackKind, PLANNING_LAWS, TRACKING_LAWS,
};
use crate::control::planner::{PlannerParams, TaskParams};
use crate::control::tracker::TrackerParams;
use crate::model::coords::bending_from_paper;
use crate::model::{forward_kinematics, so3, Configuration, Data, Model, Params, Vector12};
use model_description::{Causality, EnumerationType, ModelDescription, Variability};
use nalgebra::{UnitQuaternion, Vector3, Vector6};

/// The measured Real inputs (name, number of elements), in declaration
/// order: the plant's outputs of the same names (Figure 7).
pub const MEASURED: [(&str, usize); 8] = [
    ("q", 6),
    ("qd", 6),
    ("base.r", 3),
    ("base.quat", 4),
    ("base.v", 3),
    ("base.w", 3),
    ("ee.r", 3),
    ("ee.quat", 4),
];

/// Number of measured Real inputs.
pub const MEASURED_LEN: usize = {
    let mut n = 0;
    let mut i = 0;
    while i < MEASURED.len() {
        n += MEASURED[i].1;
        i += 1;
    }
    n
};

/// The Enumeration type of the items `(name, value, _, description)`.
fn items_type<T>(name: &str, description: &str, items: &[(&str, i32, T, &str)]) -> EnumerationType {
    let items: Vec<(&str, i32, &str)> = items.iter().map(|(n, v, _, d)| (*n, *v, *d)).collect();
    enumeration(name, description, &items)
}

/// The Enumeration type of `ctrl.delay`.
fn delay_type() -> EnumerationType {
    items_type(
        "Delay",
        "Handling of a measurement one sample late",
        &DELAY_ITEMS,
    )
}

/// The Enumeration type of `plan.model_start`.
fn model_start_type() -> EnumerationType {
    items_type(
        "ModelStart",
        "Start of the planner's own model",
        &MODEL_START_ITEMS,
    )
}

/// The Enumeration type of a method parameter: an item per law of `table`,
/// by increasing value.
fn law_type<K: LawNames, B>(
    name: &str,
    description: &str,
    table: &'static [LawRow<K, B>],
) -> EnumerationType {
    let items: Vec<(&str, i32, &str)> = LawRow::by_value(table)
        .iter()
        .map(|r| {
            let item = r.kind.item();
            (item.name, r.value(), item.description)
        })
        .collect();
    enumeration(name, description, &items)
}

/// The description of a method parameter: `"{what}: 1 explicit-time, 2 ..."`.
fn law_choice<K: LawNames, B>(what: &str, table: &'static [LawRow<K, B>]) -> String {
    let items: Vec<String> = LawRow::by_value(table)
        .iter()
        .map(|r| format!("{} {}", r.value(), r.kind.item().label))
        .collect();
    format!("{what}: {}", items.join(", "))
}

/// The plant's default initial end-effector pose (Table 2, `q = 0.8`), the
/// start value of the controller's `ee.*` inputs.
fn default_ee_pose() -> (Vector3<f64>, [f64; 4]) {
    let model = Model::new(Params::default()).expect("default parameters are valid");
    let mut data = Data::new(&model);
    let cfg = Configuration::new(
        Vector3::zeros(),
        UnitQuaternion::identity(),
        bending_from_paper(&Vector6::repeat(0.8)),
    );
    forward_kinematics(&model, &mut data, &cfg, &Vector12::zeros());
    let ee = &data.frames[3];
    (
        ee.p,
        so3::quat_wxyz_positive(&crate::control::attitude::quat_from_rotation_matrix(&ee.r)),
    )
}

/// The controller's modelDescription, value references and ranges.
pub(super) fn build() -> (ModelDescription, ControllerVrs, Ranges) {
    let mut t = Table::default();
    let vrs = declare_controller_variables(&mut t);
    let v = &vrs;
    let all_inputs = v.measured().to_vec();
    let ee_inputs = [v.ee_r.vrs().as_slice(), &v.ee_quat.vrs()].concat();
    // r23 listed `q`, `qd`, `base.r` and `base.quat[1..3]` here (the range
    // `q .. qd + 12`); kept as it was, so the modelDescription stays the same
    let base_quat = v.base_quat.vrs();
    let joint_and_ee = [
        v.q.vrs().as_slice(),
        &v.qd.vrs(),
        &v.base_r.vrs(),
        &base_quat[..3],
        &ee_inputs,
    ]
    .concat();
    let (tau, tau_fb, s, e_pose) = (v.tau, v.tau_fb, v.s, v.e_pose);
    let planned = [v.qd_d, v.qdd_d, v.x_d, v.xd_d, v.xdd_d];
    let scalars = [v.plan_sigma_min, v.err_pos, v.err_att];
    let initial = initial_dependencies(&t, &vrs);
    let model_structure = t.model_structure(
        |vr| {
            if tau.contains(vr) || tau_fb.contains(vr) {
                all_inputs.clone()
            } else if planned.iter().any(|p| p.contains(vr))
                || scalars.contains(&vr)
                || e_pose.contains(vr)
            {
                // pose feedback from the measured end effector (plan.feedback = 1)
                ee_inputs.clone()
            } else if s.contains(vr) {
                joint_and_ee.clone()
            } else {
                vec![]
            }
        },
        initial,
    );
    // sampled outputs: constant between the sample instants (a discrete-time
    // FMU under Model Exchange, the same declaration under Co-Simulation)
    for x in t
        .vars
        .iter_mut()
        .filter(|x| x.causality == Causality::Output)
    {
        x.variability = Variability::Discrete;
    }
    let ranges = t.ranges();
    let mut md = t.into_description(
        MODEL_IDENTIFIER,
        "Explicit-time pose-feedback trajectory planner with dynamic-damping DLS and \
         explicit-time terminal sliding-mode tracking controller (plus finite-time, \
         predefined-time, proportional and conventional comparison laws) for the continuum \
         free-floating space robot; Tang et al., Appl. Sci. 2025, 15, 2730",
        model_structure,
    );
    md.model_exchange = Some(crate::fmi::model_exchange_capabilities(MODEL_IDENTIFIER));
    (md.with_guid(), vrs, ranges)
}

/// What each output's initial value depends on (the outputs computed in
/// Initialization Mode and at `fmi2ExitInitializationMode`): the planner's
/// outputs on the measured pose inputs it starts from and follows (`q`,
/// `base.r`, `base.quat`, `ee.*`) and on the robot, task and planner
/// parameters; `s` and `tau` also on the measured rates and base velocity
/// and on the tracker's parameters. The `contract.*` inputs and
/// `ctrl.check_params` enter no output (only the check in `fmi2DoStep`);
/// `ctrl.delay` none before the first step (there is no earlier sample).
fn initial_dependencies(t: &Table, v: &ControllerVrs) -> impl Fn(u32) -> Vec<u32> {
    let of = |names: &[&str]| t.vrs_of(names);
    let robot: Vec<u32> = GROUPS[..3].iter().flat_map(|g| of(g.params)).collect();
    let params_with = |prefix: &str| -> Vec<u32> {
        t.vars
            .iter()
            .filter(|x| {
                x.causality == model_description::Causality::Parameter
                    && x.name.starts_with(prefix)
                    && x.name != "ctrl.check_params"
                    && x.name != "ctrl.delay"
            })
            .map(|x| x.value_reference)
            .collect()
    };
    let planner: Vec<u32> = [
        robot.as_slice(),
        &params_with("task."),
        &params_with("plan."),
        &of(&["q", "base.r", "base.quat", "ee.r", "ee.quat"]),
    ]
    .concat();
    let tracker: Vec<u32> = [
        planner.as_slice(),
        &params_with("ctrl."),
        &of(&["theta_reg", "tau.coords", "qd", "base.v", "base.w"]),
    ]
    .concat();
    let tracked = [v.tau, v.s, v.tau_fb];
    move |vr: u32| {
        if tracked.iter().any(|x| x.contains(vr)) {
            tracker.clone()
        } else {
            planner.clone()
        }
    }
}

/// The controller's blocks: the value references each had at r23 (frozen)
/// and where the ones added later go (see [`Block`]); the robot parameters
/// and `tau.coords` are [`robot_params::BLOCK`] and
/// [`robot_params::JOINT_INPUT`], each law's gains [`plan_gains_block`] and
/// [`ctrl_gains_block`].
pub mod blocks {
    use crate::fmus::vars::Block;

    /// The measured inputs `q` .. `ee.quat` ([`super::MEASURED`]).
    pub const MEASURED: Block = Block::frozen("measured inputs", 32, 3000);
    /// `tau` .. `err.att`.
    pub const OUTPUTS: Block = Block::frozen("outputs", 45, 3100);
    /// `task.*`.
    pub const TASK: Block = Block::frozen("task", 10, 3200);
    /// `plan.q_start`, `plan.method`, `plan.feedback`.
    pub const PLANNER: Block = Block::frozen("planner", 8, 3300);
    /// `plan.lambda_max`, `plan.eps`, `plan.h_max`.
    pub const DLS: Block = Block::frozen("damped least squares", 3, 3400);
    /// `ctrl.method`, `ctrl.zoh_comp`, `ctrl.Ts`.
    pub const TRACKER: Block = Block::frozen("tracker", 3, 3500);
    /// `ctrl.k` .. `ctrl.u_max`.
    pub const ROBUST: Block = Block::frozen("robust term", 4, 3600);
    /// `contract.*`.
    pub const CONTRACT: Block = Block::frozen("contract", 5, 3700);
    /// `ctrl.check_params` .. `ctrl.coords`.
    pub const OPTIONS: Block = Block::frozen("options", 5, 3800);
    /// `x_d` .. `plan.sigma_min`.
    pub const BENDING_OUTPUTS: Block = Block::frozen("bending outputs", 25, 3900);
}

/// The gains each planning law declared first at r23 (frozen; a law not
/// listed had none).
const PLAN_GAINS_R23: &[(PlanKind, u32)] = &[
    (PlanKind::ExplicitTime, 3),
    (PlanKind::Proportional, 1),
    (PlanKind::FiniteTime, 2),
    (PlanKind::PredefinedTime, 1),
];

/// The gains each tracking law declared first at r23.
const CTRL_GAINS_R23: &[(TrackKind, u32)] = &[
    (TrackKind::ExplicitTime, 4),
    (TrackKind::PredefinedTime, 1),
    (TrackKind::FiniteTime, 3),
    (TrackKind::Conventional, 1),
];

/// The block of the gains planning law `row` declares first: its r23 ones
/// frozen, later ones from `10000 + 100 value`.
pub fn plan_gains_block<B>(row: &LawRow<PlanKind, B>) -> Block {
    gains_block(row, PLAN_GAINS_R23, 10_000)
}

/// The block of the gains tracking law `row` declares first: its r23 ones
/// frozen, later ones from `20000 + 100 value`.
pub fn ctrl_gains_block<B>(row: &LawRow<TrackKind, B>) -> Block {
    gains_block(row, CTRL_GAINS_R23, 20_000)
}

fn gains_block<K: LawNames, B>(row: &LawRow<K, B>, r23: &[(K, u32)], from: u32) -> Block {
    let frozen = r23
        .iter()
        .find(|(k, _)| *k == row.kind)
        .map_or(0, |(_, n)| *n);
    let value = u32::try_from(row.value()).expect("law values are small and non-negative");
    assert!(
        value < 100,
        "law value {value}: the gains' reserved ranges end at 100 laws"
    );
    Block::frozen(row.kind.item().name, frozen, from + RESERVED_LEN * value)
}

/// Value references of the controller's variables, one field per variable
/// (a vector's handle: [`VecVr`]), the robot parameters and the gains as
/// child blocks.
#[derive(Clone, Debug)]
pub struct ControllerVrs {
    pub q: VecVr<6>,
    pub qd: VecVr<6>,
    pub base_r: VecVr<3>,
    pub base_quat: VecVr<4>,
    pub base_v: VecVr<3>,
    pub base_w: VecVr<3>,
    pub ee_r: VecVr<3>,
    pub ee_quat: VecVr<4>,
    pub tau: VecVr<6>,
    pub q_d: VecVr<6>,
    pub qd_d: VecVr<6>,
    pub qdd_d: VecVr<6>,
    pub ee_d_r: VecVr<3>,
    pub ee_d_quat: VecVr<4>,
    pub e_pose: VecVr<6>,
    pub s: VecVr<6>,
    pub err_pos: u32,
    pub err_att: u32,
    pub robot: RobotParamVrs,
    pub r_goal: VecVr<3>,
    pub quat_goal: VecVr<4>,
    pub task_t0: u32,
    pub task_t: u32,
    pub accel_frac: u32,
    pub plan_q_start: VecVr<6>,
    pub plan_method: u32,
    pub plan_feedback: u32,
    /// The gains of every planning law ([`PLANNING_LAWS`]), in [`Gains::iter`] order.
    pub plan_gains: GainVrs,
    pub plan_lambda_max: u32,
    pub plan_eps: u32,
    pub plan_h_max: u32,
    pub ctrl_method: u32,
    pub zoh_comp: u32,
    pub ts: u32,
    /// The gains of every tracking law ([`TRACKING_LAWS`]), in [`Gains::iter`] order.
    pub ctrl_gains: GainVrs,
    pub ctrl_k: u32,
    pub ctrl_phi: u32,
    pub ctrl_delta: u32,
    pub ctrl_u_max: u32,
    /// The parameter contract's inputs, in [`contract::GROUPS`] order.
    pub contract: [u32; 4],
    /// `contract.integrator`.
    pub integrator: u32,
    pub check_params: u32,
    pub delay: u32,
    pub model_start: u32,
    pub plan_coords: u32,
    pub ctrl_coords: u32,
    pub x_d: VecVr<6>,
    pub xd_d: VecVr<6>,
    pub xdd_d: VecVr<6>,
    pub tau_fb: VecVr<6>,
    pub plan_sigma_min: u32,
    pub tau_coords: u32,
}

impl ControllerVrs {
    /// The measured inputs' value references, in [`MEASURED`] order.
    pub fn measured(&self) -> [u32; MEASURED_LEN] {
        // no allocation: it serves every set of an input
        let mut out = [0; MEASURED_LEN];
        let mut all = self.measured_blocks().into_iter().flatten();
        for o in out.iter_mut() {
            *o = *all.next().expect("MEASURED_LEN measured inputs");
        }
        assert!(all.next().is_none(), "MEASURED_LEN measured inputs");
        out
    }

    /// The position of `vr` in [`Self::measured`], if it is a measured
    /// input: every set of an input asks, so nothing is built.
    pub fn measured_position(&self, vr: u32) -> Option<usize> {
        self.measured_blocks()
            .into_iter()
            .flatten()
            .position(|v| *v == vr)
    }

    /// The blocks of [`Self::measured`], in order.
    fn measured_blocks(&self) -> [&[u32]; 8] {
        [
            self.q.as_slice(),
            self.qd.as_slice(),
            self.base_r.as_slice(),
            self.base_quat.as_slice(),
            self.base_v.as_slice(),
            self.base_w.as_slice(),
            self.ee_r.as_slice(),
            self.ee_quat.as_slice(),
        ]
    }
}

/// The value references of a table's gains, in [`Gains::iter`] order.
#[derive(Clone, Debug)]
pub struct GainVrs(Vec<u32>);

/// Declares the controller's variables, block by block, in the order of
/// the modelDescription (a struct expression evaluates its fields in order).
pub(super) fn declare_controller_variables(t: &mut Table) -> ControllerVrs {
    let (ee_p, ee_q) = default_ee_pose();
    let tp = TaskParams::default();
    let qg = tp.quat_goal;
    let pp = PlannerParams::default();
    let cp = TrackerParams::default();
    let z3 = [0.0; 3];
    let plan_law = law_type("PlanMethod", "Planner law", PLANNING_LAWS);
    let ctrl_law = law_type("TrackMethod", "Tracking law", TRACKING_LAWS);
    ControllerVrs {
        q: t.block(blocks::MEASURED).real_inputs(
            "q",
            U("rad"),
            &[0.8; 6],
            "Measured joint angles [phi1, theta1, ..., theta3]",
        ),
        qd: t.real_inputs("qd", U("rad/s"), &[0.0; 6], "Measured joint rates"),
        base_r: t.real_inputs("base.r", U("m"), &z3, "Measured base centre of mass"),
        base_quat: t.real_inputs(
            "base.quat",
            U(""),
            &[1.0, 0.0, 0.0, 0.0],
            "Measured base attitude quaternion (w, x, y, z)",
        ),
        base_v: t.real_inputs("base.v", U("m/s"), &z3, "Measured base velocity"),
        base_w: t.real_inputs(
            "base.w",
            U("rad/s"),
            &z3,
            "Measured base angular velocity, inertial frame",
        ),
        ee_r: t.real_inputs(
            "ee.r",
            U("m"),
            &ee_p.into(),
            "Measured end-effector position",
        ),
        ee_quat: t.real_inputs(
            "ee.quat",
            U(""),
            &ee_q,
            "Measured end-effector attitude quaternion (w, x, y, z)",
        ),
        tau: t.block(blocks::OUTPUTS).real_outputs(
            "tau",
            U("N.m"),
            "Joint force command, conjugate to q (tau.coords = paper) or to the bending \
             coordinates x (tau.coords = bending)",
        ),
        q_d: t.real_outputs("q_d", U("rad"), "Planned joint angles"),
        qd_d: t.real_outputs("qd_d", U("rad/s"), "Planned joint rates (eq. 61)"),
        qdd_d: t.real_outputs("qdd_d", U("rad/s2"), "Planned joint accelerations"),
        ee_d_r: t.real_outputs(
            "ee_d.r",
            U("m"),
            "Desired end-effector position at this time",
        ),
        ee_d_quat: t.real_outputs(
            "ee_d.quat",
            U(""),
            "Desired end-effector attitude quaternion (w, x, y, z), w >= 0",
        ),
        e_pose: t.real_outputs(
            "e_pose",
            U(""),
            "Planner pose error [p - p_d (m); sigma (MRP of q_d^-1 q)]",
        ),
        s: t.real_outputs("s", U("rad/s"), "Tracking controller's sliding variable"),
        err_pos: t.real_output("err.pos", U("m"), "End-effector position error ||p - p_d||"),
        err_att: t.real_output(
            "err.att",
            U("rad"),
            "End-effector attitude error angle 4 atan ||sigma||",
        ),
        robot: robot_params::declare(t),
        r_goal: t.block(blocks::TASK).real_params(
            "task.r_goal",
            U("m"),
            &tp.r_goal.into(),
            "Goal end-effector position",
        ),
        quat_goal: t.real_params(
            "task.quat_goal",
            U(""),
            &[qg.w, qg.i, qg.j, qg.k],
            "Goal end-effector attitude (w, x, y, z), normalized at initialization",
        ),
        task_t0: t.within(Range::NON_NEGATIVE).real_param(
            "task.t0",
            U("s"),
            tp.t0,
            "Start of the task, measured from the experiment's start time: the task starts at \
             startTime + task.t0 (>= 0)",
        ),
        task_t: t.within(Range::POSITIVE).real_param(
            "task.T",
            U("s"),
            tp.duration,
            "Duration of the task",
        ),
        accel_frac: t.within(Range::new(0.0, true, 0.5, false)).real_param(
            "task.accel_frac",
            U(""),
            tp.accel_frac,
            "Fraction of task.T of each acceleration phase (trapezoidal profiles)",
        ),
        plan_q_start: t.block(blocks::PLANNER).real_params(
            "plan.q_start",
            U("rad"),
            &pp.q_start.into(),
            "Joint angles the desired task starts from (the paper's expected initial state)",
        ),
        plan_method: t.enum_param(
            "plan.method",
            &plan_law,
            pp.method.kind.item().name,
            &law_choice("Planner law", PLANNING_LAWS),
        ),
        plan_feedback: t.bool_param(
            "plan.feedback",
            true,
            "Pose feedback: false the planner's own kinematic model (Section 7.1), true the \
             measured end-effector pose (Section 7.3)",
        ),
        plan_gains: declare_gains(t, PLANNING_LAWS, plan_gains_block),
        plan_lambda_max: t.block(blocks::DLS).within(Range::NON_NEGATIVE).real_param(
            "plan.lambda_max",
            U(""),
            pp.lambda_max,
            "Largest damping of the damped least squares",
        ),
        plan_eps: t.within(Range::NON_NEGATIVE).real_param(
            "plan.eps",
            U(""),
            pp.eps,
            "Singular-value threshold below which damping acts (the paper gives none)",
        ),
        plan_h_max: t.within(Range::POSITIVE).real_param(
            "plan.h_max",
            U("s"),
            pp.h_max,
            "Largest internal explicit Euler step of the planner's own model",
        ),
        ctrl_method: t.block(blocks::TRACKER).enum_param(
            "ctrl.method",
            &ctrl_law,
            cp.method.kind.item().name,
            &law_choice("Tracking law", TRACKING_LAWS),
        ),
        zoh_comp: t.bool_param(
            "ctrl.zoh_comp",
            true,
            "Held-step correction for an accurately integrated plant: add the spring change \
             expected over the held sample period, K (Ts/2) thetadot, to the bending torques, \
             with thetadot and the law's rate error taken as means over the previous period, \
             (q_k - q_{k-1})/Ts (sampled rates at the first sample); false for the paper's \
             Euler scheme",
        ),
        ts: t.within(Range::POSITIVE).real_param(
            "ctrl.Ts",
            U("s"),
            1e-3,
            "Sample period: the controller samples its inputs and computes its outputs at \
             startTime + k Ts only (k an integer; a communication point within 1e-3 Ts of one \
             is that instant) and holds them in between",
        ),
        ctrl_gains: declare_gains(t, TRACKING_LAWS, ctrl_gains_block),
        ctrl_k: t
            .block(blocks::ROBUST)
            .within(Range::NON_NEGATIVE)
            .real_param(
                "ctrl.k",
                U("rad/s2"),
                cp.k,
                "Robust gain k of k sat(s/phi), an acceleration (k > |D|)",
            ),
        ctrl_phi: t.within(Range::POSITIVE).real_param(
            "ctrl.phi",
            U("rad/s"),
            cp.phi,
            "Boundary layer phi of sat(s/phi)",
        ),
        ctrl_delta: t.within(Range::POSITIVE).real_param(
            "ctrl.delta",
            U("rad"),
            cp.delta,
            "Floor of |e| in the |e|^-m factors",
        ),
        ctrl_u_max: t.within(Range::NON_NEGATIVE).real_param(
            "ctrl.u_max",
            U("N.m"),
            cp.u_max,
            "Elementwise torque saturation (0 = none)",
        ),
        contract: {
            t.block(blocks::CONTRACT);
            GROUPS
                .each_ref()
                .map(|g| t.int_input(g.name, 0, &contract::description(g)))
        },
        integrator: t.int_input(contract::INTEGRATOR, 0, contract::INTEGRATOR_DESCRIPTION),
        check_params: t.block(blocks::OPTIONS).bool_param(
            "ctrl.check_params",
            true,
            "Check the parameter contract at every step (fmi2DoStep, fmi3DoStep): a connected \
             contract.* input (non-zero) that differs from this controller's own fingerprint, \
             or a plant integrating with explicit Euler under ctrl.zoh_comp = true, is an \
             error; false for deliberate model-error studies",
        ),
        delay: t.enum_param(
            "ctrl.delay",
            &delay_type(),
            "auto",
            "Measurement one sample late (a Jacobi-order master reads tau before it sets the \
             measured inputs): off takes the inputs as they are; on always predicts the state \
             at the sample instant from the last sample, the robot model and the torque held \
             since; auto predicts when tau is read and no measured input was set since the \
             last step. Ignored under Model Exchange: the event iteration at each sample \
             instant gives the inputs of that instant, there is nothing to predict",
        ),
        model_start: t.enum_param(
            "plan.model_start",
            &model_start_type(),
            "q_start",
            "Where the planner's own model starts with plan.feedback = 0: q_start at \
             plan.q_start (the expected state the task starts from: no planning error, Section \
             7.2), measured at the angles of the first sample (a start away from plan.q_start \
             is an initial pose error, Section 7.1); with plan.feedback = 1 always measured",
        ),
        plan_coords: t.enum_param(
            "plan.coords",
            &robot_params::coords_type(),
            "paper",
            "Coordinates the planner integrates the joint path in: paper q = [phi1, theta1, \
             ...] (the paper's; phi is singular where a segment is straight) or bending x = \
             [a1, b1, ...], (a, b) = theta (cos phi, sin phi) (smooth through straight; needs \
             ctrl.coords = bending)",
        ),
        ctrl_coords: t.enum_param(
            "ctrl.coords",
            &robot_params::coords_type(),
            "paper",
            "Coordinates the tracking law acts in: paper (on q - q_d, the paper's; bending \
             coordinates blended in near straight) or bending (on x - x_d with the same gains \
             and bounds; the force f_x conjugate to x sent as tau = (dx/dq)^T f_x, or as f_x \
             itself with tau.coords = bending)",
        ),
        x_d: t.block(blocks::BENDING_OUTPUTS).real_outputs(
            "x_d",
            U("rad"),
            "Planned bending coordinates [a1, b1, ..., b3], (a, b) = theta (cos phi, sin phi)",
        ),
        xd_d: t.real_outputs("xd_d", U("rad/s"), "Planned bending-coordinate rates"),
        xdd_d: t.real_outputs(
            "xdd_d",
            U("rad/s2"),
            "Planned bending-coordinate accelerations",
        ),
        tau_fb: t.real_outputs(
            "tau_fb",
            U("N.m"),
            "Feedback part of tau: tau minus the model feed-forward B + A qdd_d (the law in \
             ctrl.coords, the force in tau.coords), before the held-step correction and \
             ctrl.u_max",
        ),
        plan_sigma_min: t.real_output(
            "plan.sigma_min",
            U(""),
            "Smallest singular value of the planner's Jacobian where it is below plan.eps (the \
             damping acts there); plan.eps where every singular value is at or above it (not \
             computed there)",
        ),
        tau_coords: robot_params::declare_tau_coords(t),
    }
}

/// Declares the gains of every law of `table` (their names, units, ranges,
/// descriptions and defaults as start values) in [`Gains::iter`] order: each
/// law's first-declared gains as its block `block(row)`.
fn declare_gains<K: LawNames, B>(
    t: &mut Table,
    table: &'static [LawRow<K, B>],
    block: fn(&LawRow<K, B>) -> Block,
) -> GainVrs {
    let mut vrs = Vec::new();
    let mut declared: Vec<K::Gain> = Vec::new();
    for row in table {
        t.block(block(row));
        for g in row.gains {
            if declared.contains(&g.key) {
                continue;
            }
            declared.push(g.key);
            let (r, p) = (g.range, K::gain(g.key));
            let vr = t
                .within(Range::new(r.lo, r.lo_open, r.hi, r.hi_open))
                .real_param(p.name, U(p.unit), g.default, p.description);
            vrs.push(vr);
        }
    }
    GainVrs(vrs)
}

/// The values of the gains of `table` declared by [`declare_gains`].
pub(super) fn gains_from<K: LawKind, B>(
    vals: &Values,
    vrs: &GainVrs,
    table: &'static [LawRow<K, B>],
) -> Gains<K::Gain> {
    let mut gains = Gains::defaults(table);
    for (vr, g) in vrs.0.iter().zip(gains.values_mut()) {
        *g = vals.get(*vr);
    }
    gains
}
