"""examples/sweep_dask.py: the closed-loop sweep on a local Dask cluster
(2 worker processes, FMUs shipped as bytes) through its command line; one row
per task, every status ok, finite metrics, the PNG written, and a task re-run
in this process without Dask gives bit-identical metrics. Also: a failing
task returns its error instead of raising, and the task list is
deterministic in the arguments."""

import math
import re
import struct
import subprocess
import sys

import pytest

from project import FMU_DIR, ROOT, run_fmu_build

import sweep_dask

SWEEP = ["--t-end", "0.5", "--seeds", "1,2", "--tc", "0.1,0.2", "--workers", "2"]


@pytest.fixture(scope="module")
def fmus():
    if not all((FMU_DIR / f"{i}.fmu").is_file() for i in (sweep_dask.PLANT_ID, sweep_dask.CTRL_ID)):
        run_fmu_build("build")
    return FMU_DIR


@pytest.fixture(scope="module")
def sweep(fmus, tmp_path_factory):
    """Runs the CLI once on a LocalCluster; (arguments, rows, stdout, out dir)."""
    out = tmp_path_factory.mktemp("sweep")
    args = SWEEP + ["--fmus", str(fmus), "--out", str(out), "--no-progress"]
    res = subprocess.run([sys.executable, str(ROOT / "examples" / "sweep_dask.py"), *args],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, f"sweep failed:\n{res.stdout}\n{res.stderr}"
    return args, sweep_dask.read_csv(out / "sweep.csv"), res.stdout, out


def bits(x):
    return struct.pack("<d", x)


def test_one_row_per_task_all_ok_finite(sweep):
    args, rows, stdout, out = sweep
    a = sweep_dask.parse_args(args)
    tasks = sweep_dask.make_tasks(a)
    assert len(tasks) == 4
    assert [r["task"] for r in rows] == [t["id"] for t in tasks]
    for r, t in zip(rows, tasks):
        assert r["status"] == "ok", r["status"]
        assert (r["seed"], r["ctrl.Tc"]) == (t["seed"], t["ctrl.Tc"])
        assert r["steps"] == 500
        for m in sweep_dask.METRICS:  # 2 Tc < t_end here, so every metric is defined
            assert math.isfinite(r[m]), (m, r)
        assert r["wall_s"] > 0
        # the loop tracks: errors are small, torques are the stiffness-holding ones (~7.4e3 N m)
        assert r["pos_err_final"] < 1e-3 and r["att_err_final_deg"] < 0.1
        assert 5e3 < r["peak_tau"] < 2e4
    assert "4 ok, 0 failed" in stdout
    # the sizing figure: runs of the 15 s scenario per core-minute, 60 s x RTF / 15 s
    rtf = float(re.search(r"\(([0-9.]+)x real time per task\)", stdout).group(1))
    per_min = float(re.search(r"([0-9.]+) runs of the combined 15 s scenario per core-minute", stdout).group(1))
    # (both printed to 2 decimals)
    assert per_min == pytest.approx(4.0 * rtf, abs=0.03), stdout
    png = out / "sweep.png"
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_task_rerun_in_process_is_bit_identical(sweep, fmus):
    """Dask adds nothing: the same task run here, FMUs given as paths, gives
    the same metrics bit for bit as the worker (which got the FMUs as bytes)."""
    args, rows, _, _ = sweep
    tasks = sweep_dask.make_tasks(sweep_dask.parse_args(args))
    plant, ctrl = fmus / f"{sweep_dask.PLANT_ID}.fmu", fmus / f"{sweep_dask.CTRL_ID}.fmu"
    for i in (0, 3):
        r = sweep_dask.run_task(tasks[i], str(plant), str(ctrl))
        assert r["status"] == "ok"
        for m in sweep_dask.METRICS:
            assert bits(r[m]) == bits(rows[i][m]), (i, m, r[m], rows[i][m])


def test_failing_task_returns_its_error(fmus):
    a = sweep_dask.parse_args(["--t-end", "0.01", "--ctrl-m", "0.7", "--seeds", "1"])
    (task,) = sweep_dask.make_tasks(a)
    plant, ctrl = fmus / f"{sweep_dask.PLANT_ID}.fmu", fmus / f"{sweep_dask.CTRL_ID}.fmu"
    r = sweep_dask.run_task(task, plant.read_bytes(), ctrl.read_bytes())
    assert r["status"].startswith("error:"), r["status"]
    # the controller's own message, through the instance's plain logger
    assert "controller: fmi2SetReal: parameter ctrl.m = 0.7 must be in (0, 0.5)" in r["status"], r["status"]
    assert all(math.isnan(r[m]) for m in sweep_dask.METRICS)
    # a missing FMU is an error row too, not an exception
    r = sweep_dask.run_task(task, str(fmus / "missing.fmu"), str(ctrl))
    assert r["status"].startswith("error:") and "missing.fmu" in r["status"]


def test_task_list_is_deterministic():
    g = sweep_dask.parse_args(["--seeds", "1,2,3", "--tp", "3,5", "--q0-offsets", "0,0.03"])
    tasks = sweep_dask.make_tasks(g)
    assert len(tasks) == 12
    assert tasks[2]["plant"]["q_start[1]"] == 0.8 + 0.03 and tasks[1]["ctrl"]["plan.Tp"] == 5
    assert tasks[0]["plant"]["solver"] == 1 and tasks[0]["ctrl"]["ctrl.zoh_comp"] == 0.0
    assert tasks[0]["plant"]["dist.amp"] == 20.0
    argv = ["--mode", "random", "--n-tasks", "5", "--tc", "1.5,3.5", "--q0-offsets=-0.05,0.05"]
    r1 = sweep_dask.make_tasks(sweep_dask.parse_args(argv))
    r2 = sweep_dask.make_tasks(sweep_dask.parse_args(argv))
    assert r1 == r2 and len(r1) == 5
    assert len({t["ctrl.Tc"] for t in r1}) == 5 and all(1.5 <= t["ctrl.Tc"] <= 3.5 for t in r1)
    assert len({t["seed"] for t in r1}) == 5
    r3 = sweep_dask.make_tasks(sweep_dask.parse_args(argv + ["--rng-seed", "7"]))
    assert r3 != r1


def test_swept_names_are_refused_as_overrides():
    for argv in (["--ctrl", "ctrl.Tc=1"], ["--plant", "dist.seed=3"], ["--plant", "q_start[2]=0.7"]):
        with pytest.raises(SystemExit):
            sweep_dask.parse_args(argv)
    a = sweep_dask.parse_args(["--ctrl", "plan.feedback=0", "--plant", "h_max=5e-4"])
    (t, *_) = sweep_dask.make_tasks(a)
    assert t["ctrl"]["plan.feedback"] == 0.0 and t["plant"]["h_max"] == 5e-4
