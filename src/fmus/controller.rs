//! `ExplicitTimeController`: planner + tracking controller FMU (docs/interface.md,
//! controller table; the paper's Figure 7). Glue between the FMI layer and
//! the sampled-data controller [`SampledController`]: reads its parameters
//! and the measured state from the variables, tells it what the master did
//! (inputs set, outputs read, steps), writes its outputs and turns what it
//! reports into log messages.

pub(super) mod laws;
mod messages;
mod params;
mod state;

use super::contract;
pub use super::controller_vrs::{blocks, ControllerVrs, GainVrs, MEASURED};
use super::controller_vrs::{build, MEASURED_LEN};
use super::vars::{
    discrete_accessors, fmu_table, read_values, state_error, take_initial_outputs, write_values,
};
use super::vars::{Ranges, Values, VecVr};
use crate::control::planner::{PlannerParams, Pose, TaskParams};
use crate::control::predictor::Measured;
use crate::control::sampled::{Measurement, SampledController, Sampling, SAMPLE_TOL};
use crate::control::tracker::{BaseState, TrackerParams};
use crate::fmi::fields::{FieldWriter, Fields};
use crate::fmi::{DiscreteUpdate, FmuModel, ModelError, ModelLog, ModelResult};
use crate::fmtnum::{Num, Nums};
use crate::model::{so3, Params};
use model_description::{Causality, ModelDescription};
use nalgebra::{Quaternion, UnitQuaternion, Vector6};
use params::{choice, item};
pub(super) use params::{plan_param_name, track_param_name, DELAY_ITEMS, MODEL_START_ITEMS};
use state::STATE_VERSION;

pub const MODEL_IDENTIFIER: &str = "ExplicitTimeController";

fmu_table!(ControllerVrs, build);

/// Builds a controller instance with every variable at its start value.
pub fn instantiate() -> Box<dyn FmuModel> {
    Box::new(Controller::new())
}

/// A log that drops everything: for work on copies whose messages do not
/// concern the importer (initial outputs, restarts, restored states).
struct Quiet;

impl ModelLog for Quiet {
    fn warning(&mut self, _: &str) {}
    fn event(&mut self, _: &str) {}
    fn integrator(&mut self, _: std::fmt::Arguments<'_>) {}
}

/// What exists after `fmi2ExitInitializationMode`.
#[derive(Clone)]
struct Running {
    ctl: SampledController,
    /// This controller's own parameter-contract fingerprints ([`contract::GROUPS`] order).
    contract: [i32; 4],
}

/// Model Exchange: what the event iteration at the current sample instant
/// sampled, which the sample clock takes when it moves on to the next
/// instant (as a Co-Simulation step takes the sample it starts from).
#[derive(Clone)]
struct Sample {
    meas: Measured,
    /// The torque computed from `meas`.
    tau: Vector6<f64>,
}

/// The controller model code.
#[derive(Clone)]
pub struct Controller {
    vals: Values,
    run: Option<Box<Running>>,
    t_start: f64,
    /// Outputs must be recomputed from the inputs (an input changed, or a step).
    dirty: bool,
    /// Bit `i`: the measured Real input `i` ([`ControllerVrs::measured`]) was
    /// set since instantiation or reset ([`ALL_MEASURED`]: every one).
    inputs_set: u32,
    /// The warning about measured inputs never set was logged.
    unset_told: bool,
    /// In Initialization Mode: the initial outputs were computed for the
    /// current parameters and inputs (and are in `vals`), with this
    /// result; `None` after any of them was set.
    initial: Option<ModelResult>,
    /// Model Exchange: the instance samples in event iterations
    /// ([`FmuModel::update_discrete_states`], since the first one); its
    /// outputs change only there.
    me: bool,
    /// Model Exchange: the sample of the current sample instant, once its
    /// event iteration took it.
    sample: Option<Box<Sample>>,
}

/// The measured Real inputs (`q` .. `ee.quat`), as bits of `inputs_set`.
const ALL_MEASURED: u32 = u32::MAX;
const _: () = assert!(MEASURED_LEN == 32);

impl Controller {
    /// Sets an Integer, Enumeration or Boolean value (within its declared
    /// range); the initial outputs are computed again when next read.
    fn set_discrete(&mut self, vr: u32, x: f64) -> ModelResult {
        self.vals.set_checked(ranges(), vr, x)?;
        self.initial = None;
        Ok(())
    }

    /// How many predictions of the state at a sample instant (`ctrl.delay`)
    /// this instance computed since initialization
    /// ([`SampledController::predictions`]; a restored FMU state counts from 0).
    pub fn predictions(&self) -> u64 {
        self.run.as_deref().map_or(0, |r| r.ctl.predictions())
    }

