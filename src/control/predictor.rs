//! One-step state prediction for a controller whose measurement arrives one
//! sample late (a Jacobi-order co-simulation master: every FMU steps with the
//! inputs of the previous communication point).
//!
//! Under that order the torque the plant holds over `[t_k, t_k+1)` is read
//! from the controller before the measurement `y_k` reaches it; the
//! controller has only `y_k-1` and the torque `tau_k-1` it held since. The
//! predictor integrates the controller's own model of the robot from `y_k-1`
//! over `t_k - t_k-1` with `tau_k-1` held and returns what the plant would
//! measure at `t_k`: `(q, qdot)` in the paper's coordinates, the base state
//! and the end-effector pose. The joint force enters as the plant applies it
//! (`tau_phi` regularized with `theta_reg`, docs/model.md); the disturbance
//! is unknown to the controller and taken as zero.
//!
//! The step ([`Predictor::new`]) is one step of the plant's modal
//! collocation ([`crate::model::modal::step_linear`]) over the whole
//! sample: the bending modes of the linear part `B = -M^-1 [0; I] K_eff`
//! (frozen at the start) in closed form; the slow terms frozen at the start
//! (the tracker's `M`, `C nu`, reused) for a first end, the full dynamics
//! evaluated once there, then `M` on the line from the start to that end
//! and `C nu` by velocity passes at the end's configuration at each node's
//! velocity; the base velocity at the end projected onto the start's
//! momentum (eq. 32). One full evaluation and four velocity passes, where
//! the error-controlled plant takes about two full evaluations and six
//! passes per step. Where its error estimate exceeds the tolerance, or the
//! sample is longer than the plant's largest step, the error-controlled
//! integrator decides. Its distance to the converged prediction
//! ([`Predictor::integrated`] at a tight tolerance) is that of the plant's
//! own default integrator, bounded
//! in tests/controller_lazy_prediction.rs.

use super::attitude::quat_from_rotation_matrix;
use super::planner::Pose;
use super::tracker::{BaseState, TermsAt};
use super::Coords;
use crate::model::coords::{
    bending_from_paper, bending_rates_from_paper, joint_input, paper_from_bending,
};
use crate::model::dynamics::{acceleration, dynamics_terms};
use crate::model::integrate::{Settings, Solver};
use crate::model::kinematics::end_effector_frame;
use crate::model::modal;
use crate::model::momentum::momentum;
use crate::model::ode::{JointInput, SlowTerms, State, StateVec, Workspace};
use crate::model::params::SEGMENTS;
use crate::model::simulation::{
    BaseVelocity, Disturbance, Simulation, Start, StartError, StepError, DIVERGED,
};
use crate::model::{forward_kinematics, Configuration, Data, Matrix12, Model, Params, Vector12};
use nalgebra::{Vector2, Vector3, Vector6};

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

impl Measured {
    /// What the controller measures of the robot at rest with the joint
    /// angles `q` (the paper's coordinates) and the base at the origin in
    /// its reference attitude.
    pub fn at_rest(model: &Model, data: &mut Data, q: &Vector6<f64>) -> Self {
        let cfg = Configuration::new(
            Vector3::zeros(),
            nalgebra::UnitQuaternion::identity(),
            bending_from_paper(q),
        );
        forward_kinematics(model, data, &cfg, &Vector12::zeros());
        let ee = &data.frames[3];
        Self {
            q: *q,
            qd: Vector6::zeros(),
            base: BaseState::rest(),
            ee: Pose::new(ee.p, quat_from_rotation_matrix(&ee.r)),
        }
    }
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

/// Tolerance of the plant's default integrator: of [`Predictor::integrated`]
/// from [`Predictor::new`], and the bound on the one step's error estimate.
pub const TOL: f64 = 1e-5;

/// The controller's model of the plant for [`Predictor::predict`].
#[derive(Clone, Debug)]
pub struct Predictor {
    model: Model,
    data: Data,
    theta_reg: f64,
    input: Coords,
    /// The robot stepped as the plant steps it (error-controlled modal
    /// collocation): where the one step's error estimate exceeds [`TOL`],
    /// or for every prediction ([`Predictor::integrated`]).
    sim: Box<Simulation>,
    always_integrated: bool,
    /// Predictions the one step left to `sim` (its error estimate above [`TOL`]).
    fallbacks: u64,
}

impl Predictor {
    /// The one-step prediction (module doc) of the robot of `params`, taking
    /// the joint force as conjugate to `input` (the plant's `tau.coords`); the
    /// `phi` force regularized with `theta_reg` (rad).
    pub fn new(params: Params, theta_reg: f64, input: Coords) -> Result<Self, StartError> {
        Self::build(params, theta_reg, input, TOL, false)
    }

