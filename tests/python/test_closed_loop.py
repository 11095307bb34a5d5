"""The closed loop (plant + controller, paper Figure 7) through fmpy
(``examples/closed_loop_fmpy.py``) against the Rust runner
(``fmu-build loop``, ``fmu-build/src/cosim.rs``), and the paper's Section 7.3
figures in the paper's scheme (plant ``solver = 1``: explicit Euler with
``h_max`` = the 1 ms communication step; ``ctrl.zoh_comp = false``).

Figures measured on the 15 s run (printed with ``pytest -s``):
- fmpy and Rust agree bit for bit (max |difference| 0 over all 73 columns);
- joint tracking error ||q - q_d|| (phi wrapped): 6.7e-10 rad at 15 s, but
  not below 1e-5 rad throughout: segment 3 passes through straight near
  7.37 s (theta3 ~ 1e-5 rad), where phi3 is ill-defined and spins at
  ~96 rad/s; the phi-wrapped error peaks at 1.1e-2 rad there (phi3 alone).
  Outside [6.5, 8.5] s it stays below 1e-5 rad (max ~7e-6), and the
  representation-free shape error (bending coordinates theta (cos phi,
  sin phi)) stays below 1e-5 rad throughout (max 6.0e-6 at 8.1 s).
  The issue's 1e-9 rad is not reached while the arm moves: the plant
  integrates bending coordinates, so its Euler step is not Euler in q and the
  paper's exact per-step cancellation leaves ~3e-7 rad during the move
  (2-5 s); it decays once the task is over;
- final end-effector error 5.9e-10 m, 3.3e-8 deg (paper: < 1e-6 m,
  < 1e-3 deg); the planner's own residual (feedback 0, its own model) is
  7.4e-14 m, 4.8e-12 deg, the numerical floor, so "within 1 % of the
  planner's residual" is not a meaningful test; both are asserted below
  the paper's bounds instead;
- with the paper's disturbance D = 20 (sin t + r) (seed 1), k = 45,
  phi = 0.05: after the task (10-15 s) position error <= 3.5e-3 m, attitude
  error <= 0.34 deg, shape error <= 0.044 rad (the boundary layer: the
  errors do not go to zero); asserted with a 3x margin.
"""

import math
import os

import numpy as np
import pytest

from project import FMU_DIR, ROOT, run_fmu_build

from closed_loop_fmpy import measured_at, run_loop, run_planner
from common import COLUMNS, metrics

T_END = 15.0
PAPER_PLANT = {"solver": 1}
PAPER_CTRL = {"ctrl.zoh_comp": 0}
DIST = {"dist.amp": 20, "dist.seed": 1}


@pytest.fixture(scope="module", autouse=True)
def fmus():
    for i in ("ContinuumSpaceRobot", "ExplicitTimeController"):
        if not (FMU_DIR / f"{i}.fmu").is_file():
            run_fmu_build("build")
    return FMU_DIR


def rust_loop(tmp_path, t_end, plant=(), ctrl=()):
    """The Rust runner's CSV as (header, array)."""
    csv = tmp_path / "rust.csv"
    args = ["loop", "--t-end", t_end]
    for kv in plant:
        args += ["--plant", kv]
    for kv in ctrl:
        args += ["--ctrl", kv]
    run_fmu_build(*args, "--csv", csv)
    with open(csv) as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)


@pytest.fixture(scope="module")
def combined():
    """The combined scenario (Section 7.3) in the paper's scheme, 15 s, every point."""
    r = run_loop(T_END, plant_params=PAPER_PLANT, ctrl_params=PAPER_CTRL)
    print(
        f"\nfmpy closed loop, {T_END:g} s Euler scenario: wall {r.wall:.2f} s, "
        f"real-time factor {r.rtf:.1f}x (target >= 10x; printed, not asserted)"
    )
    return r


def compare(name, header, rust, py):
    assert header == COLUMNS == py.names[: len(COLUMNS)]
    assert rust.shape == py.data.shape, (rust.shape, py.data.shape)
    diff = np.abs(rust - py.data)
    worst = np.unravel_index(np.argmax(diff), diff.shape)
    print(
        f"\n{name}: fmpy vs Rust runner over {rust.shape[0]} points x {rust.shape[1]} columns: "
        f"max |difference| {diff.max():.3e} (column {header[worst[1]]}), "
        f"{int((rust != py.data).sum())} values differ"
    )
    assert np.isfinite(py.data).all()
    assert diff.max() <= 1e-9


def test_fmpy_equals_rust_runner_paper_scheme(tmp_path, combined):
    header, rust = rust_loop(tmp_path, T_END, plant=["solver=1"], ctrl=["ctrl.zoh_comp=false"])
    compare("paper scheme, 15 s", header, rust, combined)


