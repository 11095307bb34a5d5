"""Shared helpers of the fmpy examples: where the FMUs are, a thin
``FMU2Slave`` wrapper with by-name access and preallocated ctypes buffers
for the hot loop, the recorded signals of the Rust runner
(``fmu-build/src/cosim.rs``) and the figures of ``fmu-build/src/mainjob.rs``.

Nothing here changes a value on its way between the two FMUs: the plant's
outputs are read into a ctypes ``double`` buffer and that same buffer is
handed to the controller, so the loop is bit-identical to the Rust one.
"""

from __future__ import annotations

import argparse
import ctypes
import hashlib
import math
import os
import shutil
import tempfile
import threading
import weakref
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave, fmi2Integer, fmi2Real, fmi2ValueReference

ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = Path(os.environ.get("SPACEROBOT_FMU_DIR", ROOT / "target" / "fmu"))
PLANT_ID = "ContinuumSpaceRobot"
CTRL_ID = "ExplicitTimeController"


def vector_names(base: str, n: int) -> list[str]:
    """``base[1]..base[n]`` (FMI structured naming, 1-based)."""
    return [f"{base}[{i}]" for i in range(1, n + 1)]


def _names(spec) -> list[str]:
    out = []
    for n, k in spec:
        out.extend(vector_names(n, k) if k else [n])
    return out


#: Plant outputs wired to the controller inputs of the same name (Figure 7),
#: in the order of ``cosim::MEASURED``.
MEASURED = _names(
    [("q", 6), ("qd", 6), ("base.r", 3), ("base.quat", 4), ("base.v", 3), ("base.w", 3), ("ee.r", 3), ("ee.quat", 4)]
)
#: Plant Integer outputs wired to the controller Integer inputs of the same
#: name: the parameter contract (``cosim::contract_names()``).
CONTRACT = ["contract.geometry", "contract.inertia", "contract.stiffness", "contract.theta_reg", "contract.integrator"]
#: ``cosim::recorded_plant()``
RECORDED_PLANT = _names(
    [("q", 6), ("qd", 6), ("ee.r", 3), ("ee.quat", 4), ("base.r", 3), ("P", 3), ("L", 3), ("com", 3), ("K", 0), ("U", 0)]
)
#: ``cosim::recorded_controller()``
RECORDED_CONTROLLER = _names(
    [
        ("tau", 6),
        ("q_d", 6),
        ("qd_d", 6),
        ("qdd_d", 6),
        ("ee_d.r", 3),
        ("ee_d.quat", 4),
        ("s", 6),
        ("err.pos", 0),
        ("err.att", 0),
    ]
)
#: Column names of the Rust runner's CSV: time, plant, controller.
COLUMNS = ["time"] + RECORDED_PLANT + RECORDED_CONTROLLER

JOINTS = ["phi1", "theta1", "phi2", "theta2", "phi3", "theta3"]
PLAN_METHODS = {1: "explicit-time", 2: "finite-time", 3: "proportional", 4: "DLS only", 5: "predefined-time"}
CTRL_METHODS = {1: "explicit-time", 2: "predefined-time", 3: "finite-time", 4: "conventional"}

_EXTRACTED: dict[str, tuple] = {}
_EXTRACT_LOCK = threading.Lock()

#: ``fmi2Error``
FMI2_ERROR = 3


def fmu_path(model_id: str) -> Path:
    p = FMU_DIR / f"{model_id}.fmu"
    if not p.is_file():
        raise FileNotFoundError(f"{p} is missing: run `cargo run --release -p fmu-build -- build` first")
    return p


