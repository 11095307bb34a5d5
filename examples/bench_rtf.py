#!/usr/bin/env python3
"""Real-time factors of the combined 15 s scenario in every setting that
matters, measured alternately in one run (``--repeat`` rounds, each setting
once per round) so the shared machine's noise hits all alike, with each
setting's median and best run as ratios of the paper scheme's in the same
run:

- the paper's scheme: plant ``solver = 1`` (explicit Euler at the 1 ms
  communication step), ``ctrl.zoh_comp = false``, ``ctrl.delay = off``;
- every parameter at its default (Gauss-Seidel; ``ctrl.delay = auto``);
- the defaults with ``ctrl.delay = off``;
- the defaults in Jacobi order (``--order jacobi``: the one-sample
  prediction is computed at every sample);

through the Rust runner (``fmu-build loop``), and the paper's scheme and the
defaults through fmpy (``closed_loop_fmpy.run_loop``, Gauss-Seidel). Targets
(ratios): defaults >= 0.5 of the paper's scheme through the Rust runner
(Gauss-Seidel, ``auto`` and ``off`` alike), Jacobi >= 0.35, through fmpy
>= 0.6; absolute: the paper's scheme >= 30x through the Rust runner,
>= 10x through fmpy. Prints, asserts nothing.

    python examples/bench_rtf.py [--t-end 15] [--repeat 3] [--no-fmpy]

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
CTRL = {"ctrl.zoh_comp": 0, "ctrl.delay": 1}

PAPER_ARGS = ["--plant", "solver=1", "--ctrl", "ctrl.zoh_comp=false", "--ctrl", "ctrl.delay=1"]
# the Rust runner's settings: (label, arguments, target ratio to the paper's)
RUST_SETTINGS = [
    ("paper's scheme", PAPER_ARGS, None),
    ("defaults (Gauss-Seidel, auto)", [], 0.5),
    ("defaults, ctrl.delay = off", ["--ctrl", "ctrl.delay=1"], 0.5),
    ("defaults, Jacobi", ["--order", "jacobi"], 0.35),
]
# fmpy's: (label, plant parameters, controller parameters, target ratio)
FMPY_SETTINGS = [
    ("paper's scheme", PLANT, CTRL, None),
    ("defaults (Gauss-Seidel, auto)", {}, {}, 0.6),
]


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


def fmpy_rtf(t_end: float, plant=PLANT, ctrl=CTRL) -> float:
    # record_every = 1 as the Rust runner's `loop` records every point
    r = run_loop(t_end, plant_params=plant, ctrl_params=ctrl, record_every=1)
    return t_end / r.wall


def table(title: str, labels, runs, targets) -> None:
    """Per setting the median and the best (fastest) run, each as a ratio
    of the paper scheme's: on a shared machine the best run is the least
    disturbed one, so the ratio of the bests moves least from one
    benchmark run to the next."""
    med = [statistics.median(r) for r in runs]
    best = [max(r) for r in runs]
    print(title)
    for label, m, b, r, target in zip(labels, med, best, runs, targets):
        goal = "" if target is None else f" (target >= {target:g})"
        spread = f"{min(r):.1f}-{b:.1f}x"
        print(f"  {label:<32} median {m:5.1f}x ({spread}), ratio {m / med[0]:.2f}; "
              f"best {b:5.1f}x, ratio {b / best[0]:.2f}{goal}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t-end", type=float, default=15.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--no-fmpy", action="store_true", help="the Rust runner only")
    a = ap.parse_args(argv)
    rust = [[] for _ in RUST_SETTINGS]
    fmpy = [[] for _ in FMPY_SETTINGS]
    for i in range(a.repeat):
        line = []
        for runs, (label, args, _) in zip(rust, RUST_SETTINGS):
            runs.append(rust_rtf(a.t_end, args))
            line.append(f"{label} {runs[-1]:.1f}x")
        if not a.no_fmpy:
            for runs, (label, plant, ctrl, _) in zip(fmpy, FMPY_SETTINGS):
                runs.append(fmpy_rtf(a.t_end, plant, ctrl))
                line.append(f"fmpy {label} {runs[-1]:.1f}x")
        print(f"round {i + 1}: " + "; ".join(line), flush=True)
    print(f"combined scenario, {a.t_end:g} s at 1 ms, real-time factors and ratios to the paper's scheme")
    table("Rust runner (fmi crate importer; paper's scheme target >= 30x):",
          [s[0] for s in RUST_SETTINGS], rust, [s[2] for s in RUST_SETTINGS])
    if not a.no_fmpy:
        table("fmpy FMU2Slave loop (paper's scheme target >= 10x):",
              [s[0] for s in FMPY_SETTINGS], fmpy, [s[3] for s in FMPY_SETTINGS])
        print(f"  ratio Rust / fmpy, paper's scheme: "
              f"{statistics.median(rust[0]) / statistics.median(fmpy[0]):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
