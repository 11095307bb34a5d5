"""The SSP 1.0 archive of the closed loop (written by `fmu-build build`
beside the archives, and by `fmu-build ssp` from built ones): its structure
against the normative SSP 1.0 XSD (shipped with fmpy), the Figure 7 wiring,
the parameter sets (equal to the FMU defaults), determinism; and the
archive through DNV's libcosim (libcosimpy): loading, the parameter sets
being applied, and the closed loop against the Rust runner
(`fmu-build loop`).

libcosim's fixed-step algorithm is Jacobi-like: every slave steps from t_k
with the inputs transferred after the previous step, then all outputs are
transferred. The controller still steps with the plant's outputs at t_k,
but the plant steps with the `tau` the controller gives at the end of
its previous step, before the plant outputs at t_k reached it: one step of
delay in the `tau` path, which the Rust runner (Gauss-Seidel: plant outputs
-> controller -> tau -> plant) does not have. With `ctrl.delay = auto` (the
default) the controller sees that no measured input was set since its step
and predicts the state at t_k from its last sample, its robot model and the
torque held since, so the Jacobi loop follows the Gauss-Seidel one (see
PREDICTED_TOL); with `ctrl.delay = off` the delay shows (DELAY_ENVELOPE).
Both orders are emulated with fmpy, and libcosim equals the Jacobi
emulation to rounding.

libcosim runs in a subprocess: a model error inside it raises a C++
exception on a worker thread and aborts the whole process."""

import json
import math
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from project import FMU_DIR, ROOT, SSP_PATH, run_fmu_build  # noqa: E402

SSD = "SystemStructure.ssd"
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
MODELS = {"plant": "ContinuumSpaceRobot", "controller": "ExplicitTimeController"}
MEASURED = [("q", 6), ("qd", 6), ("base.r", 3), ("base.quat", 4), ("base.v", 3),
            ("base.w", 3), ("ee.r", 3), ("ee.quat", 4)]
# the parameter contract: plant Integer outputs to the controller's inputs
CONTRACT = ["contract.geometry", "contract.inertia", "contract.stiffness", "contract.theta_reg",
            "contract.integrator"]
ROBOT_SSV = "resources/RobotParameters.ssv"
T_END = 1.0  # s of closed loop compared with the Rust runner
RECORD_EVERY = 10  # steps (10 ms)

# Jacobi order with ctrl.delay = off (one step of delay on tau) against the
# Rust runner (Gauss-Seidel), FMU defaults, 1 ms steps. Measured max |difference|
# up to t = 0.1 / 0.5 / 1.0 s: end-effector position 1.4e-5 / 1.1e-3 /
# 8.0e-3 m, joint angles 3.3e-4 / 9.5e-3 / 4.9e-2 rad: the delay removes
# part of what ctrl.zoh_comp compensates (the stiffness change over the held
# step, about k h thetadot with k = 9.3e3 N m/rad), a torque bias of order
# 1 N m the tracker only partly rejects, so the difference grows like t^2..3.
# Bounds: (up to time, ee.r tolerance in m, q tolerance in rad), about 3x
# the measured envelope.
DELAY_ENVELOPE = [(0.1, 5e-5, 1e-3), (0.5, 3.5e-3, 3e-2), (1.0, 2.5e-2, 0.15)]
# Jacobi order with the default ctrl.delay = auto against the Rust runner:
# the controller's prediction integrates the same model with the plant's
# default integrator, so the loops agree far below the plant's accuracy
# (measured 2.6e-12 rad in q over T_END; 1.2e-11 rad over 3 s between the
# Rust runner's two orders, tests/controller_lazy_prediction.rs).
# Bounds (ee.r in m, q in rad): the plant's own accuracy, about 1e-6.
PREDICTED_TOL = (1e-7, 1e-6)
# libcosim against the same Jacobi order emulated with fmpy: rounding
# (measured 8e-15)
JACOBI_TOL = 1e-9
# sanity of libcosim's own run over T_END (|P|, |L| about 1e-6)
SANE_ERR_POS = 0.05  # m
SANE_MOMENTUM = 1e-4  # kg m/s and kg m2/s
COMPARED = [f"ee.r[{i}]" for i in range(1, 4)] + [f"q[{i}]" for i in range(1, 7)]


