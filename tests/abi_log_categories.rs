//! The log categories in the closed loop through the C ABI (`tests/abi`):
//! plant and controller on their defaults, wired by name as every master of
//! the project wires them, stepped in Gauss-Seidel order at 1 ms.
//!
//! * `logEvents` alone stays short: the 15 s combined scenario sends at most
//!   [`MAX_EVENTS`] messages per FMU, among them the plant's summary at
//!   `fmi2Terminate`;
//! * `logIntegrator` carries the plant's line per communication step, and
//!   the summary's counts are the sums of those lines.

mod abi;

use abi::{Fmu, Inst, LogLine, OK};
use model_description::{Causality, VarType};

const PLANT: &str = "ContinuumSpaceRobot";
const CONTROLLER: &str = "ExplicitTimeController";
/// The most `logEvents` messages one FMU may send in the 15 s run.
const MAX_EVENTS: usize = 10;
const H: f64 = 1e-3;

fn fmu(id: &str) -> &'static Fmu {
    abi::fmus()
        .iter()
        .find(|f| f.id == id)
        .unwrap_or_else(|| panic!("{id} is not in the registry"))
}

/// Both FMUs instantiated with only `categories` enabled (from before
/// `fmi2SetupExperiment` on), initialized on their defaults and connected:
/// every controller input from the plant output of the same name, the
/// controller's `tau` to the plant.
struct Loop {
    plant: Inst<'static>,
    ctrl: Inst<'static>,
    /// (plant output, controller input) value references, Real and Integer.
    reals: (Vec<u32>, Vec<u32>),
    ints: (Vec<u32>, Vec<u32>),
    /// (controller output, plant input) of `tau`.
    tau: (Vec<u32>, Vec<u32>),
}

impl Loop {
    fn start(categories: &[&str]) -> Self {
        let (p, c) = (fmu(PLANT), fmu(CONTROLLER));
        let mut plant = p.instantiate("plant");
        let mut ctrl = c.instantiate("controller");
        for i in [&plant, &ctrl] {
            assert_eq!(i.set_debug_logging(true, categories), OK, "{}", i.fmu.id);
            i.clear_log();
        }
        let (mut reals, mut ints) = ((vec![], vec![]), (vec![], vec![]));
        for input in c.inputs() {
            let out = p
                .var(&input.name)
                .filter(|v| v.causality == Causality::Output)
                .unwrap_or_else(|| panic!("the plant has no output {}", input.name));
            let pair = match input.var_type {
                VarType::Real { .. } => &mut reals,
                VarType::Integer { .. } => &mut ints,
                _ => panic!(
                    "controller input {} is neither Real nor Integer",
                    input.name
                ),
            };
            pair.0.push(out.value_reference);
            pair.1.push(input.value_reference);
        }
        let tau_names: Vec<String> = (1..=6).map(|k| format!("tau[{k}]")).collect();
        let tau = (
            tau_names.iter().map(|n| c.vr(n)).collect(),
            tau_names.iter().map(|n| p.vr(n)).collect(),
        );
        for i in [&mut plant, &mut ctrl] {
            assert_eq!(i.setup(0.0), OK);
            assert_eq!(i.enter_init(), OK);
        }
        let lp = Loop {
            plant,
            ctrl,
            reals,
            ints,
            tau,
        };
        lp.plant
            .ok(lp.plant.exit_init(), "plant fmi2ExitInitializationMode");
        lp.measure();
        lp.ctrl
            .ok(lp.ctrl.exit_init(), "controller fmi2ExitInitializationMode");
        lp
    }

    /// Plant outputs to the controller inputs.
    fn measure(&self) {
        let (s, v) = self.plant.get_reals(&self.reals.0);
        self.plant.ok(s, "get the measured Reals");
        self.ctrl.ok(
            self.ctrl.set_reals(&self.reals.1, &v),
            "set the measured Reals",
        );
        let (s, v) = self.plant.get_integers(&self.ints.0);
        self.plant.ok(s, "get the contract");
        self.ctrl
            .ok(self.ctrl.set_integers(&self.ints.1, &v), "set the contract");
    }

    /// `n` Gauss-Seidel steps of [`H`] from `t = 0` at the points `k H`
    /// (as `fmu-build loop`): measure, `tau` to the plant, step both.
    fn run(&mut self, n: usize) {
        for k in 0..n {
            self.measure();
            let (s, tau) = self.ctrl.get_reals(&self.tau.0);
            self.ctrl.ok(s, "get tau");
            self.plant
                .ok(self.plant.set_reals(&self.tau.1, &tau), "set tau");
            let t = k as f64 * H;
            for i in [&mut self.plant, &mut self.ctrl] {
                let s = i.do_step_raw(t, H);
                i.ok(s, &format!("fmi2DoStep at t = {t}"));
                i.t = t + H;
            }
        }
    }

    /// Terminates both; their lines from the start on and the time reached.
    fn finish(mut self) -> (Vec<LogLine>, Vec<LogLine>, f64) {
        for i in [&self.plant, &self.ctrl] {
            assert_eq!(i.terminate(), OK, "{}", i.fmu.id);
        }
        let lines = (
            self.plant.take_lines(),
            self.ctrl.take_lines(),
            self.plant.t,
        );
        self.plant.free();
        self.ctrl.free();
        lines
    }
}

