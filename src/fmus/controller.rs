//! `ExplicitTimeController`: planner + tracking controller FMU (docs/interface.md,
//! controller table; the paper's Figure 7). Glue between the FMI layer and
//! [`crate::control`]: reads the measured state from its inputs, evaluates the
//! planner and the tracker at each communication point from the inputs set for
//! it, and advances the planner's own state in `fmi2DoStep`.

use super::contract::{self, GROUPS};
pub use super::controller_vrs::{blocks, ControllerVrs, GainVrs};
use super::controller_vrs::{declare_controller_variables, gains_from};
use super::robot_params;
use super::vars::{
    discrete_accessors, enumeration, fmu_table, read_values, state_error, take_initial_outputs,
    write_values, Ranges, Table, Values, VecVr,
};
use crate::control::laws::registry::{LawRow, PLANNING_LAWS, TRACKING_LAWS};
use crate::control::planner::{
    Feedback, Planner, PlannerOutput, PlannerParams, Pose, TaskParams, STATE_LEN,
};
use crate::control::predictor::{Measured, Predictor};
use crate::control::tracker::{BaseState, Previous, Tracker, TrackerOutput, TrackerParams};
use crate::control::Coords;
use crate::fmi::fields::{FieldError, FieldWriter, Fields};
use crate::fmi::{FmuModel, ModelError, ModelLog, ModelResult};
use crate::fmtnum::{Num, Nums};
use crate::model::coords::bending_from_paper;
use crate::model::{forward_kinematics, so3, Configuration, Data, Model, Params, Vector12};
use model_description::{Causality, EnumerationType, ModelDescription};
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

pub const MODEL_IDENTIFIER: &str = "ExplicitTimeController";

/// Version of the controller's FMU-state fields (raise it when a field changes meaning).
/// 2: the planner's state (`run.planner`) has 35 numbers (`plan.coords`).
/// 3: the sample clock on the integer grid (`clock.now`, `clock.hold`,
/// `clock.steps`; no `run.t`), `inputs_set`, `inputs_unset_told`,
/// `run.prediction_failures`.
/// 4: the values by variable name (`var.*`, no `values`), the clock's
/// measured state by name (`clock.meas.*`).
const STATE_VERSION: u32 = 4;

/// `ctrl.delay`: what the controller does with a measurement that is one
/// sample late (a Jacobi-order master).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Delay {
    /// The inputs are taken as they are.
    Off = 1,
    /// The state at each sample instant is always predicted from the last sample.
    On = 2,
    /// Predicted when the outputs are read and no measured input was set
    /// since the last `fmi2DoStep`.
    Auto = 3,
}

impl Delay {
    fn from_value(v: i32) -> Option<Self> {
        [Delay::Off, Delay::On, Delay::Auto]
            .into_iter()
            .find(|d| *d as i32 == v)
    }
}

/// The Enumeration type of `ctrl.delay`.
pub(super) fn delay_type() -> EnumerationType {
    enumeration(
        "Delay",
        "Handling of a measurement one sample late",
        &[
            ("off", Delay::Off as i32, "inputs taken as they are"),
            (
                "on",
                Delay::On as i32,
                "the state always predicted one sample ahead of the last sample",
            ),
            (
                "auto",
                Delay::Auto as i32,
                "predicted when tau is read before new measured inputs",
            ),
        ],
    )
}

/// `plan.model_start`: where the planner's own model starts (`plan.feedback = 0`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ModelStart {
    QStart = 1,
    Measured = 2,
}

impl ModelStart {
    fn from_value(v: i32) -> Option<Self> {
        [ModelStart::QStart, ModelStart::Measured]
            .into_iter()
            .find(|m| *m as i32 == v)
    }
}

/// The Enumeration type of a method parameter: an item per law of `table`,
/// by increasing value.
pub(super) fn law_type<B>(
    name: &str,
    description: &str,
    table: &'static [LawRow<B>],
) -> EnumerationType {
    let items: Vec<(&str, i32, &str)> = LawRow::by_value(table)
        .iter()
        .map(|r| (r.name, r.value, r.description))
        .collect();
    enumeration(name, description, &items)
}

/// The description of a method parameter: `"{what}: 1 explicit-time, 2 ..."`.
pub(super) fn law_choice<B>(what: &str, table: &'static [LawRow<B>]) -> String {
    let items: Vec<String> = LawRow::by_value(table)
        .iter()
        .map(|r| format!("{} {}", r.value, r.label))
        .collect();
    format!("{what}: {}", items.join(", "))
}

/// The item of an Enumeration parameter `name` with value `value`. Its
/// declared range (checked at `fmi2SetInteger`, and of a restored state)
/// lets only item values through, so `None` is an internal error.
fn item<T>(found: Option<T>, name: &str, value: i32) -> ModelResult<T> {
    found.ok_or_else(|| {
        ModelError::error(format!(
            "internal error: parameter {name} = {value} is no item of its Enumeration type"
        ))
    })
}

