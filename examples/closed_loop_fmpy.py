#!/usr/bin/env python3
"""The closed loop of the paper's Figure 7 (ContinuumSpaceRobot plant +
ExplicitTimeController) through ``fmpy.fmi2.FMU2Slave``, in exactly the
sequence of the Rust runner (``run_loop`` in ``fmu-build/src/cosim.rs``):

* plant: instantiate, setupExperiment(startTime = 0, stopTime = t_end, no
  tolerance), enterInitializationMode, parameters, exitInitializationMode;
* controller: the same, but the plant's measured outputs (``q, qd, base.r,
  base.quat, base.v, base.w, ee.r, ee.quat``) and its Integer parameter
  contract (``contract.*``) are set as its inputs of the same names before
  its exitInitializationMode (they fix the task's start);
* for k = 0..n (t_k = k h, n = round(t_end / h)): read the plant's measured
  outputs and contract, set them on the controller, read the controller's
  ``tau``, set it on the plant, record, then doStep(t_k, h) on the plant and
  on the controller (not after the last point).

The recorded columns are the Rust CSV's: ``time``, then
``cosim::recorded_plant()``, then ``cosim::recorded_controller()``.

    python examples/closed_loop_fmpy.py --t-end 15 --plant solver=1 \\
        --ctrl ctrl.zoh_comp=false --csv out.csv
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import (  # noqa: E402
    CONTRACT,
    CTRL_ID,
    MEASURED,
    PLANT_ID,
    RECORDED_CONTROLLER,
    RECORDED_PLANT,
    Slave,
    parse_assignments,
    print_summary,
    vector_names,
)

TAU = vector_names("tau", 6)


class LoopResult:
    """Recorded run: ``names`` (columns), ``data`` (rows x columns),
    ``result[name]`` a column; ``wall`` seconds of the stepping loop."""

    def __init__(self, names, data, wall, steps, t_end):
        self.names = list(names)
        self.data = data
        self.wall = wall
        self.steps = steps
        self.t_end = t_end
        self._index = {n: i for i, n in enumerate(self.names)}

    def __getitem__(self, name):
        return self.data[:, self._index[name]]

    def __contains__(self, name):
        return name in self._index

    def as_dict(self):
        return {n: self.data[:, i] for i, n in enumerate(self.names)}

    @property
    def rtf(self):
        return self.t_end / self.wall if self.wall > 0 else float("inf")

    def write_csv(self, path):
        """CSV with a header line (numbers with 17 significant digits: exact)."""
        np.savetxt(path, self.data, delimiter=",", header=",".join(self.names), comments="", fmt="%.17g")


def run_loop(
    t_end,
    h=1e-3,
    plant_params=None,
    ctrl_params=None,
    record_every=1,
    ctrl_init_inputs=None,
    extra_controller=(),
    extra_plant=(),
):
    """Runs plant + controller for ``t_end`` seconds in communication steps ``h``.

    ``plant_params`` / ``ctrl_params``: ``{name: value}`` set in
    initialization mode (Integer / Boolean converted as the Rust runner does).
    ``record_every``: record every n-th point (and the last).
    ``ctrl_init_inputs``: optional ``{name: value}`` set on the controller
    after the plant's measured outputs and before its exitInitializationMode
    (to initialize the planner from another state than the measured one;
    empty by default, which is the Rust runner's sequence).
    ``extra_controller`` / ``extra_plant``: further Real outputs recorded
    after the standard columns.
    """
    plant_params = dict(plant_params or {})
    ctrl_params = dict(ctrl_params or {})
    plant = Slave(PLANT_ID, "plant")
    ctrl = Slave(CTRL_ID, "controller")
    try:
        p_meas, c_meas = plant.buffer(MEASURED), ctrl.buffer(MEASURED)
        c_tau, p_tau = ctrl.buffer(TAU), plant.buffer(TAU)
        p_int, c_int = plant.int_buffer(CONTRACT), ctrl.int_buffer(CONTRACT)
        rec_p = RECORDED_PLANT + list(extra_plant)
        rec_c = RECORDED_CONTROLLER + list(extra_controller)
        p_rec, c_rec = plant.buffer(rec_p), ctrl.buffer(rec_c)
        names = ["time"] + RECORDED_PLANT + RECORDED_CONTROLLER + list(extra_plant) + list(extra_controller)
        np_, nc_ = len(RECORDED_PLANT), len(RECORDED_CONTROLLER)
        ep = len(extra_plant)

        plant.initialize(0.0, t_end, plant_params)
        plant.exit_initialization()
        ctrl.initialize(0.0, t_end, ctrl_params)
        plant.read(p_meas)
        ctrl.write(c_meas, p_meas)
        plant.read_int(p_int)
        ctrl.write_int(c_int, p_int)
        for k, v in (ctrl_init_inputs or {}).items():
            ctrl.set(k, v)
        ctrl.exit_initialization()

        n = int(round(t_end / h))
        every = max(int(record_every), 1)
        n_rows = n // every + 1 + (1 if n % every else 0)
        data = np.empty((n_rows, len(names)))
        row = 0
        pv, cv = p_rec.view, c_rec.view
        start = time.perf_counter()
        for k in range(n + 1):
            t = k * h
            plant.read(p_meas)
            ctrl.write(c_meas, p_meas)
            plant.read_int(p_int)
            ctrl.write_int(c_int, p_int)
            ctrl.read(c_tau)
            plant.write(p_tau, c_tau)
            if k % every == 0 or k == n:
                plant.read(p_rec)
                ctrl.read(c_rec)
                r = data[row]
                r[0] = t
                r[1 : 1 + np_] = pv[:np_]
                r[1 + np_ : 1 + np_ + nc_] = cv[:nc_]
                r[1 + np_ + nc_ : 1 + np_ + nc_ + ep] = pv[np_:]
                r[1 + np_ + nc_ + ep :] = cv[nc_:]
                row += 1
            if k == n:
                break
            plant.do_step(t, h)
            ctrl.do_step(t, h)
        wall = time.perf_counter() - start
    finally:
        ctrl.close()
        plant.close()
    return LoopResult(names, data[:row], wall, n, t_end)


def measured_at(q_start, plant_params=None):
    """The plant's measured outputs (``MEASURED``, by name) right after
    initialization at joint angles ``q_start`` (a number or 6 values): the
    plant FMU used as a forward-kinematics evaluator (base at rest at the
    origin, zero momentum, unless ``plant_params`` say otherwise)."""
    q = [float(q_start)] * 6 if np.isscalar(q_start) else [float(v) for v in q_start]
    params = dict(plant_params or {})
    params.update({f"q_start[{i + 1}]": v for i, v in enumerate(q)})
    plant = Slave(PLANT_ID, "fk")
    try:
        plant.initialize(0.0, 1.0, params)
        plant.exit_initialization()
        b = plant.buffer(MEASURED)
        plant.read(b)
        return dict(zip(MEASURED, b.view.tolist()))
    finally:
        plant.close()


PLANNER_RECORDED = (
    vector_names("q_d", 6)
    + vector_names("qd_d", 6)
    + vector_names("qdd_d", 6)
    + vector_names("ee_d.r", 3)
    + vector_names("ee_d.quat", 4)
    + vector_names("e_pose", 6)
    + ["err.pos", "err.att"]
)


def run_planner(t_end, h=1e-3, ctrl_params=None, inputs=None, record_every=1):
    """The controller FMU alone: setupExperiment(0, t_end), initialization
    mode, parameters, ``inputs`` (``{name: value}``, e.g. ``measured_at(0.83)``;
    unset inputs keep their start values), exitInitializationMode, then
    doStep(t_k, h) for k = 0..n-1 with the inputs unchanged; records
    ``time`` + ``PLANNER_RECORDED`` at every ``record_every``-th point and the
    last. With ``plan.feedback = 0`` the planner integrates its own model, so
    the inputs only fix the start (Section 7.1); the model's end-effector
    position is ``ee_d.r + e_pose[1..3]``."""
    ctrl = Slave(CTRL_ID, "planner")
    try:
        ctrl.initialize(0.0, t_end, dict(ctrl_params or {}))
        for k, v in (inputs or {}).items():
            ctrl.set(k, v)
        ctrl.exit_initialization()
        rec = ctrl.buffer(PLANNER_RECORDED)
        n = int(round(t_end / h))
        every = max(int(record_every), 1)
        n_rows = n // every + 1 + (1 if n % every else 0)
        data = np.empty((n_rows, 1 + len(PLANNER_RECORDED)))
        row = 0
        start = time.perf_counter()
        for k in range(n + 1):
            t = k * h
            if k % every == 0 or k == n:
                ctrl.read(rec)
                data[row, 0] = t
                data[row, 1:] = rec.view
                row += 1
            if k == n:
                break
            ctrl.do_step(t, h)
        wall = time.perf_counter() - start
    finally:
        ctrl.close()
    return LoopResult(["time"] + PLANNER_RECORDED, data[:row], wall, n, t_end)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--t-end", type=float, default=15.0, help="horizon (s), default 15")
    ap.add_argument("--h", type=float, default=1e-3, help="communication step (s), default 1e-3")
    ap.add_argument("--record-every", type=int, default=1)
    ap.add_argument("--plant", action="append", metavar="NAME=VALUE", help="plant parameter (repeatable)")
    ap.add_argument("--ctrl", action="append", metavar="NAME=VALUE", help="controller parameter (repeatable)")
    ap.add_argument("--csv", type=Path, help="write the trajectory CSV here")
    a = ap.parse_args(argv)
    r = run_loop(
        a.t_end,
        a.h,
        parse_assignments(a.plant),
        parse_assignments(a.ctrl),
        a.record_every,
    )
    print_summary(r.as_dict(), a.t_end, r.wall, r.steps)
    if a.csv:
        r.write_csv(a.csv)
        print(f"wrote {a.csv}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
