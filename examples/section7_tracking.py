#!/usr/bin/env python3
"""Section 7.2 of the paper (Figs. 16-19) from the two FMUs in closed loop:
the robot at rest at q = 0.83 (plant ``q_start``) tracks the joint path the
planner plans from the expected state q = 0.8 with its own model
(``plan.q_start = 0.8``, ``plan.feedback = 0``; the controller's inputs at
initialization are the plant's outputs at 0.8, see ``common.tracking_run``),
in the paper's scheme (plant ``solver = 1``, ``ctrl.zoh_comp = false``), without
and with the disturbance D = 20 (sin t + r) (plant ``dist.amp = 20``,
``dist.seed = 1``; robust term k = 45, phi = 0.05, the defaults).

Trackers (ctrl.method): a explicit-time (1), b predefined-time (2),
c finite-time (3), d conventional (4).

    python examples/section7_tracking.py [--t-end 15] [--out examples/figures]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CROSSING, CTRL_METHODS, cols, metrics, norm_rows, tracking_run  # noqa: E402

HERE = Path(__file__).resolve().parent
LETTERS = {1: "a", 2: "b", 3: "c", 4: "d"}
COLORS = {1: "tab:red", 2: "tab:blue", 3: "tab:green", 4: "tab:gray"}
TC = 2.5


def positive(x):
    x = np.asarray(x, dtype=float)
    return np.where(x > 0, x, np.nan)


def run_all(t_end):
    return {(dist, m): tracking_run(m, dist, t_end) for dist in (False, True) for m in (1, 2, 3, 4)}


def signals(r):
    d = r.as_dict()
    m = metrics(d)
    return {
        "s": norm_rows(cols(d, "s", 6)),
        "u1": np.abs(d["tau[1]"]),
        "e": m["joint_err"],
        "de": m["rate_err"],
    }


def figure(runs, key, fig_no, title, ylabel, path, note):
    fig, axes = plt.subplots(2, 1, figsize=(9, 7.5), sharex=True)
    for row, dist in enumerate((False, True)):
        ax = axes[row]
        for m in (1, 2, 3, 4):
            r = runs[(dist, m)]
            ax.semilogy(r["time"], positive(signals(r)[key]), color=COLORS[m], lw=1.0,
                        label=f"{LETTERS[m]}: {CTRL_METHODS[m]} (ctrl.method {m})")
        t_end = runs[(dist, 1)]["time"][-1]
        if t_end > CROSSING[0]:
            ax.axvspan(CROSSING[0], min(CROSSING[1], t_end), color="0.9", zorder=0)
        ax.axvline(2 * TC, color="k", lw=0.8, ls="--")
        ax.grid(True, which="major", alpha=0.4)
        ax.set_ylabel(ylabel)
        ax.set_title(
            f"Fig. {fig_no}: {title}, " + ("with D = 20 (sin t + r), k = 45, phi = 0.05" if dist else "no disturbance"),
            fontsize=10,
        )
        ax.legend(fontsize=8, loc="upper right")
    axes[1].set_xlabel("time (s)")
    fig.text(
        0.01,
        0.005,
        "robot at q = 0.83 tracking the path planned from 0.8; Euler plant, 1 ms; dashed: 2 Tc = 5 s; "
        "grey band: segment 3 passes through straight (phi3 ill-defined)" + note,
        fontsize=7,
    )
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t-end", type=float, default=15.0, help="horizon (s), default 15")
    ap.add_argument("--out", type=Path, default=HERE / "figures", help="folder for the PNGs")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    runs = run_all(a.t_end)
    for (dist, m), r in sorted(runs.items()):
        sg = signals(r)
        k = min(int(round(2 * TC / 1e-3)), len(sg["e"]) - 1)
        print(
            f"{'D on ' if dist else 'D off'} {CTRL_METHODS[m]:16}: ||e|| at {r['time'][k]:g} s {sg['e'][k]:.3e} rad, "
            f"at the end {sg['e'][-1]:.3e} rad; peak |u1| {sg['u1'].max():.3f} N m; RTF {r.rtf:.1f}x"
        )
    specs = [
        ("s", 16, "sliding variable ||s||", "||s|| (rad/s)", "fig16_sliding_variable.png", ""),
        ("u1", 17, "control signal |u1| (phi1 torque, no stiffness)", "|u1| (N m)", "fig17_control_u1.png",
         "; |u1| is the commanded tau[1] (feed-forward + feedback)"),
        ("e", 18, "joint angle error ||q - q_d||", "||q - q_d|| (rad, phi wrapped)", "fig18_joint_angle_error.png", ""),
        ("de", 19, "joint rate error ||qd - qd_d||", "||qd - qd_d|| (rad/s)", "fig19_joint_rate_error.png", ""),
    ]
    for key, no, title, ylabel, name, note in specs:
        figure(runs, key, no, title, ylabel, a.out / name, note)
        print(f"wrote {a.out / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
