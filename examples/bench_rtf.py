#!/usr/bin/env python3
"""Real-time factor of the combined 15 s scenario (paper settings: plant
``solver = 1``, explicit Euler at the 1 ms communication step,
``ctrl.zoh_comp = false``) through the Rust runner (``fmu-build loop``) and
through fmpy (``closed_loop_fmpy.run_loop``), measured alternately in one run
(``--repeat`` times each) so the shared machine's noise hits both alike.
Prints each run, the medians, and the ratio Rust / fmpy; then the
Rust runner's real-time factor with every parameter at its default beside the
paper scheme's. Targets:
>= 30x through the Rust runner, >= 10x through fmpy. Prints, asserts nothing.

    python examples/bench_rtf.py [--t-end 15] [--repeat 3]

Needs both FMUs in ``target/fmu`` (``cargo run --release -p fmu-build --
build``); the runner is started with ``cargo run --release -p fmu-build``
(the real-time factor is measured inside it, so cargo's start-up does not
count).
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from closed_loop_fmpy import run_loop  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
PLANT = {"solver": 1}
CTRL = {"ctrl.zoh_comp": 0}


PAPER_ARGS = ["--plant", "solver=1", "--ctrl", "ctrl.zoh_comp=false"]


def rust_rtf(t_end: float, args=PAPER_ARGS) -> float:
    """Real-time factor through the Rust runner; ``args`` are the runner's
    parameter overrides (the paper's scheme by default, ``[]`` for the FMUs'
    defaults)."""
    cargo = os.environ.get("CARGO", "cargo")
    out = subprocess.run(
        [cargo, "run", "--release", "-q", "-p", "fmu-build", "--", "loop", "--t-end", str(t_end), *args],
        check=True,
        capture_output=True,
        text=True,
        cwd=ROOT,
    ).stdout
    m = re.search(r"real-time factor\s+([0-9.]+)x", out)
    if not m:
        raise RuntimeError(f"no real-time factor in the runner's output:\n{out}")
    return float(m.group(1))


def fmpy_rtf(t_end: float) -> float:
    # record_every = 1 as the Rust runner's `loop` records every point
    r = run_loop(t_end, plant_params=PLANT, ctrl_params=CTRL, record_every=1)
    return t_end / r.wall


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t-end", type=float, default=15.0)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args(argv)
    rust, fmpy, defaults = [], [], []
    for i in range(a.repeat):
        rust.append(rust_rtf(a.t_end))
        defaults.append(rust_rtf(a.t_end, []))
        fmpy.append(fmpy_rtf(a.t_end))
        print(f"run {i + 1}: Rust runner {rust[-1]:.1f}x (paper scheme), {defaults[-1]:.1f}x (defaults), "
              f"fmpy {fmpy[-1]:.1f}x real time")
    mr, mf, md = statistics.median(rust), statistics.median(fmpy), statistics.median(defaults)
    print(f"combined scenario, {a.t_end:g} s, paper settings (Euler plant at 1 ms, ctrl.zoh_comp = false):")
    print(f"  Rust runner (fmi crate importer): median {mr:.1f}x real time (target >= 30x)")
    print(f"  fmpy FMU2Slave loop:              median {mf:.1f}x real time (target >= 10x)")
    print(f"  ratio Rust / fmpy:                {mr / mf:.2f}")
    print("combined scenario through the Rust runner with every parameter at its default")
    print(f"  (plant: modal collocation, tol 1e-5): median {md:.1f}x real time, "
          f"{md / mr:.2f} of the paper scheme's (target >= 0.5)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
