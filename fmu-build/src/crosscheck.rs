//! FMI cross-check artifacts (`fmu-build crosscheck`): for each FMU the
//! vendor-repository folder
//! `DIR/fmus/2.0/cs/linux64/spacerobot/<version>/<Model>/` with
//! `<Model>.fmu`, `<Model>_in.csv`, `<Model>_ref.csv`, `<Model>_ref.opt` and
//! `README.md`, in the layout `fmpy.cross_check.validate_vendor_repo` checks;
//! and, when the FMI 3.0 archives were built (`<fmus>/fmi3/`), the same
//! files for them under `DIR/fmus/3.0/cs/linux64/spacerobot/<version>/<Model>/`.
//!
//! The FMI 3.0 CSVs name the FMI 3.0 variables: an array (`q`, the FMI 2.0
//! scalars `q[1]..q[6]`) is one column whose cells hold its elements
//! separated by spaces, the format `fmpy.util.read_csv` and `write_csv` use
//! for arrays (so fmpy's FMI 3.0 `simulate_fmu(input=...)` sets `q` from it
//! in one call). Their values are those of the FMI 2.0 tables: both
//! archives carry the same binary, whose FMI 3.0 interface gives the same
//! bits (tests/python/test_fmi3.py, test_crosscheck.py).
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

use model_description::fmi3::ViewError;
use model_description::{Causality, ModelDescription};

use crate::cosim::{CosimError, Coupled, Slave};
use crate::file::{copy, create_dir_all, write, FileError};
use crate::fmu::{registered, FmiVersion, NoFmi3, NotRegistered};

