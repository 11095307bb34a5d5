//! Tests of the FMI layer with a small test-only model: a first-order lag
//! `dy/dt = (u - y) / T` plus a direct feed-through output `z = gain * u`.

use std::ffi::c_int;
use std::sync::{Arc, Mutex, OnceLock};

use model_description::{
    Causality, Initial, ModelDescription, ScalarVariable, VarType, Variability,
};

use super::fmustate::FmuState;
use super::instance::{Instance, StateSlot, StatusValue, ERROR_STATE_NEXT, NOT_INSTANTIATED};
use super::logging::{log_categories, LogCategory, LogSink};
use super::model::{FmuEntry, FmuModel, ModelError, ModelLog, ModelResult};
use super::state::{allowed, Api, Func, Interface, MachineState};
use super::types::{fmi2FMUstate, Fmi2Status};

// ----- the test model -------------------------------------------------------

pub(super) const VR_T: u32 = 0; // Real parameter fixed, time constant
pub(super) const VR_U: u32 = 1; // Real input with start
pub(super) const VR_Y: u32 = 2; // Real output (state)
pub(super) const VR_GAIN: u32 = 3; // Real parameter tunable
pub(super) const VR_Z: u32 = 4; // Real output = gain * u
pub(super) const VR_N: u32 = 5; // Integer parameter fixed (substeps)
pub(super) const VR_EN: u32 = 6; // Boolean parameter fixed
pub(super) const VR_MODE: u32 = 7; // Integer input: 0 ok, 1 step error, 2 step discard, 3 step panic, 4 step warning, 5 panic in get z
pub(super) const VR_TC: u32 = 8; // Real calculated parameter 1/T
pub(super) const VR_STEPS: u32 = 9; // Integer output
pub(super) const VR_NOSTART: u32 = 10; // Real input without start
pub(super) const VR_LOCAL: u32 = 11; // Real local, calculated
pub(super) const VR_FLAG: u32 = 12; // Boolean input with start
pub(super) const VR_UNKNOWN: u32 = 100;

pub(super) fn real(
    name: &str,
    vr: u32,
    c: Causality,
    v: Variability,
    initial: Option<Initial>,
    start: Option<f64>,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: String::new(),
        causality: c,
        variability: v,
        initial,
        var_type: VarType::Real {
            unit: None,
            display_unit: None,
            start,
            min: None,
            max: None,
        },
    }
}

pub(super) fn integer(
    name: &str,
    vr: u32,
    c: Causality,
    v: Variability,
    start: Option<i32>,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: String::new(),
        causality: c,
        variability: v,
        initial: None,
        var_type: VarType::Integer {
            start,
            min: None,
            max: None,
        },
    }
}

pub(super) fn boolean(
    name: &str,
    vr: u32,
    c: Causality,
    v: Variability,
    start: Option<bool>,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: String::new(),
        causality: c,
        variability: v,
        initial: None,
        var_type: VarType::Boolean { start },
    }
}

fn build_description(guid: &str) -> ModelDescription {
    use Causality::*;
    use Variability::*;
    ModelDescription {
        model_name: "FirstOrder".into(),
        guid: guid.into(),
        log_categories: log_categories(),
        variables: vec![
            real("T", VR_T, Parameter, Fixed, Some(Initial::Exact), Some(1.0)),
            real("u", VR_U, Input, Continuous, None, Some(0.0)),
            real(
                "y",
                VR_Y,
                Output,
                Continuous,
                Some(Initial::Exact),
                Some(0.0),
            ),
            real(
                "gain",
                VR_GAIN,
                Parameter,
                Tunable,
                Some(Initial::Exact),
                Some(2.0),
            ),
            real(
                "z",
                VR_Z,
                Output,
                Continuous,
                Some(Initial::Calculated),
                None,
            ),
            integer("n", VR_N, Parameter, Fixed, Some(3)),
            boolean("enabled", VR_EN, Parameter, Fixed, Some(true)),
            integer("mode", VR_MODE, Input, Discrete, Some(0)),
            real(
                "Tc",
                VR_TC,
                CalculatedParameter,
                Fixed,
                Some(Initial::Calculated),
                None,
            ),
            integer("steps", VR_STEPS, Output, Discrete, None),
            real("noStart", VR_NOSTART, Input, Continuous, None, None),
            real(
                "local",
                VR_LOCAL,
                Local,
                Continuous,
                Some(Initial::Calculated),
                None,
            ),
            boolean("flag", VR_FLAG, Input, Discrete, Some(false)),
        ],
        ..Default::default()
    }
}

pub(super) fn desc_a() -> &'static ModelDescription {
    static D: OnceLock<ModelDescription> = OnceLock::new();
    D.get_or_init(|| build_description("{test-guid-a}"))
}

pub(super) fn desc_b() -> &'static ModelDescription {
    static D: OnceLock<ModelDescription> = OnceLock::new();
    D.get_or_init(|| build_description("{test-guid-b}"))
}

#[derive(Clone, Debug, PartialEq)]
struct FirstOrder {
    desc: &'static ModelDescription,
    t: f64,
    u: f64,
    y: f64,
    gain: f64,
    n: i32,
    enabled: bool,
    mode: i32,
    steps: i32,
    no_start: f64,
    flag: bool,
}

impl FirstOrder {
    fn new(desc: &'static ModelDescription) -> Self {
        Self {
            desc,
            t: 1.0,
            u: 0.0,
            y: 0.0,
            gain: 2.0,
            n: 3,
            enabled: true,
            mode: 0,
            steps: 0,
            no_start: 0.0,
            flag: false,
        }
    }
}

fn model_a() -> Box<dyn FmuModel> {
    Box::new(FirstOrder::new(desc_a()))
}
fn model_b() -> Box<dyn FmuModel> {
    Box::new(FirstOrder::new(desc_b()))
}

pub(super) fn entries() -> &'static [FmuEntry] {
    static E: [FmuEntry; 2] = [
        FmuEntry {
            description: desc_a,
            instantiate: model_a,
        },
        FmuEntry {
            description: desc_b,
            instantiate: model_b,
        },
    ];
    &E
}

