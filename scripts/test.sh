#!/usr/bin/env bash
# The project's test command (README; CI runs it through .ci/run):
#   system packages -> Python venv -> FMUs -> cargo tests -> pytest.
# Safe to rerun: every step skips what is already in place.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

section() { printf '\n===== %s =====\n' "$*"; }

section "System packages"
EXTRA_DEBS=(valgrind)
python3 -c 'import ensurepip' >/dev/null 2>&1 || EXTRA_DEBS+=(python3-venv)
source scripts/deps.sh
echo "system packages present: libclang-dev, fonts-dejavu-core, ${EXTRA_DEBS[*]}"

section "Python environment (.venv)"
python3 -c 'import sys; sys.exit(sys.version_info < (3, 11))' ||
    { echo "error: Python >= 3.11 needed, found $(python3 --version)" >&2; exit 1; }
PY=.venv/bin/python
stamp=.venv/.requirements.sha256
want=$(sha256sum requirements.txt | cut -d' ' -f1)
[[ -x $PY ]] || python3 -m venv .venv
if [[ -f $stamp && $(cat "$stamp") == "$want" ]] && "$PY" -c 'import fmpy, pytest' 2>/dev/null; then
    echo "requirements.txt already installed"
else
    "$PY" -m pip install -q --disable-pip-version-check -r requirements.txt
    echo "$want" >"$stamp"
fi
"$PY" -c 'import fmpy; print("fmpy", fmpy.__version__)'

section "Build FMUs (fmu-build build)"
cargo run --release -p fmu-build -- build

section "Lints (cargo clippy --workspace --all-targets -- -D warnings)"
if cargo clippy --version >/dev/null 2>&1; then
    cargo clippy -q --workspace --all-targets -- -D warnings
else
    echo "cargo clippy is not installed with this toolchain: lints skipped"
fi

section "Rust tests (cargo test --workspace)"
cargo test --workspace

section "Fuzzing, bounded (tests/fuzz_fmi_calls.rs, fixed seed)"
FUZZ_CASES=20000 FUZZ_SEED=2 cargo test -q --test fuzz_fmi_calls -- --nocapture

section "Valgrind memcheck (scripts/valgrind.sh, 200 cycles per FMU)"
bash scripts/valgrind.sh 200

section "Memory of one instance (cargo bench --bench memory)"
cargo bench -q --bench memory

section "Python tests (pytest tests/python)"
"$PY" -m pytest tests/python -q

section "All tests passed"