    pub fn new() -> Self {
        Self {
            vals: Values::start(&description().variables),
            run: None,
            t_start: 0.0,
            dirty: false,
            inputs_set: 0,
            unset_told: false,
            initial: None,
            me: false,
            sample: None,
        }
    }

    /// Until every measured Real input was set once (since instantiation or
    /// `fmi2Reset`) the outputs come from some inputs' start values: a
    /// warning status for every output read and every step, its message
    /// logged once.
    fn warn_unset_inputs(&mut self, log: &mut dyn ModelLog) {
        if self.inputs_set == ALL_MEASURED {
            return;
        }
        if self.unset_told {
            log.repeat_warning();
            return;
        }
        self.unset_told = true;
        log.warning(&messages::unset_inputs(self.inputs_set));
    }

    /// Reads and validates every parameter ([`params::parameters`]).
    fn parameters(
        &self,
        log: &mut dyn ModelLog,
    ) -> ModelResult<(Params, PlannerParams, TaskParams, TrackerParams)> {
        params::parameters(&self.vals, self.t_start, log)
    }

    /// The measured quaternion input `name` (value references `vr`), normalized; a
    /// zero one is an error (it is no rotation). Scaled first, so tiny and
    /// huge finite inputs normalize exactly.
    fn measured_quat(&self, vr: VecVr<4>, name: &str) -> ModelResult<UnitQuaternion<f64>> {
        let q = vr.get(&self.vals);
        let scale = q.amax();
        if !(scale > 0.0 && scale.is_finite()) {
            return Err(ModelError::error(format!(
                "input {name} = {} is not a rotation (zero or non-finite norm); check the measured quaternion",
                Nums(q.as_slice())
            )));
        }
        let q = q / scale;
        Ok(UnitQuaternion::from_quaternion(Quaternion::new(
            q[0], q[1], q[2], q[3],
        )))
    }

    fn measured_base(&self) -> ModelResult<BaseState> {
        let v = vrs();
        Ok(BaseState {
            r: v.base_r.get(&self.vals),
            q: self.measured_quat(v.base_quat, "base.quat")?,
            v: v.base_v.get(&self.vals),
            w: v.base_w.get(&self.vals),
        })
    }

    fn measured_ee(&self) -> ModelResult<Pose> {
        let v = vrs();
        Ok(Pose::new(
            v.ee_r.get(&self.vals),
            self.measured_quat(v.ee_quat, "ee.quat")?,
        ))
    }

    /// Everything the inputs measure, each part valid or why not.
    fn measurement(&self) -> Measurement<ModelError> {
        let v = vrs();
        Measurement {
            q: v.q.get(&self.vals),
            qd: v.qd.get(&self.vals),
            base: self.measured_base(),
            ee: self.measured_ee(),
        }
    }

    /// Everything the inputs measure; an error if a part is invalid.
    fn measured(&self) -> ModelResult<Measured> {
        let m = self.measurement();
        Ok(Measured {
            q: m.q,
            qd: m.qd,
            base: m.base?,
            ee: m.ee?,
        })
    }

    /// `check_reach`: reject a goal beyond the arm's reach from the mount at the
    /// measured base (at initialization; not when restoring a saved state).
    fn build_running(&self, log: &mut dyn ModelLog, check_reach: bool) -> ModelResult<Running> {
        let (robot, plan, task, ctrl) = self.parameters(log)?;
        let base = self.measured_base()?;
        let mount = base.r + base.q * robot.mount;
        let dist = (task.r_goal - mount).norm();
        if check_reach && dist > robot.arm_length() {
            return Err(ModelError::error(format!(
                "parameter task.r_goal = {} is {} m from the arm's mount, farther than the arm's length {} m; choose a goal within reach",
                Nums(task.r_goal.as_slice()),
                Num(dist),
                Num(robot.arm_length())
            )));
        }
        let v = vrs();
        let model_start = self.vals.int(v.model_start);
        let model_start = item(
            choice(&MODEL_START_ITEMS, model_start),
            "plan.model_start",
            model_start,
        )?;
        let delay = self.vals.int(v.delay);
        let delay = item(choice(&DELAY_ITEMS, delay), "ctrl.delay", delay)?;
        let sampling = Sampling {
            ts: self.vals.get(v.ts),
            t0: self.t_start,
            delay,
            model_start,
        };
        let mut ctl = SampledController::new(&robot, plan, task, ctrl, sampling)?;
        ctl.start(&base, &v.q.get(&self.vals))?;
        Ok(Running {
            ctl,
            contract: contract::fingerprints(description(), &self.vals),
        })
    }

