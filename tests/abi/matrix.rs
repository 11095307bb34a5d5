//! The FMI 2.0 call matrix shared by the Co-Simulation
//! (`tests/abi_call_matrix.rs`) and Model Exchange
//! (`tests/abi_me_call_matrix.rs`) tests: every function with valid
//! arguments on an instance reached by every scenario, the status, the
//! error lines and the state afterwards checked against the test's own copy
//! of the standard's table (the FMI 3.0 counterpart is `tests/abi3/matrix.rs`).

use super::*;

/// A way of reaching a state: a new instance of the FMU in it.
pub type Drive = fn(&'static Fmu) -> Inst<'static>;

/// A scenario: its name, the machine state it reaches, and how.
pub type Scenario = (&'static str, u8, Drive);

/// One interface's call matrix: the scenarios, the functions, and what the
/// test's copy of the standard says of each.
pub struct Matrix<F: 'static> {
    pub scenarios: &'static [Scenario],
    /// Every function of the interface (`fmi2Instantiate`, which takes no
    /// instance, is not called).
    pub functions: &'static [F],
    /// The C name, `fmi2...`.
    pub name: fn(F) -> String,
    /// Calls the function on the instance with valid arguments: the status,
    /// and whether the instance still exists (not after `fmi2FreeInstance`).
    pub call: fn(&mut Inst<'static>, F) -> (RawStatus, bool),
    /// Whether the table allows the function in a machine state.
    pub allowed: fn(F, u8) -> bool,
    /// Whether the FMU provides the function; one it does not provide
    /// returns `fmi2Error` with one line in every state.
    pub provided: fn(F, &Fmu) -> bool,
    /// Whether a status is a success of an allowed call of the function.
    pub succeeded: fn(F, RawStatus) -> bool,
    /// The machine state after an allowed, successful call in a state.
    pub next_state: fn(F, u8) -> u8,
}

/// Every function of `m` in every scenario of `m` on new instances of
/// `fmu`: an allowed (and provided) call succeeds without an error line and
/// leads to [`Matrix::next_state`]; any other returns `fmi2Error` with
/// exactly one error line, which starts with the function's name (and names
/// the state where the call is forbidden), and leaves the instance in the
/// error state. The number of calls checked; panics with every mismatch.
pub fn check_every_function<F: Copy>(fmu: &'static Fmu, m: &Matrix<F>) -> usize {
    let mut failures = Vec::new();
    let mut calls = 0;
    for &(scenario, state, drive) in m.scenarios {
        for &f in m.functions {
            let name = (m.name)(f);
            if name == "fmi2Instantiate" {
                continue;
            }
            let mut i = drive(fmu);
            let got = i.machine_state();
            assert_eq!(
                got,
                state,
                "{}: scenario '{scenario}' reached state {}",
                fmu.id,
                ms::NAMES[got as usize]
            );
            i.clear_log();
            let (s, alive) = (m.call)(&mut i, f);
            calls += 1;
            let ctx = format!(
                "{}: {name} in '{scenario}' ({})",
                fmu.id,
                ms::NAMES[state as usize]
            );
            let errors: Vec<String> = if alive {
                i.error_lines().into_iter().map(|l| l.message).collect()
            } else {
                Vec::new()
            };
            let may = (m.allowed)(f, state);
            if s == FATAL || !(0..=5).contains(&s) {
                failures.push(format!("{ctx}: returned {}", status_name(s)));
                continue;
            }
            if may && (m.provided)(f, fmu) {
                if !(m.succeeded)(f, s) {
                    failures.push(format!(
                        "{ctx}: allowed, but returned {}; log {errors:?}",
                        status_name(s)
                    ));
                    continue;
                }
                if !errors.is_empty() {
                    failures.push(format!("{ctx}: succeeded but logged errors {errors:?}"));
                }
                if alive {
                    let (after, want) = (i.machine_state(), (m.next_state)(f, state));
                    if after != want {
                        failures.push(format!(
                            "{ctx}: afterwards in state {}, expected {}",
                            ms::NAMES[after as usize],
                            ms::NAMES[want as usize]
                        ));
                    }
                }
            } else {
                if s != ERROR {
                    failures.push(format!(
                        "{ctx}: {} but returned {}",
                        if may { "unsupported" } else { "forbidden" },
                        status_name(s)
                    ));
                    continue;
                }
                let prefix = format!("{name}:");
                let matching: Vec<&String> =
                    errors.iter().filter(|m| m.starts_with(&prefix)).collect();
                if matching.len() != 1 || errors.len() != 1 {
                    failures.push(format!(
                        "{ctx}: expected exactly one error line starting with '{prefix}', got {errors:?}"
                    ));
                } else if !may && !matching[0].contains(ms::NAMES[state as usize]) {
                    failures.push(format!(
                        "{ctx}: the error line does not name the state: {:?}",
                        matching[0]
                    ));
                }
                let after = i.machine_state();
                if after != ms::ERROR {
                    failures.push(format!(
                        "{ctx}: after fmi2Error in state {}",
                        ms::NAMES[after as usize]
                    ));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    calls
}