def names(base, n):
    return [f"{base}[{i}]" for i in range(1, n + 1)]


def measured():
    return [x for b, n in MEASURED for x in names(b, n)]


@pytest.fixture(scope="module")
def fmus():
    """The FMU folder with both archives and the SSP `fmu-build build` writes
    beside them (built if one is missing)."""
    if not all((FMU_DIR / f"{m}.fmu").is_file() for m in MODELS.values()) or not SSP_PATH.is_file():
        run_fmu_build("build")
    return FMU_DIR


@pytest.fixture(scope="module")
def ssp(fmus):
    """The SSP of `fmu-build build`, no separate step."""
    assert SSP_PATH.is_file(), f"{SSP_PATH} is missing after `fmu-build build`"
    return SSP_PATH


@pytest.fixture(scope="module")
def ssd_root(ssp):
    from lxml import etree

    with zipfile.ZipFile(ssp) as z:
        return etree.fromstring(z.read(SSD))


# ---------------------------------------------------------------- structure


def test_archive_layout_and_determinism(ssp, fmus, tmp_path):
    with zipfile.ZipFile(ssp) as z:
        listed = [n for n in z.namelist() if not n.endswith("/")]
        assert sorted(listed) == sorted([SSD, ROBOT_SSV] + [f"resources/{m}.fmu" for m in MODELS.values()])
        for m in MODELS.values():
            assert z.read(f"resources/{m}.fmu") == (fmus / f"{m}.fmu").read_bytes()
    # `fmu-build ssp` writes the same bytes as `build` did
    again = tmp_path / "again.ssp"
    run_fmu_build("ssp", "--fmus", fmus, "--out", again)
    assert again.read_bytes() == ssp.read_bytes()


def test_ssd_is_valid_ssp_1_0(ssd_root):
    from lxml import etree
    import fmpy.ssp.ssd as fssd

    schema = etree.XMLSchema(file=str(Path(fssd.__file__).parent / "schema" / "SystemStructureDescription.xsd"))
    assert schema.validate(ssd_root), "\n".join(str(e) for e in schema.error_log)
    assert ssd_root.tag == f"{{{NS['ssd']}}}SystemStructureDescription"
    assert ssd_root.get("version") == "1.0"


def test_fmpy_reads_the_ssp(ssp):
    from fmpy.ssp.ssd import read_ssd

    s = read_ssd(str(ssp), validate=True)
    assert [e.name for e in s.system.elements] == list(MODELS)
    assert len(s.system.connections) == len(measured()) + len(CONTRACT) + 6


def test_robot_parameter_set_is_valid_ssv_1_0(ssp):
    from lxml import etree
    import fmpy.ssp.ssd as fssd

    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read(ROBOT_SSV))
    schema = etree.XMLSchema(file=str(Path(fssd.__file__).parent / "schema" / "SystemStructureParameterValues.xsd"))
    assert schema.validate(root), "\n".join(str(e) for e in schema.error_log)

def test_components_connectors_and_figure7_connections(ssd_root):
    comps = ssd_root.findall("ssd:System/ssd:Elements/ssd:Component", NS)
    assert {c.get("name"): c.get("source") for c in comps} == {
        k: f"resources/{m}.fmu" for k, m in MODELS.items()
    }
    for c in comps:
        assert c.get("type") == "application/x-fmu-sharedlibrary"
        conns = {
            x.get("name"): (x.get("kind"), "Real" if x.find("ssc:Real", NS) is not None else
                            "Integer" if x.find("ssc:Integer", NS) is not None else None)
            for x in c.findall("ssd:Connectors/ssd:Connector", NS)
        }
        assert len(conns) == len(c.findall("ssd:Connectors/ssd:Connector", NS))
        out, inp = ("output", "input") if c.get("name") == "plant" else ("input", "output")
        want = {
            **{n: (out, "Real") for n in measured()},
            **{n: (out, "Integer") for n in CONTRACT},
            **{n: (inp, "Real") for n in names("tau", 6)},
        }
        assert conns == want
    got = {
        (x.get("startElement"), x.get("startConnector"), x.get("endElement"), x.get("endConnector"))
        for x in ssd_root.findall("ssd:System/ssd:Connections/ssd:Connection", NS)
    }
    want = {("plant", n, "controller", n) for n in measured() + CONTRACT} | {
        ("controller", n, "plant", n) for n in names("tau", 6)
    }
    assert got == want
    ex = ssd_root.find("ssd:DefaultExperiment", NS)
    assert float(ex.get("startTime")) == 0.0 and float(ex.get("stopTime")) == 15.0
    algo = ex.find("ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", NS)
    assert float(algo.get("baseStepSize")) == 1e-3


