//! `fmu-build linearize`: the plant's linear model at an operating point,
//! through its Model Exchange interface and the `fmi` crate's FMI 2.0
//! importer (the FMI calls any tool makes, not this project's code):
//!
//! 1. `fmi2Instantiate` (Model Exchange) of the archive, the pose `q_start`,
//!    the joint rates `qd_start`, the base pose and velocity and the torque
//!    `tau` set in Initialization Mode (the torque by default the one that
//!    holds `q` at rest, so that the point is an equilibrium when the rates
//!    are zero), `fmi2ExitInitializationMode`,
//!    `fmi2EnterContinuousTimeMode`;
//! 2. one `fmi2GetDirectionalDerivative` per state and per chosen input,
//!    each a column of `[A; C]` or `[B; D]` (`dx/dt = A x + B u`,
//!    `y = C x + D u`, deviations from the point);
//! 3. the matrices as CSV (`A.csv`, `B.csv`, `C.csv`, `D.csv`: a header row
//!    with the column names, then one row per row name) and the eigenvalues
//!    of `A` (`eigenvalues.csv`), from nalgebra's Schur decomposition.
//!
//! The states are the 19 continuous states in the order of `<Derivatives>`
//! (`state.x[1..6]`, `state.xd[1..6]`, `state.r0[1..3]`, `state.quat[1..4]`).
//! At rest under the holding torque the bending modes are the six pairs
//! `+-i omega_j`; the base position and attitude add zero eigenvalues.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceME, ModelExchange};
use fmi::traits::FmiImport;
use nalgebra::{Complex, DMatrix};
use spacerobot::fmtnum::Num;
use spacerobot::model::{holding_torque, Params};

/// The continuous states, in the order of `<Derivatives>`.
pub const STATE_GROUPS: [(&str, usize); 4] = [
    ("state.x", 6),
    ("state.xd", 6),
    ("state.r0", 3),
    ("state.quat", 4),
];

/// The inputs of the default linearization.
pub const DEFAULT_INPUTS: [&str; 1] = ["tau"];

/// The outputs of the default linearization: the joint angles and rates
/// and the end-effector pose (what the controller measures of the arm).
pub const DEFAULT_OUTPUTS: [&str; 4] = ["q", "qd", "ee.r", "ee.quat"];

/// The operating point and what to linearize.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// The plant's FMI 2.0 archive.
    pub fmu: PathBuf,
    /// Joint angles and rates (paper coordinates, rad, rad/s).
    pub q: [f64; 6],
    pub qd: [f64; 6],
    /// Base centre of mass (m) and 3-2-1 Euler angles (rad).
    pub base_r: [f64; 3],
    pub base_euler: [f64; 3],
    /// Base velocity and angular velocity (m/s, rad/s); `None`: those of zero
    /// total momentum.
    pub base_vw: Option<([f64; 3], [f64; 3])>,
    /// The joint force; `None`: the holding torque of `q` (default robot
    /// parameters).
    pub tau: Option<[f64; 6]>,
    /// Input and output names: a scalar (`tau[2]`) or a vector (`tau`, all
    /// its elements).
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
}

impl Spec {
    /// The Table 2 start at rest under its holding torque, the default
    /// inputs and outputs, the archive `fmu`.
    pub fn new(fmu: PathBuf) -> Self {
        Self {
            fmu,
            q: [0.8; 6],
            qd: [0.0; 6],
            base_r: [0.0; 3],
            base_euler: [0.0; 3],
            base_vw: None,
            tau: None,
            inputs: DEFAULT_INPUTS.iter().map(|s| s.to_string()).collect(),
            outputs: DEFAULT_OUTPUTS.iter().map(|s| s.to_string()).collect(),
        }
    }
}

/// The linear model at the point.
#[derive(Clone, Debug)]
pub struct Linearization {
    pub states: Vec<String>,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
    /// The eigenvalues of `A`, by ascending imaginary part, then real part.
    pub eigenvalues: Vec<Complex<f64>>,
    /// The torque of the point (N m).
    pub tau: [f64; 6],
}

impl Linearization {
    /// The angular frequencies (rad/s, ascending) of the oscillating modes:
    /// the positive imaginary parts of the eigenvalues above `floor`.
    pub fn frequencies(&self, floor: f64) -> Vec<f64> {
        let mut w: Vec<f64> = self
            .eigenvalues
            .iter()
            .filter(|e| e.im > floor)
            .map(|e| e.im)
            .collect();
        w.sort_by(f64::total_cmp);
        w
    }
}

/// The names `base[1]` .. `base[n]` of a vector variable, or `name` itself
/// for a scalar, as the description `md` has them.
fn expand(vars: &[(String, u32)], name: &str) -> anyhow::Result<Vec<(String, u32)>> {
    if let Some(v) = vars.iter().find(|v| v.0 == name) {
        return Ok(vec![v.clone()]);
    }
    let prefix = format!("{name}[");
    let elems: Vec<(String, u32)> = vars
        .iter()
        .filter(|v| v.0.starts_with(&prefix))
        .cloned()
        .collect();
    if elems.is_empty() {
        bail!("the plant has no variable {name:?}");
    }
    Ok(elems)
}