impl FmuModel for FirstOrder {
    fn description(&self) -> &'static ModelDescription {
        self.desc
    }
    fn reset(&mut self) {
        *self = FirstOrder::new(self.desc);
    }
    fn get_real(&mut self, vr: u32) -> f64 {
        match vr {
            VR_T => self.t,
            VR_U => self.u,
            VR_Y => self.y,
            VR_GAIN => self.gain,
            VR_Z => {
                if self.mode == 5 {
                    panic!("get z panics in mode 5");
                }
                self.gain * self.u
            }
            VR_TC => 1.0 / self.t,
            VR_NOSTART => self.no_start,
            VR_LOCAL => self.y - self.u,
            _ => unreachable!("layer checked the vr"),
        }
    }
    fn get_integer(&mut self, vr: u32) -> i32 {
        match vr {
            VR_N => self.n,
            VR_MODE => self.mode,
            VR_STEPS => self.steps,
            _ => unreachable!(),
        }
    }
    fn get_boolean(&mut self, vr: u32) -> bool {
        match vr {
            VR_EN => self.enabled,
            VR_FLAG => self.flag,
            _ => unreachable!(),
        }
    }
    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult {
        match vr {
            VR_T => self.t = value,
            VR_U => {
                if value.abs() > 1e6 {
                    return Err(ModelError::error(format!(
                        "input u = {value} is out of range"
                    )));
                }
                self.u = value
            }
            VR_GAIN => self.gain = value,
            VR_NOSTART => self.no_start = value,
            _ => unreachable!(),
        }
        Ok(())
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult {
        match vr {
            VR_N => self.n = value,
            VR_MODE => self.mode = value,
            _ => unreachable!(),
        }
        Ok(())
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> ModelResult {
        match vr {
            VR_EN => self.enabled = value,
            VR_FLAG => self.flag = value,
            _ => unreachable!(),
        }
        Ok(())
    }
    fn setup_experiment(&mut self, _tolerance: Option<f64>, _start: f64, _stop: Option<f64>) {}
    fn exit_initialization_mode(&mut self, log: &mut dyn ModelLog) -> ModelResult {
        if self.t <= 0.0 {
            return Err(ModelError::error(format!(
                "parameter T = {} must be > 0",
                self.t
            )));
        }
        log.event("initialized");
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64, log: &mut dyn ModelLog) -> ModelResult {
        match self.mode {
            1 => return Err(ModelError::error("forced error")),
            2 => return Err(ModelError::discard("forced discard")),
            3 => panic!("forced panic in do_step"),
            4 => log.warning("forced warning"),
            _ => {}
        }
        let sub = h / self.n as f64;
        for _ in 0..self.n {
            if self.enabled {
                self.y = self.u + (self.y - self.u) * (-sub / self.t).exp();
            }
        }
        self.steps += 1;
        log.event("step done");
        log.integrator(format_args!("{} substeps", self.n));
        Ok(())
    }
    fn clone_model(&self) -> Box<dyn FmuModel> {
        Box::new(self.clone())
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        for v in [self.t, self.u, self.y, self.gain, self.no_start] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for v in [self.n, self.mode, self.steps] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.push(self.enabled as u8);
        out.push(self.flag as u8);
    }
    fn deserialize(&mut self, bytes: &[u8]) -> ModelResult {
        if bytes.len() != 5 * 8 + 3 * 4 + 2 {
            return Err(ModelError::error(format!(
                "model state has {} bytes",
                bytes.len()
            )));
        }
        let f = |i: usize| f64::from_le_bytes(bytes[8 * i..8 * i + 8].try_into().unwrap());
        let n = |i: usize| i32::from_le_bytes(bytes[40 + 4 * i..44 + 4 * i].try_into().unwrap());
        *self = FirstOrder {
            desc: self.desc,
            t: f(0),
            u: f(1),
            y: f(2),
            gain: f(3),
            no_start: f(4),
            n: n(0),
            mode: n(1),
            steps: n(2),
            enabled: bytes[52] != 0,
            flag: bytes[53] != 0,
        };
        Ok(())
    }
}

// ----- helpers ----------------------------------------------------------------

pub(super) type Logs = Arc<Mutex<Vec<(Fmi2Status, LogCategory, String)>>>;

pub(super) fn sink(logs: &Logs) -> Box<dyn LogSink> {
    let logs = logs.clone();
    Box::new(move |s: Fmi2Status, c: LogCategory, m: &str| {
        logs.lock().unwrap().push((s, c, m.to_string()))
    })
}

pub(super) fn new_logs() -> Logs {
    Arc::new(Mutex::new(Vec::new()))
}

fn make(guid: &str, logging_on: bool) -> (Instance, Logs) {
    let logs = new_logs();
    let inst = Instance::instantiate(entries(), "inst", 1, guid, Some(sink(&logs)), logging_on)
        .expect("instantiate");
    (inst, logs)
}

fn fresh() -> (Instance, Logs) {
    make("{test-guid-a}", false)
}

fn to_init(inst: &mut Instance) {
    assert_eq!(inst.setup_experiment(None, 0.0, None), Fmi2Status::OK);
    assert_eq!(inst.enter_initialization_mode(), Fmi2Status::OK);
}

fn to_step_complete(inst: &mut Instance) {
    to_init(inst);
    assert_eq!(inst.exit_initialization_mode(), Fmi2Status::OK);
}

fn running() -> (Instance, Logs) {
    let (mut i, l) = fresh();
    to_step_complete(&mut i);
    (i, l)
}

fn get_r(inst: &mut Instance, vr: u32) -> f64 {
    let mut v = [0.0];
    assert_eq!(inst.get_real(Some(&[vr]), Some(&mut v)), Fmi2Status::OK);
    v[0]
}

fn set_r(inst: &mut Instance, vr: u32, v: f64) -> Fmi2Status {
    inst.set_real(Some(&[vr]), Some(&[v]))
}

fn step(inst: &mut Instance, h: f64) -> Fmi2Status {
    let t = inst.time();
    inst.do_step(t, h, false)
}

/// The error messages so far; each must end with where the instance stands
/// and how to go on (the error state, or no instance after fmi2Instantiate).
fn errors(logs: &Logs) -> Vec<String> {
    let errs: Vec<String> = logs
        .lock()
        .unwrap()
        .iter()
        .filter(|l| l.0 == Fmi2Status::Error)
        .map(|l| l.2.clone())
        .collect();
    for m in &errs {
        let end = if m.starts_with("fmi2Instantiate:") {
            NOT_INSTANTIATED
        } else {
            ERROR_STATE_NEXT
        };
        assert!(
            m.ends_with(&format!("; {end}")),
            "the message does not say how to go on: {m:?}"
        );
    }
    errs
}

fn last_error(logs: &Logs) -> String {
    errors(logs).pop().unwrap_or_default()
}

fn outputs(inst: &mut Instance) -> [u64; 3] {
    let mut v = [0.0; 3];
    assert_eq!(
        inst.get_real(Some(&[VR_Y, VR_Z, VR_LOCAL]), Some(&mut v)),
        Fmi2Status::OK
    );
    v.map(f64::to_bits)
}

// ----- state machine -----------------------------------------------------------

/// Allowed states per function, transcribed from the table in FMI 2.0
/// section 4.2.4 (letters: S startAndEnd, I instantiated, N initializationMode,
/// C stepComplete, P stepInProgress, F stepFailed, X stepCanceled,
/// T terminated, E error, Z fatal) and, for Model Exchange, from the table of
/// section 3.2.3 (V eventMode, W continuousTimeMode). Independent of
/// `state.rs` on purpose.
fn standard_table(f: Func) -> &'static str {
    use Func::*;
    match f {
        GetTypesPlatform | GetVersion => "SINCPFXTEZVW",
        SetDebugLogging => "INCPFXTEVW",
        Instantiate => "S",
        FreeInstance | Reset => "INCFXTEVW",
        SetupExperiment | EnterInitializationMode => "I",
        ExitInitializationMode => "N",
        Terminate => "CFVW",
        GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => "NCFXTEVW",
        SetReal | SetInteger | SetBoolean | SetString => "INCVW",
        SetRealInputDerivatives => "INC",
        GetFMUstate
        | SetFMUstate
        | FreeFMUstate
        | SerializedFMUstateSize
        | SerializeFMUstate
        | DeSerializeFMUstate => "INCFXTEVW",
        GetRealOutputDerivatives => "CFXTE",
        DoStep => "C",
        CancelStep => "P",
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => "CPFT",
        EnterEventMode | SetTime => "VW",
        NewDiscreteStates | EnterContinuousTimeMode => "V",
        CompletedIntegratorStep | SetContinuousStates => "W",
        GetDerivatives | GetEventIndicators | GetContinuousStates => "NVWTE",
        GetNominalsOfContinuousStates => "IVWTE",
        _ => unreachable!("{f}: an FMI 3.0 function (see tests/fmi3.rs)"),
    }
}

pub(super) fn letter(s: MachineState) -> char {
    match s {
        MachineState::StartAndEnd => 'S',
        MachineState::Instantiated => 'I',
        MachineState::InitializationMode => 'N',
        MachineState::StepComplete => 'C',
        MachineState::StepInProgress => 'P',
        MachineState::StepFailed => 'F',
        MachineState::StepCanceled => 'X',
        MachineState::Terminated => 'T',
        MachineState::Error => 'E',
        MachineState::Fatal => 'Z',
        MachineState::EventMode => 'V',
        MachineState::ContinuousTimeMode => 'W',
    }
}

#[test]
fn state_table_matches_standard() {
    let mut n = 0;
    for f in Func::of_api(Api::Fmi2) {
        for s in MachineState::ALL {
            let expected = standard_table(f).contains(letter(s));
            assert_eq!(allowed(f, s), expected, "{} in {}", f.name(), s);
            n += 1;
        }
    }
    assert_eq!(n, 44 * 12);
}

/// Brings a fresh instance into `s` by a call sequence.
fn reach(s: MachineState) -> (Instance, Logs) {
    let (mut i, l) = fresh();
    match s {
        MachineState::Instantiated => {}
        MachineState::InitializationMode => to_init(&mut i),
        MachineState::StepComplete => to_step_complete(&mut i),
        MachineState::StepFailed => {
            to_step_complete(&mut i);
            assert_eq!(i.set_integer(Some(&[VR_MODE]), Some(&[2])), Fmi2Status::OK);
            assert_eq!(step(&mut i, 0.1), Fmi2Status::Discard);
        }
        MachineState::Terminated => {
            to_step_complete(&mut i);
            assert_eq!(i.terminate(), Fmi2Status::OK);
        }
        MachineState::Error => {
            to_step_complete(&mut i);
            assert_eq!(i.set_integer(Some(&[VR_MODE]), Some(&[1])), Fmi2Status::OK);
            assert_eq!(step(&mut i, 0.1), Fmi2Status::Error);
        }
        other => panic!("state {other} is not reachable"),
    }
    assert_eq!(i.state(), s);
    l.lock().unwrap().clear();
    (i, l)
}

/// `get_fmu_state` into a new slot: its status and the state it created.
pub(super) fn new_state(i: &mut Instance) -> (Fmi2Status, Option<Box<FmuState>>) {
    into_new(|slot| i.get_fmu_state(slot))
}

/// `deserialize_fmu_state` of `bytes` into a new slot.
fn new_state_from(i: &mut Instance, bytes: Option<&[u8]>) -> (Fmi2Status, Option<Box<FmuState>>) {
    into_new(|slot| i.deserialize_fmu_state(bytes, slot))
}