def _robot_set(ssp):
    from lxml import etree

    with zipfile.ZipFile(ssp) as z:
        return etree.fromstring(z.read(ROBOT_SSV))


def _set_values(param_set):
    got = {}
    for p in param_set.findall("ssv:Parameters/ssv:Parameter", NS):
        (val,) = list(p)
        got[p.get("name")] = (val.tag.split("}")[1], val.get("value"))
    return got


def test_parameter_sets_are_the_fmu_defaults(ssd_root, fmus, ssp):
    from fmpy import read_model_description

    robot = _set_values(_robot_set(ssp))
    mds = {k: read_model_description(str(fmus / f"{m}.fmu")) for k, m in MODELS.items()}
    both = {v.name for v in mds["plant"].modelVariables if v.causality == "parameter"} & {
        v.name for v in mds["controller"].modelVariables if v.causality == "parameter"
    }
    assert set(robot) == both and len(both) == 23, "the shared set is every parameter both FMUs have"
    for comp in ssd_root.findall("ssd:System/ssd:Elements/ssd:Component", NS):
        md = mds[comp.get("name")]
        params = {v.name: v for v in md.modelVariables if v.causality == "parameter"}
        bindings = comp.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS)
        # first the FMU's own set (the one libcosim applies), then the shared robot set
        assert [b.get("source") for b in bindings] == [None, ROBOT_SSV]
        sets = bindings[0].findall("ssd:ParameterValues/ssv:ParameterSet", NS)
        assert len(sets) == 1
        own = _set_values(sets[0])
        assert not set(own) & set(robot)
        got = {**own, **robot}
        assert set(got) == set(params), "every parameter, no other name"
        for n, (kind, lit) in got.items():
            v = params[n]
            # an Enumeration is written as the Integer value of its item
            assert kind == ("Integer" if v.type == "Enumeration" else v.type), n
            if kind == "Real":
                assert float(lit) == float(v.start), n
            elif kind == "Integer":
                assert int(lit) == int(v.start), n
            else:
                assert lit == v.start, n
    # the paper's values the scenario is about
    assert float(robot["rod.E"][1]) == 1.05e11 and float(robot["theta_reg"][1]) == 1e-3
    plant = dict(_param_values(ssd_root, "plant"))
    ctrl = dict(_param_values(ssd_root, "controller"))
    assert plant["solver"] == "4" and float(plant["h_max"]) == 1e-3
    assert all(float(plant[f"q_start[{i}]"]) == 0.8 for i in range(1, 7))
    for k, want in [("plan.Tp", 5), ("plan.m", 0.25), ("plan.ec", 3), ("ctrl.Tc", 2.5), ("ctrl.m", 0.3), ("task.T", 10)]:
        assert float(ctrl[k]) == want, k


def _param_values(root, comp):
    for c in root.findall("ssd:System/ssd:Elements/ssd:Component", NS):
        if c.get("name") == comp:
            for p in c.iter(f"{{{NS['ssv']}}}Parameter"):
                yield p.get("name"), list(p)[0].get("value")


# ------------------------------------------------------------------ libcosim