    /// The prediction by the plant's default integrator (modal collocation
    /// with error control, momentum conserved) at tolerance `tol`: the
    /// reference of [`Self::new`]'s step.
    pub fn integrated(
        params: Params,
        theta_reg: f64,
        input: Coords,
        tol: f64,
    ) -> Result<Self, StartError> {
        Self::build(params, theta_reg, input, tol, true)
    }

    fn build(
        params: Params,
        theta_reg: f64,
        input: Coords,
        tol: f64,
        always_integrated: bool,
    ) -> Result<Self, StartError> {
        let settings = Settings {
            solver: Solver::Modal,
            h_max: 1e-3,
            tol,
            max_steps: 10_000,
            momentum: None,
        };
        let mut sim = Simulation::new(
            params.clone(),
            theta_reg,
            settings,
            &Start::at_rest(Vector6::zeros()),
        )?;
        sim.set_input_coords(input);
        let model = Model::new(params)?;
        let data = Data::new(&model);
        Ok(Self {
            model,
            data,
            theta_reg,
            input,
            sim: Box::new(sim),
            always_integrated,
            fallbacks: 0,
        })
    }

    /// How many predictions of [`Self::new`]'s one step were integrated
    /// with error control instead (its error estimate above [`TOL`]).
    pub fn fallbacks(&self) -> u64 {
        self.fallbacks
    }

    /// The state `h` (s) after `from` with the joint force `tau` (N m,
    /// conjugate to the `input` of [`Self::new`]) held and no disturbance;
    /// momentum is that of `from`. `t` is the time of `from` (the model is
    /// time-invariant; it only labels errors).
    pub fn predict(
        &mut self,
        t: f64,
        from: &Measured,
        tau: &Vector6<f64>,
        h: f64,
    ) -> Result<Measured, PredictError> {
        self.predict_with(t, from, tau, h, None)
    }

    /// [`Self::predict`], reusing `known` (the tracker's `M` and `C nu`,
    /// [`super::tracker::Tracker::terms`]) as the start's dynamics where
    /// they are of exactly the start's configuration and velocity: the same
    /// result, one evaluation fewer.
    pub fn predict_with(
        &mut self,
        t: f64,
        from: &Measured,
        tau: &Vector6<f64>,
        h: f64,
        known: Option<TermsAt<'_>>,
    ) -> Result<Measured, PredictError> {
        if !self.always_integrated {
            if let Some(m) = self.one_step(t, from, tau, h, known) {
                return Ok(m);
            }
            self.fallbacks += 1;
        }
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
        let sim = &mut self.sim;
        sim.restart(&start).map_err(PredictError::Start)?;
        sim.step(t, h, tau, &Vector6::zeros(), &Disturbance::NONE)
            .map_err(PredictError::Step)?;
        let (q, qd) = sim.paper_state();
        let base = BaseState::of(sim);
        let (_, data) = sim.kinematics();
        let ee = &data.frames[3];
        Ok(Measured {
            q,
            qd,
            base,
            ee: Pose::new(ee.p, quat_from_rotation_matrix(&ee.r)),
        })
    }

