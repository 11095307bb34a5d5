//! The Co-Simulation state machine (FMI 2.0 standard section 4.2.4, FMI 3.0
//! section 4.2): the states of an instance, the functions of both interfaces
//! and THE table of which function may be called in which state. Every
//! instance method asks [`allowed`] and nothing else.
//!
//! FMI 3.0 Co-Simulation without event mode has the same states (FMI 3.0's
//! Step Mode is [`MachineState::StepComplete`], a step that returned
//! `fmi3Discard` leaves the instance in [`MachineState::StepFailed`]), so one
//! set of states serves both; each FMI 3.0 function has its own row. The
//! instance methods are written once, in FMI 2.0 terms, and an FMI 3.0
//! instance names and checks them through [`Func::in_api`].

use std::fmt;

/// State of a Co-Simulation slave (section 4.2.4, figure and table).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum MachineState {
    /// Before `fmi2Instantiate` / after `fmi2FreeInstance` (no instance exists).
    StartAndEnd = 0,
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 3,
    /// Asynchronous `fmi2DoStep` running: never entered (no async support).
    StepInProgress = 4,
    /// `fmi2DoStep` returned `fmi2Discard`.
    StepFailed = 5,
    /// After `fmi2CancelStep`: never entered (no async support).
    StepCanceled = 6,
    Terminated = 7,
    /// A function returned `fmi2Error`.
    Error = 8,
    /// A function returned `fmi2Fatal`: never entered by this library.
    Fatal = 9,
}

impl MachineState {
    /// Every state, in table order.
    pub const ALL: [MachineState; 10] = [
        MachineState::StartAndEnd,
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepInProgress,
        MachineState::StepFailed,
        MachineState::StepCanceled,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];

    /// Bit of this state in a [`StateMask`].
    pub const fn bit(self) -> StateMask {
        1 << (self as u8)
    }

    /// Name as used in the standard's state diagram.
    pub fn name(self) -> &'static str {
        match self {
            MachineState::StartAndEnd => "startAndEnd",
            MachineState::Instantiated => "instantiated",
            MachineState::InitializationMode => "initializationMode",
            MachineState::StepComplete => "stepComplete",
            MachineState::StepInProgress => "stepInProgress",
            MachineState::StepFailed => "stepFailed",
            MachineState::StepCanceled => "stepCanceled",
            MachineState::Terminated => "terminated",
            MachineState::Error => "error",
            MachineState::Fatal => "fatal",
        }
    }

    /// Inverse of `self as u8` (used by FMU state deserialization).
    pub fn from_u8(v: u8) -> Option<Self> {
        Self::ALL.get(v as usize).copied()
    }
}

impl fmt::Display for MachineState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Set of states, one bit per [`MachineState`].
pub type StateMask = u16;

const S_START: StateMask = MachineState::StartAndEnd.bit();
const S_INST: StateMask = MachineState::Instantiated.bit();
const S_INIT: StateMask = MachineState::InitializationMode.bit();
const S_COMPLETE: StateMask = MachineState::StepComplete.bit();
const S_PROGRESS: StateMask = MachineState::StepInProgress.bit();
const S_FAILED: StateMask = MachineState::StepFailed.bit();
const S_CANCELED: StateMask = MachineState::StepCanceled.bit();
const S_TERM: StateMask = MachineState::Terminated.bit();
const S_ERROR: StateMask = MachineState::Error.bit();
const S_FATAL: StateMask = MachineState::Fatal.bit();

