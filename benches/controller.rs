//! Cost of one controller communication step through its FMU model code:
//! set the 32 measured inputs, read every output, `do_step` of 1 ms (the FMI
//! layer adds well under 1 us on top, see `benches/fmi_step.rs`), in
//! Gauss-Seidel order and in Jacobi order (where `ctrl.delay` predicts the
//! state one sample ahead), side by side.
//!
//! Run: `cargo bench --bench controller`

use spacerobot::fmi::ModelLog;
use spacerobot::fmus::{controller, plant};
use std::time::Instant;

struct NoLog;
impl ModelLog for NoLog {
    fn warning(&mut self, _: &str) {}
    fn event(&mut self, _: &str) {}
    fn integrator(&mut self, _: &str) {}
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn main() {
    let pd = plant::description();
    let cd = controller::description();
    let names: Vec<String> = [
        "q",
        "qd",
        "base.r",
        "base.quat",
        "base.v",
        "base.w",
        "ee.r",
        "ee.quat",
    ]
    .iter()
    .zip([6, 6, 3, 4, 3, 3, 3, 4])
    .flat_map(|(n, k)| (1..=k).map(move |i| format!("{n}[{i}]")))
    .collect();
    let pv: Vec<u32> = names
        .iter()
        .map(|n| pd.variable_by_name(n).unwrap().value_reference)
        .collect();
    let cv: Vec<u32> = names
        .iter()
        .map(|n| cd.variable_by_name(n).unwrap().value_reference)
        .collect();
    let tau_c: Vec<u32> = (1..=6)
        .map(|i| {
            cd.variable_by_name(&format!("tau[{i}]"))
                .unwrap()
                .value_reference
        })
        .collect();
    let tau_p: Vec<u32> = (1..=6)
        .map(|i| {
            pd.variable_by_name(&format!("tau[{i}]"))
                .unwrap()
                .value_reference
        })
        .collect();
    let outs: Vec<u32> = cd
        .variables
        .iter()
        .filter(|v| v.causality == model_description::Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    let delay_vr = cd.variable_by_name("ctrl.delay").unwrap().value_reference;
    let io = Io {
        pv,
        cv,
        tau_c,
        tau_p,
        outs,
    };
    // side by side in one run (the machine is shared): Gauss-Seidel order
    // with the prediction off and at its default (auto: the reads come
    // after the set, so nothing is predicted), Jacobi order with auto (the
    // read before the set predicts) and with the prediction off
    let cases = [
        ("Gauss-Seidel, ctrl.delay = off ", false, 1),
        ("Gauss-Seidel, ctrl.delay = auto", false, 3),
        ("Jacobi,       ctrl.delay = auto", true, 3),
        ("Jacobi,       ctrl.delay = off ", true, 1),
    ];
    let mut times = vec![Vec::new(); cases.len()];
    let mut plant_times = Vec::new();
    for _round in 0..5 {
        for (i, (_, jacobi, delay)) in cases.iter().enumerate() {
            let (tc, tp) = run(&io, delay_vr, *delay, *jacobi);
            times[i].push(tc);
            plant_times.push(tp);
        }
    }
    println!(
        "controller communication step (set {} inputs, get {} outputs, do_step 1 ms), default plant (modal), 300 steps from the Table 2 start, median of 5 rounds:",
        io.cv.len(),
        io.outs.len()
    );
    for ((name, _, _), t) in cases.iter().zip(times) {
        println!("  {name}: {:7.2} us", median(t) * 1e6);
    }
    println!(
        "plant do_step 1 ms (default, modal), same runs:  {:7.2} us",
        median(plant_times) * 1e6
    );
}

struct Io {
    pv: Vec<u32>,
    cv: Vec<u32>,
    tau_c: Vec<u32>,
    tau_p: Vec<u32>,
    outs: Vec<u32>,
}

/// Mean controller and plant time per step (s) of 300 steps of the closed
/// loop; in Jacobi order `tau` (and every output) is read before the
/// measured inputs are set.
fn run(io: &Io, delay_vr: u32, delay: i32, jacobi: bool) -> (f64, f64) {
    let mut p = plant::instantiate();
    p.exit_initialization_mode(&mut NoLog).unwrap();
    let mut c = controller::instantiate();
    c.set_integer(delay_vr, delay).unwrap();
    for (a, b) in io.pv.iter().zip(&io.cv) {
        let v = p.get_real(*a);
        c.set_real(*b, v).unwrap();
    }
    c.exit_initialization_mode(&mut NoLog).unwrap();
    let h = 1e-3;
    let n = 300;
    let (mut tc, mut tp) = (0.0, 0.0);
    for k in 0..n {
        let t = k as f64 * h;
        let meas: Vec<f64> = io.pv.iter().map(|vr| p.get_real(*vr)).collect();
        let s = Instant::now();
        let read = |c: &mut Box<dyn spacerobot::fmi::FmuModel>| {
            let mut acc = 0.0;
            for vr in &io.outs {
                acc += c.get_real(*vr);
            }
            std::hint::black_box(acc);
            io.tau_c
                .iter()
                .map(|vr| c.get_real(*vr))
                .collect::<Vec<f64>>()
        };
        let mut tau = Vec::new();
        if jacobi {
            tau = read(&mut c);
        }
        for (vr, v) in io.cv.iter().zip(&meas) {
            c.set_real(*vr, *v).unwrap();
        }
        if !jacobi {
            tau = read(&mut c);
        }
        c.do_step(t, h, &mut NoLog).unwrap();
        tc += s.elapsed().as_secs_f64();
        for (b, u) in io.tau_p.iter().zip(&tau) {
            p.set_real(*b, *u).unwrap();
        }
        let s = Instant::now();
        p.do_step(t, h, &mut NoLog).unwrap();
        tp += s.elapsed().as_secs_f64();
    }
    (tc / n as f64, tp / n as f64)
}
