//! FMU states (FMI 2.0 standard section 2.1.8): a saved copy of an instance
//! (model deep copy + the layer's own state) and its byte serialization.
//!
//! Serialized format, all integers little-endian:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `b"RSFMI2ST"` |
//! | 4 | format version `u32` (= [`FORMAT_VERSION`]) |
//! | 4 + n | GUID length `u32`, then the GUID's n UTF-8 bytes |
//! | 8 | payload length `u64` (everything up to the checksum) |
//! | 4 | layer field length `u32` (= [`LAYER_LEN`]) |
//! | 1 | machine state (`MachineState as u8`) |
//! | 1 | flags: bit 0 setupExperiment done, bit 1 tolerance defined, bit 2 stop time defined, bit 3 next event time defined, bit 4 taken on a Model Exchange instance |
//! | 8 each | `f64` start time, time, last successful time, stop time, tolerance, next event time |
//! | 8 | `u64` step count |
//! | rest | the model's [`FmuModel::serialize`] bytes |
//! | 8 | FNV-1a 64 checksum `u64` of every byte before it |

use std::sync::OnceLock;

use model_description::ModelDescription;

use super::fields::Cursor;
use super::model::FmuModel;
use super::state::{Interface, MachineState};

/// First bytes of every serialized FMU state.
pub const SERIAL_MAGIC: [u8; 8] = *b"RSFMI2ST";
/// Version of the serialized format.
pub const FORMAT_VERSION: u32 = 2;
/// Length of the layer fields in the payload (after their own length field).
pub const LAYER_LEN: u32 = 1 + 1 + 6 * 8 + 8;
/// Tag in [`FmuState::magic`] of a live FMU state.
pub(crate) const STATE_MAGIC: u64 = 0x5346_4d49_3253_5441; // "SFMI2STA"

/// FNV-1a, 64 bit.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The layer's part of an instance state (everything except logging setup).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayerState {
    pub machine: MachineState,
    /// `fmi2SetupExperiment` was called.
    pub setup_done: bool,
    pub start_time: f64,
    /// Expected `currentCommunicationPoint` of the next `fmi2DoStep`.
    pub time: f64,
    /// End of the last successful step (or start time).
    pub last_successful_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    /// Number of successful `fmi2DoStep` calls.
    pub step_count: u64,
    /// Model Exchange: the time event the last event iteration announced
    /// (`fmi2SetTime` may not pass it).
    pub next_event_time: Option<f64>,
}

impl LayerState {
    /// State right after `fmi2Instantiate` / `fmi2Reset`.
    pub fn fresh() -> Self {
        Self {
            machine: MachineState::Instantiated,
            setup_done: false,
            start_time: 0.0,
            time: 0.0,
            last_successful_time: 0.0,
            stop_time: None,
            tolerance: None,
            step_count: 0,
            next_event_time: None,
        }
    }

    fn write(&self, interface: Interface, out: &mut Vec<u8>) {
        out.extend_from_slice(&LAYER_LEN.to_le_bytes());
        out.push(self.machine as u8);
        let flags = (self.setup_done as u8)
            | ((self.tolerance.is_some() as u8) << 1)
            | ((self.stop_time.is_some() as u8) << 2)
            | ((self.next_event_time.is_some() as u8) << 3)
            | (((interface == Interface::ModelExchange) as u8) << 4);
        out.push(flags);
        for v in [
            self.start_time,
            self.time,
            self.last_successful_time,
            self.stop_time.unwrap_or(0.0),
            self.tolerance.unwrap_or(0.0),
            self.next_event_time.unwrap_or(0.0),
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&self.step_count.to_le_bytes());
    }