fn into_new(f: impl FnOnce(StateSlot<'_>) -> Fmi2Status) -> (Fmi2Status, Option<Box<FmuState>>) {
    let mut p: fmi2FMUstate = std::ptr::null_mut();
    let status = f(StateSlot::New(&mut p));
    // SAFETY: a non-NULL `p` is the state the slot made with Box::into_raw.
    (
        status,
        (!p.is_null()).then(|| unsafe { Box::from_raw(p as *mut FmuState) }),
    )
}

/// A state of the test FMU taken in stepComplete (for the FMU state functions).
fn helper_state() -> Box<FmuState> {
    let (mut h, _) = running();
    new_state(&mut h).1.expect("state")
}

/// Calls `f` on `inst` with valid arguments.
fn invoke(inst: &mut Instance, f: Func) -> Fmi2Status {
    use Func::*;
    match f {
        SetDebugLogging => inst.set_debug_logging(true, None),
        SetupExperiment => inst.setup_experiment(None, 0.0, Some(10.0)),
        EnterInitializationMode => inst.enter_initialization_mode(),
        ExitInitializationMode => inst.exit_initialization_mode(),
        Terminate => inst.terminate(),
        Reset => inst.reset(),
        GetReal => inst.get_real(Some(&[VR_U]), Some(&mut [0.0])),
        GetInteger => inst.get_integer(Some(&[VR_N]), Some(&mut [0])),
        GetBoolean => inst.get_boolean(Some(&[VR_EN]), Some(&mut [0])),
        GetString => inst.no_strings(f, Some(&[]), true),
        SetReal => inst.set_real(Some(&[VR_U]), Some(&[0.5])),
        SetInteger => inst.set_integer(Some(&[VR_MODE]), Some(&[0])),
        SetBoolean => inst.set_boolean(Some(&[VR_FLAG]), Some(&[1])),
        SetString => inst.no_strings(f, Some(&[]), true),
        GetFMUstate => new_state(inst).0,
        SetFMUstate => inst.set_fmu_state(&helper_state()),
        FreeFMUstate => inst.free_fmu_state(),
        SerializedFMUstateSize => inst.serialized_fmu_state_size(&helper_state(), Some(&mut 0)),
        SerializeFMUstate => {
            let st = helper_state();
            let mut buf = vec![0u8; st.bytes().len()];
            inst.serialize_fmu_state(&st, Some(&mut buf))
        }
        DeSerializeFMUstate => {
            let st = helper_state();
            new_state_from(inst, Some(st.bytes())).0
        }
        GetDirectionalDerivative | SetRealInputDerivatives | GetRealOutputDerivatives => {
            inst.unsupported(f, "the capability flag is false")
        }
        DoStep => step(inst, 0.1),
        CancelStep => inst.cancel_step(),
        GetStatus => inst.get_status(f, 0, StatusValue::Status),
        GetRealStatus => inst.get_status(f, 2, StatusValue::Real(&mut 0.0)),
        GetIntegerStatus => inst.get_status(f, 2, StatusValue::Integer),
        GetBooleanStatus => inst.get_status(f, 3, StatusValue::Boolean(&mut 1)),
        GetStringStatus => inst.get_status(f, 1, StatusValue::String),
        EnterEventMode => inst.enter_event_mode(),
        NewDiscreteStates => inst.new_discrete_states(Some(&mut Default::default())),
        EnterContinuousTimeMode => inst.enter_continuous_time_mode(),
        CompletedIntegratorStep => inst.completed_integrator_step(true, Some(&mut 0), Some(&mut 0)),
        SetTime => inst.set_time(0.0),
        SetContinuousStates => inst.set_continuous_states(Some(&[]), 0),
        GetDerivatives => inst.get_derivatives(Some(&mut []), 0),
        GetEventIndicators => inst.get_event_indicators(Some(&mut []), 0),
        GetContinuousStates => inst.get_continuous_states(Some(&mut []), 0),
        GetNominalsOfContinuousStates => inst.get_nominals_of_continuous_states(Some(&mut []), 0),
        GetTypesPlatform | GetVersion | Instantiate | FreeInstance => {
            unreachable!("not an instance method")
        }
        _ => unreachable!("{f}: an FMI 3.0 function (see tests/fmi3.rs)"),
    }
}

/// Status of an allowed call with valid arguments.
fn expected_when_allowed(f: Func) -> Fmi2Status {
    use Func::*;
    match f {
        GetDirectionalDerivative
        | SetRealInputDerivatives
        | GetRealOutputDerivatives
        | CancelStep => Fmi2Status::Error,
        GetStatus | GetIntegerStatus | GetStringStatus => Fmi2Status::Discard,
        _ => Fmi2Status::OK,
    }
}

#[test]
fn every_function_in_every_reachable_state() {
    let reachable = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepFailed,
        MachineState::Terminated,
        MachineState::Error,
    ];
    let mut checked = 0;
    for f in Func::of_api(Api::Fmi2) {
        if matches!(
            f,
            Func::GetTypesPlatform | Func::GetVersion | Func::Instantiate | Func::FreeInstance
        ) {
            continue;
        }
        if f.interface() == Interface::ModelExchange {
            // refused in every state of this Co-Simulation instance
            for s in reachable {
                let (mut inst, logs) = reach(s);
                assert_eq!(invoke(&mut inst, f), Fmi2Status::Error, "{f} in {s}");
                let expected = format!(
                    "{f}: not allowed in state {s}: {f} is a Model Exchange function, and this \
                     instance was instantiated for Co-Simulation"
                );
                let errs = errors(&logs);
                assert!(errs.iter().any(|m| m.starts_with(&expected)), "{errs:?}");
                checked += 1;
            }
            continue;
        }
        for s in reachable {
            let (mut inst, logs) = reach(s);
            let status = invoke(&mut inst, f);
            let ok_by_standard = standard_table(f).contains(letter(s));
            let errs = errors(&logs);
            if ok_by_standard {
                assert_eq!(
                    status,
                    expected_when_allowed(f),
                    "{} in {}: {:?}",
                    f.name(),
                    s,
                    errs
                );
                assert!(
                    !errs.iter().any(|m| m.contains("not allowed")),
                    "{} in {}: {:?}",
                    f.name(),
                    s,
                    errs
                );
            } else {
                assert_eq!(
                    status,
                    Fmi2Status::Error,
                    "{} in {} must be refused",
                    f.name(),
                    s
                );
                assert_eq!(inst.state(), MachineState::Error, "{} in {}", f.name(), s);
                let expected = format!("{}: not allowed in state {}", f.name(), s);
                assert!(
                    errs.iter().any(|m| m.starts_with(&expected)),
                    "{} in {}: logs {:?}",
                    f.name(),
                    s,
                    errs
                );
            }
            checked += 1;
        }
    }
    // 30 functions of Co-Simulation and common, 10 of Model Exchange
    assert_eq!(checked, 40 * 6);
}

#[test]
fn transitions() {
    let (mut i, _) = fresh();
    assert_eq!(i.state(), MachineState::Instantiated);
    to_init(&mut i);
    assert_eq!(i.state(), MachineState::InitializationMode);
    assert_eq!(i.exit_initialization_mode(), Fmi2Status::OK);
    assert_eq!(i.state(), MachineState::StepComplete);
    assert_eq!(step(&mut i, 0.5), Fmi2Status::OK);
    assert_eq!(i.state(), MachineState::StepComplete);
    assert_eq!(i.terminate(), Fmi2Status::OK);
    assert_eq!(i.state(), MachineState::Terminated);
    assert_eq!(i.reset(), Fmi2Status::OK);
    assert_eq!(i.state(), MachineState::Instantiated);
}

#[test]
fn discard_goes_to_step_failed_and_keeps_last_successful_time() {
    let (mut i, _) = running();
    assert_eq!(step(&mut i, 0.25), Fmi2Status::OK);
    assert_eq!(i.set_integer(Some(&[VR_MODE]), Some(&[2])), Fmi2Status::OK);
    assert_eq!(step(&mut i, 0.25), Fmi2Status::Discard);
    assert_eq!(i.state(), MachineState::StepFailed);
    let mut t = f64::NAN;
    assert_eq!(
        i.get_status(Func::GetRealStatus, 2, StatusValue::Real(&mut t)),
        Fmi2Status::OK
    );
    assert_eq!(t, 0.25);
    let mut term = 1;
    assert_eq!(
        i.get_status(Func::GetBooleanStatus, 3, StatusValue::Boolean(&mut term)),
        Fmi2Status::OK
    );
    assert_eq!(term, 0);
    assert_eq!(i.terminate(), Fmi2Status::OK);
}

#[test]
fn model_error_in_exit_initialization_goes_to_error() {
    let (mut i, logs) = fresh();
    to_init(&mut i);
    assert_eq!(set_r(&mut i, VR_T, -1.0), Fmi2Status::OK);
    assert_eq!(i.exit_initialization_mode(), Fmi2Status::Error);
    assert_eq!(i.state(), MachineState::Error);
    assert!(
        last_error(&logs).contains("fmi2ExitInitializationMode: parameter T = -1"),
        "{:?}",
        errors(&logs)
    );
}

// ----- argument validation ------------------------------------------------------

