#!/usr/bin/env python3
"""Regenerates ``examples/RESULTS.md``: the paper's Section 7 claims beside
what the two FMUs give through fmpy (planners 1-5 with and without initial
error, trackers 1-4 with and without the disturbance, the combined scenario).

Every number is formatted deterministically (3 significant digits, times to
the millisecond), so CI regenerates the file and compares it byte for byte.

    python examples/results_table.py [--t-end 15] [--out examples/RESULTS.md]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import (  # noqa: E402
    CROSSING,
    CTRL_METHODS,
    PLAN_METHODS,
    cols,
    combined_run,
    metrics,
    norm_rows,
    planning_run,
    settle_time,
    sig3,
    tracking_run,
)

HERE = Path(__file__).resolve().parent
TC, TP = 2.5, 5.0
PLAN_M, PLAN_EC = 0.25, 3.0


def ts(x):
    """A time (s) to the millisecond, or 'never'."""
    return "never" if x is None else f"{x:.3f}"


def first_below(t, e, bound):
    i = np.nonzero(np.asarray(e) < bound)[0]
    return None if i.size == 0 else float(t[i[0]])


def window(t, a, b):
    return (t >= a - 1e-9) & (t <= b + 1e-9)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


# ---------------------------------------------------------------------------


def planning(t_end):
    rows, fig = [], {}
    for q0 in (0.8, 0.83):
        for m in (1, 2, 3, 4, 5):
            r = planning_run(m, q0, t_end)
            t = r["time"]
            e = norm_rows(cols(r.as_dict(), "e_pose", 6))
            pos, att = r["err.pos"], np.degrees(r["err.att"])
            peak = float(np.abs(cols(r.as_dict(), "qd_d", 6)).max())
            e0 = float(e[0])
            pred = TP * (e0**PLAN_M - 1e-6**PLAN_M) / PLAN_EC**PLAN_M if (m == 1 and e0 > 1e-6) else None
            task = window(t, 0, min(10.0, t[-1]))
            fig[(q0, m)] = dict(peak=peak, pos=float(pos[-1]), att=float(att[-1]))
            rows.append(
                [
                    f"{'a' if m == 1 else 'b' if m == 2 else 'c' if m == 3 else 'd' if m == 4 else '-'}: "
                    f"{PLAN_METHODS[m]} ({m})",
                    f"{q0}",
                    sig3(e0),
                    ts(first_below(t, e, 1e-6)) + (f" (closed form {pred:.3f})" if pred is not None else ""),
                    ts(settle_time(t, pos, 1e-6)),
                    ts(settle_time(t, att, 1e-3)),
                    sig3(pos[task].max()),
                    sig3(peak),
                    sig3(pos[-1]),
                    sig3(att[-1]),
                ]
            )
    header = [
        "planner (plan.method)",
        "q(0)",
        "‖e(0)‖",
        "‖e‖ < 1e-6 first at (s)",
        "pos. err. stays < 1e-6 m from (s)",
        "att. err. stays < 1e-3 deg from (s)",
        "max pos. err. in the task (m)",
        "peak \\|qd_d\\| (rad/s)",
        "final pos. err. (m)",
        "final att. err. (deg)",
    ]
    return table(header, rows), fig


def tracking(t_end):
    rows, fig = [], {}
    for dist in (False, True):
        for m in (1, 2, 3, 4):
            r = tracking_run(m, dist, t_end)
            d = r.as_dict()
            t = d["time"]
            mt = metrics(d)
            e, x = mt["joint_err"], mt["shape_err"]
            s = norm_rows(cols(d, "s", 6))
            u1 = np.abs(d["tau[1]"])
            du1 = np.abs(np.diff(d["tau[1]"]))
            pre = window(t, 0, min(CROSSING[0], t[-1]))
            k2 = min(int(round(2 * TC / 1e-3)), len(t) - 1)
            late = window(t, min(2 * TC, t[-1]), t[-1])
            fig[(dist, m)] = dict(u1=float(u1.max()), e2=float(e[k2]), du1=float(du1.max()) if du1.size else 0.0)
            rows.append(
                [
                    f"{'abcd'[m - 1]}: {CTRL_METHODS[m]} ({m})",
                    "D = 20 (sin t + r)" if dist else "none",
                    ts(settle_time(t[pre], e[pre], 1e-5)),
                    ts(settle_time(t[pre], e[pre], 1e-6)),
                    sig3(e[k2]),
                    sig3(np.sqrt(np.mean(x[late] ** 2))),
                    sig3(s[k2]),
                    sig3(u1.max()),
                    sig3(du1.max() if du1.size else 0.0),
                    sig3(mt["peak_tau"]),
                    sig3(e[-1]),
                    sig3(mt["pos_err"][-1]),
                ]
            )
    header = [
        "tracker (ctrl.method)",
        "disturbance",
        "‖e‖ < 1e-5 rad on [t, 6.5 s] from (s)",
        "‖e‖ < 1e-6 rad on [t, 6.5 s] from (s)",
        "‖e(2 Tc)‖ (rad)",
        "RMS shape err. on [2 Tc, end] (rad)",
        "‖s(2 Tc)‖ (rad/s)",
        "peak \\|u1\\| (N m)",
        "max \\|Δu1\\| per step (N m)",
        "peak \\|u\\| (N m)",
        "final ‖e‖ (rad)",
        "final ee pos. err. (m)",
    ]
    return table(header, rows), fig


def combined(t_end):
    rows, fig = [], {}
    for dist in (False, True):
        r = combined_run(dist, t_end)
        d = r.as_dict()
        t = d["time"]
        mt = metrics(d)
        pos, att = d["err.pos"], np.degrees(d["err.att"])
        outside = ~window(t, *CROSSING)
        qd = np.abs(cols(d, "qd", 6))
        after = window(t, min(10.0, t[-1]), t[-1])
        fig[dist] = dict(pos=float(pos[-1]), att=float(att[-1]), e=float(mt["joint_err"][-1]))
        rows.append(
            [
                "D = 20 (sin t + r)" if dist else "none (paper settings)",
                ts(settle_time(t, pos, 1e-6)),
                ts(settle_time(t, att, 1e-3)),
                sig3(pos.max()),
                sig3(pos[after].max()),
                sig3(pos[-1]),
                sig3(att[-1]),
                sig3(mt["joint_err"][outside].max()),
                sig3(mt["shape_err"].max()),
                sig3(mt["joint_err"][-1]),
                sig3(qd.max()),
                sig3(qd[outside].max()),
                sig3(mt["peak_tau"]),
            ]
        )
    header = [
        "disturbance",
        "pos. err. stays < 1e-6 m from (s)",
        "att. err. stays < 1e-3 deg from (s)",
        "max pos. err. (m)",
        "max pos. err. after the task (m)",
        "final pos. err. (m)",
        "final att. err. (deg)",
        "max ‖q - q_d‖ outside [6.5, 8.5] s (rad)",
        "max shape err. (rad)",
        "final ‖q - q_d‖ (rad)",
        "peak \\|qd\\| (rad/s)",
        "peak \\|qd\\| outside [6.5, 8.5] s (rad/s)",
        "peak \\|u\\| (N m)",
    ]
    return table(header, rows), fig


def verdicts(pf, tf, cf):
    """The paper's claims against the measured figures, in words."""
    et, pt, ft = pf[(0.8, 1)], pf[(0.8, 5)], pf[(0.8, 2)]
    et3, pt3, ft3 = pf[(0.83, 1)], pf[(0.83, 5)], pf[(0.83, 2)]
    fb_ok = all(pf[(q0, m)]["pos"] < 1e-6 and pf[(q0, m)]["att"] < 1e-3 for q0 in (0.8, 0.83) for m in (1, 2, 3, 5))
    u = {m: tf[(False, m)]["u1"] for m in (1, 2, 3, 4)}
    ud = {m: tf[(True, m)]["u1"] for m in (1, 2, 3, 4)}
    lines = [
        "| claim (paper, MODEL-NOTES section 5) | here | verdict |",
        "|---|---|---|",
        "| planning error converges within T_p = 5 s (Figs. 8, 13) | explicit-time, q(0) = 0.83: ‖e‖ reaches 1e-6 "
        "where the explicit-time closed form says (table 1), well within T_p; but the pose error rises again to "
        "a few 1e-4 m / 0.2 deg where the damped least squares is active (about 6-8.7 s, near the "
        "free-floating near-singularity; segment 3 passes through straight near 7.37 s) and stays below "
        "1e-6 m only from the times in table 1 | agree on the initial convergence; disagree on staying small: "
        "the DLS damping (eps = 0.01) leaves a residual along the damped direction (MODEL-NOTES section 6) |",
        f"| feedback planners reach 1e-6 m / 1e-3 deg, DLS only keeps its error (Figs. 8-9, 13-14) | final errors "
        f"of every feedback planner are {'below' if fb_ok else 'NOT all below'} 1e-6 m / 1e-3 deg (explicit-time "
        f"{sig3(et['pos'])} m, {sig3(et['att'])} deg: the damping is off at the end of the path, so each law "
        f"converges to its own discrete-time floor); DLS only keeps {sig3(pf[(0.83, 4)]['pos'])} m with the "
        "initial error | agree |",
        f"| explicit-time planner has lower joint speed than predefined-time (Figs. 10, 15) | peak \\|qd_d\\| "
        f"{sig3(et['peak'])} vs {sig3(pt['peak'])} rad/s (q(0) = 0.8), {sig3(et3['peak'])} vs "
        f"{sig3(pt3['peak'])} rad/s (0.83); finite-time {sig3(ft['peak'])} / {sig3(ft3['peak'])} rad/s | "
        f"{'agree' if et['peak'] < pt['peak'] and et3['peak'] < pt3['peak'] else 'disagree'}, but the margin to "
        "predefined-time is small (about 1-2 %); the clear gain is over finite-time. Proportional (no explicit "
        "time) plans slower still |",
        "| tracking error converges within 2 T_c = 5 s (Figs. 16, 18-19) | without disturbance the explicit-time "
        "tracker's ‖q - q_d‖ stays below 1e-6 rad from about 2 s on (table 2), predefined-time earlier (as the "
        "paper says), finite-time chatters near 1e-6 rad, conventional only decays exponentially | agree "
        "(without disturbance) |",
        "| ... also under D = 20 (sin t + rand) | with the robust term k = 45, phi = 0.05 every law stays in the "
        "boundary layer: ‖e‖ of order 1e-2 rad, no convergence to zero (table 2) | disagree: the paper's figures "
        "show convergence; with a boundary layer phi = 0.05 (the paper gives neither k nor phi) the error "
        "settles near (phi \\|D\\|/k / k1)^(1/(1-m)) per joint |",
        f"| explicit-time controller needs smaller, smoother inputs than predefined-time (Fig. 17) | peak "
        f"\\|u1\\| {sig3(u[1])} vs {sig3(u[2])} N m (finite-time {sig3(u[3])}, conventional {sig3(u[4])}) "
        f"without D; with D {sig3(ud[1])} vs {sig3(ud[2])} N m; the peak is the first step (0.03 rad initial "
        "error). The total peak \\|u\\| (~1.9e4 N m) is the stiffness compensation and is the same for all "
        "laws | agree on \\|u1\\| (smallest of the four, by about 8 %), not on \\|u\\|; the feedback effort "
        "\\|u - u_ff\\| is not an FMU output, so \\|u1\\| (no stiffness, as the paper's Fig. 17) stands in "
        "for it |",
        f"| combined run: position error below 1e-6 m, attitude error below 1e-3 deg (Figs. 20-21) | final "
        f"{sig3(cf[False]['pos'])} m, {sig3(cf[False]['att'])} deg; final joint error {sig3(cf[False]['e'])} rad "
        "(table 3). During the move the error reaches a few 1e-4 m in the damped region | agree at the end |",
        "| combined run with D | the boundary layer again: errors of order 1e-3 m, 0.1 deg (table 3) | "
        "(the paper shows no disturbed combined run) |",
    ]
    return "\n".join(lines)


