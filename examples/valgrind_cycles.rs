//! Instantiate/initialize/step/free cycles and FMU-state
//! get/set/serialize/deserialize/free cycles through the C ABI of the built
//! binary of every registry FMU (the same loader as the ABI tests), including
//! the error paths (forbidden calls, non-finite values, a failed
//! initialization, a diverging step, corrupted serialized states).
//!
//! Then Model Exchange cycles of every FMU with `<ModelExchange>` (event
//! iterations, continuous time, FMU states, an error path), and the same
//! life and FMU-state cycles through the FMI 3.0 C ABI (array inputs,
//! Int64/Boolean values, refused values, `fmi3Reset`).
//!
//! `cargo run --release --example valgrind_cycles -- [CYCLES]` (default
//! 10000); `scripts/valgrind.sh` runs it under valgrind memcheck with a
//! reduced count.

#[path = "../tests/abi/mod.rs"]
mod abi;
#[path = "../tests/abi3/mod.rs"]
mod abi3;

use abi::{ok_status, ERROR};

fn main() {
    let cycles: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    let started = std::time::Instant::now();
    for fmu in abi::fmus() {
        let real_inputs: Vec<_> = fmu
            .inputs()
            .into_iter()
            .filter(|v| abi::ty(v) == abi::Ty::Real)
            .collect();
        let inputs: Vec<u32> = real_inputs.iter().map(|v| v.value_reference).collect();
        // values near the start values (a zero measured quaternion is rightly refused)
        let starts: Vec<f64> = real_inputs
            .iter()
            .map(|v| abi::start(v).unwrap_or(0.0))
            .collect();
        let mut calls = 0u64;
        // life cycles
        for n in 0..cycles {
            let mut i = fmu.instantiate("cycle");
            let s = i.set_debug_logging(n % 2 == 0, &[]);
            assert!(ok_status(s));
            let s = i.setup(0.0);
            assert!(ok_status(s));
            assert!(ok_status(i.enter_init()));
            assert!(ok_status(i.exit_init()));
            for k in 0..3 {
                let vals: Vec<f64> = starts
                    .iter()
                    .map(|s0| s0 + 0.01 * (k as f64 + n as f64 % 7.0))
                    .collect();
                assert!(ok_status(i.set_reals(&inputs, &vals)));
                let s = i.step(1e-3);
                assert!(ok_status(s), "{:?}", i.lines());
                let _ = i.outputs();
            }
            // error paths every few cycles
            match n % 4 {
                0 => {
                    if let Some(&vr) = inputs.first() {
                        assert_eq!(i.set_reals(&[vr], &[f64::NAN]), ERROR);
                    }
                }
                1 => assert_eq!(i.do_step_raw(i.t + 1.0, 1e-3), ERROR),
                2 => {
                    let s = i.reset();
                    assert!(ok_status(s));
                    assert!(ok_status(i.enter_init()));
                    if fmu.var("h_max").is_some() {
                        // refused by fmi2SetReal (outside its declared range) ...
                        assert_eq!(i.set_by_name("h_max", -1.0), ERROR);
                        assert!(ok_status(i.reset()));
                        assert!(ok_status(i.enter_init()));
                        // ... and by fmi2ExitInitializationMode (a start pose check)
                        assert!(ok_status(i.set_by_name("q_start[2]", -0.1)));
                        assert_eq!(i.exit_init(), ERROR);
                    }
                }
                _ => assert!(ok_status(i.terminate())),
            }
            i.clear_log();
            drop(i); // fmi2FreeInstance
            calls += 12;
        }
        // FMU state cycles on one instance
        let mut i = fmu.initialized("states", &[]);
        let s = i.step(1e-3);
        assert!(ok_status(s));
        let mut saved: abi::fmi2FMUstate = std::ptr::null_mut();
        for n in 0..cycles {
            let (mut st, bytes, mut st2) = state_round_trip(&i);
            // overwrite an existing state (fmi2GetFMUstate with *FMUstate != NULL)
            let s = unsafe { (fmu.fns().fmi2GetFMUstate)(i.c, &mut st2) };
            assert!(ok_status(s));
            if n % 5 == 0 {
                // a corrupted buffer is rejected and allocates nothing
                let mut bad = bytes.clone();
                let k = n % bad.len();
                bad[k] ^= 0x10;
                let (s, p) = i.deserialize_state(&bad);
                assert_eq!(s, ERROR);
                assert!(p.is_null());
                assert!(ok_status(i.set_state(st)));
            }
            if n % 100 == 0 {
                if !saved.is_null() {
                    assert!(ok_status(i.free_state(&mut saved)));
                }
                let (s, p) = i.get_state();
                assert!(ok_status(s));
                saved = p;
            }
            assert!(ok_status(i.free_state(&mut st)));
            assert!(ok_status(i.free_state(&mut st2)));
            i.clear_log();
            calls += 8;
        }
        // divergence (plant): the failing step's error path
        if fmu.var("solver").is_some() {
            for _ in 0..(cycles / 100).max(1) {
                let mut i = fmu.initialized("diverge", &[("solver", 1.0), ("h_max", 1e-2)]);
                assert!(ok_status(i.set_reals(&inputs, &vec![1e6; inputs.len()])));
                let mut failed = false;
                for _ in 0..100 {
                    if i.step(1e-2) == ERROR {
                        failed = true;
                        break;
                    }
                }
                assert!(failed);
            }
        }
        if !saved.is_null() {
            assert!(ok_status(i.free_state(&mut saved)));
        }
        drop(i);
        println!(
            "{}: {cycles} instance cycles + {cycles} FMU-state cycles ({calls} calls) OK",
            fmu.id
        );
        if fmu.desc.model_exchange.is_some() {
            me_cycles(fmu, cycles);
        }
    }
    for fmu in abi3::fmus() {
        fmi3_cycles(fmu, cycles);
    }
    println!("done in {:.1} s", started.elapsed().as_secs_f64());
}

