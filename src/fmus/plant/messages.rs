//! The plant's messages in the interface's words: parameters that do not
//! describe a start, a `qdd` that cannot be computed, and the advice logged
//! when the run starts.

use super::Q_START;
use crate::fmi::{ModelError, ModelLog};
use crate::fmtnum::{Num, Nums};
use crate::fmus::robot_params;
use crate::model::host::{HostError, HostVec};
use crate::model::integrate::Solver;
use crate::model::simulation::{AccelerationError, Simulation, StartError};
use crate::model::{holding_force, holding_torque, Params};
use nalgebra::Vector6;

/// `solver` holds no item of its Enumeration.
pub(super) fn unknown_solver(s: i32) -> ModelError {
    ModelError::error(format!(
        "parameter solver = {s} must be 1 (Euler), 2 (RK4), 3 (adaptive) or 4 (modal)"
    ))
}

/// The parameters and start values describe no start state.
pub(super) fn start_error(e: StartError) -> ModelError {
    match e {
        StartError::NegativeBendingAngle { index, value } => ModelError::error(format!(
            "parameter q_start[{}] = {} is a bending angle theta and must be >= 0",
            index + 1,
            Num(value)
        )),
        StartError::Params(e) => robot_params::param_error(&e),
        e => ModelError::error(e.to_string()),
    }
}

/// The start state gives the non-finite output `name`.
pub(super) fn non_finite_start(name: &str) -> ModelError {
    ModelError::error(format!(
        "the initial state gives a non-finite {name} (check q_start, qd_start, base.*_start)"
    ))
}

/// `qdd` cannot be computed for the inputs `tau_q`, `dq`.
pub(super) fn qdd_failure(
    tau_q: &Vector6<f64>,
    dq: &Vector6<f64>,
    e: AccelerationError,
) -> ModelError {
    let (tau, d) = (Nums(tau_q.as_slice()), Nums(dq.as_slice()));
    let why = match e {
        AccelerationError::Dynamics(e) => format!(" ({e})"),
        AccelerationError::NonFinite => String::new(),
    };
    ModelError::error(format!(
        "qdd is not finite for the current inputs tau = {tau}, d = {d}{why}; check the inputs tau and d"
    ))
}

/// The host's continuous states `z` cannot be evaluated (`Discard`).
pub(super) fn host_state(z: &HostVec, e: HostError) -> ModelError {
    ModelError::discard(format!(
        "the dynamics cannot be evaluated at the continuous states {}: {e}; retry with a \
         smaller step",
        Nums(z.as_slice())
    ))
}

/// The state derivatives cannot be computed at time `t` for the inputs
/// `tau_q`, `dq` (`Discard`).
pub(super) fn derivative_failure(
    t: f64,
    tau_q: &Vector6<f64>,
    dq: &Vector6<f64>,
    e: AccelerationError,
) -> ModelError {
    let (tau, d) = (Nums(tau_q.as_slice()), Nums(dq.as_slice()));
    let why = match e {
        AccelerationError::Dynamics(e) => e.to_string(),
        AccelerationError::NonFinite => "the state derivative is not finite".to_string(),
    };
    ModelError::discard(format!(
        "the state derivatives cannot be evaluated at t = {} for tau = {tau}, d = {d}: {why}; \
         retry with a smaller step",
        Num(t)
    ))
}

/// What `fmi2ExitInitializationMode` logs (`logEvents`) for the started
/// `run` with the input `tau` and the start pose `q_start`: the model's size
/// and integrator, and advice where the settings are likely a mistake.
pub(super) fn start_advice(
    run: &Simulation,
    tau: &Vector6<f64>,
    q_start: &Vector6<f64>,
    log: &mut dyn ModelLog,
) {
    let settings = *run.settings();
    log.event(&format!(
        "{} bodies, {settings}",
        run.model().bodies.len() + 1
    ));
    let tau: [f64; 6] = (*tau).into();
    let hold = holding_force(&run.model().params, q_start, run.input_coords());
    let starts = holding_torque(&Params::default(), &Vector6::from_column_slice(&Q_START));
    if tau == starts && tau != hold {
        log.event(&format!(
            "tau keeps its start values, the holding torque of the default start pose; \
             at this q_start and these parameters the arm is held at rest by tau = {}, so it will move",
            Nums(&hold)
        ));
    }
    if settings.solver == Solver::Euler {
        log.event(
            "explicit Euler (solver = 1) is the paper's scheme: pair it with the controller's \
             ctrl.zoh_comp = false and h_max equal to the communication step; the held-step \
             correction assumes an accurate plant and makes this loop diverge",
        );
    }
}

/// The mass matrix at the point of a directional derivative cannot be
/// factored (`Discard`: the states cannot be evaluated).
pub(super) fn jacobian_failure(e: AccelerationError) -> ModelError {
    ModelError::discard(format!(
        "the directional derivative cannot be computed at the current states ({e})"
    ))
}
