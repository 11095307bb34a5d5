"""The FMI 3.0 Co-Simulation archives (target/fmu/fmi3/*.fmu) seen from
fmpy: they simulate, they give the same bits as the FMI 2.0 archives of the
same binary (stand-alone and in the closed loop, also against the Rust
runner), they are deterministic, their FMU state round-trips, and their
errors reach the FMI 3.0 logger callback naming the variable.

The FMI 3.0 form of a description: the FMI 2.0 scalars ``q[1]..q[6]`` are
the array ``q`` (value reference of ``q[1]``), Real is Float64, Integer is
Int32, Enumeration is set through fmi3SetInt64, Boolean is C bool; ``time``
is an extra independent variable; no event mode."""

from __future__ import annotations

import re
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave, fmi3Error

from project import FMU_DIR, run_fmu_build

from common import COLUMNS, CONTRACT, MEASURED, RECORDED_CONTROLLER, RECORDED_PLANT, vector_names

PLANT = "ContinuumSpaceRobot"
CTRL = "ExplicitTimeController"
FMU3_DIR = FMU_DIR / "fmi3"
TAU = vector_names("tau", 6)
#: what every message of a call that returns fmi3Error ends with
ERROR_STATE_NEXT3 = (
    "the instance is now in the error state; go on with fmi3SetFMUState "
    "(a state saved earlier), fmi3Reset, or fmi3FreeInstance"
)


def fmu3_path(model: str) -> Path:
    return FMU3_DIR / f"{model}.fmu"


def fmu2_path(model: str) -> Path:
    return FMU_DIR / f"{model}.fmu"


@pytest.fixture(scope="module", autouse=True)
def built():
    """Both archives of both models (built if one is missing)."""
    paths = [fmu3_path(m) for m in (PLANT, CTRL)] + [fmu2_path(m) for m in (PLANT, CTRL)]
    if not all(p.is_file() for p in paths):
        run_fmu_build("build")
    for p in paths:
        assert p.is_file(), f"{p} is missing after `fmu-build build`"


_UNPACKED: dict = {}


def unpacked(path: Path, tmp_root: Path):
    """(model description, unzip directory) of an archive, extracted once per module."""
    key = str(path)
    if key not in _UNPACKED:
        d = tmp_root / f"{path.parent.name}-{path.stem}"
        _UNPACKED[key] = (read_model_description(str(path)), extract(str(path), unzipdir=str(d)))
    return _UNPACKED[key]


@pytest.fixture(scope="module")
def unzip_root(tmp_path_factory):
    return tmp_path_factory.mktemp("unzipped")


def bits(a) -> np.ndarray:
    """The IEEE 754 bit patterns of float64 values (NaN payloads and -0.0 kept)."""
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


def assert_same_bits(a, b, what=""):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    assert a.shape == b.shape, (what, a.shape, b.shape)
    differ = bits(a) != bits(b)
    if differ.any():
        i = np.unravel_index(np.argmax(differ), a.shape)
        pytest.fail(f"{what}: {int(differ.sum())} values differ in their bits, first at {i}: {a[i]!r} vs {b[i]!r}")


def grouped(scalar_names) -> list[tuple[str, int]]:
    """FMI 2.0 names ``x[1]..x[n], y, ...`` as FMI 3.0 (name, length):
    ``[("x", n), ("y", 1), ...]`` (consecutive elements of one base form one array)."""
    out: list[tuple[str, int]] = []
    for n in scalar_names:
        m = re.fullmatch(r"(.+)\[(\d+)\]", n)
        if m:
            base, k = m.group(1), int(m.group(2))
            if out and out[-1][0] == base and k == out[-1][1] + 1:
                out[-1] = (base, k)
                continue
            assert k == 1, n
            out.append((base, 1))
        else:
            out.append((n, 1))
    return out


class LogRecorder3:
    """An FMI 3.0 logMessage callback (given to FMU3Slave.instantiate) that
    records (status, category, message) as text."""

    def __init__(self):
        self.messages: list[tuple[int, str, str]] = []
        messages = self.messages

        def log(env, status, category, message):
            messages.append((status, category.decode("utf-8", "replace"), message.decode("utf-8", "replace")))

        self.callback = log

    def errors(self) -> list[str]:
        return [m for s, _, m in self.messages if s >= fmi3Error]


