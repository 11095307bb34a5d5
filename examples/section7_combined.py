#!/usr/bin/env python3
"""Section 7.3 of the paper (Figs. 20-21) from the two FMUs in closed loop:
the explicit-time planner with measured pose feedback (plan.feedback = 1)
feeding the explicit-time tracker, Table 2 start, the paper's scheme (plant
``solver = 1``: explicit Euler at the 1 ms communication step;
``ctrl.zoh_comp = false``); also with the disturbance D = 20 (sin t + r)
(plant ``dist.amp = 20``, ``dist.seed = 1``) for comparison.

    python examples/section7_combined.py [--t-end 15] [--out examples/figures]
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CROSSING, combined_run, figure_args, metrics  # noqa: E402

STYLE = {False: dict(color="tab:red", label="paper settings (no disturbance)"),
         True: dict(color="tab:blue", lw=0.8, label="with D = 20 (sin t + r), k = 45, phi = 0.05")}


def positive(x):
    x = np.asarray(x, dtype=float)
    return np.where(x > 0, x, np.nan)


def shade(ax, t_end):
    if t_end > CROSSING[0]:
        ax.axvspan(CROSSING[0], min(CROSSING[1], t_end), color="0.9", zorder=0)
    ax.axvline(10.0, color="k", lw=0.6, ls=":")
    ax.grid(True, which="major", alpha=0.4)


def main(argv=None):
    a = figure_args(__doc__, argv)
    runs = {dist: combined_run(dist, a.t_end) for dist in (False, True)}
    for dist, r in runs.items():
        m = metrics(r.as_dict())
        print(
            f"{'with D' if dist else 'paper settings'}: final position error {r['err.pos'][-1]:.3e} m, "
            f"attitude error {np.degrees(r['err.att'][-1]):.3e} deg, joint tracking error "
            f"{m['joint_err'][-1]:.3e} rad (max shape error {m['shape_err'].max():.3e} rad); RTF {r.rtf:.1f}x"
        )

    fig, axes = plt.subplots(2, 1, figsize=(9, 7.5), sharex=True)
    for dist, r in runs.items():
        t = r["time"]
        axes[0].semilogy(t, positive(r["err.pos"]), **STYLE[dist])
        axes[1].semilogy(t, positive(np.degrees(r["err.att"])), **STYLE[dist])
    axes[0].axhline(1e-6, color="k", lw=0.8, ls="--", label="paper: 1e-6 m")
    axes[1].axhline(1e-3, color="k", lw=0.8, ls="--", label="paper: 1e-3 deg")
    axes[0].set_title("Fig. 20: end-effector position tracking error (combined planning and tracking)")
    axes[1].set_title("Fig. 21: end-effector attitude tracking error (combined planning and tracking)")
    axes[0].set_ylabel("||p - p_d|| (m)")
    axes[1].set_ylabel("attitude error angle (deg)")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        shade(ax, runs[False]["time"][-1])
        ax.legend(fontsize=8, loc="lower left")
    fig.text(0.01, 0.005, "measured pose (plant ee.r, ee.quat) against the desired pose ee_d (controller err.pos, "
             "err.att); Euler plant, 1 ms;\ndotted: end of the 10 s task; grey band: segment 3 passes through "
             "straight near 7.37 s; exact zeros not drawn", fontsize=7)
    fig.tight_layout(rect=(0, 0.035, 1, 1))
    p = a.out / "fig20_21_combined_end_effector_errors.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    print(f"wrote {p}")

    fig, axes = plt.subplots(2, 1, figsize=(9, 7.5), sharex=True)
    for dist, r in runs.items():
        m = metrics(r.as_dict())
        t = r["time"]
        axes[0].semilogy(t, positive(m["joint_err"]), **STYLE[dist])
        axes[1].semilogy(t, positive(m["shape_err"]), **STYLE[dist])
    axes[0].set_title("Combined scenario: joint tracking error ||q - q_d|| (phi wrapped)")
    axes[1].set_title("Combined scenario: shape error ||x(q) - x(q_d)||, x = theta (cos phi, sin phi)")
    axes[0].set_ylabel("||q - q_d|| (rad)")
    axes[1].set_ylabel("shape error (rad)")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        shade(ax, runs[False]["time"][-1])
        ax.legend(fontsize=8, loc="lower left")
    fig.text(0.01, 0.005, "q_d is the planner's output (measured pose feedback); grey band: segment 3 near "
             "straight, where phi3 is ill-defined\n(the phi-wrapped error peaks there; the shape error does not)",
             fontsize=7)
    fig.tight_layout(rect=(0, 0.035, 1, 1))
    p = a.out / "combined_joint_tracking.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
