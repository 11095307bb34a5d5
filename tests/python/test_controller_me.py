"""The controller, ExplicitTimeController, as a discrete-time Model Exchange
FMU under fmpy: both archives (FMI 2.0 and 3.0) validate with both
interfaces and declare no continuous states and discrete outputs; fed the
same measured inputs at every sample, the Model Exchange controller's
outputs equal the Co-Simulation controller's bit for bit; and the closed
loop of the two Model Exchange FMUs in a small host
(``examples/closed_loop_me.py``: CVode, relative tolerance 1e-10, between
the controller's time events) follows the Co-Simulation closed loop with
the plant at ``solver = 3``, ``tol = 1e-10`` to 1e-6 rad in ``q`` at every
sample instant over 3 s of the combined scenario.

Measured (printed with ``pytest -s``): see ``docs/coupling.md``, "Model
Exchange"."""

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from closed_loop_fmpy import TAU
from closed_loop_me import Q, run_me_loop
from closed_loop_fmpy import run_loop
from common import CONTRACT, CTRL_ID, MEASURED, PLANT_ID, RECORDED_CONTROLLER, Slave
from project import FMU_DIR, fmu3_path

CTRL = FMU_DIR / f"{CTRL_ID}.fmu"
CTRL3 = fmu3_path(CTRL_ID)


@pytest.fixture(scope="module")
def controller():
    if not CTRL.is_file():
        pytest.fail(f"{CTRL} is missing: run `cargo run --release -p fmu-build -- build` first")
    return str(CTRL)


@pytest.mark.parametrize("which", ["fmi2", "fmi3"])
def test_both_archives_validate_with_both_interfaces(controller, which):
    path = controller if which == "fmi2" else str(CTRL3)
    assert validate_fmu(path) == []
    md = read_model_description(path, validate=True)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier
    assert md.numberOfContinuousStates == 0 and md.numberOfEventIndicators == 0
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert outputs and all(v.variability == "discrete" for v in outputs)


def _controller_outputs_side_by_side(t_end, ctrl_params):
    """The Co-Simulation loop of ``run_loop`` (plant and controller as
    Co-Simulation, Gauss-Seidel) with a Model Exchange controller beside
    the CS one: at every sample instant it gets the same measured inputs
    and contract and does its event iteration; both controllers' recorded
    outputs, rows per sample."""
    plant = Slave(PLANT_ID, "plant")
    cs = Slave(CTRL_ID, "cs")
    me = Slave(CTRL_ID, "me", model_exchange=True)
    try:
        p_meas, p_tau, p_int = plant.buffer(MEASURED), plant.buffer(TAU), plant.int_buffer(CONTRACT)
        c_bufs = [(c, c.buffer(MEASURED), c.int_buffer(CONTRACT), c.buffer(RECORDED_CONTROLLER)) for c in (cs, me)]
        cs_tau = cs.buffer(TAU)
        plant.initialize(0.0, t_end, {})
        plant.exit_initialization()
        plant.read(p_meas)
        plant.read_int(p_int)
        for c, meas, ints, _ in c_bufs:
            c.initialize(0.0, t_end, ctrl_params)
            c.write(meas, p_meas)
            c.write_int(ints, p_int)
            c.exit_initialization()
        n = int(round(t_end / 1e-3))
        rows = {"cs": [], "me": []}
        next_times = []
        for k in range(n + 1):
            t = k * 1e-3
            plant.read(p_meas)
            plant.read_int(p_int)
            if k > 0:
                # the discrete contract inputs are set in Event Mode only
                me.fmu.setTime(t)
                me.fmu.enterEventMode()
            for c, meas, ints, _ in c_bufs:
                c.write(meas, p_meas)
                c.write_int(ints, p_int)
            info = me.fmu.newDiscreteStates()
            next_times.append(info[5] if info[4] else None)
            cs.read(cs_tau)
            plant.write(p_tau, cs_tau)
            for (c, _, _, rec), key in zip(c_bufs, ("cs", "me")):
                c.read(rec)
                rows[key].append(rec.view.copy())
            me.fmu.enterContinuousTimeMode()
            if k == n:
                break
            plant.do_step(t, 1e-3)
            cs.do_step(t, 1e-3)
    finally:
        for c in (me, cs, plant):
            c.close()
    return np.array(rows["cs"]), np.array(rows["me"]), next_times


@pytest.mark.parametrize("delay", [1, 3])
def test_model_exchange_outputs_equal_co_simulation_bit_for_bit(controller, delay):
    """ctrl.delay = off (1) and auto (3, the default: a Gauss-Seidel master
    sets the inputs first, so nothing is predicted under CS either)."""
    cs, me, next_times = _controller_outputs_side_by_side(0.5, {"ctrl.delay": delay})
    assert cs.shape == me.shape == (501, len(RECORDED_CONTROLLER))
    differ = np.argwhere(cs != me)
    assert differ.size == 0, f"first difference at sample {differ[0][0]}, {RECORDED_CONTROLLER[differ[0][1]]}"
    # the time events: t0 + (k + 1) Ts from the integer sample count
    assert next_times == [(k + 1) * 1e-3 for k in range(501)]
    tau = cs[:, :6]
    assert np.ptp(tau, axis=0).max() > 1.0, "the torque must change over the run"


def test_model_exchange_closed_loop_follows_co_simulation():
    me = run_me_loop(3.0)
    cs = run_loop(3.0, 1e-3, {"solver": 3, "tol": 1e-10}, {})
    cs_q = np.stack([cs[n] for n in Q], axis=1)
    assert len(me.t) == len(cs_q) == 3001
    assert np.max(np.abs(me.t - cs["time"])) <= 1e-12
    dq = np.abs(me.q - cs_q).max()
    moved = np.ptp(cs_q, axis=0).max()
    print(f"ME vs CS closed loop over 3 s: max |q| difference {dq:.3g} rad (q moves {moved:.3g} rad); "
          f"CVode {me.steps} steps, {me.rhs} right-hand sides, {me.jac} Jacobians")
    assert moved > 0.1
    assert dq <= 1e-6


@pytest.mark.parametrize("solver", ["Euler", "CVode"])
def test_fmpy_drives_the_controller_alone_through_its_time_events(controller, solver):
    """fmpy's own Model Exchange host, with its fixed-step solver (which stops
    at each nextEventTime) and with CVode (which sets no stop time and so
    evaluates past nextEventTime before it handles the event): the outputs
    are constant between the sample instants and change at them (recorded
    before and after each event); the FMI 3.0 archive gives the FMI 2.0
    one's values."""
    from fmpy import simulate_fmu

    common = dict(fmi_type="ModelExchange", solver=solver, step_size=2.5e-4, stop_time=0.01,
                  output_interval=2.5e-4)
    two = simulate_fmu(controller, output=["qd_d[1]", "qd_d[4]"], **common)
    three = simulate_fmu(str(CTRL3), output=["qd_d"], **common)
    t = two["time"]
    events = np.flatnonzero(np.diff(t) == 0)  # a sample instant: recorded twice
    assert np.allclose(t[events], np.arange(1, len(events) + 1) * 1e-3, rtol=0, atol=1e-15)
    assert len(events) == 10  # 1 ms .. 10 ms (the last at the stop time)
    v = two["qd_d[4]"]
    changes = np.flatnonzero(np.diff(v) != 0)
    assert set(changes) <= set(events) and len(changes) >= 5
    assert np.array_equal(three["qd_d"][:, 0], two["qd_d[1]"])
    assert np.array_equal(three["qd_d"][:, 3], v)