def test_fmpy_equals_rust_runner_other_settings(tmp_path):
    """Defaults (RK4 plant, zoh_comp on), disturbance, an Integer and a
    Boolean parameter, a non-default start."""
    plant = ["dist.amp=20", "dist.seed=3", "q_start[6]=0.9", "zero_momentum=true"]
    ctrl = ["ctrl.method=2", "plan.method=3", "ctrl.zoh_comp=true"]
    header, rust = rust_loop(tmp_path, 0.5, plant, ctrl)
    kv = lambda items: {k: (1.0 if v == "true" else float(v)) for k, v in (i.split("=") for i in items)}  # noqa: E731
    py = run_loop(0.5, plant_params=kv(plant), ctrl_params=kv(ctrl))
    compare("RK4, disturbance, PT tracker, proportional planner, 0.5 s", header, rust, py)


def test_combined_paper_settings_joint_tracking(combined):
    d = combined.as_dict()
    t = d["time"]
    m = metrics(d)
    je, se = m["joint_err"], m["shape_err"]
    crossing = (t >= 6.5) & (t <= 8.5)
    k = int(np.argmax(je))
    print(
        f"\njoint tracking error ||q - q_d|| (phi wrapped): at 15 s {je[-1]:.3e} rad; max {je.max():.3e} rad "
        f"at {t[k]:.3f} s (min theta there {np.min(combined.data[k, 2:8:2]):.2e} rad); "
        f"max outside [6.5, 8.5] s {je[~crossing].max():.3e} rad; at 2 s {je[2000]:.3e}, at 5 s {je[5000]:.3e}; "
        f"shape error max {se.max():.3e} rad at {t[np.argmax(se)]:.3f} s"
    )
    assert je[-1] < 1e-6
    assert je[~crossing].max() < 1e-5
    assert se.max() < 1e-5


def test_combined_paper_settings_end_effector(combined):
    pos, att = combined["err.pos"][-1], math.degrees(combined["err.att"][-1])
    own = run_planner(T_END, ctrl_params={"plan.feedback": 0})
    own_pos, own_att = own["err.pos"][-1], math.degrees(own["err.att"][-1])
    m = metrics(combined.as_dict())
    print(
        f"\ncombined scenario at 15 s: position error {pos:.3e} m, attitude error {att:.3e} deg "
        f"(from ee/ee_d quaternions: {m['att_err_deg'][-1]:.3e} deg); the planner's own residual "
        f"(feedback 0, own model, inputs at start values): {own_pos:.3e} m, {own_att:.3e} deg "
        f"(numerical floor: 'within 1 %' of it is not meaningful)"
    )
    assert abs(pos - m["pos_err"][-1]) < 1e-15
    assert pos < 1e-6 and att < 1e-3
    assert own_pos < 1e-9 and own_att < 1e-6


def test_combined_with_disturbance_bound():
    r = run_loop(T_END, plant_params={**PAPER_PLANT, **DIST}, ctrl_params=PAPER_CTRL)
    d = r.as_dict()
    t = d["time"]
    m = metrics(d)
    after = t >= 10.0
    pos, att = d["err.pos"][after].max(), math.degrees(d["err.att"][after].max())
    shape = m["shape_err"][after].max()
    print(
        f"\ncombined scenario with D = 20 (sin t + r), seed 1, k = 45, phi = 0.05: over [10, 15] s "
        f"position error <= {pos:.3e} m, attitude error <= {att:.3e} deg, shape error <= {shape:.3e} rad; "
        f"at 15 s {d['err.pos'][-1]:.3e} m, {math.degrees(d['err.att'][-1]):.3e} deg"
    )
    # measured 3.5e-3 m, 0.34 deg, 0.044 rad: bounds with a 3x margin
    assert pos < 1.05e-2
    assert att < 1.0
    assert shape < 0.13
    assert np.isfinite(r.data).all()


def test_planner_initial_error_start_pose():
    """The plant FMU as a kinematic evaluator: at q_start = 0.83 it gives the
    paper's 'actual initial position' r_e0 = [1.01 0.72 0.83] m and
    q_e0 = [0.32 0.70 0.64 0.00] (up to the sign convention of q_e0's x)."""
    m = measured_at(0.83)
    r = [m[f"ee.r[{i}]"] for i in (1, 2, 3)]
    q = [m[f"ee.quat[{i}]"] for i in (1, 2, 3, 4)]
    print(f"\nFK at q = 0.83: ee.r {np.round(r, 4)}, ee.quat {np.round(q, 4)}")
    assert np.allclose(r, [1.01, 0.72, 0.83], atol=0.006)
    assert np.allclose(np.abs(q), [0.32, 0.70, 0.64, 0.0], atol=0.006)