def unpacked(fmu):
    """(model description, unzip directory) of an FMU given as a model
    identifier (under ``FMU_DIR``), a path, the archive's bytes, or such a
    pair already; extracted once per process (a path keyed by its name, size
    and modification time, so a rebuilt archive is extracted again; bytes by
    their sha256)."""
    if isinstance(fmu, tuple):
        return fmu
    if isinstance(fmu, (bytes, bytearray)):
        data = bytes(fmu)
        key = hashlib.sha256(data).hexdigest()
    else:
        path = Path(fmu)
        if not path.suffix and not path.exists():
            path = fmu_path(str(fmu))
        path = path.resolve()
        st = path.stat()
        data = None
        key = hashlib.sha256(f"{path}\0{st.st_size}\0{st.st_mtime_ns}".encode()).hexdigest()
    with _EXTRACT_LOCK:
        if key not in _EXTRACTED:
            d = tempfile.mkdtemp(prefix=f"spacerobot-{key[:12]}-")
            archive = Path(d) / "model.fmu"
            archive.write_bytes(data if data is not None else path.read_bytes())
            unzipdir = extract(str(archive), unzipdir=str(Path(d) / "unzipped"))
            md = read_model_description(unzipdir)
            weakref.finalize(md, shutil.rmtree, d, True)
            _EXTRACTED[key] = (md, unzipdir)
        return _EXTRACTED[key]


def _unescape(raw: str) -> str:
    """The text of a logger ``message`` argument: ``%%`` read as ``%``, ``##`` as ``#``."""
    return raw.replace("%%", "%").replace("##", "#")


class LogRecorder:
    """A plain logger callback (no fmpy proxy) that records every message.

    The FMUs pass each message already formatted as the ``message`` argument
    (``%`` written ``%%``, ``#`` written ``##``, no variadic arguments), so a
    plain ctypes ``fmi2CallbackLoggerTYPE`` receives the whole text. Keep the
    recorder as long as the instance it was given to (``Slave`` does).

    ``messages``: (status, category, text), the text unescaped; ``raw``: the
    ``message`` arguments as received (bytes)."""

    def __init__(self):
        from fmpy.fmi2 import (calloc, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, free)

        self.messages = []
        self.raw = []
        messages, raw = self.messages, self.raw  # no reference to self: no cycle

        def log(env, instance, status, category, message):
            raw.append(message)
            messages.append((status, category.decode("utf-8", "replace"),
                             _unescape(message.decode("utf-8", "replace"))))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def errors(self):
        """Texts of the fmi2Error (and fmi2Fatal) messages so far."""
        return [m for s, _, m in self.messages if s >= FMI2_ERROR]


class Buffer:
    """Value references and a ctypes value array for one fixed set of Reals."""

    def __init__(self, vrs):
        self.n = len(vrs)
        self.vr = (fmi2ValueReference * self.n)(*vrs)
        self.val = (fmi2Real * self.n)()
        self.view = np.ctypeslib.as_array(self.val)  # shares memory with val


class IntBuffer:
    """Value references and a ctypes value array for one fixed set of Integers."""

    def __init__(self, vrs):
        self.n = len(vrs)
        self.vr = (fmi2ValueReference * self.n)(*vrs)
        self.val = (fmi2Integer * self.n)()


