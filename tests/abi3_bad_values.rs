//! Bad values and NULL pointers at the FMI 3.0 getters and setters of every
//! registry FMU, through the real binary: fmi3Error, the error state, a
//! message that names the variable, and nothing changed.

mod abi3;

use std::ptr::{null, null_mut};

use abi3::*;
use model_description::fmi3::Type3;
use model_description::Causality;

fn err(i: &Inst, s: Status, start: &str, contains: &[&str]) {
    assert_eq!(s, ERROR, "{}: {start}: {:?}", i.fmu.id, i.lines());
    let e = i.last_error();
    assert!(
        e.starts_with(start),
        "{}: expected {start:?}, got {e:?}",
        i.fmu.id
    );
    for c in contains {
        assert!(e.contains(c), "{}: {e:?} lacks {c:?}", i.fmu.id);
    }
    assert!(e.ends_with(ERROR_STATE_NEXT3), "{e}");
    assert_eq!(i.machine_state(), ERROR_STATE, "{}", i.fmu.id);
}

fn float_input(fmu: &Fmu) -> (u32, String, Vec<f64>) {
    let v = fmu.select(|v, c| c == Causality::Input && v.var_type == Type3::Float64)[0];
    let starts = v
        .elements
        .iter()
        .map(|&p| fmu.desc.variables[p].start_as_f64().unwrap())
        .collect();
    (v.value_reference, v.name.clone(), starts)
}

#[test]
fn float64_bad_values_are_refused_and_change_nothing() {
    for fmu in fmus() {
        let (vr, name, starts) = float_input(fmu);
        let n = starts.len();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let i = fmu.running("nan");
            let mut v = starts.clone();
            v[n - 1] = bad;
            let s = i.set_f64(&[vr], &v);
            err(
                &i,
                s,
                "fmi3SetFloat64: value ",
                &[
                    &format!("of variable '{name}[{n}]'"),
                    "is not finite; nothing was set",
                ],
            );
            let (s, now) = i.get_f64(&[vr], n);
            assert_eq!(s, OK);
            assert_eq!(now, starts, "{}: nothing was set", fmu.id);
        }
        // nValues off by one either way
        for m in [n - 1, n + 1] {
            let i = fmu.running("count");
            let v = vec![0.125; m];
            let s = i.set_f64(&[vr], &v);
            err(
                &i,
                s,
                &format!(
                    "fmi3SetFloat64: nValues = {m}, but the value references address {n} values"
                ),
                &[],
            );
            let (s, now) = i.get_f64(&[vr], n);
            assert_eq!((s, now), (OK, starts.clone()));
            let i = fmu.running("count");
            let (s, _) = i.get_f64(&[vr], m);
            err(
                &i,
                s,
                &format!(
                    "fmi3GetFloat64: nValues = {m}, but the value references address {n} values"
                ),
                &[],
            );
        }
        // an element's FMI 2.0 value reference is no FMI 3.0 one (if the array has more than one)
        if n > 1 {
            let i = fmu.running("elem");
            let (s, _) = i.get_f64(&[vr + 1], 1);
            err(
                &i,
                s,
                &format!("fmi3GetFloat64: unknown value reference {}", vr + 1),
                &[],
            );
        }
        // wrong types
        let i = fmu.running("type");
        let (s, _) = i.get_i32(&[vr], n);
        err(&i, s, &format!("fmi3GetInt32: variable '{name}' (vr {vr}, {n} elements) is of type Float64, not Int32"), &[]);
        let i = fmu.running("type");
        let s = i.set_i64(&[vr], &vec![0; n]);
        err(&i, s, &format!("fmi3SetInt64: variable '{name}' (vr {vr}, {n} elements) is of type Float64, not Enumeration"), &[]);
        let i = fmu.running("type");
        let s = unsafe { (i.f().fmi3SetUInt8)(i.c, &vr, 1, [0u8; 8].as_ptr(), n) };
        err(&i, s, &format!("fmi3SetUInt8: variable '{name}' (vr {vr}, {n} elements) is of type Float64, not UInt8"), &[]);
        // time: readable, not settable
        let tvr = fmu.view.time_value_reference;
        let i = fmu.running("time");
        let s = i.set_f64(&[tvr], &[1.0]);
        err(&i, s, &format!("fmi3SetFloat64: variable 'time' (vr {tvr}) is the independent variable and cannot be set"), &[]);
        // outputs cannot be set, named by element
        let out = fmu.select(|v, c| c == Causality::Output && v.var_type == Type3::Float64)[0];
        let i = fmu.running("out");
        let s = i.set_f64(&[out.value_reference], &vec![0.0; out.len()]);
        err(
            &i,
            s,
            &format!("fmi3SetFloat64: variable '{}", out.name),
            &["causality output", "nothing was set"],
        );
    }
}

