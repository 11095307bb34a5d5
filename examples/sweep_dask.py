#!/usr/bin/env python3
"""Monte-Carlo / gain sweep of the closed loop (plant ``ContinuumSpaceRobot`` +
controller ``ExplicitTimeController``) as independent tasks on Dask.

Each task loads its own FMU instances with fmpy's ``FMU2Slave`` and runs the
closed loop in fixed communication steps (1 ms by default) in the Gauss-Seidel
order of ``fmu_build::cosim`` (``fmu-build/src/cosim.rs``): at every
communication point ``t_k``

1. read the plant's outputs ``q, qd, base.*, ee.*``,
2. set them as the controller's inputs,
3. read the controller's ``tau``,
4. set it as the plant's input,
5. ``fmi2DoStep(t_k, h)`` on the plant, then on the controller.

The default scheme is the paper's: plant ``solver = 1`` (explicit Euler),
``ctrl.zoh_comp = false``, disturbance ``dist.amp = 20`` with ``dist.seed``
swept. The swept axes are the disturbance seed, an initial joint error (an
offset added to the plant's ``q_start[1..6]``, the controller's
``plan.q_start`` stays at the Table 2 value 0.8 rad), ``plan.Tp``, ``ctrl.Tc``
and ``ctrl.m``; as a full grid (``--mode grid``) or as ``--n-tasks`` random
samples (``--mode random``: each value drawn uniformly between the smallest and
the largest value given for its axis, the joint offsets independently per
joint, seeds ``seed0 + task``). Everything is deterministic given the same
arguments (the random samples come from ``--rng-seed``; the FMUs are
deterministic; wall time is the only column that changes).

Per task it collects: final end-effector position error ``|ee.r - ee_d.r|``
(m) and attitude error (angle between ``ee.quat`` and ``ee_d.quat``, deg),
the maximum joint tracking error after ``2 T_c`` (NaN when the run ends
before ``2 T_c``) and over the whole run, and the final joint error, all in
the segments' bending coordinates ``(theta cos phi, theta sin phi)`` (a segment
passing straight flips ``phi`` by pi, so ``|q - q_d|`` with phi wrapped would
show a spurious error of about pi there), peak ``|tau|``, peak ``|qd|``, wall time and a status (``ok`` or
the error message, with the FMU's own error messages: a failing task returns
its error, it does not stop the sweep). Each instance's messages go to a plain
logger callback that the instance's owner holds (fmpy's process-wide logger
proxy is not used). The results go to one CSV table (``--csv``, one row per task, floats
written with ``repr`` so they round-trip exactly), a printed summary and one PNG
(``--png``: final errors against the swept parameter, one marker per seed).

The FMUs are shipped to the workers as bytes (``--ship bytes``, the default:
scattered once to every worker, so remote workers need no shared file system)
or as file paths (``--ship path``). Each worker process unzips each FMU once
into its own temporary folder. This file and ``common.py`` (the FMU helper) are uploaded to the workers
with ``Client.upload_file`` so the task function is importable there.

Examples::

    .venv/bin/python examples/sweep_dask.py --seeds 1,2,3 --tc 1.5,2.5,3.5 --t-end 15
    .venv/bin/python examples/sweep_dask.py --mode random --n-tasks 64 --q0-offsets=-0.05,0.05 \\
        --tp 3,7 --tc 1.5,3.5 --ctrl-m 0.2,0.4 --scheduler tcp://head:8786
"""

from __future__ import annotations

import argparse
import csv
import itertools
import math
import os
import sys
import time
from pathlib import Path

import common
from common import Slave

ROOT = Path(__file__).resolve().parents[1]
PLANT_ID = "ContinuumSpaceRobot"
CTRL_ID = "ExplicitTimeController"
Q_TABLE2 = 0.8

# Plant outputs wired to the controller inputs of the same name (Figure 7).
MEASURED = [("q", 6), ("qd", 6), ("base.r", 3), ("base.quat", 4), ("base.v", 3),
            ("base.w", 3), ("ee.r", 3), ("ee.quat", 4)]