class Slave:
    """One co-simulation instance of an FMU through ``fmpy.fmi2.FMU2Slave``
    (``model_exchange``: a Model Exchange instance through
    ``fmpy.fmi2.FMU2Model``), with variables by name, each set with its own
    type's setter.

    ``fmu``: what ``unpacked`` takes (a model identifier, a path, bytes, or
    (model description, unzip directory)). ``record``: log through a
    ``LogRecorder`` (``self.log``; logging stays off, so it records the
    errors and warnings) instead of fmpy's default callbacks; ``callbacks``:
    an ``fmi2CallbackFunctions`` of the caller's (kept alive by the caller)."""

    def __init__(self, fmu, instance_name: str, record: bool = False, callbacks=None,
                 model_exchange: bool = False):
        md, unzipdir = unpacked(fmu)
        self.md = md
        self.name = instance_name
        self.vars = {v.name: v for v in md.modelVariables}
        kind, interface = (FMU2Model, md.modelExchange) if model_exchange else (FMU2Slave, md.coSimulation)
        self.fmu = kind(
            guid=md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=interface.modelIdentifier,
            instanceName=instance_name,
        )
        self.log = LogRecorder() if record else None
        # visible = false, loggingOn = false (as the Rust runner's InstanceCS::new)
        if self.log is not None:
            callbacks = self.log.callbacks
        self.fmu.instantiate(visible=False, callbacks=callbacks, loggingOn=False)
        self._c = self.fmu.component
        self.initialized = False

    def errors(self) -> list[str]:
        """The error messages recorded so far (``record=True``; else none)."""
        return self.log.errors() if self.log is not None else []

    def vrs(self, names) -> list[int]:
        return [self.vr(n) for n in names]

    def vr(self, name: str) -> int:
        try:
            return self.vars[name].valueReference
        except KeyError:
            raise KeyError(f"{self.name}: no variable {name!r}") from None

    def buffer(self, names) -> Buffer:
        for n in names:
            if self.vars[n].type != "Real":
                raise TypeError(f"{self.name}: {n} is not a Real")
        return Buffer([self.vr(n) for n in names])

    def int_buffer(self, names) -> IntBuffer:
        for n in names:
            if self.vars[n].type != "Integer":
                raise TypeError(f"{self.name}: {n} is not an Integer")
        return IntBuffer([self.vr(n) for n in names])

    def read_int(self, b: IntBuffer) -> None:
        self.fmu.fmi2GetInteger(self._c, b.vr, b.n, b.val)

    def write_int(self, b: IntBuffer, src: IntBuffer) -> None:
        self.fmu.fmi2SetInteger(self._c, b.vr, b.n, src.val)

    def set(self, name: str, value) -> None:
        """Sets a parameter or input by name, converted to its type as the Rust
        runner does (Integer: truncation, Boolean: value != 0)."""
        var = self.vars.get(name)
        if var is None:
            raise KeyError(f"{self.name}: no variable {name!r}")
        if var.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([var.valueReference], [int(value)])
        elif var.type == "Boolean":
            self.fmu.setBoolean([var.valueReference], [float(value) != 0.0])
        else:
            self.fmu.setReal([var.valueReference], [float(value)])

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr(n) for n in names]))

    def read(self, b: Buffer) -> None:
        self.fmu.fmi2GetReal(self._c, b.vr, b.n, b.val)

    def write(self, b: Buffer, src: Buffer | None = None) -> None:
        """Sets ``b``'s variables to ``src``'s values (same length), or to ``b``'s own."""
        self.fmu.fmi2SetReal(self._c, b.vr, b.n, (src or b).val)

    def initialize(self, start: float, stop: float, params: dict) -> None:
        """setupExperiment (no tolerance), enterInitializationMode, parameters."""
        self.fmu.setupExperiment(tolerance=None, startTime=start, stopTime=stop)
        self.fmu.enterInitializationMode()
        for k, v in params.items():
            self.set(k, v)

    def exit_initialization(self) -> None:
        self.fmu.exitInitializationMode()
        self.initialized = True

    def do_step(self, t: float, h: float) -> None:
        self.fmu.fmi2DoStep(self._c, t, h, 1)

    def close(self, quiet: bool = False) -> None:
        """fmi2Terminate (after a finished initialization) and
        fmi2FreeInstance; ``quiet``: a failing terminate (an instance in the
        error state) is ignored, the instance is freed all the same."""
        try:
            if self.initialized:
                try:
                    self.fmu.terminate()
                except Exception:
                    if not quiet:
                        raise
        finally:
            self.initialized = False
            self.fmu.freeInstance()


