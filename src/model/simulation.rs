//! The robot as something to step: the one entry point that starts the
//! free-floating robot from a description in the paper's coordinates and
//! advances it over held-input steps, with the joint inputs mapped to the
//! bending coordinates the model is integrated in ([`joint_input`]).
//!
//! Over a step `[t, t + h]` the joint force `tau_q` (N m, conjugate to the
//! paper's `q = [phi1, theta1, ..., theta3]`, or to the bending coordinates
//! `x` after [`Simulation::set_input_coords`]) is held, and the joint
//! acceleration disturbance `d(s) = d_q + D(s)` (rad/s^2 in `q`; `D` the
//! paper's eq. 71, [`Disturbance`]) enters as the internal joint force
//! `A(q) d`; both are mapped at every integrator stage at the stage's
//! configuration. The model then obeys (docs/model.md section 3)
//! `M nu_dot + C nu + [0; K x] = [0; tau_x] + [0; A delta]`, integrated by
//! [`integrate`] with the [`Settings`] given at the start.
//!
//! Between steps it keeps what makes the paper-coordinate view continuous:
//! the `phi` of the last step's end (unwrapping reference, and the bending
//! plane of a straight segment), and the error-controlled methods' step-size
//! proposal. Nothing here allocates after [`Simulation::new`].

use super::coords::{
    bending_from_paper, bending_rates_from_paper, joint_input, paper_accel_from_bending,
    paper_from_bending, Coords,
};
use super::disturbance::disturbance;
use super::dynamics::{
    acceleration, assemble_momentum_matrix, dynamics_terms, kinetic_energy, potential_energy,
    DynamicsError,
};
use super::host::{self, HostError, HostVec};
use super::integrate::{integrate, IntegrationError, Settings, State, Stats, Workspace};
use super::kinematics::{forward_kinematics, Configuration};
use super::momentum::{base_velocity_for_momentum, center_of_mass, momentum};
use super::params::{ParamError, Params, SEGMENTS};
use super::robot::{Data, Matrix6, Model, Vector12};
use super::so3;
use nalgebra::{UnitQuaternion, Vector2, Vector3, Vector6};
use std::fmt;

/// Largest bending angle `|(a_i, b_i)|` (rad) or generalized speed `|nu_k|`
/// (m/s, rad/s) accepted as a physical result of a step.
pub const DIVERGED: f64 = 1e6;

/// The base velocity of the start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BaseVelocity {
    /// The one that makes the total momentum zero for the start's joint rates:
    /// `V0 = -H0^-1 Hm xdot` (eq. 32).
    ZeroMomentum,
    /// Given: linear velocity of the base centre of mass `v` (m/s) and angular
    /// velocity `w` (rad/s), both inertial.
    Given { v: Vector3<f64>, w: Vector3<f64> },
}

/// Where the robot starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    /// Joint angles in the paper's coordinates (rad), every `theta_i >= 0`.
    pub q: Vector6<f64>,
    /// Joint rates in the paper's coordinates (rad/s).
    pub qd: Vector6<f64>,
    /// Base centre of mass, inertial (m).
    pub r0: Vector3<f64>,
    /// Base attitude, body to inertial.
    pub q0: UnitQuaternion<f64>,
    pub base_velocity: BaseVelocity,
}

impl Start {
    /// At rest with zero momentum at joint angles `q`, the base at the origin
    /// with the identity attitude.
    pub fn at_rest(q: Vector6<f64>) -> Self {
        Self {
            q,
            qd: Vector6::zeros(),
            r0: Vector3::zeros(),
            q0: UnitQuaternion::identity(),
            base_velocity: BaseVelocity::ZeroMomentum,
        }
    }
}

/// Why a start description gives no robot.
#[derive(Clone, Debug, PartialEq)]
pub enum StartError {
    /// `q[index]` (0-based) is a bending angle `theta` and is negative.
    NegativeBendingAngle { index: usize, value: f64 },
    /// The parameters describe no robot.
    Params(ParamError),
    /// The base block `H0` of the mass matrix is not positive definite, so no
    /// base velocity gives zero momentum.
    SingularBaseInertia,
}