METRICS = ["pos_err_final", "att_err_final_deg", "joint_err_max_after_2Tc",
           "joint_err_max", "joint_err_final", "plan_err_pos_final", "peak_tau",
           "peak_qd"]
PARAM_COLS = ["seed", "dq0", "plan.Tp", "ctrl.Tc", "ctrl.m"] + [f"dq0[{i}]" for i in range(1, 7)]
COLUMNS = ["task"] + PARAM_COLS + METRICS + ["steps", "wall_s", "status"]


def names(base, n):
    return [f"{base}[{i}]" for i in range(1, n + 1)]


MEAS_NAMES = [x for b, n in MEASURED for x in names(b, n)]
I_Q = MEAS_NAMES.index("q[1]")
I_QD = MEAS_NAMES.index("qd[1]")
I_EE_R = MEAS_NAMES.index("ee.r[1]")
I_EE_Q = MEAS_NAMES.index("ee.quat[1]")
CTRL_OUT = names("tau", 6) + names("q_d", 6) + names("ee_d.r", 3) + names("ee_d.quat", 4) + ["err.pos"]


# ---------------------------------------------------------------- worker side

def _joint_err(q, qd):
    """Joint tracking error in the segments' bending coordinates
    ``(theta cos phi, theta sin phi)`` (rad): ``sqrt(sum_i |b_i - b_d,i|^2)``.
    Unlike ``|q - q_d|`` with phi wrapped, it stays meaningful when a segment
    passes straight, where ``phi`` jumps by about pi (in the plant and in the
    plan at slightly different times)."""
    e = 0.0
    for i in (0, 2, 4):
        (p, t), (pd, td) = (q[i], q[i + 1]), (qd[i], qd[i + 1])
        e += (t * math.cos(p) - td * math.cos(pd)) ** 2 + (t * math.sin(p) - td * math.sin(pd)) ** 2
    return math.sqrt(e)


def run_task(task: dict, plant_fmu, ctrl_fmu) -> dict:
    """Runs one closed loop; returns the task's row (never raises).

    ``task``: ``id``, ``t_end``, ``h``, ``plant`` and ``ctrl`` parameter dicts
    and the swept values (copied to the row). ``plant_fmu`` / ``ctrl_fmu``:
    the .fmu as bytes or as a path."""
    row = {c: task.get(c, "") for c in PARAM_COLS}
    row["task"] = task["id"]
    for m in METRICS:
        row[m] = math.nan
    row["steps"] = 0
    t0 = time.perf_counter()
    plant = ctrl = None
    try:
        t_end, h = float(task["t_end"]), float(task["h"])
        tc = float(task["ctrl"].get("ctrl.Tc", 2.5))
        plant = Slave(plant_fmu, "plant", record=True)
        ctrl = Slave(ctrl_fmu, "controller", record=True)
        p_meas, c_meas = plant.vrs(MEAS_NAMES), ctrl.vrs(MEAS_NAMES)
        p_tau, c_out = plant.vrs(names("tau", 6)), ctrl.vrs(CTRL_OUT)
        ps, cs = plant.fmu, ctrl.fmu

        plant.initialize(0.0, t_end, task["plant"])
        plant.exit_initialization()
        # the controller's initialization sees the plant's initial outputs (task start)
        ctrl.initialize(0.0, t_end, task["ctrl"])
        cs.setReal(c_meas, ps.getReal(p_meas))
        ctrl.exit_initialization()

        n = int(round(t_end / h))
        k_2tc = int(math.ceil(2.0 * tc / h - 1e-9))
        jmax = jmax_late = peak_tau = peak_qd = 0.0
        late = False
        isfinite = math.isfinite
        for k in range(n + 1):
            t = k * h
            m = ps.getReal(p_meas)
            cs.setReal(c_meas, m)
            c = cs.getReal(c_out)
            u = c[0:6]
            ps.setReal(p_tau, u)
            if not all(map(isfinite, m)) or not all(map(isfinite, c)):
                bad = [nm for nm, x in zip(MEAS_NAMES + CTRL_OUT, m + c) if not isfinite(x)]
                raise FloatingPointError(f"non-finite {', '.join(bad[:4])} at t = {t:.3f} s")
            # metrics at this communication point (as fmu_build::mainjob::metrics)
            q, qd, qdes = m[I_Q:I_Q + 6], m[I_QD:I_QD + 6], c[6:12]
            je = _joint_err(q, qdes)
            jmax = max(jmax, je)
            if k >= k_2tc:
                late = True
                jmax_late = max(jmax_late, je)
            peak_tau = max(peak_tau, max(abs(x) for x in u))
            peak_qd = max(peak_qd, max(abs(x) for x in qd))
            if k == n:
                ee, eed = m[I_EE_R:I_EE_R + 3], c[12:15]
                eq, eqd = m[I_EE_Q:I_EE_Q + 4], c[15:19]
                row["pos_err_final"] = math.sqrt(sum((a - b) ** 2 for a, b in zip(ee, eed)))
                dot = abs(sum(a * b for a, b in zip(eq, eqd)))
                row["att_err_final_deg"] = math.degrees(2.0 * math.acos(min(dot, 1.0)))
                row["joint_err_final"] = je
                row["plan_err_pos_final"] = c[19]
                break
            ps.doStep(t, h)
            cs.doStep(t, h)
            row["steps"] = k + 1
        row["joint_err_max"] = jmax
        row["joint_err_max_after_2Tc"] = jmax_late if late else math.nan
        row["peak_tau"] = peak_tau
        row["peak_qd"] = peak_qd
        row["status"] = "ok"
    except Exception as e:  # a failing task reports, it does not crash the sweep
        msg = f"{type(e).__name__}: {e}"
        said = [f"{inst.name}: {m}" for inst in (plant, ctrl) if inst is not None for m in inst.errors()]
        if said:
            msg += " The FMU said: " + " / ".join(said)
        row["status"] = "error: " + msg.replace("\n", " ")
    finally:
        for inst in (ctrl, plant):
            if inst is not None:
                try:
                    inst.close(quiet=True)
                except Exception:
                    pass
    row["wall_s"] = time.perf_counter() - t0
    return row