def render(t_end):
    pt, pf = planning(t_end)
    tt, tf = tracking(t_end)
    ct, cf = combined(t_end)
    horizon = f"{t_end:g} s"
    return f"""# Section 7 of the paper through the FMUs (fmpy)

Generated by `python examples/results_table.py` (horizon {horizon}, 1 ms
communication steps) from `target/fmu/ContinuumSpaceRobot.fmu` and
`target/fmu/ExplicitTimeController.fmu`; do not edit by hand
(`tests/python/test_examples.py` regenerates it and compares byte for byte).
Numbers: 3 significant digits; times to the millisecond.

Settings: the paper's scheme (MODEL-NOTES section 7): plant `solver = 1`
(explicit Euler, `h_max` = 1 ms = the communication step), controller
`ctrl.zoh_comp = false`; the disturbance is the plant's `dist.amp = 20`,
`dist.seed = 1` (D = 20 (sin t + r), r uniform per joint per ms); robust term
`ctrl.k = 45`, `ctrl.phi = 0.05` (defaults); all other parameters default
(INTERFACE.md). `e` is the planner's pose error `[p - p_d; sigma]`,
`‖q - q_d‖` wraps the phi entries to (-pi, pi], the shape error is
`‖x(q) - x(q_d)‖` with `x = theta (cos phi, sin phi)` per segment (well
defined where a segment is straight; phi is not). Settling: the first time
after which the error stays below the bound (to the end, or to 6.5 s where
stated: segment 3 passes through straight near 7.37 s on the planned path,
where phi3 is ill-defined and the plant's phi3 spins).

## 1. Planning (Section 7.1, Figs. 8-15)

The controller FMU alone, `plan.feedback = 0` (the planner integrates its
own kinematic model), inputs set to the plant FMU's outputs at q = 0.8 (no
initial error) or q = 0.83 (the paper's initial error); the task is planned
from q = 0.8 (`plan.q_start`). Peak joint speed is the planned `qd_d`. The
closed form is the explicit-time settling time `T_p (‖e0‖^m - tol^m)/e_c^m`
to tol = 1e-6 (MODEL-NOTES section 4).

{pt}

## 2. Tracking (Section 7.2, Figs. 16-19)

Closed loop, robot at rest at q = 0.83 (plant `q_start`), tracking the path
the planner plans from q = 0.8 with its own model (`plan.feedback = 0`; the
controller's inputs at initialization are the plant's outputs at 0.8 so that
its model starts on the planned path, see `common.tracking_run`). `u1` is the
commanded `tau[1]` (a bending-plane torque, no stiffness term: the paper's
Fig. 17); the feedback effort `u - u_ff` is not an FMU output, so it is not
shown. `e` = `q - q_d`.

{tt}

## 3. Combined planning and tracking (Section 7.3, Figs. 20-21)

`plan.feedback = 1` (measured pose), explicit-time planner and tracker,
Table 2 start. Errors are the controller's `err.pos` / `err.att` (measured
against desired pose). The peak joint speed is phi3 spinning while segment 3
is nearly straight (theta3 ~ 1e-5 rad near 7.37 s); outside that window it is
small.

{ct}

## Claims

{verdicts(pf, tf, cf)}

Notes. The planned path passes segment 3 through straight near 7.37 s and
damping is active on about 6-8.7 s; after the damped region each feedback
planner reaches its own numerical floor (explicit-time about 1e-13 m).
Tracking in the paper's Euler loop cancels the stiffness exactly only up to
the plant's Euler step in bending coordinates (not Euler in q), which leaves
about 3e-7 rad while the arm moves (MODEL-NOTES section 7, tests/tracker.rs);
with an accurate plant (RK4) a zero-order-hold correction is needed
(`ctrl.zoh_comp`, not used here).
"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t-end", type=float, default=15.0, help="horizon (s), default 15")
    ap.add_argument("--out", type=Path, default=HERE / "RESULTS.md")
    a = ap.parse_args(argv)
    text = render(a.t_end)
    a.out.write_text(text, encoding="utf-8")
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
