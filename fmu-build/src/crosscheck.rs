//! FMI cross-check artifacts (`fmu-build crosscheck`): for each FMU the
//! vendor-repository folder
//! `DIR/fmus/2.0/cs/linux64/spacerobot/<version>/<Model>/` with
//! `<Model>.fmu`, `<Model>_in.csv`, `<Model>_ref.csv`, `<Model>_ref.opt` and
//! `README.md`, in the layout `fmpy.cross_check.validate_vendor_repo` checks.
//!
//! The reference results come from simulating the built `.fmu` itself
//! through the `fmi` crate's importer ([`crate::cosim::Slave`]) exactly as
//! fmpy's `simulate_fmu` re-simulates a co-simulation FMU from the files:
//! `fmi2SetupExperiment(no tolerance, start, stop)`, enter initialization,
//! inputs at `start`, exit; then at every communication point
//! `t_k = start + k h` set the inputs at `t_k` and `fmi2DoStep(t_k, t_{k+1} - t_k)`,
//! outputs read right after the step. Inputs are tables sampled every
//! [`KNOT_EVERY`] steps, evaluated at `t_k` with fmpy's rule for continuous
//! Real inputs (`fmpy.simulation.Input.interpolate`: linear,
//! `w0 = (t1 - t)/(t1 - t0)`, `w1 = 1 - w0`, `v = w0 v0 + w1 v1`, first/last
//! value held outside), reproduced operation by operation in [`interpolate`],
//! so fmpy sets bit-identical inputs and the results agree to rounding.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use model_description::{Causality, ModelDescription};

use crate::cosim::{Coupled, Slave};
use crate::fmu::registered;

/// Cross-check settings of both models (written to `_ref.opt`).
pub const START: f64 = 0.0;
pub const STOP: f64 = 2.0;
pub const STEP: f64 = 1e-3;
/// Relative tolerance in `_ref.opt` (the FMUs' fixed-step solvers ignore it;
/// fmpy does not pass it to co-simulation FMUs unless asked).
pub const REL_TOL: f64 = 1e-6;
/// `_ref.csv` rows every this many communication steps (10 ms).
pub const RECORD_EVERY: usize = 10;
/// `_in.csv` rows every this many communication steps (10 ms).
pub const KNOT_EVERY: usize = 10;
/// Tool folder name in the repository layout.
pub const TOOL: &str = "spacerobot";

/// A table with a time column first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Column names without `time`.
    pub names: Vec<String>,
    pub time: Vec<f64>,
    /// `rows[i][j]`: column `j` at `time[i]`.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// CSV in the cross-check format: header `time,<names>`, values written
    /// with the shortest round-trip representation.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("time");
        for n in &self.names {
            s.push(',');
            s.push_str(n);
        }
        s.push('\n');
        for (t, r) in self.time.iter().zip(&self.rows) {
            let _ = write!(s, "{t:e}");
            for v in r {
                let _ = write!(s, ",{v:e}");
            }
            s.push('\n');
        }
        s
    }
}

/// fmpy's input interpolation at `time` (no duplicate time points).
pub fn interpolate(t: &[f64], rows: &[Vec<f64>], time: f64, out: &mut [f64]) {
    // numpy.searchsorted(t, time), side 'left': first index with t[i] >= time
    let i0 = t.partition_point(|&x| x < time);
    if i0 == 0 {
        out.copy_from_slice(&rows[0]);
        return;
    }
    if i0 == t.len() {
        out.copy_from_slice(&rows[t.len() - 1]);
        return;
    }
    let (a, b) = (i0 - 1, i0);
    let w0 = (t[b] - time) / (t[b] - t[a]);
    let w1 = 1.0 - w0;
    for (j, o) in out.iter_mut().enumerate() {
        *o = w0 * rows[a][j] + w1 * rows[b][j];
    }
}

/// Names of `md`'s variables of the given causality, in description order.
pub fn names_of(md: &ModelDescription, c: Causality) -> Vec<String> {
    md.variables
        .iter()
        .filter(|v| v.causality == c)
        .map(|v| v.name.clone())
        .collect()
}