#[test]
fn null_arrays_with_nvr_and_without() {
    let (mut i, logs) = running();
    // nvr == 0 with "NULL" arrays: Some(&[]) as the C layer passes it
    assert_eq!(i.get_real(Some(&[]), Some(&mut [])), Fmi2Status::OK);
    assert_eq!(i.set_real(Some(&[]), Some(&[])), Fmi2Status::OK);
    assert_eq!(i.get_real(None, Some(&mut [0.0])), Fmi2Status::Error);
    assert!(last_error(&logs).starts_with("fmi2GetReal: argument vr is NULL"));
    let (mut i, logs) = running();
    assert_eq!(i.set_integer(Some(&[VR_MODE]), None), Fmi2Status::Error);
    assert!(last_error(&logs).starts_with("fmi2SetInteger: argument value is NULL"));
    assert_eq!(i.state(), MachineState::Error);
}

#[test]
fn unknown_and_wrong_type_value_references() {
    let (mut i, logs) = running();
    assert_eq!(
        i.get_real(Some(&[VR_UNKNOWN]), Some(&mut [0.0])),
        Fmi2Status::Error
    );
    assert!(
        last_error(&logs).contains("unknown value reference 100"),
        "{}",
        last_error(&logs)
    );
    let (mut i, logs) = running();
    assert_eq!(
        i.get_integer(Some(&[VR_Y]), Some(&mut [0])),
        Fmi2Status::Error
    );
    let m = last_error(&logs);
    assert!(
        m.starts_with("fmi2GetInteger:") && m.contains("'y'") && m.contains("Real"),
        "{m}"
    );
    let (mut i, logs) = running();
    assert_eq!(i.set_boolean(Some(&[VR_N]), Some(&[1])), Fmi2Status::Error);
    let m = last_error(&logs);
    assert!(m.contains("'n'") && m.contains("value 1"), "{m}");
}

#[test]
fn non_finite_values_are_rejected_without_change() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (mut i, logs) = fresh();
        to_init(&mut i);
        let st = i.set_real(Some(&[VR_U, VR_GAIN, VR_T]), Some(&[0.7, 5.0, bad]));
        assert_eq!(st, Fmi2Status::Error);
        let m = last_error(&logs);
        assert!(
            m.starts_with("fmi2SetReal:") && m.contains("'T'") && m.contains(&format!("{bad}")),
            "{m}"
        );
        // error state allows getters (debugging): nothing changed
        assert_eq!(get_r(&mut i, VR_U), 0.0);
        assert_eq!(get_r(&mut i, VR_GAIN), 2.0);
        assert_eq!(get_r(&mut i, VR_T), 1.0);
    }
}

#[test]
fn model_rejection_in_multi_set_rolls_back() {
    let (mut i, logs) = running();
    let st = i.set_real(Some(&[VR_GAIN, VR_U]), Some(&[7.0, 2e6]));
    assert_eq!(st, Fmi2Status::Error);
    assert!(last_error(&logs).contains("out of range"));
    assert_eq!(get_r(&mut i, VR_GAIN), 2.0, "gain restored");
    assert_eq!(get_r(&mut i, VR_U), 0.0);
}

#[test]
fn causality_and_variability_rules() {
    // fixed parameter: instantiated and initialization mode only
    let (mut i, _) = fresh();
    assert_eq!(set_r(&mut i, VR_T, 2.0), Fmi2Status::OK);
    to_init(&mut i);
    assert_eq!(set_r(&mut i, VR_T, 3.0), Fmi2Status::OK);
    assert_eq!(i.exit_initialization_mode(), Fmi2Status::OK);
    assert_eq!(
        set_r(&mut i, VR_GAIN, 4.0),
        Fmi2Status::OK,
        "tunable parameter in stepComplete"
    );
    assert_eq!(
        set_r(&mut i, VR_U, 1.5),
        Fmi2Status::OK,
        "input in stepComplete"
    );
    let (mut i, logs) = running();
    assert_eq!(set_r(&mut i, VR_T, 2.0), Fmi2Status::Error);
    let m = last_error(&logs);
    assert!(
        m.starts_with("fmi2SetReal: variable 'T'")
            && m.contains("stepComplete")
            && m.contains("value 2"),
        "{m}"
    );
    // outputs, calculated parameters, locals: never
    for vr in [VR_Y, VR_Z, VR_TC, VR_LOCAL] {
        let (mut i, _) = fresh();
        to_init(&mut i);
        assert_eq!(set_r(&mut i, vr, 1.0), Fmi2Status::Error, "vr {vr}");
    }
    let (mut i, _) = fresh();
    assert_eq!(
        i.set_integer(Some(&[VR_STEPS]), Some(&[1])),
        Fmi2Status::Error
    );
    // input without start: not in instantiated, fine in initialization mode
    let (mut i, _) = fresh();
    assert_eq!(set_r(&mut i, VR_NOSTART, 1.0), Fmi2Status::Error);
    let (mut i, _) = fresh();
    to_init(&mut i);
    assert_eq!(set_r(&mut i, VR_NOSTART, 1.0), Fmi2Status::OK);
    // fixed Integer/Boolean parameters
    let (mut i, _) = running();
    assert_eq!(i.set_boolean(Some(&[VR_EN]), Some(&[0])), Fmi2Status::Error);
}

#[test]
fn boolean_nonzero_is_true() {
    let (mut i, _) = running();
    assert_eq!(i.set_boolean(Some(&[VR_FLAG]), Some(&[5])), Fmi2Status::OK);
    let mut v = [0];
    assert_eq!(
        i.get_boolean(Some(&[VR_FLAG]), Some(&mut v)),
        Fmi2Status::OK
    );
    assert_eq!(v, [1]);
    assert_eq!(i.set_boolean(Some(&[VR_FLAG]), Some(&[0])), Fmi2Status::OK);
    assert_eq!(
        i.get_boolean(Some(&[VR_FLAG]), Some(&mut v)),
        Fmi2Status::OK
    );
    assert_eq!(v, [0]);
}

#[test]
fn strings() {
    let (mut i, _) = running();
    assert_eq!(
        i.no_strings(Func::GetString, Some(&[]), false),
        Fmi2Status::OK
    );
    assert_eq!(
        i.no_strings(Func::SetString, Some(&[]), false),
        Fmi2Status::OK
    );
    assert_eq!(
        i.no_strings(Func::GetString, Some(&[VR_U]), true),
        Fmi2Status::Error
    );
    let (mut i, logs) = running();
    assert_eq!(
        i.no_strings(Func::SetString, Some(&[VR_UNKNOWN]), true),
        Fmi2Status::Error
    );
    assert!(last_error(&logs).starts_with("fmi2SetString: unknown value reference 100"));
}

#[test]
fn do_step_arguments() {
    for (h, what) in [
        (0.0, "0"),
        (-0.1, "-0.1"),
        (f64::NAN, "NaN"),
        (f64::INFINITY, "inf"),
    ] {
        let (mut i, logs) = running();
        assert_eq!(i.do_step(0.0, h, false), Fmi2Status::Error, "h = {h}");
        assert_eq!(i.state(), MachineState::Error);
        let m = last_error(&logs);
        assert!(
            m.starts_with("fmi2DoStep: communicationStepSize") && m.contains(what),
            "{m}"
        );
    }
    let (mut i, logs) = running();
    assert_eq!(i.do_step(0.5, 0.1, false), Fmi2Status::Error);
    assert!(last_error(&logs).contains("currentCommunicationPoint 0.5"));
    let (mut i, _) = running();
    assert_eq!(i.do_step(f64::NAN, 0.1, false), Fmi2Status::Error);
}

#[test]
fn communication_point_tolerance() {
    let (mut i, _) = running();
    for k in 0..10 {
        assert_eq!(
            i.do_step(k as f64 * 0.1, 0.1, false),
            Fmi2Status::OK,
            "step {k}"
        );
    }
    assert_eq!(i.do_step(1.0 + 0.9e-9, 0.1, false), Fmi2Status::OK);
    assert_eq!(i.do_step(1.1, 0.1, false), Fmi2Status::OK);
    assert_eq!(i.do_step(1.2 + 2e-9, 0.1, false), Fmi2Status::Error);
    // relative tolerance at large times
    let (mut i, _) = fresh();
    assert_eq!(i.setup_experiment(None, 1e6, None), Fmi2Status::OK);
    assert_eq!(i.enter_initialization_mode(), Fmi2Status::OK);
    assert_eq!(i.exit_initialization_mode(), Fmi2Status::OK);
    assert_eq!(i.do_step(1e6 + 5e-4, 1.0, false), Fmi2Status::OK);
    assert_eq!(i.do_step(1e6 + 1.0 + 5e-3, 1.0, false), Fmi2Status::Error);
}