/// Model Exchange cycles of one FMU: instantiate, initialize, three event
/// iterations at 1 ms with continuous time between them (the states read,
/// their derivatives, the states set back), an FMU state saved, serialized,
/// read back and restored, a forbidden call every few cycles, free.
fn me_cycles(fmu: &abi::Fmu, cycles: usize) {
    let me = fmu.lib.me;
    let nx = fmu.desc.model_structure.derivatives.len();
    for n in 0..cycles {
        let mut i = fmu.instantiate_me("me-cycle");
        assert!(ok_status(i.setup(0.0)));
        assert!(ok_status(i.enter_init()));
        assert!(ok_status(i.exit_init()));
        let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
        for k in 1..=3 {
            let (s, _) = i.new_discrete_states();
            assert!(ok_status(s), "{:?}", i.lines());
            // SAFETY: a live instance; arrays of the FMU's number of states.
            unsafe {
                assert!(ok_status((me.fmi2EnterContinuousTimeMode)(i.c)));
                assert!(ok_status((me.fmi2GetContinuousStates)(
                    i.c,
                    x.as_mut_ptr(),
                    nx
                )));
                assert!(ok_status((me.fmi2GetDerivatives)(i.c, dx.as_mut_ptr(), nx)));
                assert!(ok_status((me.fmi2SetTime)(i.c, k as f64 * 1e-3)));
                assert!(ok_status((me.fmi2SetContinuousStates)(i.c, x.as_ptr(), nx)));
                assert!(ok_status((me.fmi2EnterEventMode)(i.c)));
            }
        }
        let (mut st, _, mut st2) = state_round_trip(&i);
        assert!(ok_status(i.free_state(&mut st)));
        assert!(ok_status(i.free_state(&mut st2)));
        if n % 3 == 0 {
            // fmi2DoStep on a Model Exchange instance: the error path
            assert_eq!(i.do_step_raw(3e-3, 1e-3), ERROR);
        } else {
            assert!(ok_status(i.terminate()));
        }
        i.clear_log();
        drop(i);
    }
    println!("{}: {cycles} Model Exchange cycles OK", fmu.id);
}

/// An FMU state of `i` taken, serialized, deserialized and set: the state,
/// its bytes and the deserialized state (both to be freed).
fn state_round_trip(i: &abi::Inst<'_>) -> (abi::fmi2FMUstate, Vec<u8>, abi::fmi2FMUstate) {
    let (s, st) = i.get_state();
    assert!(ok_status(s));
    let (s, bytes) = i.serialize_state(st);
    assert!(ok_status(s));
    let (s, st2) = i.deserialize_state(&bytes);
    assert!(ok_status(s));
    assert!(ok_status(i.set_state(st2)));
    (st, bytes, st2)
}

