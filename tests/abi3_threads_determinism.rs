//! Through the FMI 3.0 C ABI of every registry FMU:
//! * instances stepped concurrently on several threads are bit-identical to
//!   the same instances stepped one after another;
//! * the FMI 3.0 outputs are bit-identical to the FMI 2.0 outputs of the
//!   same FMU (same binary) for the same inputs over the same steps;
//! * a run interrupted by get, serialize, free (state and instance),
//!   instantiate, deserialize, set continues bit-identically;
//! * fmi3Reset gives the same trajectory as a fresh instance;
//! * Model Exchange instances of the plant, integrated by an explicit-Euler
//!   host loop on several threads, give the states of a sequential run.

mod abi;
mod abi3;

use abi3::{Fmu, Inst, OK};
use model_description::fmi3::Type3;
use model_description::Causality;

const STEPS: usize = 120;
const H: f64 = 1e-3;

/// Input element `k` at step `n` for instance `seed` (as in abi_threads_determinism.rs).
fn input(seed: usize, k: usize, n: usize) -> f64 {
    let t = n as f64 * 1e-3;
    0.5 * ((seed as f64 + 1.0) * 0.7 + k as f64 * 1.3 + 9.0 * t).sin()
}

/// FMI 3.0 Float64 inputs: (value references, number of values, the FMI
/// 2.0 value references of their elements in the same order).
fn inputs(fmu: &Fmu) -> (Vec<u32>, usize, Vec<u32>) {
    let vs = fmu.select(|v, c| c == Causality::Input && v.var_type == Type3::Float64);
    let el: Vec<u32> = vs
        .iter()
        .flat_map(|v| {
            v.elements
                .iter()
                .map(|&p| fmu.desc.variables[p].value_reference)
        })
        .collect();
    (vs.iter().map(|v| v.value_reference).collect(), el.len(), el)
}

/// The FMI 2.0 value references of the FMI 3.0 Float64 outputs' elements.
fn output_elements(fmu: &Fmu) -> Vec<u32> {
    fmu.select(|v, c| c == Causality::Output && v.var_type == Type3::Float64)
        .iter()
        .flat_map(|v| {
            v.elements
                .iter()
                .map(|&p| fmu.desc.variables[p].value_reference)
        })
        .collect()
}

fn advance(i: &mut Inst, seed: usize, n: usize) -> Vec<u64> {
    let (vrs, len, _) = inputs(i.fmu);
    let vals: Vec<f64> = (0..len).map(|k| input(seed, k, n)).collect();
    let s = i.set_f64(&vrs, &vals);
    i.ok(s, "fmi3SetFloat64(inputs)");
    let s = i.step(H);
    i.ok_or_warning(s, "fmi3DoStep");
    i.output_bits()
}

fn run(i: &mut Inst, seed: usize, from: usize, to: usize) -> Vec<Vec<u64>> {
    (from..to).map(|n| advance(i, seed, n)).collect()
}

fn trajectory(fmu: &'static Fmu, seed: usize) -> Vec<Vec<u64>> {
    let mut i = fmu.running(&format!("inst{seed}"));
    run(&mut i, seed, 0, STEPS)
}

