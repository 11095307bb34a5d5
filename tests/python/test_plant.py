"""The ContinuumSpaceRobot plant FMU through fmpy: the default experiment,
the physics at the C ABI (forward kinematics at t = 0, momentum and centre
of mass under torque), misuse (each an error status plus a logged message,
never a crash, and recovery), FMU state rollback and serialization bit for
bit, two independent instances in one process, and malformed states.

Every comparison is against physics or exact bit equality; the inputs are
deterministic (the disturbance is a counter-based hash of the seed)."""

import math
import struct
from ctypes import addressof, c_void_p, create_string_buffer

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException

from project import FMU_DIR, run_fmu_build
import common
from fmu_log import ERROR_STATE_NEXT, FMI2_ERROR

ID = "ContinuumSpaceRobot"
H = 1e-3
K_STIFF = 1.05e11 * 3.98e-8 / 0.45  # E Ixx / l


@pytest.fixture(scope="module")
def plant_fmu():
    """The built plant .fmu (built by fmu-build if missing)."""
    path = FMU_DIR / f"{ID}.fmu"
    if not path.is_file():
        run_fmu_build("build")
    assert path.is_file(), f"{path} is missing after `fmu-build build`"
    return path


@pytest.fixture(scope="module")
def plant(plant_fmu, tmp_path_factory):
    """(model description, unzip directory) of the plant FMU."""
    md = read_model_description(plant_fmu)
    unzipdir = extract(plant_fmu, unzipdir=tmp_path_factory.mktemp("plant"))
    return md, unzipdir