class Slave3:
    """One FMI 3.0 co-simulation instance through fmpy's FMU3Slave, with
    variables by FMI 3.0 name (arrays as one variable), each set through
    its own type's setter."""

    def __init__(self, model: str, name: str, unzip_root: Path, **instantiate):
        md, unzipdir = unpacked(fmu3_path(model), unzip_root)
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU3Slave(
            guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name
        )
        self.log = LogRecorder3()
        self.fmu.instantiate(visible=False, loggingOn=False, logMessage=self.log.callback, **instantiate)
        self.initialized = False

    def size(self, name: str) -> int:
        v = self.vars[name]
        n = 1
        for d in v.dimensions:
            n *= int(d.start)
        return n

    def vrs(self, names) -> list[int]:
        return [self.vars[n].valueReference for n in names]

    def set(self, name: str, value) -> None:
        v = self.vars[name]
        vals = list(np.atleast_1d(value))
        if v.type == "Float64":
            self.fmu.setFloat64([v.valueReference], [float(x) for x in vals])
        elif v.type == "Int32":
            self.fmu.setInt32([v.valueReference], [int(x) for x in vals])
        elif v.type == "Enumeration":
            self.fmu.setInt64([v.valueReference], [int(x) for x in vals])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [float(x) != 0.0 for x in vals])
        else:
            raise TypeError(f"{name}: {v.type}")

    def get(self, names) -> np.ndarray:
        """Float64 values of ``names`` (arrays flattened, in order)."""
        n = sum(self.size(x) for x in names)
        return np.array(self.fmu.getFloat64(self.vrs(names), n))

    def get_int32(self, names) -> list[int]:
        return self.fmu.getInt32(self.vrs(names), sum(self.size(x) for x in names))

    def initialize(self, t0: float, t_end: float, params: dict) -> None:
        """enterInitializationMode (no tolerance, stop time given), then the parameters."""
        self.fmu.enterInitializationMode(tolerance=None, startTime=t0, stopTime=t_end)
        for k, v in params.items():
            self.set(k, v)

    def exit_initialization(self) -> None:
        self.fmu.exitInitializationMode()
        self.initialized = True

    def do_step(self, t: float, h: float) -> None:
        self.fmu.doStep(t, h)

    def close(self) -> None:
        try:
            if self.initialized:
                self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


class Slave2:
    """The same interface over the FMI 2.0 archive (fmpy's FMU2Slave); names
    are FMI 3.0 names, expanded to the scalars ``x[1]..x[n]``."""

    def __init__(self, model: str, name: str, unzip_root: Path):
        md, unzipdir = unpacked(fmu2_path(model), unzip_root)
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name
        )
        self.fmu.instantiate(visible=False, loggingOn=False)
        self.initialized = False

    def scalars(self, name: str) -> list[str]:
        if name in self.vars:
            return [name]
        out = []
        while f"{name}[{len(out) + 1}]" in self.vars:
            out.append(f"{name}[{len(out) + 1}]")
        assert out, f"no variable {name}"
        return out

    def vrs(self, names) -> list[int]:
        return [self.vars[s].valueReference for n in names for s in self.scalars(n)]

    def set(self, name: str, value) -> None:
        vals = list(np.atleast_1d(value))
        sc = self.scalars(name)
        assert len(sc) == len(vals), (name, len(vals))
        t = self.vars[sc[0]].type
        vr = [self.vars[s].valueReference for s in sc]
        if t == "Real":
            self.fmu.setReal(vr, [float(x) for x in vals])
        elif t in ("Integer", "Enumeration"):
            self.fmu.setInteger(vr, [int(x) for x in vals])
        elif t == "Boolean":
            self.fmu.setBoolean(vr, [float(x) != 0.0 for x in vals])
        else:
            raise TypeError(f"{name}: {t}")

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal(self.vrs(names)))

    def get_int32(self, names) -> list[int]:
        return self.fmu.getInteger(self.vrs(names))

    def initialize(self, t0: float, t_end: float, params: dict) -> None:
        """setupExperiment (no tolerance, stop time given), enterInitializationMode, parameters."""
        self.fmu.setupExperiment(tolerance=None, startTime=t0, stopTime=t_end)
        self.fmu.enterInitializationMode()
        for k, v in params.items():
            self.set(k, v)

    def exit_initialization(self) -> None:
        self.fmu.exitInitializationMode()
        self.initialized = True

    def do_step(self, t: float, h: float) -> None:
        self.fmu.doStep(t, h)

    def close(self) -> None:
        try:
            if self.initialized:
                self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


