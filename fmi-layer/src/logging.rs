//! Logging (FMI 2.0 standard sections 2.1.5 `fmi2CallbackLogger` and
//! `fmi2SetDebugLogging`, 2.2.4 `<LogCategories>`).
//!
//! The instance's [`Logger`] decides what is sent; the [`LogSink`] it sends to
//! is pluggable: [`CLogSink`] calls the importer's C callback, tests plug in a
//! Rust closure. Errors are always sent; every other message only when logging
//! is on and its category is enabled, and is not even formatted otherwise.
//!
//! The C callback gets each message already formatted as its `message`
//! argument, with no variadic arguments; `%` is written `%%` and `#` is
//! written `##` ([`escape_message`], the one place). So a plain logger that
//! prints its `message` (a ctypes callback, `puts`) shows the text with those
//! two characters doubled, and a printf-style logger (`vsnprintf`, fmpy's
//! proxy) shows the text, `#` doubled as FMI 2.0's variable-reference escape.
//! Every message of a call that returns `fmi2Error` ends with where the
//! instance stands and how to go on (`super::instance::ERROR_STATE_NEXT`).

use std::ffi::{CStr, CString};
use std::fmt::{self, Write as _};

use model_description::LogCategory as LogCategoryDesc;

use super::model::ModelLog;
use super::state::{Api, Func};
use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, Fmi2Status};
use super::types::{fmi3InstanceEnvironment, fmi3LogMessageCallback, Fmi3Status};
use fmtnum::Num;

named_enum! {
    /// The log categories this layer emits (names as in `<LogCategories>`, in
    /// their order).
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
    #[repr(u8)]
    pub enum LogCategory {
        /// Messages of calls that return `fmi2Error` (always sent).
        StatusError = c"logStatusError",
        /// Messages of calls that return `fmi2Warning` or `fmi2Discard`.
        StatusWarning = c"logStatusWarning",
        /// Noteworthy model events (model code's [`ModelLog::event`]).
        Events = c"logEvents",
        /// Every FMI call with its arguments.
        Calls = c"logCalls",
        /// The integrator's work in each communication step (model code's
        /// [`ModelLog::integrator`]).
        Integrator = c"logIntegrator",
    }
    /// The name as a C string, for the callback.
    fn c_name -> &'static CStr
}

impl LogCategory {
    /// Name as used in `<LogCategories>` and `fmi2SetDebugLogging`.
    pub fn name(self) -> &'static str {
        self.c_name().to_str().unwrap_or_default()
    }

    /// Description as written into `<LogCategories>`.
    pub fn description(self) -> &'static str {
        match self {
            LogCategory::StatusError => "Messages of calls that return an error status, fmi2Error or fmi3Error (always logged)",
            LogCategory::StatusWarning => {
                "Messages of calls that return a warning or discard status (fmi2Warning, fmi2Discard, fmi3Warning, fmi3Discard)"
            }
            LogCategory::Events => {
                "Noteworthy model events (initialization, one summary of the run at terminate)"
            }
            LogCategory::Calls => "Every FMI function call with its arguments",
            LogCategory::Integrator => {
                "Integrator statistics of each communication step, one line per step (internal steps taken and rejected)"
            }
        }
    }

    /// Category by name (as given to `fmi2SetDebugLogging`).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    const fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// The `<LogCategories>` of every FMU built on this layer: an FMU definition
/// puts these into its `ModelDescription::log_categories`.
pub fn log_categories() -> Vec<LogCategoryDesc> {
    LogCategory::ALL
        .iter()
        .map(|c| LogCategoryDesc {
            name: c.name().to_string(),
            description: c.description().to_string(),
        })
        .collect()
}

/// Where an instance's messages go. `message` already starts with the FMI
/// function name.
pub trait LogSink: Send {
    fn log(&mut self, status: Fmi2Status, category: LogCategory, message: &str);
}

impl<F: FnMut(Fmi2Status, LogCategory, &str) + Send> LogSink for F {
    fn log(&mut self, status: Fmi2Status, category: LogCategory, message: &str) {
        self(status, category, message)
    }
}

/// The importer's logging callback and its environment pointer: FMI 2.0's
/// `fmi2CallbackLogger`, called with the instance name; FMI 3.0's
/// `fmi3LogMessageCallback`, whose `message` is plain text (no format, no
/// variable references): sent as it is, NUL bytes replaced.
pub enum CLogSink {
    Fmi2 {
        logger: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: CString,
    },
    Fmi3 {
        callback: fmi3LogMessageCallback,
        env: fmi3InstanceEnvironment,
    },
}

// SAFETY: the environment pointer is only handed back to the importer's own
// callback; FMI 2.0 and FMI 3.0 leave thread-safety of one instance to the
// importer (FMI 2.0 section 2.1.3, FMI 3.0 section 2.2.2: an instance is not
// called concurrently).
unsafe impl Send for CLogSink {}

