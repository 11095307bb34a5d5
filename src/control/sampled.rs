//! The sampled-data controller: the planner and the tracker evaluated at
//! the sample instants `t0 + k Ts` of a fixed grid, their outputs held in
//! between (zero-order hold), and the one-sample prediction for a
//! measurement that arrives one sample late (a Jacobi-order master).
//!
//! [`SampledController`] owns the sample clock ([`SampleClock`]), the
//! delay policy ([`Delay`]), the prediction of the state at a sample
//! instant and the torque held from it, and the planner's start. Its inputs
//! are in its method signatures: the measurement at the current point
//! ([`Measurement`], [`SampledController::outputs`]), what the master did
//! (measured inputs set before the outputs were read:
//! [`SampledController::measured_input_set`]) and the communication step
//! ([`SampledController::step`]). What an FMU logs is reported as facts
//! ([`SampleEvent`], counters).

use super::planner::{
    Feedback, Planner, PlannerError, PlannerOutput, PlannerParams, Pose, TaskParams,
};
use super::predictor::{Measured, PredictError, Predictor};
use super::tracker::{BaseState, Previous, Tracker, TrackerError, TrackerOutput, TrackerParams};
use super::Coords;
use crate::fmtnum::Num;
use crate::model::simulation::StartError;
use crate::model::Params;
use nalgebra::Vector6;
use std::fmt;

/// A communication point within this fraction of `Ts` of a sample
/// instant `t0 + k Ts` is that instant. Wide enough for any master's time
/// arithmetic (one that adds `t += h` drifts from `t0 + n h` by about 3e-10 s
/// in 15 s from 1000 s, 3e-7 s in an hour from 0), narrow enough that no
/// step meant to end between two instants is taken for one.
pub const SAMPLE_TOL: f64 = 1e-3;

/// What the controller does with a measurement that is one sample late (a
/// Jacobi-order master).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Delay {
    /// The inputs are taken as they are.
    Off,
    /// The state at each sample instant is always predicted from the last sample.
    On,
    /// Predicted when the outputs are read and no measured input was set
    /// since the last step.
    Auto,
}

/// Where the planner's own model starts when it has no pose feedback
/// ([`Feedback::Model`]); with feedback always at the measured angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelStart {
    /// At the planner's `q_start` (the expected state the task starts from).
    QStart,
    /// At the angles measured at the first sample.
    Measured,
}

/// How the controller samples: its period, its grid's origin and the
/// delay policy, and where the planner's own model starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Sample period `Ts` (s).
    pub ts: f64,
    /// The grid's origin `t0` (s): the experiment's start time.
    pub t0: f64,
    pub delay: Delay,
    pub model_start: ModelStart,
}

/// The controller's sample clock. Every time it gives the planner and the
/// tracker comes from the integer grid index `k`: a sample on the grid is
/// at `t0 + k Ts` exactly and holds for `Ts` exactly, whatever the master's
/// time arithmetic; only a step that jumps over an instant (counted and
/// reported) samples at the master's time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleClock {
    /// Sample period (s).
    pub ts: f64,
    /// The grid's origin: the experiment's start time (s).
    pub t0: f64,
    /// Grid index of the last sample (an off-grid sample: the last grid
    /// instant before it).
    pub k: u64,
    /// Time of the last sample (`t0 + k Ts` on the grid), what was measured
    /// then, and the torque the controller holds from it
    /// ([`SampledController::held_torque`]).
    pub t: f64,
    pub meas: Measured,
    pub tau: Vector6<f64>,
    /// The current communication point (a sample instant on the grid:
    /// `t0 + k Ts`; inside a hold the master's time, which nothing uses).
    pub now: f64,
    /// Length of the hold that ended at the current point (`Ts` on the
    /// grid; `Ts` before the first step).
    pub hold: f64,
    /// The current communication point is a sample instant not taken yet:
    /// the outputs follow the inputs (direct feedthrough).
    pub pending: bool,
    /// Steps that jumped over a sample instant, and steps in all.
    pub misaligned: u64,
    pub steps: u64,
    /// No step was taken yet: the planner's start (the measured base and
    /// angles) is taken from the inputs at the first sample, whenever the
    /// master set them.
    pub first: bool,
    /// A measured input was set since the last step ([`Delay::Auto`]).
    pub fresh: bool,
}