def fmi3_param_name(name: str):
    """``q_start[3]`` -> (``q_start``, 2); ``der(state.x[2])`` -> (``der(state.x)``, 1);
    ``solver`` -> (``solver``, None)."""
    m = re.fullmatch(r"der\((.+)\[(\d+)\]\)", name)
    if m:
        return (f"der({m.group(1)})", int(m.group(2)) - 1)
    m = re.fullmatch(r"(.+)\[(\d+)\]", name)
    return (m.group(1), int(m.group(2)) - 1) if m else (name, None)


def set_params(slave, params: dict) -> None:
    """Parameters given by FMI 2.0 name (``q_start[2]``) on either slave:
    array elements are merged into the whole array (its start values for
    the elements not given) and set in one call."""
    arrays: dict[str, np.ndarray] = {}
    for k, v in params.items():
        base, i = fmi3_param_name(k)
        if i is None:
            slave.set(k, v)
            continue
        if base not in arrays:
            arrays[base] = start_values(base)
        arrays[base][i] = float(v)
    for base, vals in arrays.items():
        slave.set(base, vals)


def start_values(base: str) -> np.ndarray:
    for model in (PLANT, CTRL):
        md = read_model_description(str(fmu3_path(model)))
        for v in md.modelVariables:
            if v.name == base:
                return np.array([float(x) for x in str(v.start).split()])
    raise KeyError(base)


# ---------------------------------------------------------------------------
# The closed loop driver: the sequence of examples/closed_loop_fmpy.py and of
# the Rust runner (fmu-build/src/cosim.rs, Coupled::start / exchange / step),
# over either slave class.

MEASURED3 = [n for n, _ in grouped(MEASURED)]
REC_PLANT3 = [n for n, _ in grouped(RECORDED_PLANT)]
REC_CTRL3 = [n for n, _ in grouped(RECORDED_CONTROLLER)]


def gauss_seidel_loop(slave_class, unzip_root, t_end, h, plant_params=None, ctrl_params=None):
    """(rows, 1 + plant + controller columns) recorded at every point, the
    columns of the Rust runner's CSV (``common.COLUMNS``).

    Initialization: plant enter / parameters / exit; controller enter /
    parameters, the plant's measured outputs and contract set as its inputs,
    exit. Then for k = 0..n: plant outputs -> controller inputs (Float64
    arrays, then the Int32 contract), controller ``tau`` -> plant, record,
    doStep(t_k, h) on the plant, then on the controller."""
    plant = slave_class(PLANT, "plant", unzip_root)
    ctrl = slave_class(CTRL, "controller", unzip_root)
    try:
        plant.initialize(0.0, t_end, {})
        set_params(plant, plant_params or {})
        plant.exit_initialization()
        ctrl.initialize(0.0, t_end, {})
        set_params(ctrl, ctrl_params or {})
        p_meas, c_meas = plant.vrs(MEASURED3), ctrl.vrs(MEASURED3)
        p_int, c_int = plant.vrs(CONTRACT), ctrl.vrs(CONTRACT)
        p_tau, c_tau = plant.vrs(["tau"]), ctrl.vrs(["tau"])
        is3 = isinstance(plant, Slave3)
        nm = len(MEASURED)

        def exchange():
            if is3:
                m = plant.fmu.getFloat64(p_meas, nm)
                ctrl.fmu.setFloat64(c_meas, m)
                c = plant.fmu.getInt32(p_int, len(CONTRACT))
                ctrl.fmu.setInt32(c_int, c)
                tau = ctrl.fmu.getFloat64(c_tau, 6)
                plant.fmu.setFloat64(p_tau, tau)
            else:
                m = plant.fmu.getReal(p_meas)
                ctrl.fmu.setReal(c_meas, m)
                c = plant.fmu.getInteger(p_int)
                ctrl.fmu.setInteger(c_int, c)
                tau = ctrl.fmu.getReal(c_tau)
                plant.fmu.setReal(p_tau, tau)

        if is3:
            ctrl.fmu.setFloat64(c_meas, plant.fmu.getFloat64(p_meas, nm))
            ctrl.fmu.setInt32(c_int, plant.fmu.getInt32(p_int, len(CONTRACT)))
        else:
            ctrl.fmu.setReal(c_meas, plant.fmu.getReal(p_meas))
            ctrl.fmu.setInteger(c_int, plant.fmu.getInteger(p_int))
        ctrl.exit_initialization()

        n = int(round(t_end / h))
        rows = np.empty((n + 1, len(COLUMNS)))
        for k in range(n + 1):
            t = k * h
            exchange()
            rows[k, 0] = t
            rows[k, 1 : 1 + len(RECORDED_PLANT)] = plant.get(REC_PLANT3)
            rows[k, 1 + len(RECORDED_PLANT) :] = ctrl.get(REC_CTRL3)
            if k == n:
                break
            plant.do_step(t, h)
            ctrl.do_step(t, h)
        return rows
    finally:
        ctrl.close()
        plant.close()