def figure_args(doc: str, argv=None) -> argparse.Namespace:
    """Command line of the section7_*.py figure scripts: ``--t-end`` (s,
    default 15) and ``--out`` (folder for the PNGs, default
    ``examples/figures``, created)."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    ap.add_argument("--t-end", type=float, default=15.0, help="horizon (s), default 15")
    ap.add_argument("--out", type=Path, default=ROOT / "examples" / "figures", help="folder for the PNGs")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    return a


def parse_assignments(items) -> dict:
    """``["name=value", ...]`` to a dict; ``true``/``false`` as 1/0 (like the Rust CLI)."""
    out = {}
    for it in items or []:
        name, sep, val = it.partition("=")
        if not sep:
            raise ValueError(f"{it!r}: expected NAME=VALUE")
        out[name] = 1.0 if val == "true" else 0.0 if val == "false" else float(val)
    return out


# ---------------------------------------------------------------------------
# Figures (fmu-build/src/mainjob.rs)


def wrap(a):
    """Angle wrapped as ``a - 2 pi round(a / 2 pi)`` (mainjob.rs)."""
    t = 2.0 * math.pi
    return a - t * np.round(a / t)


def cols(data: dict, base: str, n: int) -> np.ndarray:
    """(rows, n) array of ``base[1..n]``."""
    return np.stack([data[c] for c in vector_names(base, n)], axis=1)


def joint_error(q: np.ndarray, q_d: np.ndarray) -> np.ndarray:
    """(rows, 6) q - q_d with the phi entries (1, 3, 5) wrapped."""
    e = q - q_d
    e[:, 0::2] = wrap(e[:, 0::2])
    return e


def bending(q: np.ndarray) -> np.ndarray:
    """Bending coordinates ``(theta cos phi, theta sin phi)`` per segment: the
    representation-free shape (phi is meaningless where a segment is straight)."""
    phi, th = q[:, 0::2], q[:, 1::2]
    return np.concatenate([th * np.cos(phi), th * np.sin(phi)], axis=1)


def metrics(data: dict) -> dict:
    """End-effector and joint errors of a recorded loop run (mainjob::metrics)."""
    ee, eed = cols(data, "ee.r", 3), cols(data, "ee_d.r", 3)
    qe, qed = cols(data, "ee.quat", 4), cols(data, "ee_d.quat", 4)
    q, q_d = cols(data, "q", 6), cols(data, "q_d", 6)
    pos = np.sqrt(((ee - eed) ** 2).sum(axis=1))
    dot = np.minimum(np.abs((qe * qed).sum(axis=1)), 1.0)
    att = np.degrees(2.0 * np.arccos(dot))
    je = joint_error(q, q_d)
    return {
        "pos_err": pos,
        "att_err_deg": att,
        "joint_err": np.sqrt((je**2).sum(axis=1)),
        "shape_err": np.sqrt(((bending(q) - bending(q_d)) ** 2).sum(axis=1)),
        "rate_err": np.sqrt(((cols(data, "qd", 6) - cols(data, "qd_d", 6)) ** 2).sum(axis=1)),
        "peak_joint_speed": float(np.abs(cols(data, "qd", 6)).max()),
        "peak_tau": float(np.abs(cols(data, "tau", 6)).max()),
    }


def settle_time(t, e, bound):
    """First time after which ``e`` stays below ``bound`` (None if it ends above)."""
    bad = np.nonzero(~(np.asarray(e) < bound))[0]
    if bad.size == 0:
        return float(t[0])
    i = bad[-1]
    return float(t[i + 1]) if i + 1 < len(t) else None


def fmt_settle(s) -> str:
    return "never (above at the end)" if s is None else f"{s:.3f} s"


def print_summary(data: dict, t_end: float, wall: float, steps: int) -> dict:
    """The Rust runner's ``print_summary`` for a recorded run."""
    t = data["time"]
    m = metrics(data)
    print("result:")
    print(f"  final end-effector position error  {m['pos_err'][-1]:.3e} m")
    print(f"  final end-effector attitude error  {m['att_err_deg'][-1]:.3e} deg")
    for b, name in [(1e-6, "1e-6 m (paper)"), (1e-3, "1e-3 m")]:
        print(f"  position error stayed below {name:16} from {fmt_settle(settle_time(t, m['pos_err'], b))}")
    for b, name in [(1e-3, "1e-3 deg (paper)"), (0.5, "0.5 deg")]:
        print(f"  attitude error stayed below {name:16} from {fmt_settle(settle_time(t, m['att_err_deg'], b))}")
    print(f"  joint tracking error: max {m['joint_err'].max():.3e} rad, at the end {m['joint_err'][-1]:.3e} rad")
    print(f"  peak joint speed                   {m['peak_joint_speed']:.3f} rad/s")
    print(f"  peak |tau|                         {m['peak_tau']:.1f} N m")
    print(f"  wall time                          {wall:.2f} s ({steps} steps)")
    print(f"  real-time factor                   {t_end / wall:.1f}x")
    return m


