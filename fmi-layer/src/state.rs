//! The Co-Simulation state machine (FMI 2.0 standard section 4.2.4, FMI 3.0
//! section 4.2): the states of an instance, the functions of both interfaces
//! and THE table of which function may be called in which state. Every
//! instance method asks [`allowed`] and nothing else.
//!
//! Model Exchange (FMI 2.0 section 3.2.3) adds eventMode and
//! continuousTimeMode; an instance of one interface type never enters the
//! states of the other, so one table serves both.
//!
//! FMI 3.0 Co-Simulation without event mode has the same states (FMI 3.0's
//! Step Mode is [`MachineState::StepComplete`], a step that returned
//! `fmi3Discard` leaves the instance in [`MachineState::StepFailed`]), so one
//! set of states serves both; each FMI 3.0 function has its own row. The
//! instance methods are written once, in FMI 2.0 terms, and an FMI 3.0
//! instance names and checks them through [`Func::in_api`].

use std::fmt;

pub use crate::surface::Interface;

named_enum! {
    /// State of a Co-Simulation slave (section 4.2.4, figure and table).
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
    #[repr(u8)]
    pub enum MachineState {
        /// Before `fmi2Instantiate` / after `fmi2FreeInstance` (no instance exists).
        StartAndEnd = "startAndEnd",
        Instantiated = "instantiated",
        InitializationMode = "initializationMode",
        StepComplete = "stepComplete",
        /// Asynchronous `fmi2DoStep` running: never entered (no async support).
        StepInProgress = "stepInProgress",
        /// `fmi2DoStep` returned `fmi2Discard`.
        StepFailed = "stepFailed",
        /// After `fmi2CancelStep`: never entered (no async support).
        StepCanceled = "stepCanceled",
        Terminated = "terminated",
        /// A function returned `fmi2Error`.
        Error = "error",
        /// A function returned `fmi2Fatal`: never entered by this library.
        Fatal = "fatal",
        /// Model Exchange: after `fmi2ExitInitializationMode`,
        /// `fmi2EnterEventMode` (FMI 2.0 section 3.2.3).
        EventMode = "eventMode",
        /// Model Exchange: after `fmi2EnterContinuousTimeMode`.
        ContinuousTimeMode = "continuousTimeMode",
    }
    /// Name as used in the standard's state diagram.
    fn name -> &'static str
}

impl MachineState {
    /// Bit of this state in a [`StateMask`].
    pub const fn bit(self) -> StateMask {
        1 << (self as u8)
    }

