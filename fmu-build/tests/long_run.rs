//! CI-short version of the long closed-loop run (`examples/long_run.rs`,
//! included here as a module): 2 simulated minutes of plant + controller
//! through the FMUs in the paper's scheme (Euler plant, `ctrl.zoh_comp =
//! false`, 1 ms steps, no disturbance), sampled every 5 s. Asserts:
//!
//! - every exchanged signal, `P`, `L`, `com` and the controller's errors are
//!   finite at every step / sample;
//! - momentum and centre-of-mass drift stay below bounds that grow linearly
//!   in time, `a + b t`: `|P - P0| <= 1e-4 N s + 1e-4 N s/h * t`,
//!   `|L - L0| <= 1e-4 N m s + 1e-4 N m s/h * t`,
//!   `|com - com0| <= 1e-5 m + 1e-5 m/h * t` (the transient allowance `a`
//!   covers the explicit-Euler error while the arm moves, about 7e-6 N s,
//!   1.2e-5 N m s and 5e-7 m; the measured 1-hour rates are far below `b`,
//!   see the example's report);
//! - after the task (from 30 s on, the controller holding the goal pose) the
//!   drift rates stay below `b`;
//! - the resident memory grows by less than 1 MB from 30 s to the end;
//! - the master adding up its time (`t += h`), no step leaves the
//!   controller's sample grid and no call answers `fmi2Warning`.
//!
//! One test in this file, so no other test's allocations share the process.
//!
//! With the disturbance `dist.amp = 20` the Euler scheme does not meet these
//! bounds: `|P - P0|` grows linearly at about 0.45 N s/h and so the centre of
//! mass drifts quadratically (about 5e-2 m/h after one minute); see the
//! report of `cargo run --release -p fmu-build --example long_run -- --minutes 2 --dist-amp 20`.

#[path = "../examples/long_run.rs"]
mod long_run;

mod common;

use common::fmus;
use long_run::{rss_kb, run, Opts};

const HOUR: f64 = 3600.0;

#[test]
fn two_minute_closed_loop_stays_finite_conserves_and_does_not_leak() {
    let t_end = 120.0;
    let opts = Opts {
        fmus: fmus(),
        t_end,
        sample: 5.0,
        dist_amp: 0.0,
        seed: 1,
        ..Opts::default()
    };
    let rss_before = rss_kb();
    let rep = run(&opts).expect("closed loop runs");
    long_run::print_report(&opts, &rep);
    assert_eq!(rep.non_finite, None, "non-finite signal");
    assert_eq!(rep.steps, 120_000);
    // the master adds t += h: every step still lands on the sample grid
    assert!(opts.time_sum);
    assert_eq!(rep.off_grid, 0, "steps off the sample grid");
    assert_eq!(rep.ctrl_warnings.total(), 0, "{:?}", rep.ctrl_warnings);
    assert_eq!(rep.samples.len(), 25);
    let last = rep.samples.last().unwrap();
    assert!((last.t - t_end).abs() < 1e-9);

    for s in &rep.samples {
        let bound = |a: f64, b: f64| a + b * s.t / HOUR;
        assert!(
            s.dp <= bound(1e-4, 1e-4),
            "t = {}: |P - P0| = {:e}",
            s.t,
            s.dp
        );
        assert!(
            s.dl <= bound(1e-4, 1e-4),
            "t = {}: |L - L0| = {:e}",
            s.t,
            s.dl
        );
        assert!(
            s.com_drift <= bound(1e-5, 1e-5),
            "t = {}: |com - com0| = {:e}",
            s.t,
            s.com_drift
        );
        assert!(s.err_pos.is_finite() && s.err_att.is_finite());
    }
    // the goal is held after the task (task.T = 10 s)
    assert!(last.err_pos < 1e-6, "err.pos at the end {:e}", last.err_pos);

    // drift rates while holding the goal, from 30 s to the end
    let s30 = rep.samples.iter().find(|s| s.t >= 30.0 - 1e-9).unwrap();
    let (_, [rate_p, rate_l, rate_com]) = long_run::hold_rates(&rep, 30.0).unwrap();
    assert!(rate_p <= 1e-4, "P drifts at {rate_p:e} N s/h");
    assert!(rate_l <= 1e-4, "L drifts at {rate_l:e} N m s/h");
    assert!(rate_com <= 1e-5, "com drifts at {rate_com:e} m/h");

    // resident memory: no growth after the first 30 simulated seconds
    let growth = last.rss_kb as i64 - s30.rss_kb as i64;
    eprintln!(
        "RSS: {rss_before} kB before loading, {} kB at 30 s, {} kB at the end",
        s30.rss_kb, last.rss_kb
    );
    assert!(s30.rss_kb > 0, "VmRSS not readable");
    assert!(growth < 1024, "RSS grew by {growth} kB after 30 s");
}
