//! The controller's log messages: what the sampled-data controller reports
//! ([`SampleEvent`], its counts), and the measured inputs never set.

use super::MEASURED;
use crate::control::sampled::{SampleEvent, SampledController};
use crate::fmi::ModelLog;
use crate::fmtnum::Num;

/// The warning about measured inputs never set (`inputs_set`: bit `i` set
/// for the measured input `i` that was).
pub(super) fn unset_inputs(inputs_set: u32) -> String {
    format!(
        "the outputs are computed from the start values of measured inputs that were never set ({}), not from the plant: \
         the master must pass the plant's outputs to every measured input in Initialization Mode, or set them before it \
         reads an output or steps; until all are set, every output read and every step returns a warning status \
         (this message is logged once)",
        unset_input_names(inputs_set).join(", ")    )
}

/// The measured inputs not set yet (bit `i` of `inputs_set` clear: the
/// measured input `i` of [`MEASURED`] order): a vector by its name when none
/// of its elements was set, else the elements (`q[2]`, ...).
fn unset_input_names(inputs_set: u32) -> Vec<String> {
    let mut names = Vec::new();
    let mut bit = 0;
    for (name, n) in MEASURED {
        let unset: Vec<usize> = (1..=n)
            .filter(|i| inputs_set & (1 << (bit + i - 1)) == 0)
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

/// Logs what a communication step reported: the first failed prediction
/// and the first step off the grid (later ones are counted, [`summary`]).
pub(super) fn step_event(log: &mut dyn ModelLog, e: &SampleEvent, ts: f64) {
    match e {
        SampleEvent::PredictionFailed { failure: f, count } => {
            if *count == 1 {
                log.warning(&format!(
                    "the state at t = {} s predicted from the sample at t = {} s (ctrl.delay) failed: {}; \
                     set ctrl.delay = off if the measured inputs are set before tau is read; \
                     the controller computed the outputs at t = {} s from the measured inputs as they were instead (the torque of a Gauss-Seidel master; further failed predictions are counted and reported at the end)",
                    Num(f.t),
                    Num(f.from),
                    f.error,
                    Num(f.t)
                ));
            }
        }
        SampleEvent::OffGrid {
            t,
            h,
            skipped,
            t_sample,
            hold,
            count,
        } => {
            if *count == 1 {
                log.warning(&format!(
                    "the step from t = {} s over h = {} s jumps over {skipped} sample instant{} startTime + k ctrl.Ts (ctrl.Ts = {} s): \
                     the controller samples at t = {} s only, after holding its outputs for {} s, so the loop is no longer the \
                     sampled-data system at ctrl.Ts; steps that end on every sample instant (h = ctrl.Ts, or steps that add up \
                     to it) keep it one (further such steps are counted and reported at the end)",
                    Num(*t),
                    Num(*h),
                    if *skipped == 1 { "" } else { "s" },
                    Num(ts),
                    Num(*t_sample),
                    Num(*hold)
                ));
            }
        }
    }
}

/// Logs the counts of a run at `fmi2Terminate`: steps off the grid and
/// failed predictions.
pub(super) fn summary(log: &mut dyn ModelLog, ctl: &SampledController) {
    let (c, failures) = (ctl.clock(), ctl.state.prediction_failures);
    if c.misaligned > 0 {
        log.warning(&format!(
            "{} of {} communication steps jumped over sample instants startTime + k ctrl.Ts (ctrl.Ts = {} s); at each the controller sampled at the step's end only",
            c.misaligned,
            c.steps,
            Num(c.ts)
        ));
    }
    if failures > 0 {
        log.warning(&format!(
            "{failures} predictions of the state at a sample instant (ctrl.delay) failed in {} communication steps; at each the controller computed its outputs from the measured inputs as they were",
            c.steps
        ));
    }
}