/// Simulates one FMU alone the way fmpy does, driven by `inputs` (every
/// input of the FMU must be a column), recording `outputs` every
/// `record_every` communication points.
pub fn simulate_with_inputs(
    fmu: &Path,
    inputs: &Table,
    outputs: &[String],
    record_every: usize,
) -> Result<Table, String> {
    let mut s = Slave::load(fmu, "crosscheck")?;
    let in_vr = s.number_vrs(&inputs.names)?;
    let out_vr = s.number_vrs(outputs)?;
    let mut u = vec![0.0; in_vr.len()];
    let mut y = vec![0.0; out_vr.len()];
    s.initialize(START, STOP, &[])?;
    interpolate(&inputs.time, &inputs.rows, START, &mut u);
    s.set_numbers(&in_vr, &u)?;
    s.exit_initialization()?;
    let mut res = Table {
        names: outputs.to_vec(),
        ..Default::default()
    };
    let n = ((STOP - START) / STEP).round() as usize;
    let mut time = START;
    s.get_numbers(&out_vr, &mut y)?;
    res.time.push(time);
    res.rows.push(y.clone());
    for k in 0..n {
        let next = START + (k + 1) as f64 * STEP;
        interpolate(&inputs.time, &inputs.rows, time, &mut u);
        s.set_numbers(&in_vr, &u)?;
        s.do_step(time, next - time)?;
        time = next;
        if (k + 1) % record_every == 0 || k + 1 == n {
            s.get_numbers(&out_vr, &mut y)?;
            res.time.push(time);
            res.rows.push(y.clone());
        }
    }
    Ok(res)
}

/// Knot times `START + j * KNOT_EVERY * STEP`, j = 0..=n/KNOT_EVERY.
fn knot_times() -> Vec<f64> {
    let n = ((STOP - START) / STEP).round() as usize;
    (0..=n / KNOT_EVERY)
        .map(|j| START + (j * KNOT_EVERY) as f64 * STEP)
        .collect()
}

fn start_of(md: &ModelDescription, name: &str) -> Result<f64, String> {
    md.variables
        .iter()
        .find(|v| v.name == name)
        .and_then(|v| match v.var_type {
            model_description::VarType::Real { start, .. } => start,
            _ => None,
        })
        .ok_or_else(|| format!("{}: no Real start value for {name}", md.model_name))
}

/// The plant's input table: a smooth torque profile around the torque that
/// holds the Table 2 start (`tau_theta = k theta_start`, `k = E Ixx / l`
/// the bending stiffness), `1 - cos(pi t)` shaped so it starts at rest
/// (`tau[2i] = k (0.8 + 0.025 i r)`, `tau[2i-1] = 0.05 i r` N m, `r = 1 - cos(pi t)`);
/// `d[1..6] = 0`.
pub fn plant_inputs(md: &ModelDescription) -> Result<Table, String> {
    let k = start_of(md, "rod.E")? * start_of(md, "rod.Ixx")? / start_of(md, "seg.l")?;
    let q0: Vec<f64> = (1..=6)
        .map(|i| start_of(md, &format!("q_start[{i}]")))
        .collect::<Result<_, _>>()?;
    let inputs = names_of(md, Causality::Input);
    let mut t = Table {
        names: inputs.clone(),
        ..Default::default()
    };
    for time in knot_times() {
        let ramp = 1.0 - (std::f64::consts::PI * time).cos();
        let mut row = Vec::with_capacity(inputs.len());
        for n in &inputs {
            let v = match n
                .strip_prefix("tau[")
                .and_then(|r| r.strip_suffix(']'))
                .and_then(|i| i.parse::<usize>().ok())
            {
                // theta joints (even): bend by up to 0.05 (segment) rad more
                Some(i) if i % 2 == 0 => k * (q0[i - 1] + 0.025 * (i / 2) as f64 * ramp),
                // phi joints (odd): a tenth of a N m, the closed loop's order
                Some(i) => 0.05 * i.div_ceil(2) as f64 * ramp,
                None if n.starts_with("d[") => 0.0,
                None => return Err(format!("plant input {n}: no profile defined")),
            };
            row.push(v);
        }
        t.time.push(time);
        t.rows.push(row);
    }
    Ok(t)
}