    /// The parameter contract ([`contract::check`]) unless `ctrl.check_params = false`.
    fn check_contract(&self, own: &[i32; 4]) -> ModelResult {
        let v = vrs();
        if self.vals.get(v.check_params) == 0.0 {
            return Ok(());
        }
        let plant = v.contract.map(|vr| self.vals.get(vr) as i32);
        let integrator = self.vals.get(v.integrator) as i32;
        let zoh = self.vals.get(v.zoh_comp) != 0.0;
        contract::check(description(), &self.vals, own, &plant, integrator, zoh)
            .map_err(ModelError::error)
    }

    /// Recomputes every output from the inputs set for the current point if
    /// it is a sample instant; between samples the outputs are held.
    fn refresh_outputs(&mut self) -> ModelResult {
        if !self.dirty {
            return Ok(());
        }
        let m = self.measurement();
        let Some(run) = self.run.as_deref_mut() else {
            return Ok(());
        };
        let Some((po, to)) = run.ctl.outputs(m)? else {
            self.dirty = false;
            return Ok(());
        };
        let (v, vals) = (vrs(), &mut self.vals);
        v.tau.set(vals, to.u.as_slice());
        v.q_d.set(vals, po.q_d.as_slice());
        v.qd_d.set(vals, po.qd_d.as_slice());
        v.qdd_d.set(vals, po.qdd_d.as_slice());
        v.x_d.set(vals, po.x_d.as_slice());
        v.xd_d.set(vals, po.xd_d.as_slice());
        v.xdd_d.set(vals, po.xdd_d.as_slice());
        v.tau_fb.set(vals, to.feedback.as_slice());
        // NaN where the singular values were not computed (all above eps:
        // no damping acts), which the minimum with eps turns into eps
        vals.set(
            v.plan_sigma_min,
            po.sigma_min.min(run.ctl.planner().params().eps),
        );
        v.ee_d_r.set(vals, po.ee_d.p.as_slice());
        v.ee_d_quat.set(vals, &so3::quat_wxyz_positive(&po.ee_d.q));
        v.e_pose.set(vals, po.e_pose.as_slice());
        v.s.set(vals, to.s.as_slice());
        vals.set(v.err_pos, po.err_pos);
        vals.set(v.err_att, po.err_att);
        self.dirty = false;
        Ok(())
    }

    /// Model Exchange: the sample at the current instant `t` (s) from the
    /// inputs set now, with the checks of a Co-Simulation step: the
    /// parameter contract and the measured inputs.
    fn sample_now(&mut self, own: &[i32; 4], t: f64, log: &mut dyn ModelLog) -> ModelResult {
        self.check_contract(own)?;
        self.warn_unset_inputs(log);
        self.dirty = true;
        self.refresh_outputs().map_err(|e| {
            ModelError::error(format!(
                "the outputs at the sample instant t = {} s: {}",
                Num(t),
                e.message
            ))
        })?;
        let meas = self.measured()?;
        let tau = vrs().tau.get(&self.vals);
        self.sample = Some(Box::new(Sample { meas, tau }));
        Ok(())
    }
}

impl Default for Controller {
    fn default() -> Self {
        Self::new()
    }
}

impl FmuModel for Controller {
    fn description(&self) -> &'static ModelDescription {
        description()
    }

    fn reset(&mut self) {
        *self = Controller::new();
    }

    fn get_real(&mut self, vr: u32) -> f64 {
        // Only an output read brings the outputs up to date: the layer reads
        // inputs and parameters too (to restore them if a set fails), and
        // that must not evaluate the outputs for half-set inputs.
        if self.dirty && is_output(vr) {
            // On failure the previous outputs stay; the next fmi2DoStep reports it.
            let _ = self.refresh_outputs();
        }
        self.vals.get(vr)
    }

    fn update_outputs(&mut self, vr: &[u32], log: &mut dyn ModelLog) -> ModelResult {
        if vr.iter().any(|&v| is_output(v)) {
            self.warn_unset_inputs(log);
        }
        if self.run.is_some() {
            return self.refresh_outputs().map_err(|e| {
                ModelError::error(format!(
                    "the outputs are not finite for the current inputs: {}",
                    e.message
                ))
            });
        }
        // Initialization mode: the outputs the current parameters and inputs
        // give at the start (computed on a copy, once until one is set); a
        // warning if they cannot be.
        if let Some(done) = &self.initial {
            return done.clone();
        }
        let mut next = self.clone();
        let computed = next.build_running(&mut Quiet, true).and_then(|run| {
            next.run = Some(Box::new(run));
            next.dirty = true;
            next.refresh_outputs()
        });
        let done = take_initial_outputs(description(), &mut self.vals, &next.vals, computed);
        self.initial = Some(done.clone());
        done
    }

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult {
        self.vals.set_checked(ranges(), vr, value)?;
        self.initial = None;
        if is_input(vr) {
            if let Some(bit) = vrs().measured_position(vr) {
                self.inputs_set |= 1 << bit;
            }
            // a measured input: outputs follow it (direct feedthrough),
            // under Model Exchange in the next event iteration only
            if let Some(run) = self.run.as_deref_mut().filter(|_| !self.me) {
                run.ctl.measured_input_set();
                self.dirty = true;
            }
        }
        Ok(())
    }