#[test]
fn first_step_starts_at_start_time_and_stop_time_is_enforced() {
    let (mut i, logs) = fresh();
    assert_eq!(
        i.setup_experiment(Some(1e-6), 2.0, Some(2.5)),
        Fmi2Status::OK
    );
    assert_eq!(i.enter_initialization_mode(), Fmi2Status::OK);
    assert_eq!(i.exit_initialization_mode(), Fmi2Status::OK);
    assert_eq!(i.do_step(0.0, 0.1, false), Fmi2Status::Error);
    let (mut i, _) = fresh();
    assert_eq!(i.setup_experiment(None, 2.0, Some(2.5)), Fmi2Status::OK);
    to_step_complete_after_setup(&mut i);
    assert_eq!(i.do_step(2.0, 0.25, false), Fmi2Status::OK);
    assert_eq!(i.do_step(2.25, 0.25, false), Fmi2Status::OK);
    assert_eq!(i.do_step(2.5, 0.25, false), Fmi2Status::Error);
    assert!(errors(&logs).iter().all(|m| m.starts_with("fmi2")));
    let (mut i, _) = fresh();
    assert_eq!(i.setup_experiment(Some(-1.0), 0.0, None), Fmi2Status::Error);
}

fn to_step_complete_after_setup(i: &mut Instance) {
    assert_eq!(i.enter_initialization_mode(), Fmi2Status::OK);
    assert_eq!(i.exit_initialization_mode(), Fmi2Status::OK);
}

#[test]
fn stepping_computes_the_model() {
    let (mut i, _) = running();
    assert_eq!(set_r(&mut i, VR_U, 1.0), Fmi2Status::OK);
    for _ in 0..10 {
        assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
    }
    let y = get_r(&mut i, VR_Y);
    assert!((y - (1.0 - (-1.0f64).exp())).abs() < 1e-12, "y = {y}");
    assert_eq!(get_r(&mut i, VR_Z), 2.0);
    assert_eq!(i.step_count(), 10);
    let mut n = [0];
    assert_eq!(
        i.get_integer(Some(&[VR_STEPS]), Some(&mut n)),
        Fmi2Status::OK
    );
    assert_eq!(n, [10]);
}

// ----- instantiate ---------------------------------------------------------------

#[test]
fn instantiate_checks_type_and_guid() {
    let logs = new_logs();
    assert!(Instance::instantiate(entries(), "x", 1, "{nope}", Some(sink(&logs)), false).is_none());
    assert!(last_error(&logs).starts_with("fmi2Instantiate: fmuGUID \"{nope}\""));
    assert!(
        Instance::instantiate(entries(), "x", 0, "{test-guid-a}", Some(sink(&logs)), false)
            .is_none()
    );
    assert!(last_error(&logs).contains("fmi2ModelExchange"));
    assert!(
        Instance::instantiate(entries(), "x", 7, "{test-guid-a}", Some(sink(&logs)), false)
            .is_none()
    );
    assert!(Instance::instantiate(entries(), "x", 1, "{test-guid-a}", None, false).is_some());
    let b = Instance::instantiate(entries(), "x", 1, "{test-guid-b}", None, false).unwrap();
    assert_eq!(b.description().guid, "{test-guid-b}");
}

// ----- FMU state -------------------------------------------------------------------

#[test]
fn fmu_state_rollback_is_bit_identical() {
    let (mut i, _) = running();
    assert_eq!(set_r(&mut i, VR_U, 1.0), Fmi2Status::OK);
    for _ in 0..5 {
        assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
    }
    let (s, st) = new_state(&mut i);
    assert_eq!(s, Fmi2Status::OK);
    let st = st.unwrap();
    let run = |i: &mut Instance| {
        let mut out = Vec::new();
        for k in 0..5 {
            assert_eq!(set_r(i, VR_U, 1.0 + k as f64 * 0.3), Fmi2Status::OK);
            assert_eq!(step(i, 0.1), Fmi2Status::OK);
            out.push(outputs(i));
        }
        out
    };
    let first = run(&mut i);
    assert_eq!(i.set_fmu_state(&st), Fmi2Status::OK);
    assert!((i.time() - 0.5).abs() < 1e-12);
    let second = run(&mut i);
    assert_eq!(first, second);
    assert_eq!(i.step_count(), 10);
    // the state stays valid and can be reused for GetFMUstate
    let mut st = st;
    assert_eq!(i.get_fmu_state(StateSlot::Reuse(&mut st)), Fmi2Status::OK);
    assert_eq!(st.machine_state(), MachineState::StepComplete);
    drop(st);
    assert_eq!(i.free_fmu_state(), Fmi2Status::OK);
}

#[test]
fn set_fmu_state_leaves_error_state() {
    let (mut i, _) = running();
    let st = new_state(&mut i).1.unwrap();
    assert_eq!(i.do_step(0.0, -1.0, false), Fmi2Status::Error);
    assert_eq!(i.state(), MachineState::Error);
    assert_eq!(step(&mut i, 0.1), Fmi2Status::Error);
    assert_eq!(i.set_fmu_state(&st), Fmi2Status::OK);
    assert_eq!(i.state(), MachineState::StepComplete);
    assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
}

#[test]
fn fmu_state_of_other_fmu_is_rejected() {
    let (mut a, logs) = running();
    let (mut b, _) = make("{test-guid-b}", false);
    to_step_complete(&mut b);
    let sb = new_state(&mut b).1.unwrap();
    assert_eq!(a.set_fmu_state(&sb), Fmi2Status::Error);
    assert!(last_error(&logs).contains("{test-guid-b}"));
}

#[test]
fn serialize_round_trip() {
    let (mut i, _) = running();
    assert_eq!(set_r(&mut i, VR_U, 0.8), Fmi2Status::OK);
    for _ in 0..3 {
        assert_eq!(step(&mut i, 0.2), Fmi2Status::OK);
    }
    let st = new_state(&mut i).1.unwrap();
    let mut size = 0;
    assert_eq!(
        i.serialized_fmu_state_size(&st, Some(&mut size)),
        Fmi2Status::OK
    );
    let mut buf = vec![0u8; size];
    assert_eq!(i.serialize_fmu_state(&st, Some(&mut buf)), Fmi2Status::OK);
    assert_eq!(&buf[..8], b"RSFMI2ST");
    // a second instance restores from the bytes
    let (mut j, _) = fresh();
    let (s, st2) = new_state_from(&mut j, Some(&buf));
    assert_eq!(s, Fmi2Status::OK);
    let st2 = st2.unwrap();
    assert_eq!(st2.bytes(), &buf[..]);
    assert_eq!(j.set_fmu_state(&st2), Fmi2Status::OK);
    assert_eq!(j.state(), MachineState::StepComplete);
    assert_eq!(outputs(&mut i), outputs(&mut j));
    assert_eq!(step(&mut i, 0.2), Fmi2Status::OK);
    assert_eq!(step(&mut j, 0.2), Fmi2Status::OK);
    assert_eq!(outputs(&mut i), outputs(&mut j));
    assert_eq!(i.step_count(), j.step_count());
    // a buffer that is too small
    assert_eq!(
        i.serialize_fmu_state(&st, Some(&mut buf[..size - 1])),
        Fmi2Status::Error
    );
}

#[test]
fn bad_serialized_states_are_rejected_without_change() {
    let (mut a, _) = running();
    assert_eq!(step(&mut a, 0.1), Fmi2Status::OK);
    let good = new_state(&mut a).1.unwrap().bytes().to_vec();
    let (mut b, _) = make("{test-guid-b}", false);
    to_step_complete(&mut b);
    let other = new_state(&mut b).1.unwrap().bytes().to_vec();

    let mut corrupted = good.clone();
    let mid = corrupted.len() / 2;
    corrupted[mid] ^= 0x10;
    let mut long = good.clone();
    long.push(0);
    let mut bad_version = good.clone();
    bad_version[8] = 9;
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("truncated", good[..good.len() - 3].to_vec(), "announces"),
        ("header only", good[..10].to_vec(), "truncated"),
        ("empty", Vec::new(), "truncated"),
        ("overlong", long, "announces"),
        ("corrupted", corrupted, "checksum"),
        ("other GUID", other, "{test-guid-b}"),
        (
            "bad magic",
            b"XXXXXXXX".iter().chain(&good[8..]).copied().collect(),
            "magic",
        ),
        ("bad version", bad_version, "version"),
    ];
    for (what, bytes, needle) in cases {
        let (mut i, logs) = running();
        assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
        let mut target = new_state(&mut i).1.unwrap();
        let before_target = target.bytes().to_vec();
        let before_out = outputs(&mut i);
        let s = i.deserialize_fmu_state(Some(&bytes), StateSlot::Reuse(&mut target));
        assert_eq!(s, Fmi2Status::Error, "{what}");
        let m = last_error(&logs);
        assert!(
            m.starts_with("fmi2DeSerializeFMUstate:") && m.contains(needle),
            "{what}: {m}"
        );
        assert_eq!(
            target.bytes(),
            &before_target[..],
            "{what}: target unchanged"
        );
        assert_eq!(outputs(&mut i), before_out, "{what}: instance unchanged");
        // the untouched target still restores
        assert_eq!(i.set_fmu_state(&target), Fmi2Status::OK);
        assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
    }
    let (mut i, _) = running();
    assert_eq!(new_state_from(&mut i, None).0, Fmi2Status::Error);
}