    /// Inverse of `self as u8` (used by FMU state deserialization).
    pub fn from_u8(v: u8) -> Option<Self> {
        Self::from_raw(v)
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
const S_EVENT: StateMask = MachineState::EventMode.bit();
const S_CT: StateMask = MachineState::ContinuousTimeMode.bit();

/// Mask of the states in which `fmi2GetReal` etc. may be called: values are
/// for debugging only in stepFailed/stepCanceled/error (footnotes 7, 8).
/// Model Exchange: also in eventMode and continuousTimeMode (section 3.2.3).
const GETTERS: StateMask =
    S_INIT | S_COMPLETE | S_FAILED | S_CANCELED | S_TERM | S_ERROR | S_EVENT | S_CT;
/// `fmi2Set*`: which variable may be set in which of these is decided per
/// variable (section 2.2.7, footnotes 1, 3, 6 of the table).
/// Model Exchange: also in eventMode and continuousTimeMode.
const SETTERS: StateMask = S_INST | S_INIT | S_COMPLETE | S_EVENT | S_CT;
/// `fmi2FreeInstance`, `fmi2Reset` and the FMU state functions.
const ANY_INSTANCE: StateMask =
    S_INST | S_INIT | S_COMPLETE | S_FAILED | S_CANCELED | S_TERM | S_ERROR | S_EVENT | S_CT;
/// `fmi2Get*Status`.
const STATUS: StateMask = S_COMPLETE | S_PROGRESS | S_FAILED | S_TERM;
/// Model Exchange, FMI 2.0 section 3.2.3: the states where a Model Exchange
/// function may be called (a Co-Simulation instance is never in
/// eventMode or continuousTimeMode, so these rows refuse it by state).
const ME_MODES: StateMask = S_EVENT | S_CT;
/// `fmi2GetEventIndicators`, `fmi2GetContinuousStates`.
const ME_STATES_READ: StateMask = S_INIT | S_EVENT | S_CT | S_TERM | S_ERROR;
/// `fmi2GetDerivatives`.
const ME_DERIVATIVES: StateMask = S_INIT | S_EVENT | S_CT | S_TERM | S_ERROR;
/// `fmi2GetNominalsOfContinuousStates`.
const ME_NOMINALS: StateMask = S_INST | S_EVENT | S_CT | S_TERM | S_ERROR;

/// One row of the surface table, as the state machine reads it.
struct Row {
    func: Func,
    name: &'static str,
    api: Api,
    interface: Interface,
    states: StateMask,
    /// An FMI 2.0 function's FMI 3.0 counterpart (the row's `as`).
    fmi3: Option<Func>,
}

/// Defines [`Func`] and [`TABLE`] from the surface table ([`crate::surface`]):
/// the functions in table order and where each may be called; FMI 2.0 as in
/// its section 4.2.4. FMI 3.0 functions this FMU does not implement (event
/// mode, clocks, configuration mode, Model Exchange, Scheduled Execution,
/// derivatives) are allowed in every state of an instance: they answer
/// `fmi3Error` with the reason, not with a state-machine message.
macro_rules! state_table {
    ({} $($api:ident $iface:ident $func:ident [$($states:tt)*] $(as $fmi3:ident)?
        fn $name:ident $([via $via:ident($entries:ident, $sink:ident)])?
        ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? = $body:expr;)*) => {
        /// Every function of the surface table: the FMI 2.0 common +
        /// Co-Simulation interface, then every function of FMI 3.0.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[repr(u8)]
        pub enum Func {
            $($func,)*
        }

        /// The surface table's rows, in [`Func`] order.
        const TABLE: &[Row] = &[$(Row {
            func: Func::$func,
            name: stringify!($name),
            api: Api::$api,
            interface: Interface::$iface,
            states: $($states)*,
            fmi3: counterpart!($($fmi3)?),
        },)*];
    };
}

/// `Some` of a row's `as` counterpart.
macro_rules! counterpart {
    () => {
        None
    };
    ($fmi3:ident) => {
        Some(Func::$fmi3)
    };
}

crate::fmi_surface!([state_table]);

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
        match api {
            Api::Fmi2 => self,
            Api::Fmi3 => TABLE[self as usize].fmi3.unwrap_or(self),
        }
    }

    /// Every function, in table order.
    pub fn all() -> impl Iterator<Item = Func> {
        TABLE.iter().map(|row| row.func)
    }

    /// The standard this function belongs to.
    pub fn api(self) -> Api {
        TABLE[self as usize].api
    }

    /// The interface type the standard puts this function in.
    pub fn interface(self) -> Interface {
        TABLE[self as usize].interface
    }

    /// Every function of `api`, in table order.
    pub fn of_api(api: Api) -> impl Iterator<Item = Func> {
        Self::all().filter(move |f| f.api() == api)
    }

    /// The exported C name, e.g. `"fmi2DoStep"`.
    pub fn name(self) -> &'static str {
        TABLE[self as usize].name
    }

    /// States in which the standard allows this function.
    pub fn allowed_states(self) -> StateMask {
        TABLE[self as usize].states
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
            assert_eq!(
                row.func as usize, i,
                "row {} ({}) out of order",
                i, row.name
            );
        }
    }

    #[test]
    fn state_bits_round_trip() {
        for s in MachineState::ALL {
            assert_eq!(MachineState::from_u8(s as u8), Some(s));
        }
        assert_eq!(MachineState::from_u8(12), None);
    }
}