impl fmt::Display for StartError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NegativeBendingAngle { index, value } => write!(
                f,
                "start joint angle q[{index}] = {value} is a bending angle theta and must be >= 0"
            ),
            Self::Params(e) => e.fmt(f),
            Self::SingularBaseInertia => f.write_str("the base momentum matrix H0 is singular"),
        }
    }
}

impl std::error::Error for StartError {}

impl From<ParamError> for StartError {
    fn from(e: ParamError) -> Self {
        Self::Params(e)
    }
}

/// Why a step produced no result (the simulation is left as it was).
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The integrator failed.
    Integration(IntegrationError),
    /// The step ended beyond [`DIVERGED`]: the largest bending angle (rad) and
    /// the largest generalized speed of its end.
    Diverged { x_max: f64, nu_max: f64 },
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Integration(e) => e.fmt(f),
            Self::Diverged { x_max, nu_max } => write!(
                f,
                "the state diverged (largest bending angle {x_max} rad, largest generalized speed {nu_max})"
            ),
        }
    }
}

impl std::error::Error for StepError {}

/// Why the joint acceleration has no value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccelerationError {
    /// The forward dynamics failed.
    Dynamics(DynamicsError),
    /// The paper-coordinate acceleration is NaN or infinite.
    NonFinite,
}

impl fmt::Display for AccelerationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Dynamics(e) => e.fmt(f),
            Self::NonFinite => f.write_str("the joint acceleration is NaN or infinite"),
        }
    }
}

impl std::error::Error for AccelerationError {}

/// The paper's joint disturbance `D(t) = amp (sin t + r)` (eq. 71; rad/s^2 per
/// joint), sampled from `t_start` ([`super::disturbance`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disturbance {
    pub amp: f64,
    pub seed: i32,
    pub t_start: f64,
}

impl Disturbance {
    /// No disturbance.
    pub const NONE: Self = Self {
        amp: 0.0,
        seed: 1,
        t_start: 0.0,
    };

    /// `D(t)` (zero when `amp = 0`).
    pub fn at(&self, t: f64) -> Vector6<f64> {
        Vector6::from_column_slice(&disturbance(self.amp, self.seed, t, self.t_start))
    }
}

/// What can be measured of the robot at a state ([`Simulation::measure`]):
/// SI units, inertial frame unless said, quaternions `(w, x, y, z)` with
/// `w >= 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// Joint angles (rad) and rates (rad/s), paper coordinates ([`Simulation::paper_state`]).
    pub q: Vector6<f64>,
    pub qd: Vector6<f64>,
    /// Base centre of mass (m), attitude (body to inertial) as a quaternion
    /// and as 3-2-1 Euler angles (rad), velocity (m/s), angular velocity (rad/s).
    pub base_r: Vector3<f64>,
    pub base_quat: [f64; 4],
    pub base_euler: Vector3<f64>,
    pub base_v: Vector3<f64>,
    pub base_w: Vector3<f64>,
    /// End effector (tip of segment 3): position (m), attitude, velocity
    /// (m/s), angular velocity (rad/s).
    pub ee_r: Vector3<f64>,
    pub ee_quat: [f64; 4],
    pub ee_v: Vector3<f64>,
    pub ee_w: Vector3<f64>,
    /// Total linear momentum (kg m/s) and angular momentum about the origin (kg m^2/s).
    pub p: Vector3<f64>,
    pub l: Vector3<f64>,
    /// System centre of mass (m).
    pub com: Vector3<f64>,
    /// Kinetic and elastic potential energy (J).
    pub kinetic: f64,
    pub potential: f64,
}

/// What the workspace of a [`Simulation`] holds for its current state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Held {
    /// Nothing known (it was last used for another state).
    Nothing,
    /// The kinematics ([`forward_kinematics`]).
    Kinematics,
    /// The kinematics, `M` and `C nu` ([`dynamics_terms`]).
    Terms,
}