# ---------------------------------------------------------------- client side

def floats(s):
    return [float(x) for x in str(s).split(",") if x.strip()]


def ints(s):
    return [int(x) for x in str(s).split(",") if x.strip()]


def kv(s):
    n, sep, x = s.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"{s!r}: expected NAME=VALUE")
    low = x.strip().lower()
    return n, 1.0 if low == "true" else 0.0 if low == "false" else float(x)


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    g = p.add_argument_group("sweep")
    g.add_argument("--mode", choices=["grid", "random"], default="grid",
                   help="grid: every combination of the lists; random: --n-tasks samples")
    g.add_argument("--seeds", type=ints, default=[1, 2, 3],
                   help="dist.seed values (grid) / first seed (random: seed0 + task)")
    g.add_argument("--q0-offsets", type=floats, default=[0.0],
                   help="offsets added to the plant's q_start[1..6] (rad; Table 2: 0.8); "
                   "write --q0-offsets=-0.05,0.05 for a leading minus")
    g.add_argument("--tp", type=floats, default=[5.0], help="plan.Tp values (s)")
    g.add_argument("--tc", type=floats, default=[2.5], help="ctrl.Tc values (s)")
    g.add_argument("--ctrl-m", type=floats, default=[0.3], help="ctrl.m values")
    g.add_argument("--n-tasks", type=int, default=None,
                   help="random: number of samples (default 16); grid: keep the first N")
    g.add_argument("--rng-seed", type=int, default=12345, help="random mode's sampler seed")
    g = p.add_argument_group("simulation")
    g.add_argument("--t-end", type=float, default=15.0, help="horizon (s, default 15)")
    g.add_argument("--h", type=float, default=1e-3, help="communication step (s)")
    g.add_argument("--dist-amp", type=float, default=20.0, help="dist.amp (rad/s2, default 20)")
    g.add_argument("--solver", type=int, default=1, help="plant solver (1 Euler, the paper's)")
    g.add_argument("--zoh-comp", choices=["false", "true"], default="false", help="ctrl.zoh_comp")
    g.add_argument("--plant", type=kv, action="append", default=[], metavar="NAME=V",
                   help="extra plant parameter (repeatable)")
    g.add_argument("--ctrl", type=kv, action="append", default=[], metavar="NAME=V",
                   help="extra controller parameter (repeatable)")
    g.add_argument("--fmus", type=Path, default=ROOT / "target" / "fmu",
                   help="folder with the two .fmu (default target/fmu)")
    g = p.add_argument_group("dask")
    g.add_argument("--scheduler", default=None,
                   help="address of a running scheduler (tcp://host:8786); default: a LocalCluster")
    g.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    g.add_argument("--threads", action="store_true",
                   help="LocalCluster with thread workers in this process (default: processes)")
    g.add_argument("--ship", choices=["bytes", "path"], default="bytes",
                   help="send the FMUs as bytes (default) or as paths (shared file system)")
    g.add_argument("--no-progress", action="store_true")
    g = p.add_argument_group("output")
    g.add_argument("--out", type=Path, default=ROOT / "out" / "sweep")
    g.add_argument("--csv", type=Path, default=None, help="table (default OUT/sweep.csv)")
    g.add_argument("--png", type=Path, default=None, help="plot (default OUT/sweep.png)")
    g.add_argument("--x", default=None, choices=["dq0", "plan.Tp", "ctrl.Tc", "ctrl.m", "seed"],
                   help="x axis of the plot (default: the first swept axis)")
    a = p.parse_args(argv)
    swept = {"plan.Tp": "--tp", "ctrl.Tc": "--tc", "ctrl.m": "--ctrl-m"}
    for n, _ in a.ctrl:
        if n in swept:
            p.error(f"--ctrl {n}=...: {n} is a sweep axis, use {swept[n]}")
    for n, _ in a.plant:
        if n == "dist.seed" or n.startswith("q_start"):
            p.error(f"--plant {n}=...: {n} is swept, use --seeds / --q0-offsets")
    a.csv = a.csv or a.out / "sweep.csv"
    a.png = a.png or a.out / "sweep.png"
    return a


