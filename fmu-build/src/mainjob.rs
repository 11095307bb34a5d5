//! The main job (README's first command): the paper's combined scenario
//! (Section 7.3: explicit-time planner with measured pose feedback feeding the
//! explicit-time tracker on the free-floating plant, Table 2 start, 1 ms
//! communication steps, 15 s) through the co-simulation runner, with a
//! progress display, a short report, CSV trajectories and PNG plots.

use crate::cosim::{run_loop, write_csv, CosimError, LoopResult, LoopSpec};
use crate::file::FileError;
use crate::plot::{plot_panels, Panel, PlotError, Series};
use std::io::{IsTerminal, Write};
use std::path::Path;

/// Figures of one closed-loop run.
#[derive(Clone, Debug)]
pub struct Metrics {
    /// End-effector position error `||ee.r - ee_d.r||` over time (m).
    pub pos_err: Vec<f64>,
    /// End-effector attitude error angle between `ee.quat` and `ee_d.quat` (deg).
    pub att_err_deg: Vec<f64>,
    /// Joint tracking error `||q - q_d||` over time (rad, phi wrapped). Near a
    /// straight segment the phi error is meaningless (see `shape_err`).
    pub joint_err: Vec<f64>,
    /// Shape tracking error `||x(q) - x(q_d)||` in bending coordinates
    /// `(theta cos phi, theta sin phi)` (rad): well defined through straight.
    pub shape_err: Vec<f64>,
    /// Per-segment bending speed `|(thetadot, theta phidot)|` over time (rad/s).
    pub bending_speed: [Vec<f64>; 3],
    /// Largest `|qd_i|` over all six joint rates (rad/s). Near a straight
    /// segment `phidot` is ill-defined (it can be huge while the arm barely
    /// moves), so see also `peak_bending_speed`.
    pub peak_joint_speed: f64,
    /// Largest per-segment bending-coordinate speed
    /// `|(thetadot, theta phidot)|` (rad/s), the physical rate of shape change.
    pub peak_bending_speed: f64,
    pub peak_tau: f64,
}

fn col(r: &LoopResult, name: &str) -> Vec<f64> {
    r.column(name)
        .unwrap_or_else(|| panic!("column {name} not recorded"))
}

fn vcols(r: &LoopResult, base: &str, n: usize) -> Vec<Vec<f64>> {
    (1..=n).map(|i| col(r, &format!("{base}[{i}]"))).collect()
}

fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    a - t * (a / t).round()
}

/// Errors and peaks from a recorded run (plant measurements against the
/// controller's desired values).
/// The shape error `|x(q) - x(q_d)|` (rad) of joint angles `q` against the
/// planned `q_d` (both `[phi1, theta1, ..]`), in the bending coordinates
/// `x = theta (cos phi, sin phi)` per segment, which are smooth where a
/// segment is straight.
pub fn shape_error(q: &[f64; 6], q_d: &[f64; 6]) -> f64 {
    let mut se = 0.0;
    for seg in 0..3 {
        let (ph, th) = (q[2 * seg], q[2 * seg + 1]);
        let (phd, thd) = (q_d[2 * seg], q_d[2 * seg + 1]);
        se += (th * ph.cos() - thd * phd.cos()).powi(2) + (th * ph.sin() - thd * phd.sin()).powi(2);
    }
    se.sqrt()
}

pub fn metrics(r: &LoopResult) -> Metrics {
    let (ee, eed) = (vcols(r, "ee.r", 3), vcols(r, "ee_d.r", 3));
    let (qe, qed) = (vcols(r, "ee.quat", 4), vcols(r, "ee_d.quat", 4));
    let (q, qd) = (vcols(r, "q", 6), vcols(r, "q_d", 6));
    let (qdot, tau) = (vcols(r, "qd", 6), vcols(r, "tau", 6));
    let n = r.rows.len();
    let mut m = Metrics {
        pos_err: vec![],
        att_err_deg: vec![],
        joint_err: vec![],
        shape_err: vec![],
        bending_speed: [vec![], vec![], vec![]],
        peak_joint_speed: 0.0,
        peak_bending_speed: 0.0,
        peak_tau: 0.0,
    };
    for k in 0..n {
        m.pos_err.push(
            (0..3)
                .map(|i| (ee[i][k] - eed[i][k]).powi(2))
                .sum::<f64>()
                .sqrt(),
        );
        // angle of q_d^-1 q as 2 atan2(|vector part|, |w|): accurate for
        // small angles, where acos of the dot product loses all digits
        let (a, b) = (
            [qed[0][k], qed[1][k], qed[2][k], qed[3][k]],
            [qe[0][k], qe[1][k], qe[2][k], qe[3][k]],
        );
        let w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        let v = [
            a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2],
            a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1],
            a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0],
        ];
        let vn = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        m.att_err_deg.push(2.0 * vn.atan2(w.abs()).to_degrees());
        m.joint_err.push(
            (0..6)
                .map(|i| {
                    let d = q[i][k] - qd[i][k];
                    if i % 2 == 0 {
                        wrap(d)
                    } else {
                        d
                    }
                })
                .map(|d| d * d)
                .sum::<f64>()
                .sqrt(),
        );
        for i in 0..6 {
            m.peak_joint_speed = m.peak_joint_speed.max(qdot[i][k].abs());
            m.peak_tau = m.peak_tau.max(tau[i][k].abs());
        }
        let at = |c: &[Vec<f64>]| std::array::from_fn(|i| c[i][k]);
        m.shape_err.push(shape_error(&at(&q), &at(&qd)));
        for seg in 0..3 {
            let (th, thd, phd) = (q[2 * seg + 1][k], qdot[2 * seg + 1][k], qdot[2 * seg][k]);
            m.bending_speed[seg].push((thd * thd + th * th * phd * phd).sqrt());
            m.peak_bending_speed = m
                .peak_bending_speed
                .max((thd * thd + th * th * phd * phd).sqrt());
        }
    }
    m
}

