//! The log messages of every registry FMU as a plain logger receives them
//! through the C ABI (`tests/abi`: a non-variadic callback that reads only
//! the `message` argument):
//!
//! * the argument is the text itself, `%` written `%%` and `#` written `##`,
//!   with no variadic argument to read (text that comes from the caller,
//!   here an unknown log category full of `%` and `#`, arrives intact);
//! * every message of a call that returns `fmi2Error` ends with where the
//!   instance stands and how to go on, and the instance is then in the
//!   error state, from which `fmi2Reset` leads out;
//! * messages speak to users: no Rust `Debug` text (`Some(..)`, `None`,
//!   enum variant names), numbers in their shortest exact form (`1e300`).

mod abi;

use abi::{ms, Fmu, Inst, ERROR, OK};

/// The end of every message of a call that returns `fmi2Error` (the layer's
/// text, spelled out here on purpose).
const ERROR_STATE_NEXT: &str = "the instance is now in the error state; go on with fmi2SetFMUstate (a state saved earlier), fmi2Reset, or fmi2FreeInstance";

/// Texts that only Rust's `Debug` formatting produces.
const DEBUG_TEXT: [&str; 9] = [
    "Some(",
    "None",
    "SingularMass",
    "NonFinite",
    "StepSizeCollapse",
    "TooManySteps",
    "Rk4",
    "Adaptive",
    "00000000000000",
];

/// The one error line of the last call, checked against the contract;
/// returns its text.
fn one_error(i: &Inst, what: &str) -> String {
    let lines = i.error_lines();
    assert_eq!(lines.len(), 1, "{}: {what}: {lines:#?}", i.fmu.id);
    let l = &lines[0];
    assert!(l.format_ok, "{}: {what}: argument {:?}", i.fmu.id, l.raw);
    assert!(
        l.message.ends_with(ERROR_STATE_NEXT),
        "{}: {what}: the message does not say how to go on: {:?}",
        i.fmu.id,
        l.message
    );
    for bad in DEBUG_TEXT {
        assert!(
            !l.message.contains(bad),
            "{}: {what}: {bad:?} in {:?}",
            i.fmu.id,
            l.message
        );
    }
    l.message.clone()
}

/// After the error: the error state, and `fmi2Reset` leads out of it.
fn in_error_then_reset(i: &mut Inst, what: &str) {
    assert_eq!(i.machine_state(), ms::ERROR, "{}: {what}", i.fmu.id);
    assert_eq!(i.reset(), OK, "{}: {what}: fmi2Reset", i.fmu.id);
    assert_eq!(i.machine_state(), ms::INSTANTIATED, "{}: {what}", i.fmu.id);
    i.clear_log();
}

#[test]
fn a_plain_logger_gets_the_text_with_percent_and_hash_doubled() {
    for fmu in abi::fmus() {
        let mut i = fmu.instantiate("escape");
        let name = "100%_#r1#_%s%n%%_##";
        assert_eq!(i.set_debug_logging(true, &[name]), ERROR);
        let lines = i.error_lines();
        assert_eq!(lines.len(), 1, "{}: {lines:#?}", fmu.id);
        let l = &lines[0];
        assert!(
            l.raw.contains("\"100%%_##r1##_%%s%%n%%%%_####\""),
            "{}: argument {:?}",
            fmu.id,
            l.raw
        );
        assert!(l.format_ok, "{}: argument {:?}", fmu.id, l.raw);
        assert!(
            l.message.starts_with(&format!(
                "fmi2SetDebugLogging: unknown log category \"{name}\""
            )),
            "{}: {:?}",
            fmu.id,
            l.message
        );
        one_error(&i, "unknown log category");
        in_error_then_reset(&mut i, "unknown log category");
    }
}

