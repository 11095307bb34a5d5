//! Long closed-loop run through the two FMUs (plant `ContinuumSpaceRobot`,
//! controller `ExplicitTimeController`), the paper's scheme: explicit-Euler
//! plant (`solver = 1`), `ctrl.zoh_comp = false`, 1 ms communication steps,
//! the documented Gauss-Seidel order of `fmu_build::cosim` (read plant
//! outputs, set controller inputs, read `tau`, set plant `tau`, step plant,
//! step controller). The task ends at `task.T = 10 s`; after that the
//! controller holds the goal pose.
//!
//! Every simulated `--sample` seconds (default 60) it records `|P|`, `|L|`
//! (plant outputs), their drift from the initial values, the centre-of-mass
//! drift `|com - com(0)|`, the controller's `err.pos` / `err.att` and the
//! process's resident memory (`VmRSS` of `/proc/self/status`); every step it
//! checks that the exchanged signals are finite. At the end it prints the
//! table, least-squares drift rates per simulated hour, the ratio of the drift
//! at `T` to the drift at `T/2` (about 2 for linear growth, about 1.4 for a
//! random walk, below 1.4 for bounded drift, 4 for quadratic growth), and the
//! RSS after the first simulated minute against the RSS at the end. The
//! master adds up its time, `t += h` (`--time-product`: `t = k h`), the
//! arithmetic that drifts most from the sample grid; the report gives the
//! controller's count of steps off its grid (0 expected) and its calls
//! that answered `fmi2Warning`.
//!
//! ```text
//! cargo run --release -p fmu-build -- build
//! cargo run --release -p fmu-build --example long_run -- --hours 1
//! cargo run --release -p fmu-build --example long_run -- --minutes 2 --sample 10 --dist-amp 20
//! ```
//!
//! `fmu-build/tests/long_run.rs` includes this file as a module and runs a
//! short version (CI).
#![allow(dead_code)]

use fmu_build::cosim::{vector_names, CosimError, Coupled};
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// What to run.
#[derive(Clone, Debug)]
pub struct Opts {
    /// Folder with `ContinuumSpaceRobot.fmu` and `ExplicitTimeController.fmu`.
    pub fmus: PathBuf,
    /// Simulated time (s).
    pub t_end: f64,
    /// Communication step (s).
    pub h: f64,
    /// Sampling interval of the table (simulated s).
    pub sample: f64,
    /// Disturbance amplitude `dist.amp` (rad/s2) and `dist.seed`.
    pub dist_amp: f64,
    pub seed: i32,
    /// Print each sample as it is taken.
    pub verbose: bool,
    /// Extra plant / controller parameters, set after the scheme's (so they
    /// override it: e.g. `solver = 2` for a diagnostic RK4 run).
    pub plant_extra: Vec<(String, f64)>,
    pub ctrl_extra: Vec<(String, f64)>,
    /// The master's time as a running sum `t += h` (else `k h`): over an
    /// hour it drifts from `k h` by about 3e-7 s.
    pub time_sum: bool,
}

impl Default for Opts {
    fn default() -> Self {
        Self {
            fmus: fmu_build::cargo::target_dir().join("fmu"),
            t_end: 3600.0,
            h: 1e-3,
            sample: 60.0,
            dist_amp: 0.0,
            seed: 1,
            verbose: false,
            plant_extra: vec![],
            ctrl_extra: vec![],
            time_sum: true,
        }
    }
}

/// One row of the table.
#[derive(Clone, Debug, Default)]
pub struct Sample {
    pub t: f64,
    /// `|P|` (N s) and `|L|` (N m s, about the inertial origin).
    pub p_norm: f64,
    pub l_norm: f64,
    /// `|P - P(0)|`, `|L - L(0)|`.
    pub dp: f64,
    pub dl: f64,
    /// `|com - com(0)|` (m).
    pub com_drift: f64,
    /// Controller's `err.pos` (m) and `err.att` (rad).
    pub err_pos: f64,
    pub err_att: f64,
    /// Resident set size (kB) when the sample was taken.
    pub rss_kb: u64,
    /// Wall time since the start of stepping (s).
    pub wall: f64,
    /// `P`, `L`, `com` themselves.
    pub p: [f64; 3],
    pub l: [f64; 3],
    pub com: [f64; 3],
}