/// Every function of the FMI 2.0 common + Co-Simulation interface, then every
/// function of FMI 3.0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Func {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    // FMI 3.0 (Co-Simulation; the other interface types' functions answer fmi3Error)
    Fmi3GetVersion,
    Fmi3SetDebugLogging,
    Fmi3InstantiateModelExchange,
    Fmi3InstantiateCoSimulation,
    Fmi3InstantiateScheduledExecution,
    Fmi3FreeInstance,
    Fmi3EnterInitializationMode,
    Fmi3ExitInitializationMode,
    Fmi3EnterEventMode,
    Fmi3Terminate,
    Fmi3Reset,
    Fmi3GetFloat32,
    Fmi3GetFloat64,
    Fmi3GetInt8,
    Fmi3GetUInt8,
    Fmi3GetInt16,
    Fmi3GetUInt16,
    Fmi3GetInt32,
    Fmi3GetUInt32,
    Fmi3GetInt64,
    Fmi3GetUInt64,
    Fmi3GetBoolean,
    Fmi3GetString,
    Fmi3GetBinary,
    Fmi3GetClock,
    Fmi3SetFloat32,
    Fmi3SetFloat64,
    Fmi3SetInt8,
    Fmi3SetUInt8,
    Fmi3SetInt16,
    Fmi3SetUInt16,
    Fmi3SetInt32,
    Fmi3SetUInt32,
    Fmi3SetInt64,
    Fmi3SetUInt64,
    Fmi3SetBoolean,
    Fmi3SetString,
    Fmi3SetBinary,
    Fmi3SetClock,
    Fmi3GetNumberOfVariableDependencies,
    Fmi3GetVariableDependencies,
    Fmi3GetFMUState,
    Fmi3SetFMUState,
    Fmi3FreeFMUState,
    Fmi3SerializedFMUStateSize,
    Fmi3SerializeFMUState,
    Fmi3DeserializeFMUState,
    Fmi3GetDirectionalDerivative,
    Fmi3GetAdjointDerivative,
    Fmi3EnterConfigurationMode,
    Fmi3ExitConfigurationMode,
    Fmi3GetIntervalDecimal,
    Fmi3GetIntervalFraction,
    Fmi3GetShiftDecimal,
    Fmi3GetShiftFraction,
    Fmi3SetIntervalDecimal,
    Fmi3SetIntervalFraction,
    Fmi3SetShiftDecimal,
    Fmi3SetShiftFraction,
    Fmi3EvaluateDiscreteStates,
    Fmi3UpdateDiscreteStates,
    Fmi3EnterContinuousTimeMode,
    Fmi3CompletedIntegratorStep,
    Fmi3SetTime,
    Fmi3SetContinuousStates,
    Fmi3GetContinuousStateDerivatives,
    Fmi3GetEventIndicators,
    Fmi3GetContinuousStates,
    Fmi3GetNominalsOfContinuousStates,
    Fmi3GetNumberOfEventIndicators,
    Fmi3GetNumberOfContinuousStates,
    Fmi3EnterStepMode,
    Fmi3GetOutputDerivatives,
    Fmi3DoStep,
    Fmi3ActivateModelPartition,
}

/// Mask of the states in which `fmi2GetReal` etc. may be called: values are
/// for debugging only in stepFailed/stepCanceled/error (footnotes 7, 8).
const GETTERS: StateMask = S_INIT | S_COMPLETE | S_FAILED | S_CANCELED | S_TERM | S_ERROR;
/// `fmi2Set*`: which variable may be set in which of these is decided per
/// variable (section 2.2.7, footnotes 1, 3, 6 of the table).
const SETTERS: StateMask = S_INST | S_INIT | S_COMPLETE;
/// `fmi2FreeInstance`, `fmi2Reset` and the FMU state functions.
const ANY_INSTANCE: StateMask =
    S_INST | S_INIT | S_COMPLETE | S_FAILED | S_CANCELED | S_TERM | S_ERROR;
/// `fmi2Get*Status`.
const STATUS: StateMask = S_COMPLETE | S_PROGRESS | S_FAILED | S_TERM;