#[test]
fn null_pointers() {
    for fmu in fmus() {
        let (vr, _, starts) = float_input(fmu);
        let n = starts.len();
        let i = fmu.running("null");
        let s = unsafe { (i.f().fmi3SetFloat64)(i.c, &vr, 1, null(), n) };
        err(&i, s, "fmi3SetFloat64: argument values is NULL", &[]);
        let i = fmu.running("null");
        let s = unsafe { (i.f().fmi3GetFloat64)(i.c, null(), 1, [0.0; 8].as_mut_ptr(), n) };
        err(
            &i,
            s,
            "fmi3GetFloat64: argument valueReferences is NULL",
            &[],
        );
        let i = fmu.running("null");
        let s = unsafe { (i.f().fmi3GetNumberOfVariableDependencies)(i.c, vr, null_mut()) };
        err(
            &i,
            s,
            "fmi3GetNumberOfVariableDependencies: argument nDependencies is NULL",
            &[],
        );
        let i = fmu.running("null");
        let mut a = false;
        let s = unsafe {
            (i.f().fmi3DoStep)(
                i.c,
                0.0,
                1e-3,
                false,
                &mut a,
                null_mut(),
                null_mut(),
                null_mut(),
            )
        };
        err(&i, s, "fmi3DoStep: an output argument", &["is NULL"]);
        let i = fmu.running("null");
        let s = unsafe { (i.f().fmi3GetFMUState)(i.c, null_mut()) };
        err(&i, s, "fmi3GetFMUState: ", &["NULL"]);
    }
}

#[test]
fn enumerations_booleans_and_integers() {
    for fmu in fmus() {
        // parameters are settable in the instantiated state
        for v in fmu.select(|v, c| c == Causality::Parameter && v.var_type == Type3::Enumeration) {
            let vr = v.value_reference;
            let start = v.first(fmu.desc).start_as_f64().unwrap() as i64;
            let i = fmu.instantiate("enum");
            let (s, now) = i.get_i64(&[vr], 1);
            assert_eq!(s, ERROR, "getters are not allowed in instantiated");
            let _ = now;
            for bad in [i64::from(i32::MAX) + 1, i64::MIN] {
                let i = fmu.instantiate("enum");
                let s = i.set_i64(&[vr], &[bad]);
                err(&i, s, &format!("fmi3SetInt64: value {bad} of variable '{}' (vr {vr}) is no item of the Enumeration", v.name), &[]);
            }
            let i = fmu.instantiate("enum");
            let s = i.set_i32(&[vr], &[start as i32]);
            err(
                &i,
                s,
                &format!(
                    "fmi3SetInt32: variable '{}' (vr {vr}) is of type Enumeration, not Int32",
                    v.name
                ),
                &[],
            );
            let i = fmu.instantiate("enum");
            i.ok(i.set_i64(&[vr], &[start]), "fmi3SetInt64");
            i.ok(i.enter_init(0.0), "enter");
            let (s, now) = i.get_i64(&[vr], 1);
            assert_eq!((s, now), (OK, vec![start]), "{}", fmu.id);
        }
        for v in fmu.select(|v, c| c == Causality::Parameter && v.var_type == Type3::Boolean) {
            let vr = v.value_reference;
            for bad in [2u8, 255] {
                let i = fmu.instantiate("bool");
                let s = i.set_bool(&[vr], &[bad]);
                err(&i, s, &format!("fmi3SetBoolean: value {bad} of variable '{}' (vr {vr}) is not a C bool (0 or 1)", v.name), &[]);
            }
            let i = fmu.instantiate("bool");
            i.ok(i.set_bool(&[vr], &[0]), "fmi3SetBoolean");
            i.ok(i.enter_init(0.0), "enter");
            let (s, now) = i.get_bool(&[vr], 1);
            assert_eq!((s, now), (OK, vec![0]), "{}", fmu.id);
        }
        for v in fmu.select(|v, _| v.var_type == Type3::Int32) {
            let vr = v.value_reference;
            let i = fmu.running("int");
            let (s, _) = i.get_i64(&[vr], v.len());
            err(
                &i,
                s,
                &format!("fmi3GetInt64: variable '{}' (vr {vr}", v.name),
                &["is of type Int32, not Enumeration"],
            );
            let i = fmu.running("int");
            let (s, x) = i.get_i32(&[vr], v.len());
            assert_eq!(s, OK);
            assert!(x.iter().all(|&x| x != i32::MIN));
        }
    }
}
