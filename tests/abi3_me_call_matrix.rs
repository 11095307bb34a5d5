//! FMI 3.0 Model Exchange through the C ABI of the built binary, on an
//! instance of `fmi3InstantiateModelExchange` of every FMU with
//! `<ModelExchange>` (the plant with 19 continuous states, the
//! discrete-time controller with none):
//!
//! * every FMI 3.0 function in every reachable state (instantiated,
//!   initializationMode, eventMode, continuousTimeMode, terminated, error),
//!   the status, the one error line and the state afterwards checked
//!   against the function's allowed states (`tests/abi3/matrix.rs`, shared
//!   with the Co-Simulation matrix); the Co-Simulation functions are
//!   refused with a line in every state;
//! * bad values: NaN and infinite states (the error names the state),
//!   wrong lengths, NULL arrays and NULL outputs;
//! * the controller's time events: `nextEventTime` is
//!   `startTime + (k+1) ctrl.Ts` exactly over 100 samples.

mod abi3;

use std::ptr::null_mut;

use abi3::matrix::{self, ME_ONLY};
use abi3::*;

/// The FMUs with a Model Exchange interface (both).
fn me_fmus() -> Vec<&'static Fmu> {
    let v: Vec<&'static Fmu> = fmus()
        .iter()
        .filter(|f| f.desc.model_exchange.is_some())
        .collect();
    assert_eq!(v.len(), 2, "both FMUs have <ModelExchange>");
    v
}

/// The plant: the FMU with 19 continuous states.
fn plant() -> &'static Fmu {
    let p = me_fmus().into_iter().find(|f| f.nx() == 19);
    p.expect("an FMU with 19 continuous states")
}

/// Continuous-time mode after three explicit-Euler steps of 0.1 ms.
fn integrated(fmu: &Fmu) -> Inst<'_> {
    let mut i = fmu.me_continuous("me-matrix");
    i.euler(1e-4, 3, |_| (vec![], vec![]));
    i
}

fn reach(fmu: &Fmu, state: u8) -> Inst<'_> {
    match state {
        INSTANTIATED => fmu.instantiate_me("me-matrix"),
        INITIALIZATION_MODE => {
            let i = fmu.instantiate_me("me-matrix");
            i.ok(i.enter_init(0.0), "fmi3EnterInitializationMode");
            i.set_inputs();
            i
        }
        EVENT_MODE => fmu.me_event_mode("me-matrix", 0.0),
        CONTINUOUS_TIME_MODE => integrated(fmu),
        TERMINATED => {
            let i = integrated(fmu);
            i.ok(i.terminate(), "fmi3Terminate");
            i
        }
        ERROR_STATE => {
            let i = fmu.instantiate_me("me-matrix");
            assert_eq!(i.exit_init(), ERROR);
            i
        }
        _ => unreachable!(),
    }
}

#[test]
fn every_fmi3_function_in_every_reachable_model_exchange_state() {
    assert_eq!(FUNCTION_NAMES.len(), 75);
    assert!(ME_ONLY.iter().all(|f| FUNCTION_NAMES.contains(f)));
    for fmu in me_fmus() {
        let helper = fmu.me_event_mode("helper", 0.0);
        let checked = matrix::check_every_function(fmu, true, |s| reach(fmu, s), &helper);
        assert_eq!(checked, 70 * 6, "{}", fmu.id);
    }
}

/// The one error line of the last call: it names `f` and ends as every
/// error line does.
fn one_error(i: &Inst, f: &str) -> String {
    let errs = i.errors();
    assert_eq!(errs.len(), 1, "{}: {f}: {errs:?}", i.fmu.id);
    assert!(errs[0].starts_with(&format!("{f}: ")), "{errs:?}");
    assert!(errs[0].ends_with(ERROR_STATE_NEXT3), "{errs:?}");
    errs[0].clone()
}

#[test]
fn non_finite_states_are_errors_that_name_the_state() {
    let fmu = plant();
    for (k, bad) in [(0, f64::NAN), (7, f64::INFINITY), (18, f64::NEG_INFINITY)] {
        let i = fmu.me_continuous("bad-state");
        let (s, mut x) = i.states();
        i.ok(s, "fmi3GetContinuousStates");
        x[k] = bad;
        i.clear_log();
        assert_eq!(i.set_states(&x), ERROR);
        let m = one_error(&i, "fmi3SetContinuousStates");
        let name = &fmu.desc.variables[fmu.desc.model_structure.states[k] - 1].name;
        assert!(
            m.contains(&format!("continuous state {} ('{name}')", k + 1)),
            "{m}"
        );
        assert_eq!(i.machine_state(), ERROR_STATE);
    }
}