/// The robot being stepped: model, workspace, state, integrator settings,
/// `theta_reg` (the `phi` force regularization, [`super::coords`]), the
/// `phi` continuity and the adaptive step memory. The state and the
/// workspace are private, so the simulation knows what the workspace holds
/// for the state: each quantity is computed once per state, however many
/// outputs read it and whether or not the next step starts from it.
#[derive(Clone, Debug)]
pub struct Simulation {
    model: Model,
    data: Data,
    /// What `data` holds for `y`.
    held: Held,
    settings: Settings,
    theta_reg: f64,
    /// The coordinates the joint force input is conjugate to.
    input: Coords,
    y: State,
    /// `phi` at the end of the last step (or the start).
    phi_last: [f64; SEGMENTS],
    /// Error-controlled methods' step-size proposal (0: none yet).
    h_adapt: f64,
    /// The bending coordinates the elastic force `-K x` is taken at in the
    /// accelerations of [`Self::host_derivative`] and
    /// [`Self::paper_acceleration`] instead of the state's (`None`: the
    /// state's), [`Self::freeze_elastic_force`].
    elastic_at: Option<Vector6<f64>>,
}

impl Simulation {
    /// Validates `start` (every `theta_i >= 0`), builds the model from
    /// `params`, and sets the start state ([`Self::restart`]). The
    /// `momentum` of `settings` becomes the start's `(P, L about the
    /// origin)`, which no internal force changes.
    pub fn new(
        params: Params,
        theta_reg: f64,
        settings: Settings,
        start: &Start,
    ) -> Result<Self, StartError> {
        let q0 = start.q;
        for i in 0..SEGMENTS {
            let th = q0[2 * i + 1];
            if th < 0.0 {
                return Err(StartError::NegativeBendingAngle {
                    index: 2 * i + 1,
                    value: th,
                });
            }
        }
        let model = Model::new(params)?;
        let data = Data::new(&model);
        let mut sim = Self {
            model,
            data,
            held: Held::Nothing,
            settings,
            theta_reg,
            input: Coords::Paper,
            y: State(Default::default()),
            phi_last: [0.0; SEGMENTS],
            h_adapt: 0.0,
            elastic_at: None,
        };
        sim.restart(start)?;
        let (cfg, nu) = (sim.y.configuration(), sim.y.nu());
        sim.evaluate();
        sim.settings.momentum = Some(momentum(&sim.data.mass, &cfg.r0, &nu));
        Ok(sim)
    }

    /// [`Self::new`] with the joint force conjugate to `input` from the
    /// start ([`Self::set_input_coords`]).
    pub fn with_input(
        params: Params,
        theta_reg: f64,
        settings: Settings,
        start: &Start,
        input: Coords,
    ) -> Result<Self, StartError> {
        let mut sim = Self::new(params, theta_reg, settings, start)?;
        sim.set_input_coords(input);
        Ok(sim)
    }

    /// Moves to `start` on the same model and integrator settings:
    /// `x = theta (cos phi, sin phi)`, `xdot = (dx/dq) qd`, the base velocity
    /// as `start` says, `phi` continued from `start.q`, no step-size
    /// proposal. The modal method then projects each step onto the momentum
    /// that step starts with (a measured state carries its own). Unlike
    /// [`Self::new`], a negative `theta` is taken as the same shape with `phi`
    /// turned by `pi`.
    pub fn restart(&mut self, start: &Start) -> Result<(), StartError> {
        let q0 = start.q;
        let x = bending_from_paper(&q0);
        let xd = bending_rates_from_paper(&q0, &start.qd);
        let cfg = Configuration::new(start.r0, start.q0, x);
        let mut nu = Vector12::zeros();
        nu.fixed_rows_mut::<6>(6).copy_from(&xd);
        match start.base_velocity {
            BaseVelocity::ZeroMomentum => {
                let (mass, _) = dynamics_terms(&self.model, &mut self.data, &cfg, &nu);
                let v0 = base_velocity_for_momentum(
                    mass,
                    &cfg.r0,
                    &Vector3::zeros(),
                    &Vector3::zeros(),
                    &xd,
                )
                .ok_or(StartError::SingularBaseInertia)?;
                nu.fixed_rows_mut::<6>(0).copy_from(&v0);
            }
            BaseVelocity::Given { v, w } => {
                nu.fixed_rows_mut::<3>(0).copy_from(&v);
                nu.fixed_rows_mut::<3>(3).copy_from(&w);
            }
        }
        self.y = State::new(&cfg, &nu);
        self.held = Held::Nothing;
        self.phi_last = [q0[0], q0[2], q0[4]];
        self.h_adapt = 0.0;
        self.settings.momentum = None;
        Ok(())
    }

