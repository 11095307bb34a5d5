//! `ContinuumSpaceRobot`: the plant FMU (docs/interface.md, plant table). Glue
//! between the FMI layer and the robot model: reads parameters and inputs from
//! its value store, starts and steps the model's
//! [`crate::model::simulation::Simulation`] over each
//! communication step, writes the outputs and words the messages. No physics
//! and no FMI rules live here.

use super::contract::{self, GROUPS};
use super::plant_vrs::declare_plant_variables;
pub use super::plant_vrs::{blocks, PlantVrs};
use super::robot_params;
use super::vars::{
    discrete_accessors, enumeration, fmu_table, read_values, state_error, take_initial_outputs,
    write_values, Ranges, Table, Values,
};
use crate::fmi::fields::{FieldWriter, Fields};
use crate::fmi::{FmuModel, ModelError, ModelLog, ModelResult};
use crate::fmtnum::{Num, Nums};
use crate::model::coords::{bending_from_paper, Coords};
use crate::model::integrate::{IntegrationError, Settings, Solver, State, Stats};
use crate::model::momentum::{center_of_mass, momentum};
use crate::model::simulation::{
    AccelerationError, BaseVelocity, Disturbance, Simulation, Start, StartError, StepError,
};
use crate::model::{kinetic_energy, potential_energy, so3, Params};
use model_description::{Causality, EnumerationType, ModelDescription};
use nalgebra::Vector6;

pub const MODEL_IDENTIFIER: &str = "ContinuumSpaceRobot";

/// Version of the plant's FMU-state fields (raise it when a field changes meaning).
/// 2: the run's integrator statistics (`stats.*`).
/// 3: the values by variable name (`var.*`, no `values`).
const STATE_VERSION: u32 = 3;

fn build() -> (ModelDescription, PlantVrs, Ranges) {
    let mut t = Table::default();
    let vrs = declare_plant_variables(&mut t);
    let (inputs, qdd) = ([vrs.tau.vrs(), vrs.d.vrs()].concat(), vrs.qdd);
    let initial = initial_dependencies(&t, &vrs);
    let model_structure = t.model_structure(
        |vr| {
            if qdd.contains(vr) {
                inputs.clone()
            } else {
                vec![]
            }
        },
        initial,
    );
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
    (md.with_guid(), vrs, ranges)
}