def make_tasks(a) -> list:
    """The task list (deterministic in the arguments)."""
    base_plant = {"solver": a.solver, "dist.amp": a.dist_amp}
    base_plant.update(dict(a.plant))
    base_ctrl = {"ctrl.zoh_comp": 1.0 if a.zoh_comp == "true" else 0.0}
    base_ctrl.update(dict(a.ctrl))
    combos = []
    if a.mode == "grid":
        for seed, dq, tp, tc, m in itertools.product(a.seeds, a.q0_offsets, a.tp, a.tc, a.ctrl_m):
            combos.append((seed, [dq] * 6, tp, tc, m))
        if a.n_tasks is not None:
            combos = combos[: a.n_tasks]
    else:
        import numpy as np

        rng = np.random.Generator(np.random.PCG64(a.rng_seed))
        span = lambda v: (min(v), max(v))  # noqa: E731
        for i in range(16 if a.n_tasks is None else a.n_tasks):
            lo, hi = span(a.q0_offsets)
            dq = [float(x) for x in rng.uniform(lo, hi, 6)]
            tp, tc, m = (float(rng.uniform(*span(v))) for v in (a.tp, a.tc, a.ctrl_m))
            combos.append((a.seeds[0] + i, dq, tp, tc, m))
    tasks = []
    for i, (seed, dq, tp, tc, m) in enumerate(combos):
        plant = dict(base_plant, **{"dist.seed": seed})
        for j in range(6):
            plant[f"q_start[{j + 1}]"] = Q_TABLE2 + dq[j]
        ctrl = dict(base_ctrl, **{"plan.Tp": tp, "ctrl.Tc": tc, "ctrl.m": m})
        t = {"id": i, "t_end": a.t_end, "h": a.h, "plant": plant, "ctrl": ctrl,
             "seed": seed, "dq0": sum(dq) / 6.0, "plan.Tp": tp, "ctrl.Tc": tc, "ctrl.m": m}
        for j in range(6):
            t[f"dq0[{j + 1}]"] = dq[j]
        tasks.append(t)
    return tasks


def fmu_paths(a):
    pp, cp = a.fmus / f"{PLANT_ID}.fmu", a.fmus / f"{CTRL_ID}.fmu"
    for f in (pp, cp):
        if not f.is_file():
            sys.exit(f"{f} is missing: run `cargo run --release -p fmu-build -- build` first")
    return pp, cp


