//! Every exported FMI 3.0 function of both FMUs in every reachable state,
//! through the real binary: no crash, the status and the log line the FMI
//! 3.0 Co-Simulation state machine (without event mode) asks for, the state
//! after the call; functions of features the FMU lacks answer fmi3Error
//! with "not supported: ..." (`fmi3GetDirectionalDerivative` where
//! `providesDirectionalDerivatives` is false; where it is true, it is
//! allowed where the getters are). The expectations and the calls are
//! shared with the Model Exchange matrix (`tests/abi3/matrix.rs`).

mod abi3;

use std::ptr::{null, null_mut};

use abi3::*;

fn reach<'a>(fmu: &'a Fmu, state: u8) -> Inst<'a> {
    let i = fmu.instantiate("matrix");
    match state {
        INSTANTIATED => {}
        INITIALIZATION_MODE => {
            i.ok(i.enter_init(0.0), "enter");
            i.set_inputs();
        }
        STEP_COMPLETE => {
            i.ok(i.enter_init(0.0), "enter");
            i.set_inputs();
            i.ok(i.exit_init(), "exit");
        }
        STEP_FAILED => {
            i.ok(i.enter_init(0.0), "enter");
            i.set_inputs();
            i.ok(i.exit_init(), "exit");
            i.force_state(STEP_FAILED);
        }
        TERMINATED => {
            i.ok(i.enter_init(0.0), "enter");
            i.set_inputs();
            i.ok(i.exit_init(), "exit");
            i.ok(i.terminate(), "terminate");
        }
        ERROR_STATE => {
            assert_eq!(i.exit_init(), ERROR);
        }
        _ => unreachable!(),
    }
    assert_eq!(i.machine_state(), state);
    i.clear_log();
    i
}

#[test]
fn every_fmi3_function_in_every_reachable_state() {
    assert_eq!(FUNCTION_NAMES.len(), 75);
    for fmu in fmus() {
        let helper = fmu.running("helper");
        let checked = matrix::check_every_function(fmu, false, |s| reach(fmu, s), &helper);
        assert_eq!(checked, 70 * 6, "{}", fmu.id);
    }
}

#[test]
fn version_and_refused_instantiations() {
    for fmu in fmus() {
        let f = fmu.fns();
        let v = unsafe { std::ffi::CStr::from_ptr((f.fmi3GetVersion)()) };
        assert_eq!(v.to_str(), Ok("3.0"));
        // event mode, an unknown token, the FMI 2.0 GUID
        let e = fmu.try_instantiate("x", &fmu.token, true).err().unwrap();
        assert!(e.iter().any(|l| l.status == ERROR
            && l.message
                .starts_with("fmi3InstantiateCoSimulation: eventModeUsed = true")));
        let e = fmu.try_instantiate("x", "{0}", false).err().unwrap();
        assert!(e
            .iter()
            .any(|l| l.message.contains("does not match the token")));
        let e = fmu
            .try_instantiate("x", &fmu.desc.guid, false)
            .err()
            .unwrap();
        assert!(e
            .iter()
            .any(|l| l.message.contains("does not match the token")));
        // ME / SE: NULL with the reason
        let log = Box::new(LogBox::default());
        let env = &*log as *const LogBox as *mut std::ffi::c_void;
        let t = std::ffi::CString::new(fmu.token.as_str()).unwrap();
        let me = unsafe {
            (f.fmi3InstantiateModelExchange)(
                c"me".as_ptr(),
                t.as_ptr(),
                null(),
                false,
                true,
                env,
                Some(logger),
            )
        };
        let se = unsafe {
            (f.fmi3InstantiateScheduledExecution)(
                c"se".as_ptr(),
                t.as_ptr(),
                null(),
                false,
                true,
                env,
                Some(logger),
                null(),
                null(),
                null(),
            )
        };
        // an FMU with <ModelExchange> gives an instance (tests/python/test_model_exchange.py)
        let has_me = fmu.desc.model_exchange.is_some();
        assert_eq!(me.is_null(), !has_me);
        if !me.is_null() {
            unsafe { (f.fmi3FreeInstance)(me) };
        }
        assert!(se.is_null());
        let lines: Vec<_> = log
            .lines
            .lock()
            .unwrap()
            .iter()
            .filter(|l| l.status == ERROR)
            .cloned()
            .collect();
        let (me_lines, lines) = lines.split_at(if has_me { 0 } else { 1 });
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(me_lines.iter().all(|l| l
            .message
            .starts_with("fmi3InstantiateModelExchange: the FMU")));
        assert!(lines[0].message.starts_with(
            "fmi3InstantiateScheduledExecution: Scheduled Execution is not implemented"
        ));
        assert!(lines
            .iter()
            .all(|l| l.status == ERROR && l.category == "logStatusError"));
        // a NULL argument of the ME instantiation: named with its function
        let log = Box::new(LogBox::default());
        let env = &*log as *const LogBox as *mut std::ffi::c_void;
        let me = unsafe {
            (f.fmi3InstantiateModelExchange)(
                c"me".as_ptr(),
                null(),
                null(),
                false,
                true,
                env,
                Some(logger),
            )
        };
        assert!(me.is_null());
        let lines = log.lines.lock().unwrap().clone();
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(
            lines[0]
                .message
                .starts_with("fmi3InstantiateModelExchange: argument instantiationToken is NULL"),
            "{lines:?}"
        );
        // each FMU's token selects its own FMU
        let i = fmu.running("own");
        let (vrs, n) = fmu.float_outputs();
        let (s, _) = i.get_f64(&vrs, n);
        assert_eq!(s, OK);
        // NULL instance
        unsafe {
            assert_eq!(
                (f.fmi3DoStep)(
                    null_mut(),
                    0.0,
                    1.0,
                    false,
                    null_mut(),
                    null_mut(),
                    null_mut(),
                    null_mut()
                ),
                ERROR
            );
            assert_eq!((f.fmi3EnterEventMode)(null_mut()), ERROR);
            (f.fmi3FreeInstance)(null_mut());
        }
    }
}