pub(super) fn model_start_type() -> EnumerationType {
    enumeration(
        "ModelStart",
        "Start of the planner's own model",
        &[
            ("q_start", ModelStart::QStart as i32, "at plan.q_start"),
            (
                "measured",
                ModelStart::Measured as i32,
                "at the angles measured at the first sample",
            ),
        ],
    )
}

/// The plant's default initial end-effector pose (Table 2, `q = 0.8`), the
/// start value of the controller's `ee.*` inputs.
pub(super) fn default_ee_pose() -> (Vector3<f64>, [f64; 4]) {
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

fn build() -> (ModelDescription, ControllerVrs, Ranges) {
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
    let ranges = t.ranges();
    let md = t.into_description(
        MODEL_IDENTIFIER,
        "Explicit-time pose-feedback trajectory planner with dynamic-damping DLS and \
         explicit-time terminal sliding-mode tracking controller (plus finite-time, \
         predefined-time, proportional and conventional comparison laws) for the continuum \
         free-floating space robot; Tang et al., Appl. Sci. 2025, 15, 2730",
        model_structure,
    );
    (md, vrs, ranges)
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
    fn integrator(&mut self, _: &str) {}
}

/// A communication point within this fraction of `ctrl.Ts` of a sample
/// instant `t0 + k Ts` is that instant. Wide enough for any master's time
/// arithmetic (one that adds `t += h` drifts from `t0 + n h` by about 3e-10 s
/// in 15 s from 1000 s, 3e-7 s in an hour from 0), narrow enough that no
/// step meant to end between two instants is taken for one.
const SAMPLE_TOL: f64 = 1e-3;

/// The controller's sample clock. Every time it gives the planner and the
/// tracker comes from the integer grid index `k`: a sample on the grid is
/// at `t0 + k Ts` exactly and holds for `Ts` exactly, whatever the master's
/// time arithmetic; only a step that jumps over an instant (counted and
/// warned about) samples at the master's time.
#[derive(Clone, Copy, Debug)]
struct SampleClock {
    ts: f64,
    /// The grid's origin: the experiment's start time.
    t0: f64,
    /// Grid index of the last sample (an off-grid sample: the last grid
    /// instant before it).
    k: u64,
    /// Time of the last sample (`t0 + k Ts` on the grid), what was measured
    /// then, and the torque the controller holds from it
    /// ([`Running::held_torque`]).
    t: f64,
    meas: Measured,
    tau: Vector6<f64>,
    /// The current communication point (a sample instant on the grid:
    /// `t0 + k Ts`; inside a hold the master's time, which nothing uses).
    now: f64,
    /// Length of the hold that ended at the current point (`Ts` on the
    /// grid; `Ts` before the first step).
    hold: f64,
    /// The current communication point is a sample instant not taken yet:
    /// the outputs follow the inputs (direct feedthrough).
    pending: bool,
    /// Steps that jumped over a sample instant, and steps in all.
    misaligned: u64,
    steps: u64,
    /// No step was taken yet: the planner's start (the measured base and
    /// angles) is taken from the inputs at the first sample, whenever the
    /// master set them (before or after fmi2ExitInitializationMode).
    first: bool,
    /// A measured input was set since the last `fmi2DoStep` (`ctrl.delay = auto`).
    fresh: bool,
}

/// Where a communication step leaves the sample clock ([`SampleClock::landing`]).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Landing {
    /// Inside the hold: nothing is sampled.
    Inside,
    /// A sample at `t` (grid index `k`, the last grid instant at or before
    /// `t`) after a hold of `hold`; `skipped` grid instants were jumped over.
    Sample {
        t: f64,
        k: u64,
        hold: f64,
        skipped: u64,
    },
}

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
pub(super) const MEASURED_LEN: usize = {
    let mut n = 0;
    let mut i = 0;
    while i < MEASURED.len() {
        n += MEASURED[i].1;
        i += 1;
    }
    n
};

/// Writes a measured state as the fields `clock.meas.*`, one per quantity.
fn write_measured(w: &mut FieldWriter, m: &Measured) {
    let quat = |q: &UnitQuaternion<f64>| {
        let q = q.quaternion();
        [q.w, q.i, q.j, q.k]
    };
    w.f64s("clock.meas.q", m.q.as_slice())
        .f64s("clock.meas.qd", m.qd.as_slice())
        .f64s("clock.meas.base.r", m.base.r.as_slice())
        .f64s("clock.meas.base.quat", &quat(&m.base.q))
        .f64s("clock.meas.base.v", m.base.v.as_slice())
        .f64s("clock.meas.base.w", m.base.w.as_slice())
        .f64s("clock.meas.ee.r", m.ee.p.as_slice())
        .f64s("clock.meas.ee.quat", &quat(&m.ee.q));
}

