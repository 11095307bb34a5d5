//! The controller as a discrete-time Model Exchange FMU, through the C ABI
//! of the built binary: its time events are the sample instants
//! `startTime + (k+1) ctrl.Ts` from the integer sample count, exactly; a
//! time set past the next one holds the outputs, an event iteration there
//! is an error; its outputs change only in the
//! event iteration at a sample instant (not when inputs are set between
//! instants, not in an event iteration between instants), and a repeated
//! iteration at one instant samples the inputs set last, as a
//! Co-Simulation controller reads them; its FMU state is saved, restored
//! and serialized under Model Exchange and refused by a Co-Simulation
//! instance; the parameter contract is checked at every sample with the
//! Co-Simulation message; bad values of its Model Exchange calls are errors
//! with messages (an array of no states may be NULL); instances sampled in
//! concurrent threads give the bits of sequential runs. (The state machine
//! in every state: `tests/abi_me_call_matrix.rs`; outputs equal to
//! Co-Simulation's over a closed loop and the closed loop of the two Model
//! Exchange FMUs: `tests/python/test_controller_me.py`.)

mod abi;

use abi::{ms, Fmu, Inst, ERROR};

const TS: f64 = 1e-3;

fn controller() -> &'static Fmu {
    abi::fmus()
        .iter()
        .find(|f| f.id == "ExplicitTimeController")
        .expect("the controller FMU")
}

fn ok(i: &Inst<'_>, s: i32, what: &str) {
    i.ok(s, what);
}

/// One event iteration that must succeed; the next event time.
fn event_iteration(i: &Inst<'_>) -> f64 {
    let (s, info) = i.new_discrete_states();
    ok(i, s, "fmi2NewDiscreteStates");
    assert_eq!(info.new_discrete_states_needed, 0);
    assert_eq!(info.terminate_simulation, 0);
    assert_eq!(info.next_event_time_defined, 1);
    info.next_event_time
}

fn set_time(i: &Inst<'_>, t: f64) -> i32 {
    // SAFETY: a live instance of the loaded library.
    unsafe { (i.fmu.lib.me.fmi2SetTime)(i.c, t) }
}
fn enter_ct(i: &Inst<'_>) {
    // SAFETY: a live instance of the loaded library.
    let s = unsafe { (i.fmu.lib.me.fmi2EnterContinuousTimeMode)(i.c) };
    ok(i, s, "fmi2EnterContinuousTimeMode");
}
fn enter_event(i: &Inst<'_>) {
    // SAFETY: a live instance of the loaded library.
    let s = unsafe { (i.fmu.lib.me.fmi2EnterEventMode)(i.c) };
    ok(i, s, "fmi2EnterEventMode");
}
/// From an event iteration at the current time through continuous time to
/// `t` and into Event Mode there.
fn advance_to(i: &Inst<'_>, t: f64) {
    enter_ct(i);
    ok(i, set_time(i, t), "fmi2SetTime");
    enter_event(i);
}

/// A Model Exchange instance in Event Mode at `start` after initialization.
fn me_instance(start: f64) -> Inst<'static> {
    let mut i = controller().instantiate_me("me-controller");
    let s = i.setup(start);
    ok(&i, s, "fmi2SetupExperiment");
    ok(&i, i.enter_init(), "fmi2EnterInitializationMode");
    ok(&i, i.exit_init(), "fmi2ExitInitializationMode");
    assert_eq!(i.machine_state(), ms::EVENT_MODE);
    i
}

/// The measured joint angle `q[1]` at sample `k` of these tests: the arm
/// moving away from its start.
fn q1_at(k: usize) -> f64 {
    0.8 + 0.01 * (k as f64 * 0.37).sin()
}

fn tau_bits(i: &Inst<'_>) -> Vec<u64> {
    let tau: Vec<u32> = (1..=6).map(|j| i.fmu.vr(&format!("tau[{j}]"))).collect();
    let (s, v) = i.get_reals(&tau);
    ok(i, s, "fmi2GetReal(tau)");
    v.into_iter().map(f64::to_bits).collect()
}

fn set_q1(i: &Inst<'_>, v: f64) {
    ok(i, i.set_by_name("q[1]", v), "fmi2SetReal(q[1])");
}

#[test]
fn time_events_are_the_sample_instants_from_the_integer_count() {
    for start in [0.0, 100.0] {
        let i = me_instance(start);
        for k in 0..3000 {
            set_q1(&i, q1_at(k));
            let next = event_iteration(&i);
            // exactly startTime + (k+1) Ts, not a sum of steps
            assert_eq!(
                next,
                start + (k + 1) as f64 * TS,
                "start {start}, sample {k}"
            );
            advance_to(&i, next);
        }
    }
}

