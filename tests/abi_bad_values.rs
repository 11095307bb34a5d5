//! Issue items 2 and 3: bad values through the C ABI of every registry FMU.
//!
//! * NaN/±Inf in every Real input and parameter, in every state where the
//!   variable may be set: fmi2Error, one log line naming the function, the
//!   variable and the value, no data changed (serialized state equal but for
//!   the machine state), and a master that restores a saved FMU state
//!   continues bit-identically;
//! * huge (±1e300) and denormal values in every input and parameter: accepted
//!   by fmi2SetReal and judged by what they do (never fmi2OK with a
//!   non-finite output, never fmi2Fatal, no hang); denormal inputs step fine;
//! * parameters out of their domain: accepted by fmi2Set*, rejected at
//!   fmi2ExitInitializationMode with one log line naming the parameter and
//!   the value (an Integer outside its declared min/max, for every FMU; the
//!   plant's and the controller's physical domains by name);
//! * step sizes 0, negative, NaN, ±Inf (Error), 1e-12 (fine), 1e6 (Error,
//!   fast); communication points that do not match the previous step's end;
//! * divergence (plant): Euler at h_max = 1e-2 under 1e6 N.m is an error
//!   with finite outputs and a log line saying why; the adaptive solver's
//!   step-size collapse likewise.

mod abi;

use abi::{ms, ok_status, status_name, Fmu, Inst, ERROR, FATAL, OK};
use model_description::{Causality, VarType, Variability};
use std::sync::atomic::{AtomicUsize, Ordering};

static TRIED: AtomicUsize = AtomicUsize::new(0);

fn tried() {
    TRIED.fetch_add(1, Ordering::Relaxed);
}

/// Whether `msg` shows `v` in one of the usual notations.
fn mentions_value(msg: &str, v: f64) -> bool {
    let mut forms = vec![format!("{v}"), format!("{v:e}"), format!("{v:?}")];
    if v.fract() == 0.0 && v.abs() < 1e15 {
        forms.push(format!("{}", v as i64));
    }
    if v.is_nan() {
        forms.push("NaN".into());
        forms.push("nan".into());
    }
    forms.iter().any(|f| msg.contains(f.as_str()))
}

/// Exactly one error line, starting with `func:`, naming `var` and `value`.
fn one_clear_line(i: &Inst, func: &str, var: &str, value: Option<f64>) -> Result<(), String> {
    let lines = i.error_lines();
    if lines.len() != 1 {
        return Err(format!("expected one error line, got {lines:#?}"));
    }
    let m = &lines[0].message;
    if !m.starts_with(&format!("{func}:")) || !m.contains(var) {
        return Err(format!("the line does not name {func} and '{var}': {m:?}"));
    }
    if let Some(v) = value {
        if !mentions_value(m, v) {
            return Err(format!("the line does not show the value {v}: {m:?}"));
        }
    }
    Ok(())
}

/// Every output is finite, or reading them is refused: an output that the
/// current (huge but finite) inputs overflow makes `fmi2GetReal` an error with
/// a log line saying which output is not finite, never a non-finite value.
fn outputs_finite(i: &Inst) -> Result<(), String> {
    let vrs = i.fmu.real_outputs();
    let (s, v) = i.get_reals(&vrs);
    if s == abi::ERROR
        && i.error_lines()
            .iter()
            .any(|l| l.message.contains("fmi2GetReal") && l.message.contains("not finite"))
    {
        return Ok(());
    }
    if !ok_status(s) {
        return Err(format!("fmi2GetReal(outputs) returned {}", status_name(s)));
    }
    match v.iter().position(|x| !x.is_finite()) {
        Some(k) => Err(format!(
            "output '{}' = {}",
            i.fmu.desc.variable(vrs[k]).map_or("?", |v| &v.name),
            v[k]
        )),
        None => Ok(()),
    }
}

