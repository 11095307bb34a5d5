//! The controller's one-sample prediction (`ctrl.delay = auto`, the
//! default) along the combined scenario, with both FMUs' model code in
//! process (below the C layer), 1 ms steps, every controller input
//! connected to the plant output of the same name.
//!
//! The prediction integrates the last sample over the step with the torque
//! the controller takes as held. In a Gauss-Seidel loop the plant holds the
//! torque of the fresh inputs; a prediction with another torque drifts from
//! the measurement by a factor of about 1.1 per step (the stiff bending
//! modes under the held-step correction), from rounding at 1 ms to
//! 4.6e3 N m at 0.28 s, where the predicted step, under a held torque of
//! 2e5 N m, made the mass matrix singular. These tests check that the
//! predicted state's torque is, at every sample, the one the measurement
//! then gives, in either master order.

mod common;

use common::fmu_model::{vr, Log};
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};
use spacerobot::control::planner::Pose;
use spacerobot::control::predictor::{Measured, Predictor};
use spacerobot::control::tracker::BaseState;
use spacerobot::control::Coords;
use spacerobot::fmi::FmuModel;
// the Real signals the controller measures (plant output -> controller input)
use spacerobot::fmus::controller::MEASURED;
use spacerobot::fmus::{controller, plant};
use spacerobot::model::{Model, Params};

#[derive(Clone, Copy, PartialEq)]
enum Order {
    /// plant outputs -> controller inputs, then `tau` -> plant
    GaussSeidel,
    /// `tau` read before the measured inputs are set
    Jacobi,
}

struct Loop {
    plant: Box<dyn FmuModel>,
    ctrl: Box<dyn FmuModel>,
    plant_log: Log,
    ctrl_log: Log,
    /// (plant vr, controller vr) of the Reals and the Integers (contract).
    reals: Vec<(u32, u32)>,
    ints: Vec<(u32, u32)>,
    /// (controller vr, plant vr) of `tau`.
    tau: Vec<(u32, u32)>,
}

impl Loop {
    fn start() -> Self {
        let mut plant = plant::instantiate();
        let mut ctrl = controller::instantiate();
        fn names(base: &'static str, n: usize) -> impl Iterator<Item = String> {
            (1..=n).map(move |i| format!("{base}[{i}]"))
        }
        let reals = MEASURED
            .iter()
            .flat_map(|(n, k)| names(n, *k))
            .map(|n| (vr(plant.as_ref(), &n), vr(ctrl.as_ref(), &n)))
            .collect();
        let ints = plant
            .description()
            .variables
            .iter()
            .filter(|v| v.name.starts_with("contract."))
            .map(|v| (v.value_reference, vr(ctrl.as_ref(), &v.name)))
            .collect();
        let tau = names("tau", 6)
            .map(|n| (vr(ctrl.as_ref(), &n), vr(plant.as_ref(), &n)))
            .collect();
        let mut lp = Loop {
            plant_log: Log::default(),
            ctrl_log: Log::default(),
            reals,
            ints,
            tau,
            plant: {
                plant.setup_experiment(None, 0.0, Some(15.0));
                plant
            },
            ctrl: {
                ctrl.setup_experiment(None, 0.0, Some(15.0));
                ctrl
            },
        };
        lp.plant
            .exit_initialization_mode(&mut lp.plant_log)
            .unwrap();
        lp.set_measured();
        lp.ctrl.exit_initialization_mode(&mut lp.ctrl_log).unwrap();
        lp
    }

    fn set_measured(&mut self) {
        for &(p, c) in &self.reals {
            let v = self.plant.get_real(p);
            self.ctrl.set_real(c, v).unwrap();
        }
        for &(p, c) in &self.ints {
            let v = self.plant.get_integer(p);
            self.ctrl.set_integer(c, v).unwrap();
        }
    }

    fn read_tau(ctrl: &mut dyn FmuModel, tau: &[(u32, u32)]) -> [f64; 6] {
        let mut u = [0.0; 6];
        for (i, &(c, _)) in tau.iter().enumerate() {
            u[i] = ctrl.get_real(c);
        }
        u
    }