/// The unsigned integer right before the first `suffix` in `m`.
fn number_before(m: &str, suffix: &str) -> u64 {
    let head = &m[..m
        .find(suffix)
        .unwrap_or_else(|| panic!("{suffix:?} not in {m:?}"))];
    let word = head.rsplit(' ').next().unwrap_or("");
    word.parse()
        .unwrap_or_else(|e| panic!("{word:?} before {suffix:?} in {m:?}: {e}"))
}

/// The number right after the first `prefix` in `m`, up to the next space,
/// comma or colon (times as messages print them: they read back exactly).
fn number_after(m: &str, prefix: &str) -> f64 {
    let at = m
        .find(prefix)
        .unwrap_or_else(|| panic!("{prefix:?} not in {m:?}"))
        + prefix.len();
    let word: String = m[at..]
        .chars()
        .take_while(|c| !matches!(c, ' ' | ',' | ':'))
        .collect();
    word.parse()
        .unwrap_or_else(|e| panic!("{word:?} after {prefix:?} in {m:?}: {e}"))
}

/// The plant's summary line: the one `fmi2Terminate` line under `logEvents`.
fn summary(lines: &[LogLine]) -> &str {
    let s: Vec<&LogLine> = lines
        .iter()
        .filter(|l| l.category == "logEvents" && l.message.starts_with("fmi2Terminate: "))
        .collect();
    assert_eq!(s.len(), 1, "one summary at fmi2Terminate: {lines:#?}");
    &s[0].message
}

#[test]
fn log_events_alone_stays_short_over_the_combined_scenario() {
    let mut lp = Loop::start(&["logEvents"]);
    lp.run(15_000);
    let (plant, ctrl, t_end) = lp.finish();
    eprintln!(
        "logEvents only, 15 s: plant {} messages, controller {}",
        plant.len(),
        ctrl.len()
    );
    for (id, lines) in [(PLANT, &plant), (CONTROLLER, &ctrl)] {
        for l in lines.iter() {
            eprintln!("  {id} [{}] {}", l.category, l.message);
        }
        assert!(
            lines.len() <= MAX_EVENTS,
            "{id}: {} messages under logEvents: {lines:#?}",
            lines.len()
        );
        assert!(
            lines
                .iter()
                .all(|l| l.category == "logEvents" && l.format_ok),
            "{id}: {lines:#?}"
        );
    }
    let s = summary(&plant);
    assert!(
        s.starts_with("fmi2Terminate: 15000 communication steps from t = 0 s to "),
        "{s}"
    );
    assert_eq!(number_after(s, " s to "), t_end, "{s}");
    assert_eq!(t_end, 15.0);
    let steps = number_before(s, " internal steps (");
    assert!(steps >= 15_000, "{s}");
}

#[test]
fn log_integrator_has_a_line_per_step_that_the_summary_adds_up() {
    const STEPS: usize = 40;
    let mut lp = Loop::start(&["logIntegrator"]);
    lp.run(STEPS);
    let (plant, ctrl, _) = lp.finish();
    assert!(
        ctrl.is_empty(),
        "the controller has no integrator: {ctrl:#?}"
    );
    assert_eq!(plant.len(), STEPS, "{plant:#?}");
    for (k, l) in plant.iter().enumerate() {
        assert_eq!(l.category, "logIntegrator");
        let m = &l.message;
        assert!(
            m.starts_with("fmi2DoStep: at t = ") && m.ends_with(" rejected"),
            "{m:?}"
        );
        assert_eq!(number_after(m, "at t = "), k as f64 * H, "{m:?}");
        assert_eq!(number_after(m, ", h = "), H, "{m:?}");
    }

    // both categories: the same lines and the summary, whose counts are their sums
    let mut lp = Loop::start(&["logEvents", "logIntegrator"]);
    lp.run(STEPS);
    let (plant, _, t_end) = lp.finish();
    let per_step: Vec<&LogLine> = plant
        .iter()
        .filter(|l| l.category == "logIntegrator")
        .collect();
    assert_eq!(per_step.len(), STEPS);
    let steps: u64 = per_step
        .iter()
        .map(|l| number_before(&l.message, " steps, "))
        .sum();
    let rejected: u64 = per_step
        .iter()
        .map(|l| number_before(&l.message, " rejected"))
        .sum();
    let s = summary(&plant);
    assert!(
        s.contains(&format!("{STEPS} communication steps from t = 0 s to ")),
        "{s}"
    );
    assert_eq!(number_after(s, " s to "), t_end, "{s}");
    assert_eq!(number_before(s, " internal steps ("), steps, "{s}");
    assert_eq!(number_before(s, " rejected, "), rejected, "{s}");
    let busiest = per_step
        .iter()
        .map(|l| number_before(&l.message, " steps, ") + number_before(&l.message, " rejected"))
        .max()
        .unwrap();
    assert_eq!(
        number_after(s, "the most in one communication step: "),
        busiest as f64,
        "{s}"
    );
}
