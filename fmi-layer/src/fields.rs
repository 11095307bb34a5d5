//! Named fields for a model's part of a serialized FMU state
//! ([`crate::FmuModel::serialize`]): a model writes its state as a version
//! number and `name -> [f64]` records, and reads it back by name, so the
//! bytes say what each number is and a state written by another version of
//! the model is refused with a message naming both versions.
//!
//! Format, little-endian: magic `b"FLDS"`, the model's state version `u32`,
//! the record count `u32`, then per record the name's length `u16` and its
//! UTF-8 bytes, the value count `u32` and the values as `f64`.

use std::fmt;

/// First bytes of a field-serialized model state.
const MAGIC: [u8; 4] = *b"FLDS";

/// Why a model state cannot be read; `model` names the model in messages.
#[derive(Clone, Debug, PartialEq)]
pub enum FieldError {
    /// The bytes end early or do not parse.
    Malformed { model: String },
    /// The bytes do not start with the field magic.
    NotAState { model: String },
    /// A state of another model-state version.
    Version {
        model: String,
        found: u32,
        reads: u32,
    },
    /// A field name stands twice.
    Twice { model: String, name: String },
    /// No field of that name.
    Missing(String),
    /// A field holds another number of values.
    Length {
        name: String,
        holds: usize,
        expected: usize,
    },
    /// A count field holds a negative, fractional or too large value.
    NotACount { name: String, value: f64 },
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Malformed { model } => write!(f, "the {model} state is truncated or malformed"),
            Self::NotAState { model } => write!(f, "the bytes are not a {model} state (bad magic)"),
            Self::Version {
                model,
                found,
                reads,
            } => write!(
                f,
                "the {model} state is of version {found}; this FMU reads version {reads}"
            ),
            Self::Twice { model, name } => write!(f, "the {model} state has field '{name}' twice"),
            Self::Missing(name) => write!(f, "the state has no field '{name}'"),
            Self::Length {
                name,
                holds,
                expected,
            } => write!(
                f,
                "field '{name}' holds {holds} values, {expected} expected"
            ),
            Self::NotACount { name, value } => write!(f, "field '{name}' = {value} is not a count"),
        }
    }
}

impl std::error::Error for FieldError {}

/// Writes named fields into a model state.
pub struct FieldWriter<'a> {
    out: &'a mut Vec<u8>,
    count_at: usize,
    count: u32,
}

impl<'a> FieldWriter<'a> {
    /// Starts a state of model-state version `version` at the end of `out`.
    pub fn new(out: &'a mut Vec<u8>, version: u32) -> Self {
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&version.to_le_bytes());
        let count_at = out.len();
        out.extend_from_slice(&0u32.to_le_bytes());
        FieldWriter {
            out,
            count_at,
            count: 0,
        }
    }

    /// A field of `values`.
    pub fn f64s(&mut self, name: &str, values: &[f64]) -> &mut Self {
        let n = u16::try_from(name.len()).expect("field names are short");
        self.out.extend_from_slice(&n.to_le_bytes());
        self.out.extend_from_slice(name.as_bytes());
        self.out
            .extend_from_slice(&(values.len() as u32).to_le_bytes());
        for v in values {
            self.out.extend_from_slice(&v.to_le_bytes());
        }
        self.count += 1;
        let c = self.count.to_le_bytes();
        self.out[self.count_at..self.count_at + 4].copy_from_slice(&c);
        self
    }

    /// A field of one value.
    pub fn f64(&mut self, name: &str, value: f64) -> &mut Self {
        self.f64s(name, &[value])
    }

    /// A flag (stored as 0 or 1).
    pub fn bool(&mut self, name: &str, value: bool) -> &mut Self {
        self.f64(name, value as i32 as f64)
    }

    /// A count (stored exactly up to 2^53).
    pub fn count(&mut self, name: &str, value: u64) -> &mut Self {
        self.f64(name, value as f64)
    }
}

/// The fields of a model state, read by name.
pub struct Fields<'a> {
    records: Vec<(&'a str, &'a [u8])>,
}