#[test]
fn reset_is_like_fresh() {
    let (mut fresh_inst, _) = fresh();
    let fresh_bytes = new_state(&mut fresh_inst).1.unwrap().bytes().to_vec();
    let (mut i, _) = fresh();
    assert_eq!(set_r(&mut i, VR_T, 3.0), Fmi2Status::OK);
    to_step_complete(&mut i);
    assert_eq!(set_r(&mut i, VR_U, 1.0), Fmi2Status::OK);
    assert_eq!(step(&mut i, 0.3), Fmi2Status::OK);
    assert_eq!(i.reset(), Fmi2Status::OK);
    let reset_bytes = new_state(&mut i).1.unwrap().bytes().to_vec();
    assert_eq!(reset_bytes, fresh_bytes);
    // and it runs from the start again
    to_step_complete(&mut i);
    assert_eq!(i.do_step(0.0, 0.1, false), Fmi2Status::OK);
    // reset from the error state
    assert_eq!(i.do_step(7.0, 0.1, false), Fmi2Status::Error);
    assert_eq!(i.reset(), Fmi2Status::OK);
    assert_eq!(i.state(), MachineState::Instantiated);
}

// ----- logging -------------------------------------------------------------------------

#[test]
fn log_categories_are_listed() {
    let cats = log_categories();
    let names: Vec<&str> = cats.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "logStatusError",
            "logStatusWarning",
            "logEvents",
            "logCalls",
            "logIntegrator"
        ]
    );
    assert!(cats.iter().all(|c| !c.description.is_empty()));
}

#[test]
fn errors_are_logged_even_when_logging_is_off() {
    let (mut i, logs) = running();
    assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
    assert!(
        logs.lock().unwrap().is_empty(),
        "nothing but errors with logging off"
    );
    assert_eq!(i.exit_initialization_mode(), Fmi2Status::Error);
    let l = logs.lock().unwrap();
    assert_eq!(l.len(), 1);
    assert_eq!(l[0].0, Fmi2Status::Error);
    assert_eq!(l[0].1, LogCategory::StatusError);
    assert_eq!(
        l[0].2,
        format!("fmi2ExitInitializationMode: not allowed in state stepComplete, only in initializationMode (FMI 2.0 section 4.2.4); {ERROR_STATE_NEXT}")
    );
}

#[test]
fn debug_logging_categories() {
    let (mut i, logs) = make("{test-guid-a}", true);
    to_step_complete(&mut i);
    assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
    {
        let l = logs.lock().unwrap();
        assert!(l.iter().any(|e| e.1 == LogCategory::Calls
            && e.2.starts_with("fmi2DoStep: currentCommunicationPoint=0")));
        assert!(l
            .iter()
            .any(|e| e.1 == LogCategory::Events && e.2 == "fmi2DoStep: step done"));
        assert!(l.iter().any(
            |e| e.1 == LogCategory::Events && e.2 == "fmi2ExitInitializationMode: initialized"
        ));
        assert!(l.iter().all(|e| e.2.starts_with("fmi2")));
    }
    // only events
    assert_eq!(
        i.set_debug_logging(true, Some(&["logEvents"])),
        Fmi2Status::OK
    );
    logs.lock().unwrap().clear();
    assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
    {
        let l = logs.lock().unwrap();
        assert_eq!(l.len(), 1, "{l:?}");
        assert_eq!(l[0].1, LogCategory::Events);
    }
    // only the integrator's lines, and all of them again with None
    assert_eq!(
        i.set_debug_logging(true, Some(&["logIntegrator"])),
        Fmi2Status::OK
    );
    logs.lock().unwrap().clear();
    assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
    {
        let l = logs.lock().unwrap();
        assert_eq!(l.len(), 1, "{l:?}");
        assert_eq!(l[0].1, LogCategory::Integrator);
        assert!(
            l[0].2.starts_with("fmi2DoStep: ") && l[0].2.ends_with(" substeps"),
            "{l:?}"
        );
    }
    assert_eq!(i.set_debug_logging(true, None), Fmi2Status::OK);
    logs.lock().unwrap().clear();
    assert_eq!(step(&mut i, 0.1), Fmi2Status::OK);
    {
        let l = logs.lock().unwrap();
        for c in [
            LogCategory::Events,
            LogCategory::Calls,
            LogCategory::Integrator,
        ] {
            assert!(l.iter().any(|e| e.1 == c), "{c:?} missing: {l:?}");
        }
    }
    assert_eq!(
        i.set_debug_logging(true, Some(&["logEvents"])),
        Fmi2Status::OK
    );
    // warnings: status Warning whether or not it is logged
    assert_eq!(i.set_integer(Some(&[VR_MODE]), Some(&[4])), Fmi2Status::OK);
    logs.lock().unwrap().clear();
    assert_eq!(step(&mut i, 0.1), Fmi2Status::Warning);
    assert!(!logs
        .lock()
        .unwrap()
        .iter()
        .any(|e| e.1 == LogCategory::StatusWarning));
    assert_eq!(
        i.set_debug_logging(true, Some(&["logStatusWarning"])),
        Fmi2Status::OK
    );
    assert_eq!(step(&mut i, 0.1), Fmi2Status::Warning);
    assert!(logs
        .lock()
        .unwrap()
        .iter()
        .any(|e| e.0 == Fmi2Status::Warning && e.2 == "fmi2DoStep: forced warning"));
    // logging off: nothing
    assert_eq!(i.set_debug_logging(false, None), Fmi2Status::OK);
    logs.lock().unwrap().clear();
    assert_eq!(step(&mut i, 0.1), Fmi2Status::Warning);
    assert!(logs.lock().unwrap().is_empty());
    // unknown category: error, settings unchanged
    assert_eq!(
        i.set_debug_logging(true, Some(&["logEvents", "logNothing"])),
        Fmi2Status::Error
    );
    assert!(last_error(&logs).contains("\"logNothing\""));
    assert_eq!(i.state(), MachineState::Error);
}

#[test]
fn discard_is_logged_under_warning_category() {
    let (mut i, logs) = make("{test-guid-a}", true);
    to_step_complete(&mut i);
    assert_eq!(i.set_integer(Some(&[VR_MODE]), Some(&[2])), Fmi2Status::OK);
    assert_eq!(step(&mut i, 0.1), Fmi2Status::Discard);
    assert!(logs
        .lock()
        .unwrap()
        .iter()
        .any(|e| e.0 == Fmi2Status::Discard
            && e.2.starts_with("fmi2DoStep: the step from t = 0 over h = 0.1 was discarded: ")
            && e.2.contains("forced discard")
            && e.2.ends_with("the instance is now in the stepFailed state (its values can be read); go on with fmi2SetFMUstate (a state saved earlier), fmi2Reset, fmi2Terminate, or fmi2FreeInstance")));
}

#[test]
fn two_instances_are_independent() {
    let (mut a, la) = running();
    let (mut b, lb) = running();
    assert_eq!(set_r(&mut a, VR_U, 1.0), Fmi2Status::OK);
    assert_eq!(set_r(&mut b, VR_U, -1.0), Fmi2Status::OK);
    assert_eq!(step(&mut a, 0.5), Fmi2Status::OK);
    assert_eq!(step(&mut b, 0.5), Fmi2Status::OK);
    assert_eq!(step(&mut b, 0.5), Fmi2Status::OK);
    let ya = get_r(&mut a, VR_Y);
    let yb = get_r(&mut b, VR_Y);
    assert!(ya > 0.0 && yb < 0.0);
    assert_eq!(a.time(), 0.5);
    assert_eq!(b.time(), 1.0);
    assert_eq!(a.do_step(3.0, 0.1, false), Fmi2Status::Error);
    assert_eq!(a.state(), MachineState::Error);
    assert_eq!(b.state(), MachineState::StepComplete);
    assert!(!errors(&la).is_empty());
    assert!(errors(&lb).is_empty());
    assert_eq!(step(&mut b, 0.5), Fmi2Status::OK);
}

#[test]
fn unsupported_status_requests_are_errors() {
    let (mut i, _) = running();
    assert_eq!(
        i.get_status(Func::GetStatus, 9, StatusValue::Status),
        Fmi2Status::Error
    );
    let (mut i, _) = running();
    assert_eq!(
        i.get_status(Func::GetRealStatus, 2, StatusValue::Null),
        Fmi2Status::Error
    );
}

// ----- through the C ABI ----------------------------------------------------------------

mod c_abi {
    use super::*;
    use crate::abi::*;
    use crate::types::*;
    use std::ffi::CStr;
    use std::ptr;

