//! The errors of the model code that the FMU glue passes on with `?`, each
//! an error of the FMI call (`ModelStatus::Error`) whose message is the
//! error's own text. One `From` per type, so an error type nobody wired
//! does not become an FMI error silently: a new one gets its line here (the
//! layer's own `FieldError` is converted in `fmi_layer::model`). The
//! planner's and tracker's errors call their parameters by the controller's
//! variables (`plan_param_name`, `track_param_name`).

use crate::control::planner::PlannerError;
use crate::control::sampled::{SampleError, SetupFailure};
use crate::control::tracker::TrackerError;
use crate::fmi::ModelError;
use crate::fmtnum::Num;
use crate::fmus::controller::{plan_param_name, track_param_name};
use crate::model::params::ParamError;
use crate::model::simulation::StartError;

/// A robot parameter the glue read is invalid (`Params::validate`, `rod.n`, `disc.n`).
impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        Self::error(e.to_string())
    }
}

/// The plant's start state or the controller's predictor cannot be set up.
impl From<StartError> for ModelError {
    fn from(e: StartError) -> Self {
        Self::error(e.to_string())
    }
}

/// The planner cannot be set up or has no answer.
impl From<PlannerError> for ModelError {
    fn from(e: PlannerError) -> Self {
        Self::error(e.named(plan_param_name).to_string())
    }
}

/// The tracker cannot be set up or has no answer.
impl From<TrackerError> for ModelError {
    fn from(e: TrackerError) -> Self {
        Self::error(e.named(track_param_name).to_string())
    }
}

/// The sampled-data controller cannot be set up from its parameters.
impl From<SetupFailure> for ModelError {
    fn from(e: SetupFailure) -> Self {
        match e {
            SetupFailure::Planner(e) => e.into(),
            SetupFailure::Tracker(e) => e.into(),
            SetupFailure::Predictor(e) => e.into(),
        }
    }
}

/// The sampled-data controller has no answer at a sample.
impl From<SampleError> for ModelError {
    fn from(e: SampleError) -> Self {
        match e {
            SampleError::Start(e) => e.into(),
            SampleError::Planner { t, error } => Self::error(format!(
                "planner at t = {} s: {}",
                Num(t),
                error.named(plan_param_name)
            )),
            SampleError::Tracker { t, error } => Self::error(format!(
                "tracker at t = {} s: {}",
                Num(t),
                error.named(track_param_name)
            )),
            SampleError::NotFinite { .. } => Self::error(e.to_string()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::planner::PlannerParam;
    use crate::control::tracker::TrackerParam;

    fn message(e: impl Into<ModelError>) -> String {
        e.into().message
    }

    #[test]
    fn planner_and_tracker_errors_name_the_controller_variables() {
        assert_eq!(
            message(PlannerError::Param(PlannerParam::LambdaMax, -1.0)),
            "planner parameter plan.lambda_max = -1 is out of range"
        );
        assert_eq!(
            message(SetupFailure::Planner(PlannerError::Param(
                PlannerParam::QStart,
                f64::NAN
            ))),
            "planner parameter plan.q_start = NaN is out of range"
        );
        assert_eq!(
            message(PlannerError::Steps(2e6)),
            format!(
                "planner parameter plan.h_max (internal steps per communication step) = {} is out of range",
                Num(2e6)
            )
        );
        assert_eq!(
            message(SetupFailure::Tracker(TrackerError::Param(
                TrackerParam::K,
                -1.0
            ))),
            "tracker parameter ctrl.k = -1 is out of range"
        );
        assert_eq!(
            message(TrackerError::InputNeedsBending),
            "the tracker's parameters do not go together: tau.coords = bending needs ctrl.coords = bending \
             (the paper law's force conjugate to q has no image in x where a segment is straight)"
        );
        // the errors that name no parameter read as the library writes them
        let e = SampleError::Planner {
            t: 0.5,
            error: PlannerError::NonFinite,
        };
        assert_eq!(message(e.clone()), e.to_string());
        let e = SampleError::Tracker {
            t: 0.5,
            error: TrackerError::Dynamics,
        };
        assert_eq!(message(e.clone()), e.to_string());
    }
}
