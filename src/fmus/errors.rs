//! The errors of the model code that the FMU glue passes on with `?`, each
//! an error of the FMI call (`ModelStatus::Error`) whose message is the
//! error's own text. One `From` per type, so an error type nobody wired
//! does not become an FMI error silently: a new one gets its line here (the
//! layer's own `FieldError` is converted in `fmi_layer::model`).

use crate::control::planner::PlannerError;
use crate::control::sampled::{SampleError, SetupFailure};
use crate::control::tracker::TrackerError;
use crate::fmi::ModelError;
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
        Self::error(e.to_string())
    }
}

/// The tracker cannot be set up or has no answer.
impl From<TrackerError> for ModelError {
    fn from(e: TrackerError) -> Self {
        Self::error(e.to_string())
    }
}

/// The sampled-data controller cannot be set up from its parameters.
impl From<SetupFailure> for ModelError {
    fn from(e: SetupFailure) -> Self {
        Self::error(e.to_string())
    }
}

/// The sampled-data controller has no answer at a sample.
impl From<SampleError> for ModelError {
    fn from(e: SampleError) -> Self {
        Self::error(e.to_string())
    }
}
