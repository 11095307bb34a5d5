//! What steps off the controller's sample grid cost: the combined scenario
//! (every default, Gauss-Seidel) stepped with random steps in [0.5, 1.5] ms
//! (a fixed sequence) or with a constant step, against `ctrl.Ts` = 1 ms.
//! Prints the steps that jumped over a sample instant (the controller's
//! `fmi2Terminate` warning), the calls that answered `fmi2Warning`, the
//! final end-effector error `err.pos` and the shape error `|x(q) - x(q_d)|`.
//!
//! ```text
//! cargo run --release -p fmu-build -- build
//! cargo run --release -p fmu-build --example off_grid -- random 3
//! cargo run --release -p fmu-build --example off_grid -- 0.01 15
//! ```

use anyhow::anyhow;
use fmu_build::cosim::{vector_names, Coupled};

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = || anyhow!("usage: off_grid (random | STEP) SECONDS");
    let (kind, seconds) = match args.as_slice() {
        [k, s] => (k.clone(), s.parse::<f64>().map_err(|_| usage())?),
        _ => return Err(usage()),
    };
    let fixed = if kind == "random" {
        None
    } else {
        Some(kind.parse::<f64>().map_err(|_| usage())?)
    };
    let dir = fmu_build::cargo::target_dir().join("fmu");
    let mut lp = Coupled::start(
        &dir.join("ContinuumSpaceRobot.fmu"),
        &dir.join("ExplicitTimeController.fmu"),
        (0.0, seconds + 0.01),
        &[],
        &[],
    )?;
    lp.ctrl.log_categories(&["logStatusWarning"])?;
    let q_vrs = lp.plant.real_vrs(&vector_names("q", 6))?;
    let c_names: Vec<String> = vector_names("q_d", 6)
        .into_iter()
        .chain(["err.pos".to_string()])
        .collect();
    let c_vrs = lp.ctrl.real_vrs(&c_names)?;
    // xorshift64: a fixed sequence of steps in [0.5, 1.5] ms
    let mut z: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next_h = || match fixed {
        Some(h) => h,
        None => {
            z ^= z << 13;
            z ^= z >> 7;
            z ^= z << 17;
            5e-4 + 1e-3 * (z >> 11) as f64 / (1u64 << 53) as f64
        }
    };
    let (mut t, mut steps) = (0.0, 0u64);
    while t < seconds - 1e-9 {
        let h = next_h().min(seconds - t);
        lp.exchange()?;
        lp.step(t, h)?;
        t += h;
        steps += 1;
    }
    lp.exchange()?;
    let mut q = [0.0; 6];
    let mut c = [0.0; 7];
    lp.plant.get_reals(&q_vrs, &mut q)?;
    lp.ctrl.get_reals(&c_vrs, &mut c)?;
    lp.ctrl.terminate()?;
    let q_d: [f64; 6] = std::array::from_fn(|i| c[i]);
    let shape = fmu_build::mainjob::shape_error(&q, &q_d);
    println!(
        "steps {kind}, {seconds} s: {steps} steps; final err.pos {:.3e} m, shape error {:.3e} rad",
        c[6], shape
    );
    println!(
        "controller calls answering fmi2Warning: {:?}",
        lp.ctrl.warnings
    );
    for m in lp.ctrl.take_messages() {
        println!("  {m}");
    }
    Ok(())
}
