//! The plant's directional derivatives through the C ABI of the built
//! binary (`fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`):
//!
//! * every column of the full Jacobian (the state derivatives and every Real
//!   output with respect to every continuous state and input) of a Model
//!   Exchange instance, at the Table 2 start and at a moving state, is in
//!   max-norm within 1e-6 relative of the central differences taken through
//!   `fmi2SetContinuousStates`/`fmi2GetDerivatives`/`fmi2GetReal` (inputs:
//!   `fmi2SetReal`) at steps 1e-6 and 1e-7 of the nominal value, which agree
//!   with each other to 1e-8 at these states;
//! * the FMI 3.0 instance at the same point gives the same columns bit for
//!   bit;
//! * the calls leave the instance as it was: the values read afterwards,
//!   and after host steps, are bit for bit those of a twin that made none;
//! * under Co-Simulation the outputs' derivatives with respect to the inputs
//!   at the communication point (only `qdd` depends on them) equal the
//!   differences of `fmi2GetReal` after `fmi2SetReal`;
//! * bad values: NULL arrays, unknown and non-Real value references, an
//!   unknown that is no output or state derivative, a known that is no
//!   state or input (Co-Simulation: no input), a non-finite seed, FMI 3.0
//!   counts that do not match: `fmi2Error`/`fmi3Error` with one message.

mod abi;
mod abi3;

use std::ffi::c_void;
use std::ptr::{null, null_mut};

const NX: usize = 19;

fn plant() -> &'static abi::Fmu {
    abi::fmus()
        .iter()
        .find(|f| f.desc.model_exchange.is_some())
        .expect("the plant has <ModelExchange>")
}

fn plant3() -> &'static abi3::Fmu {
    abi3::fmus()
        .iter()
        .find(|f| f.desc.model_exchange.is_some())
        .expect("the plant has <ModelExchange>")
}

/// The point of a Jacobian: the states and the inputs `tau` (`d` = 0).
#[derive(Clone)]
struct Point {
    z: Vec<f64>,
    tau: Vec<f64>,
}

/// The FMI 2.0 value references of the Jacobian's rows and columns.
struct Layout {
    /// The state derivatives (state order), then every Real output.
    unknowns: Vec<u32>,
    /// The states (in order), then the inputs `tau`, `d`.
    knowns: Vec<u32>,
    inputs: Vec<u32>,
    tau: Vec<u32>,
}

fn layout(f: &abi::Fmu) -> Layout {
    let ms = &f.desc.model_structure;
    let vr = |index: usize| f.desc.variables[index - 1].value_reference;
    let inputs: Vec<u32> = f.inputs().iter().map(|v| v.value_reference).collect();
    let mut unknowns: Vec<u32> = ms.derivatives.iter().map(|u| vr(u.index)).collect();
    unknowns.extend(f.real_outputs());
    let mut knowns: Vec<u32> = ms.states.iter().map(|&i| vr(i)).collect();
    knowns.extend(&inputs);
    let tau = (1..=6).map(|k| f.vr(&format!("tau[{k}]"))).collect();
    Layout {
        unknowns,
        knowns,
        inputs,
        tau,
    }
}

fn me2<'a>(i: &abi::Inst<'a>) -> &'a abi::MeFns {
    &i.fmu.lib.me
}

/// A Model Exchange instance in continuousTimeMode at `p`.
fn me_at(p: &Point, name: &str) -> abi::Inst<'static> {
    let f = plant();
    let mut i = f.instantiate_me(name);
    let s = i.setup(0.0);
    i.ok(s, "fmi2SetupExperiment");
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    i.ok(i.exit_init(), "fmi2ExitInitializationMode");
    i.ok(
        unsafe { (me2(&i).fmi2EnterContinuousTimeMode)(i.c) },
        "fmi2EnterContinuousTimeMode",
    );
    set_point(&i, p);
    i
}

fn set_point(i: &abi::Inst<'_>, p: &Point) {
    let l = layout(i.fmu);
    i.ok(
        unsafe { (me2(i).fmi2SetContinuousStates)(i.c, p.z.as_ptr(), NX) },
        "fmi2SetContinuousStates",
    );
    i.ok(i.set_reals(&l.tau, &p.tau), "fmi2SetReal tau");
}