/// Where a communication step leaves the sample clock ([`SampleClock::landing`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Landing {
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

impl SampleClock {
    /// The clock of period `ts` (s) on the grid from `t0` (s), before its
    /// first step: the first sample is pending at `t0`.
    pub fn new(ts: f64, t0: f64) -> Self {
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
    pub fn instant(&self, k: u64) -> f64 {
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
    pub fn landing(&self, t_end: f64) -> Landing {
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

    /// Takes the pending sample: the current point becomes the last sample,
    /// with the measurement `meas` and the held torque `tau`.
    fn take(&mut self, meas: Measured, tau: Vector6<f64>) {
        self.pending = false;
        self.t = self.now;
        self.meas = meas;
        self.tau = tau;
    }

    /// Moves the clock to the end `t_end` of a step after [`Self::landing`]
    /// gave `landing` for it.
    fn land(&mut self, t_end: f64, landing: Landing) {
        match landing {
            Landing::Inside => self.now = t_end,
            Landing::Sample { t, k, hold, .. } => {
                (self.now, self.k, self.hold, self.pending) = (t, k, hold, true)
            }
        }
    }
}

/// The measurement at the current point, as the controller's inputs give
/// it: the angles and rates, and the base state and end-effector pose, each
/// of which may be invalid (`E`: why, e.g. a zero quaternion), which is an
/// error only where it is used.
#[derive(Clone, Debug)]
pub struct Measurement<E> {
    /// Joint angles (rad) and rates (rad/s).
    pub q: Vector6<f64>,
    pub qd: Vector6<f64>,
    pub base: Result<BaseState, E>,
    pub ee: Result<Pose, E>,
}

/// Why [`SampledController::new`] cannot build the controller.
#[derive(Clone, Debug, PartialEq)]
pub enum SetupFailure {
    Planner(PlannerError),
    Tracker(TrackerError),
    /// The robot model of the prediction.
    Predictor(StartError),
}

impl fmt::Display for SetupFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Planner(e) => e.fmt(f),
            Self::Tracker(e) => e.fmt(f),
            Self::Predictor(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SetupFailure {}

/// Why the outputs at a sample instant cannot be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum SampleError {
    /// The planner cannot start from the measured base and angles.
    Start(PlannerError),
    /// The planner at time `t` (s).
    Planner { t: f64, error: PlannerError },
    /// The tracker at time `t` (s).
    Tracker { t: f64, error: TrackerError },
    /// An output at time `t` (s) is NaN or infinite.
    NotFinite { t: f64 },
}

impl fmt::Display for SampleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Start(e) => e.fmt(f),
            Self::Planner { t, error } => write!(f, "planner at t = {} s: {error}", Num(*t)),
            Self::Tracker { t, error } => write!(f, "tracker at t = {} s: {error}", Num(*t)),
            Self::NotFinite { t } => write!(
                f,
                "planner/tracker outputs at t = {} s are not finite for the current inputs; check the measured inputs and the gains",
                Num(*t)
            ),
        }
    }
}

impl std::error::Error for SampleError {}

/// A prediction of the state at the sample instant `t` (s) from the
/// sample at `from` (s) that failed; the outputs then followed the
/// measurement as it was.
#[derive(Clone, Debug, PartialEq)]
pub struct PredictionFailure {
    pub t: f64,
    pub from: f64,
    pub error: PredictError,
}

/// What a communication step reports ([`SampledController::step`]).
#[derive(Clone, Debug, PartialEq)]
pub enum SampleEvent {
    /// The prediction for the sample instant the step started at failed;
    /// `count` predictions failed so far (this one included).
    PredictionFailed {
        failure: PredictionFailure,
        count: u64,
    },
    /// The step from `t` over `h` (s) jumped over `skipped` sample instants:
    /// the controller samples at `t_sample` only, after holding its outputs
    /// for `hold` (s); `count` such steps so far (this one included).
    OffGrid {
        t: f64,
        h: f64,
        skipped: u64,
        t_sample: f64,
        hold: f64,
        count: u64,
    },
}

/// The part of a [`SampledController`] that changes from sample to sample
/// besides the planner's state ([`SampledController::planner_state`]): what
/// an FMU state saves.
#[derive(Clone, Debug, PartialEq)]
pub struct SampledState {
    pub clock: SampleClock,
    /// The previous sample period and the angles measured at its start.
    pub prev: Previous,
    /// The torque computed from the predicted state at the current sample
    /// instant: there only if an output was computed from the prediction at
    /// this instant, and then the torque held from it
    /// ([`SampledController::held_torque`]).
    pub predicted_tau: Option<Vector6<f64>>,
    /// Predictions that failed so far.
    pub prediction_failures: u64,
}