/// Misuses of every kind: each is one error line that ends with how to go on.
#[test]
fn every_error_says_where_the_instance_stands_and_how_to_go_on() {
    for fmu in abi::fmus() {
        let mut i = fmu.instantiate("misuse");
        let real = fmu.all_reals()[0];

        assert_eq!(i.do_step_raw(0.0, 1e-3), ERROR);
        let m = one_error(&i, "fmi2DoStep in instantiated");
        assert!(
            m.starts_with("fmi2DoStep: not allowed in state instantiated, only in stepComplete"),
            "{}: {m:?}",
            fmu.id
        );
        in_error_then_reset(&mut i, "fmi2DoStep in instantiated");

        assert_eq!(i.exit_init(), ERROR);
        let m = one_error(&i, "fmi2ExitInitializationMode in instantiated");
        assert!(
            m.contains("only in initializationMode"),
            "{}: {m:?}",
            fmu.id
        );
        in_error_then_reset(&mut i, "fmi2ExitInitializationMode in instantiated");

        let (s, _) = i.get_reals(&[999_999]);
        assert_eq!(s, ERROR);
        one_error(&i, "unknown value reference");
        in_error_then_reset(&mut i, "unknown value reference");

        let input = fmu
            .inputs()
            .into_iter()
            .find(|v| matches!(v.var_type, model_description::VarType::Real { .. }))
            .map(|v| v.value_reference)
            .unwrap_or(real);
        assert_eq!(i.set_reals(&[input], &[f64::NAN]), ERROR);
        let m = one_error(&i, "NaN input");
        assert!(m.contains("value NaN"), "{}: {m:?}", fmu.id);
        in_error_then_reset(&mut i, "NaN input");

        let s = unsafe { (fmu.fns().fmi2SetupExperiment)(i.c, 1, 1e-300, 0.0, 1, -1e300) };
        assert_eq!(s, ERROR);
        let m = one_error(&i, "stopTime before startTime");
        assert!(m.contains("stopTime -1e300"), "{}: {m:?}", fmu.id);
        in_error_then_reset(&mut i, "stopTime before startTime");

        let mut i = fmu.initialized("stepping", &[]);
        assert_eq!(i.do_step_raw(0.5, 1e-3), ERROR);
        let m = one_error(&i, "wrong communication point");
        assert!(
            m.contains("currentCommunicationPoint 0.5 is not the end of the previous step 0"),
            "{}: {m:?}",
            fmu.id
        );
        in_error_then_reset(&mut i, "wrong communication point");
    }
}

/// The values in messages: `1e300` as such, in a parameter value that
/// `fmi2SetReal` refuses as outside its declared range (the line names it).
#[test]
fn model_messages_show_values_in_shortest_form() {
    let mut ran = 0;
    for fmu in abi::fmus() {
        for (name, value, needle) in [
            (
                "tol",
                1e300,
                "parameter tol = 1e300 must be in (0, 1); nothing was set",
            ),
            ("h_max", -1e-300, "parameter h_max = -1e-300 must be > 0"),
            (
                "ctrl.m",
                1e300,
                "parameter ctrl.m = 1e300 must be in (0, 0.5)",
            ),
        ] {
            if fmu.var(name).is_none() {
                continue;
            }
            let mut i = fmu.instantiate("values");
            assert_eq!(i.setup(0.0), OK);
            assert_eq!(i.enter_init(), OK);
            i.clear_log();
            assert_eq!(i.set_by_name(name, value), ERROR, "{}: {name}", fmu.id);
            let m = one_error(&i, name);
            assert!(m.starts_with("fmi2SetReal: "), "{}: {m:?}", fmu.id);
            assert!(m.contains(needle), "{}: {m:?}", fmu.id);
            in_error_then_reset(&mut i, name);
            ran += 1;
        }
    }
    assert!(ran >= 3, "only {ran} cases ran");
}

/// A plant step that diverges says what happened, at which time, with which
/// solver, and what to try.
#[test]
fn a_failed_plant_step_says_what_to_try() {
    let plants: Vec<&Fmu> = abi::fmus()
        .iter()
        .filter(|f| f.var("solver").is_some())
        .collect();
    assert!(!plants.is_empty());
    for fmu in plants {
        let mut i = fmu.initialized("diverge", &[("solver", 1.0), ("h_max", 1e-2)]);
        let tau: Vec<u32> = (1..=6).map(|k| fmu.vr(&format!("tau[{k}]"))).collect();
        assert_eq!(i.set_reals(&tau, &[1e6; 6]), OK);
        let mut failed = false;
        for _ in 0..2000 {
            if i.step(1e-2) != OK {
                failed = true;
                break;
            }
        }
        assert!(
            failed,
            "{}: 2000 steps of Euler at 1e6 N m did not fail",
            fmu.id
        );
        let lines: Vec<_> = i
            .lines()
            .into_iter()
            .filter(|l| l.status == abi::DISCARD)
            .collect();
        assert_eq!(lines.len(), 1, "{}: {lines:#?}", fmu.id);
        assert!(
            lines[0].format_ok,
            "{}: argument {:?}",
            fmu.id, lines[0].raw
        );
        let m = lines[0].message.clone();
        eprintln!("{}: {m}", fmu.id);
        for needle in [
            "fmi2DoStep: the step from t = ",
            " over h = 0.01 was discarded: ",
            "diverged",
            "explicit Euler (solver = 1) at h_max = 0.01 s",
            "try a smaller h_max",
            "check the inputs tau and d",
            "the instance is now in the stepFailed state",
        ] {
            assert!(m.contains(needle), "{}: {needle:?} not in {m:?}", fmu.id);
        }
        assert_eq!(i.machine_state(), ms::STEP_FAILED, "{}", fmu.id);
        assert_eq!(i.reset(), OK, "{}: fmi2Reset", fmu.id);
    }
}