/// Reads what [`write_measured`] wrote.
fn read_measured(f: &Fields) -> Result<Measured, FieldError> {
    let quat = |name: &str| {
        let [w, i, j, k] = f.array::<4>(name)?;
        Ok::<_, FieldError>(UnitQuaternion::new_unchecked(Quaternion::new(w, i, j, k)))
    };
    let v3 = |name: &str| f.array::<3>(name).map(Vector3::from);
    Ok(Measured {
        q: Vector6::from(f.array::<6>("clock.meas.q")?),
        qd: Vector6::from(f.array::<6>("clock.meas.qd")?),
        base: BaseState {
            r: v3("clock.meas.base.r")?,
            q: quat("clock.meas.base.quat")?,
            v: v3("clock.meas.base.v")?,
            w: v3("clock.meas.base.w")?,
        },
        ee: Pose::new(v3("clock.meas.ee.r")?, quat("clock.meas.ee.quat")?),
    })
}

impl SampleClock {
    fn new(ts: f64, t0: f64) -> Self {
        Self {
            ts,
            t0,
            k: 0,
            t: t0,
            meas: Measured {
                q: Vector6::zeros(),
                qd: Vector6::zeros(),
                base: BaseState::rest(),
                ee: Pose::identity(),
            },
            tau: Vector6::zeros(),
            now: t0,
            hold: ts,
            pending: true,
            misaligned: 0,
            steps: 0,
            first: true,
            fresh: false,
        }
    }

    /// The sample instant `t0 + k Ts`.
    fn instant(&self, k: u64) -> f64 {
        self.t0 + k as f64 * self.ts
    }

    /// Whether the last sample was on the grid.
    fn last_on_grid(&self) -> bool {
        self.t == self.instant(self.k)
    }

    /// Where a step ending at the master's time `t_end` lands: inside the
    /// hold (before the next instant `t0 + (k+1) Ts` less the tolerance), on
    /// an instant (within [`SAMPLE_TOL`]` Ts` of it: that instant exactly),
    /// or past the next instant off the grid (sampled at `t_end`).
    fn landing(&self, t_end: f64) -> Landing {
        let tol = SAMPLE_TOL * self.ts;
        let next = self.k + 1;
        if t_end < self.instant(next) - tol {
            return Landing::Inside;
        }
        let n = ((t_end - self.t0) / self.ts).round().max(next as f64) as u64;
        let (t, k) = if (t_end - self.instant(n)).abs() <= tol {
            (self.instant(n), n)
        } else {
            // off the grid: the last instant before t_end (at least `next`)
            let k = ((t_end - self.t0) / self.ts).floor().max(next as f64) as u64;
            (t_end, k)
        };
        // instants next..k lie in (last sample, t]; all but an on-grid t are skipped
        let skipped = k - next + u64::from(t != self.instant(k));
        let hold = if skipped == 0 && self.last_on_grid() {
            self.ts
        } else {
            t - self.t
        };
        Landing::Sample {
            t,
            k,
            hold,
            skipped,
        }
    }

    /// Writes the clock as `clock.*` fields.
    fn write(&self, w: &mut FieldWriter) {
        w.f64("clock.ts", self.ts)
            .f64("clock.t0", self.t0)
            .count("clock.k", self.k)
            .f64("clock.t", self.t);
        write_measured(w, &self.meas);
        w.f64s("clock.tau", self.tau.as_slice())
            .f64("clock.now", self.now)
            .f64("clock.hold", self.hold)
            .bool("clock.pending", self.pending)
            .count("clock.misaligned", self.misaligned)
            .count("clock.steps", self.steps)
            .bool("clock.first", self.first)
            .bool("clock.fresh", self.fresh);
    }

    /// Reads what [`SampleClock::write`] wrote.
    fn read(f: &Fields) -> Result<Self, FieldError> {
        Ok(Self {
            ts: f.f64("clock.ts")?,
            t0: f.f64("clock.t0")?,
            k: f.count("clock.k")?,
            t: f.f64("clock.t")?,
            meas: read_measured(f)?,
            tau: Vector6::from(f.array::<6>("clock.tau")?),
            now: f.f64("clock.now")?,
            hold: f.f64("clock.hold")?,
            pending: f.bool("clock.pending")?,
            misaligned: f.count("clock.misaligned")?,
            steps: f.count("clock.steps")?,
            first: f.bool("clock.first")?,
            fresh: f.bool("clock.fresh")?,
        })
    }
}