/// An integrator may evaluate past a time event and interpolate back
/// (CVode without a stop time): such times are taken, the outputs held;
/// the event iteration there, which would skip the sample instant, is the
/// error.
#[test]
fn a_time_past_the_next_sample_instant_holds_the_outputs_and_its_event_is_an_error() {
    let i = me_instance(0.0);
    assert_eq!(event_iteration(&i), TS);
    let held = tau_bits(&i);
    enter_ct(&i);
    ok(&i, set_time(&i, 0.5 * TS), "fmi2SetTime inside the hold");
    ok(
        &i,
        set_time(&i, 1.5 * TS),
        "fmi2SetTime past the time event",
    );
    assert_eq!(tau_bits(&i), held, "the outputs are held");
    ok(&i, set_time(&i, TS), "fmi2SetTime back at the time event");
    // the host's event iteration at the event: sampled as always
    enter_event(&i);
    assert_eq!(event_iteration(&i), 2.0 * TS);
    assert_ne!(tau_bits(&i), held);
    // an event iteration past the next instant skipped its sample
    enter_ct(&i);
    ok(
        &i,
        set_time(&i, 2.5 * TS),
        "fmi2SetTime past the time event",
    );
    enter_event(&i);
    i.clear_log();
    let (s, _) = i.new_discrete_states();
    assert_eq!(s, ERROR);
    let errors = i.error_lines();
    assert_eq!(errors.len(), 1, "{errors:?}");
    let m = &errors[0].message;
    assert!(
        m.starts_with("fmi2NewDiscreteStates:")
            && m.contains("t = 0.0025 s is past the sample instant 0.002 s"),
        "{m}"
    );
    assert_eq!(i.machine_state(), ms::ERROR);
}

#[test]
fn outputs_change_only_in_the_event_iteration_at_a_sample_instant() {
    let i = me_instance(0.0);
    event_iteration(&i);
    let held = tau_bits(&i);
    // an input set in continuous time: the outputs are held
    enter_ct(&i);
    set_q1(&i, 0.9);
    assert_eq!(tau_bits(&i), held);
    ok(&i, set_time(&i, 0.5 * TS), "fmi2SetTime");
    // an event iteration between two instants changes nothing
    enter_event(&i);
    assert_eq!(event_iteration(&i), TS);
    assert_eq!(tau_bits(&i), held);
    // the next instant samples the input set before it
    advance_to(&i, TS);
    assert_eq!(event_iteration(&i), 2.0 * TS);
    let sampled = tau_bits(&i);
    assert_ne!(sampled, held);
    // a repeated iteration at the same instant samples the inputs set last,
    // as a Co-Simulation controller computes them at that point
    set_q1(&i, 0.85);
    assert_eq!(event_iteration(&i), 2.0 * TS);
    let again = tau_bits(&i);
    let mut cs = controller().initialized("cs-controller", &[]);
    let s = cs.step(TS);
    ok(&cs, s, "fmi2DoStep");
    set_q1(&cs, 0.85);
    assert_eq!(again, tau_bits(&cs));
    assert_ne!(again, sampled);
}

#[test]
fn the_fmu_state_is_saved_restored_and_serialized_under_model_exchange() {
    let run = |i: &Inst<'_>, from: usize, to: usize| -> Vec<Vec<u64>> {
        (from..to)
            .map(|k| {
                advance_to(i, k as f64 * TS);
                set_q1(i, q1_at(k));
                event_iteration(i);
                tau_bits(i)
            })
            .collect()
    };
    let i = me_instance(0.0);
    set_q1(&i, q1_at(0));
    event_iteration(&i);
    let _ = run(&i, 1, 10);
    let (s, mut st) = i.get_state();
    ok(&i, s, "fmi2GetFMUstate");
    let (s, bytes) = i.serialize_state(st);
    ok(&i, s, "fmi2SerializeFMUstate");
    let first = run(&i, 10, 30);
    ok(&i, i.set_state(st), "fmi2SetFMUstate");
    assert_eq!(run(&i, 10, 30), first, "restored");
    ok(&i, i.free_state(&mut st), "fmi2FreeFMUstate");
    // deserialized into another Model Exchange instance
    let j = controller().instantiate_me("me-restored");
    let (s, mut st) = j.deserialize_state(&bytes);
    ok(&j, s, "fmi2DeSerializeFMUstate");
    ok(&j, j.set_state(st), "fmi2SetFMUstate");
    assert_eq!(j.machine_state(), ms::EVENT_MODE);
    assert_eq!(run(&j, 10, 30), first, "deserialized");
    ok(&j, j.free_state(&mut st), "fmi2FreeFMUstate");
    // a Co-Simulation instance reads it, but does not take it
    let cs = controller().instantiate("cs");
    let (s, mut st) = cs.deserialize_state(&bytes);
    ok(&cs, s, "fmi2DeSerializeFMUstate");
    cs.clear_log();
    assert_eq!(cs.set_state(st), ERROR);
    let m = &cs.error_lines()[0].message;
    assert!(
        m.contains("taken on a Model Exchange instance (in state eventMode), this instance is Co-Simulation"),
        "{m}"
    );
    let _ = cs.free_state(&mut st);
}