    /// One exchange and step at `t`; returns the torque the plant holds and
    /// the one the controller gives for the fresh measurement.
    fn step(&mut self, order: Order, t: f64, h: f64) -> ([f64; 6], [f64; 6]) {
        let early = (order == Order::Jacobi).then(|| Self::read_tau(self.ctrl.as_mut(), &self.tau));
        self.set_measured();
        let fresh = Self::read_tau(self.ctrl.as_mut(), &self.tau);
        let held = early.unwrap_or(fresh);
        for (i, &(_, p)) in self.tau.iter().enumerate() {
            self.plant.set_real(p, held[i]).unwrap();
        }
        self.plant.do_step(t, h, &mut self.plant_log).unwrap();
        self.ctrl.do_step(t, h, &mut self.ctrl_log).unwrap();
        (held, fresh)
    }

    /// The torque a read before the measured inputs gives now (the state
    /// predicted from the last sample), on a copy of the controller, so
    /// that the loop itself sees no such read.
    fn predicted_tau(&self) -> [f64; 6] {
        let mut copy = self.ctrl.clone_model();
        Self::read_tau(copy.as_mut(), &self.tau)
    }

    fn terminate(&mut self) {
        self.ctrl.terminate(&mut self.ctrl_log);
    }
}

fn max_diff(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

const H: f64 = 1e-3;

/// Gauss-Seidel (the runner's order): at every sample the torque of the
/// state predicted from the last sample equals the torque of the
/// measurement to well below 1e-6 N m of about 7.4e3 N m (before the fix
/// it drifted by 1.1x per step, to 4.6e3 N m at 0.28 s, and the
/// prediction then failed), and no prediction fails.
#[test]
fn gauss_seidel_prediction_follows_the_measurement() {
    let mut lp = Loop::start();
    let (mut worst, mut at) = (0.0, 0.0);
    for k in 0..400 {
        let t = k as f64 * H;
        let predicted = (k >= 2).then(|| lp.predicted_tau());
        let (held, fresh) = lp.step(Order::GaussSeidel, t, H);
        assert_eq!(held, fresh);
        if let Some(p) = predicted {
            let d = max_diff(&p, &fresh);
            if d.is_nan() || d > worst {
                (worst, at) = (d, t);
            }
        }
    }
    lp.terminate();
    eprintln!("Gauss-Seidel: largest |tau(predicted) - tau(measured)| {worst:e} N m at t = {at} s");
    assert!(worst < 1e-6, "{worst} N m at t = {at} s");
    assert!(worst > 0.0, "the prediction is no copy of the measurement");
    assert_eq!(lp.ctrl_log.failed_predictions(), Vec::<&String>::new());
}

/// Jacobi order: the plant holds the predicted state's torque, which agrees
/// with the torque the measurement then gives to well below 1e-6 N m; no
/// prediction fails.
#[test]
fn jacobi_prediction_follows_the_measurement() {
    let mut lp = Loop::start();
    let mut worst: f64 = 0.0;
    for k in 0..400 {
        let (held, fresh) = lp.step(Order::Jacobi, k as f64 * H, H);
        if k >= 1 {
            worst = worst.max(max_diff(&held, &fresh));
        }
    }
    lp.terminate();
    eprintln!("Jacobi: largest |tau(held, predicted) - tau(measured)| {worst:e} N m");
    assert!(worst < 1e-6 && worst > 0.0, "{worst} N m");
    assert_eq!(lp.ctrl_log.failed_predictions(), Vec::<&String>::new());
}

/// The whole 15 s combined scenario in the runner's (Gauss-Seidel) order:
/// no prediction fails (the controller counts them at terminate). About
/// 10 s; run with `cargo test --test controller_prediction -- --ignored`.
#[test]
#[ignore]
fn combined_scenario_has_no_failed_prediction() {
    let mut lp = Loop::start();
    for k in 0..15_000 {
        lp.step(Order::GaussSeidel, k as f64 * H, H);
    }
    lp.terminate();
    let failed = lp.ctrl_log.failed_predictions();
    eprintln!(
        "15 s Gauss-Seidel: {} messages on failed predictions: {failed:?}",
        failed.len()
    );
    assert!(failed.is_empty());
}

/// The measured state of the combined scenario at t = 0.283 s (Gauss-Seidel
/// loop, in-process as above).
fn measured_at_0_283() -> Measured {
    let quat = |w: f64, i: f64, j: f64, k: f64| {
        UnitQuaternion::from_quaternion(Quaternion::new(w, i, j, k))
    };
    Measured {
        q: Vector6::new(
            0.7992916496933259,
            0.7980497275732427,
            0.8007656089489523,
            0.8059803987507088,
            0.7992727255691691,
            0.7967168588619767,
        ),
        qd: Vector6::new(
            -0.0057879199932342465,
            -0.012916178304796806,
            0.006385273747847503,
            0.03934948594147432,
            -0.005905423310129697,
            -0.01584720101412231,
        ),
        base: BaseState {
            r: Vector3::new(
                4.182945770930236e-6,
                7.1614034446060325e-6,
                5.015798198392075e-6,
            ),
            q: quat(
                0.9999999999732272,
                -3.616352135459474e-6,
                -4.944170647021492e-6,
                4.002871944115159e-6,
            ),
            v: Vector3::new(
                2.7079205387827686e-5,
                5.059784424623771e-5,
                3.51769768702648e-5,
            ),
            w: Vector3::new(
                -5.169725841322883e-5,
                -8.435170922955869e-5,
                5.8140620422312486e-5,
            ),
        },
        ee: Pose::new(
            Vector3::new(1.030432459415859, 0.7005033908939335, 0.8786975154157697),
            quat(
                0.3620107215801821,
                -0.6686439055517033,
                0.6495102500706291,
                -9.096680826411538e-6,
            ),
        ),
    }
}

/// The predictor itself: from the measured state at 0.283 s under the
/// holding torque `K theta` it moves by less than 1e-4 rad in 1 ms; under
/// the torque the drifting prediction had reached there (2.0e5 N m on
/// `phi1`, a diverged input) it fails with a message in words.
#[test]
fn predictor_from_the_state_at_0_283_s() {
    let params = Params::default();
    let k = Model::new(params.clone()).unwrap().stiffness;
    let mut p = Predictor::new(params, 1e-3, Coords::Paper).unwrap();
    let from = measured_at_0_283();
    let mut hold = Vector6::zeros();
    for i in 0..3 {
        hold[2 * i + 1] = k * from.q[2 * i + 1];
    }
    let next = p.predict(0.283, &from, &hold, 1e-3).unwrap();
    let dq = (next.q - from.q).amax();
    eprintln!("holding torque: |q(0.284) - q(0.283)| {dq:e} rad");
    assert!(dq > 1e-7 && dq < 1e-4, "{dq}");
    let diverged = Vector6::new(
        -199698.93439810866,
        -35154.46870509482,
        -54927.63728710667,
        -40607.56822551061,
        -48024.489404681175,
        27552.2612836444,
    );
    let e = p
        .predict(0.283, &from, &diverged, 1e-3)
        .unwrap_err()
        .to_string();
    eprintln!("diverged input: {e}");
    assert!(e.contains("at t = 0.283"), "{e}");
    assert!(!e.contains("SingularMass"), "Debug text in {e}");
}

/// A Jacobi loop whose controller is saved after the early read of `tau`
/// (the predicted state's torque, held from there) and restored into a new
/// instance runs on bit for bit.
#[test]
fn jacobi_loop_continues_from_a_state_saved_after_the_early_read() {
    let run = |restore_at: Option<usize>| {
        let mut lp = Loop::start();
        let q6 = vr(lp.plant.as_ref(), "q[6]");
        let mut q = Vec::new();
        for k in 0..300 {
            let t = k as f64 * H;
            let early = Loop::read_tau(lp.ctrl.as_mut(), &lp.tau);
            if restore_at == Some(k) {
                let mut buf = Vec::new();
                lp.ctrl.serialize(&mut buf);
                let mut fresh = controller::instantiate();
                fresh.deserialize(&buf).unwrap();
                lp.ctrl = fresh;
            }
            lp.set_measured();
            for (i, &(_, p)) in lp.tau.iter().enumerate() {
                lp.plant.set_real(p, early[i]).unwrap();
            }
            lp.plant.do_step(t, H, &mut lp.plant_log).unwrap();
            lp.ctrl.do_step(t, H, &mut lp.ctrl_log).unwrap();
            q.push(lp.plant.get_real(q6).to_bits());
        }
        q
    };
    let plain = run(None);
    let restored = run(Some(150));
    let differs = plain.iter().zip(&restored).position(|(a, b)| a != b);
    assert_eq!(differs, None, "q[6] differs from step {differs:?} on");
    assert_ne!(plain[149], plain[299]);
}