/// The state derivatives, then the Real outputs.
fn values(i: &abi::Inst<'_>) -> Vec<f64> {
    let mut dz = vec![f64::NAN; NX];
    i.ok(
        unsafe { (me2(i).fmi2GetDerivatives)(i.c, dz.as_mut_ptr(), NX) },
        "fmi2GetDerivatives",
    );
    let (s, y) = i.get_reals(&i.fmu.real_outputs());
    i.ok(s, "fmi2GetReal");
    dz.extend(y);
    dz
}

/// The Table 2 start (the FMU's defaults) and a moving state: the start
/// pose with bending rates of 0.02 to 0.12 rad/s and the base turned by
/// 0.4 rad, under the holding torque. Where the accelerations are large
/// (a torque far from holding), one rounding unit of them over the step
/// 1e-7 is more than 1e-8 of a column, and the two steps disagree by that.
fn points() -> Vec<(&'static str, Point)> {
    let f = plant();
    let start = Point {
        z: start_states(),
        tau: start_tau(f),
    };
    let mut z = start.z.clone();
    for k in 0..6 {
        z[6 + k] = 0.02 * (k as f64 + 1.0) * if k % 2 == 0 { 1.0 } else { -1.0 };
    }
    let (c, s) = (0.2f64.cos(), 0.2f64.sin());
    z[15..19].copy_from_slice(&[c, 0.6 * s, -0.8 * s, 0.0]);
    let tau = start.tau.clone();
    vec![("Table 2 start", start), ("moving", Point { z, tau })]
}

fn start_tau(f: &abi::Fmu) -> Vec<f64> {
    (1..=6)
        .map(|k| abi::start(f.var(&format!("tau[{k}]")).unwrap()).unwrap())
        .collect()
}

fn start_states() -> Vec<f64> {
    let f = plant();
    let mut i = f.instantiate_me("z0");
    let s = i.setup(0.0);
    i.ok(s, "fmi2SetupExperiment");
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    i.ok(i.exit_init(), "fmi2ExitInitializationMode");
    let mut z = vec![f64::NAN; NX];
    i.ok(
        unsafe { (me2(&i).fmi2GetContinuousStates)(i.c, z.as_mut_ptr(), NX) },
        "fmi2GetContinuousStates",
    );
    z
}

/// The nominal value of every known (states: the FMU's; inputs, which
/// declare none, as the FMU takes them: `tau` the bending stiffness `K` of
/// the default parameters, `d` 1 rad/s^2, each at least its magnitude).
fn nominals(i: &abi::Inst<'_>, p: &Point) -> Vec<f64> {
    let mut n = vec![f64::NAN; NX];
    i.ok(
        unsafe { (me2(i).fmi2GetNominalsOfContinuousStates)(i.c, n.as_mut_ptr(), NX) },
        "fmi2GetNominalsOfContinuousStates",
    );
    let k = spacerobot::model::Params::default().stiffness();
    n.extend(p.tau.iter().map(|t| t.abs().max(k)));
    n.extend([1.0; 6]);
    n
}

/// Column `j` by central differences at step `h` through the setters.
fn difference(i: &abi::Inst<'_>, p: &Point, l: &Layout, j: usize, h: f64) -> Vec<f64> {
    let side = |sign: f64| {
        if j < NX {
            let mut z = p.z.clone();
            z[j] += sign * h;
            i.ok(
                unsafe { (me2(i).fmi2SetContinuousStates)(i.c, z.as_ptr(), NX) },
                "fmi2SetContinuousStates",
            );
        } else {
            let vr = l.inputs[j - NX];
            let (s, u) = i.get_reals(&[vr]);
            i.ok(s, "fmi2GetReal");
            i.ok(i.set_reals(&[vr], &[u[0] + sign * h]), "fmi2SetReal");
            let v = values(i);
            i.ok(i.set_reals(&[vr], &u), "fmi2SetReal");
            return v;
        }
        values(i)
    };
    let (plus, minus) = (side(1.0), side(-1.0));
    set_point(i, p);
    plus.iter()
        .zip(&minus)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect()
}

/// Column `j` by `fmi2GetDirectionalDerivative`.
fn directional(i: &abi::Inst<'_>, l: &Layout, j: usize) -> Vec<f64> {
    let mut out = vec![f64::NAN; l.unknowns.len()];
    let s = unsafe {
        (i.fmu.fns().fmi2GetDirectionalDerivative)(
            i.c,
            l.unknowns.as_ptr(),
            l.unknowns.len(),
            &l.knowns[j],
            1,
            &1.0,
            out.as_mut_ptr(),
        )
    };
    i.ok(s, "fmi2GetDirectionalDerivative");
    out
}