/// Why the cross-check folders were not written. A model is named by its
/// model name, an archive by its model identifier.
#[derive(Debug, thiserror::Error)]
pub enum CrosscheckError {
    /// The description has no FMI 3.0 form to group the columns by.
    #[error("{model}: no FMI 3.0 form: {reason}")]
    NoFmi3View { model: String, reason: ViewError },
    /// A column that is no variable of the model.
    #[error("{model}: no variable {name}")]
    NoVariable { model: String, name: String },
    /// An array's element out of its place among the columns.
    #[error("{model}: column {column} is not where element {element} of {array} belongs")]
    MisplacedElement {
        model: String,
        column: String,
        element: usize,
        array: String,
    },
    /// An array of which only some elements are columns.
    #[error("{model}: {columns} of the {elements} elements of {array} are columns")]
    PartialArray {
        model: String,
        columns: usize,
        elements: usize,
        array: String,
    },
    /// A parameter the plant's input profile is computed from has no Real start value.
    #[error("{model}: no Real start value for {name}")]
    NoStart { model: String, name: String },
    /// A plant input the input profile does not cover.
    #[error("plant input {0}: no profile defined")]
    NoProfile(String),
    /// A controller input that no plant output feeds.
    #[error("controller input {0} is not a measured plant output")]
    NotMeasured(String),
    /// The reference simulation gave a NaN or an infinity.
    #[error("{model_identifier}: non-finite output at t = {t}")]
    NonFinite { model_identifier: String, t: f64 },
    /// An FMI 2.0 archive is not built.
    #[error("{} is missing (run `fmu-build build` first)", .0.display())]
    Missing(PathBuf),
    /// One FMI 3.0 archive is built and the other one is not.
    #[error("only one of {} and {} exists (run `fmu-build build` first)", .0.display(), .1.display())]
    OnlyOneFmi3(PathBuf, PathBuf),
    #[error(transparent)]
    NotRegistered(#[from] NotRegistered),
    #[error(transparent)]
    NoFmi3(#[from] NoFmi3),
    /// Simulating an FMU failed.
    #[error(transparent)]
    Cosim(#[from] CosimError),
    #[error(transparent)]
    File(#[from] FileError),
}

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

/// The time grid of a reference simulation: communication points
/// `start + k step` up to `stop` (s), outputs recorded every `record_every`
/// points, input rows every `knot_every` points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub record_every: usize,
    pub knot_every: usize,
}

/// The cross-check folders' grid.
pub const CROSSCHECK: Grid = Grid {
    start: START,
    stop: STOP,
    step: STEP,
    record_every: RECORD_EVERY,
    knot_every: KNOT_EVERY,
};

impl Grid {
    /// The number of communication steps.
    pub fn steps(&self) -> usize {
        ((self.stop - self.start) / self.step).round() as usize
    }

    /// The communication point `k`, `start + k step`.
    pub fn point(&self, k: usize) -> f64 {
        self.start + k as f64 * self.step
    }

    /// The input rows' times, every `knot_every` points.
    pub fn knot_times(&self) -> Vec<f64> {
        (0..=self.steps() / self.knot_every)
            .map(|j| self.point(j * self.knot_every))
            .collect()
    }
}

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

/// The columns of a [`Table`] as FMI 3.0 variables: for each, its name and
/// the table's column indices of its elements, in element order.
pub type Groups = Vec<(String, Vec<usize>)>;

impl Table {
    /// CSV with the columns grouped as `groups` (from [`fmi3_groups`]): an
    /// array's cell is its elements separated by single spaces (fmpy's
    /// format for array variables), a scalar's cell is its value.
    pub fn to_csv_grouped(&self, groups: &Groups) -> String {
        let mut s = String::from("time");
        for (n, _) in groups {
            s.push(',');
            s.push_str(n);
        }
        s.push('\n');
        for (t, r) in self.time.iter().zip(&self.rows) {
            let _ = write!(s, "{t:e}");
            for (_, cols) in groups {
                s.push(',');
                for (k, &j) in cols.iter().enumerate() {
                    if k > 0 {
                        s.push(' ');
                    }
                    let _ = write!(s, "{:e}", r[j]);
                }
            }
            s.push('\n');
        }
        s
    }
}

/// Groups the columns `names` (FMI 2.0 names of `md`'s variables) into
/// `md`'s FMI 3.0 variables ([`model_description::fmi3::view`]): every
/// array must come whole and in element order, in consecutive columns.
pub fn fmi3_groups(md: &ModelDescription, names: &[String]) -> Result<Groups, CrosscheckError> {
    let model = || md.model_name.clone();
    let view = model_description::fmi3::view(md).map_err(|reason| CrosscheckError::NoFmi3View {
        model: model(),
        reason,
    })?;
    let mut groups: Vec<(usize, String, Vec<usize>)> = Vec::new();
    for (j, n) in names.iter().enumerate() {
        let pos = md
            .variables
            .iter()
            .position(|v| &v.name == n)
            .ok_or_else(|| CrosscheckError::NoVariable {
                model: model(),
                name: n.clone(),
            })?;
        let (var, element) = view.owner[pos];
        let v3 = &view.variables[var];
        match groups.last_mut() {
            Some((last, _, cols)) if *last == var && element == cols.len() + 1 => cols.push(j),
            _ if element <= 1 => groups.push((var, v3.name.clone(), vec![j])),
            _ => {
                return Err(CrosscheckError::MisplacedElement {
                    model: model(),
                    column: n.clone(),
                    element,
                    array: v3.name.clone(),
                })
            }
        }
    }
    groups
        .into_iter()
        .map(|(var, name, cols)| {
            let want = view.variables[var].len();
            if cols.len() == want {
                Ok((name, cols))
            } else {
                Err(CrosscheckError::PartialArray {
                    model: model(),
                    columns: cols.len(),
                    elements: want,
                    array: name,
                })
            }
        })
        .collect()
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

/// Simulates one FMU alone the way fmpy does on `grid`, driven by
/// `inputs` (every input of the FMU must be a column; `None`: the inputs
/// keep their start values), recording `outputs` every
/// `grid.record_every` communication points and at the end. The outputs
/// are read at every point, as `fmpy.simulate_fmu` reads them at its output
/// interval (the step here): what the controller computes depends on
/// whether its outputs were read before its inputs were set (`ctrl.delay =
/// auto`).
pub fn simulate_with_inputs(
    fmu: &Path,
    inputs: Option<&Table>,
    outputs: &[String],
    grid: &Grid,
) -> Result<Table, CosimError> {
    let mut s = Slave::load(fmu, "reference")?;
    let (in_names, in_time, in_rows) = match inputs {
        Some(t) => (t.names.clone(), t.time.clone(), t.rows.clone()),
        None => (Vec::new(), vec![grid.start], vec![Vec::new()]),
    };
    let in_vr = s.number_vrs(&in_names)?;
    let out_vr = s.number_vrs(outputs)?;
    let mut u = vec![0.0; in_vr.len()];
    let mut y = vec![0.0; out_vr.len()];
    s.initialize(grid.start, grid.stop, &[])?;
    interpolate(&in_time, &in_rows, grid.start, &mut u);
    s.set_numbers(&in_vr, &u)?;
    s.exit_initialization()?;
    let mut res = Table {
        names: outputs.to_vec(),
        ..Default::default()
    };
    let n = grid.steps();
    let mut time = grid.start;
    s.get_numbers(&out_vr, &mut y)?;
    res.time.push(time);
    res.rows.push(y.clone());
    for k in 0..n {
        let next = grid.point(k + 1);
        interpolate(&in_time, &in_rows, time, &mut u);
        s.set_numbers(&in_vr, &u)?;
        s.do_step(time, next - time)?;
        time = next;
        s.get_numbers(&out_vr, &mut y)?;
        if (k + 1) % grid.record_every == 0 || k + 1 == n {
            res.time.push(time);
            res.rows.push(y.clone());
        }
    }
    Ok(res)
}

fn start_of(md: &ModelDescription, name: &str) -> Result<f64, CrosscheckError> {
    md.variables
        .iter()
        .find(|v| v.name == name)
        .and_then(|v| match v.var_type {
            model_description::VarType::Real { start, .. } => start,
            _ => None,
        })
        .ok_or_else(|| CrosscheckError::NoStart {
            model: md.model_name.clone(),
            name: name.to_string(),
        })
}

/// The plant's input table: a smooth torque profile around the torque that
/// holds the Table 2 start (`tau_theta = k theta_start`, `k = E Ixx / l`
/// the bending stiffness), `1 - cos(pi t)` shaped so it starts at rest
/// (`tau[2i] = k (0.8 + 0.025 i r)`, `tau[2i-1] = 0.05 i r` N m, `r = 1 - cos(pi t)`);
/// `d[1..6] = 0`.
pub fn plant_inputs(md: &ModelDescription, grid: &Grid) -> Result<Table, CrosscheckError> {
    let k = start_of(md, "rod.E")? * start_of(md, "rod.Ixx")? / start_of(md, "seg.l")?;
    let q0: Vec<f64> = (1..=6)
        .map(|i| start_of(md, &format!("q_start[{i}]")))
        .collect::<Result<_, _>>()?;
    let inputs = names_of(md, Causality::Input);
    let mut t = Table {
        names: inputs.clone(),
        ..Default::default()
    };
    for time in grid.knot_times() {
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
                None => return Err(CrosscheckError::NoProfile(n.clone())),
            };
            row.push(v);
        }
        t.time.push(time);
        t.rows.push(row);
    }
    Ok(t)
}

/// The controller's input table: the plant's measured outputs from the
/// closed loop (Gauss-Seidel order of [`crate::cosim`], FMU defaults) on
/// `grid`, sampled every `grid.knot_every` steps.
pub fn controller_inputs(
    plant_fmu: &Path,
    ctrl_fmu: &Path,
    ctrl: &ModelDescription,
    grid: &Grid,
) -> Result<Table, CrosscheckError> {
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
            None => return Err(CrosscheckError::NotMeasured(n.clone())),
        }
    }
    let mut lp = Coupled::start(plant_fmu, ctrl_fmu, (grid.start, grid.stop), &[], &[])?;
    let n = grid.steps();
    let mut t = Table {
        names: inputs.clone(),
        ..Default::default()
    };
    for k in 0..=n {
        let time = grid.point(k);
        lp.exchange()?;
        if k % grid.knot_every == 0 {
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
        lp.step(time, grid.step)?;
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

/// README of an FMI 3.0 model folder.
fn readme3(md: &ModelDescription, inputs_doc: &str, n_out: usize, token: &str) -> String {
    let id = &md.co_simulation.model_identifier;
    format!(
        "# {id} (FMI 3.0 Co-Simulation, x86_64-linux)\n\n\
         {desc}\n\n\
         - Exporting tool: `{TOOL}` {ver} (Rust; packaged by `fmu-build`), instantiation token `{token}`.\n\
         - Platform: x86_64-linux (shared library `binaries/x86_64-linux/{id}.so`, the same file as in the \
         FMI 2.0 archive `fmus/2.0/cs/linux64/{TOOL}/{ver}/{id}/{id}.fmu`). No event mode, no clocks.\n\
         - Variables: the FMI 2.0 scalars `x[1]..x[n]` are the FMI 3.0 array `x`; in `{id}_in.csv` and \
         `{id}_ref.csv` an array is one column whose cells list its elements separated by spaces \
         (the format of `fmpy.util.read_csv`).\n\
         - Simulation: start {START} s, stop {STOP} s, fixed communication step {STEP} s \
         (`{id}_ref.opt`); the FMU's parameters are left at their defaults (the paper's values).\n\
         - Inputs (`{id}_in.csv`): {inputs_doc} Rows every {knot} ms; between rows the importer \
         interpolates linearly (fmpy's rule for continuous inputs), at each communication point.\n\
         - Reference (`{id}_ref.csv`): every output ({n_out} variables) every {rec} ms: the values of the \
         FMI 2.0 reference, simulated from the FMI 2.0 archive through the Rust `fmi` crate importer \
         the way `fmpy.simulate_fmu` does, grouped into the FMI 3.0 arrays. The binary's FMI 3.0 \
         interface gives the same bits: this `.fmu` simulated from `{id}_in.csv` with fmpy 0.3.32's \
         `FMU3Slave` in `simulate_fmu`'s call sequence reproduces the file exactly. (fmpy 0.3.32's \
         `simulate_fmu(input=...)` itself takes the plant's inputs, two arrays of 6, but not \
         Float64 input arrays of different lengths such as the controller's `q` and `base.r`.)\n\n\
         Regenerate with `cargo run --release -p fmu-build -- crosscheck`.\n",
        desc = md.description,
        ver = env!("CARGO_PKG_VERSION"),
        knot = KNOT_EVERY as f64 * STEP * 1e3,
        rec = RECORD_EVERY as f64 * STEP * 1e3,
    )
}

/// The model folder `out/fmus/2.0/cs/linux64/spacerobot/<version>/<id>`.
pub fn model_dir(out: &Path, id: &str) -> PathBuf {
    model_dir_for(out, FmiVersion::V2, id)
}

/// The model folder `out/fmus/<2.0|3.0>/cs/linux64/spacerobot/<version>/<id>`
/// (the cross-check platform names are those of FMI 2.0 for both).
pub fn model_dir_for(out: &Path, version: FmiVersion, id: &str) -> PathBuf {
    out.join("fmus")
        .join(version.label())
        .join("cs/linux64")
        .join(TOOL)
        .join(env!("CARGO_PKG_VERSION"))
        .join(id)
}

/// One model's FMI 2.0 folder; returns it and the reference table (for the
/// FMI 3.0 folder).
fn write_model(
    out: &Path,
    fmu: &Path,
    md: &ModelDescription,
    inputs: &Table,
    inputs_doc: &str,
) -> Result<(PathBuf, Table), CrosscheckError> {
    let id = &md.co_simulation.model_identifier;
    let dir = model_dir(out, id);
    create_dir_all(&dir)?;
    let outputs = names_of(md, Causality::Output);
    let r = simulate_with_inputs(fmu, Some(inputs), &outputs, &CROSSCHECK)?;
    if let Some((i, _)) = r
        .rows
        .iter()
        .enumerate()
        .find(|(_, row)| row.iter().any(|v| !v.is_finite()))
    {
        return Err(CrosscheckError::NonFinite {
            model_identifier: id.clone(),
            t: r.time[i],
        });
    }
    copy(fmu, &dir.join(format!("{id}.fmu")))?;
    write(&dir.join(format!("{id}_in.csv")), inputs.to_csv())?;
    write(&dir.join(format!("{id}_ref.csv")), r.to_csv())?;
    write(&dir.join(format!("{id}_ref.opt")), ref_opt())?;
    write(
        &dir.join("README.md"),
        readme(md, inputs_doc, outputs.len()),
    )?;
    Ok((dir, r))
}

/// One model's FMI 3.0 folder from its FMI 3.0 archive `fmu3` and the FMI
/// 2.0 tables (columns grouped into the FMI 3.0 variables).
fn write_model3(
    out: &Path,
    fmu3: &Path,
    md: &ModelDescription,
    inputs: &Table,
    reference: &Table,
    inputs_doc: &str,
) -> Result<PathBuf, CrosscheckError> {
    let id = &md.co_simulation.model_identifier;
    let dir = model_dir_for(out, FmiVersion::V3, id);
    create_dir_all(&dir)?;
    let gin = fmi3_groups(md, &inputs.names)?;
    let gref = fmi3_groups(md, &reference.names)?;
    let token = FmiVersion::V3.token(md)?;
    copy(fmu3, &dir.join(format!("{id}.fmu")))?;
    write(
        &dir.join(format!("{id}_in.csv")),
        inputs.to_csv_grouped(&gin),
    )?;
    write(
        &dir.join(format!("{id}_ref.csv")),
        reference.to_csv_grouped(&gref),
    )?;
    write(&dir.join(format!("{id}_ref.opt")), ref_opt())?;
    write(
        &dir.join("README.md"),
        readme3(md, inputs_doc, gref.len(), &token),
    )?;
    Ok(dir)
}

/// `fmu-build crosscheck [--fmus DIR] [--out DIR]`.
pub fn cli(args: &[String]) -> anyhow::Result<()> {
    let (fmus, out) = crate::ssp::fmus_out_args(args, "crosscheck", "crosscheck")?;
    for d in write_crosscheck(&fmus, &out)? {
        println!("wrote {}", d.display());
    }
    Ok(())
}

const PLANT_INPUTS_DOC: &str =
    "a smooth joint-force profile: `tau[2i] = k (0.8 + 0.025 i (1 - cos(pi t)))` on the bending \
     joints (k = E Ixx / l, the torque that holds the Table 2 start), \
     `tau[2i-1] = 0.05 i (1 - cos(pi t))` N m on the bending-plane joints, `d[1..6] = 0`.";
const CONTROLLER_INPUTS_DOC: &str =
    "the plant's measured outputs (`q`, `qd`, `base.*`, `ee.*`) recorded from the closed loop \
     of both FMUs with their default parameters (Gauss-Seidel order: plant outputs -> \
     controller -> tau -> plant, then both step).";

/// Writes both model folders under `out` from the FMUs in `fmu_dir` (FMI
/// 2.0), and both FMI 3.0 folders if `fmu_dir/fmi3/` holds the FMI 3.0
/// archives (both or neither).
pub fn write_crosscheck(fmu_dir: &Path, out: &Path) -> Result<Vec<PathBuf>, CrosscheckError> {
    let plant = registered(crate::ssp::PLANT_MODEL)?;
    let ctrl = registered(crate::ssp::CONTROLLER_MODEL)?;
    let pf = fmu_dir.join(format!("{}.fmu", crate::ssp::PLANT_MODEL));
    let cf = fmu_dir.join(format!("{}.fmu", crate::ssp::CONTROLLER_MODEL));
    for f in [&pf, &cf] {
        if !f.is_file() {
            return Err(CrosscheckError::Missing(f.clone()));
        }
    }
    let dir3 = FmiVersion::V3.dir(fmu_dir);
    let pf3 = dir3.join(format!("{}.fmu", crate::ssp::PLANT_MODEL));
    let cf3 = dir3.join(format!("{}.fmu", crate::ssp::CONTROLLER_MODEL));
    let with3 = match (pf3.is_file(), cf3.is_file()) {
        (true, true) => true,
        (false, false) => false,
        _ => return Err(CrosscheckError::OnlyOneFmi3(pf3, cf3)),
    };
    let pin = plant_inputs(plant, &CROSSCHECK)?;
    let cin = controller_inputs(&pf, &cf, ctrl, &CROSSCHECK)?;
    let (pdir, pref) = write_model(out, &pf, plant, &pin, PLANT_INPUTS_DOC)?;
    let (cdir, cref) = write_model(out, &cf, ctrl, &cin, CONTROLLER_INPUTS_DOC)?;
    let mut dirs = vec![pdir, cdir];
    if with3 {
        dirs.push(write_model3(
            out,
            &pf3,
            plant,
            &pin,
            &pref,
            PLANT_INPUTS_DOC,
        )?);
        dirs.push(write_model3(
            out,
            &cf3,
            ctrl,
            &cin,
            &cref,
            CONTROLLER_INPUTS_DOC,
        )?);
    }
    Ok(dirs)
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
    fn fmi3_columns_group_into_arrays() {
        let md = registered(crate::ssp::PLANT_MODEL).unwrap();
        let names: Vec<String> = [
            "tau[1]", "tau[2]", "tau[3]", "tau[4]", "tau[5]", "tau[6]", "K",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let g = fmi3_groups(md, &names).unwrap();
        assert_eq!(
            g,
            vec![
                ("tau".to_string(), (0..6).collect()),
                ("K".to_string(), vec![6])
            ]
        );
        let t = Table {
            names,
            time: vec![0.0],
            rows: vec![vec![1.0, 2.0, 3.0, 4.0, 5.0, 0.1 + 0.2, -0.5]],
        };
        assert_eq!(
            t.to_csv_grouped(&g),
            "time,tau,K\n0e0,1e0 2e0 3e0 4e0 5e0 3.0000000000000004e-1,-5e-1\n"
        );
        // an array must come whole and in order
        let part: Vec<String> = vec!["tau[1]".into(), "tau[2]".into()];
        assert!(fmi3_groups(md, &part).is_err());
        let swapped: Vec<String> = vec!["tau[2]".into(), "tau[1]".into()];
        assert!(fmi3_groups(md, &swapped).is_err());
        assert!(fmi3_groups(md, &["nope".to_string()]).is_err());
    }

    #[test]
    fn model_dirs_per_version() {
        let v = env!("CARGO_PKG_VERSION");
        assert_eq!(
            model_dir(Path::new("o"), "M"),
            Path::new("o/fmus/2.0/cs/linux64/spacerobot")
                .join(v)
                .join("M")
        );
        assert_eq!(
            model_dir_for(Path::new("o"), FmiVersion::V3, "M"),
            Path::new("o/fmus/3.0/cs/linux64/spacerobot")
                .join(v)
                .join("M")
        );
    }

    #[test]
    fn opt_format() {
        assert_eq!(
            ref_opt(),
            "StartTime,0.0\nStopTime,2.0\nStepSize,0.001\nRelTol,1e-6\n"
        );
    }
}