/// What exists after `fmi2ExitInitializationMode`.
#[derive(Clone)]
struct Running {
    planner: Planner,
    tracker: Tracker,
    /// The previous sample period and the angles measured at its start.
    prev: Previous,
    clock: SampleClock,
    /// This controller's own parameter-contract fingerprints ([`contract::GROUPS`] order).
    contract: [i32; 4],
    delay: Delay,
    /// The task, and whether the planner's own model starts at
    /// `plan.q_start` (else at the measured angles), for [`Running::start_planner`].
    task: TaskParams,
    model_at_q_start: bool,
    predictor: Predictor,
    /// The state predicted for the current sample instant (a cache: a
    /// function of the clock only) and the torque computed for it, which
    /// is there only if an output was computed from the prediction at this
    /// instant and is then the torque held from it ([`Running::held_torque`];
    /// in the FMU state). Both cleared when the clock samples.
    predicted: Option<Measured>,
    predicted_tau: Option<Vector6<f64>>,
    /// Why the last prediction failed (the outputs then follow the inputs
    /// as they are); logged at the next `fmi2DoStep`.
    prediction_failed: Option<String>,
    /// Predictions that failed so far (the first is logged).
    prediction_failures: u64,
}

impl Running {
    /// (Re)starts the planner from the measured base pose and angles (its
    /// own model at `plan.q_start` when so chosen).
    fn start_planner(&mut self, base: &BaseState, q_meas: &Vector6<f64>) -> ModelResult {
        let q = if self.model_at_q_start {
            self.planner.params().q_start
        } else {
            *q_meas
        };
        self.planner
            .init(&Pose::new(base.r, base.q), &q, &self.task)
            .map_err(ModelError::from)
    }

    /// Whether the outputs at the current point come from the state
    /// predicted from the last sample rather than from the inputs.
    fn predicts(&self) -> bool {
        let c = &self.clock;
        c.pending
            && !c.first
            && match self.delay {
                Delay::Off => false,
                Delay::On => true,
                Delay::Auto => !c.fresh,
            }
    }

    /// The predicted state at the current point, or `None` when the
    /// prediction failed (recorded for the next `fmi2DoStep`'s log): a
    /// prediction is a refinement, without one the inputs are taken as they are.
    fn delayed_state(&mut self) -> Option<Measured> {
        match self.predicted() {
            Ok(p) => Some(p),
            Err(e) => {
                self.prediction_failed = Some(e.message);
                None
            }
        }
    }

    /// The planner's and the tracker's outputs at the current point for
    /// the measured (or predicted) state `m`; an error if any is not finite.
    fn evaluate(&mut self, m: &Measured) -> ModelResult<(PlannerOutput, TrackerOutput)> {
        let t = self.clock.now;
        let po = self
            .planner
            .outputs_at(t, &m.ee)
            .map_err(|e| ModelError::error(format!("planner at t = {} s: {e}", Num(t))))?;
        let to = match self.tracker.params().coords {
            Coords::Paper => self.tracker.evaluate(
                &m.q, &m.qd, &m.base, &po.q_d, &po.qd_d, &po.qdd_d, &self.prev,
            ),
            Coords::Bending => self.tracker.evaluate_x(
                &m.q, &m.qd, &m.base, &po.x_d, &po.xd_d, &po.xdd_d, &self.prev,
            ),
        }
        .map_err(|e| ModelError::error(format!("tracker at t = {} s: {e}", Num(t))))?;
        let finite = po
            .q_d
            .iter()
            .chain(po.qd_d.iter())
            .chain(po.qdd_d.iter())
            .chain(po.x_d.iter())
            .chain(po.xd_d.iter())
            .chain(po.xdd_d.iter())
            .chain(po.e_pose.iter())
            .chain(to.s.iter())
            .chain(to.u.iter())
            .chain(to.feedback.iter())
            .chain([po.err_pos, po.err_att].iter())
            .all(|x| x.is_finite());
        if !finite {
            return Err(ModelError::error(format!(
                "planner/tracker outputs at t = {} s are not finite for the current inputs; check the measured inputs and the gains",
                Num(t)
            )));
        }
        Ok((po, to))
    }

    /// The torque the controller holds from the current sample instant (the
    /// one its next prediction integrates with): the torque the outputs
    /// were first computed with at this instant. That is the predicted
    /// state's when an output was read before new measured inputs were set
    /// (`ctrl.delay = auto`: a Jacobi-order master, which passes it to the
    /// plant; `on`: always), else `tau` as computed from the inputs (a
    /// Gauss-Seidel master's, `off`, the first sample, a failed
    /// prediction). The first read, not the last: a Jacobi master that
    /// reads again after setting the inputs (to record) still passed the
    /// first on, and a prediction that integrates another torque than the
    /// plant's feeds its error into the next one. Not the predicted torque in every case: a Gauss-Seidel
    /// plant never holds it, and a prediction with a torque the plant did
    /// not hold drifts from the measurement by about 1.1x per step (the
    /// stiff bending modes under the held-step correction) until it fails.
    fn held_torque(&self, from_inputs: Vector6<f64>) -> Vector6<f64> {
        if self.delay == Delay::Off || self.clock.first {
            return from_inputs;
        }
        self.predicted_tau.unwrap_or(from_inputs)
    }

