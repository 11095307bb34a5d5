//! One-step state prediction for a controller whose measurement arrives one
//! sample late (a Jacobi-order co-simulation master: every FMU steps with the
//! inputs of the previous communication point).
//!
//! Under that order the torque the plant holds over `[t_k, t_k+1)` is read
//! from the controller before the measurement `y_k` reaches it; the
//! controller has only `y_k-1` and the torque `tau_k-1` it held since. The
//! predictor integrates the controller's own model of the robot from `y_k-1`
//! over `t_k - t_k-1` with `tau_k-1` held, with the plant's default
//! integrator (modal collocation, tolerance 1e-5, momentum conserved), and
//! returns what the plant would measure at `t_k`: `(q, qdot)` in the paper's
//! coordinates, the base state and the end-effector pose. The joint force
//! enters as the plant applies it (`tau_phi` regularized with `theta_reg`,
//! docs/model.md); the disturbance is unknown to the controller and taken
//! as zero.

use super::attitude::quat_from_rotation_matrix;
use super::planner::Pose;
use super::tracker::BaseState;
use super::Coords;
use crate::model::integrate::{Settings, Solver};
use crate::model::simulation::{
    BaseVelocity, Disturbance, Simulation, Start, StartError, StepError,
};
use crate::model::Params;
use nalgebra::Vector6;

/// What the controller measures of the robot at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// Joint angles `[phi1, theta1, ..]` (rad) and their rates (rad/s).
    pub q: Vector6<f64>,
    pub qd: Vector6<f64>,
    pub base: BaseState,
    /// End-effector pose (inertial frame).
    pub ee: Pose,
}

/// Why a prediction has no result.
#[derive(Clone, Debug, PartialEq)]
pub enum PredictError {
    /// The measured state is no start of the model.
    Start(StartError),
    /// The step from it failed.
    Step(StepError),
}

impl std::fmt::Display for PredictError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Start(e) => e.fmt(f),
            Self::Step(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PredictError {}

/// Tolerance of the prediction's error-controlled integrator (the plant's default).
pub const TOL: f64 = 1e-5;

/// The controller's model of the plant for [`Predictor::predict`]: the
/// robot stepped as the plant steps it ([`Simulation`]).
#[derive(Clone, Debug)]
pub struct Predictor {
    sim: Simulation,
}

impl Predictor {
    /// The robot of `params`, taking the joint force as conjugate to `input`
    /// (the plant's `tau.coords`); the `phi` force regularized with
    /// `theta_reg` (rad).
    pub fn new(params: Params, theta_reg: f64, input: Coords) -> Result<Self, StartError> {
        let settings = Settings {
            solver: Solver::Modal,
            h_max: 1e-3,
            tol: TOL,
            max_steps: 10_000,
            momentum: None,
        };
        let mut sim = Simulation::new(
            params,
            theta_reg,
            settings,
            &Start::at_rest(Vector6::zeros()),
        )?;
        sim.set_input_coords(input);
        Ok(Self { sim })
    }

    /// The state `h` (s) after `from` with the joint force `tau` (N m,
    /// conjugate to the `input` of [`Self::new`]) held and no disturbance; momentum is that of `from`.
    /// `t` is the time of `from` (the model is time-invariant; it only labels
    /// errors).
    pub fn predict(
        &mut self,
        t: f64,
        from: &Measured,
        tau: &Vector6<f64>,
        h: f64,
    ) -> Result<Measured, PredictError> {
        let start = Start {
            q: from.q,
            qd: from.qd,
            r0: from.base.r,
            q0: from.base.q,
            base_velocity: BaseVelocity::Given {
                v: from.base.v,
                w: from.base.w,
            },
        };
        self.sim.restart(&start).map_err(PredictError::Start)?;
        self.sim
            .step(t, h, tau, &Vector6::zeros(), &Disturbance::NONE)
            .map_err(PredictError::Step)?;
        let (q, qd) = self.sim.paper_state();
        let base = BaseState::of(&self.sim);
        let (_, data) = self.sim.kinematics();
        let ee = &data.frames[3];
        Ok(Measured {
            q,
            qd,
            base,
            ee: Pose::new(ee.p, quat_from_rotation_matrix(&ee.r)),
        })
    }
}