/// The controller's input table: the plant's measured outputs from the
/// closed loop (Gauss-Seidel order of [`crate::cosim`], FMU defaults),
/// sampled every [`KNOT_EVERY`] steps.
pub fn controller_inputs(
    plant_fmu: &Path,
    ctrl_fmu: &Path,
    ctrl: &ModelDescription,
) -> Result<Table, String> {
    let measured = Coupled::measured_names();
    let contract = crate::cosim::contract_names();
    let inputs = names_of(ctrl, Causality::Input);
    // where each controller input stands among the measured signals, then
    // the parameter contract's Integers
    let mut at = Vec::with_capacity(inputs.len());
    for n in &inputs {
        match measured.iter().position(|m| m == n) {
            Some(i) => at.push(i),
            None if contract.contains(n) => {
                at.push(measured.len() + contract.iter().position(|c| c == n).unwrap_or(0))
            }
            None => {
                return Err(format!(
                    "controller input {n} is not a measured plant output"
                ))
            }
        }
    }
    let mut lp = Coupled::start(plant_fmu, ctrl_fmu, (START, STOP), &[], &[])?;
    let n = ((STOP - START) / STEP).round() as usize;
    let mut t = Table {
        names: inputs.clone(),
        ..Default::default()
    };
    for k in 0..=n {
        let time = START + k as f64 * STEP;
        lp.exchange()?;
        if k % KNOT_EVERY == 0 {
            t.time.push(time);
            let signals: Vec<f64> = lp
                .measured
                .iter()
                .copied()
                .chain(lp.contract.iter().map(|&c| f64::from(c)))
                .collect();
            t.rows.push(at.iter().map(|&i| signals[i]).collect());
        }
        if k == n {
            break;
        }
        lp.step(time, STEP)?;
    }
    Ok(t)
}

/// `_ref.opt` contents.
pub fn ref_opt() -> String {
    format!("StartTime,{START:?}\nStopTime,{STOP:?}\nStepSize,{STEP:?}\nRelTol,{REL_TOL:?}\n")
}

fn readme(md: &ModelDescription, inputs_doc: &str, n_out: usize) -> String {
    let id = &md.co_simulation.model_identifier;
    format!(
        "# {id} (FMI 2.0 Co-Simulation, linux64)\n\n\
         {desc}\n\n\
         - Exporting tool: `{TOOL}` {ver} (Rust; packaged by `fmu-build`), GUID `{guid}`.\n\
         - Platform: linux64 (x86_64 shared library `binaries/linux64/{id}.so`).\n\
         - Simulation: start {START} s, stop {STOP} s, fixed communication step {STEP} s \
         (`{id}_ref.opt`); the FMU's parameters are left at their defaults (the paper's values).\n\
         - Inputs (`{id}_in.csv`): {inputs_doc} Rows every {knot} ms; between rows the importer \
         interpolates linearly (fmpy's rule for continuous Real inputs), at each communication point.\n\
         - Reference (`{id}_ref.csv`): every output ({n_out} signals) every {rec} ms, from simulating \
         this `.fmu` through the Rust `fmi` crate importer the way `fmpy.simulate_fmu` does \
         (inputs set at each communication point before `fmi2DoStep`, outputs read after it). \
         fmpy 0.3.32 reproduces it to rounding.\n\n\
         Regenerate with `cargo run --release -p fmu-build -- crosscheck`.\n",
        desc = md.description,
        ver = env!("CARGO_PKG_VERSION"),
        guid = md.guid,
        knot = KNOT_EVERY as f64 * STEP * 1e3,
        rec = RECORD_EVERY as f64 * STEP * 1e3,
    )
}

/// The model folder `out/fmus/2.0/cs/linux64/spacerobot/<version>/<id>`.
pub fn model_dir(out: &Path, id: &str) -> PathBuf {
    out.join("fmus/2.0/cs/linux64")
        .join(TOOL)
        .join(env!("CARGO_PKG_VERSION"))
        .join(id)
}