    /// Advances from `t` over `h` with `tau_q` (N m, conjugate to
    /// [`Self::input_coords`]) held and the disturbance `d_q + dist(s)`
    /// (rad/s^2, in the paper's coordinates); then checks
    /// the end against [`DIVERGED`] and continues `phi` from it. On error
    /// nothing changes.
    pub fn step(
        &mut self,
        t: f64,
        h: f64,
        tau_q: &Vector6<f64>,
        d_q: &Vector6<f64>,
        dist: &Disturbance,
    ) -> Result<Stats, StepError> {
        let (phi_last, theta_reg, coords) = (self.phi_last, self.theta_reg, self.input);
        let mut input = |ts: f64, cfg: &Configuration| {
            let d = d_q + dist.at(ts);
            joint_input(&cfg.x, tau_q, coords, &d, &phi_last, theta_reg)
        };
        let mut y = self.y;
        let mut h_adapt = self.h_adapt;
        // the terms the outputs of this state were computed from serve as
        // the first evaluation, and those of the last evaluation serve the
        // next outputs when it was at the end
        let mut ws = Workspace {
            data: &mut self.data,
            terms_at: (self.held == Held::Terms).then_some(self.y),
        };
        let result = integrate(
            &self.model,
            &mut ws,
            &mut y,
            t,
            h,
            &self.settings,
            &mut h_adapt,
            &mut input,
        );
        let terms_at = ws.terms_at;
        let held_for = |s: &State| match terms_at {
            Some(at) if at.same_point(s) => Held::Terms,
            _ => Held::Nothing,
        };
        self.held = held_for(&self.y);
        let stats = result.map_err(StepError::Integration)?;
        let x_max = (0..SEGMENTS)
            .map(|i| Vector2::new(y.0[7 + 2 * i], y.0[8 + 2 * i]).norm())
            .fold(0.0, f64::max);
        let nu_max = y.nu().amax();
        if !(x_max < DIVERGED && nu_max < DIVERGED) {
            return Err(StepError::Diverged { x_max, nu_max });
        }
        self.y = y;
        self.held = held_for(&y);
        self.h_adapt = h_adapt;
        let (q, _) = paper_from_bending(
            &y.configuration().x,
            &y.nu().fixed_rows::<6>(6).into_owned(),
            &self.phi_last,
        );
        self.phi_last = [q[0], q[2], q[4]];
        Ok(stats)
    }

    /// `(q, qdot)` in the paper's coordinates (rad, rad/s): `theta >= 0`,
    /// `phi` continued from the last step ([`paper_from_bending`]).
    pub fn paper_state(&self) -> (Vector6<f64>, Vector6<f64>) {
        let cfg = self.y.configuration();
        let xd = self.y.nu().fixed_rows::<6>(6).into_owned();
        paper_from_bending(&cfg.x, &xd, &self.phi_last)
    }

    /// `nu_dot` (base and bending accelerations) from the forward dynamics
    /// at the current state under the joint force `tau_q` and the
    /// disturbance `d_q` (rad/s^2, paper coordinates), mapped as in
    /// [`Self::step`], with the state's terms ([`Self::evaluate`]).
    fn generalized_acceleration(
        &mut self,
        tau_q: &Vector6<f64>,
        d_q: &Vector6<f64>,
    ) -> Result<Vector12, AccelerationError> {
        let cfg = self.y.configuration();
        let (mut tau, delta) = joint_input(
            &cfg.x,
            tau_q,
            self.input,
            d_q,
            &self.phi_last,
            self.theta_reg,
        );
        if let Some(x0) = self.elastic_at {
            // the dynamics subtract K x: what is left is K x0
            tau += (cfg.x - x0) * self.model.stiffness;
        }
        self.evaluate();
        let (model, data) = (&self.model, &self.data);
        acceleration(model, &data.mass, &data.bias, &cfg, &tau, &delta)
            .map_err(AccelerationError::Dynamics)
    }

