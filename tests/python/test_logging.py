"""The FMUs' log messages as importers receive them.

* A capturing helper (test_plant's `Slave`) that was freed and collected
  leaves nothing behind: a later instance on fmpy's default callbacks logs
  its errors, and the process survives (run in a subprocess, so a crash is
  a failed test, not a dead test run).
* A plain ctypes `fmi2CallbackLoggerTYPE` (no proxy) receives the text
  itself as its `message` argument, `%` written `%%` and `#` written `##`.
* A printf-style logger (the argument formatted by libc's `snprintf` with
  no arguments, then `##` read as `#` as FMI 2.0's variable references
  want) shows the real text too.
* Every error message ends with where the instance stands and how to go on."""

import ctypes
import ctypes.util
import os
import subprocess
import sys
from pathlib import Path

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    free,
)

import common
from project import FMU_DIR, ROOT, run_fmu_build
from fmu_log import ERROR_STATE_NEXT, FMI2_ERROR, LogRecorder, unescape

PLANT = "ContinuumSpaceRobot"
CTRL = "ExplicitTimeController"
HERE = Path(__file__).resolve().parent

# Text from the caller that ends up in a message: printf conversions, a
# would-be variable reference and both escapes themselves.
CATEGORY = "100%_#r1#_%s%n%%_##"


@pytest.fixture(scope="module")
def fmus():
    """Paths of the built plant and controller .fmu."""
    paths = {i: FMU_DIR / f"{i}.fmu" for i in (PLANT, CTRL)}
    if not all(p.is_file() for p in paths.values()):
        run_fmu_build("build")
    for p in paths.values():
        assert p.is_file(), f"{p} is missing after `fmu-build build`"
    return paths


def instance(fmu, tmp_path, name, callbacks=None):
    """An instantiated FMU2Slave of `fmu` (fmpy's default callbacks if None)
    and its value references by name."""
    s = common.Slave(fmu, name, callbacks=callbacks)
    return s.fmu, {n: v.valueReference for n, v in s.vars.items()}


# The scenario of the subprocess: argv = plant .fmu, controller .fmu, a
# scratch folder. Prints what fmpy's default logger prints, then "survived".
SCENARIO = r"""
import gc, sys
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackLoggerTYPE
import test_plant

plant_fmu, ctrl_fmu, tmp = sys.argv[1:4]
md = read_model_description(plant_fmu)
helper = test_plant.Slave((md, extract(plant_fmu, unzipdir=tmp + "/helper")), "helper").init()
try:
    helper.fmu.doStep(0.5, 1e-3)  # not the current time: an error for the helper's logger
except FMICallException:
    pass
else:
    sys.exit("the helper's fmi2DoStep at the wrong time was accepted")
assert helper.errors(), "the helper recorded no error message"
helper.close()
del helper
gc.collect()
# new callbacks and objects take the freed helper's memory
junk = [fmi2CallbackLoggerTYPE(lambda *a: None) for _ in range(200)]
junk += [bytearray(64) for _ in range(2000)]

md = read_model_description(ctrl_fmu)
c = FMU2Slave(guid=md.guid, unzipDirectory=extract(ctrl_fmu, unzipdir=tmp + "/ctrl"),
              modelIdentifier=md.coSimulation.modelIdentifier, instanceName="default")
c.instantiate()  # fmpy's default callbacks: its C proxy, then print
vr = {v.name: v.valueReference for v in md.modelVariables}
c.setupExperiment(startTime=0.0)
c.enterInitializationMode()
for call, args in ((c.setReal, ([vr["ctrl.m"]], [0.7])), (c.setDebugLogging, (True, [sys.argv[4]]))):
    try:
        call(*args)
    except FMICallException as e:
        print("status", e.status, flush=True)
c.freeInstance()
print("survived", flush=True)
"""


def test_default_callbacks_survive_a_freed_capturing_helper(fmus, tmp_path):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(HERE), str(ROOT / "examples"), os.environ.get("PYTHONPATH", "")]))
    res = subprocess.run(
        [sys.executable, "-c", SCENARIO, str(fmus[PLANT]), str(fmus[CTRL]), str(tmp_path), CATEGORY],
        cwd=HERE, env=env, capture_output=True, text=True, timeout=300,
    )
    out = res.stdout
    assert res.returncode == 0, f"return code {res.returncode}\nstdout:\n{out}\nstderr:\n{res.stderr}"
    # fmpy's default logger is printf-style: it prints the text, `#` doubled
    want = [
        "[ERROR] fmi2SetReal: parameter ctrl.m = 0.7 must be in (0, 0.5); nothing was set",
        f"[ERROR] fmi2SetDebugLogging: unknown log category \"{CATEGORY.replace('#', '##')}\"",
        ERROR_STATE_NEXT,
        "status 3",
        "survived",
    ]
    for text in want:
        assert text in out, f"{text!r} not printed:\n{out}\nstderr:\n{res.stderr}"