fn max_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    max_norm(&d) / max_norm(b).max(f64::MIN_POSITIVE)
}

/// The FMI 3.0 Model Exchange instance at `p`.
fn me3_at(p: &Point) -> abi3::Inst<'static> {
    let fmu = plant3();
    let log = Box::new(abi3::LogBox::default());
    let t = std::ffi::CString::new(fmu.token.as_str()).unwrap();
    let c = unsafe {
        (fmu.fns().fmi3InstantiateModelExchange)(
            c"jac3".as_ptr(),
            t.as_ptr(),
            null(),
            false,
            true,
            &*log as *const abi3::LogBox as *mut c_void,
            Some(abi3::logger),
        )
    };
    assert!(!c.is_null());
    let i = abi3::Inst {
        fmu,
        c,
        log,
        t: 0.0,
    };
    i.ok(i.enter_init(0.0), "fmi3EnterInitializationMode");
    i.ok(i.exit_init(), "fmi3ExitInitializationMode");
    i.ok(
        unsafe { (i.f().fmi3EnterContinuousTimeMode)(i.c) },
        "fmi3EnterContinuousTimeMode",
    );
    i.ok(
        unsafe { (i.f().fmi3SetContinuousStates)(i.c, p.z.as_ptr(), NX) },
        "fmi3SetContinuousStates",
    );
    i.ok(
        i.set_f64(&[fmu.var("tau").value_reference], &p.tau),
        "fmi3SetFloat64 tau",
    );
    i
}

/// The FMI 3.0 value references of the unknowns (derivative arrays, then
/// the Float64 outputs) and of the knowns (state arrays, `tau`, `d`), with
/// each known's length.
fn layout3() -> (Vec<u32>, usize, Vec<(u32, usize)>) {
    let fmu = plant3();
    let arrays = ["state.x", "state.xd", "state.r0", "state.quat"];
    let mut unknowns: Vec<u32> = arrays
        .iter()
        .map(|a| fmu.var(&format!("der({a})")).value_reference)
        .collect();
    let (outs, n_out) = fmu.float_outputs();
    unknowns.extend(outs);
    let knowns = arrays
        .iter()
        .chain(&["tau", "d"])
        .map(|a| {
            let v = fmu.var(a);
            (v.value_reference, v.len())
        })
        .collect();
    (unknowns, NX + n_out, knowns)
}

/// Column `j` by `fmi3GetDirectionalDerivative` (the known's array with
/// the seed 1 at the element of `j`).
fn directional3(i: &abi3::Inst<'_>, j: usize) -> Vec<f64> {
    let (unknowns, n, knowns) = layout3();
    let (mut first, mut k) = (0, 0);
    while j >= first + knowns[k].1 {
        first += knowns[k].1;
        k += 1;
    }
    let mut seed = vec![0.0; knowns[k].1];
    seed[j - first] = 1.0;
    let mut out = vec![f64::NAN; n];
    let s = unsafe {
        (i.f().fmi3GetDirectionalDerivative)(
            i.c,
            unknowns.as_ptr(),
            unknowns.len(),
            &knowns[k].0,
            1,
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            n,
        )
    };
    i.ok(s, "fmi3GetDirectionalDerivative");
    out
}

#[test]
fn every_column_equals_central_differences_in_both_standards() {
    let f = plant();
    let l = layout(f);
    assert_eq!(l.knowns.len(), NX + 12);
    for (name, p) in points() {
        let i = me_at(&p, "jac");
        let i3 = me3_at(&p);
        let nom = nominals(&i, &p);
        let (mut worst, mut worst_steps) = ((0.0, 0), (0.0, 0));
        assert_eq!(nom.len(), l.knowns.len());
        for (j, &n) in nom.iter().enumerate() {
            let fd6 = difference(&i, &p, &l, j, 1e-6 * n);
            let fd7 = difference(&i, &p, &l, j, 1e-7 * n);
            let dd = directional(&i, &l, j);
            let steps = rel(&fd7, &fd6);
            let err = rel(&dd, &fd6).max(rel(&dd, &fd7));
            if steps > worst_steps.0 {
                worst_steps = (steps, j);
            }
            if err > worst.0 {
                worst = (err, j);
            }
            let known = &f.desc.variables[f
                .desc
                .variables
                .iter()
                .position(|v| v.value_reference == l.knowns[j])
                .unwrap()]
            .name;
            assert!(
                steps <= 1e-8,
                "{name}: the differences of {known} at 1e-6 and 1e-7 differ by {steps:e}"
            );
            assert!(
                err <= 1e-6,
                "{name}: the directional derivative along {known} is {err:e} from the differences"
            );
            let dd3 = directional3(&i3, j);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&dd3), bits(&dd), "{name}: FMI 3.0 column of {known}");
        }
        eprintln!(
            "{name}: worst column error {:.2e} (known {}), worst step agreement {:.2e} (known {})",
            worst.0, worst.1, worst_steps.0, worst_steps.1
        );
    }
}