def libcosim_run(path, t_end, record_every, out_json, probe=""):
    """Runs in a subprocess: loads `path` (.ssp or a folder with
    SystemStructure.ssd), simulates to t_end and writes the recorded values."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(path))
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    var = {
        k: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for k, i in idx.items()
    }
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rec = {
        "plant": measured() + ["P[1]", "P[2]", "P[3]", "L[1]", "L[2]", "L[3]"],
        "controller": names("tau", 6) + ["err.pos", "err.att"] + names("ee_d.r", 3),
    }
    res = {"slaves": sorted(idx), "nvars": {k: len(v) for k, v in var.items()}, "time": []}
    for k in rec:
        for n in rec[k]:
            res[f"{k}.{n}"] = []
    if probe == "load":
        json.dump(res, open(out_json, "w"))
        return
    n = int(round(t_end / 1e-3))
    for step in range(1, n + 1):
        assert ex.step(1)
        if step % record_every == 0:
            res["time"].append(ex.status().current_time * 1e-9)
            for k, ns in rec.items():
                vals = obs.last_real_values(idx[k], [var[k][x] for x in ns])
                for x, v in zip(ns, vals):
                    res[f"{k}.{x}"].append(v)
    json.dump(res, open(out_json, "w"))


def run_libcosim(path, tmp_path, t_end=T_END, probe=""):
    out = tmp_path / f"libcosim{probe}.json"
    code = (
        "import sys; sys.path.insert(0, %r); import test_ssp as t; "
        "t.libcosim_run(%r, %r, %r, %r, %r)" % (str(HERE), str(path), t_end, RECORD_EVERY, str(out), probe)
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, cwd=ROOT)
    res = json.loads(out.read_text()) if p.returncode == 0 else None
    return p, res


def plant_init_mode_outputs_are_zero(fmus):
    """True while the plant returns 0 (not its initial outputs) for its
    outputs in Initialization Mode (FMI 2.0: outputs with initial="calculated"
    are initial unknowns, to be computed when fmi2GetReal asks for them)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    f = fmus / "ContinuumSpaceRobot.fmu"
    md = read_model_description(str(f))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(str(f))
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    during = s.getReal([vr["base.quat[1]"], vr["q[1]"]])
    s.exitInitializationMode()
    after = s.getReal([vr["base.quat[1]"], vr["q[1]"]])
    s.terminate()
    s.freeInstance()
    return during != after


def require_libcosim_can_initialize(fmus, ssp, tmp_path):
    """xfails (with the evidence) while the plant's Initialization Mode bug
    stops libcosim's initialization; otherwise returns."""
    if not plant_init_mode_outputs_are_zero(fmus):
        return
    p, _ = run_libcosim(ssp, tmp_path, t_end=0.002)
    assert p.returncode != 0, "libcosim initialized although the plant returns 0 in Initialization Mode"
    assert "p0 is not finite" in p.stderr, p.stderr[-2000:]
    pytest.xfail(
        "ContinuumSpaceRobot returns 0 for its outputs in Initialization Mode; libcosim "
        "propagates initial values there (its initialization iterations), so the controller "
        "exits initialization with base.quat = 0: 'planner task: p0 is not finite'"
    )


def test_libcosim_loads_the_ssp(ssp, tmp_path):
    p, res = run_libcosim(ssp, tmp_path, probe="load")
    assert p.returncode == 0, p.stderr[-3000:]
    assert res["slaves"] == ["controller", "plant"]
    assert res["nvars"]["plant"] > 100 and res["nvars"]["controller"] > 100


@pytest.fixture(scope="module")
def rust_csv(fmus, tmp_path_factory):
    out = tmp_path_factory.mktemp("rust") / "loop.csv"
    run_fmu_build("loop", "--fmus", fmus, "--t-end", T_END, "--record-every", RECORD_EVERY, "--csv", out)
    return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


def test_libcosim_applies_the_ssp_parameter_set(fmus, ssp, tmp_path):
    require_libcosim_can_initialize(fmus, ssp, tmp_path)
    d = tmp_path / "edited"
    with zipfile.ZipFile(ssp) as z:
        z.extractall(d)
    ssd = (d / SSD).read_text()
    # the plant's base starts 0.25 m off the origin: every position shifts
    old = '<ssv:Parameter name="base.r_start[1]"><ssv:Real value="0e0"/>'
    assert old in ssd
    (d / SSD).write_text(ssd.replace(old, old.replace("0e0", "2.5e-1")))
    p, res = run_libcosim(d, tmp_path, t_end=0.02)
    assert p.returncode == 0, p.stderr[-3000:]
    assert abs(res["plant.base.r[1]"][0] - 0.25) < 1e-3


def _set_integer(ssd, name, value):
    """`ssd` with the Integer value of parameter `name` replaced."""
    head = f'<ssv:Parameter name="{name}"><ssv:Integer value="'
    i = ssd.index(head) + len(head)
    return ssd[:i] + str(value) + ssd[ssd.index('"', i):]


