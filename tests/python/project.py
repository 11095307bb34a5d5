"""Where the project's files are and how to run its CLI, for the Python tests
(imported by module name; pyproject.toml puts tests/python on the path)."""

import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
# the SSP of the closed loop, written by `fmu-build build` beside the FMI 2.0 archives
SSP_PATH = FMU_DIR / "ContinuumSpaceRobotLoop.ssp"
GOLDEN_DIR = ROOT / "modelDescription" / "generated"
# FMI 3.0 archives and golden XML copies: the fmi3/ subfolders of the FMI 2.0 ones
FMU3_DIR = FMU_DIR / "fmi3"
GOLDEN3_DIR = GOLDEN_DIR / "fmi3"


def fmu3_path(model_identifier):
    """Path of the FMI 3.0 archive of a model (built by `fmu-build build`)."""
    return FMU3_DIR / f"{model_identifier}.fmu"


def run_fmu_build(*args):
    """Runs `cargo run --release -p fmu-build -- ARGS` in the repo; returns stdout."""
    cargo = os.environ.get("CARGO", "cargo")
    cmd = [cargo, "run", "--release", "-q", "-p", "fmu-build", "--", *map(str, args)]
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0, f"{' '.join(cmd)} failed:\n{res.stdout}\n{res.stderr}"
    return res.stdout