#[test]
fn the_calls_leave_the_instance_as_it_was() {
    let f = plant();
    let l = layout(f);
    let (_, p) = points().pop().unwrap();
    let (a, b) = (me_at(&p, "a"), me_at(&p, "b"));
    let before = values(&a);
    for j in 0..l.knowns.len() {
        directional(&a, &l, j);
    }
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&values(&a)), bits(&before));
    // three explicit-Euler host steps of 0.1 ms on both
    for i in [&a, &b] {
        let mut z = p.z.clone();
        for k in 1..=3 {
            let v = values(i);
            for (x, d) in z.iter_mut().zip(&v[..NX]) {
                *x += 1e-4 * d;
            }
            i.ok(
                unsafe { (me2(i).fmi2SetTime)(i.c, 1e-4 * k as f64) },
                "fmi2SetTime",
            );
            i.ok(
                unsafe { (me2(i).fmi2SetContinuousStates)(i.c, z.as_ptr(), NX) },
                "fmi2SetContinuousStates",
            );
            let (mut e, mut t) = (0, 0);
            let s = unsafe { (me2(i).fmi2CompletedIntegratorStep)(i.c, 1, &mut e, &mut t) };
            i.ok(s, "fmi2CompletedIntegratorStep");
        }
    }
    assert_eq!(bits(&values(&a)), bits(&values(&b)));
}

#[test]
fn co_simulation_gives_the_outputs_derivatives_with_respect_to_the_inputs() {
    let f = plant();
    let l = layout(f);
    let mut i = f.initialized("cs", &[]);
    let s = i.step(1e-3);
    i.ok(s, "fmi2DoStep");
    let outputs = f.real_outputs();
    let qdd: Vec<u32> = (1..=6).map(|k| f.vr(&format!("qdd[{k}]"))).collect();
    let mut worst: f64 = 0.0;
    for &known in &l.inputs {
        let mut dd = vec![f64::NAN; outputs.len()];
        let s = unsafe {
            (f.fns().fmi2GetDirectionalDerivative)(
                i.c,
                outputs.as_ptr(),
                outputs.len(),
                &known,
                1,
                &1.0,
                dd.as_mut_ptr(),
            )
        };
        i.ok(s, "fmi2GetDirectionalDerivative");
        let (s, u) = i.get_reals(&[known]);
        i.ok(s, "fmi2GetReal");
        let k = spacerobot::model::Params::default().stiffness();
        let h = 1e-6
            * if l.tau.contains(&known) {
                k.max(u[0].abs())
            } else {
                1.0
            };
        let side = |x: f64| {
            i.ok(i.set_reals(&[known], &[x]), "fmi2SetReal");
            let (s, y) = i.get_reals(&outputs);
            i.ok(s, "fmi2GetReal");
            y
        };
        let (plus, minus) = (side(u[0] + h), side(u[0] - h));
        side(u[0]);
        let fd: Vec<f64> = plus
            .iter()
            .zip(&minus)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect();
        for (k, &vr) in outputs.iter().enumerate() {
            if !qdd.contains(&vr) {
                assert_eq!(dd[k], 0.0, "only qdd depends on the inputs");
            }
        }
        worst = worst.max(rel(&dd, &fd));
    }
    eprintln!("Co-Simulation: worst column error {worst:.2e}");
    assert!(worst <= 1e-6, "{worst:e}");
}

