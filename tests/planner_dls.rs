//! The DLS of eqs. 61-62 through the symmetric eigendecomposition of
//! `J^T J` (`dls_solve_eigen`, the planner's path where some singular value
//! is below `plan.eps`) against the SVD (`dls_solve`, the reference): on
//! random 6x6 Jacobians of the planner's scale, near-singular ones included,
//! and on the planner's own Jacobians along the combined scenario.
//! Run with `--nocapture` to see the figures.
//!
//! The bound checked. With `u = 2^-52`, `d_min = min_i (sigma_i^2 +
//! lambda_i^2)` and `x = DLS(J) y`: forming `J^T J` and `J^T y` and the
//! backward-stable eigensolver perturb `J^T J` by about `n u ||J||^2` and
//! `J^T y` by `n u ||J|| ||y||`; the map `s^2 -> 1/(s^2 + lambda(s)^2)` has
//! relative slope at most `(1 + max |d lambda^2 / d s^2|) / d_min`, and
//! `max |d lambda^2 / d s^2| = pi^2 lambda_max^2 / (2 eps^2)` (4.9 at the
//! defaults). So `||x_eig - x_svd|| <= K u (||J||^2 / d_min) (||x|| +
//! ||y|| / ||J||)` with `K` a small multiple of `n (1 + 4.9)`; `K = 100`
//! (measured ratio printed, below 10). The second term is the null
//! direction's share: `y` along a `u_i` with `sigma_i = 0` has `x = 0`
//! exactly, the eigen path `O(u ||J|| ||y|| / lambda_max^2)`. At the
//! defaults and `||J|| ~ 1` this is a relative error of about
//! `100 u / 4.8e-5 ~ 5e-10` at most, about 1e-12 measured.
//!
//! `sigma_min = ||J v_min||` (Rayleigh quotient of the computed
//! eigenvector): the error of a matrix-vector product, `n u ||J||`, plus the
//! eigenvector's share. Tilted towards each `v_j` by at most about `K_v u
//! ||J||^2 / g_j` (`g_j = sigma_j^2 - sigma_1^2`, `K_v = 10`) and at most
//! fully, it overestimates `sigma_1^2` by `E = sum_j min(g_j, (K_v u
//! ||J||^2)^2 / g_j)`: `|sigma - sigma_1| <= K u ||J|| + min(sqrt(E),
//! E / (2 sigma_1))`. That is about `u ||J||` unless some `sigma_j^2` lies
//! within about `u ||J||^2` of `sigma_1^2` (a near-degenerate pair, or both
//! below `sqrt(u) ||J||`, 1.5e-8 ||J||), at worst about `sqrt(u) ||J||`.
//! The planner's Jacobians along the scenario are within `u ||J||`.

mod common_control;

use common_control::*;
use nalgebra::Vector6;
use spacerobot::control::planner::{
    dls_damping, dls_gain, dls_solve, dls_solve_eigen, dls_solve_fast, Feedback, Planner,
    PlannerParams, Pose, TaskParams,
};
use spacerobot::control::tracker::{Previous, Tracker, TrackerParams};
use spacerobot::control::Coords;
use spacerobot::model::integrate::Solver;
use spacerobot::model::simulation::Disturbance;
use spacerobot::model::Matrix6;
use spacerobot::model::Params;

const U: f64 = f64::EPSILON;
/// `K` of the module doc's bound.
const K: f64 = 100.0;
/// `K_v` of the module doc's bound on the eigenvector's tilt.
const KV: f64 = 10.0;
const LM: f64 = 0.01;
const EPS: f64 = 0.01;

/// splitmix64: a reproducible uniform stream without a dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    /// log-uniform on `[a, b]`
    fn log(&mut self, a: f64, b: f64) -> f64 {
        (self.range(a.ln(), b.ln())).exp()
    }
    fn orthogonal(&mut self) -> Matrix6 {
        Matrix6::from_fn(|_, _| self.range(-1.0, 1.0)).qr().q()
    }
    fn vec(&mut self) -> Vector6<f64> {
        Vector6::from_fn(|_, _| self.range(-1.0, 1.0))
    }
}