impl CLogSink {
    /// The sink of FMI 2.0's `logger` (`None`: NULL), called with `env` and
    /// `instance_name`.
    pub fn fmi2(
        logger: Option<fmi2CallbackLogger>,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
    ) -> Option<Box<dyn LogSink>> {
        let instance_name = to_cstring(instance_name);
        logger.map(|logger| {
            Box::new(CLogSink::Fmi2 {
                logger,
                env,
                instance_name,
            }) as _
        })
    }

    /// The sink of FMI 3.0's `callback` (`None`: NULL), called with `env`.
    pub fn fmi3(
        callback: Option<fmi3LogMessageCallback>,
        env: fmi3InstanceEnvironment,
    ) -> Option<Box<dyn LogSink>> {
        callback.map(|callback| Box::new(CLogSink::Fmi3 { callback, env }) as _)
    }
}

/// A C string of `s`, NUL bytes replaced (they would truncate the message).
fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

/// `message` as the `message` argument of `fmi2CallbackLogger`, which is a
/// printf format in C and may hold variable references `#<Type><vr>#`
/// (FMI 2.0 section 2.1.5): `%` is written `%%` and `#` is written `##`, so
/// a printf-style logger prints the text itself and one that expands
/// variable references finds none; NUL bytes become U+FFFD.
pub fn escape_message(message: &str) -> CString {
    let mut out = String::with_capacity(message.len() + 8);
    for ch in message.chars() {
        match ch {
            '%' => out.push_str("%%"),
            '#' => out.push_str("##"),
            '\0' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    CString::new(out).unwrap_or_default()
}

impl LogSink for CLogSink {
    fn log(&mut self, status: Fmi2Status, category: LogCategory, message: &str) {
        let category = category.c_name().as_ptr();
        match self {
            CLogSink::Fmi2 {
                logger,
                env,
                instance_name,
            } => {
                let msg = escape_message(message);
                // SAFETY: the importer gave us this callback for this
                // purpose; every pointer is a valid NUL-terminated string
                // that outlives the call. The message is the format and
                // needs no variadic argument: every `%` in it is part of a `%%`.
                unsafe { logger(*env, instance_name.as_ptr(), status, category, msg.as_ptr()) }
            }
            CLogSink::Fmi3 { callback, env } => {
                let msg = to_cstring(message);
                // SAFETY: the importer gave us this callback for this
                // purpose; both strings are NUL-terminated and outlive the call.
                unsafe { callback(*env, Fmi3Status::from(status), category, msg.as_ptr()) }
            }
        }
    }
}

/// An instance's logging state: the sink, `loggingOn`, the enabled categories,
/// the function being executed (message prefix) and whether a warning was
/// issued during that call.
pub struct Logger {
    sink: Option<Box<dyn LogSink>>,
    logging_on: bool,
    enabled: u8,
    current: Func,
    api: Api,
    warned: bool,
    buf: String,
}

/// The bits of every category in [`LogCategory::ALL`] (numbered from 0).
const ALL_CATEGORIES: u8 = (1 << LogCategory::ALL.len()) - 1;

impl Logger {
    /// A logger sending to `sink` (None: nothing is sent), `loggingOn` as given
    /// to the instantiation, every category enabled, for an instance created
    /// through `api`: function names are `api`'s ([`Func::in_api`]).
    pub fn for_api(sink: Option<Box<dyn LogSink>>, logging_on: bool, api: Api) -> Self {
        Self {
            sink,
            logging_on,
            enabled: ALL_CATEGORIES,
            current: Func::Instantiate.in_api(api),
            api,
            warned: false,
            buf: String::new(),
        }
    }

    /// Starts a new FMI call: message prefix `func` as named in this
    /// logger's API, no warning yet.
    #[inline]
    pub fn begin(&mut self, func: Func) {
        self.current = func.in_api(self.api);
        self.warned = false;
    }

    /// The API the instance was created through.
    pub fn api(&self) -> Api {
        self.api
    }

    /// The function whose call is in progress (in this logger's API).
    pub fn current(&self) -> Func {
        self.current
    }

    /// Whether a warning was issued since [`Logger::begin`].
    #[inline]
    pub fn warned(&self) -> bool {
        self.warned
    }

    /// Whether messages of `category` would be sent now.
    #[inline]
    pub fn enabled(&self, category: LogCategory) -> bool {
        self.sink.is_some() && self.logging_on && (self.enabled & category.bit()) != 0
    }

    /// `fmi2SetDebugLogging`: sets `loggingOn` and the enabled categories
    /// (`None`: all). An unknown name is the error, which names the known
    /// ones (nothing changed).
    pub fn configure(
        &mut self,
        logging_on: bool,
        categories: Option<&[&str]>,
    ) -> Result<(), String> {
        let mask = match categories {
            None => ALL_CATEGORIES,
            Some(names) => {
                let mut mask = 0u8;
                for name in names {
                    let Some(c) = LogCategory::from_name(name) else {
                        let known: Vec<&str> = LogCategory::ALL.iter().map(|c| c.name()).collect();
                        let known = known.join(", ");
                        return Err(format!("unknown log category \"{name}\" (known: {known})"));
                    };
                    mask |= c.bit();
                }
                mask
            }
        };
        self.logging_on = logging_on;
        self.enabled = mask;
        Ok(())
    }

    /// Formats `args` after the current function name and sends it: an
    /// error always (if there is a sink), anything else if its category is
    /// enabled.
    fn send(&mut self, status: Fmi2Status, category: LogCategory, args: fmt::Arguments<'_>) {
        if category != LogCategory::StatusError && !self.enabled(category) {
            return;
        }
        if let Some(sink) = self.sink.as_mut() {
            self.buf.clear();
            let _ = write!(self.buf, "{}: {}", self.current.name(), args);
            sink.log(status, category, &self.buf);
        }
    }

    /// An error message: always sent (if there is a sink).
    pub fn error(&mut self, args: fmt::Arguments<'_>) {
        self.send(Fmi2Status::Error, LogCategory::StatusError, args);
    }

    /// A warning: marks the call as `fmi2Warning`; sent if enabled.
    pub fn warning(&mut self, args: fmt::Arguments<'_>) {
        self.warned = true;
        self.send(Fmi2Status::Warning, LogCategory::StatusWarning, args);
    }

    /// The reason of an `fmi2Discard`; sent if `logStatusWarning` is enabled.
    pub fn discard(&mut self, args: fmt::Arguments<'_>) {
        self.send(Fmi2Status::Discard, LogCategory::StatusWarning, args);
    }

    /// A model event; sent if enabled.
    pub fn event(&mut self, args: fmt::Arguments<'_>) {
        self.send(Fmi2Status::OK, LogCategory::Events, args);
    }

    /// A line of integrator statistics; sent if enabled.
    pub fn integrator(&mut self, args: fmt::Arguments<'_>) {
        self.send(Fmi2Status::OK, LogCategory::Integrator, args);
    }

    /// A call trace line; sent (and `args` formatted) if enabled.
    pub fn call(&mut self, args: fmt::Arguments<'_>) {
        self.send(Fmi2Status::OK, LogCategory::Calls, args);
    }
}

/// Model code's messages go through the same path, prefixed by the FMI
/// function being executed.
impl ModelLog for Logger {
    fn warning(&mut self, message: &str) {
        Logger::warning(self, format_args!("{message}"));
    }
    fn event(&mut self, message: &str) {
        Logger::event(self, format_args!("{message}"));
    }
    fn repeat_warning(&mut self) {
        self.warned = true;
    }
    fn integrator(&mut self, message: fmt::Arguments<'_>) {
        Logger::integrator(self, message);
    }
}

/// An element of an [`OptList`]: numbers as in messages ([`Num`] for `f64`).
pub trait ListItem {
    fn show(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result;
}

impl ListItem for f64 {
    fn show(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&Num(*self), f)
    }
}

macro_rules! display_items {
    ($($t:ty),*) => {$(
        impl ListItem for $t {
            fn show(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                fmt::Display::fmt(self, f)
            }
        }
    )*};
}
display_items!(u8, u32, i32, i64, usize, bool, &str);

/// `Display` of one value as in an [`OptList`] (`f64` through [`Num`]).
pub struct Item<'a, T: ?Sized>(pub &'a T);

impl<T: ListItem + ?Sized> fmt::Display for Item<'_, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.show(f)
    }
}