/// Linearizes the plant of `spec` (module documentation).
pub fn linearize(spec: &Spec) -> anyhow::Result<Linearization> {
    let import: Fmi2Import =
        fmi::import::from_path(&spec.fmu).map_err(|e| anyhow!("{}: {e}", spec.fmu.display()))?;
    let md = import.model_description();
    let vars: Vec<(String, u32)> = md
        .model_variables
        .variables
        .iter()
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    let vr = |name: &str| -> anyhow::Result<u32> {
        vars.iter()
            .find(|v| v.0 == name)
            .map(|v| v.1)
            .ok_or_else(|| anyhow!("the plant has no variable {name:?}"))
    };
    let mut states = Vec::new();
    for (group, n) in STATE_GROUPS {
        for k in 1..=n {
            states.push(format!("{group}[{k}]"));
        }
    }
    let state_vrs = states
        .iter()
        .map(|s| vr(s))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let der_vrs = states
        .iter()
        .map(|s| vr(&format!("der({s})")))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let named = |names: &[String]| -> anyhow::Result<Vec<(String, u32)>> {
        Ok(names
            .iter()
            .map(|n| expand(&vars, n))
            .collect::<anyhow::Result<Vec<_>>>()?
            .concat())
    };
    let inputs = named(&spec.inputs)?;
    let outputs = named(&spec.outputs)?;

    let mut inst = InstanceME::new(&import, "linearize", false, false)
        .map_err(|e| anyhow!("fmi2Instantiate (Model Exchange): {e}"))?;
    let call = |what: &str, r: Result<fmi::fmi2::Fmi2Res, fmi::fmi2::Fmi2Error>| {
        r.map(|_| ()).map_err(|e| anyhow!("{what}: {e:?}"))
    };
    call(
        "fmi2SetupExperiment",
        inst.setup_experiment(None, 0.0, None),
    )?;
    call(
        "fmi2EnterInitializationMode",
        inst.enter_initialization_mode(),
    )?;
    let q = nalgebra::Vector6::from_column_slice(&spec.q);
    let tau = spec
        .tau
        .unwrap_or_else(|| holding_torque(&Params::default(), &q));
    let mut set = |name: &str, values: &[f64]| -> anyhow::Result<()> {
        let vrs: Vec<u32> = (1..=values.len())
            .map(|k| vr(&format!("{name}[{k}]")))
            .collect::<anyhow::Result<_>>()?;
        call(&format!("fmi2SetReal({name})"), inst.set_real(&vrs, values))
    };
    set("q_start", &spec.q)?;
    set("qd_start", &spec.qd)?;
    set("base.r_start", &spec.base_r)?;
    set("base.euler_start", &spec.base_euler)?;
    set("tau", &tau)?;
    if let Some((v, w)) = spec.base_vw {
        set("base.v_start", &v)?;
        set("base.w_start", &w)?;
        call(
            "fmi2SetBoolean(zero_momentum)",
            inst.set_boolean(&[vr("zero_momentum")?], &[0]),
        )?;
    }
    call(
        "fmi2ExitInitializationMode",
        inst.exit_initialization_mode(),
    )?;
    call(
        "fmi2EnterContinuousTimeMode",
        inst.enter_continuous_time_mode(),
    )?;

    let unknowns: Vec<u32> = der_vrs
        .iter()
        .copied()
        .chain(outputs.iter().map(|o| o.1))
        .collect();
    let (nx, ny) = (states.len(), outputs.len());
    // the `fmi` crate (0.8) asserts that there are as many knowns as
    // unknowns (it compares the wrong lengths), so the known is listed that
    // many times, seeded once: the derivative along a repeated known is the
    // sum of its seeds
    let mut seed = vec![0.0; unknowns.len()];
    seed[0] = 1.0;
    let column = |known: u32| -> anyhow::Result<Vec<f64>> {
        let mut out = vec![0.0; unknowns.len()];
        let knowns = vec![known; unknowns.len()];
        call(
            "fmi2GetDirectionalDerivative",
            inst.get_directional_derivative(&unknowns, &knowns, &seed, &mut out),
        )?;
        Ok(out)
    };
    let (mut a, mut c) = (DMatrix::zeros(nx, nx), DMatrix::zeros(ny, nx));
    for (j, &s) in state_vrs.iter().enumerate() {
        let col = column(s)?;
        for i in 0..nx {
            a[(i, j)] = col[i];
        }
        for i in 0..ny {
            c[(i, j)] = col[nx + i];
        }
    }
    let nu = inputs.len();
    let (mut b, mut d) = (DMatrix::zeros(nx, nu), DMatrix::zeros(ny, nu));
    for (j, input) in inputs.iter().enumerate() {
        let col = column(input.1)?;
        for i in 0..nx {
            b[(i, j)] = col[i];
        }
        for i in 0..ny {
            d[(i, j)] = col[nx + i];
        }
    }
    let mut eigenvalues: Vec<Complex<f64>> =
        a.clone().complex_eigenvalues().iter().copied().collect();
    eigenvalues.sort_by(|x, y| x.im.total_cmp(&y.im).then(x.re.total_cmp(&y.re)));
    Ok(Linearization {
        states,
        inputs: inputs.into_iter().map(|i| i.0).collect(),
        outputs: outputs.into_iter().map(|o| o.0).collect(),
        a,
        b,
        c,
        d,
        eigenvalues,
        tau,
    })
}