@pytest.fixture(scope="module")
def step_size():
    """The communication step: ctrl.Ts (start) = the DefaultExperiment's stepSize."""
    md = read_model_description(str(fmu3_path(CTRL)))
    ts = float(next(v.start for v in md.modelVariables if v.name == "ctrl.Ts"))
    assert md.defaultExperiment.stepSize is not None
    assert float(md.defaultExperiment.stepSize) == ts
    return ts


LOOP_T = 1.5


@pytest.fixture(scope="module")
def loops(unzip_root, step_size):
    """The default combined scenario (FMU defaults) over LOOP_T s through both standards."""
    return {
        "3.0": gauss_seidel_loop(Slave3, unzip_root, LOOP_T, step_size),
        "2.0": gauss_seidel_loop(Slave2, unzip_root, LOOP_T, step_size),
    }


# ---------------------------------------------------------------------------
# simulate_fmu


def test_description_is_fmi3():
    for m in (PLANT, CTRL):
        md = read_model_description(str(fmu3_path(m)), validate=True)
        assert md.fmiVersion == "3.0"
        assert md.coSimulation is not None
        # both also implement Model Exchange (test_model_exchange.py, test_controller_me.py)
        assert md.modelExchange is not None
        names = {v.name: v for v in md.modelVariables}
        assert names["time"].causality == "independent"
        assert not any("[" in n for n in names), [n for n in names if "[" in n]
        md2 = read_model_description(str(fmu2_path(m)))
        # every FMI 2.0 scalar is one FMI 3.0 variable or an element of one, same value reference
        for v in md2.modelVariables:
            base, i = fmi3_param_name(v.name)
            w = names[base]
            assert w.valueReference + (i or 0) == v.valueReference, v.name


@pytest.mark.parametrize(
    "model, start_values, arrays",
    [
        (PLANT, {}, {"q": 6, "qd": 6, "base.quat": 4, "K": None}),
        # Enumeration solver (rk4; explicit Euler diverges open loop off the
        # balanced start), Boolean zero_momentum, an array start, disturbance
        (PLANT, {"solver": 2, "zero_momentum": False, "dist.amp": 5.0, "dist.seed": 2,
                 "q_start": [0.8, 0.8, 0.8, 0.8, 0.8, 0.85]},
         {"q": 6, "ee.r": 3}),
        (CTRL, {}, {"tau": 6, "q_d": 6, "ee_d.quat": 4, "err.pos": None}),
        # Enumerations plan.method / ctrl.method, Boolean ctrl.zoh_comp
        (CTRL, {"plan.method": 3, "ctrl.method": 2, "ctrl.zoh_comp": False}, {"tau": 6, "s": 6}),
    ],
)
def test_simulate_fmu(model, start_values, arrays):
    res = simulate_fmu(str(fmu3_path(model)), stop_time=0.3, start_values=start_values)
    assert len(res) == 301  # DefaultExperiment stepSize 1 ms
    assert res["time"][0] == 0.0 and abs(res["time"][-1] - 0.3) < 1e-12
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name])), name
    for name, n in arrays.items():
        shape = res[name].shape
        assert shape == ((len(res),) if n is None else (len(res), n)), (name, shape)
    if model == PLANT:
        quat = res["base.quat"] if "base.quat" in res.dtype.names else None
        if quat is not None:
            assert np.allclose((quat**2).sum(axis=1), 1.0, atol=1e-12)