/// Life cycles and FMU-state cycles of one FMU through FMI 3.0.
fn fmi3_cycles(fmu: &abi3::Fmu, cycles: usize) {
    use model_description::fmi3::Type3;
    use model_description::Causality;
    let inputs = fmu.select(|v, c| c == Causality::Input && v.var_type == Type3::Float64);
    let vrs: Vec<u32> = inputs.iter().map(|v| v.value_reference).collect();
    let starts: Vec<f64> = inputs
        .iter()
        .flat_map(|v| v.elements.iter())
        .map(|&p| fmu.desc.variables[p].start_as_f64().unwrap_or(0.0))
        .collect();
    let (out_vrs, n_out) = fmu.float_outputs();
    let enums = fmu.select(|v, c| c == Causality::Parameter && v.var_type == Type3::Enumeration);
    let bools = fmu.select(|v, c| c == Causality::Parameter && v.var_type == Type3::Boolean);
    let mut calls = 0u64;
    for n in 0..cycles {
        let mut i = fmu.instantiate("cycle3");
        assert!(ok_status3(i.enter_init(0.0)));
        if let Some(e) = enums.first() {
            let (s, v) = i.get_i64(&[e.value_reference], 1);
            assert!(ok_status3(s));
            assert!(ok_status3(i.set_i64(&[e.value_reference], &v)));
        }
        if let Some(b) = bools.first() {
            let (s, v) = i.get_bool(&[b.value_reference], 1);
            assert!(ok_status3(s));
            assert!(ok_status3(i.set_bool(&[b.value_reference], &v)));
        }
        assert!(ok_status3(i.exit_init()));
        for k in 0..3 {
            let vals: Vec<f64> = starts
                .iter()
                .map(|s0| s0 + 0.01 * (k as f64 + n as f64 % 7.0))
                .collect();
            assert!(ok_status3(i.set_f64(&vrs, &vals)));
            assert!(ok_status3(i.step(1e-3)), "{:?}", i.lines());
            let (s, _) = i.get_f64(&out_vrs, n_out);
            assert!(ok_status3(s));
        }
        match n % 4 {
            0 => {
                if !vrs.is_empty() {
                    let mut bad = starts.clone();
                    bad[0] = f64::NAN;
                    assert_eq!(i.set_f64(&vrs, &bad), abi3::ERROR);
                }
            }
            1 => assert_eq!(i.do_step_at(i.t + 1.0, 1e-3).0, abi3::ERROR),
            2 => {
                assert!(ok_status3(i.reset()));
                if let Some(b) = bools.first() {
                    assert_eq!(i.set_bool(&[b.value_reference], &[2]), abi3::ERROR);
                }
            }
            _ => assert!(ok_status3(i.terminate())),
        }
        i.clear_log();
        drop(i); // fmi3FreeInstance
        calls += 14;
    }
    let mut i = fmu.running("states3");
    assert!(ok_status3(i.step(1e-3)));
    for n in 0..cycles {
        let (s, mut st) = i.get_state();
        assert!(ok_status3(s));
        let (s, bytes) = i.serialize(st);
        assert!(ok_status3(s));
        let (s, mut st2) = i.deserialize(&bytes);
        assert!(ok_status3(s));
        assert!(ok_status3(i.set_state(st2)));
        if n % 5 == 0 {
            let mut bad = bytes.clone();
            let k = n % bad.len();
            bad[k] ^= 0x10;
            let (s, p) = i.deserialize(&bad);
            assert_eq!(s, abi3::ERROR);
            assert!(p.is_null());
            assert!(ok_status3(i.set_state(st)));
        }
        assert!(ok_status3(i.free_state(&mut st)));
        assert!(ok_status3(i.free_state(&mut st2)));
        i.clear_log();
        calls += 6;
    }
    drop(i);
    println!(
        "{} (FMI 3.0): {cycles} instance cycles + {cycles} FMU-state cycles ({calls} calls) OK",
        fmu.id
    );
}

fn ok_status3(s: abi3::Status) -> bool {
    s == abi3::OK || s == abi3::WARNING
}
