//! The controller's parameters read back from its variables into the
//! control library's types, and the items of its Enumeration parameters
//! that choose a policy of the sampled-data controller; the names the
//! planner's and tracker's errors call their parameters by.

use super::vrs;
use crate::control::laws::registry::{LawRow, PLANNING_LAWS, TRACKING_LAWS};
use crate::control::planner::{Feedback, PlannerParam, PlannerParams, TaskParams};
use crate::control::sampled::{Delay, ModelStart};
use crate::control::tracker::{TrackerParam, TrackerParams};
use crate::control::Coords;
use crate::fmi::{ModelError, ModelLog, ModelResult};
use crate::fmtnum::Num;
use crate::fmus::controller_vrs::gains_from;
use crate::fmus::robot_params;
use crate::fmus::vars::Values;
use crate::model::Params;
use nalgebra::Quaternion;

/// The variable of the planner parameter `p` (`plan.h_max`), as the
/// declarations name it.
pub(in crate::fmus) fn plan_param_name(p: PlannerParam) -> &'static str {
    match p {
        PlannerParam::LambdaMax => "plan.lambda_max",
        PlannerParam::Eps => "plan.eps",
        PlannerParam::HMax => "plan.h_max",
        PlannerParam::QStart => "plan.q_start",
    }
}

/// The variable of the tracker parameter `p` (`ctrl.u_max`), as the
/// declarations name it; `theta_lo` and `theta_hi` are no variable (the
/// tracker's defaults) and keep their field names.
pub(in crate::fmus) fn track_param_name(p: TrackerParam) -> &'static str {
    match p {
        TrackerParam::K => "ctrl.k",
        TrackerParam::Phi => "ctrl.phi",
        TrackerParam::UMax => "ctrl.u_max",
        TrackerParam::ThetaReg => "theta_reg",
        TrackerParam::ThetaLo => "theta_lo",
        TrackerParam::ThetaHi => "theta_hi",
        TrackerParam::Coords => "ctrl.coords",
        TrackerParam::Input => "tau.coords",
    }
}

/// The items of `ctrl.delay` (name, value, policy, description): what the
/// controller does with a measurement one sample late (a Jacobi-order master).
pub(in crate::fmus) const DELAY_ITEMS: [(&str, i32, Delay, &str); 3] = [
    ("off", 1, Delay::Off, "inputs taken as they are"),
    (
        "on",
        2,
        Delay::On,
        "the state always predicted one sample ahead of the last sample",
    ),
    (
        "auto",
        3,
        Delay::Auto,
        "predicted when tau is read before new measured inputs",
    ),
];

/// The items of `plan.model_start`: where the planner's own model starts
/// (`plan.feedback = 0`).
pub(in crate::fmus) const MODEL_START_ITEMS: [(&str, i32, ModelStart, &str); 2] = [
    ("q_start", 1, ModelStart::QStart, "at plan.q_start"),
    (
        "measured",
        2,
        ModelStart::Measured,
        "at the angles measured at the first sample",
    ),
];

/// The item of an Enumeration parameter `name` with value `value`. Its
/// declared range (checked at `fmi2SetInteger`, and of a restored state)
/// lets only item values through, so `None` is an internal error.
pub(super) fn item<T>(found: Option<T>, name: &str, value: i32) -> ModelResult<T> {
    found.ok_or_else(|| {
        ModelError::error(format!(
            "internal error: parameter {name} = {value} is no item of its Enumeration type"
        ))
    })
}

/// The choice of the items `items` with value `value`.
pub(super) fn choice<T: Copy>(items: &[(&str, i32, T, &str)], value: i32) -> Option<T> {
    items.iter().find(|i| i.1 == value).map(|i| i.2)
}

fn bad(name: &str, value: f64, why: &str) -> ModelError {
    ModelError::error(format!("parameter {name} = {} {why}", Num(value)))
}

/// Reads and validates every parameter of `vals` (the error names it and
/// its value); `t_start` (s) is the experiment's start time.
pub(in crate::fmus) fn parameters(
    vals: &Values,
    t_start: f64,
    log: &mut dyn ModelLog,
) -> ModelResult<(Params, PlannerParams, TaskParams, TrackerParams)> {
    let v = vrs();
    let (robot, theta_reg) = robot_params::params(vals, &v.robot)?;
    // single values are within their declared ranges (checked at fmi2Set*)
    let get = |vr: u32| vals.get(vr);
    let coords = |vr: u32, name: &str| robot_params::coords(vals, vr, name);
    let method = vals.int(v.plan_method);
    let plan = PlannerParams {
        method: item(
            LawRow::with_value(PLANNING_LAWS, method),
            "plan.method",
            method,
        )?,
        feedback: Feedback::from(vals.flag(v.plan_feedback)),
        gains: gains_from(vals, &v.plan_gains, PLANNING_LAWS),
        lambda_max: get(v.plan_lambda_max),
        eps: get(v.plan_eps),
        h_max: get(v.plan_h_max),
        q_start: v.plan_q_start.get(vals),
        coords: coords(v.plan_coords, "plan.coords")?,
        report_sigma_min: false,
    };
    let qg = v.quat_goal.get(vals);
    let n = qg.norm();
    if !(n > 1e-12 && n.is_finite()) {
        return Err(bad(
            "task.quat_goal",
            n,
            "(norm) must be finite and non-zero",
        ));
    }
    if (n - 1.0).abs() > 1e-3 {
        log.warning(&format!("task.quat_goal has norm {}, normalized", Num(n)));
    }
    let task = TaskParams {
        r_goal: v.r_goal.get(vals),
        quat_goal: Quaternion::new(qg[0] / n, qg[1] / n, qg[2] / n, qg[3] / n),
        // measured from the experiment's start
        t0: t_start + vals.get(v.task_t0),
        duration: get(v.task_t),
        accel_frac: get(v.accel_frac),
    };
    let method = vals.int(v.ctrl_method);
    let ctrl = TrackerParams {
        method: item(
            LawRow::with_value(TRACKING_LAWS, method),
            "ctrl.method",
            method,
        )?,
        zoh_comp: vals.get(v.zoh_comp) != 0.0,
        gains: gains_from(vals, &v.ctrl_gains, TRACKING_LAWS),
        k: get(v.ctrl_k),
        phi: get(v.ctrl_phi),
        delta: get(v.ctrl_delta),
        u_max: get(v.ctrl_u_max),
        theta_reg,
        coords: coords(v.ctrl_coords, "ctrl.coords")?,
        input: coords(v.tau_coords, "tau.coords")?,
        ..TrackerParams::default()
    };
    if ctrl.input == Coords::Bending && ctrl.coords == Coords::Paper {
        return Err(ModelError::error(
            "parameters tau.coords = bending and ctrl.coords = paper do not go together: the paper's tracker \
             computes a force conjugate to q, which has no image in bending coordinates where a segment is \
             straight; set ctrl.coords = bending (or tau.coords = paper, in both FMUs)",
        ));
    }
    if plan.coords == Coords::Bending && ctrl.coords == Coords::Paper {
        return Err(ModelError::error(
            "parameters plan.coords = bending and ctrl.coords = paper do not go together: the paper's tracker \
             takes the path as q_d, whose phi rates are singular where a planned segment is straight (phi held, \
             its rate lost); set ctrl.coords = bending (or plan.coords = paper)",
        ));
    }
    Ok((robot, plan, task, ctrl))
}
