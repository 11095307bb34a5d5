//! The safe-Rust core of one FMU instance. Each method mirrors one FMI 2.0
//! function (standard sections 2.1 and 4.2), checks the state machine through
//! [`super::state::allowed`], validates its arguments, calls the model and
//! returns the `fmi2Status`. Every `fmi2Error` puts the instance into the
//! error state and is logged; the C ABI in [`super::abi`] only converts
//! pointers into the `Option`s and slices these methods take (`None` = a NULL
//! pointer where the array length is > 0).

use std::any::Any;
use std::ffi::c_int;
use std::fmt;

use model_description::fmi3::{Type3, Variable3};
use model_description::ModelDescription;

use super::fmustate::{interface_name, FmuState, LayerState};
use super::index::{index3, Dependency3, Index3, Kind, Target3, VarIndex};
use super::logging::{Item, ListItem, LogCategory, LogSink, Logger, OptList};
use super::model::{DiscreteUpdate, FmuEntry, FmuModel, ModelError, ModelResult, ModelStatus};
use super::state::{allowed, Api, Func, Interface, MachineState};
use super::types::{
    fmi2EventInfo, fmi2FMUstate, Fmi2Status, Fmi2StatusKind, Fmi2Type, Fmi3DependencyKind,
};
use fmtnum::Num;
use model_description::writer::{causality_str, variability_str};

/// Relative tolerance of the communication point check in `fmi2DoStep`.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The end of every message of a call that returns `fmi2Error`: every such
/// call leaves the instance in the error state, where these calls lead out.
pub const ERROR_STATE_NEXT: &str = "the instance is now in the error state; go on with fmi2SetFMUstate (a state saved earlier), fmi2Reset, or fmi2FreeInstance";

/// [`ERROR_STATE_NEXT`] of an FMI 3.0 instance.
pub const ERROR_STATE_NEXT3: &str = "the instance is now in the error state; go on with fmi3SetFMUState (a state saved earlier), fmi3Reset, or fmi3FreeInstance";

/// The end of every message of a failed `fmi2Instantiate`.
pub const NOT_INSTANTIATED: &str =
    "no instance was created (fmi2Instantiate returns NULL); call fmi2Instantiate again with corrected arguments";

/// [`NOT_INSTANTIATED`] of `fmi3InstantiateCoSimulation`.
pub const NOT_INSTANTIATED3: &str =
    "no instance was created (fmi3InstantiateCoSimulation returns NULL); call it again with corrected arguments";

/// Logs why `fmi2Instantiate` (or, for a logger of FMI 3.0,
/// `fmi3InstantiateCoSimulation`) fails: the one place these messages are ended.
#[cold]
pub fn instantiate_failed(logger: &mut Logger, reason: fmt::Arguments<'_>) {
    instantiate_failed_as(logger, Func::Instantiate, reason)
}

/// [`instantiate_failed`] of the instantiation function `func`.
#[cold]
pub fn instantiate_failed_as(logger: &mut Logger, func: Func, reason: fmt::Arguments<'_>) {
    logger.begin(func);
    let next = match (logger.api(), func) {
        (Api::Fmi2, _) => NOT_INSTANTIATED,
        (Api::Fmi3, Func::Fmi3InstantiateModelExchange) => NOT_INSTANTIATED3_ME,
        (Api::Fmi3, _) => NOT_INSTANTIATED3,
    };
    logger.error(format_args!("{reason}; {next}"));
}

/// [`NOT_INSTANTIATED`] of `fmi3InstantiateModelExchange`.
pub const NOT_INSTANTIATED3_ME: &str =
    "no instance was created (fmi3InstantiateModelExchange returns NULL); call it again with corrected arguments";

/// `Display` of the states in `mask`, e.g. `stepComplete or stepFailed`.
struct States(super::state::StateMask);

impl fmt::Display for States {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<&str> = MachineState::ALL
            .iter()
            .filter(|s| self.0 & s.bit() != 0)
            .map(|s| s.name())
            .collect();
        match names.split_last() {
            None => f.write_str("no state"),
            Some((last, [])) => f.write_str(last),
            Some((last, rest)) => write!(f, "{} or {last}", rest.join(", ")),
        }
    }
}

/// `Display` of an optional real argument (`undefined` for `None`).
struct OptNum(Option<f64>);

impl fmt::Display for OptNum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(x) => fmt::Display::fmt(&Num(x), f),
            None => f.write_str("undefined"),
        }
    }
}

/// One instance of an FMU: its model, the layer's state and its logger.
pub struct Instance {
    name: String,
    description: &'static ModelDescription,
    index: VarIndex,
    model: Box<dyn FmuModel>,
    layer: LayerState,
    logger: Logger,
    scratch_real: Vec<f64>,
    scratch_int: Vec<i32>,
    scratch_bool: Vec<bool>,
    /// The FMI 3.0 variables, for an instance created through FMI 3.0.
    fmi3: Option<&'static Index3>,
    /// FMI 2.0 value references of the elements an FMI 3.0 setter addresses.
    scratch_vr: Vec<u32>,
    /// The interface type the instance was created for: Co-Simulation or
    /// Model Exchange (whose state machine it then follows).
    interface: Interface,
}

/// Starts a method: sets the function for the log prefix, traces the call
/// (its arguments evaluated and formatted only if `logCalls` is on) and
/// returns `fmi2Error` if the state machine forbids the call.
macro_rules! enter {
    ($self:ident, $func:expr) => {
        enter!($self, $func, "")
    };
    ($self:ident, $func:expr, $($fmt:tt)*) => {{
        $self.logger.begin($func);
        if $self.logger.enabled(LogCategory::Calls) {
            $self.logger.call(format_args!($($fmt)*));
        }
        if !allowed($self.logger.current(), $self.layer.machine) || $self.wrong_interface() {
            return $self.forbidden();
        }
    }};
}

/// The `Ok` value of a check, or returns its `Err` status from the method
/// (the `?` of the methods that return an `fmi2Status`).
macro_rules! check {
    ($result:expr) => {
        match $result {
            Ok(value) => value,
            Err(status) => return status,
        }
    };
}

