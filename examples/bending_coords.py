#!/usr/bin/env python3
"""Beyond the paper: the combined scenario (measured pose feedback,
explicit-time planner and tracker, the paper's Euler scheme) planned and
tracked in the paper's coordinates ``(phi, theta)`` and in the bending
coordinates ``x = theta (cos phi, sin phi)`` (controller ``plan.coords``,
``ctrl.coords``; ``tau.coords`` in both FMUs), from the Table 2 start and from
the same start with segment 3 straight (``theta3 = 0``), the task planned from
the start to the same goal: segment 3's planned bending rates, the
pose error, the planner's smallest singular value against ``plan.eps`` and
the feedback torque through the straight crossing.

    python examples/bending_coords.py [--t-end 15] [--out examples/figures]
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CROSSING, cols, coords_metrics, coords_run, figure_args  # noqa: E402

#: (plan.coords, ctrl.coords, tau.coords)
OPTIONS = {
    ("paper", "paper", "paper"): dict(color="tab:red", label="paper coordinates"),
    ("bending", "bending", "paper"): dict(color="tab:green", lw=0.9, ls="--",
                                          label="bending plan and ctrl, tau in (phi, theta)"),
    ("bending", "bending", "bending"): dict(color="tab:blue", label="bending coordinates (plan, ctrl, tau)"),
}
STARTS = ["Table 2", "Table 2, theta3 = 0"]


def positive(x):
    x = np.asarray(x, dtype=float)
    return np.where(x > 0, x, np.nan)


def main(argv=None):
    a = figure_args(__doc__, argv)
    runs = {(o, s): coords_run(*o, start=s, t_end=a.t_end) for o in OPTIONS for s in STARTS}
    for (o, s), r in runs.items():
        m = coords_metrics(r.as_dict())
        print(
            f"{s}, plan/ctrl/tau {'/'.join(o)}: damping active {m['damped_s']:.3f} s "
            f"({m['damped_cross_s']:.3f} s in [{CROSSING[0]}, {CROSSING[1]}] s), peak |xdd_d| "
            f"{m['peak_xdd']:.3g} rad/s2, final position error {m['final']:.3g} m, peak |tau_fb| "
            f"in the crossing window {m['peak_fb_cross']:.3g} N m; RTF {r.rtf:.1f}x"
        )

    fig, axes = plt.subplots(4, 2, figsize=(12, 11), sharex=True)
    for col, s in enumerate(STARTS):
        for o, style in OPTIONS.items():
            d = runs[(o, s)].as_dict()
            t = np.asarray(d["time"])
            xd = cols(d, "xd_d", 6)
            axes[0, col].plot(t, xd[:, 4], **style)
            axes[0, col].plot(t, xd[:, 5], color=style["color"], ls=":", lw=0.9)
            axes[1, col].semilogy(t, positive(d["err.pos"]), **style)
            axes[2, col].semilogy(t, positive(d["plan.sigma_min"]), **style)
            axes[3, col].semilogy(t, positive(np.abs(cols(d, "tau_fb", 6)).max(axis=1)), **style)
        eps = float(runs[(next(iter(OPTIONS)), s)]["plan.eps"][0])
        axes[1, col].axhline(1e-6, color="k", lw=0.8, ls="--", label="1e-6 m")
        axes[2, col].axhline(eps, color="k", lw=0.8, ls="--", label=f"plan.eps = {eps:g}: damping below")
        axes[0, col].set_title(f"{s}: segment 3 planned bending rates (a3', and b3' dotted)", fontsize=9)
        axes[1, col].set_title(f"{s}: end-effector position error ||p - p_d||", fontsize=9)
        axes[2, col].set_title(f"{s}: planner's smallest singular value (plan.sigma_min)", fontsize=9)
        axes[3, col].set_title(f"{s}: feedback torque max_i |tau_fb[i]|", fontsize=9)
        axes[3, col].set_xlabel("time (s)")
    for ax, unit in zip(axes[:, 0], ["xd_d (rad/s)", "(m)", "(-)", "(N m)"]):
        ax.set_ylabel(unit)
    t_last = float(runs[(next(iter(OPTIONS)), STARTS[0])]["time"][-1])
    for ax in axes.flat:
        if t_last > CROSSING[0]:
            ax.axvspan(CROSSING[0], min(CROSSING[1], t_last), color="0.9", zorder=0)
        ax.grid(True, which="major", alpha=0.4)
        ax.legend(fontsize=7, loc="lower left")
    fig.text(0.01, 0.005, "FMUs through fmpy, 1 ms; plan.sigma_min is plan.eps where every singular value is "
             "above it (not computed); grey band: [6.5, 8.5] s, where segment 3 passes through straight from the "
             "Table 2 start (near 7.4 s); exact zeros "
             "not drawn", fontsize=7)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    p = a.out / "bending_coords_crossing.png"
    fig.savefig(p, dpi=100)
    plt.close(fig)
    print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
