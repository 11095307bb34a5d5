#!/usr/bin/env python3
"""Section 7.1 of the paper (Figs. 8-15) from the ExplicitTimeController FMU
alone: its planner integrates its own kinematic model (plan.feedback = 0),
from the expected start q = 0.8 (no initial error) or from q = 0.83 (the
paper's initial error: the controller's inputs are set to the plant FMU's
outputs at q_start = 0.83 before exitInitializationMode).

Methods (plan.method): a explicit-time (1), b finite-time (2), c proportional
(3), d DLS only (4); the joint speeds compare explicit-time with the
predefined-time planner (5), as the paper's text says (its Fig. 10 caption
says finite-time).

    python examples/section7_planning.py [--t-end 15] [--out examples/figures]
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import JOINTS, PLAN_METHODS, cols, figure_args, planning_run  # noqa: E402

LETTERS = {1: "a", 2: "b", 3: "c", 4: "d", 5: "PT"}
COLORS = {1: "tab:red", 2: "tab:blue", 3: "tab:green", 4: "tab:gray", 5: "tab:purple"}


def positive(x):
    """Exact zeros (e.g. at t = 0 without initial error) are not drawn on log axes."""
    x = np.asarray(x, dtype=float)
    return np.where(x > 0, x, np.nan)


def label(m):
    return f"{LETTERS[m]}: {PLAN_METHODS[m]} (plan.method {m})"


def run_all(t_end):
    """{(q0, method): LoopResult} for q0 in (0.8, 0.83), methods 1-5."""
    return {(q0, m): planning_run(m, q0, t_end) for q0 in (0.8, 0.83) for m in (1, 2, 3, 4, 5)}


def error_figure(runs, q0, path, figs):
    fig, axes = plt.subplots(2, 1, figsize=(9, 7.5), sharex=True)
    for m in (1, 2, 3, 4):
        r = runs[(q0, m)]
        t = r["time"]
        axes[0].semilogy(t, positive(r["err.pos"]), color=COLORS[m], label=label(m))
        axes[1].semilogy(t, positive(np.degrees(r["err.att"])), color=COLORS[m], label=label(m))
    what = "no initial error (q(0) = 0.8)" if q0 == 0.8 else "initial error (q(0) = 0.83, planned from 0.8)"
    axes[0].set_title(f"Fig. {figs[0]}: end-effector position error in planning, {what}")
    axes[1].set_title(f"Fig. {figs[1]}: end-effector attitude error in planning, {what}")
    axes[0].set_ylabel("||p - p_d|| (m)")
    axes[1].set_ylabel("attitude error angle (deg)")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        ax.axvline(10.0, color="k", lw=0.6, ls=":")
        ax.grid(True, which="major", alpha=0.4)
        ax.legend(fontsize=8, loc="lower left")
    axes[0].axhline(1e-6, color="k", lw=0.8, ls="--")
    axes[1].axhline(1e-3, color="k", lw=0.8, ls="--")
    fig.text(
        0.01,
        0.005,
        "planner's own model (plan.feedback = 0), 1 ms steps; dashed: the paper's 1e-6 m / 1e-3 deg; "
        "dotted: end of the 10 s task; exact zeros not drawn",
        fontsize=7,
    )
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def speed_figure(runs, path):
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True)
    for row, q0 in enumerate((0.8, 0.83)):
        peaks = {}
        for col, m in enumerate((1, 5)):
            r = runs[(q0, m)]
            t = r["time"]
            qd = cols(r.as_dict(), "qd_d", 6)
            peaks[m] = np.abs(qd).max()
            ax = axes[row, col]
            for i in range(6):
                ax.plot(t, qd[:, i], label=JOINTS[i], lw=1.0)
            ax.set_title(
                f"({'a' if m == 1 else 'b'}) {PLAN_METHODS[m]}, q(0) = {q0}: peak |qd_d| {peaks[m]:.3f} rad/s",
                fontsize=10,
            )
            ax.set_ylabel("planned joint rate (rad/s)")
            ax.grid(True, alpha=0.4)
        lim = max(peaks.values()) * 1.1
        for col in (0, 1):
            axes[row, col].set_ylim(-lim, lim)
            axes[row, col].axhline(peaks[1], color="tab:red", ls="--", lw=0.8)
            axes[row, col].axhline(-peaks[1], color="tab:red", ls="--", lw=0.8)
    axes[0, 0].legend(fontsize=8, ncol=3)
    for ax in axes[1]:
        ax.set_xlabel("time (s)")
    fig.suptitle(
        "Figs. 10 and 15: planned joint rates, explicit-time vs predefined-time "
        "(red dashed: explicit-time peak)",
        fontsize=11,
    )
    fig.text(0.01, 0.005, "planner's own model (plan.feedback = 0); theta3's rate changes sign where segment 3 "
             "passes through straight (7.37 s)", fontsize=7)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def angle_figure(runs, path):
    r = runs[(0.8, 1)]
    t = r["time"]
    q = cols(r.as_dict(), "q_d", 6)
    fig, ax = plt.subplots(figsize=(9, 5))
    for i in range(6):
        ax.plot(t, q[:, i], label=JOINTS[i])
    ax.set_title("Fig. 11: joint angles planned by the explicit-time planner (q(0) = 0.8)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("q_d (rad)")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8, ncol=3)
    fig.text(0.01, 0.005, "phi3 turns by pi where segment 3 passes through straight (theta3 = 0) near 7.37 s: "
             "the path is continuous in bending coordinates", fontsize=7)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def path_figure(runs, path):
    fig = plt.figure(figsize=(12, 5.8))
    ref = runs[(0.83, 1)]
    des = cols(ref.as_dict(), "ee_d.r", 3)
    t = ref["time"]
    zoom = t <= min(3.0, t[-1])
    for k, (sel, title) in enumerate(
        [(slice(None), "whole task"), (zoom, f"first {t[zoom][-1]:.0f} s (convergence of the initial error)")]
    ):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        ax.plot(*des[sel].T, color="k", lw=2.0, ls="--", label="desired ee_d.r")
        for m in (1, 2, 3, 4):
            d = runs[(0.83, m)].as_dict()
            model = cols(d, "ee_d.r", 3) + cols(d, "e_pose", 3)
            ax.plot(*model[sel].T, color=COLORS[m], lw=1.0, label=f"{LETTERS[m]}: {PLAN_METHODS[m]}")
        ax.scatter(*des[0], color="k", s=18, label="desired start (FK at q = 0.8)")
        ax.scatter(*model[0], color="tab:orange", marker="^", s=30, label="actual start (FK at q = 0.83)")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
        ax.set_title(title, fontsize=10)
        if k == 0:
            ax.legend(fontsize=8, loc="upper left")
    fig.suptitle(
        "Fig. 12: end-effector path, q(0) = 0.83: desired (ee_d.r) and the planner model's "
        "(ee_d.r + e_pose[1..3], plan.feedback = 0)",
        fontsize=11,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    a = figure_args(__doc__, argv)
    runs = run_all(a.t_end)
    for (q0, m), r in sorted(runs.items()):
        qd = cols(r.as_dict(), "qd_d", 6)
        print(
            f"q(0) = {q0}, {PLAN_METHODS[m]:16}: final position error {r['err.pos'][-1]:.3e} m, "
            f"attitude error {np.degrees(r['err.att'][-1]):.3e} deg, peak |qd_d| {np.abs(qd).max():.4f} rad/s"
        )
    files = {
        "fig08_09_planning_errors_no_initial_error.png": lambda p: error_figure(runs, 0.8, p, (8, 9)),
        "fig13_14_planning_errors_initial_error.png": lambda p: error_figure(runs, 0.83, p, (13, 14)),
        "fig10_15_planned_joint_rates.png": lambda p: speed_figure(runs, p),
        "fig11_planned_joint_angles.png": lambda p: angle_figure(runs, p),
        "fig12_end_effector_path_3d.png": lambda p: path_figure(runs, p),
    }
    for name, make in files.items():
        make(a.out / name)
        print(f"wrote {a.out / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