def test_simulate_fmu_parameters_take_effect():
    """The Enumeration and Boolean start values reach the FMU: the results
    differ from the defaults (and equal the FMI 2.0 archive's)."""
    base = simulate_fmu(str(fmu3_path(PLANT)), stop_time=0.2, output=["q"])
    sv = {"solver": 2, "zero_momentum": False, "q_start": [0.8, 0.8, 0.8, 0.8, 0.8, 0.85]}
    changed = simulate_fmu(str(fmu3_path(PLANT)), stop_time=0.2, output=["q"], start_values=sv)
    assert not np.array_equal(base["q"], changed["q"])
    sv2 = {"solver": 2, "zero_momentum": False, **{f"q_start[{i}]": v for i, v in enumerate(sv["q_start"], 1)}}
    two = simulate_fmu(str(fmu2_path(PLANT)), stop_time=0.2, output=vector_names("q", 6), start_values=sv2)
    assert_same_bits(changed["q"], np.stack([two[f"q[{i}]"] for i in range(1, 7)], axis=1), "q, FMI 3.0 vs 2.0")


# ---------------------------------------------------------------------------
# FMI 3.0 vs FMI 2.0, stand-alone


def standalone(slave_class, model, unzip_root, params, inputs, t_end, h, outputs):
    """One FMU alone: parameters, then ``inputs(t)`` (FMI 3.0 name -> values)
    set at every communication point before the step; ``outputs`` recorded
    after initialization and after each step."""
    s = slave_class(model, "alone", unzip_root)
    try:
        s.initialize(0.0, t_end, {})
        set_params(s, params)
        for k, v in inputs(0.0).items():
            s.set(k, v)
        s.exit_initialization()
        n = int(round(t_end / h))
        rows = [s.get(outputs)]
        for k in range(n):
            t = k * h
            for name, v in inputs(t).items():
                s.set(name, v)
            s.do_step(t, h)
            rows.append(s.get(outputs))
        return np.array(rows)
    finally:
        s.close()


PLANT_OUT3 = ["q", "qd", "qdd", "base.r", "base.quat", "base.euler", "base.v", "base.w", "ee.r", "ee.quat",
              "ee.v", "ee.w", "P", "L", "com", "K", "U"]
CTRL_OUT3 = ["tau", "q_d", "qd_d", "qdd_d", "ee_d.r", "ee_d.quat", "e_pose", "s", "err.pos", "err.att"]


def plant_torque(t):
    k = 7429.333333333333 / 0.8  # the start value of tau[2]: k * theta_start
    r = 1.0 - np.cos(np.pi * t)
    tau = [0.05 * r, k * (0.8 + 0.02 * r), -0.1 * r, k * (0.8 + 0.03 * r), 0.02 * r, k * 0.8]
    return {"tau": tau, "d": [0.0, 0.01 * np.sin(t), 0.0, 0.0, 0.0, 0.0]}


@pytest.mark.parametrize(
    "params",
    [{}, {"solver": 2, "zero_momentum": False, "dist.amp": 3.0, "dist.seed": 4, "q_start[6]": 0.9},
     {"solver": 3, "dist.amp": 1.0}],
    ids=["defaults", "rk4-disturbance-start", "dormand-prince"],
)
def test_plant_alone_bit_identical(unzip_root, step_size, params):
    out3 = standalone(Slave3, PLANT, unzip_root, params, plant_torque, 0.4, step_size, PLANT_OUT3)
    out2 = standalone(Slave2, PLANT, unzip_root, params, plant_torque, 0.4, step_size, PLANT_OUT3)
    assert np.isfinite(out3).all()
    assert out3.shape == (401, sum(Slave3(PLANT, "n", unzip_root).size(n) for n in PLANT_OUT3))
    assert_same_bits(out3, out2, "plant outputs, FMI 3.0 vs FMI 2.0")
    # and the motion is not trivial
    assert np.ptp(out3[:, :6], axis=0).max() > 1e-4


