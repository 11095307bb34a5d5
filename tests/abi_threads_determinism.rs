//! Issue items 5 and 6 through the C ABI of every registry FMU:
//! * N instances stepped concurrently in N threads are bit-identical to the
//!   same instances stepped one after another;
//! * two runs with the same inputs and parameters are bit-identical;
//! * a run interrupted by serialize, free, instantiate, deserialize and set
//!   continues bit-identically;
//! * fmi2Reset gives the same trajectory as a fresh instance.
//!
//! Inputs follow a fixed, instance-dependent signal so the instances differ.

mod abi;

use abi::{Fmu, Inst};
use model_description::VarType;

const STEPS: usize = 200;

/// Input value of input number `k` at step `n` for instance `seed`: small
/// and smooth (the plant's arm is stiff; torques of a few N.m).
fn input(seed: usize, k: usize, n: usize) -> f64 {
    let t = n as f64 * 1e-3;
    0.5 * ((seed as f64 + 1.0) * 0.7 + k as f64 * 1.3 + 9.0 * t).sin()
}

fn real_inputs(fmu: &Fmu) -> Vec<u32> {
    fmu.inputs()
        .iter()
        .filter(|v| matches!(v.var_type, VarType::Real { .. }))
        .map(|v| v.value_reference)
        .collect()
}

/// Applies the inputs of step `n` and steps; returns the bits of every Real.
fn advance(i: &mut Inst, seed: usize, n: usize, vrs: &[u32]) -> Vec<u64> {
    let vals: Vec<f64> = (0..vrs.len()).map(|k| input(seed, k, n)).collect();
    let s = i.set_reals(vrs, &vals);
    i.ok(s, "fmi2SetReal(inputs)");
    let s = i.step(1e-3);
    i.ok(s, "fmi2DoStep");
    i.real_bits()
}

fn run(fmu: &'static Fmu, seed: usize, from: usize, to: usize, i: &mut Inst) -> Vec<Vec<u64>> {
    let vrs = real_inputs(fmu);
    (from..to).map(|n| advance(i, seed, n, &vrs)).collect()
}

fn trajectory(fmu: &'static Fmu, seed: usize) -> Vec<Vec<u64>> {
    let mut i = fmu.initialized(&format!("inst{seed}"), &[]);
    run(fmu, seed, 0, STEPS, &mut i)
}

#[test]
fn concurrent_instances_match_sequential_ones() {
    const N: usize = 4;
    for fmu in abi::fmus() {
        let sequential: Vec<_> = (0..N).map(|s| trajectory(fmu, s)).collect();
        let concurrent: Vec<_> = std::thread::scope(|sc| {
            let hs: Vec<_> = (0..N)
                .map(|s| sc.spawn(move || trajectory(fmu, s)))
                .collect();
            hs.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for s in 0..N {
            assert!(
                sequential[s] == concurrent[s],
                "{}: instance {s} differs when run concurrently",
                fmu.id
            );
        }
        // and the instances really differ from each other
        assert!(
            sequential[0] != sequential[1],
            "{}: inputs had no effect",
            fmu.id
        );
        // interleaved: all N in one thread, one step each in turn
        let mut insts: Vec<_> = (0..N)
            .map(|s| fmu.initialized(&format!("inst{s}"), &[]))
            .collect();
        let vrs = real_inputs(fmu);
        for n in 0..STEPS {
            for (s, (i, seq)) in insts.iter_mut().zip(&sequential).enumerate() {
                assert!(
                    advance(i, s, n, &vrs) == seq[n],
                    "{}: interleaved instance {s} step {n}",
                    fmu.id
                );
            }
        }
        eprintln!("{}: {N} threads x {STEPS} steps bit-identical", fmu.id);
    }
}

#[test]
fn same_inputs_same_bits() {
    for fmu in abi::fmus() {
        assert!(trajectory(fmu, 7) == trajectory(fmu, 7), "{}", fmu.id);
    }
}

#[test]
fn interrupted_by_serialize_free_instantiate_deserialize() {
    for fmu in abi::fmus() {
        let whole = trajectory(fmu, 3);
        for cut in [0, 1, STEPS / 2] {
            let mut i = fmu.initialized("inst3", &[]);
            let mut got = run(fmu, 3, 0, cut, &mut i);
            let bytes = i.snapshot();
            let t = i.t;
            drop(i);
            let mut j = fmu.instantiate("inst3-again");
            let (s, mut st) = j.deserialize_state(&bytes);
            j.ok(s, "fmi2DeSerializeFMUstate");
            j.ok(j.set_state(st), "fmi2SetFMUstate");
            j.ok(j.free_state(&mut st), "fmi2FreeFMUstate");
            j.t = t;
            got.extend(run(fmu, 3, cut, STEPS, &mut j));
            assert!(
                got == whole,
                "{}: interrupted at step {cut}: trajectory differs",
                fmu.id
            );
            // the restored instance serializes to the same bytes it was made from
            // (the run went on, so compare a fresh round trip at the end)
            let b1 = j.snapshot();
            let (s, mut st) = j.deserialize_state(&b1);
            j.ok(s, "fmi2DeSerializeFMUstate");
            let (s, b2) = j.serialize_state(st);
            j.ok(s, "fmi2SerializeFMUstate");
            j.free_state(&mut st);
            assert_eq!(b1, b2, "{}: serialize(deserialize(b)) != b", fmu.id);
        }
    }
}

#[test]
fn reset_gives_the_trajectory_of_a_fresh_instance() {
    for fmu in abi::fmus() {
        let fresh = trajectory(fmu, 5);
        let mut i = fmu.initialized("inst5", &[]);
        // disturb it: other inputs, some steps, then an error
        let _ = run(fmu, 11, 0, 20, &mut i);
        assert_eq!(i.do_step_raw(i.t + 1.0, 1e-3), abi::ERROR);
        for round in 0..2 {
            i.reinitialize();
            let got = run(fmu, 5, 0, STEPS, &mut i);
            assert!(
                got == fresh,
                "{}: trajectory after reset #{round} differs from a fresh instance",
                fmu.id
            );
        }
    }
}
