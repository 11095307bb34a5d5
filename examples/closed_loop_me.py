#!/usr/bin/env python3
"""The closed loop of the paper's Figure 7 with both FMUs as Model Exchange
(``fmpy.fmi2.FMU2Model``), in a small host of its own: the controller is a
discrete-time FMU whose event iterations sample, the plant's 19 continuous
states are integrated by CVode (``fmpy.sundials``, BDF with a dense Newton
solver) between the controller's time events.

* plant and controller: instantiate, setupExperiment(startTime = 0, stopTime
  = t_end), enterInitializationMode, parameters, and the controller's
  measured inputs and contract from the plant, as in ``closed_loop_fmpy.py``;
  exitInitializationMode puts both in Event Mode at t = 0;
* at each sample instant t_k (the controller's nextEventTime, t_0 = 0): the
  plant's measured outputs and contract set on the controller, its event
  iteration (fmi2NewDiscreteStates: samples them and computes ``tau``),
  ``tau`` set on the plant, the plant's event iteration; record;
* then both enter Continuous-Time Mode and CVode integrates the plant with
  ``tau`` held from t_k to t_(k+1) (stop time t_(k+1): no evaluation past
  it; re-initialized at each event, since ``tau`` jumps there), both get
  fmi2SetTime(t_(k+1)), the plant fmi2CompletedIntegratorStep, and both
  enter Event Mode.

This is the Co-Simulation loop's Gauss-Seidel order (``run_loop``: measured
outputs first, then ``tau``): the controller samples the same quantities at
the same instants, and its torque at each sample equals the Co-Simulation
controller's for the same inputs bit for bit; only the plant's integration
(CVode here, the plant's own integrator there) differs.

    python examples/closed_loop_me.py --t-end 3    # ME vs CS: q difference and real-time factors
    python examples/closed_loop_me.py --t-end 2 --plant-only   # the plant alone: CVode's work

prints the largest difference in ``q`` at the sample instants from the
Co-Simulation loop with the plant at ``solver = 3``, ``tol = 1e-10``, CVode's
statistics, and the real-time factors of the ME loop, of that CS loop and of
the CS loop with the plant's default integrator (all through fmpy).
"""

from __future__ import annotations

import argparse
import ctypes
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import CONTRACT, CTRL_ID, MEASURED, PLANT_ID, Slave, parse_assignments, vector_names  # noqa: E402

TAU = vector_names("tau", 6)
Q = vector_names("q", 6)


class _NoInput:
    """The ``input`` of ``fmpy.sundials.CVodeSolver``: the host sets the inputs itself."""

    @staticmethod
    def apply(_t):
        return None


def _cvode_functions():
    """CVode functions ``fmpy.sundials`` loads but does not bind: the stop
    time and the statistics."""
    from fmpy.sundials.libraries import sundials_cvode

    def bind(name, *args):
        f = getattr(sundials_cvode, name)
        f.argtypes = [ctypes.c_void_p, *args]
        f.restype = ctypes.c_int
        return f

    long_p = ctypes.POINTER(ctypes.c_long)
    return {
        "stop": bind("CVodeSetStopTime", ctypes.c_double),
        "steps": bind("CVodeGetNumSteps", long_p),
        "rhs": bind("CVodeGetNumRhsEvals", long_p),
        "jac": bind("CVodeGetNumJacEvals", long_p),
    }


class MeResult:
    """``t`` (sample instants), ``q`` (rows x 6, the plant's ``q`` there),
    ``tau`` (the controller's torque from each sample), ``wall`` (s of the
    loop), CVode's ``steps``, ``rhs`` and ``jac`` counts (summed over the
    intervals)."""

    def __init__(self, t, q, tau, wall, t_end, stats):
        self.t, self.q, self.tau, self.wall, self.t_end = t, q, tau, wall, t_end
        self.steps, self.rhs, self.jac = stats

    @property
    def rtf(self):
        return self.t_end / self.wall if self.wall > 0 else float("inf")