/// The planner and the tracker at the sample instants of a
/// [`SampleClock`], with the delay policy and the one-sample prediction.
#[derive(Clone, Debug)]
pub struct SampledController {
    planner: Planner,
    tracker: Tracker,
    predictor: Predictor,
    delay: Delay,
    /// The task, and whether the planner's own model starts at its
    /// `q_start` (else at the measured angles), for [`Self::start`].
    task: TaskParams,
    model_at_q_start: bool,
    /// What changes from sample to sample.
    pub state: SampledState,
    /// The state predicted for the current sample instant (a cache: a
    /// function of the clock only), cleared when the clock samples.
    predicted: Option<Measured>,
    /// The last prediction that failed, reported at the next step.
    prediction_failed: Option<PredictionFailure>,
    /// Predictions computed (successful or not) since this controller was
    /// built: a diagnostic, not part of [`SampledState`].
    predictions: u64,
}

impl SampledController {
    /// The controller of the robot `robot` with the planner `plan` for
    /// `task` and the tracker `ctrl`, sampling as `sampling` says. The
    /// planner is not started yet ([`Self::start`]).
    pub fn new(
        robot: &Params,
        plan: PlannerParams,
        task: TaskParams,
        ctrl: TrackerParams,
        sampling: Sampling,
    ) -> Result<Self, SetupFailure> {
        let Sampling {
            ts,
            t0,
            delay,
            model_start,
        } = sampling;
        // the planner's own model starts at the measured angles, or at the
        // task's expected start
        let model_at_q_start =
            plan.feedback != Feedback::Measured && model_start == ModelStart::QStart;
        let planner = Planner::new(plan, robot.clone()).map_err(SetupFailure::Planner)?;
        let tracker = Tracker::new(ctrl, robot.clone()).map_err(SetupFailure::Tracker)?;
        let tp = tracker.params();
        let predictor = Predictor::new(robot.clone(), tp.theta_reg, tp.input)
            .map_err(SetupFailure::Predictor)?;
        Ok(Self {
            planner,
            tracker,
            predictor,
            delay,
            task,
            model_at_q_start,
            state: SampledState {
                clock: SampleClock::new(ts, t0),
                prev: Previous::first(ts),
                predicted_tau: None,
                prediction_failures: 0,
            },
            predicted: None,
            prediction_failed: None,
            predictions: 0,
        })
    }

    /// The planner.
    pub fn planner(&self) -> &Planner {
        &self.planner
    }

    /// The planner's state ([`Planner::state_vec`]).
    pub fn planner_state(&self) -> Vec<f64> {
        self.planner.state_vec()
    }

    /// Restores the planner's state from [`Self::planner_state`].
    pub fn load_planner_state(&mut self, s: &[f64]) -> Result<(), PlannerError> {
        self.planner.load_state(s)
    }

    /// How many predictions of the state at a sample instant were computed
    /// (successful or failed) since this controller was built: one per
    /// sample instant whose outputs were computed from the last sample
    /// ([`Self::predicts`]), none in a Gauss-Seidel loop under
    /// [`Delay::Auto`].
    pub fn predictions(&self) -> u64 {
        self.predictions
    }

    /// The clock.
    pub fn clock(&self) -> &SampleClock {
        &self.state.clock
    }

    /// (Re)starts the planner from the measured base pose and angles
    /// `q_meas` (rad; its own model at its `q_start` when so chosen).
    pub fn start(&mut self, base: &BaseState, q_meas: &Vector6<f64>) -> Result<(), PlannerError> {
        let q = if self.model_at_q_start {
            self.planner.params().q_start
        } else {
            *q_meas
        };
        self.planner
            .init(&Pose::new(base.r, base.q), &q, &self.task)
    }

    /// The measurement always arrives at its sample instant (a host that
    /// samples in an event iteration at each instant, as a Model Exchange
    /// host does): nothing is predicted from here on, whatever the delay
    /// policy ([`Delay::Off`]).
    pub fn measure_at_instants(&mut self) {
        self.delay = Delay::Off;
    }

