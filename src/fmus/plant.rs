//! `ContinuumSpaceRobot`: the plant FMU (docs/interface.md, plant table). Glue
//! between the FMI layer and the robot model: reads parameters and inputs from
//! its value store, starts and steps the model's
//! [`crate::model::simulation::Simulation`] over each
//! communication step, writes the outputs and words the messages. No physics
//! and no FMI rules live here; the variables are declared in
//! [`super::plant_vrs`].

use super::contract;
use super::plant_vrs::{self, build, Q_START};
pub use super::plant_vrs::{blocks, PlantVrs, DEFAULT_TOL};
use super::robot_params;
use super::vars::{discrete_accessors, fmu_table, take_initial_outputs, Ranges, Values};
use crate::fmi::{FmuModel, ModelError, ModelLog, ModelResult};
use crate::fmtnum::Num;
use crate::model::host::{self, HostVec, NZ};
use crate::model::integrate::{Settings, Solver};
use crate::model::run::{RunStats, StepFailure};
use crate::model::simulation::{BaseVelocity, Disturbance, Simulation, Start};
use crate::model::so3;
use model_description::{Causality, ModelDescription};

pub const MODEL_IDENTIFIER: &str = "ContinuumSpaceRobot";

fmu_table!(PlantVrs, build);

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
    /// The integrator's work since `fmi2ExitInitializationMode`, logged at
    /// `fmi2Terminate` (`logEvents`: per step, `logIntegrator`); in the FMU state.
    stats: RunStats,
    /// In Initialization Mode, the outcome of the last computation of the
    /// initial outputs, which are in `vals` (`None`: a value was set since,
    /// they must be computed again). Not part of the FMU state.
    initial: Option<ModelResult>,
    /// Model Exchange: the time of `fmi2SetTime`.
    time: f64,
    /// Model Exchange: the continuous states in `vals` were set by the host
    /// and the simulation has not moved to them yet ([`Plant::sync_host`]).
    host_pending: bool,
    /// Model Exchange: the outputs are not those of the current states.
    outputs_dirty: bool,
    /// `der(state.*)` must be recomputed (the time, a state or an input
    /// changed). Not part of the FMU state (a restored plant recomputes).
    derivatives_dirty: bool,
    /// A Model Exchange instance: the host integrates (`contract.integrator`
    /// says so). Kept by `fmi2Reset` and FMU states, which are the
    /// instance's.
    host_integrated: bool,
}