def test_libcosim_ignores_enumeration_parameters(fmus, ssp, tmp_path):
    """libcosim does not set FMI 2.0 Enumeration parameters from an SSP
    parameter set (README, "Which archive for which tool"): with ctrl.delay =
    off and solver = rk4 in the SSD its run is the default one bit for bit,
    while fmpy with ctrl.delay = off in the same (Jacobi) order differs."""
    require_libcosim_can_initialize(fmus, ssp, tmp_path)
    t_end = 0.1
    d = tmp_path / "edited"
    with zipfile.ZipFile(ssp) as z:
        z.extractall(d)
    ssd = (d / SSD).read_text()
    edited = _set_integer(_set_integer(ssd, "ctrl.delay", DELAY_ITEMS["off"]), "solver", 2)
    assert edited != ssd
    (d / SSD).write_text(edited)
    runs = {}
    for name, path in (("default", ssp), ("edited", d)):
        (tmp_path / f"run-{name}").mkdir()
        p, res = run_libcosim(path, tmp_path / f"run-{name}", t_end=t_end)
        assert p.returncode == 0, p.stderr[-3000:]
        runs[name] = res
    for x in COMPARED:
        assert runs["edited"][f"plant.{x}"] == runs["default"][f"plant.{x}"], x
    late = emulate(fmus, t_end, "jacobi", "off")
    moved = max(np.max(np.abs(np.array(runs["edited"][f"plant.ee.r[{i}]"]) - late[f"ee.r[{i}]"]))
                for i in range(1, 4))
    print("fmpy with ctrl.delay = off vs libcosim with it in the SSD, max |d ee.r| m:", moved)
    assert moved > 1e-7, moved