    /// The exported symbols as a shared library of no FMU would have them.
    mod exported {
        fn no_fmus() -> &'static [crate::FmuEntry] {
            &[]
        }
        crate::export_fmi2!(no_fmus);
    }

    fn callbacks() -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        }
    }

    unsafe fn inst(guid: &CStr, logs: &Logs) -> fmi2Component {
        let f = callbacks();
        instantiate_with(
            entries(),
            c"c".as_ptr(),
            1,
            guid.as_ptr(),
            ptr::null(),
            &f,
            0,
            0,
            Some(sink(logs)),
        )
    }

    unsafe fn running_c(logs: &Logs) -> fmi2Component {
        let c = inst(c"{test-guid-a}", logs);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::OK);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::OK);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::OK);
        c
    }

    #[test]
    fn unsupported_functions_say_so() {
        let (vr, order, known, seed) = ([VR_Y], [1], [VR_U], [1.0]);
        let expected = [
            "fmi2GetDirectionalDerivative: not supported (providesDirectionalDerivative is false)",
            "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs is false)",
            "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder is 0)",
        ];
        for (k, message) in expected.into_iter().enumerate() {
            let logs = new_logs();
            let mut out = [0.0];
            // SAFETY: the layer's C functions called as an importer calls them: an
            // instance they created, arrays of one element.
            let status = unsafe {
                let c = running_c(&logs);
                let status = match k {
                    0 => fmi2GetDirectionalDerivative(
                        c,
                        vr.as_ptr(),
                        1,
                        known.as_ptr(),
                        1,
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    ),
                    1 => fmi2SetRealInputDerivatives(
                        c,
                        known.as_ptr(),
                        1,
                        order.as_ptr(),
                        seed.as_ptr(),
                    ),
                    _ => fmi2GetRealOutputDerivatives(
                        c,
                        vr.as_ptr(),
                        1,
                        order.as_ptr(),
                        out.as_mut_ptr(),
                    ),
                };
                fmi2FreeInstance(c);
                status
            };
            assert_eq!(status, Fmi2Status::Error);
            assert!(
                last_error(&logs).starts_with(message),
                "{}",
                last_error(&logs)
            );
        }
    }

    #[test]
    fn platform_and_version() {
        // SAFETY: the layer's C functions called as an importer calls them: instances
        // they created, arrays valid for the lengths passed, NULL where tested.
        unsafe {
            assert_eq!(
                CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
                "default"
            );
            assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
        }
    }

    #[test]
    fn instantiate_failures_return_null() {
        // SAFETY: the layer's C functions called as an importer calls them: instances
        // they created, arrays valid for the lengths passed, NULL where tested.
        unsafe {
            let f = callbacks();
            // real export: its registry does not know the test GUID
            let c = exported::fmi2Instantiate(
                c"x".as_ptr(),
                1,
                c"{test-guid-a}".as_ptr(),
                ptr::null(),
                &f,
                0,
                0,
            );
            assert!(c.is_null());
            let logs = new_logs();
            let c = instantiate_with(
                entries(),
                c"x".as_ptr(),
                0,
                c"{test-guid-a}".as_ptr(),
                ptr::null(),
                &f,
                0,
                0,
                Some(sink(&logs)),
            );
            assert!(c.is_null());
            assert!(last_error(&logs).contains("fmi2ModelExchange"));
            let c = instantiate_with(
                entries(),
                c"x".as_ptr(),
                1,
                c"{wrong}".as_ptr(),
                ptr::null(),
                &f,
                0,
                0,
                Some(sink(&logs)),
            );
            assert!(c.is_null());
            assert!(last_error(&logs).contains("{wrong}"));
            let c = instantiate_with(
                entries(),
                ptr::null(),
                1,
                c"{test-guid-a}".as_ptr(),
                ptr::null(),
                &f,
                0,
                0,
                Some(sink(&logs)),
            );
            assert!(c.is_null());
            assert_eq!(
                last_error(&logs),
                format!("fmi2Instantiate: argument instanceName is NULL; {NOT_INSTANTIATED}")
            );
            let c = instantiate_with(
                entries(),
                c"x".as_ptr(),
                1,
                c"{test-guid-a}".as_ptr(),
                ptr::null(),
                ptr::null(),
                0,
                0,
                None,
            );
            assert!(c.is_null());
            let c = exported::fmi2Instantiate(
                c"x".as_ptr(),
                1,
                ptr::null(),
                ptr::null(),
                ptr::null(),
                0,
                0,
            );
            assert!(c.is_null());
        }
    }

    #[test]
    fn null_component_and_garbage_pointers() {
        // SAFETY: the layer's C functions called as an importer calls them: instances
        // they created, arrays valid for the lengths passed, NULL where tested.
        unsafe {
            let n: fmi2Component = ptr::null_mut();
            assert_eq!(fmi2DoStep(n, 0.0, 0.1, 0), Fmi2Status::Error);
            assert_eq!(
                fmi2GetReal(n, ptr::null(), 0, ptr::null_mut()),
                Fmi2Status::Error
            );
            assert_eq!(fmi2Reset(n), Fmi2Status::Error);
            fmi2FreeInstance(n);
            let mut garbage = [0u64; 8];
            let g = garbage.as_mut_ptr() as fmi2Component;
            assert_eq!(fmi2Terminate(g), Fmi2Status::Error);
            fmi2FreeInstance(g);
        }
    }

    #[test]
    fn get_set_and_null_arrays() {
        // SAFETY: the layer's C functions called as an importer calls them: instances
        // they created, arrays valid for the lengths passed, NULL where tested.
        unsafe {
            let logs = new_logs();
            let c = running_c(&logs);
            let vr = [VR_U, VR_GAIN];
            let val = [0.5, 3.0];
            assert_eq!(fmi2SetReal(c, vr.as_ptr(), 2, val.as_ptr()), Fmi2Status::OK);
            let mut out = [0.0; 2];
            assert_eq!(
                fmi2GetReal(c, [VR_Z, VR_U].as_ptr(), 2, out.as_mut_ptr()),
                Fmi2Status::OK
            );
            assert_eq!(out, [1.5, 0.5]);
            assert_eq!(
                fmi2GetReal(c, ptr::null(), 0, ptr::null_mut()),
                Fmi2Status::OK
            );
            assert_eq!(
                fmi2SetBoolean(c, ptr::null(), 0, ptr::null()),
                Fmi2Status::OK
            );
            assert_eq!(
                fmi2GetString(c, ptr::null(), 0, ptr::null_mut()),
                Fmi2Status::OK
            );
            let mut b = [7];
            assert_eq!(
                fmi2GetBoolean(c, [VR_EN].as_ptr(), 1, b.as_mut_ptr()),
                Fmi2Status::OK
            );
            assert_eq!(b, [1]);
            let mut k = [0];
            assert_eq!(
                fmi2GetInteger(c, [VR_N].as_ptr(), 1, k.as_mut_ptr()),
                Fmi2Status::OK
            );
            assert_eq!(k, [3]);
            assert_eq!(
                fmi2GetReal(c, [VR_U].as_ptr(), 1, ptr::null_mut()),
                Fmi2Status::Error
            );
            assert_eq!(
                last_error(&logs),
                format!("fmi2GetReal: argument value is NULL; {ERROR_STATE_NEXT}")
            );
            assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), Fmi2Status::Error, "error state");
            assert_eq!(fmi2Reset(c), Fmi2Status::OK);
            assert_eq!(
                fmi2SetReal(c, ptr::null(), 1, val.as_ptr()),
                Fmi2Status::Error
            );
            assert!(last_error(&logs).starts_with("fmi2SetReal: argument vr is NULL"));
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn debug_logging_through_c() {
        // SAFETY: the layer's C functions called as an importer calls them: instances
        // they created, arrays valid for the lengths passed, NULL where tested.
        unsafe {
            let logs = new_logs();
            let c = running_c(&logs);
            let cats = [c"logEvents".as_ptr(), c"logCalls".as_ptr()];
            assert_eq!(fmi2SetDebugLogging(c, 1, 2, cats.as_ptr()), Fmi2Status::OK);
            assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), Fmi2Status::OK);
            assert!(logs
                .lock()
                .unwrap()
                .iter()
                .any(|e| e.2.contains("noSetFMUStatePriorToCurrentPoint=true")));
            assert_eq!(fmi2SetDebugLogging(c, 1, 0, ptr::null()), Fmi2Status::OK);
            assert_eq!(fmi2SetDebugLogging(c, 1, 1, ptr::null()), Fmi2Status::Error);
            assert_eq!(fmi2Reset(c), Fmi2Status::OK);
            let bad = [c"logEvents".as_ptr(), ptr::null()];
            assert_eq!(
                fmi2SetDebugLogging(c, 1, 2, bad.as_ptr()),
                Fmi2Status::Error
            );
            assert_eq!(
                last_error(&logs),
                format!("fmi2SetDebugLogging: categories[1] is NULL; {ERROR_STATE_NEXT}")
            );
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn panic_is_contained_to_its_instance() {
        // SAFETY: the layer's C functions called as an importer calls them: instances
        // they created, arrays valid for the lengths passed, NULL where tested.
        unsafe {
            let la = new_logs();
            let lb = new_logs();
            let a = running_c(&la);
            let b = running_c(&lb);
            assert_eq!(
                fmi2SetInteger(a, [VR_MODE].as_ptr(), 1, [3].as_ptr()),
                Fmi2Status::OK
            );
            assert_eq!(fmi2DoStep(a, 0.0, 0.1, 0), Fmi2Status::Error);
            let m = last_error(&la);
            assert!(
                m.starts_with("fmi2DoStep: panic in model code: forced panic in do_step"),
                "{m}"
            );
            assert_eq!(
                fmi2DoStep(a, 0.0, 0.1, 0),
                Fmi2Status::Error,
                "a is in the error state"
            );
            // a panicking getter
            let mut v = [0.0];
            assert_eq!(
                fmi2SetInteger(b, [VR_MODE].as_ptr(), 1, [5].as_ptr()),
                Fmi2Status::OK
            );
            assert_eq!(
                fmi2GetReal(b, [VR_Z].as_ptr(), 1, v.as_mut_ptr()),
                Fmi2Status::Error
            );
            assert!(last_error(&lb).starts_with("fmi2GetReal: panic in model code"));
            assert_eq!(fmi2Reset(b), Fmi2Status::OK);
            let c = running_c(&lb);
            assert_eq!(
                fmi2DoStep(c, 0.0, 0.1, 0),
                Fmi2Status::OK,
                "other instance keeps working"
            );
            assert_eq!(fmi2Reset(a), Fmi2Status::OK);
            fmi2FreeInstance(a);
            fmi2FreeInstance(b);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn fmu_states_through_c() {
        // SAFETY: the layer's C functions called as an importer calls them: instances
        // they created, arrays valid for the lengths passed, NULL where tested.
        unsafe {
            let logs = new_logs();
            let c = running_c(&logs);
            assert_eq!(
                fmi2SetReal(c, [VR_U].as_ptr(), 1, [1.0].as_ptr()),
                Fmi2Status::OK
            );
            let mut s1: fmi2FMUstate = ptr::null_mut();
            let mut s2: fmi2FMUstate = ptr::null_mut();
            let mut s3: fmi2FMUstate = ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut s1), Fmi2Status::OK);
            assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), Fmi2Status::OK);
            assert_eq!(fmi2GetFMUstate(c, &mut s2), Fmi2Status::OK);
            assert_eq!(fmi2DoStep(c, 0.1, 0.1, 0), Fmi2Status::OK);
            assert_eq!(fmi2GetFMUstate(c, &mut s3), Fmi2Status::OK);
            assert!(!s1.is_null() && !s2.is_null() && !s3.is_null());
            let mut y3 = [0.0];
            assert_eq!(
                fmi2GetReal(c, [VR_Y].as_ptr(), 1, y3.as_mut_ptr()),
                Fmi2Status::OK
            );

            // serialize s2, deserialize into a new state, restore it
            let mut size = 0usize;
            assert_eq!(fmi2SerializedFMUstateSize(c, s2, &mut size), Fmi2Status::OK);
            let mut buf = vec![0 as fmi2Byte; size];
            assert_eq!(
                fmi2SerializeFMUstate(c, s2, buf.as_mut_ptr(), size),
                Fmi2Status::OK
            );
            let mut s4: fmi2FMUstate = ptr::null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s4),
                Fmi2Status::OK
            );
            assert_eq!(fmi2SetFMUstate(c, s4), Fmi2Status::OK);
            assert_eq!(fmi2DoStep(c, 0.1, 0.1, 0), Fmi2Status::OK);
            let mut y = [0.0];
            assert_eq!(
                fmi2GetReal(c, [VR_Y].as_ptr(), 1, y.as_mut_ptr()),
                Fmi2Status::OK
            );
            assert_eq!(y[0].to_bits(), y3[0].to_bits());
            // deserialize over an existing state
            assert_eq!(
                fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s1),
                Fmi2Status::OK
            );

            // free in any order; pointer set to NULL; NULL is a no-op
            for s in [&mut s3, &mut s1, &mut s4, &mut s2] {
                assert_eq!(fmi2FreeFMUstate(c, s), Fmi2Status::OK);
                assert!(s.is_null());
                assert_eq!(fmi2FreeFMUstate(c, s), Fmi2Status::OK);
            }
            // garbage state pointers
            let mut garbage = [0u64; 16];
            let g = garbage.as_mut_ptr() as fmi2FMUstate;
            assert_eq!(fmi2SetFMUstate(c, g), Fmi2Status::Error);
            assert!(last_error(&logs).contains("not an FMU state"));
            assert_eq!(fmi2SetFMUstate(c, ptr::null_mut()), Fmi2Status::Error);
            // a component pointer is no FMU state
            assert_eq!(fmi2SetFMUstate(c, c), Fmi2Status::Error);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn status_functions_through_c() {
        // SAFETY: the layer's C functions called as an importer calls them: instances
        // they created, arrays valid for the lengths passed, NULL where tested.
        unsafe {
            let logs = new_logs();
            let c = running_c(&logs);
            assert_eq!(fmi2DoStep(c, 0.0, 0.5, 0), Fmi2Status::OK);
            let mut t = 0.0;
            assert_eq!(fmi2GetRealStatus(c, 2, &mut t), Fmi2Status::OK);
            assert_eq!(t, 0.5);
            let mut b = 1;
            assert_eq!(fmi2GetBooleanStatus(c, 3, &mut b), Fmi2Status::OK);
            assert_eq!(b, 0);
            let mut s = Fmi2Status::OK;
            assert_eq!(fmi2GetStatus(c, 0, &mut s), Fmi2Status::Discard);
            let mut i = 0;
            assert_eq!(fmi2GetIntegerStatus(c, 0, &mut i), Fmi2Status::Discard);
            let mut st: fmi2String = ptr::null();
            assert_eq!(fmi2GetStringStatus(c, 1, &mut st), Fmi2Status::Discard);
            assert_eq!(fmi2CancelStep(c), Fmi2Status::Error);
            assert_eq!(fmi2Reset(c), Fmi2Status::OK);
            assert_eq!(
                fmi2GetDirectionalDerivative(
                    c,
                    ptr::null(),
                    0,
                    ptr::null(),
                    0,
                    ptr::null(),
                    ptr::null_mut()
                ),
                Fmi2Status::Error
            );
            assert_eq!(fmi2Reset(c), Fmi2Status::OK);
            assert_eq!(
                fmi2SetRealInputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null()),
                Fmi2Status::Error
            );
            assert_eq!(fmi2Reset(c), Fmi2Status::OK);
            assert_eq!(fmi2SetupExperiment(c, 1, 1e-4, 0.0, 1, 1.0), Fmi2Status::OK);
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::OK);
            assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::OK);
            assert_eq!(
                fmi2GetRealOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut()),
                Fmi2Status::Error
            );
            assert_eq!(
                fmi2Terminate(c),
                Fmi2Status::Error,
                "error state after the unsupported call"
            );
            fmi2FreeInstance(c);
        }
    }
}