#[cfg(test)]
thread_local! {
    /// How many times this thread's plants computed the initial outputs.
    static INITIAL_BUILDS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

impl Plant {
    pub fn new() -> Self {
        Self::with_values(Values::start(&description().variables))
    }

    /// A plant before initialization with the values `vals`.
    fn with_values(vals: Values) -> Self {
        Self {
            vals,
            run: None,
            tolerance: None,
            t_start: 0.0,
            qdd_dirty: false,
            stats: RunStats::default(),
            initial: None,
            time: 0.0,
            host_pending: false,
            outputs_dirty: false,
            derivatives_dirty: true,
            host_integrated: false,
        }
    }

    /// The simulation the parameters, start values and settings describe.
    fn initialize(&self) -> ModelResult<Simulation> {
        let (v, vals) = (vrs(), &self.vals);
        let (params, theta_reg) = robot_params::params(vals, &v.robot)?;
        let s = vals.get(v.solver) as i32;
        let solver = plant_vrs::solver(s).ok_or_else(|| messages::unknown_solver(s))?;
        // single values are within their declared ranges (checked at fmi2Set*);
        // the master's tolerance wins when it is one
        let tol = self.tolerance.filter(|t| *t > 0.0 && *t < 1.0);
        let settings = Settings {
            solver,
            h_max: vals.get(v.h_max),
            tol: tol.unwrap_or(vals.get(v.tol)),
            max_steps: 1_000_000,
            momentum: None,
        };
        let base_velocity = if vals.get(v.zero_momentum) != 0.0 {
            BaseVelocity::ZeroMomentum
        } else {
            let (v, w) = (v.base_v_start.get(vals), v.base_w_start.get(vals));
            BaseVelocity::Given { v, w }
        };
        let start = Start {
            q: v.q_start.get(vals),
            qd: v.qd_start.get(vals),
            r0: v.base_r_start.get(vals),
            q0: so3::quat_from_euler321(&v.base_euler_start.get(vals)),
            base_velocity,
        };
        let input = robot_params::coords(vals, v.tau_coords, "tau.coords")?;
        Simulation::with_input(params, theta_reg, settings, &start, input)
            .map_err(messages::start_error)
    }

    /// Builds the simulation from the current values and writes every
    /// output (those of the initial state).
    fn start(&mut self) -> ModelResult {
        self.run = Some(Box::new(self.initialize()?));
        self.stats = RunStats::default();
        self.derivatives_dirty = true;
        self.write_outputs();
        self.write_states();
        self.write_contract();
        self.update_qdd()
    }

    /// Writes the continuous states (`state.*`) from the running state.
    fn write_states(&mut self) {
        let v = *vrs();
        if let Some(run) = self.run.as_deref() {
            let z = run.host_state();
            for (vr, x) in v.states.vrs().iter().zip(z.iter()) {
                self.vals.set(*vr, *x);
            }
        }
    }

    /// The continuous states in `vals`.
    fn host_vec(&self) -> HostVec {
        let v = vrs();
        HostVec::from_iterator(v.states.vrs().iter().map(|vr| self.vals.get(*vr)))
    }

    /// Model Exchange: moves the simulation to the states the host set; a
    /// state the dynamics cannot be evaluated at is `Discard` (the host may
    /// retry with a smaller step).
    fn sync_host(&mut self) -> ModelResult {
        if !self.host_pending {
            return Ok(());
        }
        let z = self.host_vec();
        let Some(run) = self.run.as_deref_mut() else {
            return Err(ModelError::error("the model is not initialized"));
        };
        run.set_host_state(&z)
            .map_err(|e| messages::host_state(&z, e))?;
        self.host_pending = false;
        self.outputs_dirty = true;
        self.qdd_dirty = true;
        Ok(())
    }

    /// The state derivatives at the current time, states and inputs, also
    /// written to `der(state.*)`.
    fn derivatives(&mut self) -> ModelResult<HostVec> {
        self.sync_host()?;
        let (v, vals) = (*vrs(), &self.vals);
        let (tau_q, d_q) = (v.tau.get(vals), v.d.get(vals));
        let dist = self.disturbance();
        let (t, z) = (self.time, self.host_vec());
        let Some(run) = self.run.as_deref_mut() else {
            return Err(ModelError::error("the model is not initialized"));
        };
        let dz = run
            .host_derivative(t, &z, &tau_q, &d_q, &dist)
            .map_err(|e| messages::derivative_failure(t, &tau_q, &d_q, e))?;
        for (vr, x) in v.derivatives.vrs().iter().zip(dz.iter()) {
            self.vals.set(*vr, *x);
        }
        self.derivatives_dirty = false;
        Ok(dz)
    }

    /// The disturbance the parameters `dist.*` describe.
    fn disturbance(&self) -> Disturbance {
        let (v, vals) = (vrs(), &self.vals);
        Disturbance {
            amp: vals.get(v.dist_amp),
            seed: vals.get(v.dist_seed) as i32,
            t_start: self.t_start,
        }
    }

    /// In Initialization Mode, a started copy (the initial state).
    fn started(&self) -> ModelResult<Plant> {
        let mut next = self.clone();
        next.start()?;
        next.time = next.t_start;
        Ok(next)
    }

    /// Writes every output from the running state and the current inputs.
    fn write_outputs(&mut self) {
        let v = *vrs();
        let Some(run) = self.run.as_deref_mut() else {
            return;
        };
        let m = run.measure();
        let vals = &mut self.vals;
        v.q.set(vals, m.q.as_slice());
        v.qd.set(vals, m.qd.as_slice());
        v.base_r.set(vals, m.base_r.as_slice());
        v.base_quat.set(vals, &m.base_quat);
        v.base_euler.set(vals, m.base_euler.as_slice());
        v.base_v.set(vals, m.base_v.as_slice());
        v.base_w.set(vals, m.base_w.as_slice());
        v.ee_r.set(vals, m.ee_r.as_slice());
        v.ee_quat.set(vals, &m.ee_quat);
        v.ee_v.set(vals, m.ee_v.as_slice());
        v.ee_w.set(vals, m.ee_w.as_slice());
        v.p.set(vals, m.p.as_slice());
        v.l.set(vals, m.l.as_slice());
        v.com.set(vals, m.com.as_slice());
        vals.set(v.k, m.kinetic);
        vals.set(v.u, m.potential);
        // qdd is computed when it is read (it depends on the inputs too)
        self.qdd_dirty = true;
    }

    /// Recomputes `qdd` (depends on the inputs `tau`, `d`).
    fn update_qdd(&mut self) -> ModelResult {
        let v = *vrs();
        let Some(run) = self.run.as_deref_mut().filter(|_| self.qdd_dirty) else {
            return Ok(());
        };
        let (tau_q, dq) = (v.tau.get(&self.vals), v.d.get(&self.vals));
        let qdd = run
            .paper_acceleration(&tau_q, &dq)
            .map_err(|e| messages::qdd_failure(&tau_q, &dq, e))?;
        v.qdd.set(&mut self.vals, qdd.as_slice());
        self.qdd_dirty = false;
        Ok(())
    }

    /// Writes the parameter contract's outputs from the parameters.
    fn write_contract(&mut self) {
        let v = vrs();
        let fp = contract::fingerprints(description(), &self.vals);
        for (vr, f) in v.contract.iter().zip(fp) {
            self.vals.set(*vr, f64::from(f));
        }
        let class =
            contract::integrator_class(self.vals.get(v.solver) as i32, self.host_integrated);
        self.vals.set(v.integrator, f64::from(class));
    }

    /// In initialization mode the outputs are those of the initial state the
    /// current parameters and inputs give (FMI 2.0: initial unknowns can be
    /// read before `fmi2ExitInitializationMode`); computed on a copy, once
    /// until a value or the experiment is set again. If the parameters do
    /// not yet describe a valid robot, the outputs keep their values and the
    /// read is a warning.
    fn initial_outputs(&mut self) -> ModelResult {
        if let Some(done) = &self.initial {
            return done.clone();
        }
        #[cfg(test)]
        INITIAL_BUILDS.with(|n| n.set(n.get() + 1));
        let mut next = self.clone();
        let computed = next.start();
        let done = take_initial_outputs(description(), &mut self.vals, &next.vals, computed);
        self.initial = Some(done.clone());
        done
    }

    /// Sets the value `x` of `vr` (within its declared range) and, for an
    /// input, marks `qdd` for recomputation; the initial outputs are computed
    /// again when next read.
    fn set(&mut self, vr: u32, x: f64) -> ModelResult {
        self.vals.set_checked(ranges(), vr, x)?;
        self.initial = None;
        self.derivatives_dirty = true;
        if is_input(vr) {
            self.qdd_dirty = true;
        }
        Ok(())
    }
}

impl Plant {
    /// Whether the host integrates this plant (Model Exchange); the
    /// contract's integrator class follows.
    fn set_host_integrated(&mut self, host: bool) {
        self.host_integrated = host;
        if self.run.is_some() {
            self.write_contract();
        }
    }
}

impl Default for Plant {
    fn default() -> Self {
        Self::new()
    }
}

impl FmuModel for Plant {
    fn description(&self) -> &'static ModelDescription {
        description()
    }

    fn reset(&mut self) {
        let host = self.host_integrated;
        *self = Plant::new();
        self.host_integrated = host;
    }

    fn set_model_exchange(&mut self) {
        self.set_host_integrated(true);
    }

    fn get_real(&mut self, vr: u32) -> f64 {
        if vrs().qdd.contains(vr) && self.qdd_dirty {
            // An error here leaves the previous qdd; the step reports the failure.
            let _ = self.update_qdd();
        }
        if self.derivatives_dirty && self.run.is_some() && vrs().derivatives.contains(vr) {
            // as for qdd: an error leaves the previous values
            let _ = self.derivatives();
        }
        self.vals.get(vr)
    }

    fn update_outputs(&mut self, vr: &[u32], _log: &mut dyn ModelLog) -> ModelResult {
        let v = vrs();
        let wants_derivatives = vr.iter().any(|r| v.derivatives.contains(*r));
        if self.run.is_none() {
            self.initial_outputs()?;
            if wants_derivatives || vr.iter().any(|r| v.states.contains(*r)) {
                let mut next = self.started()?;
                let dz = next.derivatives()?;
                for (r, x) in v.derivatives.vrs().iter().zip(dz.iter()) {
                    self.vals.set(*r, *x);
                }
                for r in v.states.vrs() {
                    self.vals.set(r, next.vals.get(r));
                }
            }
            return Ok(());
        }
        self.sync_host()?;
        if self.outputs_dirty {
            self.write_outputs();
            self.outputs_dirty = false;
        }
        if wants_derivatives && self.derivatives_dirty {
            self.derivatives()?;
        }
        self.update_qdd()
    }

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult {
        self.set(vr, value)
    }

    discrete_accessors!(set);

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) {
        self.tolerance = tolerance;
        self.t_start = start_time;
        self.time = start_time;
        self.initial = None;
    }

    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> ModelResult {
        // Built on a copy: a failure leaves every value as it was.
        let mut next = self.clone();
        next.start()?;
        if let Some(var) = description()
            .variables
            .iter()
            .find(|var| !next.vals.get(var.value_reference).is_finite())
        {
            return Err(messages::non_finite_start(&var.name));
        }
        *self = next;
        let (v, run) = (vrs(), self.run.as_deref().expect("started"));
        messages::start_advice(run, &v.tau.get(&self.vals), &v.q_start.get(&self.vals), log);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn ModelLog) -> ModelResult {
        let (v, vals) = (*vrs(), &self.vals);
        let (tau_q, d_q) = (v.tau.get(vals), v.d.get(vals));
        let dist = self.disturbance();
        let Some(run) = self.run.as_deref_mut() else {
            return Err(ModelError::error("the model is not initialized"));
        };
        let stats = run.step(t, h, &tau_q, &d_q, &dist).map_err(|error| {
            let settings = *run.settings();
            ModelError::discard(StepFailure { error, settings, t }.to_string())
        })?;
        self.stats.add(t, h, &stats);
        if matches!(run.settings().solver, Solver::Adaptive | Solver::Modal) {
            log.integrator(format_args!(
                "at t = {}, h = {}: {} steps, {} rejected",
                Num(t),
                Num(h),
                stats.steps,
                stats.rejected
            ));
        }
        self.write_outputs();
        self.write_states();
        self.derivatives_dirty = true;
        Ok(())
    }

    fn continuous_states(&self) -> usize {
        NZ
    }

    fn set_time(&mut self, t: f64) {
        self.time = t;
        self.derivatives_dirty = true;
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> ModelResult {
        for (vr, value) in vrs().states.vrs().iter().zip(x) {
            self.vals.set(*vr, *value);
        }
        self.host_pending = true;
        self.outputs_dirty = true;
        self.qdd_dirty = true;
        self.derivatives_dirty = true;
        Ok(())
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> ModelResult {
        let from = if self.run.is_none() {
            self.started()?.host_vec()
        } else {
            self.host_vec()
        };
        x.copy_from_slice(from.as_slice());
        Ok(())
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> ModelResult {
        let dz = if self.run.is_none() {
            self.started()?.derivatives()?
        } else {
            self.derivatives()?
        };
        dx.copy_from_slice(dz.as_slice());
        Ok(())
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> ModelResult {
        self.directional(unknowns, knowns, seed, out)
    }

    fn nominals_of_continuous_states(&self, nominals: &mut [f64]) {
        nominals.copy_from_slice(host::nominals().as_slice());
    }

    fn completed_integrator_step(&mut self, _log: &mut dyn ModelLog) -> ModelResult {
        self.sync_host()?;
        if let Some(run) = self.run.as_deref_mut() {
            run.accept_host_state();
            self.outputs_dirty = true;
            self.derivatives_dirty = true;
        }
        Ok(())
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
        state::write(self, out)
    }

    fn deserialize(&mut self, buf: &[u8]) -> ModelResult {
        let host = self.host_integrated;
        *self = state::read(buf)?;
        if host {
            self.set_host_integrated(true);
        }
        Ok(())
    }
}

mod jacobian;
mod messages;
mod state;

#[cfg(test)]
mod tests;
