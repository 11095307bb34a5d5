//! The FMI 2.0 Co-Simulation state machine (standard section 4.2.4): the
//! states of a slave, the functions of the interface and THE table of which
//! function may be called in which state. Every instance method asks
//! [`allowed`] and nothing else.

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

/// Every function of the FMI 2.0 common + Co-Simulation interface.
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

/// The table of section 4.2.4: `(function, C name, states where it may be called)`.
const TABLE: [(Func, &str, StateMask); 34] = [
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
];

impl Func {
    /// Every function, in table order.
    pub fn all() -> impl Iterator<Item = Func> {
        TABLE.iter().map(|row| row.0)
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