/// Defines typed getters (`&mut self, vr, values`) that log their call as
/// `$func` with `$log` and forward to `$how` (rows: see the table).
macro_rules! getters {
    ($($(#[$doc:meta])* $name:ident($func:ident, $log:literal, $t:ty) $(+ $refresh:ident)?
        => $how:ident($first:expr; $($arg:expr),*);)*) => {$(
        $(#[$doc])*
        pub fn $name(&mut self, vr: Option<&[u32]>, values: Option<&mut [$t]>) -> Fmi2Status {
            enter!(self, Func::$func, $log, OptList(vr));
            $(check!(self.$refresh(vr));)?
            self.$how($first, vr, values, $($arg),*)
        }
    )*};
}

/// Defines typed setters (`&mut self, vr, values`), as [`getters`].
macro_rules! setters {
    ($($(#[$doc:meta])* $name:ident($func:ident, $log:literal, $t:ty)
        => $how:ident($first:expr; $($arg:expr),*);)*) => {$(
        $(#[$doc])*
        pub fn $name(&mut self, vr: Option<&[u32]>, values: Option<&[$t]>) -> Fmi2Status {
            enter!(self, Func::$func, $log, OptList(vr), OptList(values));
            self.$how($first, vr, values, $($arg),*)
        }
    )*};
}

/// How a setter takes a value of the C type `I` into the model's `T`: why
/// a value is refused (`invalid`), its conversion, the model's getter and
/// setter, and the instance's scratch buffer of old values.
struct SetAccess<I, T: 'static> {
    invalid: fn(I) -> Option<&'static str>,
    conv: fn(I) -> T,
    get: fn(&mut dyn FmuModel, u32) -> T,
    set: fn(&mut dyn FmuModel, u32, T) -> ModelResult,
    scratch: fn(&mut Instance) -> &mut Vec<T>,
}

/// Reals (`fmi2Real`, `fmi3Float64`): NaN and ±Inf are refused.
const FINITE_REAL: SetAccess<f64, f64> = SetAccess {
    invalid: |v| (!v.is_finite()).then_some("is not finite"),
    conv: |v| v,
    get: |m, r| m.get_real(r),
    set: |m, r, v| m.set_real(r, v),
    scratch: |s| &mut s.scratch_real,
};

/// Integers (`fmi2Integer`, `fmi3Int32`).
const INTEGER: SetAccess<i32, i32> = SetAccess {
    invalid: |_| None,
    conv: |v| v,
    get: |m, r| m.get_integer(r),
    set: |m, r, v| m.set_integer(r, v),
    scratch: |s| &mut s.scratch_int,
};

/// FMI 3.0's Enumerations are `fmi3Int64`: a value outside the 32-bit range
/// of their items is refused.
const INT64_ENUM: SetAccess<i64, i32> = SetAccess {
    invalid: |v| {
        i32::try_from(v)
            .is_err()
            .then_some("is no item of the Enumeration (out of the 32-bit range of its items)")
    },
    conv: |v| v as i32,
    get: |m, r| m.get_integer(r),
    set: |m, r, v| m.set_integer(r, v),
    scratch: |s| &mut s.scratch_int,
};

/// FMI 2.0's `fmi2Boolean` is an `int`: any nonzero value is true.
const INT_BOOL: SetAccess<c_int, bool> = SetAccess {
    invalid: |_| None,
    conv: |v| v != 0,
    get: |m, r| m.get_boolean(r),
    set: |m, r, v| m.set_boolean(r, v),
    scratch: |s| &mut s.scratch_bool,
};

/// FMI 3.0's `fmi3Boolean` is a C `bool`: a byte other than 0 or 1 is refused.
const C_BOOL: SetAccess<u8, bool> = SetAccess {
    invalid: |v| (v > 1).then_some("is not a C bool (0 or 1)"),
    conv: |v| v != 0,
    get: |m, r| m.get_boolean(r),
    set: |m, r, v| m.set_boolean(r, v),
    scratch: |s| &mut s.scratch_bool,
};

/// Where `fmi2GetFMUstate` and `fmi2DeSerializeFMUstate` put their FMU
/// state: over a state the importer passed in (`*FMUstate`), or as a new
/// one into the NULL `*FMUstate`.
pub enum StateSlot<'a> {
    Reuse(&'a mut FmuState),
    New(&'a mut fmi2FMUstate),
}

impl StateSlot<'_> {
    /// Whether an existing state is overwritten.
    fn reuses(&self) -> bool {
        matches!(self, StateSlot::Reuse(_))
    }

    fn put(self, st: FmuState) {
        match self {
            StateSlot::Reuse(target) => *target = st,
            StateSlot::New(p) => *p = Box::into_raw(Box::new(st)) as fmi2FMUstate,
        }
    }
}

/// The value pointer of an `fmi2Get*Status` function, by the function
/// (`Null`: NULL); where a status can be reported, its place.
pub enum StatusValue<'a> {
    Null,
    Status,
    Real(&'a mut f64),
    Integer,
    Boolean(&'a mut c_int),
    String,
}

/// Why a value reference was rejected.
enum BadVr {
    Unknown,
    WrongType(usize),
}

/// Text of a panic payload.
fn panic_text(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "(non-string panic payload)"
    }
}

impl Instance {
    /// `fmi2Instantiate` (section 2.1.5): finds the entry of `entries` whose
    /// GUID is `guid` and builds a fresh instance in the instantiated state.
    /// Fails (reason logged through `sink`) for a type other than
    /// Co-Simulation, an unknown GUID, an inconsistent description or a panic
    /// of the model constructor.
    pub fn instantiate(
        entries: &[FmuEntry],
        instance_name: &str,
        fmu_type: c_int,
        guid: &str,
        sink: Option<Box<dyn LogSink>>,
        logging_on: bool,
    ) -> Option<Instance> {
        let by_guid = || {
            match entries.iter().find(|e| (e.description)().guid == guid) {
            Some(entry) => Ok((entry, None)),
            None => Err(format!(
                "fmuGUID \"{guid}\" does not match the GUID of any FMU in this binary (use the guid of its modelDescription.xml)"
            )),
        }
        };
        let (found, interface) = match Fmi2Type::from_raw(fmu_type) {
            Some(Fmi2Type::CoSimulation) => (by_guid(), Interface::CoSimulation),
            Some(Fmi2Type::ModelExchange) => {
                let found = by_guid().and_then(|(entry, ix)| {
                    let md = (entry.description)();
                    if md.model_exchange.is_some() {
                        Ok((entry, ix))
                    } else {
                        Err(format!(
                            "fmuType fmi2ModelExchange is not supported: the FMU '{}' implements Co-Simulation only",
                            md.model_name
                        ))
                    }
                });
                (found, Interface::ModelExchange)
            }
            None => (
                Err(format!(
                    "fmuType {fmu_type} is not an fmi2Type (fmi2ModelExchange = 0, fmi2CoSimulation = 1)"
                )),
                Interface::CoSimulation,
            ),
        };
        let logger = Logger::for_api(sink, logging_on, Api::Fmi2);
        Self::build(found, interface, instance_name, logger, format_args!(
            "instanceName=\"{instance_name}\", fmuType={fmu_type}, fmuGUID=\"{guid}\", loggingOn={logging_on}"
        ))
    }

    /// The instance of the entry `found` (its description checked, its
    /// model built; with its FMI 3.0 variables for an FMI 3.0 instance), in
    /// the instantiated state, the call traced with its arguments `call`
    /// through `logger`; `None` (the reason logged) if the entry was not
    /// found (`Err`: why) or either fails.
    fn build(
        found: Result<(&FmuEntry, Option<&'static Index3>), String>,
        interface: Interface,
        instance_name: &str,
        mut logger: Logger,
        call: fmt::Arguments<'_>,
    ) -> Option<Instance> {
        let instantiation = match interface {
            Interface::ModelExchange if logger.api() == Api::Fmi3 => {
                Func::Fmi3InstantiateModelExchange
            }
            _ => Func::Instantiate,
        };
        logger.begin(instantiation);
        logger.call(call);
        let parts = found.and_then(|(entry, fmi3)| {
            let description = (entry.description)();
            let index = VarIndex::build(description).map_err(|e| {
                format!(
                    "invalid model description of '{}': {e}",
                    description.model_name
                )
            })?;
            let mut model = std::panic::catch_unwind(entry.instantiate)
                .map_err(|p| format!("panic while creating the model: {}", panic_text(&*p)))?;
            if interface == Interface::ModelExchange {
                model.set_model_exchange();
            }
            Ok((description, index, model, fmi3))
        });
        let (description, index, model, fmi3) = match parts {
            Ok(parts) => parts,
            Err(reason) => {
                instantiate_failed_as(&mut logger, instantiation, format_args!("{reason}"));
                return None;
            }
        };
        Some(Instance {
            name: instance_name.to_string(),
            description,
            index,
            model,
            layer: LayerState::fresh(),
            logger,
            scratch_real: Vec::new(),
            scratch_int: Vec::new(),
            scratch_bool: Vec::new(),
            fmi3,
            scratch_vr: Vec::new(),
            interface,
        })
    }

    /// Instance name given to `fmi2Instantiate`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU's description.
    pub fn description(&self) -> &'static ModelDescription {
        self.description
    }

    /// Current state of the state machine.
    pub fn state(&self) -> MachineState {
        self.layer.machine
    }

    /// Expected communication point of the next `fmi2DoStep`.
    pub fn time(&self) -> f64 {
        self.layer.time
    }

    /// Number of successful `fmi2DoStep` calls since instantiation/reset.
    pub fn step_count(&self) -> u64 {
        self.layer.step_count
    }

    // ----- helpers -------------------------------------------------------

    /// Logs an error, enters the error state, returns `fmi2Error`: the one
    /// place an `fmi2Error` is returned, so every such message ends with
    /// [`ERROR_STATE_NEXT`].
    #[cold]
    fn fail(&mut self, args: fmt::Arguments<'_>) -> Fmi2Status {
        self.layer.machine = MachineState::Error;
        let next = match self.logger.api() {
            Api::Fmi2 => ERROR_STATE_NEXT,
            Api::Fmi3 => ERROR_STATE_NEXT3,
        };
        self.logger.error(format_args!("{args}; {next}"));
        Fmi2Status::Error
    }

    /// Whether the current function is an FMI 2.0 function of the other
    /// interface type than this instance's (the table allows some Model
    /// Exchange functions in states a Co-Simulation instance is in too, and
    /// the status functions of Co-Simulation in terminated).
    #[inline]
    fn wrong_interface(&self) -> bool {
        let func = self.logger.current();
        let iface = func.interface();
        iface != Interface::Common && iface != self.interface && func.api() == Api::Fmi2
    }

    #[cold]
    fn forbidden(&mut self) -> Fmi2Status {
        let state = self.layer.machine;
        let func = self.logger.current();
        let other = match (func.interface(), self.interface) {
            (Interface::ModelExchange, Interface::CoSimulation) => Some("Co-Simulation"),
            (Interface::CoSimulation, Interface::ModelExchange) => Some("Model Exchange"),
            _ => None,
        };
        if let Some(other) = other {
            let kind = match func.interface() {
                Interface::ModelExchange => "Model Exchange",
                _ => "Co-Simulation",
            };
            return self.fail(format_args!(
                "not allowed in state {state}: {func} is a {kind} function, and this instance was instantiated for {other}"
            ));
        }
        let rule = match (self.logger.api(), self.interface) {
            (Api::Fmi2, Interface::ModelExchange) => "FMI 2.0 section 3.2.3",
            (Api::Fmi2, _) => "FMI 2.0 section 4.2.4",
            (Api::Fmi3, Interface::ModelExchange) => "FMI 3.0 Model Exchange state machine",
            (Api::Fmi3, _) => "FMI 3.0 Co-Simulation state machine, without event mode",
        };
        self.fail(format_args!(
            "not allowed in state {state}, only in {} ({rule})",
            States(func.allowed_states())
        ))
    }

    /// The C name of `func` in this instance's API.
    fn api_name(&self, func: Func) -> &'static str {
        func.in_api(self.logger.api()).name()
    }

    /// An argument's name in this instance's standard: `fmi2` in FMI 2.0,
    /// `fmi3` in FMI 3.0.
    fn arg_name(&self, fmi2: &'static str, fmi3: &'static str) -> &'static str {
        match self.logger.api() {
            Api::Fmi2 => fmi2,
            Api::Fmi3 => fmi3,
        }
    }

    #[cold]
    fn null_arg(&mut self, what: &str) -> Fmi2Status {
        self.fail(format_args!("argument {what} is NULL"))
    }

    /// The argument `what` (`None`: it is NULL, the call's error).
    fn required<T>(&mut self, arg: Option<T>, what: &str) -> Result<T, Fmi2Status> {
        arg.ok_or_else(|| self.null_arg(what))
    }

    /// The `vr`/`value` pair of a getter or setter: neither NULL, equal lengths.
    fn array_args<'v, T, V: AsRef<[T]>>(
        &mut self,
        vr: Option<&'v [u32]>,
        value: Option<V>,
    ) -> Result<(&'v [u32], V), Fmi2Status> {
        let vr = self.required(vr, "vr")?;
        let value = self.required(value, "value")?;
        let n = value.as_ref().len();
        if vr.len() != n {
            return Err(self.fail(format_args!(
                "vr and value have different lengths ({} and {n})",
                vr.len()
            )));
        }
        Ok((vr, value))
    }

    /// `fmi2OK`, or `fmi2Warning` if a warning was issued during the call.
    #[inline]
    fn done(&self) -> Fmi2Status {
        if self.logger.warned() {
            Fmi2Status::Warning
        } else {
            Fmi2Status::OK
        }
    }

    /// The outcome of a model call that may warn: a warning is logged (the
    /// call then answers `fmi2Warning` through [`Instance::done`]) and counts
    /// as done; any other error is returned.
    fn unless_warning(&mut self, result: ModelResult) -> ModelResult {
        match result {
            Err(e) if e.status == ModelStatus::Warning => {
                self.logger.warning(format_args!("{}", e.message));
                Ok(())
            }
            other => other,
        }
    }

    /// Maps a model error onto the call's status (Error: error state).
    fn model_error(&mut self, e: ModelError) -> Fmi2Status {
        match e.status {
            ModelStatus::Error => self.fail(format_args!("{}", e.message)),
            ModelStatus::Discard => {
                let state = self.layer.machine;
                self.logger.discard(format_args!(
                    "{}; nothing was changed, the instance stays in state {state}",
                    e.message
                ));
                Fmi2Status::Discard
            }
            ModelStatus::Warning => {
                self.logger.warning(format_args!("{}", e.message));
                Fmi2Status::Warning
            }
        }
    }

    /// An argument the C layer found unusable (NULL, foreign FMU state, ...):
    /// logged as `func: reason`, error state.
    pub fn reject(&mut self, func: Func, reason: fmt::Arguments<'_>) -> Fmi2Status {
        self.logger.begin(func);
        self.fail(reason)
    }

    /// A panic escaped model code during `func`: logged, error state.
    pub fn panicked(&mut self, func: Func, payload: &(dyn Any + Send)) -> Fmi2Status {
        self.logger.begin(func);
        let text = panic_text(payload);
        self.fail(format_args!("panic in model code: {text}"))
    }

    /// `fmi2FreeInstance` (the C layer frees the memory): traces the call.
    pub fn free_instance(&mut self) {
        self.logger.begin(Func::FreeInstance);
        self.logger.call(format_args!(""));
    }

    #[inline]
    fn lookup(&self, vr: u32, kind: Kind) -> Result<usize, BadVr> {
        match self.index.position(vr) {
            Some(pos) if self.index.info(pos).kind == kind => Ok(pos),
            Some(pos) => Err(BadVr::WrongType(pos)),
            None => Err(BadVr::Unknown),
        }
    }

    #[cold]
    fn bad_vr(
        &mut self,
        vr: u32,
        kind: &str,
        why: BadVr,
        value: Option<&dyn fmt::Display>,
    ) -> Fmi2Status {
        let value = value.map_or(String::new(), |v| format!(" (value {v})"));
        match why {
            BadVr::Unknown => self.fail(format_args!(
                "unknown value reference {vr} for a variable of type {kind}{value}"
            )),
            BadVr::WrongType(pos) => {
                let var = &self.description.variables[pos];
                let actual = self.index.info(pos).kind.name();
                self.fail(format_args!(
                    "variable '{}' (vr {vr}) is of type {actual}, not {kind}{value}",
                    var.name
                ))
            }
        }
    }

    // ----- logging -------------------------------------------------------

    /// `fmi2SetDebugLogging` (section 2.1.5): `categories` `None` (nCategories
    /// = 0) enables every category; an unknown name is an error and changes
    /// nothing.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: Option<&[&str]>,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::SetDebugLogging,
            "loggingOn={logging_on}, categories={}",
            OptList(categories)
        );
        match self.logger.configure(logging_on, categories) {
            Ok(()) => self.done(),
            Err(e) => self.fail(format_args!("{e}")),
        }
    }

    // ----- life cycle ----------------------------------------------------

    /// `fmi2SetupExperiment` (section 2.1.6): records the start time (the
    /// first communication point), passes tolerance/stop time only if defined.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi2Status {
        self.experiment(Func::SetupExperiment, tolerance, start_time, stop_time)
    }

    /// The experiment of `fmi2SetupExperiment` and of
    /// `fmi3EnterInitializationMode` (`func`): checks it, hands it to the
    /// model and records it.
    fn experiment(
        &mut self,
        func: Func,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi2Status {
        enter!(
            self,
            func,
            "tolerance={}, startTime={}, stopTime={}",
            OptNum(tolerance),
            Num(start_time),
            OptNum(stop_time)
        );
        if !start_time.is_finite() {
            return self.fail(format_args!("startTime {} is not finite", Num(start_time)));
        }
        if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
            return self.fail(format_args!(
                "tolerance {} must be finite and > 0",
                Num(tol)
            ));
        }
        if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
            return self.fail(format_args!(
                "stopTime {} must be finite and >= startTime {}",
                Num(stop),
                Num(start_time)
            ));
        }
        self.start_experiment(tolerance, start_time, stop_time);
        self.layer.tolerance = tolerance;
        self.layer.stop_time = stop_time;
        self.done()
    }

    /// Hands the experiment to the model and records its start time, the
    /// first communication point.
    fn start_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) {
        self.model.setup_experiment(tolerance, start, stop);
        let l = &mut self.layer;
        l.setup_done = true;
        l.start_time = start;
        l.time = start;
        l.last_successful_time = start;
    }

    /// `fmi2EnterInitializationMode`. If `fmi2SetupExperiment` was skipped,
    /// it is done here with the default experiment's start time (or 0).
    pub fn enter_initialization_mode(&mut self) -> Fmi2Status {
        enter!(self, Func::EnterInitializationMode);
        if !self.layer.setup_done {
            let start = self
                .description
                .default_experiment
                .and_then(|d| d.start_time)
                .unwrap_or(0.0);
            self.logger.event(format_args!(
                "fmi2SetupExperiment was not called; using startTime {}, no tolerance, no stopTime",
                Num(start)
            ));
            self.start_experiment(None, start, None);
        }
        self.layer.machine = MachineState::InitializationMode;
        self.done()
    }

    /// `fmi2ExitInitializationMode`: the model validates its parameters and
    /// computes its initial state; then stepComplete. A model `Discard` is
    /// treated as an error (it is no valid result here).
    pub fn exit_initialization_mode(&mut self) -> Fmi2Status {
        enter!(self, Func::ExitInitializationMode);
        let result = self.model.exit_initialization_mode(&mut self.logger);
        if let Err(e) = self.unless_warning(result) {
            return self.fail(format_args!("{}", e.message));
        }
        self.layer.machine = match self.interface {
            Interface::ModelExchange => MachineState::EventMode,
            _ => MachineState::StepComplete,
        };
        self.done()
    }

    /// `fmi2Terminate`: terminated state (values can still be read).
    pub fn terminate(&mut self) -> Fmi2Status {
        enter!(self, Func::Terminate);
        self.model.terminate(&mut self.logger);
        self.layer.machine = MachineState::Terminated;
        self.done()
    }

    /// `fmi2Reset`: model back to its start values, instance in the
    /// instantiated state exactly as after `fmi2Instantiate` (the debug
    /// logging settings are kept).
    pub fn reset(&mut self) -> Fmi2Status {
        enter!(self, Func::Reset);
        self.model.reset();
        self.layer = LayerState::fresh();
        self.done()
    }

    // ----- getters and setters (section 2.1.7) ---------------------------

    fn get_values<T, O>(
        &mut self,
        kind: Kind,
        vr: Option<&[u32]>,
        value: Option<&mut [O]>,
        get: fn(&mut dyn FmuModel, u32) -> T,
        conv: fn(T) -> O,
    ) -> Fmi2Status {
        let (vr, value) = check!(self.array_args(vr, value));
        for (&r, out) in vr.iter().zip(value.iter_mut()) {
            match self.lookup(r, kind) {
                Ok(_) => *out = conv(get(&mut *self.model, r)),
                Err(why) => return self.bad_vr(r, kind.name(), why, None),
            }
        }
        self.done()
    }

    // ----- the typed getters and setters of both standards -----------------
    //
    // One row per function: its name, the function it logs as, the format of
    // its arguments in the log, its value type and the implementation it
    // forwards to. The standards differ only in these: FMI 2.0 addresses one
    // value per value reference (`get_values`, `set_values`), FMI 3.0 whole
    // arrays (`get3`, `set3`); FMI 3.0 reads Enumerations as Int64 (a value
    // outside the 32-bit range of their items is rejected) and Booleans as C
    // `bool` (a byte other than 0 or 1 is rejected). Reading Reals first
    // brings the outputs that depend on inputs up to date (`refresh_outputs`).

    getters! {
        /// `fmi2GetReal`. In initializationMode every variable may be read (the
        /// standard's footnote 2 only guarantees outputs; reading more is harmless).
        get_real(GetReal, "vr={}", f64) + refresh_outputs
            => get_values(Kind::Real; |m, r| m.get_real(r), |v| v);
        /// `fmi2GetInteger`.
        get_integer(GetInteger, "vr={}", i32)
            => get_values(Kind::Integer; |m, r| m.get_integer(r), |v| v);
        /// `fmi2GetBoolean` (values `fmi2True` = 1 / `fmi2False` = 0).
        get_boolean(GetBoolean, "vr={}", c_int)
            => get_values(Kind::Boolean; |m, r| m.get_boolean(r), |v| v as c_int);
        /// `fmi3GetFloat64` (Float64 variables and `time`).
        get_float64(GetReal, "valueReferences={}", f64) + refresh_outputs
            => get3(Type3::Float64; |m, r| m.get_real(r), Some(|t| t));
        /// `fmi3GetInt32` (Int32 variables).
        get_int32(GetInteger, "valueReferences={}", i32)
            => get3(Type3::Int32; |m, r| m.get_integer(r), None);
        /// `fmi3GetInt64` (Enumeration variables, whose values are `fmi3Int64`).
        get_int64(Fmi3GetInt64, "valueReferences={}", i64)
            => get3(Type3::Enumeration; |m, r| i64::from(m.get_integer(r)), None);
        /// `fmi3GetBoolean` (C `bool`, written as 0 or 1).
        get_boolean3(GetBoolean, "valueReferences={}", bool)
            => get3(Type3::Boolean; |m, r| m.get_boolean(r), None);
    }

    setters! {
        /// `fmi2SetReal`: NaN and ±Inf are rejected.
        set_real(SetReal, "vr={}, value={}", f64) => set_values(Kind::Real; FINITE_REAL);
        /// `fmi2SetInteger`.
        set_integer(SetInteger, "vr={}, value={}", i32) => set_values(Kind::Integer; INTEGER);
        /// `fmi2SetBoolean`: any nonzero value is true.
        set_boolean(SetBoolean, "vr={}, value={}", c_int) => set_values(Kind::Boolean; INT_BOOL);
        /// `fmi3SetFloat64`: NaN and ±Inf are rejected.
        set_float64(SetReal, "valueReferences={}, values={}", f64)
            => set3(Type3::Float64; FINITE_REAL);
        /// `fmi3SetInt32`.
        set_int32(SetInteger, "valueReferences={}, values={}", i32) => set3(Type3::Int32; INTEGER);
        /// `fmi3SetInt64` (Enumerations; a value outside the 32-bit range no
        /// item can have is rejected before the model sees it).
        set_int64(Fmi3SetInt64, "valueReferences={}, values={}", i64)
            => set3(Type3::Enumeration; INT64_ENUM);
        /// `fmi3SetBoolean`: each value a C `bool` byte; one other than 0 or 1 is
        /// rejected.
        set_boolean3(SetBoolean, "valueReferences={}, values={}", u8)
            => set3(Type3::Boolean; C_BOOL);
    }

    /// Before Reals are read (`vr` not empty): the model brings the outputs
    /// that depend on inputs up to date. A model warning is logged (the
    /// call then answers `fmi2Warning` through [`Instance::done`]), an error
    /// is the call's.
    fn refresh_outputs(&mut self, vr: Option<&[u32]>) -> Result<(), Fmi2Status> {
        if let Some(vr) = vr.filter(|v| !v.is_empty()) {
            let result = self.model.update_outputs(vr, &mut self.logger);
            self.unless_warning(result)
                .map_err(|e| self.model_error(e))?;
        }
        Ok(())
    }

    /// Validates every value first (vr, type, causality/variability against
    /// the state, `invalid`: why a value cannot be taken), then applies them in order; if the model rejects
    /// one, the values already applied by this call are restored, so a
    /// rejected call changes no data.
    fn set_values<I: Copy + ListItem, T: Copy>(
        &mut self,
        kind: Kind,
        vr: Option<&[u32]>,
        value: Option<&[I]>,
        access: SetAccess<I, T>,
    ) -> Fmi2Status {
        let SetAccess {
            invalid,
            conv,
            get,
            set,
            scratch,
        } = access;
        let (vr, value) = check!(self.array_args(vr, value));
        let state = self.layer.machine;
        for (&r, &v) in vr.iter().zip(value) {
            let pos = match self.lookup(r, kind) {
                Ok(pos) => pos,
                Err(why) => return self.bad_vr(r, kind.name(), why, Some(&Item(&v))),
            };
            if self.index.info(pos).settable & state.bit() == 0 {
                let var = &self.description.variables[pos];
                return self.fail(format_args!(
                    "variable '{}' (vr {r}, causality {}, variability {}) cannot be set in state {state} (value {}); nothing was set",
                    var.name,
                    causality_str(var.causality),
                    variability_str(var.variability),
                    Item(&v)
                ));
            }
            if let Some(why) = invalid(v) {
                let var = &self.description.variables[pos];
                return self.fail(format_args!(
                    "value {} of variable '{}' (vr {r}) {why}; nothing was set",
                    Item(&v),
                    var.name
                ));
            }
        }
        if vr.len() == 1 {
            if let Err(e) = set(&mut *self.model, vr[0], conv(value[0])) {
                return self.model_error(e);
            }
            return self.done();
        }
        let mut old = std::mem::take(scratch(self));
        old.clear();
        old.extend(vr.iter().map(|&r| get(&mut *self.model, r)));
        let mut result = None;
        for (i, (&r, &v)) in vr.iter().zip(value).enumerate() {
            let set_one = set(&mut *self.model, r, conv(v));
            if let Err(e) = self.unless_warning(set_one) {
                for j in (0..i).rev() {
                    let _ = set(&mut *self.model, vr[j], old[j]);
                }
                result = Some(e);
                break;
            }
        }
        *scratch(self) = old;
        match result {
            Some(e) => self.model_error(e),
            None => self.done(),
        }
    }

    /// `fmi2GetString`, `fmi2SetString` (`func`): this FMU has no String
    /// variables; nvr = 0 is OK.
    pub fn no_strings(
        &mut self,
        func: Func,
        vr: Option<&[u32]>,
        value_present: bool,
    ) -> Fmi2Status {
        enter!(self, func, "vr={}", OptList(vr));
        let Some(&r) = check!(self.required(vr, "vr")).first() else {
            return self.done();
        };
        if !value_present {
            return self.null_arg("value");
        }
        let why = self
            .index
            .position(r)
            .map_or(BadVr::Unknown, BadVr::WrongType);
        self.bad_vr(r, "String", why, None)
    }

    // ----- stepping (section 4.2.2) --------------------------------------

    /// `fmi2DoStep`: `h` must be > 0 and finite, `t` finite and equal to the
    /// end of the previous step (or the start time) within
    /// [`TIME_TOLERANCE`]` * max(1, |t|)`, and the step must not end after a
    /// defined stop time. Model `Discard` -> stepFailed, `Error` -> error.
    pub fn do_step(&mut self, t: f64, h: f64, no_set_fmu_state_prior: bool) -> Fmi2Status {
        enter!(
            self,
            Func::DoStep,
            "currentCommunicationPoint={}, communicationStepSize={}, noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}",
            Num(t),
            Num(h)
        );
        let (tn, hn) = (Num(t), Num(h));
        if !(h.is_finite() && h > 0.0) {
            return self.fail(format_args!(
                "communicationStepSize {hn} must be > 0 and finite"
            ));
        }
        if !t.is_finite() {
            return self.fail(format_args!("currentCommunicationPoint {tn} is not finite"));
        }
        let expected = self.layer.time;
        let tol = TIME_TOLERANCE * expected.abs().max(1.0);
        if (t - expected).abs() > tol {
            return self.fail(format_args!(
                "currentCommunicationPoint {tn} is not the end of the previous step {} (difference {}, tolerance {})",
                Num(expected),
                Num(t - expected),
                Num(tol)
            ));
        }
        if let Some(stop) = self.layer.stop_time {
            if t + h > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return self.fail(format_args!(
                    "the step from t = {tn} over h = {hn} ends after stopTime {}",
                    Num(stop)
                ));
            }
        }
        let result = self.model.do_step(t, h, &mut self.logger);
        match self.unless_warning(result) {
            Ok(()) => {}
            Err(e) if e.status == ModelStatus::Discard => {
                self.layer.machine = MachineState::StepFailed;
                self.logger.discard(format_args!(
                    "the step from t = {tn} over h = {hn} was discarded: {}; the instance is now in the stepFailed state (its values can be read); go on with {} (a state saved earlier), {}, {}, or {}",
                    e.message,
                    self.api_name(Func::SetFMUstate),
                    self.api_name(Func::Reset),
                    self.api_name(Func::Terminate),
                    self.api_name(Func::FreeInstance),
                ));
                return Fmi2Status::Discard;
            }
            Err(e) => {
                return self.fail(format_args!(
                    "the step from t = {tn} over h = {hn} failed: {}",
                    e.message
                ));
            }
        }
        let l = &mut self.layer;
        l.time = t + h;
        l.last_successful_time = l.time;
        l.step_count += 1;
        l.machine = MachineState::StepComplete;
        self.done()
    }

    // ----- Model Exchange (section 3.2) --------------------------------------

    /// `fmi2EnterEventMode`: eventMode (the states and time stay).
    pub fn enter_event_mode(&mut self) -> Fmi2Status {
        enter!(self, Func::EnterEventMode);
        self.layer.machine = MachineState::EventMode;
        self.done()
    }

    /// `fmi2NewDiscreteStates`: the point is accepted as by
    /// `fmi2CompletedIntegratorStep`, then the model updates its discrete
    /// states ([`FmuModel::update_discrete_states`]) and names its next time
    /// event; one iteration always suffices (newDiscreteStatesNeeded false)
    /// and the model never asks to terminate or changes continuous states.
    pub fn new_discrete_states(&mut self, info: Option<&mut fmi2EventInfo>) -> Fmi2Status {
        enter!(self, Func::NewDiscreteStates);
        let info = check!(self.required(info, "fmi2eventInfo"));
        let result = self.model.completed_integrator_step(&mut self.logger);
        if let Err(e) = self.unless_warning(result) {
            return self.model_error(e);
        }
        let t = self.layer.time;
        let update = match self.model.update_discrete_states(t, &mut self.logger) {
            Ok(u) => u,
            Err(e) if e.status == ModelStatus::Warning => {
                self.logger.warning(format_args!("{}", e.message));
                DiscreteUpdate::default()
            }
            Err(e) => return self.model_error(e),
        };
        self.layer.next_event_time = update.next_event_time;
        *info = fmi2EventInfo::default();
        if let Some(next) = update.next_event_time {
            info.nextEventTimeDefined = 1;
            info.nextEventTime = next;
        }
        self.done()
    }

    /// `fmi2EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> Fmi2Status {
        enter!(self, Func::EnterContinuousTimeMode);
        self.layer.machine = MachineState::ContinuousTimeMode;
        self.done()
    }

    /// `fmi2CompletedIntegratorStep`: no step event, no request to terminate.
    pub fn completed_integrator_step(
        &mut self,
        no_set_prior: bool,
        enter_event_mode: Option<&mut c_int>,
        terminate: Option<&mut c_int>,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::CompletedIntegratorStep,
            "noSetFMUStatePriorToCurrentPoint={no_set_prior}"
        );
        let enter_event_mode = check!(self.required(enter_event_mode, "enterEventMode"));
        let terminate = check!(self.required(terminate, "terminateSimulation"));
        let result = self.model.completed_integrator_step(&mut self.logger);
        if let Err(e) = self.unless_warning(result) {
            return self.model_error(e);
        }
        *enter_event_mode = 0;
        *terminate = 0;
        self.layer.last_successful_time = self.layer.time;
        self.layer.step_count += 1;
        self.done()
    }

    /// `fmi2SetTime`: a finite time. A time past the time event the last
    /// event iteration announced is taken as it is: an integrator may
    /// evaluate past the event and interpolate back (CVode without a stop
    /// time); the event is the host's to handle, and an event iteration
    /// that comes too late is the model's to refuse.
    pub fn set_time(&mut self, t: f64) -> Fmi2Status {
        enter!(self, Func::SetTime, "time={}", Num(t));
        if !t.is_finite() {
            return self.fail(format_args!("time {} is not finite", Num(t)));
        }
        self.layer.time = t;
        self.model.set_time(t);
        self.done()
    }

    /// The error of a state vector argument `what` of `n` values where the
    /// FMU has `nx` states; `None` if `n` is right.
    fn state_count(&mut self, what: &str, n: usize) -> Result<(), Fmi2Status> {
        let nx = self.model.continuous_states();
        if n == nx {
            return Ok(());
        }
        Err(self.fail(format_args!(
            "{what} has {n} elements, but this FMU has {nx} continuous states"
        )))
    }

    /// The name of the `k`-th continuous state (of `<Derivatives>`).
    fn state_name(&self, k: usize) -> &'static str {
        let ms = &self.description.model_structure;
        ms.states
            .get(k)
            .and_then(|&i| self.description.variables.get(i - 1))
            .map_or("(unnamed state)", |v| v.name.as_str())
    }

    /// `fmi2SetContinuousStates`: `nx` finite values (a NaN or infinite one
    /// is the call's error, naming its state; nothing is set).
    pub fn set_continuous_states(&mut self, x: Option<&[f64]>, nx: usize) -> Fmi2Status {
        enter!(self, Func::SetContinuousStates, "nx={nx}, x={}", OptList(x));
        let arg = self.arg_name("x", "continuousStates");
        check!(self.state_count(arg, nx));
        let x = check!(self.required(x, arg));
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let name = self.state_name(k);
            return self.fail(format_args!(
                "continuous state {} ('{name}') is {}; nothing was set",
                k + 1,
                Num(x[k])
            ));
        }
        let result = self.model.set_continuous_states(x);
        match self.unless_warning(result) {
            Ok(()) => self.done(),
            Err(e) => self.model_error(e),
        }
    }

    /// `fmi2GetContinuousStates`.
    pub fn get_continuous_states(&mut self, x: Option<&mut [f64]>, nx: usize) -> Fmi2Status {
        enter!(self, Func::GetContinuousStates, "nx={nx}");
        let arg = self.arg_name("x", "continuousStates");
        check!(self.state_count(arg, nx));
        let x = check!(self.required(x, arg));
        let result = self.model.get_continuous_states(x);
        match self.unless_warning(result) {
            Ok(()) => self.done(),
            Err(e) => self.model_error(e),
        }
    }

    /// `fmi2GetDerivatives`: a model `Discard` (dynamics that cannot be
    /// evaluated at these states) is `fmi2Discard`, the instance stays in
    /// its state.
    pub fn get_derivatives(&mut self, dx: Option<&mut [f64]>, nx: usize) -> Fmi2Status {
        enter!(self, Func::GetDerivatives, "nx={nx}");
        check!(self.state_count("derivatives", nx));
        let dx = check!(self.required(dx, "derivatives"));
        let result = self.model.get_derivatives(dx);
        match self.unless_warning(result) {
            Ok(()) => self.done(),
            Err(e) => self.model_error(e),
        }
    }

    /// `fmi2GetEventIndicators`: this layer's FMUs have none
    /// (`numberOfEventIndicators="0"`), so `ni` must be 0.
    pub fn get_event_indicators(&mut self, _z: Option<&mut [f64]>, ni: usize) -> Fmi2Status {
        enter!(self, Func::GetEventIndicators, "ni={ni}");
        if ni != 0 {
            let arg = self.arg_name("ni", "nEventIndicators");
            return self.fail(format_args!(
                "{arg} = {ni}, but this FMU has no event indicators (numberOfEventIndicators=\"0\")"
            ));
        }
        self.done()
    }

    /// `fmi2GetNominalsOfContinuousStates`.
    pub fn get_nominals_of_continuous_states(
        &mut self,
        nominals: Option<&mut [f64]>,
        nx: usize,
    ) -> Fmi2Status {
        enter!(self, Func::GetNominalsOfContinuousStates, "nx={nx}");
        let arg = self.arg_name("x_nominal", "nominals");
        check!(self.state_count(arg, nx));
        let nominals = check!(self.required(nominals, arg));
        self.model.nominals_of_continuous_states(nominals);
        self.done()
    }

    // ----- directional derivatives (FMI 2.0 section 2.1.9) -------------------

    /// Whether the description of this instance's interface type says
    /// `providesDirectionalDerivative="true"`.
    fn provides_directional_derivative(&self) -> bool {
        let md = self.description;
        match self.interface {
            Interface::ModelExchange => md
                .model_exchange
                .as_ref()
                .is_some_and(|me| me.provides_directional_derivative),
            _ => md.co_simulation.provides_directional_derivative,
        }
    }

    /// `fmi2GetDirectionalDerivative`: `dvUnknown = J dvKnown` with `J`
    /// the partial derivatives of the unknowns `vUnknown_ref` with respect
    /// to the knowns `vKnown_ref` ([`Instance::seeded_derivative`]).
    pub fn directional_derivative(
        &mut self,
        unknowns: Option<&[u32]>,
        knowns: Option<&[u32]>,
        seed: Option<&[f64]>,
        out: Option<&mut [f64]>,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::GetDirectionalDerivative,
            "vUnknown_ref={}, vKnown_ref={}, dvKnown={}",
            OptList(unknowns),
            OptList(knowns),
            OptList(seed)
        );
        if !self.provides_directional_derivative() {
            return self.fail(format_args!(
                "not supported (providesDirectionalDerivative is false)"
            ));
        }
        let unknowns = check!(self.required(unknowns, "vUnknown_ref"));
        let knowns = check!(self.required(knowns, "vKnown_ref"));
        let seed = check!(self.required(seed, "dvKnown"));
        let out = check!(self.required(out, "dvUnknown"));
        self.seeded_derivative(unknowns, knowns, seed, out)
    }

    /// The check of every unknown (`known` false) or known of a
    /// directional derivative: a Real that is an output or a state
    /// derivative (in Initialization Mode any initial unknown), a
    /// continuous state or an input (Co-Simulation: an input only).
    fn derivative_operands(&mut self, vr: &[u32], known: bool) -> Result<(), Fmi2Status> {
        let ms = &self.description.model_structure;
        let me = self.interface == Interface::ModelExchange;
        let init = self.layer.machine == MachineState::InitializationMode;
        for &r in vr {
            let pos = self
                .lookup(r, Kind::Real)
                .map_err(|why| self.bad_vr(r, Kind::Real.name(), why, None))?;
            let var = &self.description.variables[pos];
            let index = pos + 1;
            let listed =
                |list: &[model_description::Unknown]| list.iter().any(|u| u.index == index);
            let (ok, what) = if known {
                let state = me && ms.states.contains(&index);
                let input = var.causality == model_description::Causality::Input;
                let what = if me {
                    "a continuous state or an input"
                } else {
                    "an input (Co-Simulation: the derivatives are those of the outputs at the communication point with respect to the inputs)"
                };
                (state || input, what)
            } else {
                let output = listed(&ms.outputs);
                let derivative = me && listed(&ms.derivatives);
                let initial = init && listed(&ms.initial_unknowns);
                let what = match (me, init) {
                    (_, true) => "an initial unknown (Initialization Mode)",
                    (true, false) => "an output or a state derivative",
                    (false, false) => "an output",
                };
                (output || derivative || initial, what)
            };
            if !ok {
                let role = if known { "a known" } else { "an unknown" };
                return Err(self.fail(format_args!(
                    "variable '{}' (vr {r}, causality {}) cannot be {role} of a directional derivative: it must be {what}",
                    var.name,
                    causality_str(var.causality)
                )));
            }
        }
        Ok(())
    }

    /// The checked core of both standards' directional derivative: the
    /// operands, a finite seed, then the model.
    fn seeded_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Fmi2Status {
        check!(self.derivative_operands(unknowns, false));
        check!(self.derivative_operands(knowns, true));
        if let Some(k) = seed.iter().position(|v| !v.is_finite()) {
            return self.fail(format_args!(
                "seed element {} (of the known with vr {}) is {}",
                k + 1,
                knowns[k],
                Num(seed[k])
            ));
        }
        let result = self
            .model
            .directional_derivative(unknowns, knowns, seed, out);
        match self.unless_warning(result) {
            Ok(()) => self.done(),
            Err(e) => self.model_error(e),
        }
    }

    /// `fmi2CancelStep`: only allowed in stepInProgress, which is never
    /// entered (no asynchronous steps), so this is always an error.
    pub fn cancel_step(&mut self) -> Fmi2Status {
        enter!(self, Func::CancelStep);
        self.fail(format_args!("no asynchronous step to cancel"))
    }

    // ----- status (section 4.2.3) ------------------------------------------

    /// `fmi2GetStatus`, `fmi2GetRealStatus`, ... (`func`): the kind must be an
    /// `fmi2StatusKind` and the value pointer non-NULL. Reported are
    /// `fmi2LastSuccessfulTime` (the end of the last successful step, the
    /// start time before the first) and `fmi2Terminated` (always false: the
    /// slave never asks to end the simulation); every other kind answers
    /// `fmi2Discard`: `fmi2DoStepStatus` and `fmi2PendingStatus` only exist
    /// for asynchronous steps (never here), FMI 2.0 defines no Integer status.
    pub fn get_status(&mut self, func: Func, kind: c_int, value: StatusValue<'_>) -> Fmi2Status {
        enter!(self, func, "s={kind}");
        let Some(k) = Fmi2StatusKind::from_raw(kind) else {
            return self.fail(format_args!("{kind} is not an fmi2StatusKind"));
        };
        use Fmi2StatusKind as K;
        let why = match (k, value) {
            (_, StatusValue::Null) => return self.null_arg("value"),
            (K::LastSuccessfulTime, StatusValue::Real(v)) => {
                *v = self.layer.last_successful_time;
                return self.done();
            }
            (K::Terminated, StatusValue::Boolean(v)) => {
                *v = 0;
                return self.done();
            }
            (K::DoStepStatus, StatusValue::Status) => "fmi2DoStep never returns fmi2Pending",
            (K::PendingStatus, StatusValue::String) => "no asynchronous step is pending",
            (_, StatusValue::Status) => "not a status of type fmi2Status",
            (_, StatusValue::Real(_)) => "not a status of type fmi2Real",
            (_, StatusValue::Integer) => "FMI 2.0 defines no status of type fmi2Integer",
            (_, StatusValue::Boolean(_)) => "not a status of type fmi2Boolean",
            (_, StatusValue::String) => "not a status of type fmi2String",
        };
        self.logger
            .discard(format_args!("{} is not available: {why}", k.name()));
        Fmi2Status::Discard
    }

    // ----- FMU state (section 2.1.8) ---------------------------------------

    /// `Ok` for a state of this FMU; else the call's error names both GUIDs.
    fn own_state(&mut self, st: &FmuState) -> Result<(), Fmi2Status> {
        if std::ptr::eq(st.description, self.description)
            || st.description.guid == self.description.guid
        {
            return Ok(());
        }
        let (st_guid, own) = (st.guid(), &self.description.guid);
        Err(self.fail(format_args!(
            "the FMU state belongs to the FMU with GUID \"{st_guid}\", not to this FMU (GUID \"{own}\")"
        )))
    }

    fn snapshot(&self) -> FmuState {
        FmuState::new(
            self.description,
            self.layer,
            self.interface,
            self.model.clone_model(),
        )
    }

    /// `fmi2GetFMUstate`: a deep copy of the model and the layer's state,
    /// put into `slot`.
    pub fn get_fmu_state(&mut self, slot: StateSlot<'_>) -> Fmi2Status {
        enter!(
            self,
            Func::GetFMUstate,
            "reuse existing state: {}",
            slot.reuses()
        );
        check!(self.own_slot(&slot));
        slot.put(self.snapshot());
        self.done()
    }

    /// `Ok` for a new slot or one over a state of this FMU ([`Instance::own_state`]).
    fn own_slot(&mut self, slot: &StateSlot<'_>) -> Result<(), Fmi2Status> {
        match slot {
            StateSlot::Reuse(st) => self.own_state(st),
            StateSlot::New(_) => Ok(()),
        }
    }

    /// `fmi2SetFMUstate`: restores model and layer state (also the machine
    /// state, so it leaves the error state). The FMU state stays valid.
    pub fn set_fmu_state(&mut self, st: &FmuState) -> Fmi2Status {
        enter!(
            self,
            Func::SetFMUstate,
            "state in machine state {}",
            st.machine_state()
        );
        check!(self.own_state(st));
        if st.interface != self.interface {
            let (state, own) = (interface_name(st.interface), interface_name(self.interface));
            return self.fail(format_args!(
                "the FMU state was taken on a {state} instance (in state {}), this instance is {own}: a state is restored only into an instance of the interface type it was taken on",
                st.layer.machine
            ));
        }
        self.model = st.model.clone_model();
        self.layer = st.layer;
        self.done()
    }

    /// `fmi2FreeFMUstate`: traces the call and checks the state machine;
    /// the C layer frees the state if this returns `fmi2OK`.
    pub fn free_fmu_state(&mut self) -> Fmi2Status {
        enter!(self, Func::FreeFMUstate);
        self.done()
    }

    /// `fmi2SerializedFMUstateSize`.
    pub fn serialized_fmu_state_size(
        &mut self,
        st: &FmuState,
        size: Option<&mut usize>,
    ) -> Fmi2Status {
        enter!(self, Func::SerializedFMUstateSize);
        check!(self.own_state(st));
        let size = check!(self.required(size, "size"));
        *size = st.bytes().len();
        self.done()
    }

    /// `fmi2SerializeFMUstate`: writes the bytes (module
    /// [`super::fmustate`]) to the start of `out`, which must be at least
    /// `fmi2SerializedFMUstateSize` bytes long.
    pub fn serialize_fmu_state(&mut self, st: &FmuState, out: Option<&mut [u8]>) -> Fmi2Status {
        enter!(
            self,
            Func::SerializeFMUstate,
            "size={}",
            out.as_ref().map_or(0, |o| o.len())
        );
        check!(self.own_state(st));
        let out = check!(self.required(out, "serializedState"));
        let bytes = st.bytes();
        if out.len() < bytes.len() {
            let (have, need) = (out.len(), bytes.len());
            return self.fail(format_args!(
                "size {have} is too small, fmi2SerializedFMUstateSize gives {need}"
            ));
        }
        out[..bytes.len()].copy_from_slice(bytes);
        self.done()
    }

    /// `fmi2DeSerializeFMUstate`: checks magic, version, GUID, lengths and
    /// checksum, then puts the FMU state into `slot`. On any failure nothing
    /// is created or changed.
    pub fn deserialize_fmu_state(
        &mut self,
        bytes: Option<&[u8]>,
        slot: StateSlot<'_>,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::DeSerializeFMUstate,
            "size={}, reuse existing state: {}",
            bytes.map_or(0, |b| b.len()),
            slot.reuses()
        );
        let bytes = check!(self.required(bytes, "serializedState"));
        check!(self.own_slot(&slot));
        match FmuState::decode(self.description, &*self.model, bytes) {
            Ok(st) => {
                slot.put(st);
                self.done()
            }
            Err(msg) => self.fail(format_args!("{msg}; nothing was changed")),
        }
    }
}