    /// The layer fields and the interface type of the instance they were
    /// taken on.
    fn read(bytes: &[u8]) -> Result<(Self, Interface), String> {
        if bytes.len() != LAYER_LEN as usize {
            let n = bytes.len();
            return Err(format!("layer fields are {n} bytes, expected {LAYER_LEN}"));
        }
        let machine = MachineState::from_u8(bytes[0])
            .filter(|m| is_snapshot_state(*m))
            .ok_or_else(|| format!("invalid machine state {}", bytes[0]))?;
        let flags = bytes[1];
        if flags & !0b1_1111 != 0 {
            return Err(format!("invalid flags 0x{flags:02x}"));
        }
        let f = |i: usize| {
            let o = 2 + 8 * i;
            f64::from_le_bytes(bytes[o..o + 8].try_into().unwrap_or([0; 8]))
        };
        let st = Self {
            machine,
            setup_done: flags & 1 != 0,
            start_time: f(0),
            time: f(1),
            last_successful_time: f(2),
            stop_time: (flags & 4 != 0).then(|| f(3)),
            tolerance: (flags & 2 != 0).then(|| f(4)),
            next_event_time: (flags & 8 != 0).then(|| f(5)),
            step_count: u64::from_le_bytes(bytes[50..58].try_into().unwrap_or([0; 8])),
        };
        let interface = if flags & 16 != 0 {
            Interface::ModelExchange
        } else {
            Interface::CoSimulation
        };
        if !interface_has(interface, machine) {
            return Err(format!(
                "machine state {machine} is no state of a {} instance",
                interface_name(interface)
            ));
        }
        for (name, v) in [
            ("start time", st.start_time),
            ("time", st.time),
            ("last successful time", st.last_successful_time),
            ("next event time", st.next_event_time.unwrap_or(0.0)),
        ] {
            if !v.is_finite() {
                return Err(format!("{name} {} is not finite", fmtnum::Num(v)));
            }
        }
        Ok((st, interface))
    }
}

/// Whether an instance of `interface` can be in `machine`: the
/// Co-Simulation step states and the Model Exchange modes belong to one
/// interface type each.
pub fn interface_has(interface: Interface, machine: MachineState) -> bool {
    let me_only = matches!(
        machine,
        MachineState::EventMode | MachineState::ContinuousTimeMode
    );
    let cs_only = matches!(
        machine,
        MachineState::StepComplete | MachineState::StepFailed | MachineState::StepCanceled
    );
    match interface {
        Interface::ModelExchange => !cs_only,
        _ => !me_only,
    }
}

/// The interface type's name in messages.
pub fn interface_name(interface: Interface) -> &'static str {
    match interface {
        Interface::ModelExchange => "Model Exchange",
        Interface::CoSimulation => "Co-Simulation",
        Interface::ScheduledExecution => "Scheduled Execution",
        Interface::Common => "any",
    }
}

/// States an FMU state can be taken in (where `fmi2GetFMUstate` is allowed).
pub fn is_snapshot_state(m: MachineState) -> bool {
    !matches!(
        m,
        MachineState::StartAndEnd | MachineState::StepInProgress | MachineState::Fatal
    )
}

/// A saved FMU state (`fmi2FMUstate` points to one). `magic` comes first so a
/// pointer handed back by the importer can be checked before use.
#[repr(C)]
pub struct FmuState {
    pub(crate) magic: u64,
    pub(crate) description: &'static ModelDescription,
    pub(crate) layer: LayerState,
    /// The interface type of the instance the state was taken on (restored
    /// only into an instance of the same type).
    pub(crate) interface: Interface,
    pub(crate) model: Box<dyn FmuModel>,
    /// Serialized bytes, computed on first need (size, then serialize).
    pub(crate) serialized: OnceLock<Vec<u8>>,
}

impl Drop for FmuState {
    fn drop(&mut self) {
        self.magic = 0;
    }
}

impl FmuState {
    pub(crate) fn new(
        description: &'static ModelDescription,
        layer: LayerState,
        interface: Interface,
        model: Box<dyn FmuModel>,
    ) -> Self {
        Self {
            magic: STATE_MAGIC,
            description,
            layer,
            interface,
            model,
            serialized: OnceLock::new(),
        }
    }

    /// GUID of the FMU this state belongs to.
    pub fn guid(&self) -> &str {
        &self.description.guid
    }

