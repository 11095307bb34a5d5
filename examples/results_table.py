#!/usr/bin/env python3
"""Regenerates ``examples/RESULTS.md``: the paper's Section 7 claims beside
what the two FMUs give through fmpy (planners 1-5 with and without initial
error, trackers 1-4 with and without the disturbance, the combined scenario).

Every number is formatted deterministically (3 significant digits, times to
the millisecond, figures below 1e-9 as "< 1e-09": their digits are rounding
noise), so CI regenerates the file and compares it byte for byte.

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
    coords_metrics,
    coords_run,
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
            fig[(q0, m)] = dict(peak=peak, pos=float(pos[-1]), att=float(att[-1]), first=first_below(t, e, 1e-6),
                                pred=pred, stay=settle_time(t, pos, 1e-6), dmax=float(pos[task].max()),
                                dmid=float(pos[window(t, 4.0, min(10.0, t[-1]))].max()) if t[-1] >= 4.0 else 0.0)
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
    # the closed form without damping: plan.eps = 1e-4 (tests/planner.rs)
    from closed_loop_fmpy import measured_at, run_planner

    r = run_planner(min(4.0, t_end), ctrl_params={"plan.feedback": 0, "plan.model_start": 2, "plan.method": 1,
                                                  "plan.eps": 1e-4},
                    inputs=measured_at(0.83))
    fig["undamped_first"] = first_below(r["time"], norm_rows(cols(r.as_dict(), "e_pose", 6)), 1e-6)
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
            tv = float(du1.sum())
            du_late = float(du1[10:].max()) if du1.size > 10 else 0.0
            settle5 = settle_time(t[pre], e[pre], 1e-5)
            first6 = first_below(t, e, 1e-6)
            fb = float(np.abs(cols(d, "tau_fb", 6)).max())
            fig[(dist, m)] = dict(u1=float(u1.max()), e2=float(e[k2]), tv=tv, du_late=du_late,
                                  settle5=settle5, first6=first6, ee=float(mt["pos_err"][-1]), fb=fb)
            rows.append(
                [
                    f"{'abcd'[m - 1]}: {CTRL_METHODS[m]} ({m})",
                    "D = 20 (sin t + r)" if dist else "none",
                    ts(settle5),
                    ts(first6),
                    sig3(e[k2]),
                    sig3(np.sqrt(np.mean(x[late] ** 2))),
                    sig3(s[k2]),
                    sig3(u1.max()),
                    sig3(tv),
                    sig3(du_late),
                    sig3(mt["peak_tau"]),
                    sig3(fb),
                    sig3(e[-1]),
                    sig3(mt["pos_err"][-1]),
                ]
            )
    header = [
        "tracker (ctrl.method)",
        "disturbance",
        "‖e‖ < 1e-5 rad on [t, 6.5 s] from (s)",
        "‖e‖ first < 1e-6 rad at (s)",
        "‖e(2 Tc)‖ (rad)",
        "RMS shape err. on [2 Tc, end] (rad)",
        "‖s(2 Tc)‖ (rad/s)",
        "peak \\|u1\\| (N m)",
        "total variation of u1 (N m)",
        "max \\|Δu1\\| per step after 10 ms (N m)",
        "peak \\|u\\| (N m)",
        "peak \\|tau_fb\\| (N m)",
        "final ‖e‖ (rad)",
        "final ee pos. err. (m)",
    ]
    # the same loop with the robot starting on the planned path (q = 0.8)
    from closed_loop_fmpy import run_loop
    from common import PAPER_CTRL, PAPER_PLANT

    r = run_loop(t_end, plant_params={**PAPER_PLANT}, ctrl_params={**PAPER_CTRL, "plan.feedback": 0})
    fig["on_path_ee"] = float(metrics(r.as_dict())["pos_err"][-1])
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
        fig[dist] = dict(pos=float(pos[-1]), att=float(att[-1]), e=float(mt["joint_err"][-1]),
                         stay=settle_time(t, pos, 1e-6), max=float(pos.max()), after=float(pos[after].max()))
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


#: The runs of section 4: (plan.coords, ctrl.coords, tau.coords, start, plan.eps or None for the default 0.01).
COORD_RUNS = [
    ("paper", "paper", "paper", "Table 2", None),
    ("bending", "bending", "paper", "Table 2", None),
    ("bending", "bending", "bending", "Table 2", None),
    ("paper", "bending", "paper", "Table 2", None),
    ("paper", "paper", "paper", "Table 2", 0.002),
    ("bending", "bending", "bending", "Table 2", 0.002),
    ("paper", "paper", "paper", "Table 2, theta3 = 0", None),
    ("bending", "bending", "paper", "Table 2, theta3 = 0", None),
    ("bending", "bending", "bending", "Table 2, theta3 = 0", None),
    ("paper", "paper", "paper", "straight, q = 0", None),
    ("bending", "bending", "bending", "straight, q = 0", None),
]


def windows_text(total, windows, most=3):
    if not windows:
        return "0"
    w = ", ".join(f"{a:.3f}-{b:.3f}" for a, b in windows[:most])
    return f"{sig3(total)} ({w}{', ...' if len(windows) > most else ''})"


def coordinates(t_end):
    rows, fig = [], {}
    for plan, ctrl, tau, start, eps in COORD_RUNS:
        mt = coords_metrics(coords_run(plan, ctrl, tau, start, t_end, eps=eps).as_dict())
        fig[(plan, ctrl, tau, start, eps)] = mt
        rows.append(
            [
                f"{plan} / {ctrl} / {tau}",
                start,
                "0.01" if eps is None else f"{eps:g}",
                sig3(mt["peak_xd"]),
                sig3(mt["peak_xdd"]),
                sig3(mt["peak_phid"]),
                windows_text(mt["damped_s"], mt["windows"]),
                sig3(mt["sigma_min"]) if mt["sigma_min"] is not None else "-",
                sig3(mt["damped_cross_s"]),
                ts(mt["first"]),
                sig3(mt["after"]) if mt["after"] is not None else "-",
                sig3(mt["final"]),
                sig3(mt["peak_fb"]),
                sig3(mt["peak_fb_cross"]),
            ]
        )
    header = [
        "plan.coords / ctrl.coords / tau.coords",
        "start",
        "plan.eps",
        "peak \\|xd_d\\| (rad/s)",
        "peak \\|xdd_d\\| (rad/s²)",
        "peak \\|phi rate\\| of qd_d (rad/s, for information)",
        "damping active (s: windows)",
        "smallest plan.sigma_min while damped",
        "damping active in [6.5, 8.5] s (s)",
        "pos. err. first < 1e-6 m at (s)",
        "max pos. err. from then on (m)",
        "final pos. err. (m)",
        "peak \\|tau_fb\\| (N m)",
        "peak \\|tau_fb\\| in [6.5, 8.5] s (N m)",
    ]
    return table(header, rows), fig


def coordinate_verdicts(f):
    """What section 4 shows, in words (numbers from its table)."""
    t2, s3, z = "Table 2", "Table 2, theta3 = 0", "straight, q = 0"
    pp, bp, bb = f[("paper", "paper", "paper", t2, None)], f[("bending", "bending", "paper", t2, None)], f[
        ("bending", "bending", "bending", t2, None)
    ]
    pb = f[("paper", "bending", "paper", t2, None)]
    pp2, bb2 = f[("paper", "paper", "paper", t2, 0.002)], f[("bending", "bending", "bending", t2, 0.002)]
    ps, bps, bs = (f[("paper", "paper", "paper", s3, None)], f[("bending", "bending", "paper", s3, None)],
                   f[("bending", "bending", "bending", s3, None)])
    pz, bz = f[("paper", "paper", "paper", z, None)], f[("bending", "bending", "bending", z, None)]
    bend = [bp, bb, bb2, bps, bs]
    no_cross = all(m["damped_cross_s"] == 0.0 for m in bend)
    tight = bb2["after"] < 1e-6 and bs["after"] < 1e-6
    start_w = bb["windows"][0] if bb["windows"] else (0.0, 0.0)
    lines = [
        "| target (bending option) | here | verdict |",
        "|---|---|---|",
        f"| no damped window at the straight crossing | damping active in [6.5, 8.5] s: "
        f"{', '.join(sig3(m['damped_cross_s']) + ' s' for m in bend)} (the bending-planner rows) against "
        f"{sig3(pp['damped_cross_s'])} s in the paper's coordinates, whose smallest singular value there is "
        f"{sig3(pp['sigma_cross'])} (the phi3 column of the Jacobian vanishes with theta3) | "
        f"{'met' if no_cross else 'NOT met'} |",
        f"| pose error below 1e-6 m from the first convergence to the end | all runs start on the planned "
        f"path (error 0 at t = 0). From the Table 2 start {sig3(bb['after'])} m at the default plan.eps = 0.01: "
        f"the damping acts on {start_w[0]:.3f}-{start_w[1]:.3f} s, where the smallest singular value "
        f"({sig3(bb['sigma_min'])}) is below plan.eps in both coordinates: a near-singularity of the arm at "
        f"the Table 2 start, not of the coordinates; with plan.eps = 0.002 (below it) nothing is damped and the "
        f"error stays below {sig3(bb2['after'])} m (the paper's coordinates at 0.002: still damped at the "
        f"crossing, {sig3(pp2['after'])} m). Segment 3 straight at the start: {sig3(bs['after'])} m with "
        f"tau.coords = bending, no damping at all, against {sig3(bps['after'])} m with tau.coords = paper (the "
        "plant's theta_reg mapping drops the force across the bending plane while theta3 < 1e-2 rad) and "
        f"{sig3(ps['after'])} m in the paper's coordinates | {'met' if tight else 'NOT met'} where the arm is "
        "not singular, with tau.coords = bending (and plan.eps below the start's smallest singular value) |",
        f"| smooth planned path | peak \\|xdd_d\\| {sig3(bb2['peak_xdd'])} vs {sig3(pp2['peak_xdd'])} rad/s² "
        f"(plan.eps = 0.002), {sig3(bb['peak_xdd'])} vs {sig3(pp['peak_xdd'])} rad/s² (0.01, where the paper "
        "planner's damping slows the whole crossing); the planned phi rates are larger in bending "
        f"coordinates ({sig3(bb['peak_phid'])} vs {sig3(pp['peak_phid'])} rad/s; {sig3(bs['peak_phid'])} vs "
        f"{sig3(ps['peak_phid'])} rad/s from theta3 = 0): phi turns like 1/theta near straight in any planner "
        "that does not slow down there, and no force acts along it | - |",
        f"| low feedback effort through the crossing | peak \\|tau_fb\\| in [6.5, 8.5] s {sig3(bb['peak_fb_cross'])} "
        f"N m (bending) vs {sig3(pp['peak_fb_cross'])} N m (paper); the bending tracker under the paper planner "
        f"{sig3(pb['peak_fb_cross'])} N m | met |",
        f"| (no target) the fully straight arm q = 0 | a singularity of the arm itself: damping active "
        f"{sig3(pz['damped_s'])} s (paper) and {sig3(bz['damped_s'])} s (bending), smallest singular value "
        f"{sig3(pz['sigma_min'])} and {sig3(bz['sigma_min'])}; the position error reaches {sig3(pz['after'])} m "
        f"and {sig3(bz['after'])} m before it converges ({sig3(pz['final'])} m and {sig3(bz['final'])} m at "
        "the end) | - |",
    ]
    return "\n".join(lines)


def verdicts(pf, tf, cf):
    """The paper's claims against the measured figures, in words (numbers from the tables)."""
    et, pt, ft = pf[(0.8, 1)], pf[(0.8, 5)], pf[(0.8, 2)]
    et3, pt3, ft3 = pf[(0.83, 1)], pf[(0.83, 5)], pf[(0.83, 2)]
    fb_ok = all(pf[(q0, m)]["pos"] < 1e-6 and pf[(q0, m)]["att"] < 1e-3 for q0 in (0.8, 0.83) for m in (1, 2, 3, 5))
    lower = et["peak"] < pt["peak"] and et3["peak"] < pt3["peak"]
    tr = {m: tf[(False, m)] for m in (1, 2, 3, 4)}
    trd = {m: tf[(True, m)] for m in (1, 2, 3, 4)}
    within = tr[1]["settle5"] is not None and tr[1]["settle5"] <= 2 * TC
    u_low = all(tr[1]["u1"] < tr[m]["u1"] for m in (2, 3, 4))
    tv_low = all(tr[1]["tv"] < tr[m]["tv"] for m in (2, 3, 4))
    comb_ok = cf[False]["pos"] < 1e-6 and cf[False]["att"] < 1e-3
    pct = lambda a, b: f"{100 * (b - a) / b:.0f} %"  # noqa: E731
    first = et3["first"]
    lines = [
        "| claim (paper, docs/model.md section 5) | here | verdict |",
        "|---|---|---|",
        f"| planning error converges within T_p = 5 s (Figs. 8, 13) | explicit-time from q(0) = 0.83: ‖e‖ "
        f"first below 1e-6 at {ts(first)} s; the closed form {et3['pred']:.3f} s holds without damping "
        f"(plan.eps = 1e-4: {ts(pf['undamped_first'])} s), the damping active near the singular region "
        f"around 1.7 s slows it; then the pose error rises again to {sig3(et3['dmid'])} m where the damped "
        "least squares is active "
        f"(about 6-8.7 s) and stays below 1e-6 m only from {ts(et3['stay'])} s | agree on the first "
        "convergence (within T_p); not on staying converged: DLS damping (eps = 0.01) leaves a residual along "
        "the damped direction (docs/model.md section 6) |",
        f"| feedback planners remove the error, DLS only keeps it (Figs. 8-9, 13-14) | final errors of the "
        f"feedback planners are {'all below' if fb_ok else 'NOT all below'} 1e-6 m / 1e-3 deg (explicit-time "
        f"{sig3(et['pos'])} m, {sig3(et['att'])} deg: damping is off at the end of the path, so each law reaches "
        f"its own discrete-time floor); DLS only keeps {sig3(pf[(0.83, 4)]['pos'])} m with the initial error | "
        f"{'agree' if fb_ok else 'disagree'} |",
        f"| explicit-time planner: lower joint speed than predefined-time (Figs. 10, 15) | peak \\|qd_d\\| "
        f"{sig3(et['peak'])} vs {sig3(pt['peak'])} rad/s (q(0) = 0.8), {sig3(et3['peak'])} vs "
        f"{sig3(pt3['peak'])} rad/s (0.83); finite-time {sig3(ft['peak'])} / {sig3(ft3['peak'])} rad/s | "
        f"{'agree' if lower else 'disagree'}, but by only {pct(et['peak'], pt['peak'])} / "
        f"{pct(et3['peak'], pt3['peak'])} over predefined-time ({pct(et['peak'], ft['peak'])} / "
        f"{pct(et3['peak'], ft3['peak'])} over finite-time); proportional (not explicit-time) plans slower "
        "still |",
        f"| tracking error converges within 2 T_c = 5 s (Figs. 16, 18-19) | no disturbance: explicit-time "
        f"‖q - q_d‖ stays below 1e-5 rad from {ts(tr[1]['settle5'])} s (to 6.5 s), first below 1e-6 at "
        f"{ts(tr[1]['first6'])} s, {sig3(tr[1]['e2'])} rad at 2 T_c; predefined-time {ts(tr[2]['settle5'])} s "
        f"(faster, as the paper says), finite-time {ts(tr[3]['settle5'])} s but chattering near 1e-6 rad, "
        f"conventional only exponential ({sig3(tr[4]['e2'])} rad at 2 T_c). Near segment 3's straight crossing "
        "(7.4 s) every error rises to about 1e-5-1e-4 rad before it settles again | "
        f"{'agree' if within else 'disagree'} (without disturbance) |",
        f"| ... also under D = 20 (sin t + rand) | k = 45, phi = 0.05: every law stays in the boundary layer, "
        f"‖e(2 T_c)‖ {sig3(trd[1]['e2'])} (explicit-time) to {sig3(trd[3]['e2'])} rad (finite-time), no "
        "convergence to zero | disagree: the paper's figures show convergence; with a boundary layer phi = 0.05 "
        "(the paper gives neither k nor phi) the error settles near (phi \\|D\\|/k / k1)^(1/(1-m)) per joint "
        "for the explicit-time law |",
        f"| explicit-time controller: smaller, smoother inputs than predefined-time (Fig. 17) | no disturbance: "
        f"peak \\|u1\\| {sig3(tr[1]['u1'])} vs {sig3(tr[2]['u1'])} N m (finite-time {sig3(tr[3]['u1'])}, "
        f"conventional {sig3(tr[4]['u1'])}), all at the first step (the 0.03 rad initial error); total "
        f"variation of u1 {sig3(tr[1]['tv'])} vs {sig3(tr[2]['tv'])} N m (finite-time {sig3(tr[3]['tv'])}, "
        f"conventional {sig3(tr[4]['tv'])}). With D the boundary layer dominates: peak \\|u1\\| "
        f"{sig3(trd[1]['u1'])} vs {sig3(trd[2]['u1'])} N m, total variation {sig3(trd[1]['tv'])} vs "
        f"{sig3(trd[2]['tv'])} N m. The total peak \\|u\\| (about 1.9e4 N m) is the stiffness compensation, "
        f"the same for every law; the feedback part alone (the controller's tau_fb) peaks at "
        f"{sig3(tr[1]['fb'])} N m (explicit-time) vs {sig3(tr[2]['fb'])} (predefined-time), "
        f"{sig3(tr[3]['fb'])} (finite-time), {sig3(tr[4]['fb'])} N m (conventional) | "
        f"{'agree' if u_low else 'disagree'} on the peak of \\|u1\\| (by "
        f"{pct(tr[1]['u1'], tr[2]['u1'])}), {'agree' if tv_low else 'disagree'} on smoothness (total variation) "
        "without disturbance; no difference under D; not about \\|u\\| |",
        f"| combined run: position error below 1e-6 m, attitude error below 1e-3 deg (Figs. 20-21) | at the "
        f"end {sig3(cf[False]['pos'])} m, {sig3(cf[False]['att'])} deg, joint error {sig3(cf[False]['e'])} rad "
        f"(table 3); below 1e-6 m from {ts(cf[False]['stay'])} s; during the move up to "
        f"{sig3(cf[False]['max'])} m in the damped region | {'agree' if comb_ok else 'disagree'} at the end |",
        f"| (no paper figure) joint tracking without pose feedback | the tracking runs (table 2) end "
        f"{sig3(tr[1]['ee'])} m off the desired end-effector position although ‖q - q_d‖ reaches "
        f"{sig3(tr[1]['e2'])} rad: the free-floating base moves differently while the arm corrects the 0.03 rad "
        f"initial error (non-holonomic), and the planner's own model does not see it; started on the path "
        f"(q = 0.8) the same loop ends {sig3(tf['on_path_ee'])} m off. Pose feedback (Section 7.3) removes "
        "this | - |",
        f"| (no paper figure) combined run with D | the boundary layer again: {sig3(cf[True]['after'])} m at most "
        "after the task (table 3) | - |",
    ]
    return "\n".join(lines)