def run_me_loop(t_end, plant_params=None, ctrl_params=None, rtol=1e-10):
    """Runs the two Model Exchange FMUs for ``t_end`` seconds (module
    docstring); returns a ``MeResult``. ``plant_params`` / ``ctrl_params``:
    ``{name: value}`` set in Initialization Mode."""
    from fmpy.sundials import CVodeSolver

    cv = _cvode_functions()
    plant = Slave(PLANT_ID, "plant", model_exchange=True)
    ctrl = Slave(CTRL_ID, "controller", model_exchange=True)
    try:
        p_meas, c_meas = plant.buffer(MEASURED), ctrl.buffer(MEASURED)
        c_tau, p_tau = ctrl.buffer(TAU), plant.buffer(TAU)
        p_int, c_int = plant.int_buffer(CONTRACT), ctrl.int_buffer(CONTRACT)
        p_q = plant.buffer(Q)
        plant.initialize(0.0, t_end, dict(plant_params or {}))
        plant.exit_initialization()
        ctrl.initialize(0.0, t_end, dict(ctrl_params or {}))
        plant.read(p_meas)
        ctrl.write(c_meas, p_meas)
        plant.read_int(p_int)
        ctrl.write_int(c_int, p_int)
        ctrl.exit_initialization()

        pm, cm = plant.fmu, ctrl.fmu
        nx = plant.md.numberOfContinuousStates
        n_est = int(round(t_end / 1e-3)) + 2
        ts, qs, taus = [], np.empty((n_est, 6)), np.empty((n_est, 6))
        solver = None
        stats = [0, 0, 0]
        counter = ctypes.c_long(0)
        t, k = 0.0, 0
        start = time.perf_counter()
        while True:
            # event iteration at the sample instant t: plant -> controller -> plant
            plant.read(p_meas)
            ctrl.write(c_meas, p_meas)
            plant.read_int(p_int)
            ctrl.write_int(c_int, p_int)
            _, _, _, _, defined, t_next = cm.newDiscreteStates()
            ctrl.read(c_tau)
            plant.write(p_tau, c_tau)
            pm.newDiscreteStates()
            plant.read(p_q)
            if k >= len(qs):
                qs, taus = np.resize(qs, (2 * k, 6)), np.resize(taus, (2 * k, 6))
            ts.append(t)
            qs[k], taus[k] = p_q.view, c_tau.view
            k += 1
            if not defined:
                raise RuntimeError("the controller announced no time event")
            if t_next > t_end * (1 + 1e-12):
                break
            pm.enterContinuousTimeMode()
            cm.enterContinuousTimeMode()
            if solver is None:
                solver = CVodeSolver(
                    nx=nx, nz=0, get_x=pm.getContinuousStates, set_x=pm.setContinuousStates,
                    get_dx=pm.getDerivatives, get_z=pm.getEventIndicators,
                    get_nominals=pm.getNominalsOfContinuousStates, set_time=pm.setTime,
                    input=_NoInput(), startTime=t, relativeTolerance=rtol, maxNumSteps=100000,
                )
            else:
                solver.reset(t)
            cv["stop"](solver.cvode_mem, t_next)
            _, _, t_ret = solver.step(t, t_next)
            if abs(t_ret - t_next) > 1e-12 * max(1.0, abs(t_next)):
                raise RuntimeError(f"CVode stopped at {t_ret}, not at the event {t_next}")
            for i, name in enumerate(("steps", "rhs", "jac")):
                # counted since the last CVodeReInit: summed over the intervals
                cv[name](solver.cvode_mem, ctypes.byref(counter))
                stats[i] += counter.value
            t = t_next
            pm.setTime(t)
            cm.setTime(t)
            pm.completedIntegratorStep()
            pm.enterEventMode()
            cm.enterEventMode()
        wall = time.perf_counter() - start
    finally:
        ctrl.close()
        plant.close()
    return MeResult(np.array(ts), qs[:k], taus[:k], wall, t_end, stats)


