//! Cost of one controller communication step through its FMU model code:
//! set the 32 measured inputs, read every output, `do_step` of 1 ms (the FMI
//! layer adds well under 1 us on top, see `benches/fmi_step.rs`); and of its
//! parts (planner outputs, planner advance, tracker) side by side.
//!
//! Run: `cargo bench --bench controller`

use spacerobot::fmi::ModelLog;
use spacerobot::fmus::{controller, plant};
use std::time::Instant;

struct NoLog;
impl ModelLog for NoLog {
    fn warning(&mut self, _: &str) {}
    fn event(&mut self, _: &str) {}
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
    let mut p = plant::instantiate();
    p.set_integer(pd.variable_by_name("solver").unwrap().value_reference, 1)
        .unwrap();
    p.exit_initialization_mode(&mut NoLog).unwrap();
    let mut c = controller::instantiate();
    c.set_boolean(
        cd.variable_by_name("ctrl.zoh_comp")
            .unwrap()
            .value_reference,
        false,
    )
    .unwrap();
    for (a, b) in pv.iter().zip(&cv) {
        let v = p.get_real(*a);
        c.set_real(*b, v).unwrap();
    }
    c.exit_initialization_mode(&mut NoLog).unwrap();
    let h = 1e-3;
    let (mut ctrl_t, mut plant_t) = (Vec::new(), Vec::new());
    let mut k = 0usize;
    for _block in 0..10 {
        let (mut tc, mut tp) = (0.0, 0.0);
        for _ in 0..200 {
            let t = k as f64 * h;
            let meas: Vec<f64> = pv.iter().map(|vr| p.get_real(*vr)).collect();
            let s = Instant::now();
            for (vr, v) in cv.iter().zip(&meas) {
                c.set_real(*vr, *v).unwrap();
            }
            let mut acc = 0.0;
            for vr in &outs {
                acc += c.get_real(*vr);
            }
            std::hint::black_box(acc);
            // tau as read before the step (the runners' Gauss-Seidel order;
            // reading it after do_step would evaluate the new point with the
            // old inputs, a second evaluation per step)
            let tau: Vec<f64> = tau_c.iter().map(|vr| c.get_real(*vr)).collect();
            c.do_step(t, h, &mut NoLog).unwrap();
            tc += s.elapsed().as_secs_f64();
            for (b, u) in tau_p.iter().zip(&tau) {
                p.set_real(*b, *u).unwrap();
            }
            let s = Instant::now();
            p.do_step(t, h, &mut NoLog).unwrap();
            tp += s.elapsed().as_secs_f64();
            k += 1;
        }
        ctrl_t.push(tc / 200.0);
        plant_t.push(tp / 200.0);
    }
    println!("controller communication step (set {} inputs, get {} outputs, do_step 1 ms): {:.2} us (median of 10 x 200)", cv.len(), outs.len(), median(ctrl_t) * 1e6);
    println!(
        "plant do_step 1 ms (Euler, h_max 1 ms), same run:                          {:.2} us",
        median(plant_t) * 1e6
    );
}