def test_plain_logger_receives_the_text(fmus, tmp_path):
    log = LogRecorder()  # a plain fmi2CallbackLoggerTYPE, no proxy
    s, _ = instance(fmus[PLANT], tmp_path, "plain", log.callbacks)
    with pytest.raises(FMICallException) as e:
        s.setDebugLogging(True, [CATEGORY])
    assert e.value.status == FMI2_ERROR
    assert len(log.raw) == 1, log.raw
    raw = log.raw[0].decode()
    escaped = CATEGORY.replace("%", "%%").replace("#", "##")
    assert raw == f'fmi2SetDebugLogging: unknown log category "{escaped}" (known: logStatusError, ' \
                  f"logStatusWarning, logEvents, logCalls, logIntegrator); {ERROR_STATE_NEXT}", raw
    assert unescape(raw).startswith(f'fmi2SetDebugLogging: unknown log category "{CATEGORY}"')
    assert log.messages[0][1] == "logStatusError"
    s.reset()
    s.freeInstance()


def test_printf_style_logger_shows_the_text(fmus, tmp_path):
    libc = ctypes.CDLL(ctypes.util.find_library("c"))
    libc.snprintf.restype = ctypes.c_int
    texts = []

    def log(env, instance, status, category, message):
        buf = ctypes.create_string_buffer(4096)
        n = libc.snprintf(buf, ctypes.c_size_t(len(buf)), ctypes.c_char_p(message))
        assert 0 <= n < len(buf)
        # FMI 2.0 section 2.1.5: after formatting, `##` stands for `#`
        texts.append((status, buf.value.decode().replace("##", "#")))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    for fmu in (PLANT, CTRL):
        s, _ = instance(fmus[fmu], tmp_path, f"printf-{fmu}", cb)
        texts.clear()
        with pytest.raises(FMICallException):
            s.setDebugLogging(True, [CATEGORY])
        assert len(texts) == 1, texts
        status, text = texts[0]
        assert status == FMI2_ERROR
        assert text.startswith(f'fmi2SetDebugLogging: unknown log category "{CATEGORY}"'), text
        assert text.endswith(ERROR_STATE_NEXT), text
        s.reset()
        s.freeInstance()


def test_error_messages_speak_to_users(fmus, tmp_path):
    """Values in shortest exact form, no Rust Debug text, and the way out."""
    log = LogRecorder()
    s, vr = instance(fmus[PLANT], tmp_path, "words", log.callbacks)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.setReal([vr["tol"]], [1e300])
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.setReal([vr["tau[1]"]], [float("nan")])
    s.reset()
    with pytest.raises(FMICallException):
        s.doStep(0.0, 1e-3)
    errors = log.errors()
    assert len(errors) == 3, log.messages
    assert errors[0].startswith("fmi2SetReal: parameter tol = 1e300 must be in (0, 1); nothing was set")
    assert errors[1].startswith("fmi2SetReal: value NaN of variable 'tau[1]'")
    assert errors[2].startswith(
        "fmi2DoStep: not allowed in state instantiated, only in stepComplete"), errors[2]
    for m in errors:
        assert m.endswith(ERROR_STATE_NEXT), m
        for rust in ("Some(", "None", "000000000000", "Rk4", "Euler,"):
            assert rust not in m, m
    s.freeInstance()


def test_integrator_lines_and_the_run_summary(fmus, tmp_path):
    """The plant's line per communication step is under logIntegrator, not
    logEvents; logEvents gets one summary at fmi2Terminate instead."""
    steps = 5
    lines = {}
    for cats in (["logEvents"], ["logIntegrator"]):
        log = LogRecorder()
        s, _ = instance(fmus[PLANT], tmp_path, f"cats-{cats[0]}", log.callbacks)
        s.setDebugLogging(True, cats)
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        for k in range(steps):
            s.doStep(k * 1e-3, 1e-3)
        s.terminate()
        lines[cats[0]] = log.messages
        s.freeInstance()
    integrator = lines["logIntegrator"]
    assert len(integrator) == steps, integrator
    for k, (status, cat, text) in enumerate(integrator):
        assert cat == "logIntegrator" and status == 0, (cat, status)
        head = "fmi2DoStep: at t = "
        assert text.startswith(head) and text.endswith(" rejected"), text
        t, h = text[len(head):].split(":")[0].split(", h = ")
        assert (float(t), float(h)) == (k * 1e-3, 1e-3), text
    events = lines["logEvents"]
    assert all(cat == "logEvents" for _, cat, _ in events), events
    assert not any(t.startswith("fmi2DoStep") for _, _, t in events), events
    done = [t for _, _, t in events if t.startswith("fmi2Terminate: ")]
    assert len(done) == 1, events
    assert done[0].startswith(f"fmi2Terminate: {steps} communication steps from t = 0 s to "), done[0]