/// What each output's initial value (after `fmi2ExitInitializationMode`, and
/// read in Initialization Mode) depends on: the start state and the robot
/// parameters the quantity is computed from; only `qdd` also on the inputs
/// `tau` and `d` (so a master that connects the controller's `tau` to the
/// plant sees no algebraic loop at initialization). The integrator settings
/// (`solver`, `h_max`, `tol`) and the disturbance (`dist.*`) enter no initial
/// output, except `solver` the integrator class.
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
    let com = cat(&[&pose, &inertia]);
    let energy = cat(&[&q_start, &stiffness, &of(&["seg.l"])]);
    let qd = cat(&[&q_start, &qd_start]);
    let rot = euler_start.clone();
    let solver = vec![v.solver];
    let (v, groups) = (*v, [geometry, inertia, stiffness, theta_reg]);
    move |vr: u32| -> Vec<u32> {
        if v.q.contains(vr) {
            q_start.clone()
        } else if v.qd.contains(vr) {
            qd.clone()
        } else if v.qdd.contains(vr) {
            accel.clone()
        } else if v.base_r.contains(vr) {
            r_start.clone()
        } else if v.base_quat.contains(vr) || v.base_euler.contains(vr) {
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
            // base.v, base.w, ee.v, ee.w, P, L, K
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

/// The joint torque (paper coordinates, N m) that holds the arm at rest at
/// `q`: `K theta_i` on each theta joint, nothing on the phi joints.
pub fn holding_torque(params: &Params, q: &Vector6<f64>) -> [f64; 6] {
    let k = params.stiffness();
    let mut tau = [0.0; 6];
    for i in 0..3 {
        tau[2 * i + 1] = k * q[2 * i + 1];
    }
    tau
}

/// [`holding_torque`] in the coordinates `input` of the joint force: in
/// bending coordinates the spring force `K x(q)`, every entry.
pub fn holding_force(params: &Params, q: &Vector6<f64>, input: Coords) -> [f64; 6] {
    match input {
        Coords::Paper => holding_torque(params, q),
        Coords::Bending => {
            let f = bending_from_paper(q) * params.stiffness();
            [f[0], f[1], f[2], f[3], f[4], f[5]]
        }
    }
}

fmu_table!(PlantVrs, build);

/// The Enumeration type of `solver`.
pub(super) fn solver_type() -> EnumerationType {
    enumeration(
        "Solver",
        "Integrator of the plant",
        &[
            ("euler", 1, "explicit Euler (the paper's ode1)"),
            ("rk4", 2, "classic Runge-Kutta 4"),
            ("dormand_prince", 3, "adaptive Dormand-Prince 5(4)"),
            ("modal", 4, "modal collocation with error control"),
        ],
    )
}

/// Builds a plant instance with every variable at its start value.
pub fn instantiate() -> Box<dyn FmuModel> {
    Box::new(Plant::new())
}

/// The plant model code.
#[derive(Clone)]
pub struct Plant {
    vals: Values,
    /// What exists after `fmi2ExitInitializationMode`.
    run: Option<Box<Simulation>>,
    tolerance: Option<f64>,
    t_start: f64,
    /// `qdd` must be recomputed (an input changed).
    qdd_dirty: bool,
    /// The integrator's work since `fmi2ExitInitializationMode`.
    stats: RunStats,
}

/// The integrator's work summed over the communication steps since
/// `fmi2ExitInitializationMode`: the summary logged at `fmi2Terminate`
/// (category `logEvents`, where the per-step lines of `logIntegrator` would
/// be too many). Part of the FMU state, so a restored state reports the run
/// up to where it was saved.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct RunStats {
    /// Communication steps done.
    comm_steps: u64,
    /// Internal steps accepted and rejected, and evaluations of the dynamics.
    steps: u64,
    rejected: u64,
    evaluations: u64,
    /// The most internal steps (accepted and rejected) of one communication
    /// step, and the time that step started from.
    busiest: u64,
    busiest_t: f64,
    /// End of the last communication step.
    t_end: f64,
}

impl RunStats {
    /// Counts the communication step from `t` over `h` that took `s`.
    fn add(&mut self, t: f64, h: f64, s: &Stats) {
        self.comm_steps += 1;
        self.steps += s.steps;
        self.rejected += s.rejected;
        self.evaluations += s.evaluations;
        let tried = s.steps + s.rejected;
        if tried > self.busiest {
            self.busiest = tried;
            self.busiest_t = t;
        }
        self.t_end = t + h;
    }

    fn write(&self, w: &mut FieldWriter<'_>) {
        w.count("stats.comm_steps", self.comm_steps)
            .count("stats.steps", self.steps)
            .count("stats.rejected", self.rejected)
            .count("stats.evaluations", self.evaluations)
            .count("stats.busiest", self.busiest)
            .f64("stats.busiest_t", self.busiest_t)
            .f64("stats.t_end", self.t_end);
    }

    fn read(f: &Fields<'_>) -> ModelResult<Self> {
        Ok(Self {
            comm_steps: f.count("stats.comm_steps")?,
            steps: f.count("stats.steps")?,
            rejected: f.count("stats.rejected")?,
            evaluations: f.count("stats.evaluations")?,
            busiest: f.count("stats.busiest")?,
            busiest_t: f.f64("stats.busiest_t")?,
            t_end: f.f64("stats.t_end")?,
        })
    }

    /// The summary of the run that started at `t_start`.
    fn summary(&self, t_start: f64) -> String {
        if self.comm_steps == 0 {
            return format!(
                "no communication step since the initialization at t = {} s",
                Num(t_start)
            );
        }
        format!(
            "{} from t = {} s to {} s: {} ({:.2} per communication step), \
             {} rejected, {} evaluations of the dynamics; the most in one communication step: {}, \
             rejected ones included, in the one from t = {} s",
            Count(self.comm_steps, "communication step"),
            Num(t_start),
            Num(self.t_end),
            Count(self.steps, "internal step"),
            self.steps as f64 / self.comm_steps as f64,
            self.rejected,
            self.evaluations,
            Count(self.busiest, "internal step"),
            Num(self.busiest_t)
        )
    }
}

impl Plant {
    pub fn new() -> Self {
        Self {
            vals: Values::start(&description().variables),
            run: None,
            tolerance: None,
            t_start: 0.0,
            qdd_dirty: false,
            stats: RunStats::default(),
        }
    }

    fn initialize(&mut self) -> ModelResult<Simulation> {
        let v = vrs();
        let vals = &self.vals;
        let (params, theta_reg) = robot_params::params(vals, &v.robot)?;
        let solver = match vals.get(v.solver) as i32 {
            1 => Solver::Euler,
            2 => Solver::Rk4,
            3 => Solver::Adaptive,
            4 => Solver::Modal,
            s => {
                return Err(ModelError::error(format!(
                    "parameter solver = {s} must be 1 (Euler), 2 (RK4), 3 (adaptive) or 4 (modal)"
                )))
            }
        };
        // single values are within their declared ranges (checked at fmi2Set*)
        let h_max = vals.get(v.h_max);
        let tol_param = vals.get(v.tol);
        let tol = self
            .tolerance
            .filter(|t| *t > 0.0 && *t < 1.0)
            .unwrap_or(tol_param);
        let start = Start {
            q: v.q_start.get(vals),
            qd: v.qd_start.get(vals),
            r0: v.base_r_start.get(vals),
            q0: so3::quat_from_euler321(&v.base_euler_start.get(vals)),
            base_velocity: if vals.get(v.zero_momentum) != 0.0 {
                BaseVelocity::ZeroMomentum
            } else {
                BaseVelocity::Given {
                    v: v.base_v_start.get(vals),
                    w: v.base_w_start.get(vals),
                }
            },
        };
        let settings = Settings {
            solver,
            h_max,
            tol,
            max_steps: 1_000_000,
            momentum: None,
        };
        let input = robot_params::coords(vals, v.tau_coords, "tau.coords")?;
        match Simulation::new(params, theta_reg, settings, &start).map(|mut sim| {
            sim.set_input_coords(input);
            sim
        }) {
            Err(StartError::NegativeBendingAngle { index, value }) => {
                Err(ModelError::error(format!(
                    "parameter q_start[{}] = {} is a bending angle theta and must be >= 0",
                    index + 1,
                    Num(value)
                )))
            }
            r => Ok(r?),
        }
    }

    /// Writes every output from the running state and the current inputs.
    fn write_outputs(&mut self) -> ModelResult {
        let v = *vrs();
        let Some(run) = self.run.as_deref_mut() else {
            return Ok(());
        };
        let cfg = run.configuration();
        let nu = run.nu();
        let (q, qd) = run.paper_state();
        let (model, data) = run.evaluate();
        let vals = &mut self.vals;
        v.q.set(vals, q.as_slice());
        v.qd.set(vals, qd.as_slice());
        v.base_r.set(vals, cfg.r0.as_slice());
        v.base_quat.set(vals, &so3::quat_wxyz_positive(&cfg.q0));
        v.base_euler
            .set(vals, so3::euler321_from_matrix(&data.r0).as_slice());
        v.base_v
            .set(vals, nu.fixed_rows::<3>(0).into_owned().as_slice());
        v.base_w
            .set(vals, nu.fixed_rows::<3>(3).into_owned().as_slice());
        let ee = data.frames[3];
        v.ee_r.set(vals, ee.p.as_slice());
        v.ee_quat.set(
            vals,
            &so3::quat_wxyz_positive(&so3::quat_from_rotation_matrix(&ee.r)),
        );
        v.ee_v.set(vals, ee.v.as_slice());
        v.ee_w.set(vals, ee.w.as_slice());
        let (p, l) = momentum(&data.mass, &cfg.r0, &nu);
        v.p.set(vals, p.as_slice());
        v.l.set(vals, l.as_slice());
        v.com.set(vals, center_of_mass(model, data).as_slice());
        vals.set(v.k, kinetic_energy(&data.mass, &nu));
        vals.set(v.u, potential_energy(model, &cfg));
        // qdd is computed when it is read (it depends on the inputs too)
        self.qdd_dirty = true;
        Ok(())
    }

    /// Recomputes `qdd` (depends on the inputs `tau`, `d`).
    fn update_qdd(&mut self) -> ModelResult {
        if !self.qdd_dirty {
            return Ok(());
        }
        let v = *vrs();
        let Some(run) = self.run.as_deref_mut() else {
            return Ok(());
        };
        let tau_q = v.tau.get(&self.vals);
        let dq = v.d.get(&self.vals);
        let qdd = run.paper_acceleration(&tau_q, &dq).map_err(|e| {
            let (tau, d) = (Nums(tau_q.as_slice()), Nums(dq.as_slice()));
            ModelError::error(match e {
                AccelerationError::Dynamics(e) => format!(
                    "qdd is not finite for the current inputs tau = {tau}, d = {d} ({e}); check the inputs tau and d"
                ),
                AccelerationError::NonFinite => format!(
                    "qdd is not finite for the current inputs tau = {tau}, d = {d}; check the inputs tau and d"
                ),
            })
        })?;
        v.qdd.set(&mut self.vals, qdd.as_slice());
        self.qdd_dirty = false;
        Ok(())
    }
}

impl Plant {
    /// Writes the parameter contract's outputs from the parameters.
    fn write_contract(&mut self) {
        let v = vrs();
        let fp = contract::fingerprints(description(), &self.vals);
        for (vr, f) in v.contract.iter().zip(fp) {
            self.vals.set(*vr, f64::from(f));
        }
        let class = contract::integrator_class(self.vals.get(v.solver) as i32);
        self.vals.set(v.integrator, f64::from(class));
    }

    /// In initialization mode the outputs are those of the initial state the
    /// current parameters and inputs give (FMI 2.0: initial unknowns can be
    /// read before `fmi2ExitInitializationMode`); computed on a copy. If the
    /// parameters do not yet describe a valid robot, the outputs keep their
    /// values and the read is a warning.
    fn initial_outputs(&mut self) -> ModelResult {
        let mut next = self.clone();
        let computed = next.initialize().and_then(|run| {
            next.run = Some(Box::new(run));
            next.write_outputs()?;
            next.write_contract();
            next.update_qdd()
        });
        take_initial_outputs(description(), &mut self.vals, &next.vals, computed)
    }
}

impl Default for Plant {
    fn default() -> Self {
        Self::new()
    }
}

// ----- message texts ---------------------------------------------------------

/// The integrator as messages name it: method, its `solver` value, `h_max`
/// (and `tol` for the adaptive method).
struct SolverText<'a>(&'a Settings);