/// A call of the bad-value cases: `(instance, array, length)`.
type ArrayCall = unsafe fn(&Inst, *mut f64, usize) -> Status;

/// The array functions of Model Exchange, the array as `*mut f64`.
fn array_calls() -> [(&'static str, ArrayCall); 5] {
    [
        ("fmi3SetContinuousStates", |i, x, n| {
            // SAFETY: a live instance; `x` has `n` elements or is NULL (the caller's word).
            unsafe { (i.f().fmi3SetContinuousStates)(i.c, x, n) }
        }),
        ("fmi3GetContinuousStates", |i, x, n| {
            // SAFETY: as above.
            unsafe { (i.f().fmi3GetContinuousStates)(i.c, x, n) }
        }),
        ("fmi3GetContinuousStateDerivatives", |i, x, n| {
            // SAFETY: as above.
            unsafe { (i.f().fmi3GetContinuousStateDerivatives)(i.c, x, n) }
        }),
        ("fmi3GetNominalsOfContinuousStates", |i, x, n| {
            // SAFETY: as above.
            unsafe { (i.f().fmi3GetNominalsOfContinuousStates)(i.c, x, n) }
        }),
        ("fmi3GetEventIndicators", |i, x, n| {
            // SAFETY: as above.
            unsafe { (i.f().fmi3GetEventIndicators)(i.c, x, n) }
        }),
    ]
}

/// The FMI 3.0 name of the array argument of `f`.
fn array_argument(f: &str) -> &'static str {
    match f {
        "fmi3GetContinuousStateDerivatives" => "derivatives",
        "fmi3GetNominalsOfContinuousStates" => "nominals",
        "fmi3GetEventIndicators" => "eventIndicators",
        _ => "continuousStates",
    }
}

#[test]
fn wrong_lengths_and_null_arrays_are_errors() {
    for fmu in me_fmus() {
        let nx = fmu.nx();
        let bad_lengths: Vec<usize> = if nx == 0 {
            vec![1, 19]
        } else {
            vec![nx - 1, nx + 1, 0]
        };
        for (f, run) in array_calls() {
            let expected = if f == "fmi3GetEventIndicators" { 0 } else { nx };
            let lengths = if expected == 0 {
                vec![1, 19]
            } else {
                bad_lengths.clone()
            };
            for n in lengths {
                let i = fmu.me_continuous("bad-length");
                let mut x = vec![0.0; n];
                i.clear_log();
                // SAFETY: `x` has `n` elements.
                let s = unsafe { run(&i, x.as_mut_ptr(), n) };
                assert_eq!(s, ERROR, "{}: {f} with {n}", fmu.id);
                let m = one_error(&i, f);
                // the argument by its FMI 3.0 name
                let want = if expected == 0 && f == "fmi3GetEventIndicators" {
                    format!("nEventIndicators = {n}, but this FMU has no event indicators")
                } else {
                    format!(
                        "{} has {n} elements, but this FMU has {expected} continuous states",
                        array_argument(f)
                    )
                };
                assert!(m.contains(&want), "{m}");
                assert_eq!(i.machine_state(), ERROR_STATE);
            }
            // NULL: an error for an array of values, allowed for none
            let i = fmu.me_continuous("null-array");
            i.clear_log();
            // SAFETY: NULL with the FMU's length: the FMU must not touch it.
            let s = unsafe { run(&i, null_mut(), expected) };
            if expected == 0 {
                i.ok(s, &format!("{f}(NULL, 0)"));
                assert_eq!(i.machine_state(), CONTINUOUS_TIME_MODE);
            } else {
                assert_eq!(s, ERROR, "{}: {f}(NULL, {expected})", fmu.id);
                let m = one_error(&i, f);
                let want = format!("argument {} is NULL", array_argument(f));
                assert!(m.contains(&want), "{m}");
                assert_eq!(i.machine_state(), ERROR_STATE);
            }
        }
        // the numbers, and NULL for them
        let i = fmu.me_continuous("numbers");
        let (mut a, mut b) = (usize::MAX, usize::MAX);
        // SAFETY: a live instance; the outputs point to locals.
        unsafe {
            i.ok((i.f().fmi3GetNumberOfContinuousStates)(i.c, &mut a), "n");
            i.ok((i.f().fmi3GetNumberOfEventIndicators)(i.c, &mut b), "n");
        }
        assert_eq!((a, b), (nx, 0), "{}", fmu.id);
        // SAFETY: a live instance; NULL outputs must be refused, not written.
        let s = unsafe { (i.f().fmi3GetNumberOfContinuousStates)(i.c, null_mut()) };
        assert_eq!(s, ERROR, "{}", fmu.id);
        one_error(&i, "fmi3GetNumberOfContinuousStates");
    }
}