impl<'a> Fields<'a> {
    /// Parses `buf`, a state of model-state version `version` of `model`
    /// (named in messages). Malformed bytes, another version or a repeated
    /// field name are errors.
    pub fn parse(buf: &'a [u8], model: &str, version: u32) -> Result<Self, FieldError> {
        let mut r = Cursor { buf, pos: 0 };
        let malformed = || FieldError::Malformed {
            model: model.to_string(),
        };
        if r.take(4).ok_or_else(malformed)? != MAGIC {
            return Err(FieldError::NotAState {
                model: model.to_string(),
            });
        }
        let found = u32::from_le_bytes(r.le().ok_or_else(malformed)?);
        if found != version {
            return Err(FieldError::Version {
                model: model.to_string(),
                found,
                reads: version,
            });
        }
        let n = u32::from_le_bytes(r.le().ok_or_else(malformed)?);
        let mut records: Vec<(&str, &[u8])> = Vec::new();
        for _ in 0..n {
            let len = u16::from_le_bytes(r.le().ok_or_else(malformed)?) as usize;
            let name =
                std::str::from_utf8(r.take(len).ok_or_else(malformed)?).map_err(|_| malformed())?;
            let count = u32::from_le_bytes(r.le().ok_or_else(malformed)?) as usize;
            let bytes = r
                .take(count.checked_mul(8).ok_or_else(malformed)?)
                .ok_or_else(malformed)?;
            if records.iter().any(|(n, _)| *n == name) {
                return Err(FieldError::Twice {
                    model: model.to_string(),
                    name: name.to_string(),
                });
            }
            records.push((name, bytes));
        }
        if r.pos != buf.len() {
            return Err(malformed());
        }
        Ok(Fields { records })
    }

    /// Whether field `name` is present.
    pub fn has(&self, name: &str) -> bool {
        self.records.iter().any(|(n, _)| *n == name)
    }

    /// Field `name`, which must hold `len` values (`None`: any number).
    pub fn f64s(&self, name: &str, len: Option<usize>) -> Result<Vec<f64>, FieldError> {
        let (_, bytes) = self
            .records
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| FieldError::Missing(name.to_string()))?;
        let n = bytes.len() / 8;
        if let Some(expected) = len.filter(|l| *l != n) {
            return Err(FieldError::Length {
                name: name.to_string(),
                holds: n,
                expected,
            });
        }
        Ok(bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect())
    }

    /// Field `name` of exactly `N` values.
    pub fn array<const N: usize>(&self, name: &str) -> Result<[f64; N], FieldError> {
        let v = self.f64s(name, Some(N))?;
        Ok(std::array::from_fn(|i| v[i]))
    }

    /// Field `name` of one value.
    pub fn f64(&self, name: &str) -> Result<f64, FieldError> {
        Ok(self.array::<1>(name)?[0])
    }

    /// A flag written by [`FieldWriter::bool`].
    pub fn bool(&self, name: &str) -> Result<bool, FieldError> {
        Ok(self.f64(name)? != 0.0)
    }

    /// A count written by [`FieldWriter::count`] (a negative, fractional or
    /// huge value is an error).
    pub fn count(&self, name: &str) -> Result<u64, FieldError> {
        let x = self.f64(name)?;
        if x >= 0.0 && x.fract() == 0.0 && x <= 9.007_199_254_740_992e15 {
            Ok(x as u64)
        } else {
            Err(FieldError::NotACount {
                name: name.to_string(),
                value: x,
            })
        }
    }
}

/// Bounds-checked reading of `buf` from `pos` (here and in the FMU state's
/// own format, [`crate::fmustate`]).
pub(crate) struct Cursor<'a> {
    pub(crate) buf: &'a [u8],
    pub(crate) pos: usize,
}

impl<'a> Cursor<'a> {
    /// The next `n` bytes (`None`: fewer are left).
    pub(crate) fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.buf.len())?;
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Some(s)
    }

    /// The next `N` bytes, e.g. of a little-endian integer.
    pub(crate) fn le<const N: usize>(&mut self) -> Option<[u8; N]> {
        self.take(N).and_then(|b| b.try_into().ok())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_by_name_and_version_check() {
        let mut out = Vec::new();
        FieldWriter::new(&mut out, 3)
            .f64s("v", &[1.0, -2.5])
            .bool("flag", true)
            .count("k", 7);
        let f = Fields::parse(&out, "test", 3).unwrap();
        assert_eq!(f.f64s("v", Some(2)).unwrap(), vec![1.0, -2.5]);
        assert!(f.bool("flag").unwrap());
        assert_eq!(f.count("k").unwrap(), 7);
        assert!(!f.has("w"));
        assert_eq!(
            f.f64s("v", Some(3)).unwrap_err().to_string(),
            "field 'v' holds 2 values, 3 expected"
        );
        assert_eq!(
            f.f64("w").unwrap_err().to_string(),
            "the state has no field 'w'"
        );
        let e = Fields::parse(&out, "test", 4).err().unwrap();
        assert_eq!(
            e.to_string(),
            "the test state is of version 3; this FMU reads version 4"
        );
        for cut in 0..out.len() {
            assert!(Fields::parse(&out[..cut], "test", 3).is_err(), "cut {cut}");
        }
    }
}