impl fmt::Debug for Instance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("model", &self.description.model_name)
            .field("layer", &self.layer)
            .finish()
    }
}

// After `enter!`, which the FMI 3.0 methods use too.
// ----- FMI 3.0: where it differs from FMI 2.0 ------------------------------------
//
// Instantiation by token, the experiment passed to
// `fmi3EnterInitializationMode`, array variables and their types at the
// getters and setters (`get3`, `set3`), variable dependencies, the outputs of
// `fmi3DoStep`, and the functions of features this FMU does not have. Every
// other FMI 3.0 function is its FMI 2.0 method, named and checked through
// [`Func::in_api`].

/// `Display` of an FMI 3.0 variable for messages: `'q' (vr 12, 6 elements)`.
struct Var3Name<'a>(&'a Variable3);

impl fmt::Display for Var3Name<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        write!(f, "'{}' (vr {}", v.name, v.value_reference)?;
        if v.is_array {
            write!(f, ", {} elements", v.len())?;
        }
        f.write_str(")")
    }
}

/// The outputs of `fmi3UpdateDiscreteStates`, each `None` for a NULL pointer.
pub struct UpdateOutputs<'a> {
    pub discrete_states_need_update: Option<&'a mut bool>,
    pub terminate_simulation: Option<&'a mut bool>,
    pub nominals_changed: Option<&'a mut bool>,
    pub values_changed: Option<&'a mut bool>,
    pub next_event_time_defined: Option<&'a mut bool>,
    pub next_event_time: Option<&'a mut f64>,
}