def sig3(x) -> str:
    """Deterministic 3-significant-digit formatting for the results table."""
    if x is None:
        return "never"
    x = float(x)
    if not math.isfinite(x):
        return str(x)
    if x == 0.0:
        return "0"
    if abs(x) < FLOOR:
        # numerical floor: these digits are rounding noise, not results
        return f"< {FLOOR:.0e}"
    return f"{x:.3g}" if 1e-3 <= abs(x) < 1e4 else f"{x:.2e}"


#: Below this magnitude a figure is reported as "< 1e-09": at the numerical
#: floor of the runs its digits change with any rounding difference.
FLOOR = 1e-9


# ---------------------------------------------------------------------------
# The Section 7 scenarios (shared by the section7_*.py scripts and results_table.py)

#: The paper's scheme (docs/model.md section 7): the plant integrated by the same
#: explicit Euler step as the loop (solver 1, h_max = 1 ms = communication step)
#: and no zero-order-hold correction in the controller.
PAPER_PLANT = {"solver": 1}
PAPER_CTRL = {"ctrl.zoh_comp": 0}
#: The paper's disturbance D = 20 (sin t + rand) (eq. 71), seeded.
DISTURBANCE = {"dist.amp": 20, "dist.seed": 1}
#: Segment 3 passes through straight near 7.37 s on the planned path; phi3 is
#: ill-defined there. Settling "within 2 Tc" is judged before this window.
CROSSING = (6.5, 8.5)


def q_start(value, name="q_start"):
    return {f"{name}[{i}]": float(value) for i in range(1, 7)}


#: plan.model_start's items
MODEL_START = {"q_start": 1, "measured": 2}


def planning_run(method, q0, t_end, record_every=1):
    """Section 7.1: the controller FMU alone, its planner integrating its own
    model (plan.feedback = 0) from the measured joint angles q0
    (plan.model_start = measured; 0.8: no initial error; 0.83: the paper's
    initial error), its inputs set to the plant FMU's measured outputs at q0
    (``measured_at``)."""
    from closed_loop_fmpy import measured_at, run_planner

    return run_planner(
        t_end,
        ctrl_params={"plan.feedback": 0, "plan.model_start": MODEL_START["measured"], "plan.method": method},
        inputs=measured_at(q0),
        record_every=record_every,
    )


def tracking_run(method, disturbance, t_end, record_every=1):
    """Section 7.2: the robot at rest at q = 0.83 tracks the path planned from
    the expected state q = 0.8 (plan.q_start = 0.8, plan.feedback = 0): the
    planner's own model starts at plan.q_start (plan.model_start = q_start,
    the default), whatever the controller measures at its first sample.
    Records the feedback part of the command, ``tau_fb``, too."""
    from closed_loop_fmpy import run_loop

    plant = {**PAPER_PLANT, **q_start(0.83)}
    if disturbance:
        plant.update(DISTURBANCE)
    ctrl = {**PAPER_CTRL, "plan.feedback": 0, **q_start(0.8, "plan.q_start"), "ctrl.method": method}
    return run_loop(
        t_end,
        plant_params=plant,
        ctrl_params=ctrl,
        record_every=record_every,
        extra_controller=vector_names("tau_fb", 6),
    )


def combined_run(disturbance, t_end, record_every=1):
    """Section 7.3: explicit-time planner with measured pose feedback
    (plan.feedback = 1, the default) feeding the explicit-time tracker, Table 2
    start, the paper's scheme; optionally the disturbance."""
    from closed_loop_fmpy import run_loop

    plant = dict(PAPER_PLANT)
    if disturbance:
        plant.update(DISTURBANCE)
    return run_loop(t_end, plant_params=plant, ctrl_params=dict(PAPER_CTRL), record_every=record_every)


def norm_rows(x):
    return np.sqrt((np.asarray(x) ** 2).sum(axis=1))


# ---------------------------------------------------------------------------
# Beyond the paper: planning and tracking in bending coordinates