/// Rough per-call overhead of the layer (run with `--ignored --nocapture`).
#[test]
#[ignore]
fn overhead() {
    use std::time::Instant;
    let (mut i, _) = running();
    let n = 1_000_000;
    let t0 = Instant::now();
    let mut v = [0.0];
    for _ in 0..n {
        let _ = i.get_real(Some(&[VR_Y]), Some(&mut v));
    }
    let get = t0.elapsed().as_nanos() as f64 / n as f64;
    let t0 = Instant::now();
    for _ in 0..n {
        let _ = step(&mut i, 1e-3);
    }
    let st = t0.elapsed().as_nanos() as f64 / n as f64;
    let mut m = FirstOrder::new(desc_a());
    struct NoLog;
    impl ModelLog for NoLog {
        fn warning(&mut self, _: &str) {}
        fn event(&mut self, _: &str) {}
        fn integrator(&mut self, _: std::fmt::Arguments<'_>) {}
    }
    let t0 = Instant::now();
    for _ in 0..n {
        let _ = m.do_step(0.0, 1e-3, &mut NoLog);
    }
    let bare = t0.elapsed().as_nanos() as f64 / n as f64;
    println!("fmi2GetReal {get:.1} ns, fmi2DoStep {st:.1} ns, bare do_step {bare:.1} ns");
    let _: c_int = 0;
}

#[test]
fn capabilities_match_the_layer() {
    let cs = super::co_simulation_capabilities("Test");
    assert_eq!(cs.model_identifier, "Test");
    assert!(cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
    assert!(
        cs.can_handle_variable_communication_step_size
            && cs.can_not_use_memory_management_functions
    );
    assert!(
        !cs.provides_directional_derivative
            && !cs.can_interpolate_inputs
            && !cs.can_run_asynchronuously
    );
    assert_eq!(cs.max_output_derivative_order, 0);
}

// ----- FMI 3.0 ---------------------------------------------------------------------------

mod fmi3;
