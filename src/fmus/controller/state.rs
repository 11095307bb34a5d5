//! The controller's FMU state beyond its variables: the sampled-data
//! controller's state ([`SampledState`], the planner's state) as named
//! fields.

use crate::control::planner::{Pose, STATE_LEN};
use crate::control::predictor::Measured;
use crate::control::sampled::{SampleClock, SampledController, SampledState};
use crate::control::tracker::{BaseState, Previous};
use crate::fmi::fields::{FieldError, FieldWriter, Fields};
use crate::fmi::{ModelError, ModelResult};
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

/// Version of the controller's FMU-state fields (raise it when a field changes meaning).
/// 2: the planner's state (`run.planner`) has 35 numbers (`plan.coords`).
/// 3: the sample clock on the integer grid (`clock.now`, `clock.hold`,
/// `clock.steps`; no `run.t`), `inputs_set`, `inputs_unset_told`,
/// `run.prediction_failures`.
/// 4: the values by variable name (`var.*`, no `values`), the clock's
/// measured state by name (`clock.meas.*`).
/// 5: Model Exchange: `me` (the instance samples in event iterations) and
/// the sample of the current instant (`me.sample.*`, `me.tau`).
pub(super) const STATE_VERSION: u32 = 5;

/// Writes the sampled-data controller's state as `run.*` and `clock.*` fields.
pub(super) fn write_run(w: &mut FieldWriter, ctl: &SampledController) {
    let s: &SampledState = &ctl.state;
    w.f64("run.prev.h", s.prev.h)
        .count("run.prediction_failures", s.prediction_failures);
    if let Some(q) = s.prev.q {
        w.f64s("run.prev.q", q.as_slice());
    }
    w.f64s("run.planner", &ctl.planner_state());
    if let Some(u) = s.predicted_tau {
        // the torque held from this sample instant (SampledController::held_torque)
        w.f64s("run.predicted_tau", u.as_slice());
    }
    write_clock(w, &s.clock);
}

/// Reads what [`write_run`] wrote into `ctl`.
pub(super) fn read_run(f: &Fields, ctl: &mut SampledController) -> ModelResult {
    ctl.state.prediction_failures = f.count("run.prediction_failures")?;
    ctl.state.prev = Previous {
        q: if f.has("run.prev.q") {
            Some(Vector6::from(f.array::<6>("run.prev.q")?))
        } else {
            None
        },
        h: f.f64("run.prev.h")?,
    };
    ctl.load_planner_state(&f.f64s("run.planner", Some(STATE_LEN))?)
        .map_err(|_| ModelError::error("field 'run.planner' is not a planner state"))?;
    ctl.state.clock = read_clock(f)?;
    if f.has("run.predicted_tau") {
        ctl.state.predicted_tau = Some(Vector6::from(f.array::<6>("run.predicted_tau")?));
    }
    Ok(())
}

/// Writes the sample clock as `clock.*` fields.
fn write_clock(w: &mut FieldWriter, c: &SampleClock) {
    w.f64("clock.ts", c.ts)
        .f64("clock.t0", c.t0)
        .count("clock.k", c.k)
        .f64("clock.t", c.t);
    write_measured(w, "clock.meas", &c.meas);
    w.f64s("clock.tau", c.tau.as_slice())
        .f64("clock.now", c.now)
        .f64("clock.hold", c.hold)
        .bool("clock.pending", c.pending)
        .count("clock.misaligned", c.misaligned)
        .count("clock.steps", c.steps)
        .bool("clock.first", c.first)
        .bool("clock.fresh", c.fresh);
}

/// Reads what [`write_clock`] wrote.
fn read_clock(f: &Fields) -> Result<SampleClock, FieldError> {
    Ok(SampleClock {
        ts: f.f64("clock.ts")?,
        t0: f.f64("clock.t0")?,
        k: f.count("clock.k")?,
        t: f.f64("clock.t")?,
        meas: read_measured(f, "clock.meas")?,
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

/// Writes a measured state as the fields `{prefix}.*`, one per quantity.
pub(super) fn write_measured(w: &mut FieldWriter, prefix: &str, m: &Measured) {
    let quat = |q: &UnitQuaternion<f64>| {
        let q = q.quaternion();
        [q.w, q.i, q.j, q.k]
    };
    let n = |name: &str| format!("{prefix}.{name}");
    w.f64s(&n("q"), m.q.as_slice())
        .f64s(&n("qd"), m.qd.as_slice())
        .f64s(&n("base.r"), m.base.r.as_slice())
        .f64s(&n("base.quat"), &quat(&m.base.q))
        .f64s(&n("base.v"), m.base.v.as_slice())
        .f64s(&n("base.w"), m.base.w.as_slice())
        .f64s(&n("ee.r"), m.ee.p.as_slice())
        .f64s(&n("ee.quat"), &quat(&m.ee.q));
}

/// Reads what [`write_measured`] wrote.
pub(super) fn read_measured(f: &Fields, prefix: &str) -> Result<Measured, FieldError> {
    let n = |name: &str| format!("{prefix}.{name}");
    let quat = |name: &str| {
        let [w, i, j, k] = f.array::<4>(&n(name))?;
        Ok::<_, FieldError>(UnitQuaternion::new_unchecked(Quaternion::new(w, i, j, k)))
    };
    let v3 = |name: &str| f.array::<3>(&n(name)).map(Vector3::from);
    Ok(Measured {
        q: Vector6::from(f.array::<6>(&n("q"))?),
        qd: Vector6::from(f.array::<6>(&n("qd"))?),
        base: BaseState {
            r: v3("base.r")?,
            q: quat("base.quat")?,
            v: v3("base.v")?,
            w: v3("base.w")?,
        },
        ee: Pose::new(v3("ee.r")?, quat("ee.quat")?),
    })
}