def _bar(done, total, failed, t0):
    w = 40
    fill = int(w * done / max(total, 1))
    el = time.perf_counter() - t0
    sys.stderr.write(f"\r  [{'#' * fill}{'.' * (w - fill)}] {done}/{total} tasks"
                     f"{f', {failed} failed' if failed else ''}  {el:6.1f} s ")
    sys.stderr.flush()


def run_sweep(a, client=None) -> list:
    """Runs the sweep on `client` (or a new one from the arguments); returns the
    rows sorted by task id."""
    from dask.distributed import Client, LocalCluster, as_completed

    tasks = make_tasks(a)
    pp, cp = fmu_paths(a)
    own = client is None
    cluster = None
    if own:
        if a.scheduler:
            client = Client(a.scheduler)
        else:
            cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1,
                                   processes=not a.threads, dashboard_address=None)
            client = Client(cluster)
    try:
        this = sys.modules[run_task.__module__]
        if run_task.__module__ != "__main__" and getattr(this, "__file__", None):
            # makes run_task (and the FMU helper it uses) importable on every worker
            client.upload_file(common.__file__)
            client.upload_file(this.__file__)
        if a.ship == "bytes":
            plant_arg, ctrl_arg = client.scatter([pp.read_bytes(), cp.read_bytes()], broadcast=True)
        else:
            plant_arg, ctrl_arg = str(pp.resolve()), str(cp.resolve())
        futures = [client.submit(run_task, t, plant_arg, ctrl_arg, key=f"sweep-task-{t['id']}",
                                 pure=False, retries=0) for t in tasks]
        rows, failed, t0 = {}, 0, time.perf_counter()
        by_key = {f.key: t for f, t in zip(futures, tasks)}
        if not a.no_progress:
            _bar(0, len(tasks), 0, t0)
        for f in as_completed(futures):
            t = by_key[f.key]
            try:
                r = f.result()
            except Exception as e:  # the worker died or could not run the task
                r = {c: t.get(c, "") for c in PARAM_COLS}
                r.update({m: math.nan for m in METRICS}, task=t["id"], steps=0, wall_s=math.nan,
                         status=f"error: {type(e).__name__}: {e}".replace("\n", " "))
            rows[t["id"]] = r
            failed += r["status"] != "ok"
            if not a.no_progress:
                _bar(len(rows), len(tasks), failed, t0)
        if not a.no_progress:
            sys.stderr.write("\n")
        return [rows[i] for i in sorted(rows)]
    finally:
        if own:
            client.close()
            if cluster is not None:
                cluster.close()


