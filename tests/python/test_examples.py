"""The fmpy example scripts (examples/): each runs on a shortened horizon into
a temporary folder and writes non-trivial PNGs; examples/RESULTS.md is
regenerated on the full horizon (about 30-40 s on one core) and must equal the
checked-in file byte for byte."""

import re
import subprocess
import sys
import time

import pytest

from project import FMU_DIR, ROOT, run_fmu_build

EXAMPLES = ROOT / "examples"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

SCRIPTS = {
    "section7_planning.py": [
        "fig08_09_planning_errors_no_initial_error.png",
        "fig13_14_planning_errors_initial_error.png",
        "fig10_15_planned_joint_rates.png",
        "fig11_planned_joint_angles.png",
        "fig12_end_effector_path_3d.png",
    ],
    "section7_tracking.py": [
        "fig16_sliding_variable.png",
        "fig17_control_u1.png",
        "fig18_joint_angle_error.png",
        "fig19_joint_rate_error.png",
        "fig18b_shape_error.png",
        "fig19b_shape_rate_error.png",
    ],
    "bending_coords.py": ["bending_coords_crossing.png"],
    "section7_combined.py": [
        "fig20_21_combined_end_effector_errors.png",
        "combined_joint_tracking.png",
    ],
}


@pytest.fixture(scope="module", autouse=True)
def fmus():
    for i in ("ContinuumSpaceRobot", "ExplicitTimeController"):
        if not (FMU_DIR / f"{i}.fmu").is_file():
            run_fmu_build("build")


def run(script, *args):
    cmd = [sys.executable, str(EXAMPLES / script), *map(str, args)]
    t0 = time.perf_counter()
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    assert res.returncode == 0, f"{' '.join(cmd)} failed:\n{res.stdout}\n{res.stderr}"
    return res.stdout, wall


@pytest.mark.parametrize("script", sorted(SCRIPTS))
def test_script_writes_pngs(script, tmp_path):
    out, wall = run(script, "--t-end", 1, "--out", tmp_path)
    print(f"\n{script} --t-end 1: {wall:.1f} s")
    for name in SCRIPTS[script]:
        p = tmp_path / name
        assert p.is_file(), f"{script} did not write {name}:\n{out}"
        data = p.read_bytes()
        assert data[:8] == PNG_MAGIC, name
        assert len(data) > 20_000, f"{name} is only {len(data)} bytes"
    written = sorted(p.name for p in tmp_path.glob("*.png"))
    assert written == sorted(SCRIPTS[script])
    # the checked-in figures are the full-horizon ones
    for name in SCRIPTS[script]:
        assert (EXAMPLES / "figures" / name).is_file(), f"examples/figures/{name} is not checked in"


def test_closed_loop_cli(tmp_path):
    csv = tmp_path / "loop.csv"
    out, _ = run("closed_loop_fmpy.py", "--t-end", 0.2, "--plant", "solver=1", "--ctrl", "ctrl.zoh_comp=false",
                 "--csv", csv)
    assert "real-time factor" in out and "final end-effector position error" in out
    lines = csv.read_text().splitlines()
    assert lines[0].startswith("time,q[1],") and lines[0].endswith(",err.pos,err.att")
    assert len(lines) == 1 + 201


def test_rtf_benchmark_runs():
    out, _ = run("bench_rtf.py", "--t-end", 0.2, "--repeat", 1)
    for what in ("Rust runner (fmi crate importer", "fmpy FMU2Slave loop", "ratio Rust / fmpy, paper's scheme:"):
        assert what in out, out
    # every setting in both tables, the paper's scheme as the unit of the ratios
    rows = re.findall(r"^  (.+?)\s+median\s+([0-9.]+)x \(.*\), ratio ([0-9.]+)", out, re.M)
    labels = [r[0] for r in rows]
    assert labels == ["paper's scheme", "defaults (Gauss-Seidel, auto)", "defaults, ctrl.delay = off",
                      "defaults, Jacobi", "paper's scheme", "defaults (Gauss-Seidel, auto)"], out
    for label, median, ratio in rows:
        assert float(median) > 0, out
    assert rows[0][2] == "1.00" and rows[4][2] == "1.00", out


def test_results_table_is_current(tmp_path):
    new = tmp_path / "RESULTS.md"
    _, wall = run("results_table.py", "--out", new)
    print(f"\nresults_table.py (full 15 s horizon): {wall:.1f} s")
    old = (EXAMPLES / "RESULTS.md").read_bytes()
    assert new.read_bytes() == old, (
        "examples/RESULTS.md is out of date: run `python examples/results_table.py` and commit it"
    )