/// First time after which `e` stays below `bound` (None if it ends above).
pub fn settle_time(t: &[f64], e: &[f64], bound: f64) -> Option<f64> {
    match e.iter().rposition(|v| v.is_nan() || *v >= bound) {
        None => t.first().copied(),
        Some(i) if i + 1 < t.len() => Some(t[i + 1]),
        _ => None,
    }
}

fn fmt_settle(s: Option<f64>) -> String {
    s.map_or("never (above at the end)".to_string(), |t| {
        format!("{t:.3} s")
    })
}

/// Prints the short result of a run (errors, settling, peaks, speed).
pub fn print_summary(r: &LoopResult, spec: &LoopSpec) -> (Vec<f64>, Metrics) {
    let t = col(r, "time");
    let m = metrics(r);
    let last = t.len() - 1;
    println!("result:");
    println!(
        "  final end-effector position error  {:.3e} m",
        m.pos_err[last]
    );
    println!(
        "  final end-effector attitude error  {:.3e} deg",
        m.att_err_deg[last]
    );
    for (b, name) in [(1e-6, "1e-6 m (paper)"), (1e-3, "1e-3 m")] {
        println!(
            "  position error stayed below {name:16} from {}",
            fmt_settle(settle_time(&t, &m.pos_err, b))
        );
    }
    for (b, name) in [(1e-3, "1e-3 deg (paper)"), (0.5, "0.5 deg")] {
        println!(
            "  attitude error stayed below {name:16} from {}",
            fmt_settle(settle_time(&t, &m.att_err_deg, b))
        );
    }
    println!(
        "  joint tracking error: max {:.3e} rad, at the end {:.3e} rad",
        m.joint_err.iter().cloned().fold(0.0, f64::max),
        m.joint_err[last]
    );
    println!(
        "  shape tracking error |x(q) - x(q_d)|: max {:.3e} rad, at the end {:.3e} rad",
        m.shape_err.iter().cloned().fold(0.0, f64::max),
        m.shape_err[last]
    );
    println!(
        "  peak joint speed                   {:.3} rad/s (all |qd|; phidot is ill-defined near straight)",
        m.peak_joint_speed
    );
    println!(
        "  peak bending speed                 {:.3} rad/s (per segment |(thetadot, theta phidot)|)",
        m.peak_bending_speed
    );
    println!("  peak |tau|                         {:.1} N m", m.peak_tau);
    for (w, name) in r.warnings.iter().zip(["plant", "controller"]) {
        println!(
            "  {name:10} calls answering fmi2Warning: {} (fmi2GetReal {}, fmi2DoStep {}, fmi2Terminate {}, other {})",
            w.total(),
            w.get_real,
            w.do_step,
            w.terminate,
            w.other
        );
    }
    println!(
        "  wall time                          {:.2} s ({} steps)",
        r.wall_seconds, r.steps
    );
    println!(
        "  real-time factor                   {:.1}x",
        spec.t_end / r.wall_seconds
    );
    (t, m)
}