impl std::fmt::Display for SolverText<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = self.0;
        let h_max = Num(s.h_max);
        match s.solver {
            Solver::Euler => write!(f, "explicit Euler (solver = 1) at h_max = {h_max} s"),
            Solver::Rk4 => write!(f, "RK4 (solver = 2) at h_max = {h_max} s"),
            Solver::Adaptive => write!(
                f,
                "the adaptive Dormand-Prince 5(4) solver (solver = 3) with h_max = {h_max} s, tol = {}",
                Num(s.tol)
            ),
            Solver::Modal => write!(
                f,
                "modal collocation (solver = 4) with h_max = {h_max} s, tol = {}",
                Num(s.tol)
            ),
        }
    }
}

/// `n` and `what`, plural unless `n` is 1.
struct Count(u64, &'static str);

impl std::fmt::Display for Count {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = if self.0 == 1 { "" } else { "s" };
        write!(f, "{} {}{s}", self.0, self.1)
    }
}

/// What to try when the state runs away.
const DIVERGED_HINT: &str =
    "try a smaller h_max, or the adaptive solver (solver = 3), and check the inputs tau and d";

/// The message of a failed [`integrate`] over the communication step (the
/// FMI layer puts the step's `t` and `h` before it): what happened, when,
/// with which solver, and what to try.
fn integration_failure(e: &IntegrationError, settings: &Settings) -> String {
    let solver = SolverText(settings);
    match *e {
        IntegrationError::NonFinite { t } => format!(
            "the state became NaN or infinite (diverged) at t = {} s with {solver}; {DIVERGED_HINT}",
            Num(t)
        ),
        IntegrationError::Dynamics { t, error } => format!(
            "{error} at t = {} s with {solver}, the state has probably diverged; {DIVERGED_HINT}",
            Num(t)
        ),
        IntegrationError::StepSizeCollapse { t, h } => format!(
            "the internal step size collapsed to {} s at t = {} s with {solver}: the motion is too fast for this tolerance or diverged; try a larger tol or a shorter communication step, and check the inputs tau and d",
            Num(h),
            Num(t)
        ),
        IntegrationError::TooManySteps { needed, max_steps } => format!(
            "the communication step needs {} internal steps with {solver}, more than the internal step limit of {max_steps}; use a shorter communication step or a larger h_max",
            Num(needed)
        ),
        IntegrationError::BadStep { h } => format!(
            "the step size {} s is not positive and finite ({solver}); use a positive, finite communication step and h_max",
            Num(h)
        ),
    }
}