/// The outputs of `fmi3DoStep`, each `None` for a NULL pointer.
pub struct StepOutputs<'a> {
    pub event_handling_needed: Option<&'a mut bool>,
    pub terminate_simulation: Option<&'a mut bool>,
    pub early_return: Option<&'a mut bool>,
    pub last_successful_time: Option<&'a mut f64>,
}

impl Instance {
    /// `fmi3InstantiateCoSimulation` (section 4.2.1 of FMI 3.0): finds the
    /// entry whose FMI 3.0 instantiation token is `token`. Refused: event
    /// mode (`eventModeUsed`, this FMU has `hasEventMode="false"`), an
    /// unknown token, a description without an FMI 3.0 view.
    pub fn instantiate3(
        entries: &[FmuEntry],
        instance_name: &str,
        token: &str,
        event_mode_used: bool,
        sink: Option<Box<dyn LogSink>>,
        logging_on: bool,
    ) -> Option<Instance> {
        let found = if event_mode_used {
            Err(
                "eventModeUsed = true, but this FMU has no event mode (hasEventMode=\"false\"): instantiate it with eventModeUsed = false"
                    .to_string(),
            )
        } else {
            Self::by_token(entries, token)
        };
        let logger = Logger::for_api(sink, logging_on, Api::Fmi3);
        Self::build(found, Interface::CoSimulation, instance_name, logger, format_args!(
            "instanceName=\"{instance_name}\", instantiationToken=\"{token}\", loggingOn={logging_on}, eventModeUsed={event_mode_used}"
        ))
    }

