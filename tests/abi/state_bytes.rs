//! The serialized FMU state format as the ABI tests of both standards read
//! and craft it (documented in fmi-layer/src/fmustate.rs; an own copy, so the
//! tests do not take the layer's word for it).
#![allow(dead_code)]

/// FNV-1a 64 (own copy).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Offset of the machine-state byte: magic 8, version 4, GUID length 4 +
/// GUID, payload length 8, layer length 4.
pub fn machine_state_offset(bytes: &[u8]) -> usize {
    let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    16 + guid_len + 8 + 4
}

pub fn machine_state_of(bytes: &[u8]) -> u8 {
    bytes[machine_state_offset(bytes)]
}

/// `bytes` with the machine state replaced (checksum recomputed).
pub fn with_machine_state(bytes: &[u8], state: u8) -> Vec<u8> {
    let mut b = bytes.to_vec();
    let off = machine_state_offset(&b);
    b[off] = state;
    let n = b.len() - 8;
    let sum = fnv1a64(&b[..n]);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

/// The snapshot without the machine-state byte and the checksum: equal for
/// two instances whose data are equal.
pub fn data_of(bytes: &[u8]) -> Vec<u8> {
    let off = machine_state_offset(bytes);
    let mut b = bytes[..bytes.len() - 8].to_vec();
    b.remove(off);
    b
}

/// Machine states as numbered in the serialized format (and the standard's
/// table order).
pub mod ms {
    pub const START_AND_END: u8 = 0;
    pub const INSTANTIATED: u8 = 1;
    pub const INITIALIZATION_MODE: u8 = 2;
    pub const STEP_COMPLETE: u8 = 3;
    pub const STEP_IN_PROGRESS: u8 = 4;
    pub const STEP_FAILED: u8 = 5;
    pub const STEP_CANCELED: u8 = 6;
    pub const TERMINATED: u8 = 7;
    pub const ERROR: u8 = 8;
    pub const FATAL: u8 = 9;
    pub const EVENT_MODE: u8 = 10;
    pub const CONTINUOUS_TIME_MODE: u8 = 11;
    pub const NAMES: [&str; 12] = [
        "startAndEnd",
        "instantiated",
        "initializationMode",
        "stepComplete",
        "stepInProgress",
        "stepFailed",
        "stepCanceled",
        "terminated",
        "error",
        "fatal",
        "eventMode",
        "continuousTimeMode",
    ];
}