    /// Machine state the instance will be in after restoring this state.
    pub fn machine_state(&self) -> MachineState {
        self.layer.machine
    }

    /// The serialized bytes (see the module documentation).
    pub fn bytes(&self) -> &[u8] {
        self.serialized.get_or_init(|| self.encode())
    }

    fn encode(&self) -> Vec<u8> {
        let guid = self.description.guid.as_bytes();
        let mut payload = Vec::with_capacity(64 + LAYER_LEN as usize);
        self.layer.write(self.interface, &mut payload);
        self.model.serialize(&mut payload);
        let mut out = Vec::with_capacity(40 + guid.len() + payload.len());
        out.extend_from_slice(&SERIAL_MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid);
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        let sum = fnv1a64(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Parses `bytes` into a new FMU state of `description`; the model part is
    /// loaded into a copy of `template`. Any failure is returned as a message
    /// (why the bytes are not an FMU state this instance can load) and creates
    /// nothing.
    pub fn decode(
        description: &'static ModelDescription,
        template: &dyn FmuModel,
        bytes: &[u8],
    ) -> Result<FmuState, String> {
        let mut r = Cursor { buf: bytes, pos: 0 };
        let magic = take(&mut r, 8)?;
        if magic != SERIAL_MAGIC {
            return Err("not a serialized FMU state of this library (bad magic)".into());
        }
        let version = u32::from_le_bytes(le(&mut r)?);
        if version != FORMAT_VERSION {
            return Err(format!(
                "unsupported format version {version} (supported: {FORMAT_VERSION})"
            ));
        }
        let guid_len = u32::from_le_bytes(le(&mut r)?) as usize;
        let guid = take(&mut r, guid_len)?;
        if guid != description.guid.as_bytes() {
            let (state, fmu) = (String::from_utf8_lossy(guid), &description.guid);
            return Err(format!(
                "state belongs to the FMU with GUID '{state}', this FMU has GUID '{fmu}'"
            ));
        }
        let payload_len = u64::from_le_bytes(le(&mut r)?);
        let expected = (r.pos as u64)
            .checked_add(payload_len)
            .and_then(|v| v.checked_add(8));
        if expected != Some(bytes.len() as u64) {
            let announced = expected.map_or("an impossible size".into(), |v| v.to_string());
            let actual = bytes.len();
            return Err(format!(
                "buffer is {actual} bytes, the header announces {announced}"
            ));
        }
        let payload = take(&mut r, payload_len as usize)?;
        let body_end = r.pos;
        let stored = u64::from_le_bytes(le(&mut r)?);
        let computed = fnv1a64(&bytes[..body_end]);
        if stored != computed {
            return Err(format!(
                "checksum mismatch (stored {stored:016x}, computed {computed:016x})"
            ));
        }
        let mut p = Cursor {
            buf: payload,
            pos: 0,
        };
        let layer_len = u32::from_le_bytes(le(&mut p)?);
        let (layer, interface) = LayerState::read(take(&mut p, layer_len as usize)?)?;
        let mut model = template.clone_model();
        model
            .deserialize(&payload[p.pos..])
            .map_err(|e| format!("model state rejected: {}", e.message))?;
        let st = FmuState::new(description, layer, interface, model);
        let _ = st.serialized.set(bytes.to_vec());
        Ok(st)
    }
}

/// The next `n` bytes of `r`, or where they are missing.
fn take<'a>(r: &mut Cursor<'a>, n: usize) -> Result<&'a [u8], String> {
    let (offset, available) = (r.pos, r.buf.len());
    r.take(n).ok_or_else(|| {
        format!("truncated: {n} bytes needed at offset {offset}, {available} available")
    })
}

/// The next `N` bytes of `r` (a little-endian integer), or where they are missing.
fn le<const N: usize>(r: &mut Cursor<'_>) -> Result<[u8; N], String> {
    take(r, N).map(|b| b.try_into().unwrap_or([0; N]))
}