    /// The state at the current point predicted from the last sample and the
    /// torque held since ([`Predictor::predict`]).
    fn predicted(&mut self) -> ModelResult<Measured> {
        if let Some(p) = self.predicted {
            return Ok(p);
        }
        let c = &self.clock;
        let h = c.hold;
        let p = if !c.first {
            self.predictor
                .predict(c.t, &c.meas, &c.tau, h)
                .map_err(|e| {
                    ModelError::error(format!(
                        "the state at t = {} s predicted from the sample at t = {} s (ctrl.delay) failed: {e}; \
                         set ctrl.delay = off if the measured inputs are set before tau is read",
                        Num(c.now),
                        Num(c.t)
                    ))
                })?
        } else {
            c.meas
        };
        self.predicted = Some(p);
        Ok(p)
    }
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
}

/// The measured Real inputs (`q` .. `ee.quat`), as bits of `inputs_set`.
const ALL_MEASURED: u32 = u32::MAX;
const _: () = assert!(MEASURED_LEN == 32);

fn bad(name: &str, value: f64, why: &str) -> ModelError {
    ModelError::error(format!("parameter {name} = {} {why}", Num(value)))
}

impl Controller {
    pub fn new() -> Self {
        Self {
            vals: Values::start(&description().variables),
            run: None,
            t_start: 0.0,
            dirty: false,
            inputs_set: 0,
            unset_told: false,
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
        log.warning(&format!(
            "the outputs are computed from the start values of measured inputs that were never set ({}), not from the plant: \
             the master must pass the plant's outputs to every measured input in Initialization Mode, or set them before it \
             reads an output or steps; until all are set, every output read and every step returns a warning status \
             (this message is logged once)",
            self.unset_input_names().join(", ")
        ));
    }

    /// The measured inputs not set yet: a vector by its name when none of
    /// its elements was set, else the elements (`q[2]`, ...).
    fn unset_input_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        let mut bit = 0;
        for (name, n) in MEASURED {
            let unset: Vec<usize> = (1..=n)
                .filter(|i| self.inputs_set & (1 << (bit + i - 1)) == 0)
                .collect();
            if unset.len() == n {
                names.push(name.to_string());
            } else {
                names.extend(unset.iter().map(|i| format!("{name}[{i}]")));
            }
            bit += n;
        }
        names
    }