def write_csv(path: Path, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({c: (repr(r[c]) if isinstance(r[c], float) else r[c]) for c in COLUMNS})


def read_csv(path: Path):
    out = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            d = {}
            for c in COLUMNS:
                v = r[c]
                if c in ("task", "seed", "steps"):
                    d[c] = int(v)
                elif c == "status":
                    d[c] = v
                else:
                    d[c] = float(v)
            out.append(d)
    return out


def swept_axes(rows):
    return [c for c in ("dq0", "plan.Tp", "ctrl.Tc", "ctrl.m", "seed")
            if len({r[c] for r in rows}) > 1]


COMBINED_T_END = 15.0  # s, the paper's combined planning-and-tracking scenario


def runs_per_core_minute(rtf):
    """Closed-loop runs of the combined scenario (``COMBINED_T_END`` model
    seconds each) that one core completes in a minute of wall time at the
    per-task real-time factor ``rtf``."""
    return 60.0 * rtf / COMBINED_T_END


def print_summary(rows, a):
    ok = [r for r in rows if r["status"] == "ok"]
    print(f"sweep: {len(rows)} tasks ({a.mode}), t_end {a.t_end} s, h {a.h} s, plant solver "
          f"{a.solver}, ctrl.zoh_comp {a.zoh_comp}, dist.amp {a.dist_amp}; "
          f"{len(ok)} ok, {len(rows) - len(ok)} failed")
    hdr = (f"{'task':>4} {'seed':>5} {'dq0':>8} {'Tp':>6} {'Tc':>6} {'m':>6} {'pos err m':>10} "
           f"{'att err deg':>11} {'je>2Tc rad':>10} {'je max':>9} {'peak tau':>9} {'wall s':>7}  status")
    print(hdr)
    for r in rows:
        print(f"{r['task']:>4} {r['seed']:>5} {r['dq0']:>8.4f} {r['plan.Tp']:>6.3g} {r['ctrl.Tc']:>6.3g} "
              f"{r['ctrl.m']:>6.3g} {r['pos_err_final']:>10.3e} {r['att_err_final_deg']:>11.3e} "
              f"{r['joint_err_max_after_2Tc']:>10.3e} {r['joint_err_max']:>9.3e} {r['peak_tau']:>9.1f} "
              f"{r['wall_s']:>7.2f}  {r['status'][:100]}")
    if ok:
        def stat(c):
            v = sorted(r[c] for r in ok if math.isfinite(r[c]))
            if not v:
                return "n/a"
            return f"median {v[len(v) // 2]:.3e}, max {v[-1]:.3e}"
        print("over the ok tasks:")
        for c, unit in (("pos_err_final", "m"), ("att_err_final_deg", "deg"),
                        ("joint_err_max_after_2Tc", "rad"), ("peak_tau", "N m"), ("wall_s", "s")):
            print(f"  {c:26} {stat(c)} {unit}")
        tot = sum(r["wall_s"] for r in ok)
        sim = sum(r["steps"] for r in ok) * a.h
        rtf = sim / tot
        print(f"  task time {tot:.1f} s for {sim:.1f} simulated s ({rtf:.2f}x real time per task)")
        # one task runs on one core: a core-minute simulates 60 rtf model seconds
        print(f"  {runs_per_core_minute(rtf):.2f} runs of the combined {COMBINED_T_END:g} s scenario per "
              f"core-minute at this real-time factor (for sizing a Monte-Carlo study)")


def plot(path: Path, rows, x=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if r["status"] == "ok"]
    axes = swept_axes(rows)
    x = x or next((c for c in axes if c != "seed"), "seed")
    panels = [("pos_err_final", "final position error (m)"),
              ("att_err_final_deg", "final attitude error (deg)"),
              ("joint_err_max_after_2Tc", "max joint error after 2 Tc (rad)"),
              ("peak_tau", "peak |tau| (N m)")]
    fig, axs = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.8), squeeze=False)
    seeds = sorted({r["seed"] for r in ok})
    markers = "osD^v<>pPX*h"
    for ax, (c, label) in zip(axs[0], panels):
        for i, s in enumerate(seeds):
            pts = [(r[x], r[c]) for r in ok if r["seed"] == s and math.isfinite(r[c]) and r[c] > 0]
            if pts:
                xs, ys = zip(*pts)
                ax.plot(xs, ys, linestyle="none", marker=markers[i % len(markers)],
                        label=f"seed {s}" if len(seeds) <= 12 else None, alpha=0.8)
        if c != "peak_tau":
            ax.set_yscale("log")
        else:
            ax.ticklabel_format(axis="y", useOffset=False, style="plain")
        ax.set_xlabel(x)
        ax.set_title(label, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    if 1 < len(seeds) <= 12:
        axs[0][0].legend(fontsize=7)
    failed = len(rows) - len(ok)
    fig.suptitle(f"closed-loop sweep: {len(ok)} ok" + (f", {failed} failed" if failed else ""),
                 fontsize=11)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    a = parse_args(argv)
    t0 = time.perf_counter()
    rows = run_sweep(a)
    print_summary(rows, a)
    write_csv(a.csv, rows)
    plot(a.png, rows, a.x)
    print(f"wrote {a.csv} and {a.png} ({time.perf_counter() - t0:.1f} s in all)")
    return 0 if all(r["status"] == "ok" for r in rows) else 1


if __name__ == "__main__":
    # run as the module `sweep_dask` (not __main__), so the workers import the
    # task function from the uploaded file instead of unpickling a copy
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import sweep_dask

    sys.exit(sweep_dask.main())
