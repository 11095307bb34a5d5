//! The contract between the generic FMI layer and one FMU's model code.

use model_description::ModelDescription;

/// Status a model operation reports back to the layer (maps onto `fmi2Status`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelStatus {
    /// `fmi2Warning`: the call succeeded, a warning was logged. (Returned in
    /// an `Err`, the layer treats the operation as done and logs the message
    /// under `logStatusWarning`.)
    Warning,
    /// `fmi2Discard`: the step could not be completed, state unchanged.
    Discard,
    /// `fmi2Error`: the call failed; the instance enters the error state.
    Error,
}

/// An error from model code: status plus a message that names the function's
/// subject (parameter, variable, value).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub status: ModelStatus,
    pub message: String,
}

impl ModelError {
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: ModelStatus::Error,
            message: message.into(),
        }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: ModelStatus::Discard,
            message: message.into(),
        }
    }
}

pub type ModelResult<T = ()> = Result<T, ModelError>;

/// A saved FMU state that cannot be read back (or a value that cannot be
/// stored in one) fails the FMI call with the field's message. The model
/// code's own errors are converted by the FMU crate, one `From` per type.
impl From<crate::fields::FieldError> for ModelError {
    fn from(e: crate::fields::FieldError) -> Self {
        Self::error(e.to_string())
    }
}

/// What an event iteration leaves ([`FmuModel::update_discrete_states`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DiscreteUpdate {
    /// The absolute time (s) of the next time event, if there is one: the
    /// host must stop its integration there and enter Event Mode; setting a
    /// later time before that is an error.
    pub next_event_time: Option<f64>,
}

/// Where model code sends non-error messages; the layer decides (from
/// `fmi2SetDebugLogging` and the categories) whether they reach the importer.
pub trait ModelLog {
    /// Category `logStatusWarning`; the calling function's status becomes `fmi2Warning`.
    fn warning(&mut self, message: &str);
    /// Category `logEvents`: noteworthy model events (initialization, a
    /// summary of the run at terminate, ...).
    fn event(&mut self, message: &str);
    /// The calling function's status becomes `fmi2Warning` for a condition
    /// whose message an earlier call logged ([`ModelLog::warning`]); nothing
    /// is sent. Default: nothing (a log that keeps no status).
    fn repeat_warning(&mut self) {}
    /// Category `logIntegrator`: the integrator's work over one
    /// communication step (internal steps taken, rejected, ...).
    /// The message is formatted only where the category is on (it is sent
    /// at every communication step).
    fn integrator(&mut self, message: std::fmt::Arguments<'_>);
}

/// One FMU's model: its variables' values, its parameters' validation and its
/// time stepping. The layer has already checked, before any of these is called:
/// the state machine, the value reference (it exists and has the right type),
/// causality/variability against the current state, that a Real value is finite,
/// and the communication point and step size. Model code only computes.
///
/// Values: every variable is addressed by its value reference from
/// [`FmuModel::description`]. Getters take `&mut self` so an output that
/// depends on inputs can be recomputed lazily after an input was set.
pub trait FmuModel: Send {
    /// The static description this model was built from (same object the XML
    /// is written from).
    fn description(&self) -> &'static ModelDescription;

    /// Put every variable back to its start value and the model back to the
    /// state right after instantiation (used by `fmi2Reset`).
    fn reset(&mut self);

    fn get_real(&mut self, vr: u32) -> f64;
    fn get_integer(&mut self, vr: u32) -> i32;
    fn get_boolean(&mut self, vr: u32) -> bool;

    /// Set one value. A value outside its variable's declared range, or an
    /// input the model cannot take, is rejected here (no data changed);
    /// checks that need several parameters together belong in
    /// [`FmuModel::exit_initialization_mode`].
    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult;
    fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult;
    fn set_boolean(&mut self, vr: u32, value: bool) -> ModelResult;

    /// Sets the variable `name` with its own type's setter (`value`
    /// converted: an Integer or Enumeration truncated, a Boolean true when
    /// non-zero); an error if there is no such variable.
    fn set_by_name(&mut self, name: &str, value: f64) -> ModelResult {
        let Some(var) = self.description().variable_by_name(name) else {
            return Err(ModelError::error(format!("no variable named {name}")));
        };
        let vr = var.value_reference;
        match var.var_type {
            model_description::VarType::Real { .. } => self.set_real(vr, value),
            model_description::VarType::Integer { .. }
            | model_description::VarType::Enumeration { .. } => self.set_integer(vr, value as i32),
            model_description::VarType::Boolean { .. } => self.set_boolean(vr, value != 0.0),
        }
    }

    /// Brings every output that depends on the inputs up to date before
    /// `fmi2GetReal` reads the Reals `vr` (not empty; direct feedthrough).
    /// An output that cannot be computed for the current inputs (e.g. they
    /// overflow it) is an error of that `fmi2GetReal` call, never a
    /// non-finite value; a warning goes to `log` (the call then answers
    /// `fmi2Warning`). Default: nothing to do.
    fn update_outputs(&mut self, _vr: &[u32], _log: &mut dyn ModelLog) -> ModelResult {
        Ok(())
    }

    /// `fmi2SetupExperiment`: tolerance (if defined), start time, stop time (if defined).
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>);