/// One call of `fmi2GetDirectionalDerivative` on a fresh instance; its
/// status and error lines.
fn bad2(
    i: &abi::Inst<'_>,
    unknowns: *const u32,
    nu: usize,
    knowns: *const u32,
    nk: usize,
    seed: *const f64,
    out: *mut f64,
) -> (abi::RawStatus, Vec<String>) {
    i.clear_log();
    let s = unsafe {
        (i.fmu.fns().fmi2GetDirectionalDerivative)(i.c, unknowns, nu, knowns, nk, seed, out)
    };
    (s, i.error_lines().into_iter().map(|l| l.message).collect())
}

/// A bad call: what it is, the unknown and known value references, the
/// number of unknowns, whether the unknowns are NULL, the seed and the
/// message expected.
type BadCase = (&'static str, [u32; 2], usize, bool, f64, &'static str);

#[test]
fn bad_values_are_errors_with_a_message() {
    let f = plant();
    let p = points().remove(0);
    let der = f.vr("der(state.xd[1])");
    let (state, tau) = (f.vr("state.x[1]"), f.vr("tau[1]"));
    let (q, integrator, q_start) = (
        f.vr("q[1]"),
        f.vr("contract.integrator"),
        f.vr("q_start[1]"),
    );
    let mut out = [0.0; 2];
    let o = out.as_mut_ptr();
    let cases: Vec<BadCase> = vec![
        (
            "NULL unknowns",
            [0, 0],
            1,
            true,
            1.0,
            "argument vUnknown_ref is NULL",
        ),
        (
            "unknown vr",
            [999_999, tau],
            1,
            false,
            1.0,
            "unknown value reference 999999",
        ),
        (
            "Integer unknown",
            [integrator, tau],
            1,
            false,
            1.0,
            "is of type Integer, not Real",
        ),
        (
            "parameter unknown",
            [q_start, tau],
            1,
            false,
            1.0,
            "cannot be an unknown",
        ),
        ("output known", [der, q], 1, false, 1.0, "cannot be a known"),
        (
            "NaN seed",
            [der, state],
            1,
            false,
            f64::NAN,
            "seed element 1",
        ),
    ];
    for (what, vr, n, null_unknowns, seed, message) in cases {
        let i = me_at(&p.1, "bad");
        let unknowns = if null_unknowns {
            null()
        } else {
            &vr[0] as *const u32
        };
        let (s, errors) = bad2(&i, unknowns, n, &vr[1], 1, &seed, o);
        assert_eq!(s, abi::ERROR, "{what}");
        assert_eq!(errors.len(), 1, "{what}: {errors:?}");
        assert!(
            errors[0].starts_with("fmi2GetDirectionalDerivative:") && errors[0].contains(message),
            "{what}: {errors:?}"
        );
    }
    // NULL knowns, seed and result with lengths > 0
    for (k, what) in ["vKnown_ref", "dvKnown", "dvUnknown"].iter().enumerate() {
        let i = me_at(&p.1, "null");
        let seed = 1.0;
        let (s, errors) = bad2(
            &i,
            &der,
            1,
            if k == 0 { null() } else { &state },
            1,
            if k == 1 { null() } else { &seed },
            if k == 2 { null_mut() } else { o },
        );
        assert_eq!(s, abi::ERROR, "{what}");
        assert!(
            errors[0].contains(&format!("argument {what} is NULL")),
            "{errors:?}"
        );
    }
    // Co-Simulation: a state is no known
    let i = f.initialized("cs", &[]);
    let output = f.real_outputs()[0];
    let (s, errors) = bad2(&i, &output, 1, &state, 1, &1.0, o);
    assert_eq!(s, abi::ERROR);
    assert!(errors[0].contains("must be an input"), "{errors:?}");
    // FMI 3.0: counts that do not match the arrays
    let fmu = plant3();
    let (dx, x) = (
        fmu.var("der(state.xd)").value_reference,
        fmu.var("state.x").value_reference,
    );
    let mut out6 = [0.0; 6];
    for (n_seed, n_out, what) in [(5, 6, "nSeed = 5"), (6, 7, "nSensitivity = 7")] {
        let seed = [1.0; 6];
        let i3 = me3_at(&p.1);
        let s = unsafe {
            (i3.f().fmi3GetDirectionalDerivative)(
                i3.c,
                &dx,
                1,
                &x,
                1,
                seed.as_ptr(),
                n_seed,
                out6.as_mut_ptr(),
                n_out,
            )
        };
        assert_eq!(s, abi3::ERROR, "{what}");
        assert!(i3.last_error().contains(what), "{}", i3.last_error());
    }
}
