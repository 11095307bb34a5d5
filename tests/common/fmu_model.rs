//! Helpers of the tests that run the FMUs' model code in process (below the
//! C layer, through `FmuModel`): a log that keeps the controller's messages,
//! one that drops every message, and value references by name.

use spacerobot::fmi::{FmuModel, ModelLog};

/// Drops every message: for tests that check values, not messages.
pub struct NoLog;

impl ModelLog for NoLog {
    fn warning(&mut self, _: &str) {}
    fn event(&mut self, _: &str) {}
    fn integrator(&mut self, _: std::fmt::Arguments<'_>) {}
}

/// Keeps the `logEvents` and warning lines, in order.
#[derive(Default)]
pub struct Log {
    pub events: Vec<String>,
}

impl ModelLog for Log {
    fn warning(&mut self, m: &str) {
        self.events.push(m.to_string());
    }
    fn event(&mut self, m: &str) {
        self.events.push(m.to_string());
    }
    fn integrator(&mut self, _: std::fmt::Arguments<'_>) {}
}

impl Log {
    /// The controller's messages about failed predictions.
    pub fn failed_predictions(&self) -> Vec<&String> {
        self.events
            .iter()
            .filter(|e| e.contains("predict") && e.contains("failed"))
            .collect()
    }
}

/// The value reference of the variable `name` of `m`.
pub fn vr(m: &dyn FmuModel, name: &str) -> u32 {
    m.description()
        .variable_by_name(name)
        .unwrap_or_else(|| panic!("no {name}"))
        .value_reference
}