def test_element_k_of_q_is_scalar_q_k(unzip_root):
    """Element k of the array q (one fmi3GetFloat64 on q's value
    reference, nValues 6) is the scalar q[k] of FMI 2.0, also read one at a
    time through the element's own value reference."""
    s3, s2 = Slave3(PLANT, "a", unzip_root), Slave2(PLANT, "b", unzip_root)
    try:
        for s in (s3, s2):
            s.initialize(0.0, 1.0, {})
            set_params(s, {"q_start[1]": 0.3, "q_start[4]": 0.7})
            s.exit_initialization()
            s.set("tau", plant_torque(0.5)["tau"])
            s.do_step(0.0, 1e-3)
        q3 = s3.fmu.getFloat64([s3.vars["q"].valueReference], 6)
        for k in range(1, 7):
            (q2k,) = s2.fmu.getReal([s2.vars[f"q[{k}]"].valueReference])
            assert struct.pack("<d", q3[k - 1]) == struct.pack("<d", q2k), k
    finally:
        s3.close()
        s2.close()


def measured_inputs(unzip_root):
    """The plant's measured outputs at its default start (FMI 2.0 archive)."""
    p = Slave2(PLANT, "fk", unzip_root)
    try:
        p.initialize(0.0, 1.0, {})
        p.exit_initialization()
        vals = p.get(MEASURED3)
        contract = p.get_int32(CONTRACT)
    finally:
        p.close()
    out, i = {}, 0
    for name, n in grouped(MEASURED):
        out[name] = list(vals[i : i + n])
        i += n
    out.update(dict(zip(CONTRACT, contract)))
    return out


@pytest.mark.parametrize(
    "params",
    [{}, {"plan.feedback": 0, "plan.method": 5, "ctrl.method": 3, "ctrl.zoh_comp": 0}],
    ids=["defaults", "own-model-pt-ft"],
)
def test_controller_alone_bit_identical(unzip_root, step_size, params):
    fixed = measured_inputs(unzip_root)
    out3 = standalone(Slave3, CTRL, unzip_root, params, lambda t: fixed, 0.5, step_size, CTRL_OUT3)
    out2 = standalone(Slave2, CTRL, unzip_root, params, lambda t: fixed, 0.5, step_size, CTRL_OUT3)
    assert np.isfinite(out3).all()
    assert_same_bits(out3, out2, "controller outputs, FMI 3.0 vs FMI 2.0")
    assert np.ptp(out3[:, :6], axis=0).max() > 0.0  # tau moves


# ---------------------------------------------------------------------------
# The closed loop


def test_closed_loop_fmi3_equals_fmi2(loops):
    a, b = loops["3.0"], loops["2.0"]
    assert a.shape == (int(round(LOOP_T / 1e-3)) + 1, len(COLUMNS))
    assert np.isfinite(a).all()
    assert_same_bits(a, b, "closed loop, FMI 3.0 vs FMI 2.0")
    # the arm moves and the controller works
    q = a[:, 1:7]
    assert np.ptp(q, axis=0).max() > 1e-3


def test_closed_loop_fmi3_equals_rust_runner(loops, tmp_path):
    """`fmu-build loop` (the Rust runner over the FMI 2.0 archives, FMU
    defaults) writes every value in shortest round-trip form: the same bits."""
    csv = tmp_path / "rust.csv"
    run_fmu_build("loop", "--t-end", LOOP_T, "--csv", csv)
    with open(csv) as f:
        header = f.readline().strip().split(",")
    rust = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    assert header == COLUMNS
    assert_same_bits(loops["3.0"], rust, "closed loop, FMI 3.0 (fmpy) vs Rust runner (FMI 2.0)")


# ---------------------------------------------------------------------------
# Determinism and FMU state


def test_two_fmi3_runs_bit_identical(loops, unzip_root, step_size):
    again = gauss_seidel_loop(Slave3, unzip_root, 0.3, step_size)
    assert_same_bits(again, loops["3.0"][: again.shape[0]], "second FMI 3.0 run (prefix)")