    /// The master set a measured input at the current point (before or
    /// after it read the outputs): [`Delay::Auto`] takes the inputs as they
    /// are from now on until the next step.
    pub fn measured_input_set(&mut self) {
        self.state.clock.fresh = true;
    }

    /// The outputs at the current point from the measurement `m`: `None`
    /// inside a hold (the outputs are held); at a sample instant the
    /// planner's and the tracker's outputs for the measured state, or for
    /// the state predicted from the last sample ([`Self::predicts`]). Before
    /// the first step the planner (re)starts from the measurement. An error
    /// if the measurement is invalid where it is used, or an output is not
    /// finite.
    pub fn outputs<E: From<SampleError>>(
        &mut self,
        m: Measurement<E>,
    ) -> Result<Option<(PlannerOutput, TrackerOutput)>, E> {
        if !self.state.clock.pending {
            return Ok(None);
        }
        let base = if self.state.clock.first {
            // before the first step: the planner starts from the inputs set
            // now (the measured base, and the measured angles unless its own
            // model starts at q_start), whenever the master set them
            let base = m.base?;
            self.start(&base, &m.q).map_err(SampleError::Start)?;
            Ok(base)
        } else {
            m.base
        };
        let predicted = if self.predicts() {
            self.delayed_state()
        } else {
            None
        };
        let state = match predicted {
            Some(p) => p,
            None => Measured {
                q: m.q,
                qd: m.qd,
                base: base?,
                ee: m.ee?,
            },
        };
        let (po, to) = self.evaluate(&state)?;
        if predicted.is_some() {
            self.state.predicted_tau = Some(to.u);
        }
        Ok(Some((po, to)))
    }

    /// The communication step from `t` over `h` (s): takes a pending sample
    /// (the measurement `meas` and the torque held from it: the output
    /// `tau` as computed, or the one of the prediction,
    /// [`Self::held_torque`]), moves the clock to the step's end and, where
    /// it lands on a sample, advances the planner over the hold. The
    /// facts of the step go to `events` (also when the planner fails).
    pub fn step(
        &mut self,
        meas: Measured,
        tau: Vector6<f64>,
        t: f64,
        h: f64,
        events: &mut Vec<SampleEvent>,
    ) -> Result<Landing, PlannerError> {
        let held = if self.state.clock.pending {
            self.held_torque(tau)
        } else {
            tau
        };
        if let Some(failure) = self.prediction_failed.take() {
            self.state.prediction_failures += 1;
            events.push(SampleEvent::PredictionFailed {
                failure,
                count: self.state.prediction_failures,
            });
        }
        let c = &mut self.state.clock;
        c.first = false;
        c.fresh = false;
        c.steps += 1;
        if c.pending {
            c.take(meas, held);
            self.predicted = None;
            self.state.predicted_tau = None;
        }
        // the master's end of the step, placed on the grid
        let t_end = t + h;
        let landing = c.landing(t_end);
        let Landing::Sample {
            t: t_sample,
            hold,
            skipped,
            ..
        } = landing
        else {
            c.land(t_end, landing);
            return Ok(landing);
        };
        if skipped > 0 {
            c.misaligned += 1;
            events.push(SampleEvent::OffGrid {
                t,
                h,
                skipped,
                t_sample,
                hold,
                count: c.misaligned,
            });
        }
        let (t_last, ee_last, q_last) = (c.t, c.meas.ee, c.meas.q);
        self.planner.advance(t_last, hold, &ee_last)?;
        self.state.prev = Previous::after(q_last, hold);
        self.state.clock.land(t_end, landing);
        Ok(landing)
    }

    /// Whether a step from the current point to `t_end` needs no outputs of
    /// the measured inputs set here: the outputs here were computed from
    /// the prediction and the torque held from here is theirs
    /// ([`Self::held_torque`]), and the step ends on a sample instant,
    /// where the outputs are computed anew, so none of the measurement's
    /// could be read in between (a Jacobi master's steps of `Ts`).
    pub fn holds_prediction_to_next_sample(&self, t_end: f64) -> bool {
        let c = &self.state.clock;
        c.pending
            && self.state.predicted_tau.is_some()
            && matches!(c.landing(t_end), Landing::Sample { .. })
    }