/// `Display` of an optional slice for call traces: `NULL` for `None`, else
/// at most 16 elements.
pub struct OptList<'a, T>(pub Option<&'a [T]>);

impl<T: ListItem> fmt::Display for OptList<'_, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const MAX: usize = 16;
        let Some(s) = self.0 else {
            return f.write_str("NULL");
        };
        f.write_str("[")?;
        for (i, v) in s.iter().take(MAX).enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            v.show(f)?;
        }
        if s.len() > MAX {
            write!(f, ", ... ({} in all)", s.len())?;
        }
        f.write_str("]")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_are_escaped_for_printf_and_variable_references() {
        let e = |s: &str| escape_message(s).into_string().unwrap();
        assert_eq!(e("plain text"), "plain text");
        assert_eq!(e("100% of #r3#"), "100%% of ##r3##");
        assert_eq!(e("%s%n%%##"), "%%s%%n%%%%####");
        assert_eq!(e("a\0b"), "a\u{FFFD}b");
        assert_eq!(e(""), "");
    }

    #[test]
    fn lists_show_numbers_in_shortest_form() {
        let v = [1e300, 0.5, f64::NAN, 5.0];
        assert_eq!(OptList(Some(&v[..])).to_string(), "[1e300, 0.5, NaN, 5]");
        assert_eq!(OptList::<f64>(None).to_string(), "NULL");
        let many: Vec<u32> = (0..20).collect();
        assert!(OptList(Some(&many[..]))
            .to_string()
            .ends_with(", ... (20 in all)]"));
    }
}