@pytest.mark.parametrize("model", [PLANT, CTRL])
def test_fmu_state_continuation(unzip_root, step_size, model):
    """getFMUState after 100 steps; 100 more steps recorded; setFMUState
    back and the same 100 steps: the same bits. The serialized state,
    deserialized into a fresh instance (initialized the same way), continues
    with the same bits as well, and the serialization is reproducible."""
    h = step_size
    outs = PLANT_OUT3 if model == PLANT else CTRL_OUT3
    fixed = measured_inputs(unzip_root) if model == CTRL else None
    inputs = plant_torque if model == PLANT else (lambda t: fixed)

    def fresh(name):
        s = Slave3(model, name, unzip_root)
        s.initialize(0.0, 1.0, {})
        for k, v in inputs(0.0).items():
            s.set(k, v)
        s.exit_initialization()
        return s

    def run(s, k0, k1):
        rows = []
        for k in range(k0, k1):
            t = k * h
            for name, v in inputs(t).items():
                s.set(name, v)
            s.do_step(t, h)
            rows.append(s.get(outs))
        return np.array(rows)

    s = fresh("original")
    other = fresh("copy")
    try:
        run(s, 0, 100)
        state = s.fmu.getFMUState()
        first = run(s, 100, 200)
        s.fmu.setFMUState(state)
        again = run(s, 100, 200)
        assert_same_bits(first, again, f"{model}: continuation after setFMUState")
        blob = s.fmu.serializeFMUState(state)
        assert blob == s.fmu.serializeFMUState(state)
        s.fmu.freeFMUState(state)
        restored = other.fmu.deserializeFMUState(blob)
        other.fmu.setFMUState(restored)
        (t_restored,) = other.fmu.getFloat64([other.vars["time"].valueReference])
        assert abs(t_restored - 100 * h) < 1e-12, t_restored
        third = run(other, 100, 200)
        other.fmu.freeFMUState(restored)
        assert_same_bits(first, third, f"{model}: continuation after deserializeFMUState in another instance")
    finally:
        s.close()
        other.close()


# ---------------------------------------------------------------------------
# Errors as fmpy sees them


def in_init(model, unzip_root, name="errors"):
    s = Slave3(model, name, unzip_root)
    s.fmu.enterInitializationMode(startTime=0.0)
    return s


def expect_error(s, call, *args):
    with pytest.raises(FMICallException) as e:
        call(*args)
    assert e.value.status == fmi3Error
    errors = s.log.errors()
    assert len(errors) == 1, s.log.messages
    msg = errors[0]
    assert msg.endswith(ERROR_STATE_NEXT3), msg
    s.log.messages.clear()
    return msg


def test_nan_into_float64_input(unzip_root):
    s = in_init(PLANT, unzip_root)
    try:
        vr = s.vars["tau"].valueReference
        msg = expect_error(s, s.fmu.setFloat64, [vr], [0.0, 0.0, float("nan"), 0.0, 0.0, 0.0])
        assert msg.startswith("fmi3SetFloat64: value NaN of variable 'tau[3]'"), msg
        assert "nothing was set" in msg
    finally:
        s.fmu.freeInstance()
    # an array input of the controller after initialization (step mode)
    c = Slave3(CTRL, "nan-ctrl", unzip_root)
    try:
        c.fmu.enterInitializationMode(startTime=0.0)
        c.fmu.exitInitializationMode()
        vr = c.vars["ee.r"].valueReference
        msg = expect_error(c, c.fmu.setFloat64, [vr], [1.0, float("inf"), 0.5])
        assert "'ee.r[2]'" in msg and "not finite" in msg, msg
    finally:
        c.fmu.freeInstance()


@pytest.mark.parametrize(
    "model, name, setter, value, start",
    [
        (PLANT, "tol", "setFloat64", [1e300], "fmi3SetFloat64: parameter tol = 1e300 must be in (0, 1)"),
        (PLANT, "solver", "setInt64", [7], "fmi3SetInt64: parameter solver = 7 must be one of 1 (euler)"),
        (CTRL, "ctrl.m", "setFloat64", [0.7], "fmi3SetFloat64: parameter ctrl.m = 0.7 must be in (0, 0.5)"),
        (CTRL, "plan.method", "setInt64", [0], "fmi3SetInt64: parameter plan.method = 0 must be one of"),
    ],
)
def test_out_of_range_parameter(unzip_root, model, name, setter, value, start):
    s = in_init(model, unzip_root)
    try:
        msg = expect_error(s, getattr(s.fmu, setter), [s.vars[name].valueReference], value)
        assert msg.startswith(start), msg
    finally:
        s.fmu.freeInstance()