#: plan.coords / ctrl.coords items
COORDS = {"paper": 1, "bending": 2}
#: Starts: the Table 2 start, the same with segment 3 straight (theta3 = 0),
#: and the fully straight arm (q = 0, a singularity of the arm itself).
STARTS = {
    "Table 2": [0.8] * 6,
    "Table 2, theta3 = 0": [0.8] * 5 + [0.0],
    "straight, q = 0": [0.0] * 6,
}
#: Controller outputs the bending-coordinate runs record beyond the standard columns.
COORD_EXTRA = vector_names("x_d", 6) + vector_names("xd_d", 6) + vector_names("xdd_d", 6) + vector_names(
    "tau_fb", 6
) + ["plan.sigma_min", "plan.eps"]


def coords_run(plan, ctrl, tau="paper", start="Table 2", t_end=15.0, record_every=1, eps=None):
    """The combined scenario (Section 7.3 settings: measured pose feedback,
    explicit-time planner and tracker, the paper's Euler scheme) with
    ``plan.coords = plan``, ``ctrl.coords = ctrl``, ``tau.coords = tau`` (in
    both FMUs) from one of ``STARTS``: the robot at rest there (plant
    ``q_start``) and the task planned from there (``plan.q_start``) to the
    same goal; ``eps``: ``plan.eps`` (default 0.01)."""
    from closed_loop_fmpy import run_loop

    at = {f"q_start[{i + 1}]": v for i, v in enumerate(STARTS[start])}
    plant = {**PAPER_PLANT, **at, "tau.coords": COORDS[tau]}
    ctrl_params = {
        **PAPER_CTRL,
        **{f"plan.{k}": v for k, v in at.items()},
        "plan.coords": COORDS[plan],
        "ctrl.coords": COORDS[ctrl],
        "tau.coords": COORDS[tau],
    }
    if eps is not None:
        ctrl_params["plan.eps"] = eps
    return run_loop(t_end, plant_params=plant, ctrl_params=ctrl_params, record_every=record_every,
                    extra_controller=COORD_EXTRA)


def damped_windows(t, damped):
    """The time intervals ``[(a, b), ...]`` (s) where ``damped`` holds."""
    d = np.asarray(damped, dtype=bool)
    edges = np.flatnonzero(np.diff(np.concatenate(([False], d, [False])).astype(int)))
    return [(float(t[a]), float(t[b - 1])) for a, b in zip(edges[::2], edges[1::2])]


def coords_metrics(d: dict, h=1e-3) -> dict:
    """The figures of a ``coords_run``: smoothness of the planned bending
    path, damping, pose error after the first convergence, feedback torque."""
    t = np.asarray(d["time"])
    sigma, eps = np.asarray(d["plan.sigma_min"]), np.asarray(d["plan.eps"])
    damped = sigma < eps
    pos = np.asarray(d["err.pos"])
    below = np.flatnonzero(pos < 1e-6)
    first = None if below.size == 0 else int(below[0])
    xd, xdd = cols(d, "xd_d", 6), cols(d, "xdd_d", 6)
    phid = cols(d, "qd_d", 6)[:, 0::2]
    cross = (t >= CROSSING[0] - 1e-9) & (t <= CROSSING[1] + 1e-9)
    fb = np.abs(cols(d, "tau_fb", 6)).max(axis=1)
    return dict(
        peak_xd=float(np.abs(xd).max()),
        peak_xdd=float(np.abs(xdd).max()),
        peak_phid=float(np.abs(phid).max()),
        damped_s=float(damped.sum() * h),
        windows=damped_windows(t, damped),
        sigma_min=float(sigma[damped].min()) if damped.any() else None,
        damped_cross_s=float((damped & cross).sum() * h),
        sigma_cross=float(sigma[damped & cross].min()) if (damped & cross).any() else None,
        first=None if first is None else float(t[first]),
        after=None if first is None else float(pos[first:].max()),
        pos0=float(pos[0]),
        final=float(pos[-1]),
        peak_fb=float(fb.max()),
        peak_fb_cross=float(fb[cross].max()) if cross.any() else 0.0,
    )