/// The table: `(function, C name, states where it may be called)`; FMI 2.0
/// as in its section 4.2.4. FMI 3.0 functions this FMU does not implement
/// (event mode, clocks, configuration mode, Model Exchange, Scheduled
/// Execution, derivatives) are allowed in every state of an instance: they
/// answer `fmi3Error` with the reason, not with a state-machine message.
const TABLE: [(Func, &str, StateMask); 109] = [
    (
        Func::GetTypesPlatform,
        "fmi2GetTypesPlatform",
        ANY_INSTANCE | S_START | S_PROGRESS | S_FATAL,
    ),
    (
        Func::GetVersion,
        "fmi2GetVersion",
        ANY_INSTANCE | S_START | S_PROGRESS | S_FATAL,
    ),
    (
        Func::SetDebugLogging,
        "fmi2SetDebugLogging",
        ANY_INSTANCE | S_PROGRESS,
    ),
    (Func::Instantiate, "fmi2Instantiate", S_START),
    (Func::FreeInstance, "fmi2FreeInstance", ANY_INSTANCE),
    (Func::SetupExperiment, "fmi2SetupExperiment", S_INST),
    (
        Func::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        S_INST,
    ),
    (
        Func::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        S_INIT,
    ),
    (Func::Terminate, "fmi2Terminate", S_COMPLETE | S_FAILED),
    (Func::Reset, "fmi2Reset", ANY_INSTANCE),
    (Func::GetReal, "fmi2GetReal", GETTERS),
    (Func::GetInteger, "fmi2GetInteger", GETTERS),
    (Func::GetBoolean, "fmi2GetBoolean", GETTERS),
    (Func::GetString, "fmi2GetString", GETTERS),
    (Func::SetReal, "fmi2SetReal", SETTERS),
    (Func::SetInteger, "fmi2SetInteger", SETTERS),
    (Func::SetBoolean, "fmi2SetBoolean", SETTERS),
    (Func::SetString, "fmi2SetString", SETTERS),
    (Func::GetFMUstate, "fmi2GetFMUstate", ANY_INSTANCE),
    (Func::SetFMUstate, "fmi2SetFMUstate", ANY_INSTANCE),
    (Func::FreeFMUstate, "fmi2FreeFMUstate", ANY_INSTANCE),
    (
        Func::SerializedFMUstateSize,
        "fmi2SerializedFMUstateSize",
        ANY_INSTANCE,
    ),
    (
        Func::SerializeFMUstate,
        "fmi2SerializeFMUstate",
        ANY_INSTANCE,
    ),
    (
        Func::DeSerializeFMUstate,
        "fmi2DeSerializeFMUstate",
        ANY_INSTANCE,
    ),
    (
        Func::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        GETTERS,
    ),
    (
        Func::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        S_INST | S_INIT | S_COMPLETE,
    ),
    (
        Func::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        S_COMPLETE | S_FAILED | S_CANCELED | S_TERM | S_ERROR,
    ),
    (Func::DoStep, "fmi2DoStep", S_COMPLETE),
    (Func::CancelStep, "fmi2CancelStep", S_PROGRESS),
    (Func::GetStatus, "fmi2GetStatus", STATUS),
    (Func::GetRealStatus, "fmi2GetRealStatus", STATUS),
    (Func::GetIntegerStatus, "fmi2GetIntegerStatus", STATUS),
    (Func::GetBooleanStatus, "fmi2GetBooleanStatus", STATUS),
    (Func::GetStringStatus, "fmi2GetStringStatus", STATUS),
    (
        Func::Fmi3GetVersion,
        "fmi3GetVersion",
        ANY_INSTANCE | S_START | S_PROGRESS | S_FATAL,
    ),
    (
        Func::Fmi3SetDebugLogging,
        "fmi3SetDebugLogging",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3InstantiateModelExchange,
        "fmi3InstantiateModelExchange",
        S_START,
    ),
    (
        Func::Fmi3InstantiateCoSimulation,
        "fmi3InstantiateCoSimulation",
        S_START,
    ),
    (
        Func::Fmi3InstantiateScheduledExecution,
        "fmi3InstantiateScheduledExecution",
        S_START,
    ),
    (Func::Fmi3FreeInstance, "fmi3FreeInstance", ANY_INSTANCE),
    (
        Func::Fmi3EnterInitializationMode,
        "fmi3EnterInitializationMode",
        S_INST,
    ),
    (
        Func::Fmi3ExitInitializationMode,
        "fmi3ExitInitializationMode",
        S_INIT,
    ),
    (Func::Fmi3EnterEventMode, "fmi3EnterEventMode", ANY_INSTANCE),
    (Func::Fmi3Terminate, "fmi3Terminate", S_COMPLETE | S_FAILED),
    (Func::Fmi3Reset, "fmi3Reset", ANY_INSTANCE),
    (Func::Fmi3GetFloat32, "fmi3GetFloat32", GETTERS),
    (Func::Fmi3GetFloat64, "fmi3GetFloat64", GETTERS),
    (Func::Fmi3GetInt8, "fmi3GetInt8", GETTERS),
    (Func::Fmi3GetUInt8, "fmi3GetUInt8", GETTERS),
    (Func::Fmi3GetInt16, "fmi3GetInt16", GETTERS),
    (Func::Fmi3GetUInt16, "fmi3GetUInt16", GETTERS),
    (Func::Fmi3GetInt32, "fmi3GetInt32", GETTERS),
    (Func::Fmi3GetUInt32, "fmi3GetUInt32", GETTERS),
    (Func::Fmi3GetInt64, "fmi3GetInt64", GETTERS),
    (Func::Fmi3GetUInt64, "fmi3GetUInt64", GETTERS),
    (Func::Fmi3GetBoolean, "fmi3GetBoolean", GETTERS),
    (Func::Fmi3GetString, "fmi3GetString", GETTERS),
    (Func::Fmi3GetBinary, "fmi3GetBinary", GETTERS),
    (Func::Fmi3GetClock, "fmi3GetClock", ANY_INSTANCE),
    (Func::Fmi3SetFloat32, "fmi3SetFloat32", SETTERS),
    (Func::Fmi3SetFloat64, "fmi3SetFloat64", SETTERS),
    (Func::Fmi3SetInt8, "fmi3SetInt8", SETTERS),
    (Func::Fmi3SetUInt8, "fmi3SetUInt8", SETTERS),
    (Func::Fmi3SetInt16, "fmi3SetInt16", SETTERS),
    (Func::Fmi3SetUInt16, "fmi3SetUInt16", SETTERS),
    (Func::Fmi3SetInt32, "fmi3SetInt32", SETTERS),
    (Func::Fmi3SetUInt32, "fmi3SetUInt32", SETTERS),
    (Func::Fmi3SetInt64, "fmi3SetInt64", SETTERS),
    (Func::Fmi3SetUInt64, "fmi3SetUInt64", SETTERS),
    (Func::Fmi3SetBoolean, "fmi3SetBoolean", SETTERS),
    (Func::Fmi3SetString, "fmi3SetString", SETTERS),
    (Func::Fmi3SetBinary, "fmi3SetBinary", SETTERS),
    (Func::Fmi3SetClock, "fmi3SetClock", ANY_INSTANCE),
    (
        Func::Fmi3GetNumberOfVariableDependencies,
        "fmi3GetNumberOfVariableDependencies",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetVariableDependencies,
        "fmi3GetVariableDependencies",
        ANY_INSTANCE,
    ),
    (Func::Fmi3GetFMUState, "fmi3GetFMUState", ANY_INSTANCE),
    (Func::Fmi3SetFMUState, "fmi3SetFMUState", ANY_INSTANCE),
    (Func::Fmi3FreeFMUState, "fmi3FreeFMUState", ANY_INSTANCE),
    (
        Func::Fmi3SerializedFMUStateSize,
        "fmi3SerializedFMUStateSize",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3SerializeFMUState,
        "fmi3SerializeFMUState",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3DeserializeFMUState,
        "fmi3DeserializeFMUState",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetDirectionalDerivative,
        "fmi3GetDirectionalDerivative",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetAdjointDerivative,
        "fmi3GetAdjointDerivative",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3EnterConfigurationMode,
        "fmi3EnterConfigurationMode",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3ExitConfigurationMode,
        "fmi3ExitConfigurationMode",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetIntervalDecimal,
        "fmi3GetIntervalDecimal",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetIntervalFraction,
        "fmi3GetIntervalFraction",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetShiftDecimal,
        "fmi3GetShiftDecimal",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetShiftFraction,
        "fmi3GetShiftFraction",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3SetIntervalDecimal,
        "fmi3SetIntervalDecimal",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3SetIntervalFraction,
        "fmi3SetIntervalFraction",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3SetShiftDecimal,
        "fmi3SetShiftDecimal",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3SetShiftFraction,
        "fmi3SetShiftFraction",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3EvaluateDiscreteStates,
        "fmi3EvaluateDiscreteStates",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3UpdateDiscreteStates,
        "fmi3UpdateDiscreteStates",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3EnterContinuousTimeMode,
        "fmi3EnterContinuousTimeMode",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3CompletedIntegratorStep,
        "fmi3CompletedIntegratorStep",
        ANY_INSTANCE,
    ),
    (Func::Fmi3SetTime, "fmi3SetTime", ANY_INSTANCE),
    (
        Func::Fmi3SetContinuousStates,
        "fmi3SetContinuousStates",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetContinuousStateDerivatives,
        "fmi3GetContinuousStateDerivatives",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetEventIndicators,
        "fmi3GetEventIndicators",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetContinuousStates,
        "fmi3GetContinuousStates",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetNominalsOfContinuousStates,
        "fmi3GetNominalsOfContinuousStates",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetNumberOfEventIndicators,
        "fmi3GetNumberOfEventIndicators",
        ANY_INSTANCE,
    ),
    (
        Func::Fmi3GetNumberOfContinuousStates,
        "fmi3GetNumberOfContinuousStates",
        ANY_INSTANCE,
    ),
    (Func::Fmi3EnterStepMode, "fmi3EnterStepMode", ANY_INSTANCE),
    (
        Func::Fmi3GetOutputDerivatives,
        "fmi3GetOutputDerivatives",
        ANY_INSTANCE,
    ),
    (Func::Fmi3DoStep, "fmi3DoStep", S_COMPLETE),
    (
        Func::Fmi3ActivateModelPartition,
        "fmi3ActivateModelPartition",
        ANY_INSTANCE,
    ),
];