/// A matrix as CSV: the header `row,<cols>`, then each row's name and values
/// (shortest round-trip form).
fn csv(m: &DMatrix<f64>, rows: &[String], cols: &[String]) -> String {
    let mut s = String::from("row");
    for c in cols {
        let _ = write!(s, ",{c}");
    }
    s.push('\n');
    for (i, r) in rows.iter().enumerate() {
        s.push_str(r);
        for j in 0..cols.len() {
            let _ = write!(s, ",{}", Num(m[(i, j)]));
        }
        s.push('\n');
    }
    s
}

/// Writes `A.csv`, `B.csv`, `C.csv`, `D.csv` and `eigenvalues.csv` into `dir`.
pub fn write(lin: &Linearization, dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let (x, u, y) = (&lin.states, &lin.inputs, &lin.outputs);
    let ders: Vec<String> = x.iter().map(|s| format!("der({s})")).collect();
    let mut eig = String::from("re,im\n");
    for e in &lin.eigenvalues {
        let _ = writeln!(eig, "{},{}", Num(e.re), Num(e.im));
    }
    let files = [
        ("A.csv", csv(&lin.a, &ders, x)),
        ("B.csv", csv(&lin.b, &ders, u)),
        ("C.csv", csv(&lin.c, y, x)),
        ("D.csv", csv(&lin.d, y, u)),
        ("eigenvalues.csv", eig),
    ];
    let mut written = Vec::new();
    for (name, text) in files {
        let p = dir.join(name);
        std::fs::write(&p, text).with_context(|| format!("cannot write {}", p.display()))?;
        written.push(p);
    }
    Ok(written)
}

/// Three comma-separated numbers, or six.
fn numbers<const N: usize>(option: &str, v: &str) -> anyhow::Result<[f64; N]> {
    let xs: Vec<f64> = v
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| anyhow!("linearize: {option} {v:?}: {e}"))?;
    xs.try_into()
        .map_err(|_| anyhow!("linearize: {option} {v:?}: expected {N} comma-separated numbers"))
}

/// `fmu-build linearize [options]` (the usage text of [`crate::cli`]).
pub fn cli(args: &[String], default_fmu: PathBuf, default_out: PathBuf) -> anyhow::Result<()> {
    let mut spec = Spec::new(default_fmu);
    let mut out = default_out;
    let (mut inputs, mut outputs) = (Vec::new(), Vec::new());
    let (mut v, mut w) = (None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let x = it
            .next()
            .cloned()
            .ok_or_else(|| anyhow!("linearize: {a} needs a value"))?;
        match a.as_str() {
            "--fmu" => spec.fmu = PathBuf::from(x),
            "--out" => out = PathBuf::from(x),
            "--q" => spec.q = numbers(a, &x)?,
            "--qd" => spec.qd = numbers(a, &x)?,
            "--base-r" => spec.base_r = numbers(a, &x)?,
            "--base-euler" => spec.base_euler = numbers(a, &x)?,
            "--base-v" => v = Some(numbers(a, &x)?),
            "--base-w" => w = Some(numbers(a, &x)?),
            "--tau" => spec.tau = Some(numbers(a, &x)?),
            "--input" => inputs.push(x),
            "--output" => outputs.push(x),
            _ => bail!("linearize: unexpected argument {a:?}"),
        }
    }
    if v.is_some() || w.is_some() {
        spec.base_vw = Some((v.unwrap_or_default(), w.unwrap_or_default()));
    }
    if !inputs.is_empty() {
        spec.inputs = inputs;
    }
    if !outputs.is_empty() {
        spec.outputs = outputs;
    }
    let lin = linearize(&spec)?;
    for p in write(&lin, &out)? {
        println!("wrote {}", p.display());
    }
    println!(
        "{} states, {} inputs, {} outputs; tau = {}",
        lin.states.len(),
        lin.inputs.len(),
        lin.outputs.len(),
        spacerobot::fmtnum::Nums(&lin.tau)
    );
    println!("eigenvalues of A:");
    for e in &lin.eigenvalues {
        println!("  {:>24} {:+e} i", format!("{:e}", e.re), e.im);
    }
    let f = lin.frequencies(1e-6);
    if !f.is_empty() {
        let hz: Vec<String> = f
            .iter()
            .map(|w| format!("{:.6} rad/s ({:.4} Hz)", w, w / std::f64::consts::TAU))
            .collect();
        println!("oscillating modes: {}", hz.join(", "));
    }
    Ok(())
}