fn write(path: &Path, data: impl AsRef<[u8]>) -> Result<(), String> {
    std::fs::write(path, data).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn write_model(
    out: &Path,
    fmu: &Path,
    md: &ModelDescription,
    inputs: &Table,
    inputs_doc: &str,
) -> Result<PathBuf, String> {
    let id = &md.co_simulation.model_identifier;
    let dir = model_dir(out, id);
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let outputs = names_of(md, Causality::Output);
    let r = simulate_with_inputs(fmu, inputs, &outputs, RECORD_EVERY)?;
    if let Some((i, _)) = r
        .rows
        .iter()
        .enumerate()
        .find(|(_, row)| row.iter().any(|v| !v.is_finite()))
    {
        return Err(format!("{id}: non-finite output at t = {}", r.time[i]));
    }
    std::fs::copy(fmu, dir.join(format!("{id}.fmu")))
        .map_err(|e| format!("cannot copy {}: {e}", fmu.display()))?;
    write(&dir.join(format!("{id}_in.csv")), inputs.to_csv())?;
    write(&dir.join(format!("{id}_ref.csv")), r.to_csv())?;
    write(&dir.join(format!("{id}_ref.opt")), ref_opt())?;
    write(
        &dir.join("README.md"),
        readme(md, inputs_doc, outputs.len()),
    )?;
    Ok(dir)
}

/// `fmu-build crosscheck [--fmus DIR] [--out DIR]`.
pub fn cli(args: &[String]) -> Result<(), String> {
    let (fmus, out) = crate::ssp::fmus_out_args(args, "crosscheck", "crosscheck")?;
    for d in write_crosscheck(&fmus, &out)? {
        println!("wrote {}", d.display());
    }
    Ok(())
}

/// Writes both model folders under `out` from the FMUs in `fmu_dir`.
pub fn write_crosscheck(fmu_dir: &Path, out: &Path) -> Result<Vec<PathBuf>, String> {
    let plant = registered(crate::ssp::PLANT_MODEL)?;
    let ctrl = registered(crate::ssp::CONTROLLER_MODEL)?;
    let pf = fmu_dir.join(format!("{}.fmu", crate::ssp::PLANT_MODEL));
    let cf = fmu_dir.join(format!("{}.fmu", crate::ssp::CONTROLLER_MODEL));
    for f in [&pf, &cf] {
        if !f.is_file() {
            return Err(format!(
                "{} is missing (run `fmu-build build` first)",
                f.display()
            ));
        }
    }
    let pin = plant_inputs(plant)?;
    let cin = controller_inputs(&pf, &cf, ctrl)?;
    Ok(vec![
        write_model(
            out,
            &pf,
            plant,
            &pin,
            "a smooth joint-force profile: `tau[2i] = k (0.8 + 0.025 i (1 - cos(pi t)))` on the bending \
             joints (k = E Ixx / l, the torque that holds the Table 2 start), \
             `tau[2i-1] = 0.05 i (1 - cos(pi t))` N m on the bending-plane joints, `d[1..6] = 0`.",
        )?,
        write_model(
            out,
            &cf,
            ctrl,
            &cin,
            "the plant's measured outputs (`q`, `qd`, `base.*`, `ee.*`) recorded from the closed loop \
             of both FMUs with their default parameters (Gauss-Seidel order: plant outputs -> \
             controller -> tau -> plant, then both step).",
        )?,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_matches_fmpy_rule() {
        let t = vec![0.0, 0.01, 0.02];
        let rows = vec![vec![1.0], vec![3.0], vec![5.0]];
        let mut o = [0.0];
        interpolate(&t, &rows, -1.0, &mut o);
        assert_eq!(o[0], 1.0);
        interpolate(&t, &rows, 0.0, &mut o);
        assert_eq!(o[0], 1.0);
        interpolate(&t, &rows, 0.01, &mut o);
        assert_eq!(o[0], 3.0);
        interpolate(&t, &rows, 0.015, &mut o);
        assert!((o[0] - 4.0).abs() < 1e-12);
        interpolate(&t, &rows, 0.5, &mut o);
        assert_eq!(o[0], 5.0);
    }

    #[test]
    fn csv_round_trips() {
        let t = Table {
            names: vec!["a[1]".into()],
            time: vec![0.0, 0.001],
            rows: vec![vec![0.1 + 0.2], vec![-1e-300]],
        };
        let csv = t.to_csv();
        let mut lines = csv.lines();
        assert_eq!(lines.next(), Some("time,a[1]"));
        let v: f64 = lines
            .next()
            .unwrap()
            .split(',')
            .nth(1)
            .unwrap()
            .parse()
            .unwrap();
        assert_eq!(v, 0.1 + 0.2);
    }

    #[test]
    fn opt_format() {
        assert_eq!(
            ref_opt(),
            "StartTime,0.0\nStopTime,2.0\nStepSize,0.001\nRelTol,1e-6\n"
        );
    }
}