/// Result of a long run.
#[derive(Clone, Debug, Default)]
pub struct Report {
    pub samples: Vec<Sample>,
    pub p0: [f64; 3],
    pub l0: [f64; 3],
    pub com0: [f64; 3],
    pub steps: usize,
    pub wall: f64,
    /// First non-finite exchanged value: (time, description).
    pub non_finite: Option<(f64, String)>,
    /// Largest |value| seen among the exchanged signals (q, qd, base, ee, tau).
    pub max_abs_exchanged: f64,
    /// The controller's calls that answered fmi2Warning, and the steps it
    /// counted as jumping over a sample instant (its fmi2Terminate message).
    pub ctrl_warnings: fmu_build::cosim::Warnings,
    pub off_grid: u64,
    /// The master's time at the last step's end, and its difference from `steps h`.
    pub t_last: f64,
}

/// Least-squares line `y = a + b t`; returns `b` (per unit of `t`).
pub fn slope(t: &[f64], y: &[f64]) -> f64 {
    let n = t.len() as f64;
    if t.len() < 2 {
        return 0.0;
    }
    let (mt, my) = (t.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = t.iter().zip(y).map(|(a, b)| (a - mt) * (b - my)).sum();
    let sxx: f64 = t.iter().map(|a| (a - mt) * (a - mt)).sum();
    if sxx == 0.0 {
        0.0
    } else {
        sxy / sxx
    }
}

/// Resident set size of this process (kB), from `/proc/self/status`.
pub fn rss_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmRSS:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

pub fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

pub fn diff_norm(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Runs the closed loop for `opts.t_end` simulated seconds.
pub fn run(opts: &Opts) -> Result<Report, CosimError> {
    let mut plant_params = vec![
        ("solver".to_string(), 1.0),
        ("dist.amp".to_string(), opts.dist_amp),
        ("dist.seed".to_string(), opts.seed as f64),
    ];
    let mut ctrl_params = vec![("ctrl.zoh_comp".to_string(), 0.0)];
    plant_params.extend(opts.plant_extra.iter().cloned());
    ctrl_params.extend(opts.ctrl_extra.iter().cloned());
    let mut lp = Coupled::start(
        &opts.fmus.join("ContinuumSpaceRobot.fmu"),
        &opts.fmus.join("ExplicitTimeController.fmu"),
        (0.0, opts.t_end),
        &plant_params,
        &ctrl_params,
    )?;
    let measured = Coupled::measured_names();
    let tau = vector_names("tau", 6);
    let mut mom_names = vector_names("P", 3);
    mom_names.extend(vector_names("L", 3));
    mom_names.extend(vector_names("com", 3));
    let p_mom = lp.plant.real_vrs(&mom_names)?;
    let c_err = lp
        .ctrl
        .real_vrs(&["err.pos".to_string(), "err.att".to_string()])?;

    let mut mom = [0.0; 9];
    lp.plant.get_reals(&p_mom, &mut mom)?;
    let mut rep = Report {
        p0: [mom[0], mom[1], mom[2]],
        l0: [mom[3], mom[4], mom[5]],
        com0: [mom[6], mom[7], mom[8]],
        ..Default::default()
    };
    let n = (opts.t_end / opts.h).round() as usize;
    let every = ((opts.sample / opts.h).round() as usize).max(1);
    let mut err = [0.0; 2];
    let start = Instant::now();
    if opts.verbose {
        print_header();
    }
    let mut t = 0.0;
    for k in 0..=n {
        if !opts.time_sum {
            t = k as f64 * opts.h;
        }
        lp.exchange()?;
        for (i, v) in lp.measured.iter().chain(lp.tau.iter()).enumerate() {
            if !v.is_finite() {
                if rep.non_finite.is_none() {
                    let name = measured.get(i).unwrap_or_else(|| &tau[i - measured.len()]);
                    rep.non_finite = Some((t, format!("{name} = {v}")));
                }
            } else {
                rep.max_abs_exchanged = rep.max_abs_exchanged.max(v.abs());
            }
        }
        if rep.non_finite.is_some() {
            rep.steps = k;
            break;
        }
        if k % every == 0 || k == n {
            lp.plant.get_reals(&p_mom, &mut mom)?;
            lp.ctrl.get_reals(&c_err, &mut err)?;
            let s = Sample {
                t,
                p_norm: norm(&mom[0..3]),
                l_norm: norm(&mom[3..6]),
                dp: diff_norm(&mom[0..3], &rep.p0),
                dl: diff_norm(&mom[3..6], &rep.l0),
                com_drift: diff_norm(&mom[6..9], &rep.com0),
                err_pos: err[0],
                err_att: err[1],
                rss_kb: rss_kb(),
                wall: start.elapsed().as_secs_f64(),
                p: [mom[0], mom[1], mom[2]],
                l: [mom[3], mom[4], mom[5]],
                com: [mom[6], mom[7], mom[8]],
            };
            if !mom.iter().chain(err.iter()).all(|v| v.is_finite()) && rep.non_finite.is_none() {
                rep.non_finite = Some((t, format!("P, L, com or err not finite: {mom:?} {err:?}")));
            }
            if opts.verbose {
                print_row(&s);
            }
            rep.samples.push(s);
        }
        if k == n {
            rep.steps = n;
            break;
        }
        lp.step(t, opts.h)?;
        t += opts.h;
    }
    rep.wall = start.elapsed().as_secs_f64();
    rep.t_last = t;
    // the controller's count of off-grid steps is in its fmi2Terminate warning
    lp.ctrl.log_categories(&["logStatusWarning"])?;
    lp.ctrl.terminate()?;
    rep.ctrl_warnings = lp.ctrl.warnings;
    rep.off_grid = lp
        .ctrl
        .take_messages()
        .iter()
        .find_map(|m| {
            let (_, rest) = m.split_once("fmi2Terminate: ")?;
            let (n, tail) = rest.split_once(" of ")?;
            tail.contains("jumped over sample instants")
                .then(|| n.parse().ok())
                .flatten()
        })
        .unwrap_or(0);
    Ok(rep)
}

pub fn print_header() {
    println!(
        "{:>9} {:>11} {:>11} {:>11} {:>11} {:>11} {:>10} {:>10} {:>9} {:>8}",
        "t (s)",
        "|P| N s",
        "|L| N m s",
        "|dP|",
        "|dL|",
        "com drift m",
        "err.pos m",
        "err.att",
        "RSS kB",
        "wall s"
    );
}

pub fn print_row(s: &Sample) {
    println!(
        "{:9.1} {:11.3e} {:11.3e} {:11.3e} {:11.3e} {:11.3e} {:10.3e} {:10.3e} {:9} {:8.1}",
        s.t, s.p_norm, s.l_norm, s.dp, s.dl, s.com_drift, s.err_pos, s.err_att, s.rss_kb, s.wall
    );
    let _ = std::io::stdout().flush();
}

/// Drift figures of a quantity: least-squares rate per hour, average rate
/// (value at the end / T, per hour), max, and the ratio value(T) / value(T/2).
#[derive(Clone, Debug)]
pub struct Drift {
    pub name: &'static str,
    pub unit: &'static str,
    pub rate_per_hour: f64,
    pub mean_rate_per_hour: f64,
    pub max: f64,
    pub end: f64,
    pub ratio_t_half: f64,
}

pub fn drifts(rep: &Report) -> Vec<Drift> {
    let t: Vec<f64> = rep.samples.iter().map(|s| s.t / 3600.0).collect();
    let t_end = *t.last().unwrap_or(&0.0);
    let half = |y: &[f64]| -> f64 {
        // value at the sample nearest T/2
        let i = t
            .iter()
            .enumerate()
            .min_by(|a, b| {
                (a.1 - t_end / 2.0)
                    .abs()
                    .partial_cmp(&(b.1 - t_end / 2.0).abs())
                    .unwrap()
            })
            .map(|(i, _)| i)
            .unwrap_or(0);
        y[i]
    };
    let mk = |name, unit, y: Vec<f64>| {
        let end = *y.last().unwrap_or(&0.0);
        let h = half(&y);
        Drift {
            name,
            unit,
            rate_per_hour: slope(&t, &y),
            mean_rate_per_hour: if t_end > 0.0 { end / t_end } else { 0.0 },
            max: y.iter().cloned().fold(0.0, f64::max),
            end,
            ratio_t_half: if h > 0.0 { end / h } else { f64::NAN },
        }
    };
    vec![
        mk(
            "|P - P0|",
            "N s",
            rep.samples.iter().map(|s| s.dp).collect(),
        ),
        mk(
            "|L - L0|",
            "N m s",
            rep.samples.iter().map(|s| s.dl).collect(),
        ),
        mk(
            "|com - com0|",
            "m",
            rep.samples.iter().map(|s| s.com_drift).collect(),
        ),
    ]
}

/// Drift rates per hour of `P`, `L`, `com` (norms of the vector changes)
/// between the first sample at or after `from` seconds and the last sample:
/// the rates while the controller holds the goal (after `task.T`).
pub fn hold_rates(rep: &Report, from: f64) -> Option<(f64, [f64; 3])> {
    let a = rep.samples.iter().find(|s| s.t >= from - 1e-9)?;
    let b = rep.samples.last()?;
    let dt_h = (b.t - a.t) / 3600.0;
    if dt_h <= 0.0 {
        return None;
    }
    Some((
        a.t,
        [
            diff_norm(&b.p, &a.p) / dt_h,
            diff_norm(&b.l, &a.l) / dt_h,
            diff_norm(&b.com, &a.com) / dt_h,
        ],
    ))
}

/// RSS (kB) at the first sample at or after `t` simulated seconds.
pub fn rss_at(rep: &Report, t: f64) -> u64 {
    rep.samples
        .iter()
        .find(|s| s.t >= t - 1e-9)
        .or(rep.samples.last())
        .map_or(0, |s| s.rss_kb)
}

pub fn print_report(opts: &Opts, rep: &Report) {
    println!();
    println!(
        "closed loop, paper scheme (plant solver = 1 explicit Euler, ctrl.zoh_comp = false, then the overrides), \
         h = {} s, dist.amp = {}, dist.seed = {}, overrides: plant {:?}, controller {:?}",
        opts.h, opts.dist_amp, opts.seed, opts.plant_extra, opts.ctrl_extra
    );
    println!(
        "simulated {:.1} s ({} steps) in {:.1} s wall ({:.1}x real time)",
        rep.steps as f64 * opts.h,
        rep.steps,
        rep.wall,
        rep.steps as f64 * opts.h / rep.wall.max(1e-9)
    );
    println!(
        "master time {} (last point {} s, {:.3e} s from steps x h); controller: {} steps off the sample grid, \
         calls answering fmi2Warning {:?}",
        if opts.time_sum { "t += h" } else { "k h" },
        rep.t_last,
        rep.t_last - rep.steps as f64 * opts.h,
        rep.off_grid,
        rep.ctrl_warnings
    );
    match &rep.non_finite {
        None => println!(
            "all exchanged signals finite (largest |value| {:.3e}); P, L, com, err finite at every sample",
            rep.max_abs_exchanged
        ),
        Some((t, what)) => println!("NON-FINITE at t = {t} s: {what}"),
    }
    println!(
        "initial P = {:?} N s, L = {:?} N m s, com = {:?} m",
        rep.p0, rep.l0, rep.com0
    );
    println!("drift (rates per simulated hour; ratio = value(T) / value(T/2): 2 linear, ~1.4 random walk, 4 quadratic):");
    println!(
        "  {:14} {:>14} {:>14} {:>12} {:>12} {:>8}",
        "quantity", "LSQ rate /h", "end/T /h", "max", "at end", "ratio"
    );
    for d in drifts(rep) {
        println!(
            "  {:14} {:>14} {:>14} {:>12.3e} {:>12.3e} {:>8.2}   ({})",
            d.name,
            format!("{:.3e}", d.rate_per_hour),
            format!("{:.3e}", d.mean_rate_per_hour),
            d.max,
            d.end,
            d.ratio_t_half,
            d.unit
        );
    }
    if let Some((from, r)) = hold_rates(rep, 30.0) {
        println!(
            "rates while holding the goal (|x(T) - x({from} s)| / (T - {from} s)): P {:.3e} N s/h, \
             L {:.3e} N m s/h, com {:.3e} m/h",
            r[0], r[1], r[2]
        );
    }
    let first = rss_at(rep, 60.0);
    let last = rep.samples.last().map_or(0, |s| s.rss_kb);
    let max = rep.samples.iter().map(|s| s.rss_kb).max().unwrap_or(0);
    println!(
        "RSS: {first} kB after the first simulated minute, {last} kB at the end (max {max} kB, change {:+} kB)",
        last as i64 - first as i64
    );
}

fn usage() -> ! {
    eprintln!(
        "usage: long_run [--hours H | --minutes M | --seconds S] [--sample S] [--h H] \
         [--dist-amp A] [--seed N] [--fmus DIR] [--quiet] [--time-product] [--plant NAME=V]... [--ctrl NAME=V]..."
    );
    std::process::exit(2)
}

fn main() {
    let mut o = Opts {
        verbose: true,
        ..Default::default()
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    let num =
        |v: Option<&String>| -> f64 { v.and_then(|s| s.parse().ok()).unwrap_or_else(|| usage()) };
    while let Some(a) = it.next() {
        match a.as_str() {
            "--hours" => o.t_end = num(it.next()) * 3600.0,
            "--minutes" => o.t_end = num(it.next()) * 60.0,
            "--seconds" => o.t_end = num(it.next()),
            "--sample" => o.sample = num(it.next()),
            "--h" => o.h = num(it.next()),
            "--dist-amp" => o.dist_amp = num(it.next()),
            "--seed" => o.seed = num(it.next()) as i32,
            "--fmus" => o.fmus = PathBuf::from(it.next().unwrap_or_else(|| usage())),
            "--quiet" => o.verbose = false,
            "--time-product" => o.time_sum = false,
            "--plant" | "--ctrl" => {
                let v = it.next().unwrap_or_else(|| usage());
                let (n, x) = v.split_once('=').unwrap_or_else(|| usage());
                let x = match x {
                    "true" => 1.0,
                    "false" => 0.0,
                    _ => x.parse().unwrap_or_else(|_| usage()),
                };
                if a == "--plant" {
                    o.plant_extra.push((n.to_string(), x));
                } else {
                    o.ctrl_extra.push((n.to_string(), x));
                }
            }
            _ => usage(),
        }
    }
    match run(&o) {
        Ok(rep) => {
            if !o.verbose {
                print_header();
                for s in &rep.samples {
                    print_row(s);
                }
            }
            print_report(&o, &rep);
            if rep.non_finite.is_some() {
                std::process::exit(1);
            }
        }
        Err(e) => {
            eprintln!("long_run: error: {e}");
            std::process::exit(1);
        }
    }
}