fn instantiated(fmu: &'static Fmu) -> Inst<'static> {
    let mut i = fmu.instantiate("bad");
    let s = i.setup(0.0);
    i.ok(s, "fmi2SetupExperiment");
    i
}
fn init_mode(fmu: &'static Fmu) -> Inst<'static> {
    let i = instantiated(fmu);
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    i
}
/// Initialized and stepped `n` times by 1 ms.
fn stepped(fmu: &'static Fmu, n: usize) -> Inst<'static> {
    let mut i = init_mode(fmu);
    i.ok(i.exit_init(), "fmi2ExitInitializationMode");
    for _ in 0..n {
        let s = i.step(1e-3);
        i.ok(s, "fmi2DoStep");
    }
    i
}
/// From any pre-step state: initialize (if needed) and step to 5 steps in all.
fn finish(i: &mut Inst, state: u8) -> Vec<u64> {
    if state == ms::INSTANTIATED {
        i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    }
    if state != ms::STEP_COMPLETE {
        i.ok(i.exit_init(), "fmi2ExitInitializationMode");
    }
    while i.t < 5e-3 - 1e-12 {
        let s = i.step(1e-3);
        i.ok(s, "fmi2DoStep");
    }
    i.real_bits()
}

/// The trajectory every restored run must reproduce: 5 steps from defaults.
fn reference(fmu: &'static Fmu) -> Vec<u64> {
    let mut i = stepped(fmu, 0);
    finish(&mut i, ms::STEP_COMPLETE)
}

/// A rejected call in `i` changed no data; restoring `st` and continuing
/// gives the reference trajectory bit for bit.
fn check_rejection_changes_nothing(
    i: &mut Inst,
    before: &[u8],
    st: abi::fmi2FMUstate,
    state: u8,
    reference: &[u64],
) -> Result<(), String> {
    let after = i.snapshot();
    if abi::machine_state_of(&after) != ms::ERROR {
        return Err(format!(
            "not in the error state after fmi2Error but in {}",
            ms::NAMES[abi::machine_state_of(&after) as usize]
        ));
    }
    if abi::data_of(&after) != abi::data_of(before) {
        return Err("the rejected call changed the instance's data".into());
    }
    if !ok_status(i.set_state(st)) {
        return Err(format!("fmi2SetFMUstate failed: {:?}", i.lines()));
    }
    if i.machine_state() != state {
        return Err("fmi2SetFMUstate did not restore the machine state".into());
    }
    let bits = finish(i, state);
    if bits != reference {
        return Err("the continued run is not bit-identical to the uninterrupted one".into());
    }
    Ok(())
}

#[test]
fn non_finite_values_are_rejected_and_change_nothing() {
    let bad = [
        f64::NAN,
        -f64::NAN,
        f64::from_bits(0x7ff0_0000_0000_0001), // signalling NaN
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    let mut failures = Vec::new();
    for fmu in abi::fmus() {
        let reference = reference(fmu);
        let reals: Vec<_> = fmu
            .select(|v| {
                matches!(v.var_type, VarType::Real { .. })
                    && matches!(v.causality, Causality::Input | Causality::Parameter)
                    && v.variability != Variability::Constant
            })
            .collect();
        for &state in &[ms::INSTANTIATED, ms::INITIALIZATION_MODE, ms::STEP_COMPLETE] {
            for v in &reals {
                let settable_here = v.causality == Causality::Input
                    || v.variability == Variability::Tunable
                    || state != ms::STEP_COMPLETE;
                if !settable_here {
                    continue;
                }
                for (k, &x) in bad.iter().enumerate() {
                    let mut i = match state {
                        ms::INSTANTIATED => instantiated(fmu),
                        ms::INITIALIZATION_MODE => init_mode(fmu),
                        _ => stepped(fmu, 2),
                    };
                    let (s, st) = i.get_state();
                    i.ok(s, "fmi2GetFMUstate");
                    let before = i.snapshot();
                    i.clear_log();
                    // alone, and (every other value) after a valid value in one call
                    let s = if k % 2 == 0 {
                        i.set_reals(&[v.value_reference], &[x])
                    } else {
                        let other = reals
                            .iter()
                            .find(|o| {
                                o.value_reference != v.value_reference && o.causality == v.causality
                            })
                            .unwrap_or(v);
                        let good = abi::start(other).unwrap_or(0.0);
                        i.set_reals(
                            &[other.value_reference, v.value_reference],
                            &[good * 0.5 + 0.25, x],
                        )
                    };
                    tried();
                    let ctx = format!(
                        "{}: {} = {x} in {}",
                        fmu.id,
                        v.name,
                        ms::NAMES[state as usize]
                    );
                    if s != ERROR {
                        failures.push(format!("{ctx}: returned {}", status_name(s)));
                    } else if let Err(e) = one_clear_line(&i, "fmi2SetReal", &v.name, Some(x)) {
                        failures.push(format!("{ctx}: {e}"));
                    } else if let Err(e) =
                        check_rejection_changes_nothing(&mut i, &before, st, state, &reference)
                    {
                        failures.push(format!("{ctx}: {e}"));
                    }
                    let mut st = st;
                    i.free_state(&mut st);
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
    eprintln!("non-finite values: {} cases", TRIED.load(Ordering::Relaxed));
}

/// What a run with a (finite) strange value did.
fn judge_run(i: &mut Inst, steps: usize) -> Result<&'static str, String> {
    let s = i.exit_init();
    if s == FATAL {
        return Err("fmi2ExitInitializationMode returned fmi2Fatal".into());
    }
    if !ok_status(s) {
        if s != ERROR || i.error_lines().len() != 1 {
            return Err(format!(
                "fmi2ExitInitializationMode: {}; log {:?}",
                status_name(s),
                i.lines()
            ));
        }
        // outputs after a failed initialization: see
        // failed_initialization_changes_no_data (a known bug)
        return Ok("rejected at initialization");
    }
    outputs_finite(i).map_err(|e| format!("fmi2ExitInitializationMode OK but {e}"))?;
    for _ in 0..steps {
        let s = i.step(1e-3);
        if ok_status(s) {
            outputs_finite(i).map_err(|e| format!("fmi2DoStep OK at t = {} but {e}", i.t))?;
        } else if s == ERROR || s == abi::DISCARD {
            let lines = i.error_lines();
            if lines.is_empty() && s == ERROR {
                return Err("fmi2DoStep error without a log line".into());
            }
            outputs_finite(i).map_err(|e| format!("after a failed step: {e}"))?;
            return Ok("rejected by a step");
        } else {
            return Err(format!("fmi2DoStep returned {}", status_name(s)));
        }
    }
    Ok("ran")
}

#[test]
fn huge_and_denormal_values_are_judged_by_what_they_do() {
    let values = [
        1e300,
        -1e300,
        5e-324,
        -5e-324,
        f64::MIN_POSITIVE / 4.0,
        1e-300,
    ];
    let mut failures = Vec::new();
    let mut n = 0;
    let mut outcomes = std::collections::BTreeMap::new();
    for fmu in abi::fmus() {
        let res = abi::with_timeout(120.0, "huge/denormal values", move || {
            let mut failures = Vec::new();
            let mut outcomes = Vec::new();
            let mut n = 0;
            for v in fmu.select(|v| {
                matches!(v.var_type, VarType::Real { .. })
                    && matches!(v.causality, Causality::Input | Causality::Parameter)
                    && v.variability != Variability::Constant
            }) {
                for &x in &values {
                    let mut i = init_mode(fmu);
                    let s = i.set_reals(&[v.value_reference], &[x]);
                    n += 1;
                    let ctx = format!("{}: {} = {x:e}", fmu.id, v.name);
                    let (min, max) = match v.var_type {
                        VarType::Real { min, max, .. } => (min, max),
                        _ => (None, None),
                    };
                    let outside = min.is_some_and(|m| x <= m) || max.is_some_and(|m| x >= m);
                    if s == ERROR && outside {
                        // outside the declared range (an open end is on the bound)
                        let m = i.error_lines().first().map(|l| l.message.clone());
                        if !m.as_ref().is_some_and(|m| {
                            m.starts_with("fmi2SetReal:")
                                && m.contains(&v.name)
                                && m.contains("must be")
                                && m.contains("nothing was set")
                        }) {
                            failures
                                .push(format!("{ctx}: refused without naming the range: {m:?}"));
                        }
                        outcomes.push("refused by fmi2SetReal (declared range)");
                        continue;
                    }
                    if s != OK {
                        failures.push(format!(
                            "{ctx}: a finite value inside its declared range must be accepted, got {} {:?}",
                            status_name(s),
                            i.lines()
                        ));
                        continue;
                    }
                    match judge_run(&mut i, 5) {
                        Ok(what) => {
                            if v.causality == Causality::Input && x.abs() < 1e-200 && what != "ran"
                            {
                                failures.push(format!(
                                    "{ctx}: a denormal input must step fine, but was {what}: {:?}",
                                    i.error_lines()
                                ));
                            }
                            outcomes.push(what);
                        }
                        Err(e) => failures.push(format!("{ctx}: {e}")),
                    }
                }
            }
            (failures, outcomes, n)
        });
        failures.extend(res.0);
        for o in res.1 {
            *outcomes.entry(o).or_insert(0) += 1;
        }
        n += res.2;
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    eprintln!("huge/denormal values: {n} cases, outcomes {outcomes:?}");
}

/// A huge but finite input is accepted by fmi2SetReal; the outputs read
/// afterwards (qdd depends on the inputs directly) must still be finite, and
/// the next step must be OK with finite outputs or an error.
#[test]
fn huge_inputs_never_give_non_finite_outputs() {
    let mut failures = Vec::new();
    for fmu in abi::fmus() {
        for v in fmu
            .inputs()
            .into_iter()
            .filter(|v| matches!(v.var_type, VarType::Real { .. }))
        {
            for x in [f64::MAX, -f64::MAX, 1e300, -1e300, 1e200] {
                let mut i = stepped(fmu, 2);
                let s = i.set_reals(&[v.value_reference], &[x]);
                if !ok_status(s) {
                    continue; // rejecting it is fine too
                }
                if let Err(e) = outputs_finite(&i) {
                    failures.push(format!("{}: {} = {x:e} accepted, then {e}", fmu.id, v.name));
                    continue;
                }
                let s = i.step(1e-3);
                if ok_status(s) {
                    if let Err(e) = outputs_finite(&i) {
                        failures.push(format!("{}: {} = {x:e}: step OK, then {e}", fmu.id, v.name));
                    }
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
}

/// A failed fmi2ExitInitializationMode must leave the data as they were
/// (FmuModel contract; issue: outputs never non-finite).
#[test]
fn failed_initialization_changes_no_data() {
    let cases: &[(&str, &str, f64)] = &[
        ("ContinuumSpaceRobot", "qd_start[1]", 1e300),
        ("ContinuumSpaceRobot", "seg.l", 5e-324),
        ("ContinuumSpaceRobot", "rod.Ixx", 1e300),
    ];
    let mut failures = Vec::new();
    for fmu in abi::fmus() {
        for &(_, name, x) in cases.iter().filter(|c| c.0 == fmu.id) {
            let i = init_mode(fmu);
            i.ok(i.set_by_name(name, x), "set");
            let before = i.snapshot();
            let s = i.exit_init();
            if ok_status(s) {
                continue;
            }
            let msg = i.error_lines().first().map(|l| l.message.clone());
            if abi::data_of(&i.snapshot()) != abi::data_of(&before) {
                failures.push(format!(
                    "{name} = {x}: fmi2ExitInitializationMode failed ({msg:?}) and changed data"
                ));
            }
            if let Err(e) = outputs_finite(&i) {
                failures.push(format!(
                    "{name} = {x}: after the failed initialization ({msg:?}): {e}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A parameter value out of its domain is refused with fmi2Error and one line
/// naming the parameter and the value: by fmi2Set* when the value is outside
/// the parameter's declared range (the line also names the range), else by
/// fmi2ExitInitializationMode (checks across parameters). No data changed,
/// and after restoring the saved state and fixing nothing the run is the
/// reference one.
fn check_out_of_domain(
    fmu: &'static Fmu,
    name: &str,
    x: f64,
    reference: &[u64],
) -> Result<(), String> {
    let mut i = init_mode(fmu);
    let (s, mut st) = i.get_state();
    i.ok(s, "fmi2GetFMUstate");
    let before = i.snapshot();
    i.clear_log();
    let s = i.set_by_name(name, x);
    if s == ERROR {
        let func = i
            .error_lines()
            .first()
            .map(|l| l.message.clone())
            .unwrap_or_default();
        let func = func.split(':').next().unwrap_or("").to_string();
        if !func.starts_with("fmi2Set") {
            return Err(format!(
                "fmi2Set* returned fmi2Error but logged {:?}",
                i.lines()
            ));
        }
        one_clear_line(&i, &func, name, Some(x))?;
        let m = &i.error_lines()[0].message;
        if !m.contains("must be") || !m.contains("nothing was set") {
            return Err(format!("the line does not name the range: {m:?}"));
        }
        let r = check_rejection_changes_nothing(
            &mut i,
            &before,
            st,
            ms::INITIALIZATION_MODE,
            reference,
        );
        i.free_state(&mut st);
        return r;
    }
    if !ok_status(s) {
        return Err(format!(
            "fmi2Set* returned {}: {:?}",
            status_name(s),
            i.lines()
        ));
    }
    let before = i.snapshot();
    i.clear_log();
    let s = i.exit_init();
    if s != ERROR {
        return Err(format!(
            "fmi2ExitInitializationMode returned {}",
            status_name(s)
        ));
    }
    one_clear_line(&i, "fmi2ExitInitializationMode", name, Some(x))?;
    let after = i.snapshot();
    if abi::data_of(&after) != abi::data_of(&before) {
        return Err("the failed initialization changed data".into());
    }
    let r = check_rejection_changes_nothing(&mut i, &after, st, ms::INITIALIZATION_MODE, reference);
    i.free_state(&mut st);
    r
}

/// Generic: every Integer (and Real) parameter with a declared min/max, set
/// just outside it.
#[test]
fn parameters_outside_their_declared_range_are_rejected() {
    let mut failures = Vec::new();
    let mut n = 0;
    for fmu in abi::fmus() {
        let reference = reference(fmu);
        for v in fmu.parameters() {
            let (min, max) = match v.var_type {
                VarType::Integer { min, max, .. } | VarType::Enumeration { min, max, .. } => {
                    (min.map(|m| m as f64), max.map(|m| m as f64))
                }
                VarType::Real { min, max, .. } => (min, max),
                VarType::Boolean { .. } => (None, None),
            };
            let step = if matches!(
                v.var_type,
                VarType::Integer { .. } | VarType::Enumeration { .. }
            ) {
                1.0
            } else {
                1e-6
            };
            let mut cases = Vec::new();
            if let Some(m) = min.filter(|m| *m > i32::MIN as f64) {
                cases.push(m - step);
                if matches!(
                    v.var_type,
                    VarType::Integer { .. } | VarType::Enumeration { .. }
                ) {
                    cases.push(i32::MIN as f64);
                }
            }
            if let Some(m) = max.filter(|m| *m < i32::MAX as f64) {
                cases.push(m + step);
                if matches!(
                    v.var_type,
                    VarType::Integer { .. } | VarType::Enumeration { .. }
                ) {
                    cases.push(i32::MAX as f64);
                }
            }
            for x in cases {
                n += 1;
                if let Err(e) = check_out_of_domain(fmu, &v.name, x, &reference) {
                    failures.push(format!("{}: {} = {x}: {e}", fmu.id, v.name));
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
    eprintln!("declared ranges: {n} cases");
}

/// The physical domains the issue names, by FMU and parameter name.
/// Entries for a variable an FMU does not have are reported as skipped.
const DOMAIN_CASES: &[(&str, &str, &[f64])] = &[
    ("ContinuumSpaceRobot", "base.m", &[0.0, -1.0, -1e300]),
    ("ContinuumSpaceRobot", "disc.m", &[0.0, -1e-3]),
    ("ContinuumSpaceRobot", "base.I[1]", &[0.0, -1.0]),
    ("ContinuumSpaceRobot", "base.I[3]", &[0.0]),
    ("ContinuumSpaceRobot", "disc.I[2]", &[0.0]),
    ("ContinuumSpaceRobot", "rod.Ir[1]", &[0.0]),
    ("ContinuumSpaceRobot", "seg.l", &[0.0, -0.1]),
    ("ContinuumSpaceRobot", "rod.rho", &[0.0, -1.0]),
    ("ContinuumSpaceRobot", "rod.E", &[0.0, -1.0]),
    ("ContinuumSpaceRobot", "rod.A", &[0.0]),
    ("ContinuumSpaceRobot", "rod.Ixx", &[0.0]),
    ("ContinuumSpaceRobot", "rod.n", &[0.0, 101.0, -1.0]),
    ("ContinuumSpaceRobot", "disc.n", &[0.0, 101.0]),
    ("ContinuumSpaceRobot", "solver", &[0.0, 5.0, -1.0]),
    ("ContinuumSpaceRobot", "h_max", &[0.0, -1e-3, -1e300]),
    ("ContinuumSpaceRobot", "tol", &[0.0, -1e-8, 1.0, 2.0]),
    ("ContinuumSpaceRobot", "theta_reg", &[-1e-3]),
    ("ContinuumSpaceRobot", "q_start[2]", &[-0.1]),
    ("ExplicitTimeController", "plan.m", &[0.0, 0.5, -0.1, 1.0]),
    ("ExplicitTimeController", "ctrl.m", &[0.0, 0.5, -0.1, 1.0]),
    ("ExplicitTimeController", "plan.Tp", &[0.0, -1.0]),
    ("ExplicitTimeController", "ctrl.Tc", &[0.0, -1.0]),
];

#[test]
fn parameters_outside_their_physical_domain_are_rejected() {
    let mut failures = Vec::new();
    let mut skipped = Vec::new();
    let mut n = 0;
    for fmu in abi::fmus() {
        let reference = reference(fmu);
        for &(id, name, values) in DOMAIN_CASES.iter().filter(|c| c.0 == fmu.id) {
            if fmu.var(name).is_none() {
                skipped.push(format!("{id}: {name}"));
                continue;
            }
            for &x in values {
                n += 1;
                if let Err(e) = check_out_of_domain(fmu, name, x, &reference) {
                    failures.push(format!("{id}: {name} = {x}: {e}"));
                }
            }
        }
    }
    if !skipped.is_empty() {
        eprintln!("note: no such variable, skipped: {skipped:?}");
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    eprintln!("physical domains: {n} cases");
}

/// Controller goal quaternion (when the controller exists): a non-unit goal
/// quaternion is a warning and is normalized, a zero one is an error, a goal
/// position out of the arm's reach is an error. Found by name: four Real
/// parameters whose names contain "goal" and "quat", three with "goal" and
/// ".r[" (or "pos").
#[test]
fn controller_goal_checks() {
    for fmu in abi::fmus() {
        let quat: Vec<_> = fmu
            .parameters()
            .into_iter()
            .filter(|v| v.name.contains("goal") && v.name.contains("quat"))
            .collect();
        let pos: Vec<_> = fmu
            .parameters()
            .into_iter()
            .filter(|v| {
                v.name.contains("goal") && (v.name.contains(".r[") || v.name.contains("pos"))
            })
            .collect();
        if quat.len() == 4 {
            let reference = reference(fmu);
            // non-unit: accepted with a warning
            let i = init_mode(fmu);
            let mut s = OK;
            for (k, v) in quat.iter().enumerate() {
                s = s.max(i.set_var(v, [2.0, 0.0, 0.0, 0.0][k]));
            }
            assert!(
                ok_status(s),
                "{}: setting a non-unit goal quaternion: {:?}",
                fmu.id,
                i.lines()
            );
            let s = i.exit_init();
            assert_eq!(
                s,
                abi::WARNING,
                "{}: a non-unit goal quaternion must give fmi2Warning: {:?}",
                fmu.id,
                i.lines()
            );
            assert!(
                i.lines().iter().any(|l| l.message.contains("quat")),
                "{:?}",
                i.lines()
            );
            // zero: error
            let i = init_mode(fmu);
            for v in &quat {
                i.ok(i.set_var(v, 0.0), "set goal quaternion");
            }
            assert_eq!(
                i.exit_init(),
                ERROR,
                "{}: a zero goal quaternion must be an error",
                fmu.id
            );
            assert_eq!(i.error_lines().len(), 1, "{:?}", i.lines());
            let _ = reference;
        } else if fmu.id.contains("Controller") {
            eprintln!("note: {}: no goal quaternion parameters found (names containing 'goal' and 'quat'); skipped", fmu.id);
        }
        if pos.len() == 3 {
            let i = init_mode(fmu);
            for v in &pos {
                i.ok(i.set_var(v, 1e3), "set goal position");
            }
            assert_eq!(
                i.exit_init(),
                ERROR,
                "{}: a goal 1 km away must be an error: {:?}",
                fmu.id,
                i.lines()
            );
            assert_eq!(i.error_lines().len(), 1, "{:?}", i.lines());
        } else if fmu.id.contains("Controller") {
            eprintln!(
                "note: {}: no goal position parameters found; skipped",
                fmu.id
            );
        }
    }
}

#[test]
fn bad_step_sizes_and_communication_points() {
    let mut failures = Vec::new();
    let mut n = 0;
    for fmu in abi::fmus() {
        let reference = reference(fmu);
        // rejected arguments: (t offset from the expected point, h, what the log names)
        let cases: &[(f64, f64, &str, f64)] = &[
            (0.0, 0.0, "communicationStepSize", 0.0),
            (0.0, -0.0, "communicationStepSize", 0.0),
            (0.0, -1e-3, "communicationStepSize", -1e-3),
            (0.0, f64::NAN, "communicationStepSize", f64::NAN),
            (0.0, f64::INFINITY, "communicationStepSize", f64::INFINITY),
            (
                0.0,
                f64::NEG_INFINITY,
                "communicationStepSize",
                f64::NEG_INFINITY,
            ),
            (1e-3, 1e-3, "currentCommunicationPoint", f64::NAN),
            (-1e-3, 1e-3, "currentCommunicationPoint", f64::NAN),
            (1e-6, 1e-3, "currentCommunicationPoint", f64::NAN),
            (f64::NAN, 1e-3, "currentCommunicationPoint", f64::NAN),
            (f64::INFINITY, 1e-3, "currentCommunicationPoint", f64::NAN),
        ];
        for &(dt, h, what, shown) in cases {
            n += 1;
            let mut i = stepped(fmu, 2);
            let (s, mut st) = i.get_state();
            i.ok(s, "fmi2GetFMUstate");
            let before = i.snapshot();
            i.clear_log();
            let t = i.t + dt;
            let s = i.do_step_raw(t, h);
            let ctx = format!("{}: fmi2DoStep(t = expected + {dt}, h = {h})", fmu.id);
            let shown = if what == "currentCommunicationPoint" {
                t
            } else {
                shown
            };
            if s != ERROR {
                failures.push(format!("{ctx}: returned {}", status_name(s)));
            } else if let Err(e) = one_clear_line(&i, "fmi2DoStep", what, Some(shown)) {
                failures.push(format!("{ctx}: {e}"));
            } else if let Err(e) =
                check_rejection_changes_nothing(&mut i, &before, st, ms::STEP_COMPLETE, &reference)
            {
                failures.push(format!("{ctx}: {e}"));
            }
            i.free_state(&mut st);
        }
        // a tiny step is fine and advances the time by exactly that
        n += 1;
        let mut i = stepped(fmu, 2);
        let t0 = i.t;
        let s = i.step(1e-12);
        if !ok_status(s) {
            failures.push(format!(
                "{}: fmi2DoStep(h = 1e-12): {} {:?}",
                fmu.id,
                status_name(s),
                i.lines()
            ));
        } else {
            let mut v = f64::NAN;
            unsafe { (fmu.fns().fmi2GetRealStatus)(i.c, abi::LAST_SUCCESSFUL_TIME, &mut v) };
            if v != t0 + 1e-12 {
                failures.push(format!(
                    "{}: after a 1e-12 step fmi2LastSuccessfulTime = {v}",
                    fmu.id
                ));
            }
            if let Err(e) = outputs_finite(&i) {
                failures.push(format!("{}: after a 1e-12 step: {e}", fmu.id));
            }
        }
        // a step of 1e6 s: more than the internal step limit allows -> discarded, quickly
        for solver in [None, Some(1.0), Some(2.0)] {
            if solver.is_some() && fmu.var("solver").is_none() {
                continue;
            }
            n += 1;
            let params: Vec<(&str, f64)> = solver.map(|s| ("solver", s)).into_iter().collect();
            let mut i = fmu.initialized("huge", &params);
            let t = std::time::Instant::now();
            let s = i.step(1e6);
            let dt = t.elapsed().as_secs_f64();
            let ctx = format!("{}: fmi2DoStep(h = 1e6) with solver {solver:?}", fmu.id);
            // the plant cannot do it (discard); the controller refuses it
            let plant = fmu.var("solver").is_some();
            let want = if plant { abi::DISCARD } else { ERROR };
            let logged = i.lines().iter().filter(|l| l.status == want).count();
            if s != want {
                failures.push(format!("{ctx}: returned {}", status_name(s)));
            } else if logged != 1 {
                failures.push(format!("{ctx}: log {:?}", i.lines()));
            }
            if dt > 2.0 {
                failures.push(format!("{ctx}: took {dt} s"));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    eprintln!("step sizes / communication points: {n} cases");
}

/// The adaptive solver refuses an over-long step as quickly as the fixed-step
/// ones (whose limit check happens before integrating).
#[test]
fn adaptive_step_over_the_limit_fails_fast() {
    for fmu in abi::fmus().iter().filter(|f| f.var("solver").is_some()) {
        let mut i = fmu.initialized("huge", &[("solver", 3.0)]);
        let t = std::time::Instant::now();
        let s = abi::with_timeout(120.0, "adaptive 1e6 step", {
            let c = i.c as usize;
            let f = *fmu.fns();
            move || unsafe { (f.fmi2DoStep)(c as abi::fmi2Component, 0.0, 1e6, 1) }
        });
        let dt = t.elapsed().as_secs_f64();
        i.t = 0.0;
        assert_eq!(s, abi::DISCARD);
        assert!(
            dt < 2.0,
            "{}: an over-long adaptive step took {dt} s to be refused",
            fmu.id
        );
    }
}

/// Euler: a step that diverges is discarded (the instance is then in
/// stepFailed), `fmi2LastSuccessfulTime` is the failed step's start, the
/// outputs stay finite and the log says why.
#[test]
fn divergence_is_never_ok() {
    let mut ran = 0;
    for fmu in abi::fmus() {
        let (Some(_), Some(_)) = (fmu.var("solver"), fmu.var("h_max")) else {
            continue;
        };
        let real_inputs: Vec<u32> = fmu
            .inputs()
            .iter()
            .filter(|v| matches!(v.var_type, VarType::Real { .. }) && v.name.starts_with("tau"))
            .map(|v| v.value_reference)
            .collect();
        for (torque, h_max, h) in [
            (1e6, 1e-2, 1e-2),
            (1e6, 1e-2, 1e-3),
            (0.0, 1e-2, 1e-2),
            (1e6, 1e-3, 1e-2),
        ] {
            let mut i = fmu.initialized("diverge", &[("solver", 1.0), ("h_max", h_max)]);
            i.ok(
                i.set_reals(&real_inputs, &vec![torque; real_inputs.len()]),
                "set torques",
            );
            let mut failed = None;
            for k in 0..2000 {
                let s = i.step(h);
                outputs_finite(&i).unwrap_or_else(|e| panic!("{}: step {k}: {e}", fmu.id));
                if !ok_status(s) {
                    failed = Some((k, s));
                    break;
                }
            }
            ran += 1;
            let ctx = format!("{}: Euler, torque {torque}, h_max {h_max}, h {h}", fmu.id);
            let (k, s) = failed.unwrap_or_else(|| panic!("{ctx}: 2000 steps all fmi2OK"));
            assert!(
                s == abi::DISCARD,
                "{ctx}: step {k} returned {}",
                status_name(s)
            );
            let mut last = f64::NAN;
            let st =
                unsafe { (fmu.fns().fmi2GetRealStatus)(i.c, abi::LAST_SUCCESSFUL_TIME, &mut last) };
            assert_eq!(st, OK, "{ctx}: fmi2GetRealStatus");
            assert_eq!(last, i.t, "{ctx}: last successful time");
            let lines: Vec<_> = i
                .lines()
                .into_iter()
                .filter(|l| l.status == abi::DISCARD)
                .collect();
            assert_eq!(lines.len(), 1, "{ctx}: {lines:?}");
            assert!(
                lines[0].message.starts_with("fmi2DoStep:")
                    && (lines[0].message.contains("diverged")
                        || lines[0].message.contains("non-finite")
                        || lines[0].message.contains("dynamics failed")),
                "{ctx}: the log does not say why: {:?}",
                lines[0].message
            );
            eprintln!(
                "{ctx}: step {k} -> {}: {}",
                status_name(s),
                lines[0].message
            );
            assert_eq!(
                i.do_step_raw(i.t, h),
                ERROR,
                "{ctx}: stepping on after the error"
            );
        }
        // adaptive: the step size collapses when t cannot resolve it (start
        // time 1e13 s: 16 eps t = 0.036 s > h_max)
        let mut i = fmu.instantiate("collapse");
        let s = i.setup(1e13);
        i.ok(s, "fmi2SetupExperiment");
        i.ok(i.enter_init(), "enter");
        i.ok(i.set_by_name("solver", 3.0), "solver");
        i.ok(i.exit_init(), "exit");
        let s = i.step(1e-2);
        assert_eq!(
            s,
            abi::DISCARD,
            "{}: adaptive at t = 1e13: {}",
            fmu.id,
            status_name(s)
        );
        let lines: Vec<_> = i
            .lines()
            .into_iter()
            .filter(|l| l.status == abi::DISCARD)
            .collect();
        assert!(
            lines.len() == 1 && lines[0].message.contains("collapse"),
            "{lines:?}"
        );
        outputs_finite(&i).unwrap();
        eprintln!("{}: adaptive at t = 1e13: {}", fmu.id, lines[0].message);
        ran += 1;
    }
    eprintln!("divergence: {ran} runs");
}

/// The adaptive solver's too-many-steps under a tiny tolerance and a huge
/// torque is reported the same way (an error with the reason), not OK.
/// Slow (about a minute per case): run by hand with `--ignored`.
#[test]
#[ignore = "slow (~75 s): adaptive solver, tol = 1e-15, 1e6 N.m"]
fn adaptive_too_many_steps_is_an_error() {
    for fmu in abi::fmus().iter().filter(|f| f.var("solver").is_some()) {
        let mut i = fmu.initialized("tiny-tol", &[("solver", 3.0), ("tol", 1e-15)]);
        let tau: Vec<u32> = (1..=6).map(|k| fmu.vr(&format!("tau[{k}]"))).collect();
        i.ok(i.set_reals(&tau, &[1e6; 6]), "tau");
        let s = i.step(1e-2);
        assert_eq!(s, ERROR);
        let lines = i.error_lines();
        assert!(lines[0].message.contains("internal step"), "{lines:?}");
        outputs_finite(&i).unwrap();
    }
}

/// An FMU state pointer that was not made by this FMU, and a state of
/// another FMU, are rejected without change.
#[test]
fn foreign_fmu_state_pointers() {
    for fmu in abi::fmus() {
        let i = stepped(fmu, 1);
        let before = i.snapshot();
        let garbage = Box::new([0u64; 32]);
        let p = garbage.as_ptr() as abi::fmi2FMUstate;
        assert_eq!(i.set_state(p), ERROR);
        assert_eq!(i.error_lines().len(), 1);
        assert_eq!(abi::data_of(&i.snapshot()), abi::data_of(&before));
        assert_eq!(i.set_state(std::ptr::null_mut()), ERROR);
        // corrupted serialized bytes: every 7th byte flipped in turn
        let i = stepped(fmu, 1);
        let bytes = i.snapshot();
        for k in (0..bytes.len()).step_by(7) {
            let mut b = bytes.clone();
            b[k] ^= 0x40;
            let (s, st) = i.deserialize_state(&b);
            assert_eq!(s, ERROR, "{}: byte {k} flipped was accepted", fmu.id);
            assert!(st.is_null());
            assert_eq!(i.machine_state(), ms::ERROR);
        }
        for cut in [0, 1, 8, bytes.len() / 2, bytes.len() - 1] {
            let (s, _) = i.deserialize_state(&bytes[..cut]);
            assert_eq!(s, ERROR, "{}: truncated to {cut} bytes", fmu.id);
        }
    }
}