/// Which standard's C interface an instance was created through.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Api {
    Fmi2,
    Fmi3,
}

impl Func {
    /// This function as the FMU's importer calls it through `api`: an FMI
    /// 2.0 function's FMI 3.0 counterpart for [`Api::Fmi3`] (`fmi2GetReal`
    /// -> `fmi3GetFloat64`, `fmi2SetupExperiment` and
    /// `fmi2EnterInitializationMode` -> `fmi3EnterInitializationMode`, ...),
    /// else itself.
    #[inline]
    pub fn in_api(self, api: Api) -> Func {
        if api == Api::Fmi2 {
            return self;
        }
        match self {
            Func::GetVersion => Func::Fmi3GetVersion,
            Func::SetDebugLogging => Func::Fmi3SetDebugLogging,
            Func::Instantiate => Func::Fmi3InstantiateCoSimulation,
            Func::FreeInstance => Func::Fmi3FreeInstance,
            Func::SetupExperiment | Func::EnterInitializationMode => {
                Func::Fmi3EnterInitializationMode
            }
            Func::ExitInitializationMode => Func::Fmi3ExitInitializationMode,
            Func::Terminate => Func::Fmi3Terminate,
            Func::Reset => Func::Fmi3Reset,
            Func::GetReal => Func::Fmi3GetFloat64,
            Func::GetInteger => Func::Fmi3GetInt32,
            Func::GetBoolean => Func::Fmi3GetBoolean,
            Func::GetString => Func::Fmi3GetString,
            Func::SetReal => Func::Fmi3SetFloat64,
            Func::SetInteger => Func::Fmi3SetInt32,
            Func::SetBoolean => Func::Fmi3SetBoolean,
            Func::SetString => Func::Fmi3SetString,
            Func::GetFMUstate => Func::Fmi3GetFMUState,
            Func::SetFMUstate => Func::Fmi3SetFMUState,
            Func::FreeFMUstate => Func::Fmi3FreeFMUState,
            Func::SerializedFMUstateSize => Func::Fmi3SerializedFMUStateSize,
            Func::SerializeFMUstate => Func::Fmi3SerializeFMUState,
            Func::DeSerializeFMUstate => Func::Fmi3DeserializeFMUState,
            Func::GetDirectionalDerivative => Func::Fmi3GetDirectionalDerivative,
            Func::GetRealOutputDerivatives => Func::Fmi3GetOutputDerivatives,
            Func::DoStep => Func::Fmi3DoStep,
            f => f,
        }
    }