#[test]
fn null_outputs_of_update_discrete_states_and_completed_integrator_step_are_errors() {
    for fmu in me_fmus() {
        for k in 0..6 {
            let i = fmu.me_event_mode("null-outputs", 0.0);
            let mut b = [false; 5];
            let mut next = 0.0;
            let mut p: Vec<*mut bool> = b.iter_mut().map(|x| x as *mut bool).collect();
            let mut t: *mut f64 = &mut next;
            if k < 5 {
                p[k] = null_mut();
            } else {
                t = null_mut();
            }
            i.clear_log();
            // SAFETY: a live instance; each output points to a local or is NULL.
            let s =
                unsafe { (i.f().fmi3UpdateDiscreteStates)(i.c, p[0], p[1], p[2], p[3], p[4], t) };
            assert_eq!(s, ERROR, "{}: output {k} NULL", fmu.id);
            let m = one_error(&i, "fmi3UpdateDiscreteStates");
            eprintln!("{}: output {k} NULL: {m}", fmu.id);
            assert!(m.contains("NULL"), "{m}");
            assert_eq!(i.machine_state(), ERROR_STATE);
        }
        for k in 0..2 {
            let i = fmu.me_continuous("null-outputs");
            let (mut e, mut t) = (false, false);
            let (pe, pt): (*mut bool, *mut bool) = if k == 0 {
                (null_mut(), &mut t)
            } else {
                (&mut e, null_mut())
            };
            i.clear_log();
            // SAFETY: a live instance; each output points to a local or is NULL.
            let s = unsafe { (i.f().fmi3CompletedIntegratorStep)(i.c, true, pe, pt) };
            assert_eq!(s, ERROR, "{}: output {k} NULL", fmu.id);
            let m = one_error(&i, "fmi3CompletedIntegratorStep");
            assert!(m.contains("is NULL"), "{m}");
            assert_eq!(i.machine_state(), ERROR_STATE);
        }
        // a NaN time
        let i = fmu.me_continuous("nan-time");
        i.clear_log();
        assert_eq!(i.set_time(f64::NAN), ERROR, "{}", fmu.id);
        one_error(&i, "fmi3SetTime");
    }
}

#[test]
fn controller_time_events_are_start_plus_k_plus_1_sample_periods_exactly() {
    let fmu = me_fmus()
        .into_iter()
        .find(|f| f.nx() == 0)
        .expect("the controller");
    let ts_vr = fmu.var("ctrl.Ts").value_reference;
    for start in [0.0, 0.1, 100.0] {
        let i = fmu.me_event_mode("time-events", start);
        let (s, ts) = i.get_f64(&[ts_vr], 1);
        i.ok(s, "fmi3GetFloat64(ctrl.Ts)");
        let ts = ts[0];
        assert!(ts > 0.0, "{ts}");
        for k in 0..100 {
            let (s, flags, next) = i.update_discrete_states();
            i.ok(s, "fmi3UpdateDiscreteStates");
            assert_eq!(flags, [false; 4], "start {start}, sample {k}");
            let want = start + (k + 1) as f64 * ts;
            let next = next.expect("nextEventTimeDefined");
            assert_eq!(
                next.to_bits(),
                want.to_bits(),
                "start {start}, sample {k}: {next} vs {want}"
            );
            i.ok(i.enter_ct(), "fmi3EnterContinuousTimeMode");
            i.ok(i.set_time(next), "fmi3SetTime");
            let (s, _, terminate) = i.completed();
            i.ok(s, "fmi3CompletedIntegratorStep");
            assert!(!terminate);
            i.ok(i.enter_event(), "fmi3EnterEventMode");
        }
        assert!(i.errors().is_empty(), "{:?}", i.lines());
    }
}