/// The message of a failed step from `t` (the FMI layer puts the step's `t`
/// and `h` before it).
fn step_failure(e: &StepError, settings: &Settings, t: f64) -> String {
    match *e {
        StepError::Integration(ref e) => integration_failure(e, settings),
        StepError::Diverged { x_max, nu_max } => format!(
            "the state diverged (largest bending angle {} rad, largest generalized speed {}) with {}; the values stay those at t = {} s; {DIVERGED_HINT}",
            Num(x_max),
            Num(nu_max),
            SolverText(settings),
            Num(t)
        ),
    }
}

impl FmuModel for Plant {
    fn description(&self) -> &'static ModelDescription {
        description()
    }

    fn reset(&mut self) {
        *self = Plant::new();
    }

    fn get_real(&mut self, vr: u32) -> f64 {
        if vrs().qdd.contains(vr) && self.qdd_dirty {
            // An error here leaves the previous qdd; the step reports the failure.
            let _ = self.update_qdd();
        }
        self.vals.get(vr)
    }

    fn update_outputs(&mut self, _vr: &[u32], _log: &mut dyn ModelLog) -> ModelResult {
        if self.run.is_none() {
            return self.initial_outputs();
        }
        self.update_qdd()
    }

    discrete_accessors!();

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult {
        self.vals.set_checked(ranges(), vr, value)?;
        if is_input(vr) {
            self.qdd_dirty = true;
        }
        Ok(())
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) {
        self.tolerance = tolerance;
        self.t_start = start_time;
    }

    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> ModelResult {
        // Built on a copy: a failure leaves every value as it was.
        let mut next = self.clone();
        let run = next.initialize()?;
        let settings = *run.settings();
        let bodies = run.model().bodies.len() + 1;
        next.run = Some(Box::new(run));
        next.stats = RunStats::default();
        next.write_outputs()?;
        next.write_contract();
        next.update_qdd()
            .map_err(|e| ModelError::error(e.message))?;
        if let Some(var) = description()
            .variables
            .iter()
            .find(|var| !next.vals.get(var.value_reference).is_finite())
        {
            return Err(ModelError::error(format!(
                "the initial state gives a non-finite {} (check q_start, qd_start, base.*_start)",
                var.name
            )));
        }
        *self = next;
        log.event(&format!("{bodies} bodies, {}", SolverText(&settings)));
        let v = vrs();
        let tau: [f64; 6] = v.tau.get(&self.vals).into();
        let run = self.run.as_deref().expect("set above");
        let hold = holding_force(
            &run.model().params,
            &v.q_start.get(&self.vals),
            run.input_coords(),
        );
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
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn ModelLog) -> ModelResult {
        let v = *vrs();
        let tau_q = v.tau.get(&self.vals);
        let d_q = v.d.get(&self.vals);
        let amp = self.vals.get(v.dist_amp);
        let seed = self.vals.get(v.dist_seed) as i32;
        let t_start = self.t_start;
        let Some(run) = self.run.as_deref_mut() else {
            return Err(ModelError::error("the model is not initialized"));
        };
        let dist = Disturbance { amp, seed, t_start };
        let stats = run
            .step(t, h, &tau_q, &d_q, &dist)
            .map_err(|e| ModelError::discard(step_failure(&e, run.settings(), t)))?;
        self.stats.add(t, h, &stats);
        if matches!(run.settings().solver, Solver::Adaptive | Solver::Modal) {
            log.integrator(&format!(
                "at t = {}, h = {}: {} steps, {} rejected",
                Num(t),
                Num(h),
                stats.steps,
                stats.rejected
            ));
        }
        self.write_outputs()
    }

    fn terminate(&mut self, log: &mut dyn ModelLog) {
        if self.run.is_some() {
            log.event(&self.stats.summary(self.t_start));
        }
    }

    fn clone_model(&self) -> Box<dyn FmuModel> {
        Box::new(self.clone())
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        let mut w = FieldWriter::new(out, STATE_VERSION);
        write_values(&mut w, description(), &self.vals);
        w.f64("t_start", self.t_start)
            .bool("qdd_dirty", self.qdd_dirty);
        // NaN: no tolerance from fmi2SetupExperiment
        w.f64("tolerance", self.tolerance.unwrap_or(f64::NAN));
        if let Some(run) = &self.run {
            w.f64s("run.y", run.state().0.as_slice())
                .f64s("run.phi_last", &run.phi_last())
                .f64("run.h_adapt", run.h_adapt());
            self.stats.write(&mut w);
        }
    }

    fn deserialize(&mut self, buf: &[u8]) -> ModelResult {
        let f = Fields::parse(buf, "plant", STATE_VERSION).map_err(|e| state_error(e, "plant"))?;
        let vals = read_values(&f, description())?;
        let mut next = Plant {
            vals,
            run: None,
            tolerance: None,
            t_start: f.f64("t_start")?,
            qdd_dirty: f.bool("qdd_dirty")?,
            stats: RunStats::default(),
        };
        let tolerance = f.f64("tolerance")?;
        next.tolerance = if tolerance.is_nan() {
            None
        } else {
            Some(tolerance)
        };
        // a state whose parameters no fmi2Set* would have accepted
        ranges().check_all(&next.vals)?;
        if f.has("run.y") {
            let mut run = next.initialize()?;
            let y = State(nalgebra::SVector::<f64, 25>::from(f.array::<25>("run.y")?));
            let phi_last = f.array::<3>("run.phi_last")?;
            let h_adapt = f.f64("run.h_adapt")?;
            run.restore(y, phi_last, h_adapt);
            next.run = Some(Box::new(run));
            next.stats = RunStats::read(&f)?;
        }
        *self = next;
        Ok(())
    }
}