    /// `fmi3InstantiateModelExchange` (FMI 3.0 section 3.2.1): the entry
    /// whose FMI 3.0 instantiation token is `token`, which must describe
    /// `<ModelExchange>`.
    pub fn instantiate3_model_exchange(
        entries: &[FmuEntry],
        instance_name: &str,
        token: &str,
        sink: Option<Box<dyn LogSink>>,
        logging_on: bool,
    ) -> Option<Instance> {
        let found = Self::by_token(entries, token).and_then(|(entry, ix)| {
            let md = (entry.description)();
            if md.model_exchange.is_some() {
                Ok((entry, ix))
            } else {
                Err(format!(
                    "the FMU '{}' implements Co-Simulation only (its modelDescription.xml has no <ModelExchange>); use fmi3InstantiateCoSimulation",
                    md.model_name
                ))
            }
        });
        let logger = Logger::for_api(sink, logging_on, Api::Fmi3);
        Self::build(found, Interface::ModelExchange, instance_name, logger, format_args!(
            "instanceName=\"{instance_name}\", instantiationToken=\"{token}\", loggingOn={logging_on}"
        ))
    }

    /// The entry whose FMI 3.0 instantiation token is `token`, with its FMI
    /// 3.0 variables.
    fn by_token<'e>(
        entries: &'e [FmuEntry],
        token: &str,
    ) -> Result<(&'e FmuEntry, Option<&'static Index3>), String> {
        {
            let hit = entries
                .iter()
                .find_map(|entry| match index3((entry.description)()) {
                    Ok(ix) if ix.token == token => Some(Ok((entry, Some(ix)))),
                    Ok(_) => None,
                    Err(e) => {
                        let name = &(entry.description)().model_name;
                        Some(Err(format!(
                            "the FMU '{name}' has no FMI 3.0 interface: {e}"
                        )))
                    }
                });
            hit.unwrap_or_else(|| {
                Err(format!(
                    "instantiationToken \"{token}\" does not match the token of any FMU in this binary (use the instantiationToken of its FMI 3.0 modelDescription.xml)"
                ))
            })
        }
    }

    /// Whether this instance was created for Model Exchange.
    pub fn is_model_exchange(&self) -> bool {
        self.interface == Interface::ModelExchange
    }

    /// `fmi3UpdateDiscreteStates`: as `fmi2NewDiscreteStates`, the time
    /// event in its outputs.
    pub fn update_discrete_states(&mut self, out: UpdateOutputs<'_>) -> Fmi2Status {
        let UpdateOutputs {
            discrete_states_need_update: Some(need),
            terminate_simulation: Some(terminate),
            nominals_changed: Some(nominals),
            values_changed: Some(values),
            next_event_time_defined: Some(defined),
            next_event_time: Some(next),
        } = out
        else {
            return self.reject(
                Func::NewDiscreteStates,
                format_args!("an output argument of fmi3UpdateDiscreteStates is NULL"),
            );
        };
        let mut info = fmi2EventInfo::default();
        let status = self.new_discrete_states(Some(&mut info));
        (*need, *terminate, *nominals, *values) = (false, false, false, false);
        *defined = info.nextEventTimeDefined != 0;
        *next = if *defined { info.nextEventTime } else { 0.0 };
        status
    }

    /// `fmi3CompletedIntegratorStep`, its outputs C `bool`s.
    pub fn completed_integrator_step3(
        &mut self,
        no_set_prior: bool,
        enter_event_mode: Option<&mut bool>,
        terminate: Option<&mut bool>,
    ) -> Fmi2Status {
        let (Some(enter), Some(term)) = (enter_event_mode, terminate) else {
            return self.reject(
                Func::CompletedIntegratorStep,
                format_args!("argument enterEventMode or terminateSimulation is NULL"),
            );
        };
        let (mut e, mut t) = (0, 0);
        let status = self.completed_integrator_step(no_set_prior, Some(&mut e), Some(&mut t));
        (*enter, *term) = (e != 0, t != 0);
        status
    }

    /// `fmi3GetNumberOfContinuousStates`.
    pub fn number_of_continuous_states(&mut self, n: Option<&mut usize>) -> Fmi2Status {
        enter!(self, Func::Fmi3GetNumberOfContinuousStates);
        let n = check!(self.required(n, "nContinuousStates"));
        *n = self.model.continuous_states();
        self.done()
    }

    /// `fmi3GetNumberOfEventIndicators`: none.
    pub fn number_of_event_indicators(&mut self, n: Option<&mut usize>) -> Fmi2Status {
        enter!(self, Func::Fmi3GetNumberOfEventIndicators);
        let n = check!(self.required(n, "nEventIndicators"));
        *n = 0;
        self.done()
    }

    /// A Model Exchange function on an instance of another interface type
    /// (`func`): `fmi3Error` with `why`, in whatever state.
    pub fn unsupported_in_any_state(&mut self, func: Func, why: &str) -> Fmi2Status {
        self.logger.begin(func);
        if self.logger.enabled(LogCategory::Calls) {
            self.logger.call(format_args!(""));
        }
        self.fail(format_args!("not supported: {why}"))
    }

    /// The FMI 3.0 variables; `None` logs the error (an instance of FMI 2.0
    /// called through an FMI 3.0 function).
    fn index3_or_fail(&mut self) -> Result<&'static Index3, Fmi2Status> {
        match self.fmi3 {
            Some(ix) => Ok(ix),
            None => Err(self.fail(format_args!(
                "this instance was created by fmi2Instantiate; FMI 3.0 functions need an instance of fmi3InstantiateCoSimulation"
            ))),
        }
    }

    /// `fmi3EnterInitializationMode`: the experiment (as FMI 2.0's
    /// `fmi2SetupExperiment` takes it), then initialization mode.
    pub fn enter_initialization_mode3(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi2Status {
        let f = Func::EnterInitializationMode;
        let status = self.experiment(f, tolerance, start_time, stop_time);
        if status != Fmi2Status::Error {
            self.layer.machine = MachineState::InitializationMode;
        }
        status
    }

    // ----- getters and setters (FMI 3.0 section 2.2.6.2) ----------------

    /// The error of the value reference `vr`, whose target is `target`,
    /// addressed as a variable of type `ty`, which it is not (`note` ends
    /// the message of a known target).
    #[cold]
    fn wrong_type3(
        &mut self,
        vr: u32,
        target: Option<Target3<'_>>,
        ty: &str,
        note: fmt::Arguments<'_>,
    ) -> Fmi2Status {
        match target {
            Some(Target3::Time) => self.fail(format_args!(
                "variable 'time' (vr {vr}) is of type Float64, not {ty}{note}"
            )),
            Some(Target3::Variable(var)) => self.fail(format_args!(
                "variable {} is of type {}, not {ty}{note}",
                Var3Name(var),
                var.var_type.name()
            )),
            None => self.fail(format_args!(
                "unknown value reference {vr} for a variable of type {ty}"
            )),
        }
    }

    #[cold]
    fn wrong_count3(&mut self, n_values: usize, needed: usize) -> Fmi2Status {
        self.fail(format_args!(
            "nValues = {n_values}, but the value references address {needed} values (an array counts all its elements)"
        ))
    }

    /// The arguments of an FMI 3.0 getter or setter: the instance's FMI 3.0
    /// variables and both arrays (a NULL one is the call's error).
    fn args3<'v, V>(
        &mut self,
        vr: Option<&'v [u32]>,
        values: Option<V>,
    ) -> Result<(&'static Index3, &'v [u32], V), Fmi2Status> {
        let ix = self.index3_or_fail()?;
        let vr = self.required(vr, "valueReferences")?;
        Ok((ix, vr, self.required(values, "values")?))
    }

    /// A getter of FMI 3.0 type `ty`: every value reference a variable of
    /// that type (or `time`, for Float64: `time` converts it), its elements
    /// written in order; the number of values must be `nValues`.
    fn get3<O: Copy>(
        &mut self,
        ty: Type3,
        vr: Option<&[u32]>,
        values: Option<&mut [O]>,
        get: fn(&mut dyn FmuModel, u32) -> O,
        time: Option<fn(f64) -> O>,
    ) -> Fmi2Status {
        let (ix, vr, values) = check!(self.args3(vr, values));
        let n = values.len();
        self.elements3(ix, ty, vr, n, false, |inst, elements| {
            for (out, &r) in values.iter_mut().zip(elements) {
                *out = match time {
                    Some(t) if r == ix.view.time_value_reference => t(inst.layer.time),
                    _ => get(&mut *inst.model, r),
                };
            }
            inst.done()
        })
    }

    /// A setter of FMI 3.0 type `ty`: the value references expanded into
    /// their FMI 2.0 elements, then FMI 2.0's checked, all-or-nothing
    /// [`Instance::set_values`].
    fn set3<I: Copy + ListItem, T: Copy>(
        &mut self,
        ty: Type3,
        vr: Option<&[u32]>,
        values: Option<&[I]>,
        access: SetAccess<I, T>,
    ) -> Fmi2Status {
        let (ix, vr, values) = check!(self.args3(vr, values));
        let kind = match ty {
            Type3::Float64 => Kind::Real,
            Type3::Int32 | Type3::Enumeration => Kind::Integer,
            Type3::Boolean => Kind::Boolean,
        };
        self.elements3(ix, ty, vr, values.len(), true, |inst, elements| {
            inst.set_values(kind, Some(elements), Some(values), access)
        })
    }

    /// `f` on the FMI 2.0 value references of the elements that the FMI 3.0
    /// value references `vr` of type `ty` address, in order (`time`, read
    /// as Float64, as its own value reference); the call's error for `time`
    /// set (`set`) or read as another type, a variable of another type, an
    /// unknown value reference or another number of elements than `n_values`.
    fn elements3(
        &mut self,
        ix: &'static Index3,
        ty: Type3,
        vr: &[u32],
        n_values: usize,
        set: bool,
        f: impl FnOnce(&mut Self, &[u32]) -> Fmi2Status,
    ) -> Fmi2Status {
        let mut elements = std::mem::take(&mut self.scratch_vr);
        elements.clear();
        let mut status = None;
        for &r in vr {
            status = match ix.target(r) {
                Some(Target3::Variable(var)) if var.var_type == ty => {
                    elements.extend(
                        var.elements
                            .iter()
                            .map(|&pos| self.description.variables[pos].value_reference),
                    );
                    continue;
                }
                Some(Target3::Time) if !set && ty == Type3::Float64 => {
                    elements.push(r);
                    continue;
                }
                Some(Target3::Time) if set => Some(self.fail(format_args!(
                    "variable 'time' (vr {r}) is the independent variable and cannot be set; nothing was set"
                ))),
                target => Some(self.wrong_type3(r, target, ty.name(), format_args!(""))),
            };
            break;
        }
        let status = status.unwrap_or_else(|| {
            if elements.len() != n_values {
                self.wrong_count3(n_values, elements.len())
            } else {
                f(self, &elements)
            }
        });
        self.scratch_vr = elements;
        status
    }

    /// A getter or setter of a type this FMU has no variable of (`func`
    /// names it, e.g. `fmi3GetInt8`): no value reference (and no value) is
    /// OK, any value reference is an error naming its variable's type.
    pub fn no_variables_of_type(
        &mut self,
        func: Func,
        type_name: &str,
        vr: Option<&[u32]>,
        n_values: usize,
        values_present: bool,
    ) -> Fmi2Status {
        enter!(self, func, "valueReferences={}", OptList(vr));
        let ix = check!(self.index3_or_fail());
        let Some(&r) = check!(self.required(vr, "valueReferences")).first() else {
            if n_values != 0 {
                return self.wrong_count3(n_values, 0);
            }
            return self.done();
        };
        if !values_present {
            return self.null_arg("values");
        }
        let note = format_args!(" (this FMU has no {type_name} variables)");
        self.wrong_type3(r, ix.target(r), type_name, note)
    }

    // ----- variable dependencies (FMI 3.0 section 2.2.10) -----------------

    /// `fmi3GetNumberOfVariableDependencies`: of an output (at communication
    /// points) or a calculated parameter (at initialization), per element.
    pub fn number_of_variable_dependencies(
        &mut self,
        vr: u32,
        n: Option<&mut usize>,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::Fmi3GetNumberOfVariableDependencies,
            "valueReference={vr}"
        );
        let ix = check!(self.index3_or_fail());
        let n = check!(self.required(n, "nDependencies"));
        *n = check!(self.dependencies3(ix, vr)).len();
        self.done()
    }

    /// The dependencies of the variable `vr`; the call's error for an
    /// unknown value reference or a variable that has none to report.
    fn dependencies3(
        &mut self,
        ix: &'static Index3,
        vr: u32,
    ) -> Result<&'static [Dependency3], Fmi2Status> {
        ix.dependencies(vr).map_err(|var| match var {
            None => self.fail(format_args!("unknown value reference {vr}")),
            Some(var) => self.fail(format_args!(
                "variable {} is neither an output nor an initial unknown, so it has no dependencies to report",
                Var3Name(var)
            )),
        })
    }

    /// `fmi3GetVariableDependencies`: the arrays (`elementIndicesOfDependent`,
    /// `independents`, `elementIndicesOfIndependents`, `dependencyKinds`,
    /// each `None` for NULL) must hold exactly
    /// `fmi3GetNumberOfVariableDependencies` entries.
    pub fn variable_dependencies(
        &mut self,
        dependent: u32,
        element_indices_of_dependent: Option<&mut [usize]>,
        independents: Option<&mut [u32]>,
        element_indices_of_independents: Option<&mut [usize]>,
        dependency_kinds: Option<&mut [Fmi3DependencyKind]>,
        n: usize,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::Fmi3GetVariableDependencies,
            "dependent={dependent}, nDependencies={n}"
        );
        let ix = check!(self.index3_or_fail());
        let deps = check!(self.dependencies3(ix, dependent));
        if n != deps.len() {
            return self.fail(format_args!(
                "nDependencies = {n}, but the variable with vr {dependent} has {} (fmi3GetNumberOfVariableDependencies)",
                deps.len()
            ));
        }
        let (Some(ed), Some(ind), Some(ei), Some(kinds)) = (
            element_indices_of_dependent,
            independents,
            element_indices_of_independents,
            dependency_kinds,
        ) else {
            return self.null_arg("one of the dependency arrays");
        };
        for (i, d) in deps.iter().enumerate() {
            ed[i] = d.element;
            ind[i] = d.independent;
            ei[i] = d.independent_element;
            kinds[i] = d.kind;
        }
        self.done()
    }

    // ----- directional derivatives (FMI 3.0 section 2.2.11) ---------------

    /// `fmi3GetDirectionalDerivative`: the value references name whole
    /// variables (an array is all its elements), `seed` has one value per
    /// element of the knowns and `sensitivity` one per element of the
    /// unknowns; then as FMI 2.0 ([`Instance::seeded_derivative`]).
    pub fn directional_derivative3(
        &mut self,
        unknowns: Option<&[u32]>,
        knowns: Option<&[u32]>,
        seed: Option<&[f64]>,
        sensitivity: Option<&mut [f64]>,
    ) -> Fmi2Status {
        if !self.provides_directional_derivative() {
            return self.unsupported_in_any_state(
                Func::GetDirectionalDerivative,
                "providesDirectionalDerivatives is false",
            );
        }
        enter!(
            self,
            Func::GetDirectionalDerivative,
            "unknowns={}, knowns={}, seed={}",
            OptList(unknowns),
            OptList(knowns),
            OptList(seed)
        );
        let ix = check!(self.index3_or_fail());
        let unknowns = check!(self.required(unknowns, "unknowns"));
        let knowns = check!(self.required(knowns, "knowns"));
        let seed = check!(self.required(seed, "seed"));
        let sensitivity = check!(self.required(sensitivity, "sensitivity"));
        let unknowns =
            check!(self.float64_elements(ix, unknowns, sensitivity.len(), "nSensitivity"));
        let knowns = check!(self.float64_elements(ix, knowns, seed.len(), "nSeed"));
        self.seeded_derivative(&unknowns, &knowns, seed, sensitivity)
    }

    /// The FMI 2.0 value references of the elements of the Float64
    /// variables `vr`, which must be `n` (the argument `count`).
    fn float64_elements(
        &mut self,
        ix: &'static Index3,
        vr: &[u32],
        n: usize,
        count: &str,
    ) -> Result<Vec<u32>, Fmi2Status> {
        let mut elements = Vec::with_capacity(n);
        for &r in vr {
            match ix.target(r) {
                Some(Target3::Variable(var)) if var.var_type == Type3::Float64 => elements.extend(
                    var.elements
                        .iter()
                        .map(|&pos| self.description.variables[pos].value_reference),
                ),
                Some(Target3::Time) => {
                    return Err(self.fail(format_args!(
                        "variable 'time' (vr {r}) is the independent variable, neither a known nor an unknown of a directional derivative"
                    )))
                }
                target => return Err(self.wrong_type3(r, target, "Float64", format_args!(""))),
            }
        }
        if elements.len() != n {
            return Err(self.fail(format_args!(
                "{count} = {n}, but the value references address {} values (an array counts all its elements)",
                elements.len()
            )));
        }
        Ok(elements)
    }

    // ----- stepping (FMI 3.0 section 4.2.1) ----------------------------------

    /// `fmi3DoStep`: FMI 2.0's checks and step; then no event, no request to
    /// terminate, no early return, and the end of the last successful step.
    pub fn do_step3(
        &mut self,
        t: f64,
        h: f64,
        no_set_fmu_state_prior: bool,
        out: StepOutputs<'_>,
    ) -> Fmi2Status {
        let StepOutputs {
            event_handling_needed: Some(event),
            terminate_simulation: Some(terminate),
            early_return: Some(early),
            last_successful_time: Some(last),
        } = out
        else {
            return self.reject(
                Func::DoStep,
                format_args!(
                    "an output argument (eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime) is NULL"
                ),
            );
        };
        let status = self.do_step(t, h, no_set_fmu_state_prior);
        *event = false;
        *terminate = false;
        *early = false;
        *last = self.layer.last_successful_time;
        status
    }

    /// A function of a feature this FMU does not have (a row of the surface
    /// table): `fmi2Error`/`fmi3Error` with `why`, the capability flag that
    /// says so in FMI 2.0 (`not supported (...)`), the missing feature in FMI
    /// 3.0 (`not supported: ...`; the table allows every such FMI 3.0
    /// function in every state, so the message is this reason, not a
    /// state-machine one).
    pub fn unsupported(&mut self, func: Func, why: &str) -> Fmi2Status {
        enter!(self, func);
        match func.api() {
            Api::Fmi2 => self.fail(format_args!("not supported ({why})")),
            Api::Fmi3 => self.fail(format_args!("not supported: {why}")),
        }
    }
}