    /// `fmi2ExitInitializationMode`: validate every parameter (an error names the
    /// parameter and its value), build the model and compute the initial state
    /// and outputs. On error nothing the importer can observe may have changed
    /// except the instance being in the error state.
    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> ModelResult;

    /// `fmi2DoStep` from `t` over `h` (both already checked: `h > 0`, finite,
    /// `t` matches the end of the previous step). On error the model's state must
    /// be what it was before the call (so a master can retry or roll back).
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn ModelLog) -> ModelResult;

    // ----- Model Exchange (FMI 2.0 section 3) -------------------------------
    //
    // An FMU whose description has `<ModelExchange>` implements these; the
    // layer has checked the state machine, the array lengths (the number of
    // states of [`FmuModel::continuous_states`]) and that every state value
    // is finite. The defaults are those of an FMU without continuous states.

    /// Called once after instantiation for an instance of Model Exchange
    /// (the importing tool integrates the states; a model may report that,
    /// and keeps it across `fmi2Reset` and FMU states). Default: nothing.
    fn set_model_exchange(&mut self) {}

    /// The number of continuous states (the length of the state vector of
    /// `fmi2GetContinuousStates` and `fmi2SetContinuousStates`).
    fn continuous_states(&self) -> usize {
        0
    }

    /// `fmi2SetTime`: the time the next derivatives and outputs are of.
    fn set_time(&mut self, _t: f64) {}

    /// `fmi2SetContinuousStates`: `x` has [`FmuModel::continuous_states`]
    /// finite values. A state the model cannot take is `Discard`.
    fn set_continuous_states(&mut self, _x: &[f64]) -> ModelResult {
        Ok(())
    }

    /// `fmi2GetContinuousStates` (after initialization, and in
    /// Initialization Mode the initial states).
    fn get_continuous_states(&mut self, _x: &mut [f64]) -> ModelResult {
        Ok(())
    }

    /// `fmi2GetDerivatives`: the time derivative of the states at the
    /// current time, states and inputs. Dynamics that cannot be evaluated
    /// there are `Discard` (the host may retry with a smaller step).
    fn get_derivatives(&mut self, _dx: &mut [f64]) -> ModelResult {
        Ok(())
    }

    /// `fmi2GetNominalsOfContinuousStates`.
    fn nominals_of_continuous_states(&self, nominals: &mut [f64]) {
        nominals.fill(1.0);
    }

    /// `fmi2GetDirectionalDerivative` (FMI 2.0 section 2.1.9): `out[i] =
    /// sum_j d unknowns[i] / d knowns[j] * seed[j]` at the current point,
    /// which the call must leave as it was (later results bit for bit the
    /// same). The layer has checked that the description says it is
    /// provided, that every value reference is a Real, that each unknown is
    /// an output, a state derivative or (in Initialization Mode) an initial
    /// unknown and each known a continuous state or an input (Co-Simulation:
    /// an input), that the lengths agree and that the seed is finite.
    /// Default: not provided.
    fn directional_derivative(
        &mut self,
        _unknowns: &[u32],
        _knowns: &[u32],
        _seed: &[f64],
        _out: &mut [f64],
    ) -> ModelResult {
        Err(ModelError::error(
            "this FMU provides no directional derivatives",
        ))
    }

    /// `fmi2CompletedIntegratorStep` and the end of an event iteration:
    /// the host accepted the current states (a model keeps what it carries
    /// from one accepted point to the next, e.g. an angle's branch).
    fn completed_integrator_step(&mut self, _log: &mut dyn ModelLog) -> ModelResult {
        Ok(())
    }

    /// One event iteration (`fmi2NewDiscreteStates`, `fmi3UpdateDiscreteStates`)
    /// at the time `t`, after [`FmuModel::completed_integrator_step`]
    /// accepted the point: a model with discrete states updates them from
    /// the inputs set now and says when its next time event is. Default:
    /// nothing to do, no time event.
    fn update_discrete_states(
        &mut self,
        _t: f64,
        _log: &mut dyn ModelLog,
    ) -> ModelResult<DiscreteUpdate> {
        Ok(DiscreteUpdate::default())
    }

    /// `fmi2Terminate`: a chance to report a summary of the run (the
    /// instance then is terminated whatever this logs).
    fn terminate(&mut self, _log: &mut dyn ModelLog) {}

    /// Deep copy for `fmi2GetFMUstate`.
    fn clone_model(&self) -> Box<dyn FmuModel>;

    /// Append the model's complete state (every variable value and internal
    /// state) to `out`, in a fixed little-endian format.
    fn serialize(&self, out: &mut Vec<u8>);

    /// Inverse of [`FmuModel::serialize`]; a malformed or truncated buffer is an
    /// error and leaves `self` unchanged.
    fn deserialize(&mut self, bytes: &[u8]) -> ModelResult;
}

/// An entry of the FMU registry: how the layer finds and builds a model from
/// the GUID that `fmi2Instantiate` receives.
pub struct FmuEntry {
    /// The FMU's description (GUID included), built once.
    pub description: fn() -> &'static ModelDescription,
    /// Builds a new model with every variable at its start value.
    pub instantiate: fn() -> Box<dyn FmuModel>,
}