/// Why the main job stopped: its folder, the closed loop (or its CSV) or a plot.
#[derive(Debug, thiserror::Error)]
pub enum MainJobError {
    #[error(transparent)]
    Folder(#[from] FileError),
    #[error(transparent)]
    Loop(#[from] CosimError),
    #[error(transparent)]
    Plot(#[from] PlotError),
}

/// Runs the combined scenario and writes `out/closed_loop.csv` and the plots.
pub fn main_job(fmu_dir: &Path, out: &Path) -> Result<(), MainJobError> {
    crate::file::create_dir_all(out)?;
    let spec = LoopSpec {
        plant: fmu_dir.join("ContinuumSpaceRobot.fmu"),
        controller: fmu_dir.join("ExplicitTimeController.fmu"),
        t_start: 0.0,
        t_end: 15.0,
        h: 1e-3,
        // Every parameter at the FMUs' defaults: the plant's modal
        // collocation resolves the bending modes at any communication step,
        // the controller keeps its zero-order-hold correction.
        plant_params: vec![],
        controller_params: vec![],
        record_every: 10,
        time: Default::default(),
        order: Default::default(),
    };
    println!(
        "main job: paper Section 7.3 (explicit-time planner, measured pose feedback, explicit-time tracker), \
         Table 2 start, 15 s in 1 ms steps; both FMUs on their defaults (plant: modal collocation, tol 1e-5; controller: ctrl.zoh_comp = true)"
    );
    let tty = std::io::stderr().is_terminal();
    let r = run_loop(&spec, |t| {
        let pct = (t / spec.t_end * 100.0).round() as usize;
        if tty {
            let bar: String = (0..50)
                .map(|i| if i * 2 < pct { '#' } else { '.' })
                .collect();
            eprint!("\r  [{bar}] {pct:3}%  t = {t:6.3} s");
            let _ = std::io::stderr().flush();
        } else if pct.is_multiple_of(10) {
            eprintln!("  {pct:3}%  t = {t:6.3} s");
        }
    })?;
    if tty {
        eprintln!("\r  [{}] 100%  t = {:6.3} s", "#".repeat(50), spec.t_end);
    }
    let (t, m) = print_summary(&r, &spec);
    let csv = out.join("closed_loop.csv");
    write_csv(&csv, &r)?;
    plots(out, &t, &r, &m)?;
    println!(
        "wrote {} and the plots errors.png, joints.png, tracking.png, torques.png under {}",
        csv.display(),
        out.display()
    );
    Ok(())
}

fn panel<'a>(title: &str, y_label: &str, log_y: bool, series: Vec<Series<'a>>) -> Panel<'a> {
    Panel {
        title: title.into(),
        y_label: y_label.into(),
        log_y,
        series,
    }
}

/// The main job's PNG plots.
pub fn plots(out: &Path, t: &[f64], r: &LoopResult, m: &Metrics) -> Result<(), PlotError> {
    plot_panels(
        &out.join("errors.png"),
        t,
        &[
            panel(
                "End-effector position error",
                "m",
                true,
                vec![Series {
                    label: "|p - p_d|".into(),
                    y: &m.pos_err,
                }],
            ),
            panel(
                "End-effector attitude error",
                "deg",
                true,
                vec![Series {
                    label: "angle(q, q_d)".into(),
                    y: &m.att_err_deg,
                }],
            ),
        ],
    )?;
    let q = vcols(r, "q", 6);
    let qd = vcols(r, "q_d", 6);
    let names = ["phi1", "theta1", "phi2", "theta2", "phi3", "theta3"];
    let mut jp = Vec::new();
    for seg in 0..3 {
        jp.push(panel(
            &format!("Segment {}: joint angles and plan", seg + 1),
            "rad",
            false,
            vec![
                Series {
                    label: names[2 * seg].into(),
                    y: &q[2 * seg],
                },
                Series {
                    label: format!("{} planned", names[2 * seg]),
                    y: &qd[2 * seg],
                },
                Series {
                    label: names[2 * seg + 1].into(),
                    y: &q[2 * seg + 1],
                },
                Series {
                    label: format!("{} planned", names[2 * seg + 1]),
                    y: &qd[2 * seg + 1],
                },
            ],
        ));
    }
    plot_panels(&out.join("joints.png"), t, &jp)?;
    plot_panels(
        &out.join("tracking.png"),
        t,
        &[
            panel(
                "Joint tracking error",
                "rad",
                true,
                vec![
                    Series {
                        label: "|q - q_d| (phi wrapped)".into(),
                        y: &m.joint_err,
                    },
                    Series {
                        label: "|x(q) - x(q_d)| (bending coordinates)".into(),
                        y: &m.shape_err,
                    },
                ],
            ),
            panel(
                "Bending speed per segment |(thetadot, theta phidot)|",
                "rad/s",
                false,
                (0..3)
                    .map(|i| Series {
                        label: format!("segment {}", i + 1),
                        y: &m.bending_speed[i],
                    })
                    .collect(),
            ),
        ],
    )?;
    let tau = vcols(r, "tau", 6);
    plot_panels(
        &out.join("torques.png"),
        t,
        &[
            panel(
                "Bending torques",
                "N m",
                false,
                (0..3)
                    .map(|i| Series {
                        label: format!("tau_{}", names[2 * i + 1]),
                        y: &tau[2 * i + 1],
                    })
                    .collect(),
            ),
            panel(
                "Bending-plane torques",
                "N m",
                false,
                (0..3)
                    .map(|i| Series {
                        label: format!("tau_{}", names[2 * i]),
                        y: &tau[2 * i],
                    })
                    .collect(),
            ),
        ],
    )
}