def emulate(fmus, t_end, order, delay=None):
    """The closed loop with fmpy in the Gauss-Seidel order of the Rust runner
    (`order="gs"`) or in libcosim's Jacobi order (`"jacobi"`: both FMUs step,
    then outputs are exchanged, so the plant steps with the tau the controller
    gives at the end of its previous step), with the controller's
    ctrl.delay set to the item `delay` (None: its default). Records COMPARED
    every RECORD_EVERY steps after the step."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    def load(m):
        f = str(fmus / f"{m}.fmu")
        md = read_model_description(f)
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(f), modelIdentifier=m, instanceName=m)
        s.instantiate()
        return s, {v.name: v.valueReference for v in md.modelVariables}

    (p, pv), (c, cv) = load(MODELS["plant"]), load(MODELS["controller"])
    pm, cm = [pv[x] for x in measured()], [cv[x] for x in measured()]
    ptau, ctau = [pv[x] for x in names("tau", 6)], [cv[x] for x in names("tau", 6)]
    rec = [pv[x] for x in COMPARED]
    for s in (p, c):
        s.setupExperiment(startTime=0.0, stopTime=t_end)
        s.enterInitializationMode()
    if delay is not None:
        c.setInteger([cv["ctrl.delay"]], [DELAY_ITEMS[delay]])
    p.exitInitializationMode()
    c.setReal(cm, p.getReal(pm))
    c.exitInitializationMode()
    u = c.getReal(ctau)
    h, n = 1e-3, int(round(t_end / 1e-3))
    out = {"time": [], **{x: [] for x in COMPARED}}
    for k in range(n):
        c.setReal(cm, p.getReal(pm))
        if order == "gs":
            u = c.getReal(ctau)
        p.setReal(ptau, u)
        p.doStep(k * h, h)
        c.doStep(k * h, h)
        if order == "jacobi":
            u = c.getReal(ctau)  # outputs after the step, before new inputs
        if (k + 1) % RECORD_EVERY == 0:
            out["time"].append((k + 1) * h)
            for x, v in zip(COMPARED, p.getReal(rec)):
                out[x].append(v)
    for s in (p, c):
        s.terminate()
        s.freeInstance()
    return {k: np.array(v) for k, v in out.items()}


# ctrl.delay's items (the controller's Delay type)
DELAY_ITEMS = {"off": 1, "on": 2, "auto": 3}


def test_delay_items_are_the_declared_enumeration(fmus):
    from fmpy import read_model_description

    md = read_model_description(str(fmus / f"{MODELS['controller']}.fmu"))
    (t,) = [t for t in md.typeDefinitions if t.name == "Delay"]
    assert {i.name: int(i.value) for i in t.items} == DELAY_ITEMS
    (v,) = [v for v in md.modelVariables if v.name == "ctrl.delay"]
    assert v.type == "Enumeration" and v.declaredType.name == "Delay" and int(v.start) == DELAY_ITEMS["auto"]


def rows_at(rust_csv, t):
    idx = np.array([int(np.argmin(np.abs(rust_csv["time"] - x))) for x in t])
    assert np.allclose(rust_csv["time"][idx], t, atol=1e-9)
    return idx


def check_delay_envelope(t, got, rust_csv):
    """max |got - Rust runner| within DELAY_ENVELOPE; returns the maxima."""
    idx = rows_at(rust_csv, t)
    seen = {}
    for t_max, tol_ee, tol_q in DELAY_ENVELOPE:
        m = t <= t_max + 1e-9
        d_ee = max(float(np.max(np.abs(got[x][m] - rust_csv[x][idx][m]))) for x in COMPARED[:3])
        d_q = max(float(np.max(np.abs(got[x][m] - rust_csv[x][idx][m]))) for x in COMPARED[3:])
        seen[t_max] = (d_ee, d_q)
        assert d_ee < tol_ee and d_q < tol_q, (t_max, d_ee, d_q, tol_ee, tol_q)
    return seen


def check_predicted(t, got, rust_csv):
    """max |got - Rust runner| within PREDICTED_TOL; returns the maxima."""
    idx = rows_at(rust_csv, t)
    d_ee = max(float(np.max(np.abs(got[x] - rust_csv[x][idx]))) for x in COMPARED[:3])
    d_q = max(float(np.max(np.abs(got[x] - rust_csv[x][idx]))) for x in COMPARED[3:])
    assert d_ee < PREDICTED_TOL[0] and d_q < PREDICTED_TOL[1], (d_ee, d_q)
    return d_ee, d_q


def test_jacobi_order_explains_the_difference(fmus, rust_csv):
    """Without libcosim: the Gauss-Seidel emulation is the Rust runner bit
    for bit (with ctrl.delay = auto, whose prediction it never triggers, as
    with off); the Jacobi emulation follows it with the prediction and
    stays within the delay envelope without it."""
    for delay in (None, "off"):
        gs = emulate(fmus, T_END, "gs", delay)
        idx = rows_at(rust_csv, gs["time"])
        for x in COMPARED:
            assert np.max(np.abs(gs[x] - rust_csv[x][idx])) <= 1e-12, (delay, x)
    jac = emulate(fmus, T_END, "jacobi")
    print("Jacobi order (ctrl.delay = auto) vs Rust runner, max |d ee.r| m, |d q| rad:",
          check_predicted(jac["time"], jac, rust_csv))
    late = emulate(fmus, T_END, "jacobi", "off")
    seen = check_delay_envelope(late["time"], late, rust_csv)
    print("Jacobi order (ctrl.delay = off) vs Rust runner, max |d ee.r| m, |d q| rad:", seen)
    # the delay does change the result: the envelope is not slack everywhere
    assert seen[T_END][0] > 1e-4


def test_libcosim_closed_loop_matches_rust_runner(fmus, ssp, tmp_path, rust_csv):
    require_libcosim_can_initialize(fmus, ssp, tmp_path)
    p, res = run_libcosim(ssp, tmp_path)
    assert p.returncode == 0, p.stderr[-3000:]
    t = np.array(res["time"])
    assert len(t) == int(round(T_END / 1e-3)) // RECORD_EVERY
    got = {x: np.array(res[f"plant.{x}"]) for x in COMPARED}
    # libcosim steps in the Jacobi order, to rounding
    jac = emulate(fmus, T_END, "jacobi")
    assert np.allclose(jac["time"], t, atol=1e-9)
    for x in COMPARED:
        assert np.max(np.abs(got[x] - jac[x])) < JACOBI_TOL, x
    print("libcosim vs Rust runner, max |d ee.r| m, |d q| rad:", check_predicted(t, got, rust_csv))
    # physically sane on its own: finite, tracking error bounded, momentum ~ 0
    for k, v in res.items():
        if isinstance(v, list) and v and isinstance(v[0], float):
            assert all(math.isfinite(x) for x in v), k
    assert max(res["controller.err.pos"]) < SANE_ERR_POS
    for b in ("P", "L"):
        assert max(abs(x) for n in names(b, 3) for x in res[f"plant.{n}"]) < SANE_MOMENTUM, b
