"""Planning and tracking in bending coordinates through the two FMUs (fmpy):
plan.coords, ctrl.coords and tau.coords against the paper's coordinates on the
combined scenario (examples/RESULTS.md section 4 has the full-horizon table)."""

import numpy as np
import pytest

from project import FMU_DIR, run_fmu_build

from common import cols, coords_metrics, coords_run

BENDING = ("bending", "bending", "bending")
PAPER = ("paper", "paper", "paper")


@pytest.fixture(scope="module", autouse=True)
def fmus():
    for i in ("ContinuumSpaceRobot", "ExplicitTimeController"):
        if not (FMU_DIR / f"{i}.fmu").is_file():
            run_fmu_build("build")


def test_no_damping_at_the_straight_crossing_in_bending_coordinates():
    # Table 2 start to past the crossing of segment 3 (near 7.37 s)
    bend = coords_metrics(coords_run(*BENDING, t_end=9.0).as_dict())
    paper = coords_metrics(coords_run(*PAPER, t_end=9.0).as_dict())
    assert bend["damped_cross_s"] == 0.0, bend["windows"]
    assert paper["damped_cross_s"] > 1.0 and paper["sigma_cross"] < 1e-5, paper["windows"]
    # the damping that is left is the Table 2 start's, in both coordinates
    assert bend["windows"] and bend["windows"][0][0] == 0.0 and bend["windows"][-1][1] < 3.0
    assert bend["peak_fb_cross"] < 1e-3 < paper["peak_fb_cross"]


def test_straight_segment_start_keeps_the_pose_error_below_1e_6_with_the_bending_input():
    # segment 3 straight at the start (theta3 = 0): in bending coordinates no
    # damping, and with tau.coords = bending the force across the bending
    # plane reaches the plant, so the pose error stays below 1e-6 m; with
    # tau.coords = paper the plant's theta_reg mapping drops it while theta3
    # is small and the error leaves 1e-6 m
    start = "Table 2, theta3 = 0"
    r = coords_run(*BENDING, start=start, t_end=1.0)
    d = r.as_dict()
    assert float(np.max(d["err.pos"])) < 1e-6
    assert np.all(np.asarray(d["plan.sigma_min"]) >= np.asarray(d["plan.eps"]))
    assert np.all(np.isfinite(cols(d, "xdd_d", 6)))
    lost = coords_run("bending", "bending", "paper", start=start, t_end=1.0).as_dict()
    assert float(np.max(lost["err.pos"])) > 2e-6
    paper = coords_run(*PAPER, start=start, t_end=1.0).as_dict()
    # the paper's coordinates are singular there: damped from the start
    assert float(np.min(paper["plan.sigma_min"])) < 1e-12