    /// The joint acceleration `qddot` (rad/s^2, paper coordinates) the
    /// forward dynamics gives now under the joint force `tau_q` and the
    /// disturbance `d_q` (no [`Disturbance`]), mapped as in [`Self::step`].
    pub fn paper_acceleration(
        &mut self,
        tau_q: &Vector6<f64>,
        d_q: &Vector6<f64>,
    ) -> Result<Vector6<f64>, AccelerationError> {
        let (cfg, nu) = (self.y.configuration(), self.y.nu());
        let nud = self.generalized_acceleration(tau_q, d_q)?;
        let xd = nu.fixed_rows::<6>(6).into_owned();
        let xdd = nud.fixed_rows::<6>(6).into_owned();
        let (_, qd) = paper_from_bending(&cfg.x, &xd, &self.phi_last);
        let qdd = paper_accel_from_bending(&cfg.x, &xd, &xdd, &qd);
        if qdd.iter().any(|a| !a.is_finite()) {
            return Err(AccelerationError::NonFinite);
        }
        Ok(qdd)
    }

    /// The continuous state of a host's integrator ([`super::host`]) now.
    pub fn host_state(&self) -> HostVec {
        host::from_state(&self.y)
    }

    /// Moves to the host's state `z` ([`super::host`]): its configuration
    /// (the quaternion normalized) and bending rates, and the base velocity
    /// that the conserved momentum (that of the start, [`Settings::momentum`])
    /// gives for them (eq. 32). `phi` and the step-size proposal stay. On
    /// error nothing changes.
    pub fn set_host_state(&mut self, z: &HostVec) -> Result<(), HostError> {
        let cfg = host::configuration(z)?;
        let (p, l) = match self.settings.momentum {
            Some(m) => m,
            None => {
                let (cfg0, nu0) = (self.y.configuration(), self.y.nu());
                self.evaluate();
                momentum(&self.data.mass, &cfg0.r0, &nu0)
            }
        };
        let xd = z.fixed_rows::<6>(host::XD).into_owned();
        // the configuration pass is kept for the dynamics terms that follow
        let mass = assemble_momentum_matrix(&self.model, &mut self.data, &cfg);
        self.held = Held::Nothing;
        let v0 = base_velocity_for_momentum(mass, &cfg.r0, &p, &l, &xd)
            .filter(|v| v.iter().all(|c| c.is_finite()))
            .ok_or(HostError::SingularBaseInertia)?;
        let mut nu = Vector12::zeros();
        nu.fixed_rows_mut::<6>(0).copy_from(&v0);
        nu.fixed_rows_mut::<6>(6).copy_from(&xd);
        self.y = State::new(&cfg, &nu);
        self.settings.momentum = Some((p, l));
        Ok(())
    }

    /// `dz/dt` at time `t` of the host state `z` that [`Self::set_host_state`]
    /// moved to, under the joint force `tau_q` and the disturbance
    /// `d_q + dist(t)` (mapped as in [`Self::step`]): the bending
    /// acceleration from the forward dynamics ([`acceleration`] with the
    /// terms of the state, [`Self::evaluate`]), the base velocity of the
    /// state, and the rate of `z`'s quaternion as it is
    /// ([`host::quaternion_rate`]).
    pub fn host_derivative(
        &mut self,
        t: f64,
        z: &HostVec,
        tau_q: &Vector6<f64>,
        d_q: &Vector6<f64>,
        dist: &Disturbance,
    ) -> Result<HostVec, AccelerationError> {
        let nu = self.y.nu();
        let nud = self.generalized_acceleration(tau_q, &(d_q + dist.at(t)))?;
        let w0 = nu.fixed_rows::<3>(3).into_owned();
        let mut dz = HostVec::zeros();
        dz.fixed_rows_mut::<6>(host::X)
            .copy_from(&nu.fixed_rows::<6>(6));
        dz.fixed_rows_mut::<6>(host::XD)
            .copy_from(&nud.fixed_rows::<6>(6));
        dz.fixed_rows_mut::<3>(host::R0)
            .copy_from(&nu.fixed_rows::<3>(0));
        let rate = host::quaternion_rate(&host::quaternion(z), &w0);
        dz.fixed_rows_mut::<4>(host::QUAT).copy_from_slice(&rate);
        if dz.iter().any(|v| !v.is_finite()) {
            return Err(AccelerationError::NonFinite);
        }
        Ok(dz)
    }