#[test]
fn the_parameter_contract_is_checked_at_every_sample_as_under_co_simulation() {
    let geometry = controller().vr("contract.geometry");
    let i = me_instance(0.0);
    event_iteration(&i);
    advance_to(&i, TS);
    // a discrete input: set in Event Mode
    ok(&i, i.set_integers(&[geometry], &[12345]), "fmi2SetInteger");
    i.clear_log();
    let (s, _) = i.new_discrete_states();
    assert_eq!(s, ERROR);
    let me = i.error_lines()[0].message.clone();
    let mut cs = controller().initialized("cs", &[]);
    ok(
        &cs,
        cs.set_integers(&[geometry], &[12345]),
        "fmi2SetInteger",
    );
    cs.clear_log();
    assert_eq!(cs.step(TS), ERROR);
    let cs_m = cs.error_lines()[0].message.clone();
    // the same contract message after each call's own prefix
    let text = cs_m.split("failed: ").nth(1).expect("a step failure");
    let text = text.split("; the instance is now").next().unwrap_or(text);
    assert!(
        text.contains("contract.geometry") && me.contains(text),
        "ME: {me}\nCS: {cs_m}"
    );
}

/// One call of a bad-value case.
type Call = Box<dyn Fn(&Inst<'_>) -> i32>;

#[test]
fn bad_values_of_the_model_exchange_calls_are_errors_with_messages() {
    let me = controller().lib.me;
    let in_ct = || {
        let i = me_instance(0.0);
        event_iteration(&i);
        enter_ct(&i);
        i
    };
    // no states, no event indicators: arrays of none may be NULL
    let i = in_ct();
    // SAFETY: a live instance; zero-length arrays, never read or written.
    let s = unsafe {
        [
            (me.fmi2GetContinuousStates)(i.c, std::ptr::null_mut(), 0),
            (me.fmi2GetDerivatives)(i.c, std::ptr::null_mut(), 0),
            (me.fmi2GetNominalsOfContinuousStates)(i.c, std::ptr::null_mut(), 0),
            (me.fmi2GetEventIndicators)(i.c, std::ptr::null_mut(), 0),
            (me.fmi2SetContinuousStates)(i.c, std::ptr::null(), 0),
        ]
    };
    for s in s {
        ok(&i, s, "a call with an array of no states");
    }
    let geometry = controller().vr("contract.geometry");
    let cases: Vec<(&str, Call, &str)> = vec![
        (
            "SetContinuousStates",
            // SAFETY: a live instance and one valid double.
            Box::new(move |i| unsafe { (me.fmi2SetContinuousStates)(i.c, &0.0, 1) }),
            "x has 1 elements, but this FMU has 0 continuous states",
        ),
        (
            "GetEventIndicators",
            Box::new(move |i| {
                let mut z = [0.0; 1];
                // SAFETY: a live instance and one writable double.
                unsafe { (me.fmi2GetEventIndicators)(i.c, z.as_mut_ptr(), 1) }
            }),
            "this FMU has no event indicators",
        ),
        (
            "SetTime",
            Box::new(|i| set_time(i, f64::NAN)),
            "time NaN is not finite",
        ),
        (
            "SetInteger",
            Box::new(move |i| i.set_integers(&[geometry], &[1])),
            "cannot be set in state continuousTimeMode",
        ),
    ];
    for (f, call, want) in cases {
        let i = in_ct();
        i.clear_log();
        assert_eq!(call(&i), ERROR, "fmi2{f}");
        let errors = i.error_lines();
        assert_eq!(errors.len(), 1, "fmi2{f}: {errors:?}");
        let m = &errors[0].message;
        assert!(
            m.starts_with(&format!("fmi2{f}:")) && m.contains(want),
            "{m}"
        );
        assert_eq!(i.machine_state(), ms::ERROR);
    }
    let i = me_instance(0.0);
    i.clear_log();
    // SAFETY: a live instance; the event info argument is NULL on purpose.
    let s = unsafe { (me.fmi2NewDiscreteStates)(i.c, std::ptr::null_mut()) };
    assert_eq!(s, ERROR);
    let m = &i.error_lines()[0].message;
    assert!(m.contains("argument fmi2eventInfo is NULL"), "{m}");
}

/// `n` samples of a Model Exchange controller whose `q[1]` follows the
/// signal of instance `seed`: the bits of every Real after each.
fn sampled_run(seed: usize, n: usize) -> Vec<Vec<u64>> {
    let i = me_instance(0.0);
    (0..n)
        .map(|k| {
            if k > 0 {
                advance_to(&i, k as f64 * TS);
            }
            set_q1(&i, q1_at(k + 7 * seed));
            event_iteration(&i);
            i.real_bits()
        })
        .collect()
}

#[test]
fn concurrent_instances_sample_as_sequential_ones() {
    let seeds = 0..4;
    let sequential: Vec<_> = seeds.clone().map(|s| sampled_run(s, 300)).collect();
    let threads: Vec<_> = seeds
        .map(|s| std::thread::spawn(move || sampled_run(s, 300)))
        .collect();
    for (s, t) in threads.into_iter().enumerate() {
        assert_eq!(t.join().unwrap(), sequential[s], "instance {s}");
    }
    assert_ne!(sequential[0], sequential[1]);
}