    /// Whether the outputs at the current point come from the state
    /// predicted from the last sample rather than from the measurement.
    pub fn predicts(&self) -> bool {
        let c = &self.state.clock;
        c.pending
            && !c.first
            && match self.delay {
                Delay::Off => false,
                Delay::On => true,
                Delay::Auto => !c.fresh,
            }
    }

    /// The predicted state at the current point, or `None` when the
    /// prediction failed (reported at the next step): a prediction is a
    /// refinement, without one the measurement is taken as it is.
    fn delayed_state(&mut self) -> Option<Measured> {
        match self.predicted() {
            Ok(p) => Some(p),
            Err(e) => {
                self.prediction_failed = Some(e);
                None
            }
        }
    }

    /// The planner's and the tracker's outputs at the current point for
    /// the measured (or predicted) state `m`; an error if any is not finite.
    fn evaluate(&mut self, m: &Measured) -> Result<(PlannerOutput, TrackerOutput), SampleError> {
        let c = &self.state.clock;
        let t = c.now;
        // the planner's look-ahead point: without pose feedback, the next
        // instant where one step of its h_max reaches it (so the next
        // sample's planner evaluation is that point's, memoized), else
        // t + h_max (with feedback the next sample's pose is the measured one,
        // not the look-ahead's)
        let pp = self.planner.params();
        let h_max = pp.h_max;
        let t_ahead = if pp.feedback != Feedback::Measured && h_max == c.ts && t == c.instant(c.k) {
            c.instant(c.k + 1)
        } else {
            t + h_max
        };
        let prev = &self.state.prev;
        let po = self
            .planner
            .outputs_ahead(t, t_ahead, &m.ee)
            .map_err(|error| SampleError::Planner { t, error })?;
        let to = match self.tracker.params().coords {
            Coords::Paper => self
                .tracker
                .evaluate(&m.q, &m.qd, &m.base, &po.q_d, &po.qd_d, &po.qdd_d, prev),
            Coords::Bending => self
                .tracker
                .evaluate_x(&m.q, &m.qd, &m.base, &po.x_d, &po.xd_d, &po.xdd_d, prev),
        }
        .map_err(|error| SampleError::Tracker { t, error })?;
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
            return Err(SampleError::NotFinite { t });
        }
        Ok((po, to))
    }

    /// The torque the controller holds from the current sample instant (the
    /// one its next prediction integrates with): the torque the outputs
    /// were first computed with at this instant. That is the predicted
    /// state's when an output was read before new measured inputs were set
    /// ([`Delay::Auto`]: a Jacobi-order master, which passes it to the
    /// plant; [`Delay::On`]: always), else `from_inputs`, the torque as
    /// computed from the measurement (a Gauss-Seidel master's,
    /// [`Delay::Off`], the first sample, a failed prediction). The first
    /// read, not the last: a Jacobi master that reads again after setting
    /// the inputs (to record) still passed the first on, and a prediction
    /// that integrates another torque than the plant's feeds its error into
    /// the next one. Not the predicted torque in every case: a Gauss-Seidel
    /// plant never holds it, and a prediction with a torque the plant did
    /// not hold drifts from the measurement by about 1.1x per step (the
    /// stiff bending modes under the held-step correction) until it fails.
    pub fn held_torque(&self, from_inputs: Vector6<f64>) -> Vector6<f64> {
        if self.delay == Delay::Off || self.state.clock.first {
            return from_inputs;
        }
        self.state.predicted_tau.unwrap_or(from_inputs)
    }

    /// The state at the current point predicted from the last sample and the
    /// torque held since ([`Predictor::predict`]).
    fn predicted(&mut self) -> Result<Measured, PredictionFailure> {
        if let Some(p) = self.predicted {
            return Ok(p);
        }
        let c = &self.state.clock;
        let p = if !c.first {
            self.predictions += 1;
            self.predictor
                .predict_with(c.t, &c.meas, &c.tau, c.hold, self.tracker.terms())
                .map_err(|error| PredictionFailure {
                    t: c.now,
                    from: c.t,
                    error,
                })?
        } else {
            c.meas
        };
        self.predicted = Some(p);
        Ok(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::planner::PlannerOutput;
    use crate::model::{Data, Model};

    /// Sample period of these tests (s).
    const TS: f64 = 1e-3;

    /// Steps `h` from `t0` with the master's time `t += h` (or `t0 + n h`),
    /// as [`SampledController::step`] moves its clock; returns the landings.
    fn walk(t0: f64, ts: f64, h: f64, n: usize, summed: bool) -> (SampleClock, Vec<Landing>) {
        let mut c = SampleClock::new(ts, t0);
        let mut t = t0;
        let mut out = Vec::new();
        for i in 0..n {
            if c.pending {
                let (meas, tau) = (c.meas, c.tau);
                c.take(meas, tau);
            }
            let t_end = if summed {
                t + h
            } else {
                t0 + (i + 1) as f64 * h
            };
            let l = c.landing(t_end);
            c.land(t_end, l);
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

    /// The combined scenario's controller (every parameter at its default)
    /// with the delay policy `delay`, sampling every [`TS`] from 0.
    fn controller(delay: Delay, ctrl: TrackerParams) -> SampledController {
        let sampling = Sampling {
            ts: TS,
            t0: 0.0,
            delay,
            model_start: ModelStart::QStart,
        };
        let plan = PlannerParams::default();
        SampledController::new(
            &Params::default(),
            plan,
            TaskParams::default(),
            ctrl,
            sampling,
        )
        .expect("default parameters are valid")
    }

    /// The robot stepped as the plant steps it: the controller's own model.
    fn plant() -> Predictor {
        let ctrl = TrackerParams::default();
        Predictor::new(Params::default(), ctrl.theta_reg, ctrl.input).expect("valid model")
    }

    /// The plant's default start (all angles 0.8 rad, at rest, the base at
    /// the origin), measured.
    fn start() -> Measured {
        let model = Model::new(Params::default()).expect("default parameters are valid");
        Measured::at_rest(&model, &mut Data::new(&model), &Vector6::repeat(0.8))
    }

    fn measurement(m: &Measured) -> Measurement<SampleError> {
        Measurement {
            q: m.q,
            qd: m.qd,
            base: Ok(m.base),
            ee: Ok(m.ee),
        }
    }

    /// The outputs at a sample instant (none held).
    fn sampled(ctl: &mut SampledController, m: &Measured) -> (PlannerOutput, TrackerOutput) {
        ctl.outputs(measurement(m))
            .expect("finite outputs")
            .expect("a sample instant")
    }

    fn bits(v: &[f64]) -> Vec<u64> {
        v.iter().map(|x| x.to_bits()).collect()
    }

    #[test]
    fn samples_are_the_planner_and_tracker_at_the_grid_instants() {
        let mut plant = plant();
        let mut m = start();
        let mut ctl = controller(Delay::Off, TrackerParams::default());
        // the same by hand: the planner started from the first measurement
        // (its own model at plan.q_start), evaluated and advanced at k Ts
        let robot = Params::default();
        let plan = PlannerParams::default();
        let q_start = plan.q_start;
        let mut planner = Planner::new(plan, robot.clone()).unwrap();
        let mut tracker = Tracker::new(TrackerParams::default(), robot).unwrap();
        let base = Pose::new(m.base.r, m.base.q);
        planner
            .init(&base, &q_start, &TaskParams::default())
            .unwrap();
        let mut prev = Previous::first(TS);
        let mut events = Vec::new();
        for k in 0..20u32 {
            let t = f64::from(k) * TS;
            let (po, to) = sampled(&mut ctl, &m);
            // the look-ahead at t + h_max (with pose feedback, the default)
            let want_po = planner.outputs_at(t, &m.ee).unwrap();
            let want = tracker
                .evaluate(
                    &m.q,
                    &m.qd,
                    &m.base,
                    &want_po.q_d,
                    &want_po.qd_d,
                    &want_po.qdd_d,
                    &prev,
                )
                .unwrap();
            assert_eq!(
                bits(to.u.as_slice()),
                bits(want.u.as_slice()),
                "tau at k = {k}"
            );
            assert_eq!(
                bits(to.s.as_slice()),
                bits(want.s.as_slice()),
                "s at k = {k}"
            );
            assert_eq!(bits(po.q_d.as_slice()), bits(want_po.q_d.as_slice()));
            assert_eq!(bits(po.qd_d.as_slice()), bits(want_po.qd_d.as_slice()));
            assert_eq!(po.err_pos.to_bits(), want_po.err_pos.to_bits());
            assert!(to.u.norm() > 0.0, "a torque at k = {k}");
            // the outputs are held until the step, whatever is read
            assert_eq!(sampled(&mut ctl, &m).1.u, to.u);
            let landing = ctl.step(m, to.u, t, TS, &mut events).unwrap();
            let next = k as u64 + 1;
            assert_eq!(
                landing,
                Landing::Sample {
                    t: f64::from(k + 1) * TS,
                    k: next,
                    hold: TS,
                    skipped: 0
                }
            );
            assert_eq!(ctl.clock().tau, to.u, "the torque held from k = {k}");
            planner.advance(t, TS, &m.ee).unwrap();
            prev = Previous::after(m.q, TS);
            m = plant.predict(t, &m, &to.u, TS).unwrap();
        }
        assert!(events.is_empty());
        assert_eq!(ctl.planner_state(), planner.state_vec());
    }

    /// After one sample from the start: the controller, the measurement at
    /// the first sample `m0`, the torque held from it, and the measurement
    /// at the second `m1`.
    fn after_one_sample(delay: Delay) -> (SampledController, Measured, Vector6<f64>, Measured) {
        let mut plant = plant();
        let m0 = start();
        let mut ctl = controller(delay, TrackerParams::default());
        // the first sample takes the measurement whatever the policy
        let u0 = sampled(&mut ctl, &m0).1.u;
        assert!(!ctl.predicts());
        ctl.step(m0, u0, 0.0, TS, &mut Vec::new()).unwrap();
        // the plant is not quite the controller's model
        let mut m1 = plant.predict(0.0, &m0, &u0, TS).unwrap();
        m1.q[1] += 1e-4;
        (ctl, m0, u0, m1)
    }

    #[test]
    fn a_jacobi_master_gets_and_holds_the_torque_of_the_predicted_state() {
        let (mut ctl, m0, u0, m1) = after_one_sample(Delay::Auto);
        // outputs read before the inputs are set: predicted from m0 and u0
        assert!(ctl.predicts());
        let u_pred = sampled(&mut ctl, &m0).1.u;
        // the same torque as from the predicted state taken as measured
        let mut plant = plant();
        let predicted = plant.predict(0.0, &m0, &u0, TS).unwrap();
        let (mut by_hand, _, _, _) = after_one_sample(Delay::Off);
        assert_eq!(sampled(&mut by_hand, &predicted).1.u, u_pred);
        // the inputs set afterwards: the outputs follow them, the torque
        // held is still the first one read
        ctl.measured_input_set();
        assert!(!ctl.predicts());
        let u_meas = sampled(&mut ctl, &m1).1.u;
        assert_eq!(u_meas, by_hand_torque(&m1));
        assert_ne!(u_meas, u_pred);
        assert_eq!(ctl.held_torque(u_meas), u_pred);
        ctl.step(m1, u_meas, TS, TS, &mut Vec::new()).unwrap();
        assert_eq!(ctl.clock().tau, u_pred);
        assert_eq!(ctl.clock().meas, m1);
        assert_eq!(ctl.state.predicted_tau, None);
    }

    #[test]
    fn only_a_predicted_sample_stepped_to_the_next_instant_needs_no_measured_outputs() {
        // a Jacobi master's read before the set, then steps of Ts: the
        // outputs of the measurement set afterwards are never read
        let (mut ctl, m0, _, _) = after_one_sample(Delay::Auto);
        assert!(
            !ctl.holds_prediction_to_next_sample(2.0 * TS),
            "nothing read yet"
        );
        sampled(&mut ctl, &m0);
        ctl.measured_input_set();
        assert!(ctl.holds_prediction_to_next_sample(2.0 * TS));
        // off the grid past the next instant: sampled anew there, too
        assert!(ctl.holds_prediction_to_next_sample(2.5 * TS));
        // a step ending inside the hold: the outputs held are readable
        assert!(!ctl.holds_prediction_to_next_sample(1.5 * TS));
        // the inputs set before the read (Gauss-Seidel), and off: no prediction
        let (mut gs, _, _, m1) = after_one_sample(Delay::Auto);
        gs.measured_input_set();
        sampled(&mut gs, &m1);
        assert!(!gs.holds_prediction_to_next_sample(2.0 * TS));
        let (mut off, m0, _, _) = after_one_sample(Delay::Off);
        sampled(&mut off, &m0);
        assert!(!off.holds_prediction_to_next_sample(2.0 * TS));
    }

    /// The torque at the second sample for the measurement `m` (no prediction).
    fn by_hand_torque(m: &Measured) -> Vector6<f64> {
        let (mut ctl, _, _, _) = after_one_sample(Delay::Off);
        sampled(&mut ctl, m).1.u
    }

    #[test]
    fn a_gauss_seidel_master_holds_the_torque_of_the_measurement() {
        let (mut ctl, _, _, m1) = after_one_sample(Delay::Auto);
        ctl.measured_input_set();
        let u = sampled(&mut ctl, &m1).1.u;
        assert_eq!(u, by_hand_torque(&m1));
        assert_eq!(ctl.state.predicted_tau, None);
        ctl.step(m1, u, TS, TS, &mut Vec::new()).unwrap();
        assert_eq!(ctl.clock().tau, u);
        // off: never predicted; on: always, inputs set or not
        let (mut off, m0, _, _) = after_one_sample(Delay::Off);
        assert!(!off.predicts());
        assert_eq!(sampled(&mut off, &m1).1.u, u);
        let (mut on, _, _, _) = after_one_sample(Delay::On);
        on.measured_input_set();
        assert!(on.predicts());
        let u_on = sampled(&mut on, &m1).1.u;
        let (mut auto, _, _, _) = after_one_sample(Delay::Auto);
        assert_eq!(sampled(&mut auto, &m0).1.u, u_on, "the prediction, not m1");
    }

    #[test]
    fn steps_inside_the_hold_keep_the_outputs_and_off_grid_steps_are_reported() {
        let (mut ctl, _, _, m1) = after_one_sample(Delay::Off);
        let u = sampled(&mut ctl, &m1).1.u;
        let mut events = Vec::new();
        // half a period: inside the hold, nothing sampled, the outputs held
        let l = ctl.step(m1, u, TS, 0.5 * TS, &mut events).unwrap();
        assert_eq!(l, Landing::Inside);
        assert_eq!(ctl.outputs(measurement(&m1)).unwrap(), None);
        assert_eq!(ctl.clock().tau, u);
        // 1.5 ms to 3 ms: on the grid again, after two instants
        let l = ctl.step(m1, u, 1.5 * TS, 1.5 * TS, &mut events).unwrap();
        assert_eq!(
            l,
            Landing::Sample {
                t: 3.0 * TS,
                k: 3,
                hold: 3.0 * TS - TS,
                skipped: 1
            }
        );
        assert_eq!(
            events,
            [SampleEvent::OffGrid {
                t: 1.5 * TS,
                h: 1.5 * TS,
                skipped: 1,
                t_sample: 3.0 * TS,
                hold: 3.0 * TS - TS,
                count: 1
            }]
        );
        assert_eq!(ctl.state.prev, Previous::after(m1.q, 3.0 * TS - TS));
        assert!(sampled(&mut ctl, &m1).1.u.norm() > 0.0);
        let c = ctl.clock();
        assert_eq!((c.steps, c.misaligned), (3, 1));
    }

    #[test]
    fn a_failed_prediction_falls_back_to_the_measurement_and_is_reported() {
        let ctrl = TrackerParams {
            zoh_comp: false,
            ..TrackerParams::default()
        };
        let m0 = start();
        let mut ctl = controller(Delay::On, ctrl.clone());
        let u0 = sampled(&mut ctl, &m0).1.u;
        // a measurement the model cannot start from: its rates are not finite
        let bad = Measured {
            qd: Vector6::repeat(f64::NAN),
            ..m0
        };
        ctl.step(bad, u0, 0.0, TS, &mut Vec::new()).unwrap();
        let u = sampled(&mut ctl, &m0).1.u;
        let mut off = controller(Delay::Off, ctrl);
        sampled(&mut off, &m0);
        off.step(bad, u0, 0.0, TS, &mut Vec::new()).unwrap();
        assert_eq!(u, sampled(&mut off, &m0).1.u, "the measurement as it is");
        let mut events = Vec::new();
        ctl.step(m0, u, TS, TS, &mut events).unwrap();
        let [SampleEvent::PredictionFailed { failure, count: 1 }] = events.as_slice() else {
            panic!("one failed prediction: {events:?}");
        };
        assert_eq!((failure.t, failure.from), (TS, 0.0));
        assert_eq!(ctl.state.prediction_failures, 1);
        // the torque held is the one computed from the measurement
        assert_eq!(ctl.clock().tau, u);
    }
}