class Slave(common.Slave):
    """The plant through the project's FMU helper, its messages recorded by a
    plain logger callback (``self.log``, owned as long as the instance
    lives), with the plant tests' shortcuts."""

    def __init__(self, plant, name="plant"):
        super().__init__(plant, name, record=True)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.outputs = [v.valueReference for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.messages = self.log.messages  # (status, category, text)

    def vrs(self, name, n):
        return [self.vr[f"{name}[{i}]"] for i in range(1, n + 1)]

    def init(self, **params):
        """setupExperiment (start 0, no stop time), the parameters, exitInitializationMode."""
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in params.items():
            self.set(name, value)
        self.fmu.exitInitializationMode()
        return self

    def get(self, vrs):
        return self.fmu.getReal(vrs)

    def all_outputs(self):
        return self.fmu.getReal(self.outputs)

    def step(self, t, torque):
        self.fmu.setReal(self.vrs("tau", 6), torque(t))
        self.fmu.doStep(t, H)

    def run(self, t0, n, torque, record=False):
        """n steps of H from t0; the outputs after each step if record."""
        out = []
        for i in range(n):
            self.step(t0 + i * H, torque)
            if record:
                out.append(self.all_outputs())
        return out

    def errors(self):
        return [m for m in self.messages if m[0] == FMI2_ERROR]

    def close(self):
        self.fmu.freeInstance()


def smooth(t):
    """Same as smooth() in tests/plant_model.rs: holding torques k*0.8 on the
    theta joints plus 10 sin(f t) N m, 0.02 sin(f t) N m on phi, f = 1 + 0.3 j."""
    u = []
    for j in range(6):
        f = 1.0 + 0.3 * j
        u.append(K_STIFF * 0.8 + 10.0 * math.sin(f * t) if j % 2 == 1 else 0.02 * math.sin(f * t))
    return u


def other(t):
    """A different torque for the second instance: holding minus 7 sin(2 t)."""
    return [0.0 if j % 2 == 0 else K_STIFF * 0.8 - 7.0 * math.sin(2.0 * t + j) for j in range(6)]


def bits(values):
    """Exact bit patterns of a list (or list of lists) of doubles."""
    return struct.pack(f"<{len(values)}d", *values) if values and not isinstance(values[0], list) \
        else b"".join(bits(v) for v in values)


def expect_error(slave, call, *args):
    """`call(*args)` fails with fmi2Error and logs an error message."""
    before = len(slave.errors())
    with pytest.raises(FMICallException) as e:
        call(*args)
    assert e.value.status == FMI2_ERROR, f"{e.value.function}: status {e.value.status}"
    new = slave.errors()[before:]
    assert new, f"{e.value.function} returned fmi2Error without a log message: {slave.messages}"
    for _, _, m in new:
        assert m.endswith(ERROR_STATE_NEXT), f"the message does not say how to go on: {m!r}"
    return e.value, new


# ---------------------------------------------------------------- default experiment


def test_simulate_fmu_default_experiment_is_finite(plant_fmu):
    names = ["q[2]", "q[4]", "q[6]", "ee.r[1]", "K", "U", "P[1]", "L[3]"]
    # as users call it: fmpy samples at most ~1000 points, so it communicates
    # every 16 ms (the FMU splits each step into 16 RK4 steps of 1 ms)
    coarse = simulate_fmu(plant_fmu, output=names)
    # the default experiment's own step: 15000 steps of 1 ms
    fine = simulate_fmu(plant_fmu, output=names, output_interval=1e-3)
    for res, n in ((coarse, 939), (fine, 15001)):
        t = res["time"]
        assert t[0] == 0.0 and abs(t[-1] - 15.0) < 1e-9, (t[0], t[-1])
        assert len(t) == n, len(t)
        for name in names:
            assert np.all(np.isfinite(res[name])), name
        # zero torque from Table 2 at rest: the arm swings about straight; no
        # energy is created (RK4 at 1 ms dissipates a little), so each bending
        # angle stays below sqrt(2 E0 / k) = 0.8 sqrt(3)
        e = res["K"] + res["U"]
        assert e.max() <= e[0] * (1 + 1e-6), (e[0], e.max())
        assert e[-1] > 0.5 * e[0], (e[0], e[-1])
        assert abs(e[0] - 3 * 0.5 * K_STIFF * 0.8**2) < 1e-6 * e[0], e[0]
        for q in ("q[2]", "q[4]", "q[6]"):
            assert np.all((res[q] >= 0) & (res[q] <= 0.8 * math.sqrt(3) + 1e-9)), (q, res[q].max())
    # the same 1 ms RK4 steps either way: the coarse run lies on the fine one
    idx = np.rint(coarse["time"] / 1e-3).astype(int)
    for name in ("q[2]", "q[4]", "q[6]", "ee.r[1]"):
        err = np.max(np.abs(coarse[name] - fine[name][idx]))
        assert err < 1e-9, (name, err)


# ---------------------------------------------------------------- physics


def test_forward_kinematics_at_t0(plant):
    s = Slave(plant).init()
    r = s.get(s.vrs("ee.r", 3))
    quat = s.get(s.vrs("ee.quat", 4))
    assert np.max(np.abs(np.subtract(r, [1.031, 0.701, 0.880]))) < 1e-3, r
    assert np.max(np.abs(np.subtract(quat, [0.362, -0.669, 0.649, 0.000]))) < 1e-3, quat
    assert s.get(s.vrs("q", 6)) == [0.8] * 6
    s.close()


def test_momentum_and_com_under_smooth_torque(plant):
    s = Slave(plant).init()
    pl = s.vrs("P", 3) + s.vrs("L", 3)
    com = s.vrs("com", 3)
    com0 = np.array(s.get(com))
    q0 = np.array(s.get(s.vrs("q", 6)))
    pmax = cmax = 0.0
    for i in range(2000):
        s.step(i * H, smooth)
        pmax = max(pmax, np.max(np.abs(s.get(pl))))
        cmax = max(cmax, np.max(np.abs(np.array(s.get(com)) - com0)))
    moved = np.max(np.abs(np.array(s.get(s.vrs("q", 6))) - q0))
    print(f"max |P|,|L| = {pmax:e}, com drift = {cmax:e} m, joints moved {moved:e} rad")
    assert pmax < 1e-7, pmax
    assert cmax < 1e-8, cmax
    assert moved > 1e-3, moved  # the check means something only if the arm moved
    s.close()


# ---------------------------------------------------------------- misuse


def test_do_step_before_initialization(plant):
    s = Slave(plant, "early")
    _, msgs = expect_error(s, s.fmu.doStep, 0.0, H)
    assert any("fmi2DoStep" in m for _, _, m in msgs), msgs
    s.fmu.reset()
    s.init()
    s.fmu.doStep(0.0, H)
    assert np.all(np.isfinite(s.all_outputs()))
    s.close()


def test_fixed_parameter_after_initialization(plant):
    s = Slave(plant, "fixed").init()
    m0 = s.vr["base.m"]
    _, msgs = expect_error(s, s.fmu.setReal, [m0], [300.0])
    assert any("base.m" in m for _, _, m in msgs), msgs
    # nothing was changed, and fmi2Reset recovers
    assert s.get([m0]) == [240.0]
    s.fmu.reset()
    s.init()
    assert s.get([m0]) == [240.0]
    s.fmu.doStep(0.0, H)
    s.close()


def test_unknown_value_reference(plant):
    s = Slave(plant, "badvr").init()
    expect_error(s, s.fmu.getReal, [999_999])
    s.fmu.reset()
    s.init()
    expect_error(s, s.fmu.setReal, [999_999], [1.0])
    s.fmu.reset()
    s.init()
    s.fmu.doStep(0.0, H)
    s.close()


def test_nan_input_and_recovery_by_set_fmu_state(plant):
    ref = Slave(plant, "ref").init()
    ref.run(0.0, 20, smooth)
    want = ref.run(0.02, 20, smooth, record=True)
    s = Slave(plant, "nan").init()
    s.run(0.0, 20, smooth)
    saved = s.fmu.getFMUstate()
    _, msgs = expect_error(s, s.fmu.setReal, s.vrs("tau", 1), [float("nan")])
    assert any("tau[1]" in m for _, _, m in msgs), msgs
    # in the error state stepping is refused
    expect_error(s, s.fmu.doStep, 0.02, H)
    s.fmu.setFMUstate(saved)
    got = s.run(0.02, 20, smooth, record=True)
    assert bits(got) == bits(want), "after setFMUstate the run differs from the undisturbed one"
    s.fmu.freeFMUstate(saved)
    ref.close()
    s.close()


# ---------------------------------------------------------------- FMU state


def test_get_set_state_rollback_is_bit_identical(plant):
    s = Slave(plant, "rollback").init(**{"dist.amp": 20.0, "dist.seed": 3})
    s.run(0.0, 100, smooth)
    state = s.fmu.getFMUstate()
    first = s.run(0.1, 100, smooth, record=True)
    s.fmu.setFMUstate(state)
    again = s.run(0.1, 100, smooth, record=True)
    assert bits(first) == bits(again)
    # the state did move over the 100 ms (the comparison is not trivial)
    assert first[0] != first[-1]
    s.fmu.freeFMUstate(state)
    s.close()


def test_serialized_state_continues_in_a_fresh_instance(plant):
    a = Slave(plant, "source").init(**{"dist.amp": 20.0, "dist.seed": 3})
    a.run(0.0, 100, smooth)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    want = a.run(0.1, 100, smooth, record=True)

    b = Slave(plant, "fresh")  # only instantiated
    st = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(st)
    b.fmu.freeFMUstate(st)
    got = b.run(0.1, 100, smooth, record=True)
    assert bits(got) == bits(want)
    a.close()
    b.close()


def test_malformed_states_are_errors_not_crashes(plant):
    a = Slave(plant, "blob").init()
    a.run(0.0, 10, smooth)
    st = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(st)
    a.fmu.freeFMUstate(st)
    want = a.all_outputs()

    b = Slave(plant, "victim").init()
    for cut in (0, 1, 8, len(blob) // 2, len(blob) - 1):
        expect_error(b, b.fmu.deSerializeFMUstate, blob[:cut])
        b.fmu.reset()
    # one flipped byte anywhere in the middle
    bad = bytearray(blob)
    bad[len(bad) // 2] ^= 0x40
    expect_error(b, b.fmu.deSerializeFMUstate, bytes(bad))
    b.fmu.reset()
    # a pointer that is no FMU state of this library (another FMU's or garbage)
    junk = create_string_buffer(256)
    expect_error(b, b.fmu.fmi2SetFMUstate, b.fmu.component, c_void_p(addressof(junk)))
    # after all that the instance works, and the good blob still restores
    b.fmu.reset()
    st = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(st)
    b.fmu.freeFMUstate(st)
    assert bits(b.all_outputs()) == bits(want)
    a.close()
    b.close()


# ---------------------------------------------------------------- two instances


def test_two_instances_do_not_interfere(plant):
    params_b = {"dist.amp": 20.0, "dist.seed": 11, "base.m": 300.0}
    n = 150
    solo_a = Slave(plant, "soloA").init()
    want_a = solo_a.run(0.0, n, smooth, record=True)
    solo_a.close()
    solo_b = Slave(plant, "soloB").init(**params_b)
    want_b = solo_b.run(0.0, n, other, record=True)
    solo_b.close()

    a = Slave(plant, "A").init()
    b = Slave(plant, "B").init(**params_b)
    got_a, got_b = [], []
    for i in range(n):
        t = i * H
        a.step(t, smooth)
        b.step(t, other)
        got_b.append(b.all_outputs())
        got_a.append(a.all_outputs())
    assert bits(got_a) == bits(want_a)
    assert bits(got_b) == bits(want_b)
    assert want_a[-1] != want_b[-1]
    a.close()
    b.close()