    /// Takes the elastic force `-K x` of the accelerations
    /// ([`Self::host_derivative`], [`Self::paper_acceleration`]) at the
    /// bending coordinates `x0` whatever the state (`None`: at the state's,
    /// as always otherwise). With it, differences of the accelerations
    /// between nearby states leave out the stiff linear part, which
    /// [`Self::elastic_jacobian`] gives exactly.
    pub fn freeze_elastic_force(&mut self, x0: Option<Vector6<f64>>) {
        self.elastic_at = x0;
    }

    /// The stiff linear part of the Jacobian of the bending acceleration
    /// with respect to the bending coordinates at the current state,
    /// `d xdd/dx = -[M^-1]_xx K` (the joint block of `M^-1 [0; I] K`),
    /// the derivative of the elastic force alone (1/s^2).
    pub fn elastic_jacobian(&mut self) -> Result<Matrix6, AccelerationError> {
        let k = self.model.stiffness;
        let (_, data) = self.evaluate();
        let chol = nalgebra::Cholesky::new(data.mass)
            .ok_or(AccelerationError::Dynamics(DynamicsError::SingularMass))?;
        let mut out = Matrix6::zeros();
        for j in 0..6 {
            let mut e = Vector12::zeros();
            e[6 + j] = 1.0;
            let col = chol.solve(&e);
            out.set_column(j, &(-k * col.fixed_rows::<6>(6)));
        }
        Ok(out)
    }

    /// The paper-coordinate joint acceleration that the bending
    /// acceleration `xdd` gives at the current state (`qdd` of
    /// [`Self::paper_acceleration`] is this of the dynamics' `xdd`; it is
    /// affine in `xdd`).
    pub fn paper_acceleration_of(&self, xdd: &Vector6<f64>) -> Vector6<f64> {
        let (cfg, nu) = (self.y.configuration(), self.y.nu());
        let xd = nu.fixed_rows::<6>(6).into_owned();
        let (_, qd) = paper_from_bending(&cfg.x, &xd, &self.phi_last);
        paper_accel_from_bending(&cfg.x, &xd, xdd, &qd)
    }

    /// The angular frequencies (rad/s, ascending) of the bending modes that
    /// the modal integrator propagates from the current state under the
    /// joint force `tau_q` and the disturbance `d_q + dist(t)` held
    /// ([`super::modal::modes`], `sqrt(mu_j)` of `-A^-1 K_eff`; NaN for an
    /// unstable mode).
    pub fn bending_frequencies(
        &mut self,
        t: f64,
        tau_q: &Vector6<f64>,
        d_q: &Vector6<f64>,
        dist: &Disturbance,
    ) -> Result<Vector6<f64>, AccelerationError> {
        let (phi_last, theta_reg, coords) = (self.phi_last, self.theta_reg, self.input);
        let mut input = |ts: f64, cfg: &Configuration| {
            let d = d_q + dist.at(ts);
            joint_input(&cfg.x, tau_q, coords, &d, &phi_last, theta_reg)
        };
        let cfg = self.y.configuration();
        let (model, data) = self.evaluate();
        let modes = super::modal::modes(model, &data.mass, t, &cfg, &mut input)
            .map_err(|_| AccelerationError::Dynamics(DynamicsError::SingularMass))?;
        Ok(modes.frequencies())
    }

    /// The host accepted the current state: `phi` is continued from it (as
    /// at the end of a [`Self::step`]).
    pub fn accept_host_state(&mut self) {
        let (q, _) = self.paper_state();
        self.phi_last = [q[0], q[2], q[4]];
    }