/// The module doc's bound on `sigma_min`'s error, from the singular values.
fn sigma_bound(sv: &Vector6<f64>) -> f64 {
    let mut s = *sv;
    s.as_mut_slice().sort_by(f64::total_cmp);
    let (s1, norm) = (s[0], s[5]);
    let tilt = KV * U * norm * norm;
    let excess: f64 = s
        .iter()
        .skip(1)
        .map(|&sj| {
            let g = sj * sj - s1 * s1;
            g.min(tilt * tilt / g)
        })
        .sum();
    K * U * norm + excess.sqrt().min(excess / (2.0 * s1))
}

/// `DLS(J) y` and the smallest singular value from a known SVD `J = U
/// diag(sigma) V^T` (the construction's: exact for the rounded `J` to within
/// the module doc's bound, the DLS being Lipschitz in `J` with constant about
/// `1/d_min`).
fn dls_of_svd(u: &Matrix6, sigma: &Vector6<f64>, v: &Matrix6, y: &Vector6<f64>) -> Vector6<f64> {
    let c = Vector6::from_fn(|i, _| dls_gain(sigma[i], LM, EPS) * u.column(i).dot(y));
    v * c
}

/// What one comparison found: the error against the module doc's bound,
/// and `sigma_min`'s against `u ||J||`.
#[derive(Default)]
struct Worst {
    n: usize,
    eigen: usize,
    ratio: f64,
    rel: f64,
    sigma: f64,
    sigma_abs: f64,
    /// `dls_solve` against the reference (random Jacobians): cases beyond
    /// the bound, and the largest relative error.
    svd_over: usize,
    svd_rel: f64,
}

impl Worst {
    /// Compares the eigen and fast paths at `(j, y)` with the reference
    /// `x_ref` and singular values `sv` (those of `j`).
    fn check(
        &mut self,
        j: &Matrix6,
        y: &Vector6<f64>,
        x_ref: &Vector6<f64>,
        sv: &Vector6<f64>,
        what: &str,
    ) {
        self.n += 1;
        let norm = sv.max();
        let s_ref = sv.min();
        let d_min = sv
            .iter()
            .map(|&s| s * s + dls_damping(s, LM, EPS).powi(2))
            .fold(f64::INFINITY, f64::min);
        let bound = K * U * norm * norm / d_min * (x_ref.norm() + y.norm() / norm);
        let (x_fast, s_fast) = dls_solve_fast(j, y, LM, EPS);
        let dx = (x_fast - x_ref).norm();
        assert!(dx <= bound, "{what}: fast path {dx:.3e} > {bound:.3e}");
        if let Some(s) = s_fast {
            assert!(
                (s - s_ref).abs() <= sigma_bound(sv),
                "{what}: {s} vs {s_ref}"
            );
        }
        let Some((x, s)) = dls_solve_eigen(j, y, LM, EPS) else {
            panic!("{what}: the eigen path declined at the defaults");
        };
        self.eigen += 1;
        let dx = (x - x_ref).norm();
        assert!(dx <= bound, "{what}: {dx:.3e} > {bound:.3e}");
        let ds = (s - s_ref).abs();
        assert!(
            ds <= sigma_bound(sv),
            "{what}: sigma_min {s:e} vs {s_ref:e}"
        );
        self.ratio = self.ratio.max(dx / (bound / K));
        if x_ref.norm() > 0.0 {
            self.rel = self.rel.max(dx / x_ref.norm());
        }
        self.sigma = self.sigma.max(ds / (U * norm));
        self.sigma_abs = self.sigma_abs.max(ds);
        let dsvd = (dls_solve(j, y, LM, EPS).0 - x_ref).norm();
        if dsvd > bound {
            self.svd_over += 1;
        }
        if x_ref.norm() > 0.0 {
            self.svd_rel = self.svd_rel.max(dsvd / x_ref.norm());
        }
    }