    /// Every function, in table order.
    pub fn all() -> impl Iterator<Item = Func> {
        TABLE.iter().map(|row| row.0)
    }

    /// The standard this function belongs to.
    pub fn api(self) -> Api {
        if (self as u8) < (Func::Fmi3GetVersion as u8) {
            Api::Fmi2
        } else {
            Api::Fmi3
        }
    }

    /// Every function of `api`, in table order.
    pub fn of_api(api: Api) -> impl Iterator<Item = Func> {
        Self::all().filter(move |f| f.api() == api)
    }

    /// The exported C name, e.g. `"fmi2DoStep"`.
    pub fn name(self) -> &'static str {
        TABLE[self as usize].1
    }

    /// States in which the standard allows this function.
    pub fn allowed_states(self) -> StateMask {
        TABLE[self as usize].2
    }
}

impl fmt::Display for Func {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Whether `func` may be called in `state` (the one place the table is read).
#[inline]
pub fn allowed(func: Func, state: MachineState) -> bool {
    func.allowed_states() & state.bit() != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_rows_are_in_enum_order() {
        for (i, row) in TABLE.iter().enumerate() {
            assert_eq!(row.0 as usize, i, "row {} ({}) out of order", i, row.1);
        }
    }

    #[test]
    fn state_bits_round_trip() {
        for s in MachineState::ALL {
            assert_eq!(MachineState::from_u8(s as u8), Some(s));
        }
        assert_eq!(MachineState::from_u8(10), None);
    }
}
