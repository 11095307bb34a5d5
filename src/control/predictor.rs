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
use crate::model::coords::{
    bending_from_paper, bending_rates_from_paper, joint_input, paper_from_bending,
};
use crate::model::integrate::{integrate, IntegrationError, Settings, Solver, State};
use crate::model::{forward_kinematics, Configuration, Data, Model, ParamError, Params, Vector12};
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

/// Tolerance of the prediction's error-controlled integrator (the plant's default).
pub const TOL: f64 = 1e-5;

/// The controller's model of the plant for [`Predictor::predict`].
#[derive(Clone, Debug)]
pub struct Predictor {
    model: Model,
    data: Data,
    settings: Settings,
    theta_reg: f64,
}

impl Predictor {
    /// The robot of `params`; the `phi` force regularized with `theta_reg` (rad).
    pub fn new(params: Params, theta_reg: f64) -> Result<Self, ParamError> {
        let model = Model::new(params)?;
        let data = Data::new(&model);
        Ok(Self {
            model,
            data,
            settings: Settings {
                solver: Solver::Modal,
                h_max: 1e-3,
                tol: TOL,
                max_steps: 10_000,
                momentum: None,
            },
            theta_reg,
        })
    }

    /// The state `h` (s) after `from` with the joint force `tau` (N m,
    /// conjugate to `q`) held; momentum is that of `from`. `t` is the time
    /// of `from` (the model is time-invariant; it only labels errors).
    pub fn predict(
        &mut self,
        t: f64,
        from: &Measured,
        tau: &Vector6<f64>,
        h: f64,
    ) -> Result<Measured, IntegrationError> {
        let x = bending_from_paper(&from.q);
        let cfg = Configuration::new(from.base.r, from.base.q, x);
        let mut nu = Vector12::zeros();
        nu.fixed_rows_mut::<3>(0).copy_from(&from.base.v);
        nu.fixed_rows_mut::<3>(3).copy_from(&from.base.w);
        nu.fixed_rows_mut::<6>(6)
            .copy_from(&bending_rates_from_paper(&from.q, &from.qd));
        let phi_last = [from.q[0], from.q[2], from.q[4]];
        let theta_reg = self.theta_reg;
        let zero = Vector6::zeros();
        let mut input =
            |_: f64, c: &Configuration| joint_input(&c.x, tau, &zero, &phi_last, theta_reg);
        let mut y = State::new(&cfg, &nu);
        let mut h_adapt = 0.0;
        integrate(
            &self.model,
            &mut self.data,
            &mut y,
            t,
            h,
            &self.settings,
            &mut h_adapt,
            &mut input,
        )?;
        let cfg = y.configuration();
        let nu = y.nu();
        let xd = nu.fixed_rows::<6>(6).into_owned();
        let (q, qd) = paper_from_bending(&cfg.x, &xd, &phi_last);
        forward_kinematics(&self.model, &mut self.data, &cfg, &nu);
        let ee = &self.data.frames[3];
        Ok(Measured {
            q,
            qd,
            base: BaseState {
                r: cfg.r0,
                q: cfg.q0,
                v: nu.fixed_rows::<3>(0).into_owned(),
                w: nu.fixed_rows::<3>(3).into_owned(),
            },
            ee: Pose::new(ee.p, quat_from_rotation_matrix(&ee.r)),
        })
    }
}