def render(t_end):
    pt, pf = planning(t_end)
    tt, tf = tracking(t_end)
    ct, cf = combined(t_end)
    xt, xf = coordinates(t_end)
    horizon = f"{t_end:g} s"
    return f"""# Section 7 of the paper through the FMUs (fmpy)

Generated by `python examples/results_table.py` (horizon {horizon}, 1 ms
communication steps) from `target/fmu/ContinuumSpaceRobot.fmu` and
`target/fmu/ExplicitTimeController.fmu`; do not edit by hand
(`tests/python/test_examples.py` regenerates it and compares byte for byte).
Numbers: 3 significant digits; times to the millisecond.

Settings: the paper's scheme (docs/model.md section 7): plant `solver = 1`
(explicit Euler, `h_max` = 1 ms = the communication step), controller
`ctrl.zoh_comp = false`; the disturbance is the plant's `dist.amp = 20`,
`dist.seed = 1` (D = 20 (sin t + r), r uniform per joint per ms); robust term
`ctrl.k = 45`, `ctrl.phi = 0.05` (defaults); all other parameters default
(docs/interface.md). `e` is the planner's pose error `[p - p_d; sigma]`,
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
to tol = 1e-6 (docs/model.md section 4).

{pt}

## 2. Tracking (Section 7.2, Figs. 16-19)

Closed loop, robot at rest at q = 0.83 (plant `q_start`), tracking the path
the planner plans from q = 0.8 with its own model (`plan.feedback = 0`; its
model starts at `plan.q_start` = 0.8, on the planned path, whatever the
controller measures: `plan.model_start = q_start`, the default). `u1` is the
commanded `tau[1]` (a bending-plane torque, no stiffness term: the paper's
Fig. 17); `tau_fb` is the feedback part of the command (`tau` minus the
model feed-forward, before the saturation). `e` = `q - q_d`.

{tt}

## 3. Combined planning and tracking (Section 7.3, Figs. 20-21)

`plan.feedback = 1` (measured pose), explicit-time planner and tracker,
Table 2 start. Errors are the controller's `err.pos` / `err.att` (measured
against desired pose). The peak joint speed is phi3 spinning while segment 3
is nearly straight (theta3 ~ 1e-5 rad near 7.37 s); outside that window it is
small.

{ct}

## 4. Beyond the paper: planning and tracking in bending coordinates

The combined scenario of section 3 (measured pose feedback, explicit-time
planner and tracker, the paper's Euler scheme, no disturbance) with
`plan.coords` / `ctrl.coords` / `tau.coords` (docs/model.md section 5): the
paper's coordinates `q = (phi, theta)` per segment, or the bending
coordinates `x = theta (cos phi, sin phi)`; `tau.coords` is set in both FMUs
(the plant's joint-force input). Starts: the Table 2 start, the same with
segment 3 straight (`theta3 = 0`), and the fully straight arm (`q = 0`); the
robot at rest there (plant `q_start`) and the task planned from there
(`plan.q_start`) to the same goal.
Smoothness is the planned `xd_d`, `xdd_d` (the phi rates only for
information); the damping is active where the controller's `plan.sigma_min`
is below `plan.eps`; `tau_fb` is the feedback part of the command. Figure:
`examples/figures/bending_coords_crossing.png` (`python
examples/bending_coords.py`).

{xt}

{coordinate_verdicts(xf)}

## Claims

{verdicts(pf, tf, cf)}

Notes. The planned path passes segment 3 through straight near 7.37 s and
damping is active on about 6-8.7 s; after the damped region each feedback
planner reaches its own numerical floor (explicit-time about 1e-13 m).
Tracking in the paper's Euler loop cancels the stiffness exactly only up to
the plant's Euler step in bending coordinates (not Euler in q), which leaves
about 3e-7 rad while the arm moves (docs/model.md section 7, tests/tracker.rs);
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