    discrete_accessors!(set_discrete);

    fn setup_experiment(
        &mut self,
        _tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) {
        self.t_start = start_time;
        self.initial = None;
    }

    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> ModelResult {
        self.initial = None;
        let run = self.build_running(log, true)?;
        let prev = (self.run.take(), self.vals.clone());
        self.run = Some(Box::new(run));
        self.dirty = true;
        if let Err(e) = self.refresh_outputs() {
            (self.run, self.vals) = prev;
            return Err(ModelError::error(e.message));
        }
        log.event("planner and tracker initialized from the measured state");
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn ModelLog) -> ModelResult {
        let Some(own) = self.run.as_deref().map(|r| r.contract) else {
            return Err(ModelError::error("the model is not initialized"));
        };
        self.check_contract(&own)?;
        self.warn_unset_inputs(log);
        // at a sample instant: the outputs of the inputs set now, held from
        // here (none to compute where nothing could read them)
        let unread = self
            .run
            .as_deref()
            .is_some_and(|r| r.ctl.holds_prediction_to_next_sample(t + h));
        if !unread {
            self.refresh_outputs().map_err(|e| {
                ModelError::error(format!(
                    "the outputs at the start of the step: {}",
                    e.message
                ))
            })?;
        }
        let meas = self.measured()?;
        let tau = vrs().tau.get(&self.vals);
        let Some(run) = self.run.as_deref_mut() else {
            return Err(ModelError::error("the model is not initialized"));
        };
        let mut events = Vec::new();
        let stepped = run.ctl.step(meas, tau, t, h, &mut events);
        for e in &events {
            messages::step_event(log, e, run.ctl.clock().ts);
        }
        stepped.map_err(|e| ModelError::error(format!("planner: {}", e.named(plan_param_name))))?;
        self.dirty = true;
        Ok(())
    }

    /// Model Exchange: an event iteration at a sample instant `t0 + k Ts`
    /// samples the measured inputs set now and computes every output from
    /// them (held until the next instant); at the first iteration of the
    /// next instant the clock moves on to it first, as a Co-Simulation
    /// step over `Ts` would. An iteration between instants changes
    /// nothing. The next time event is the next instant.
    fn update_discrete_states(
        &mut self,
        t: f64,
        log: &mut dyn ModelLog,
    ) -> ModelResult<DiscreteUpdate> {
        let Some(run) = self.run.as_deref_mut() else {
            return Err(ModelError::error("the model is not initialized"));
        };
        let own = run.contract;
        if !self.me {
            self.me = true;
            run.ctl.measure_at_instants();
        }
        let c = *run.ctl.clock();
        let tol = SAMPLE_TOL * c.ts;
        let next = c.instant(c.k + 1);
        let sampled = self.sample.is_some();
        if (t - c.now).abs() <= tol {
            // the current instant: (again) sampled from the inputs set now
        } else if !sampled {
            return Err(ModelError::error(format!(
                "the event iteration at t = {} s is the first after initialization, but the first sample is at the start time {} s: the event iteration right after initialization, at the start time, must come first",
                Num(t),
                Num(c.now)
            )));
        } else if (t - next).abs() <= tol {
            let Some(s) = self.sample.take() else {
                return Err(ModelError::error("the model is not initialized"));
            };
            let mut events = Vec::new();
            let stepped = run.ctl.step(s.meas, s.tau, c.now, c.ts, &mut events);
            for e in &events {
                messages::step_event(log, e, c.ts);
            }
            stepped
                .map_err(|e| ModelError::error(format!("planner: {}", e.named(plan_param_name))))?;
        } else if t < next {
            // between two instants: the outputs are held
            return Ok(DiscreteUpdate {
                next_event_time: Some(next),
            });
        } else {
            return Err(ModelError::error(format!(
                "t = {} s is past the sample instant {} s (startTime + {} ctrl.Ts), which had no event iteration; the controller samples at every instant startTime + k ctrl.Ts (ctrl.Ts = {} s)",
                Num(t),
                Num(next),
                c.k + 1,
                Num(c.ts)
            )));
        }
        self.sample_now(&own, t, log)?;
        let c = self.run.as_deref().map(|r| *r.ctl.clock());
        Ok(DiscreteUpdate {
            next_event_time: c.map(|c| c.instant(c.k + 1)),
        })
    }