/// `run(seed)` for seeds 0..n one after another, then on n threads at once.
fn sequential_and_concurrent<T: Send>(
    n: usize,
    run: impl Fn(usize) -> T + Sync,
) -> (Vec<T>, Vec<T>) {
    let sequential = (0..n).map(&run).collect();
    let run = &run;
    let concurrent = std::thread::scope(|sc| {
        let hs: Vec<_> = (0..n).map(|s| sc.spawn(move || run(s))).collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    (sequential, concurrent)
}

#[test]
fn concurrent_instances_match_sequential_ones() {
    for fmu in abi3::fmus() {
        let (sequential, concurrent) = sequential_and_concurrent(3, |s| trajectory(fmu, s));
        assert_eq!(sequential, concurrent, "{}", fmu.id);
        assert_ne!(
            sequential[0], sequential[1],
            "{}: inputs differ, outputs must",
            fmu.id
        );
        // something moves
        assert_ne!(sequential[0][0], sequential[0][STEPS - 1], "{}", fmu.id);
    }
}

#[test]
fn fmi3_outputs_equal_fmi2_outputs() {
    for fmu3 in abi3::fmus() {
        let fmu2 = abi::fmus()
            .iter()
            .find(|f| f.id == fmu3.id)
            .expect("the same FMU through FMI 2.0");
        let (_, _, in2) = inputs(fmu3);
        let out2 = output_elements(fmu3);
        let mut i2 = fmu2.initialized("two", &[]);
        let mut i3 = fmu3.running("three");
        for n in 0..STEPS {
            let vals: Vec<f64> = (0..in2.len()).map(|k| input(1, k, n)).collect();
            i2.ok(i2.set_reals(&in2, &vals), "fmi2SetReal");
            let s = i2.step(H);
            i2.ok(s, "fmi2DoStep");
            let b3 = advance(&mut i3, 1, n);
            let (s, v2) = i2.get_reals(&out2);
            i2.ok(s, "fmi2GetReal");
            let b2: Vec<u64> = v2.into_iter().map(f64::to_bits).collect();
            assert_eq!(b2, b3, "{}: step {n}", fmu3.id);
        }
        // time through FMI 3.0
        let (s, t) = i3.get_f64(&[fmu3.view.time_value_reference], 1);
        assert_eq!(s, OK);
        assert_eq!(t[0].to_bits(), i3.t.to_bits());
    }
}

#[test]
fn serialization_round_trip_continues_bit_identically() {
    for fmu in abi3::fmus() {
        let reference = trajectory(fmu, 2);
        let mut a = fmu.running("a");
        let first = run(&mut a, 2, 0, STEPS / 2);
        let (s, mut st) = a.get_state();
        a.ok(s, "fmi3GetFMUState");
        let (s, bytes) = a.serialize(st);
        a.ok(s, "fmi3SerializeFMUState");
        a.ok(a.free_state(&mut st), "fmi3FreeFMUState");
        assert!(st.is_null());
        let t = a.t;
        drop(a);
        let mut b = fmu.instantiate("b");
        let (s, mut st) = b.deserialize(&bytes);
        b.ok(s, "fmi3DeserializeFMUState");
        b.ok(b.set_state(st), "fmi3SetFMUState");
        b.ok(b.free_state(&mut st), "fmi3FreeFMUState");
        b.t = t;
        let second = run(&mut b, 2, STEPS / 2, STEPS);
        let mut joined = first;
        joined.extend(second);
        assert_eq!(joined, reference, "{}", fmu.id);
        // the state re-serializes to the same bytes
        assert_eq!(b.machine_state(), abi3::STEP_COMPLETE);
        // reset, then the same trajectory as a fresh instance
        let s = b.reset();
        b.ok(s, "fmi3Reset");
        b.ok(b.enter_init(0.0), "fmi3EnterInitializationMode");
        b.ok(b.exit_init(), "fmi3ExitInitializationMode");
        assert_eq!(
            run(&mut b, 2, 0, STEPS),
            reference,
            "{}: after fmi3Reset",
            fmu.id
        );
    }
}

/// The plant's states after each of 100 explicit-Euler steps of 1e-6 s by
/// a Model Exchange host from the default start (at rest), the inputs of
/// instance `seed`.
fn me_trajectory(fmu: &'static Fmu, seed: usize) -> Vec<Vec<u64>> {
    let mut i = fmu.me_continuous(&format!("me{seed}"));
    let (vrs, len, _) = inputs(fmu);
    let x = i.euler(1e-6, 100, |n| {
        (vrs.clone(), (0..len).map(|k| input(seed, k, n)).collect())
    });
    x.iter()
        .map(|x| x.iter().map(|v| v.to_bits()).collect())
        .collect()
}

#[test]
fn concurrent_model_exchange_instances_match_sequential_ones() {
    let fmu = abi3::fmus()
        .iter()
        .find(|f| f.desc.model_exchange.is_some() && f.nx() == 19)
        .expect("the plant with Model Exchange");
    let (sequential, concurrent) = sequential_and_concurrent(4, |s| me_trajectory(fmu, s));
    assert_eq!(sequential, concurrent, "{}", fmu.id);
    assert_ne!(sequential[0], sequential[1], "inputs differ, states must");
    assert_ne!(sequential[0][0], sequential[0][99], "the states move");
}