    /// The frames at the current state ([`forward_kinematics`]: poses and
    /// velocities of the base and the segment ends), without the dynamics.
    pub fn kinematics(&mut self) -> (&Model, &Data) {
        if self.held == Held::Nothing {
            let (cfg, nu) = (self.y.configuration(), self.y.nu());
            forward_kinematics(&self.model, &mut self.data, &cfg, &nu);
            self.held = Held::Kinematics;
        }
        (&self.model, &self.data)
    }

    /// Kinematics, `M` and `C nu` at the current state ([`dynamics_terms`];
    /// `data.mass`, `data.bias`), for measurements such as frames, momentum
    /// and energy.
    pub fn evaluate(&mut self) -> (&Model, &Data) {
        if self.held != Held::Terms {
            let (cfg, nu) = (self.y.configuration(), self.y.nu());
            dynamics_terms(&self.model, &mut self.data, &cfg, &nu);
            self.held = Held::Terms;
        }
        (&self.model, &self.data)
    }

    /// What can be measured now ([`Measurement`]), from the kinematics and
    /// dynamics terms of the state ([`Self::evaluate`]).
    pub fn measure(&mut self) -> Measurement {
        let cfg = self.configuration();
        let nu = self.nu();
        let (q, qd) = self.paper_state();
        let (model, data) = self.evaluate();
        let ee = data.frames[3];
        let (p, l) = momentum(&data.mass, &cfg.r0, &nu);
        Measurement {
            q,
            qd,
            base_r: cfg.r0,
            base_quat: so3::quat_wxyz_positive(&cfg.q0),
            base_euler: so3::euler321_from_matrix(&data.r0),
            base_v: nu.fixed_rows::<3>(0).into_owned(),
            base_w: nu.fixed_rows::<3>(3).into_owned(),
            ee_r: ee.p,
            ee_quat: so3::quat_wxyz_positive(&so3::quat_from_rotation_matrix(&ee.r)),
            ee_v: ee.v,
            ee_w: ee.w,
            p,
            l,
            com: center_of_mass(model, data),
            kinetic: kinetic_energy(&data.mass, &nu),
            potential: potential_energy(model, &cfg),
        }
    }

    /// Base pose and bending coordinates now.
    pub fn configuration(&self) -> Configuration {
        self.y.configuration()
    }

    /// Generalized velocity `nu = [v0 (m/s), w0 (rad/s), xdot]` now.
    pub fn nu(&self) -> Vector12 {
        self.y.nu()
    }

    /// The packed state.
    pub fn state(&self) -> &State {
        &self.y
    }

    /// `phi` the paper coordinates are continued from.
    pub fn phi_last(&self) -> [f64; SEGMENTS] {
        self.phi_last
    }

    /// Step-size proposal of the error-controlled methods (0: none yet).
    pub fn h_adapt(&self) -> f64 {
        self.h_adapt
    }

    /// Puts back a state saved from [`Self::state`], [`Self::phi_last`] and
    /// [`Self::h_adapt`] of a simulation with the same model and settings,
    /// with its dynamics terms evaluated as a step leaves them at its end: a
    /// restored run then does the same work (and counts the same
    /// evaluations) as the one it was saved from.
    pub fn restore(&mut self, y: State, phi_last: [f64; SEGMENTS], h_adapt: f64) {
        self.y = y;
        self.held = Held::Nothing;
        self.phi_last = phi_last;
        self.h_adapt = h_adapt;
        self.evaluate();
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The integrator settings (with the conserved momentum of the start).
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    pub fn theta_reg(&self) -> f64 {
        self.theta_reg
    }

    /// The coordinates the joint force of [`Self::step`] and
    /// [`Self::paper_acceleration`] is conjugate to ([`Coords::Paper`] unless set).
    pub fn input_coords(&self) -> Coords {
        self.input
    }

    /// Takes the joint force as conjugate to `input` from now on:
    /// [`Coords::Paper`] (`q`, the `phi` force regularized by `theta_reg`) or
    /// [`Coords::Bending`] (`x`, applied as it is, also across the bending
    /// plane of a straight segment).
    pub fn set_input_coords(&mut self, input: Coords) {
        self.input = input
    }
}