    /// Reads and validates every parameter (the error names it and its value).
    fn parameters(
        &self,
        log: &mut dyn ModelLog,
    ) -> ModelResult<(Params, PlannerParams, TaskParams, TrackerParams)> {
        let v = vrs();
        let vals = &self.vals;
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
            t0: self.t_start + vals.get(v.task_t0),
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

    /// Everything the inputs measure.
    fn measured(&self) -> ModelResult<Measured> {
        let v = vrs();
        Ok(Measured {
            q: v.q.get(&self.vals),
            qd: v.qd.get(&self.vals),
            base: self.measured_base()?,
            ee: self.measured_ee()?,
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
        let model_start = self.vals.int(vrs().model_start);
        let model_start = item(
            ModelStart::from_value(model_start),
            "plan.model_start",
            model_start,
        )?;
        // the planner's own model starts at the measured angles, or at the
        // task's expected start
        let model_at_q_start =
            plan.feedback != Feedback::Measured && model_start == ModelStart::QStart;
        let planner = Planner::new(plan, robot.clone())?;
        let tracker = Tracker::new(ctrl, robot.clone())?;
        let ts = self.vals.get(vrs().ts);
        let delay = self.vals.int(vrs().delay);
        let delay = item(Delay::from_value(delay), "ctrl.delay", delay)?;
        let tp = tracker.params();
        let predictor = Predictor::new(robot.clone(), tp.theta_reg, tp.input)?;
        let mut run = Running {
            planner,
            tracker,
            prev: Previous::first(ts),
            clock: SampleClock::new(ts, self.t_start),
            contract: contract::fingerprints(description(), &self.vals),
            delay,
            task,
            model_at_q_start,
            predictor,
            predicted: None,
            predicted_tau: None,
            prediction_failed: None,
            prediction_failures: 0,
        };
        run.start_planner(&base, &vrs().q.get(&self.vals))?;
        Ok(run)
    }

    /// The parameter contract: every connected (non-zero) `contract.*` input
    /// must equal this controller's own fingerprint, and an explicit Euler
    /// plant needs `ctrl.zoh_comp = false`. The error names the groups and
    /// the parameters to make equal, with this controller's values.
    fn check_contract(&self, own: &[i32; 4]) -> ModelResult {
        let v = vrs();
        if self.vals.get(v.check_params) == 0.0 {
            return Ok(());
        }
        let md = description();
        let mut problems = Vec::new();
        for (i, g) in GROUPS.iter().enumerate() {
            let plant = self.vals.get(v.contract[i]) as i32;
            if plant != 0 && plant != own[i] {
                let values: Vec<String> = contract::members(md, g)
                    .iter()
                    .map(|(n, vr)| format!("{n} = {}", Num(self.vals.get(*vr))))
                    .collect();
                problems.push(format!(
                    "the plant's {} parameters ({} = {plant}) differ from this controller's ({}): make {} equal in both FMUs \
                     (this controller has {})",
                    g.what,
                    g.name,
                    own[i],
                    g.params.join(", "),
                    values.join(", ")
                ));
            }
        }
        let class = self.vals.get(v.integrator) as i32;
        let zoh = self.vals.get(v.zoh_comp) != 0.0;
        match class {
            0 | contract::INTEGRATOR_ACCURATE => {}
            contract::INTEGRATOR_EULER if zoh => problems.push(format!(
                "the plant integrates with explicit Euler ({} = {class}, solver = 1) and ctrl.zoh_comp = true: \
                 the held-step correction assumes an accurate plant and makes this loop diverge; \
                 set ctrl.zoh_comp = false (the paper's scheme) or give the plant solver = 2, 3 or 4",
                contract::INTEGRATOR
            )),
            contract::INTEGRATOR_EULER => {}
            c => problems.push(format!(
                "{} = {c} is no known integrator class (1 explicit Euler, 2 accurate, 0 not checked); \
                 connect it to the plant's output of the same name",
                contract::INTEGRATOR
            )),
        }
        if problems.is_empty() {
            return Ok(());
        }
        Err(ModelError::error(format!(
            "parameter contract with the plant not met: {}; or set ctrl.check_params = false for a deliberate model-error study",
            problems.join("; ")
        )))
    }

    /// Recomputes every output from the inputs set for the current point if
    /// it is a sample instant; between samples the outputs are held.
    fn refresh_outputs(&mut self) -> ModelResult {
        if !self.dirty {
            return Ok(());
        }
        if self.run.as_deref().is_some_and(|r| !r.clock.pending) {
            self.dirty = false;
            return Ok(());
        }
        if self.run.as_deref().is_some_and(|r| r.clock.first) {
            // before the first step: the planner starts from the inputs set
            // now (the measured base, and the measured angles unless its own
            // model starts at plan.q_start), whenever the master set them
            let (base, q) = (self.measured_base()?, vrs().q.get(&self.vals));
            let run = self.run.as_deref_mut().expect("checked above");
            run.start_planner(&base, &q)?;
        }
        let v = vrs();
        let predicted = self
            .run
            .as_deref_mut()
            .filter(|r| r.predicts())
            .and_then(Running::delayed_state);
        let state = match predicted {
            Some(p) => p,
            None => self.measured()?,
        };
        let Some(run) = self.run.as_deref_mut() else {
            return Ok(());
        };
        let (po, to) = run.evaluate(&state)?;
        if predicted.is_some() {
            run.predicted_tau = Some(to.u);
        }
        let vals = &mut self.vals;
        v.tau.set(vals, to.u.as_slice());
        v.q_d.set(vals, po.q_d.as_slice());
        v.qd_d.set(vals, po.qd_d.as_slice());
        v.qdd_d.set(vals, po.qdd_d.as_slice());
        v.x_d.set(vals, po.x_d.as_slice());
        v.xd_d.set(vals, po.xd_d.as_slice());
        v.xdd_d.set(vals, po.xdd_d.as_slice());
        v.tau_fb.set(vals, to.feedback.as_slice());
        // NaN where the SVD was not taken (every singular value above eps)
        vals.set(v.plan_sigma_min, po.sigma_min.min(run.planner.params().eps));
        v.ee_d_r.set(vals, po.ee_d.p.as_slice());
        v.ee_d_quat.set(vals, &so3::quat_wxyz_positive(&po.ee_d.q));
        v.e_pose.set(vals, po.e_pose.as_slice());
        v.s.set(vals, to.s.as_slice());
        vals.set(v.err_pos, po.err_pos);
        vals.set(v.err_att, po.err_att);
        self.dirty = false;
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
        // give at the start (computed on a copy); a warning if they cannot be.
        let mut next = self.clone();
        let computed = next.build_running(&mut Quiet, true).and_then(|run| {
            next.run = Some(Box::new(run));
            next.dirty = true;
            next.refresh_outputs()
        });
        take_initial_outputs(description(), &mut self.vals, &next.vals, computed)
    }

    discrete_accessors!();

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult {
        self.vals.set_checked(ranges(), vr, value)?;
        if is_input(vr) {
            if let Some(bit) = vrs().measured().iter().position(|m| *m == vr) {
                self.inputs_set |= 1 << bit;
            }
            // a measured input: outputs follow it (direct feedthrough)
            if let Some(run) = self.run.as_deref_mut() {
                run.clock.fresh = true;
                self.dirty = true;
            }
        }
        Ok(())
    }

    fn setup_experiment(
        &mut self,
        _tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) {
        self.t_start = start_time;
    }

    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> ModelResult {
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
        // at a sample instant: the outputs of the inputs set now, held from here
        self.refresh_outputs().map_err(|e| {
            ModelError::error(format!(
                "the outputs at the start of the step: {}",
                e.message
            ))
        })?;
        let meas = self.measured()?;
        let tau = vrs().tau.get(&self.vals);
        let Some(run) = self.run.as_deref_mut() else {
            return Err(ModelError::error("the model is not initialized"));
        };
        let held = if run.clock.pending {
            run.held_torque(tau)
        } else {
            tau
        };
        if let Some(why) = run.prediction_failed.take() {
            run.prediction_failures += 1;
            if run.prediction_failures == 1 {
                log.warning(&format!(
                    "{why}; the controller computed the outputs at t = {} s from the measured inputs as they were instead (the torque of a Gauss-Seidel master; further failed predictions are counted and reported at the end)",
                    Num(run.clock.now)
                ));
            }
        }
        let c = &mut run.clock;
        c.first = false;
        c.fresh = false;
        c.steps += 1;
        if c.pending {
            c.pending = false;
            c.t = c.now;
            c.meas = meas;
            c.tau = held;
            run.predicted = None;
            run.predicted_tau = None;
        }
        // the master's end of the step, placed on the controller's grid
        let t_end = t + h;
        let Landing::Sample {
            t: t_sample,
            k,
            hold,
            skipped,
        } = c.landing(t_end)
        else {
            // inside the hold: nothing is sampled
            c.now = t_end;
            self.dirty = true;
            return Ok(());
        };
        if skipped > 0 {
            c.misaligned += 1;
            if c.misaligned == 1 {
                log.warning(&format!(
                    "the step from t = {} s over h = {} s jumps over {skipped} sample instant{} startTime + k ctrl.Ts (ctrl.Ts = {} s): \
                     the controller samples at t = {} s only, after holding its outputs for {} s, so the loop is no longer the \
                     sampled-data system at ctrl.Ts; steps that end on every sample instant (h = ctrl.Ts, or steps that add up \
                     to it) keep it one (further such steps are counted and reported at the end)",
                    Num(t),
                    Num(h),
                    if skipped == 1 { "" } else { "s" },
                    Num(c.ts),
                    Num(t_sample),
                    Num(hold)
                ));
            }
        }
        let (t_last, ee_last, q_last) = (c.t, c.meas.ee, c.meas.q);
        run.planner
            .advance(t_last, hold, &ee_last)
            .map_err(|e| ModelError::error(format!("planner: {e}")))?;
        run.prev = Previous::after(q_last, hold);
        let c = &mut run.clock;
        (c.now, c.k, c.hold, c.pending) = (t_sample, k, hold, true);
        self.dirty = true;
        Ok(())
    }

    fn terminate(&mut self, log: &mut dyn ModelLog) {
        let Some(run) = self.run.as_deref() else {
            return;
        };
        let c = &run.clock;
        if c.misaligned > 0 {
            log.warning(&format!(
                "{} of {} communication steps jumped over sample instants startTime + k ctrl.Ts (ctrl.Ts = {} s); at each the controller sampled at the step's end only",
                c.misaligned,
                c.steps,
                Num(c.ts)
            ));
        }
        if run.prediction_failures > 0 {
            log.warning(&format!(
                "{} predictions of the state at a sample instant (ctrl.delay) failed in {} communication steps; at each the controller computed its outputs from the measured inputs as they were",
                run.prediction_failures,
                c.steps
            ));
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
            .bool("inputs_unset_told", self.unset_told);
        if let Some(run) = &self.run {
            w.f64("run.prev.h", run.prev.h)
                .count("run.prediction_failures", run.prediction_failures);
            if let Some(q) = run.prev.q {
                w.f64s("run.prev.q", q.as_slice());
            }
            w.f64s("run.planner", &run.planner.state_vec());
            if let Some(u) = run.predicted_tau {
                // the torque held from this sample instant (Running::held_torque)
                w.f64s("run.predicted_tau", u.as_slice());
            }
            run.clock.write(&mut w);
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
        };
        // a state whose parameters no fmi2Set* would have accepted
        ranges().check_all(&next.vals)?;
        if f.has("run.prev.h") {
            let mut run = next.build_running(&mut Quiet, false)?;
            run.prediction_failures = f.count("run.prediction_failures")?;
            run.prev = Previous {
                q: if f.has("run.prev.q") {
                    Some(Vector6::from(f.array::<6>("run.prev.q")?))
                } else {
                    None
                },
                h: f.f64("run.prev.h")?,
            };
            run.planner
                .load_state(&f.f64s("run.planner", Some(STATE_LEN))?)
                .map_err(|_| ModelError::error("field 'run.planner' is not a planner state"))?;
            run.clock = SampleClock::read(&f)?;
            if f.has("run.predicted_tau") {
                run.predicted_tau = Some(Vector6::from(f.array::<6>("run.predicted_tau")?));
            }
            next.run = Some(Box::new(run));
        }
        *self = next;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::{description, vrs, Landing, SampleClock, MEASURED, MEASURED_LEN};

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

    /// Steps `h` from `t0` with the master's time `t += h` (or `t0 + n h`),
    /// as the controller's `do_step` moves its clock; returns the landings.
    fn walk(t0: f64, ts: f64, h: f64, n: usize, summed: bool) -> (SampleClock, Vec<Landing>) {
        let mut c = SampleClock::new(ts, t0);
        let mut t = t0;
        let mut out = Vec::new();
        for i in 0..n {
            if c.pending {
                (c.t, c.pending) = (c.now, false);
            }
            let t_end = if summed {
                t + h
            } else {
                t0 + (i + 1) as f64 * h
            };
            let l = c.landing(t_end);
            match l {
                Landing::Inside => c.now = t_end,
                Landing::Sample { t, k, hold, .. } => {
                    (c.now, c.k, c.hold, c.pending) = (t, k, hold, true)
                }
            }
            out.push(l);
            t = t_end;
        }
        (c, out)
    }

    #[test]
    fn aligned_steps_sample_on_the_integer_grid_whatever_the_time_arithmetic() {
        for t0 in [0.0, 100.0, 1000.0] {
            for summed in [false, true] {
                let (c, l) = walk(t0, 1e-3, 1e-3, 15_000, summed);
                for (i, x) in l.iter().enumerate() {
                    let k = i as u64 + 1;
                    let want = Landing::Sample {
                        t: t0 + k as f64 * 1e-3,
                        k,
                        hold: 1e-3,
                        skipped: 0,
                    };
                    assert_eq!(*x, want, "t0 = {t0}, summed = {summed}, step {i}");
                }
                assert_eq!(c.k, 15_000);
            }
        }
    }

    #[test]
    fn steps_between_instants_hold_and_land_exactly() {
        let (c, l) = walk(100.0, 1e-3, 5e-4, 2_000, true);
        for (i, x) in l.iter().enumerate() {
            if i % 2 == 0 {
                assert_eq!(*x, Landing::Inside, "step {i}");
            } else {
                let k = (i as u64).div_ceil(2);
                let t = 100.0 + k as f64 * 1e-3;
                assert_eq!(
                    *x,
                    Landing::Sample {
                        t,
                        k,
                        hold: 1e-3,
                        skipped: 0
                    }
                );
            }
        }
        assert_eq!(c.k, 1_000);
    }

    #[test]
    fn steps_over_instants_are_told_apart() {
        // 10 ms steps land on the grid but jump over nine instants each
        let (_, l) = walk(0.0, 1e-3, 1e-2, 3, false);
        assert_eq!(
            l[1],
            Landing::Sample {
                t: 20.0 * 1e-3,
                k: 20,
                hold: 20.0 * 1e-3 - 10.0 * 1e-3,
                skipped: 9
            }
        );
        // 1.5 ms steps: off the grid every other step
        let (_, l) = walk(0.0, 1e-3, 1.5e-3, 2, false);
        assert_eq!(
            l[0],
            Landing::Sample {
                t: 1.5e-3,
                k: 1,
                hold: 1.5e-3,
                skipped: 1
            }
        );
        assert_eq!(
            l[1],
            Landing::Sample {
                t: 3.0 * 1e-3,
                k: 3,
                hold: 3.0 * 1e-3 - 1.5e-3,
                skipped: 1
            }
        );
        // a point 1e-3 Ts from an instant is that instant; 2e-3 Ts is not
        let c = SampleClock::new(1e-3, 0.0);
        assert!(matches!(
            c.landing(1e-3 + 0.9e-6),
            Landing::Sample { skipped: 0, .. }
        ));
        assert_eq!(c.landing(1e-3 - 2e-6), Landing::Inside);
        assert!(matches!(
            c.landing(1e-3 + 2e-6),
            Landing::Sample { skipped: 1, .. }
        ));
    }
}