    fn report(&self, name: &str) {
        let svd = if self.svd_rel > 0.0 {
            format!(
                "dls_solve (SVD) beyond the bound in {} cases, largest relative error {:.2e}",
                self.svd_over, self.svd_rel
            )
        } else {
            "the reference is dls_solve (SVD)".to_string()
        };
        eprintln!(
            "{name}: {} cases ({} through the eigen path): largest error {:.2} of u ||J||^2/d_min (||x|| + ||y||/||J||) (bound {K}), largest relative error {:.2e}, sigma_min within {:.1} u ||J|| ({:.1e}); {svd}",
            self.n, self.eigen, self.ratio, self.rel, self.sigma, self.sigma_abs
        );
    }
}

#[test]
fn eigen_dls_equals_svd_dls_on_random_jacobians() {
    let mut rng = Rng(0x5EED_D15C);
    let mut w = Worst::default();
    for k in 0..6000 {
        let (u, v) = (rng.orthogonal(), rng.orthogonal());
        // the planner's scale: ||J|| about 0.3-3 (the scenario's 1.0-1.1)
        let top = rng.range(0.3, 3.0);
        let smin = rng.log(1e-9, 0.1);
        let mut sigma = Vector6::from_fn(|_, _| rng.log(smin, top));
        sigma[0] = top;
        sigma[1] = smin;
        match k % 6 {
            // two near-singular directions, nearly equal
            1 => sigma[2] = smin * rng.range(1.0, 1.0 + 1e-6),
            // one exactly singular direction
            2 => sigma[2] = 0.0,
            // singular values around eps and the damping's sharpest bend
            3 => sigma[2] = EPS * rng.range(0.3, 1.2),
            _ => {}
        }
        let j = u * Matrix6::from_diagonal(&sigma) * v.transpose();
        let y = rng.vec() * rng.log(1e-3, 1.0);
        let what = format!("random {k}, sigma {sigma:?}");
        w.check(&j, &y, &dls_of_svd(&u, &sigma, &v, &y), &sigma, &what);
        // y along the smallest singular direction: the damped share only
        let y_min: Vector6<f64> = u.column(1) + u.column(0) * 1e-6;
        let x_ref = dls_of_svd(&u, &sigma, &v, &y_min);
        w.check(&j, &y_min, &x_ref, &sigma, &format!("{what} along u_min"));
    }
    w.report("random Jacobians");
    assert!(w.n >= 10_000 && w.ratio < K / 10.0);
    // an exactly zero column (a straight segment's phi in the paper's
    // coordinates): sigma_min exactly 0, as the SVD's
    let mut j =
        rng.orthogonal() * Matrix6::from_diagonal(&Vector6::new(1.2, 0.8, 0.5, 0.2, 0.05, 0.01));
    j.set_column(2, &Vector6::zeros());
    let y = rng.vec();
    let (x_svd, s_svd) = dls_solve(&j, &y, LM, EPS);
    let (x, s) = dls_solve_eigen(&j, &y, LM, EPS).unwrap();
    eprintln!(
        "zero column: sigma_min {s:.1e} (SVD {s_svd:.1e}), |x - x_svd| {:.1e}",
        (x - x_svd).norm()
    );
    assert!(s == 0.0 && s_svd == 0.0 && (x - x_svd).norm() < 1e-11 * x_svd.norm());
}

#[test]
fn eigen_dls_non_finite_and_undamped() {
    let y = Vector6::new(0.3, -0.2, 0.1, 0.05, -0.4, 0.25);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut j = Matrix6::identity() * 0.005;
        j[(2, 3)] = bad;
        let (x, s) = dls_solve_eigen(&j, &y, LM, EPS).unwrap();
        assert!(x.iter().all(|v| v.is_nan()) && s.is_nan());
        assert!(dls_solve_fast(&j, &y, LM, EPS).0.iter().all(|v| v.is_nan()));
        let mut yb = y;
        yb[4] = bad;
        let j = Matrix6::identity() * 0.005;
        assert!(dls_solve_eigen(&j, &yb, LM, EPS).unwrap().0[0].is_nan());
        assert!(dls_solve_fast(&j, &yb, LM, EPS).0[0].is_nan());
    }
    // no damping (eps = 0, or lambda_max = 0) at a singular J: no
    // sigma^2 + lambda^2 bounds the squared condition number's error:
    // declined, the fast path takes the SVD
    let j = Matrix6::from_diagonal(&Vector6::new(1.0, 0.5, 0.2, 0.1, 0.01, 0.0));
    assert!(dls_solve_eigen(&j, &y, LM, 0.0).is_none());
    assert!(dls_solve_eigen(&j, &y, 0.0, EPS).is_none());
    let (x, s) = dls_solve_fast(&j, &y, LM, 0.0);
    let (x_svd, s_svd) = dls_solve(&j, &y, LM, 0.0);
    assert_eq!((x, s), (x_svd, Some(s_svd)));
    // J = 0: DLS(0) y = 0, sigma_min = 0
    let (x, s) = dls_solve_eigen(&Matrix6::zeros(), &y, LM, EPS).unwrap();
    assert_eq!((x.amax(), s), (0.0, 0.0));
}

