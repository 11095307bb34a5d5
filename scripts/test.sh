#!/usr/bin/env bash
# The project's test command (README; CI runs it through .ci/run):
#   system packages -> Python venv -> FMUs -> cargo tests -> pytest.
# Safe to rerun: every step skips what is already in place.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

section() { printf '\n===== %s =====\n' "$*"; }

section "System packages"
need=()
dpkg -s libclang-dev >/dev/null 2>&1 || need+=(libclang-dev)
command -v valgrind >/dev/null 2>&1 || need+=(valgrind)
python3 -c 'import ensurepip' >/dev/null 2>&1 || need+=(python3-venv)
if ((${#need[@]})); then
    if [[ $(id -u) == 0 ]] && command -v apt-get >/dev/null; then
        echo "installing: ${need[*]}"
        apt-get update -q
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${need[@]}"
    else
        echo "error: missing ${need[*]}; install them (needs root)" >&2
        exit 1
    fi
else
    echo "libclang-dev, valgrind and python3 venv support are present"
fi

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
