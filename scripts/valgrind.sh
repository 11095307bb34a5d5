#!/usr/bin/env bash
# Runs examples/valgrind_cycles.rs under valgrind memcheck: instance and
# FMU-state cycles through the FMI 2.0 and the FMI 3.0 C ABI of every built
# FMU binary (target/fmu and target/fmu/fmi3,
# build them first with `cargo run --release -p fmu-build -- build`).
#   scripts/valgrind.sh [CYCLES]   (default 50)
# Fails on any definite or indirect leak and on any memory error.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cycles=${1:-50}
cargo build --release --example valgrind_cycles
exe=target/release/examples/valgrind_cycles
log=target/valgrind.log
valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect \
    --show-leak-kinds=definite,indirect --error-exitcode=1 \
    --log-file="$log" "$exe" "$cycles" || { cat "$log"; echo "valgrind: FAILED" >&2; exit 1; }
grep -E "ERROR SUMMARY|definitely lost|indirectly lost|All heap blocks were freed" "$log" || true
grep -q "ERROR SUMMARY: 0 errors" "$log" || { cat "$log"; exit 1; }
echo "valgrind: $cycles cycles per FMU, no leaks, no memory errors"