    fn terminate(&mut self, log: &mut dyn ModelLog) {
        if let Some(run) = self.run.as_deref() {
            messages::summary(log, &run.ctl);
        }
    }

    fn clone_model(&self) -> Box<dyn FmuModel> {
        Box::new(self.clone())
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        let mut w = FieldWriter::new(out, STATE_VERSION);
        write_values(&mut w, description(), &self.vals);
        w.f64("t_start", self.t_start)
            .bool("dirty", self.dirty)
            .count("inputs_set", u64::from(self.inputs_set))
            .bool("inputs_unset_told", self.unset_told)
            .bool("me", self.me);
        if let Some(s) = &self.sample {
            state::write_measured(&mut w, "me.sample", &s.meas);
            w.f64s("me.tau", s.tau.as_slice());
        }
        if let Some(run) = &self.run {
            state::write_run(&mut w, &run.ctl);
        }
    }

    fn deserialize(&mut self, buf: &[u8]) -> ModelResult {
        let f = Fields::parse(buf, "controller", STATE_VERSION)
            .map_err(|e| state_error(e, "controller"))?;
        let vals = read_values(&f, description())?;
        let mut next = Controller {
            vals,
            run: None,
            t_start: f.f64("t_start")?,
            dirty: f.bool("dirty")?,
            inputs_set: u32::try_from(f.count("inputs_set")?).map_err(|_| {
                ModelError::error("field 'inputs_set' is no set of measured inputs")
            })?,
            unset_told: f.bool("inputs_unset_told")?,
            initial: None,
            me: f.bool("me")?,
            sample: None,
        };
        if f.has("me.tau") {
            next.sample = Some(Box::new(Sample {
                meas: state::read_measured(&f, "me.sample")?,
                tau: Vector6::from(f.array::<6>("me.tau")?),
            }));
        }
        // a state whose parameters no fmi2Set* would have accepted
        ranges().check_all(&next.vals)?;
        if f.has("run.prev.h") {
            let mut run = next.build_running(&mut Quiet, false)?;
            state::read_run(&f, &mut run.ctl)?;
            if next.me {
                run.ctl.measure_at_instants();
            }
            next.run = Some(Box::new(run));
        }
        *self = next;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::{description, vrs, Controller, FmuModel, Quiet, MEASURED, MEASURED_LEN};

    #[test]
    fn measured_position_is_the_position_in_measured() {
        let m = vrs().measured();
        for (i, vr) in m.iter().enumerate() {
            assert_eq!(vrs().measured_position(*vr), Some(i));
        }
        let other = description()
            .variables
            .iter()
            .map(|v| v.value_reference)
            .find(|vr| !m.contains(vr))
            .unwrap();
        assert_eq!(vrs().measured_position(other), None);
    }

    #[test]
    fn the_measured_inputs_are_declared_in_order() {
        let mut vrs = vrs().measured().into_iter();
        for (name, n) in MEASURED {
            for i in 1..=n {
                let v = description()
                    .variable_by_name(&format!("{name}[{i}]"))
                    .expect("declared");
                assert_eq!(Some(v.value_reference), vrs.next(), "{name}[{i}]");
            }
        }
        assert_eq!(vrs.next(), None, "{MEASURED_LEN} measured inputs");
    }

    #[test]
    fn initial_outputs_are_computed_once_until_a_value_is_set() {
        let (mut c, v) = (Controller::new(), vrs());
        let (tau, q1) = (v.tau.vrs()[1], v.q.vrs()[0]);
        let first = c.update_outputs(&[tau], &mut Quiet);
        let tau_at = |c: &mut Controller| c.get_real(tau);
        let u = tau_at(&mut c);
        assert!(c.initial.is_some() && u != 0.0);
        assert_eq!(c.update_outputs(&[tau], &mut Quiet), first);
        // another angle: computed again, another torque
        c.set_real(q1, 0.7).unwrap();
        assert!(c.initial.is_none());
        assert_eq!(c.update_outputs(&[tau], &mut Quiet), first);
        assert_ne!(tau_at(&mut c), u);
        c.set_real(q1, 0.8).unwrap();
        c.update_outputs(&[tau], &mut Quiet).unwrap();
        assert_eq!(tau_at(&mut c), u);
    }
}