    /// The one step (module doc); `None` where it is not good enough (its
    /// error estimate above [`TOL`], a step longer than the plant's largest,
    /// or no result) and the error-controlled integrator decides.
    fn one_step(
        &mut self,
        t: f64,
        from: &Measured,
        tau: &Vector6<f64>,
        h: f64,
        known: Option<TermsAt<'_>>,
    ) -> Option<Measured> {
        if !(h > 0.0 && h <= self.sim.settings().h_max) {
            return None;
        }
        let phi_last = [from.q[0], from.q[2], from.q[4]];
        let x = bending_from_paper(&from.q);
        let mut nu = Vector12::zeros();
        nu.fixed_rows_mut::<3>(0).copy_from(&from.base.v);
        nu.fixed_rows_mut::<3>(3).copy_from(&from.base.w);
        nu.fixed_rows_mut::<6>(6)
            .copy_from(&bending_rates_from_paper(&from.q, &from.qd));
        // the start as the tracker evaluates a measured state, its terms
        // taken from the tracker where they are of this very start
        let cfg = Configuration::new(from.base.r, from.base.q, x);
        let (mass, bias) = match known.filter(|k| same_bits(k, &cfg, &nu)) {
            Some(k) => (*k.mass, *k.bias),
            None => {
                let (m, b) = dynamics_terms(&self.model, &mut self.data, &cfg, &nu);
                (*m, *b)
            }
        };
        let start = StepStart {
            cfg,
            nu,
            mass,
            bias,
        };
        let (theta_reg, coords) = (self.theta_reg, self.input);
        let mut input = |_: f64, cfg: &Configuration| {
            joint_input(&cfg.x, tau, coords, &Vector6::zeros(), &phi_last, theta_reg)
        };
        let y = one_step(&self.model, &mut self.data, t, &start, h, &mut input)?;
        let x_max = (0..SEGMENTS)
            .map(|i| Vector2::new(y.0[7 + 2 * i], y.0[8 + 2 * i]).norm())
            .fold(0.0, f64::max);
        let nu_max = y.nu().amax();
        if !(x_max < DIVERGED && nu_max < DIVERGED) {
            return None;
        }
        let cfg = y.configuration();
        let nu = y.nu();
        let (q, qd) = paper_from_bending(&cfg.x, &nu.fixed_rows::<6>(6).into_owned(), &phi_last);
        // the end effector's pose: the segment ends alone
        let ee = &end_effector_frame(&self.model, &cfg);
        Some(Measured {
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

/// The start of a step: configuration, velocity, `M` and `C nu` there.
struct StepStart {
    cfg: Configuration,
    nu: Vector12,
    mass: Matrix12,
    bias: Vector12,
}

/// `dy/dt` of the packed state (crate::model::ode) at `(cfg, nu)` with the
/// generalized acceleration `nud`.
fn state_rate(cfg: &Configuration, nu: &Vector12, nud: &Vector12) -> StateVec {
    let mut yd = StateVec::zeros();
    let w0: Vector3<f64> = nu.fixed_rows::<3>(3).into_owned();
    yd.fixed_rows_mut::<3>(0).copy_from(&nu.fixed_rows::<3>(0));
    let (qw, qv) = (cfg.q0.w, cfg.q0.imag());
    yd[3] = -0.5 * w0.dot(&qv);
    yd.fixed_rows_mut::<3>(4)
        .copy_from(&((w0 * qw + w0.cross(&qv)) * 0.5));
    yd.fixed_rows_mut::<6>(7).copy_from(&nu.fixed_rows::<6>(6));
    yd.fixed_rows_mut::<12>(13).copy_from(nud);
    yd
}

/// One step of `h` from `start` at `t` under `input` (module doc): the
/// start's acceleration and modes, one [`modal::step_linear`] at the
/// plant's tolerance with the momentum held at the start's; `None` if it fails, does not converge or its error estimate
/// exceeds [`TOL`].
fn one_step(
    model: &Model,
    data: &mut Data,
    t: f64,
    start: &StepStart,
    h: f64,
    input: &mut dyn JointInput,
) -> Option<State> {
    let StepStart {
        cfg,
        nu,
        mass,
        bias,
    } = start;
    let (tau, delta) = input.at(t, cfg);
    let nud = acceleration(model, mass, bias, cfg, &tau, &delta).ok()?;
    let start = modal::Start {
        t,
        y: State::new(cfg, nu),
        f: state_rate(cfg, nu, &nud),
        slow: SlowTerms::new(mass, bias)?,
    };
    let held = momentum(mass, &cfg.r0, nu);
    let modes = modal::modes_factored(model, &start.slow.chol, t, cfg, input).ok()?;
    let mut ws = Workspace::new(data);
    let (y, err) =
        modal::step_linear(model, &mut ws, &start, &modes, h, TOL, &held, input).ok()??;
    if err > 1.0 {
        return None;
    }
    y.is_finite().then_some(y)
}

/// Whether `known` is of the configuration `cfg` and velocity `nu` bit for bit.
fn same_bits(known: &TermsAt<'_>, cfg: &Configuration, nu: &Vector12) -> bool {
    let (a, b) = (known.cfg.q0.quaternion(), cfg.q0.quaternion());
    let bits = |v: &[f64], w: &[f64]| v.iter().zip(w).all(|(x, y)| x.to_bits() == y.to_bits());
    bits(known.cfg.r0.as_slice(), cfg.r0.as_slice())
        && bits(a.coords.as_slice(), b.coords.as_slice())
        && bits(known.cfg.x.as_slice(), cfg.x.as_slice())
        && bits(known.nu.as_slice(), nu.as_slice())
}