/// The combined scenario (Section 7.3; plant explicit Euler at 1 ms from
/// `q = 0.8`, measured pose feedback, the tracker in `coords`) driven by the
/// SVD planner; at every sample the planner's DLS system compared.
fn scenario(coords: Coords, t_end: f64) -> (Worst, f64, f64) {
    let pp = PlannerParams {
        coords,
        report_sigma_min: true,
        ..PlannerParams::default()
    };
    let tp = TrackerParams {
        coords,
        zoh_comp: false,
        ..TrackerParams::default()
    };
    let mut pl = Planner::new(pp, Params::default()).unwrap();
    assert_eq!(pl.params().feedback, Feedback::Measured);
    let mut tr = Tracker::new(tp.clone(), Params::default()).unwrap();
    let mut sim = plant(&Vector6::repeat(0.8), Solver::Euler, H, tp.theta_reg);
    let m0 = measure(&sim);
    pl.init(
        &Pose::new(m0.base.r, m0.base.q),
        &m0.q,
        &TaskParams::default(),
    )
    .unwrap();
    let mut prev = Previous::first(H);
    let mut w = Worst::default();
    let (mut nmin, mut nmax) = (f64::INFINITY, 0.0f64);
    let n = (t_end / H).round() as usize;
    for k in 0..=n {
        let t = k as f64 * H;
        let m = measure(&sim);
        let ee = ee_pose(&mut sim);
        let (j, rhs) = pl.dls_system(t, &ee).unwrap();
        let sv = j.singular_values();
        let norm = sv.max();
        (nmin, nmax) = (nmin.min(norm), nmax.max(norm));
        let po = pl.outputs_at(t, &ee).unwrap();
        let (x_svd, _) = dls_solve(&j, &rhs, LM, EPS);
        if coords == Coords::Bending {
            assert_eq!(x_svd, po.xd_d, "t = {t}");
        }
        if dls_solve_fast(&j, &rhs, LM, EPS).1.is_some() {
            w.check(&j, &rhs, &x_svd, &sv, &format!("{coords:?} t = {t}"));
        }
        let o = match coords {
            Coords::Paper => tr.evaluate(&m.q, &m.qd, &m.base, &po.q_d, &po.qd_d, &po.qdd_d, &prev),
            Coords::Bending => {
                tr.evaluate_x(&m.q, &m.qd, &m.base, &po.x_d, &po.xd_d, &po.xdd_d, &prev)
            }
        }
        .unwrap();
        prev = Previous::after(m.q, H);
        if k < n {
            sim.step(t, H, &o.u, &Vector6::zeros(), &Disturbance::NONE)
                .unwrap();
            pl.advance(t, H, &ee).unwrap();
        }
    }
    (w, nmin, nmax)
}

#[test]
fn eigen_dls_equals_svd_dls_along_the_combined_scenario() {
    for (coords, damped) in [(Coords::Paper, 8000), (Coords::Bending, 2000)] {
        let (w, nmin, nmax) = scenario(coords, 15.0);
        w.report(&format!("combined scenario, {coords:?} coordinates"));
        eprintln!("  ||J|| from {nmin:.3} to {nmax:.3}");
        assert!(w.eigen > damped, "{coords:?}: {} damped samples", w.eigen);
    }
}