def run_me_plant(t_end, dtau2=30.0, rtol=1e-10):
    """The plant alone as Model Exchange from its start with ``tau[2]`` held
    ``dtau2`` N m above its start value, integrated by CVode (one interval,
    no events) to ``t_end``; returns CVode's ``(steps, rhs, jac)`` counts and
    the wall time (s)."""
    from fmpy.sundials import CVodeSolver

    cv = _cvode_functions()
    plant = Slave(PLANT_ID, "plant", model_exchange=True)
    try:
        tau = plant.buffer(TAU)
        plant.initialize(0.0, t_end, {})
        plant.read(tau)
        tau.view[1] += dtau2
        plant.write(tau, tau)
        plant.exit_initialization()
        pm = plant.fmu
        pm.newDiscreteStates()
        pm.enterContinuousTimeMode()
        solver = CVodeSolver(
            nx=plant.md.numberOfContinuousStates, nz=0, get_x=pm.getContinuousStates,
            set_x=pm.setContinuousStates, get_dx=pm.getDerivatives, get_z=pm.getEventIndicators,
            get_nominals=pm.getNominalsOfContinuousStates, set_time=pm.setTime,
            input=_NoInput(), startTime=0.0, relativeTolerance=rtol, maxNumSteps=10**7,
        )
        start = time.perf_counter()
        t, n = 0.0, int(round(t_end / 1e-2))
        for k in range(1, n + 1):
            _, _, t = solver.step(t, k * t_end / n)
            pm.completedIntegratorStep()
        wall = time.perf_counter() - start
        counter, stats = ctypes.c_long(0), []
        for name in ("steps", "rhs", "jac"):
            cv[name](solver.cvode_mem, ctypes.byref(counter))
            stats.append(counter.value)
    finally:
        plant.close()
    return stats, wall


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t-end", type=float, default=3.0, help="horizon (s), default 3")
    ap.add_argument("--rtol", type=float, default=1e-10, help="CVode's relative tolerance")
    ap.add_argument("--plant", action="append", metavar="NAME=VALUE", help="plant parameter (repeatable)")
    ap.add_argument("--ctrl", action="append", metavar="NAME=VALUE", help="controller parameter (repeatable)")
    ap.add_argument("--plant-only", action="store_true",
                    help="the plant alone, tau[2] held 30 N m above its start: CVode's work and the real-time factor")
    a = ap.parse_args(argv)
    if a.plant_only:
        (steps, rhs, jac), wall = run_me_plant(a.t_end, rtol=a.rtol)
        print(f"plant alone as ME, tau[2] + 30 N m, {a.t_end:g} s, CVode rtol {a.rtol:g}: {steps} steps, "
              f"{rhs} right-hand sides, {jac} Jacobians; real-time factor {a.t_end / wall:.3g}x")
        return 0
    from closed_loop_fmpy import run_loop

    plant_params, ctrl_params = parse_assignments(a.plant), parse_assignments(a.ctrl)
    me = run_me_loop(a.t_end, plant_params, ctrl_params, a.rtol)
    cs_plant = {"solver": 3, "tol": 1e-10, **plant_params}
    cs = run_loop(a.t_end, 1e-3, cs_plant, ctrl_params)
    cs_q = np.stack([cs[n] for n in Q], axis=1)
    if len(cs_q) != len(me.q) or np.max(np.abs(cs["time"] - me.t)) > 1e-12:
        raise RuntimeError(f"{len(me.q)} ME samples, {len(cs_q)} CS points: not the same instants")
    dq = np.abs(me.q - cs_q).max(axis=1)
    k = int(np.argmax(dq))
    print(f"ME closed loop (CVode, rtol {a.rtol:g}) vs CS closed loop (plant solver = 3, tol = 1e-10), "
          f"{len(me.t)} sample instants over {a.t_end:g} s:")
    print(f"  max |q_ME - q_CS| = {dq[k]:.3g} rad (at t = {me.t[k]:.3f} s); q moves {np.ptp(cs_q, axis=0).max():.3g} rad")
    print(f"  CVode: {me.steps} steps, {me.rhs} right-hand sides, {me.jac} Jacobians")
    default = run_loop(a.t_end, 1e-3, plant_params, ctrl_params)
    print(f"  real-time factor: ME {me.rtf:.3g}x ({me.wall:.2f} s wall), CS {cs.rtf:.3g}x ({cs.wall:.2f} s wall); "
          f"CS with the plant's default integrator {default.rtf:.3g}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
