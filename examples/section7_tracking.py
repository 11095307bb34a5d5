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

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CROSSING, CTRL_METHODS, cols, figure_args, metrics, norm_rows, tracking_run  # noqa: E402

LETTERS = {1: "a", 2: "b", 3: "c", 4: "d"}
COLORS = {1: "tab:red", 2: "tab:blue", 3: "tab:green", 4: "tab:gray"}
TC = 2.5


def positive(x):
    x = np.asarray(x, dtype=float)
    return np.where(x > 0, x, np.nan)


def moving_rms(x, n=100):
    """RMS over a centred window of n samples (100 ms at 1 ms), for legibility
    of the disturbed signals (the random part of D changes every millisecond)."""
    x = np.asarray(x, dtype=float)
    n = max(1, min(n, len(x)))
    k = np.ones(n) / n
    return np.sqrt(np.convolve(x * x, k, mode="same"))


def shape(q, qd):
    """Bending coordinates x = theta (cos phi, sin phi) per segment and their
    rates: representation-free where a segment is straight."""
    phi, th = q[:, 0::2], q[:, 1::2]
    dphi, dth = qd[:, 0::2], qd[:, 1::2]
    c, s = np.cos(phi), np.sin(phi)
    x = np.concatenate([th * c, th * s], axis=1)
    dx = np.concatenate([dth * c - th * s * dphi, dth * s + th * c * dphi], axis=1)
    return x, dx


def run_all(t_end):
    return {(dist, m): tracking_run(m, dist, t_end) for dist in (False, True) for m in (1, 2, 3, 4)}


def signals(r):
    d = r.as_dict()
    m = metrics(d)
    x, dx = shape(cols(d, "q", 6), cols(d, "qd", 6))
    xd, dxd = shape(cols(d, "q_d", 6), cols(d, "qd_d", 6))
    return {
        "x": norm_rows(x - xd),
        "dx": norm_rows(dx - dxd),
        "s": norm_rows(cols(d, "s", 6)),
        "u1": np.abs(d["tau[1]"]),
        "e": m["joint_err"],
        "de": m["rate_err"],
    }


def figure(runs, key, fig_no, title, ylabel, path, note, smooth_disturbed=False):
    fig, axes = plt.subplots(2, 1, figsize=(9, 7.5), sharex=True)
    for row, dist in enumerate((False, True)):
        ax = axes[row]
        smooth = dist and smooth_disturbed
        for m in (1, 2, 3, 4):
            r = runs[(dist, m)]
            y = signals(r)[key]
            ax.semilogy(r["time"], positive(moving_rms(y) if smooth else y), color=COLORS[m], lw=1.0,
                        label=f"{LETTERS[m]}: {CTRL_METHODS[m]} (ctrl.method {m})")
        t_end = runs[(dist, 1)]["time"][-1]
        if t_end > CROSSING[0]:
            ax.axvspan(CROSSING[0], min(CROSSING[1], t_end), color="0.9", zorder=0)
        ax.axvline(2 * TC, color="k", lw=0.8, ls="--")
        ax.grid(True, which="major", alpha=0.4)
        ax.set_ylabel(ylabel)
        ax.set_title(
            f"Fig. {fig_no}: {title}, "
            + ("with D = 20 (sin t + r), k = 45, phi = 0.05" if dist else "no disturbance")
            + (" (100 ms moving RMS)" if smooth else ""),
            fontsize=10,
        )
        ax.legend(fontsize=8, loc="upper right")
    axes[1].set_xlabel("time (s)")
    fig.text(
        0.01,
        0.005,
        "robot at q = 0.83 tracking the path planned from 0.8; Euler plant, 1 ms steps; dashed: 2 Tc = 5 s;\n"
        "grey band: segment 3 passes through straight near 7.37 s (phi3 ill-defined there)" + note,
        fontsize=7,
    )
    fig.tight_layout(rect=(0, 0.035, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    a = figure_args(__doc__, argv)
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
        ("x", "18b", "shape error ||x(q) - x(q_d)||", "shape error (rad)", "fig18b_shape_error.png",
         "; x = theta (cos phi, sin phi) per segment, well defined through straight"),
        ("dx", "19b", "shape rate error ||dx - dx_d||", "shape rate error (rad/s)", "fig19b_shape_rate_error.png",
         "; x = theta (cos phi, sin phi) per segment, well defined through straight"),
    ]
    for key, no, title, ylabel, name, note in specs:
        figure(runs, key, no, title, ylabel, a.out / name, note, smooth_disturbed=key in ("s", "u1"))
        print(f"wrote {a.out / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