def test_wrong_type_setter(unzip_root):
    """An Enumeration through fmi3SetInt32 (FMI 3.0: Int64) is refused, naming it."""
    s = in_init(PLANT, unzip_root)
    try:
        msg = expect_error(s, s.fmu.setInt32, [s.vars["solver"].valueReference], [2])
        assert "'solver'" in msg and "Enumeration" in msg and "Int32" in msg, msg
    finally:
        s.fmu.freeInstance()


@pytest.mark.parametrize("n_values", [5, 7, 0])
def test_wrong_n_values(unzip_root, n_values):
    """nValues must count every element of the arrays addressed."""
    from fmpy.fmi3 import fmi3Float64, fmi3ValueReference

    s = in_init(PLANT, unzip_root)
    try:
        vr = (fmi3ValueReference * 1)(s.vars["tau"].valueReference)
        vals = (fmi3Float64 * 7)(*([1.0] * 7))
        msg = expect_error(s, s.fmu.fmi3SetFloat64, s.fmu.component, vr, 1, vals, n_values)
        assert msg.startswith(f"fmi3SetFloat64: nValues = {n_values}, but the value references address 6 values"), msg
        s.fmu.reset()
        s.fmu.enterInitializationMode(startTime=0.0)
        s.fmu.exitInitializationMode()
        out = (fmi3Float64 * 7)()
        vr = (fmi3ValueReference * 1)(s.vars["q"].valueReference)
        msg = expect_error(s, s.fmu.fmi3GetFloat64, s.fmu.component, vr, 1, out, n_values)
        assert msg.startswith(f"fmi3GetFloat64: nValues = {n_values}"), msg
    finally:
        s.fmu.freeInstance()


def test_event_mode_used_is_refused(unzip_root):
    """hasEventMode="false": fmi3InstantiateCoSimulation(eventModeUsed =
    true) returns NULL (fmpy raises) and says why through the logger."""
    md, unzipdir = unpacked(fmu3_path(PLANT), unzip_root)
    assert md.coSimulation.hasEventMode in (False, None)
    log = LogRecorder3()
    f = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=PLANT, instanceName="events")
    with pytest.raises(Exception, match="Failed to instantiate FMU"):
        f.instantiate(logMessage=log.callback, eventModeUsed=True)
    assert f.component is None or not f.component
    errors = log.errors()
    assert len(errors) == 1, log.messages
    assert errors[0].startswith("fmi3InstantiateCoSimulation: eventModeUsed = true"), errors[0]
    assert 'hasEventMode="false"' in errors[0]
    f.freeLibrary()
    # with eventModeUsed = false the same call succeeds
    g = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=PLANT, instanceName="no-events")
    g.instantiate(logMessage=log.callback, eventModeUsed=False)
    g.freeInstance()


def test_logger_text_is_not_escaped(unzip_root):
    """FMI 3.0 messages are plain text (no printf escapes, unlike FMI 2.0's
    ``%%`` and ``##``): the caller's ``%`` and ``#`` arrive as given."""
    s = Slave3(PLANT, "escape", unzip_root)
    try:
        cat = "100%_#r1#_%s"
        msg = expect_error(s, s.fmu.setDebugLogging, True, [cat])
        assert msg.startswith(f'fmi3SetDebugLogging: unknown log category "{cat}"'), msg
    finally:
        s.fmu.reset()
        s.fmu.freeInstance()


def test_do_step_at_wrong_time(unzip_root):
    s = Slave3(PLANT, "time", unzip_root)
    try:
        s.fmu.enterInitializationMode(startTime=0.0)
        s.fmu.exitInitializationMode()
        msg = expect_error(s, s.fmu.doStep, 0.5, 1e-3)
        assert msg.startswith("fmi3DoStep: currentCommunicationPoint 0.5 is not the end of the previous step 0"), msg
    finally:
        s.fmu.freeInstance()


if __name__ == "__main__":
    sys.exit(subprocess.call([sys.executable, "-m", "pytest", __file__, "-q"]))
