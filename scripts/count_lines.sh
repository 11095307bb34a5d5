#!/usr/bin/env bash
# Non-test lines of a crate's Rust sources: every src/**/*.rs outside src/tests/,
# each file counted up to a line `#[cfg(test)]` followed by a `mod` line.
# Usage: bash scripts/count_lines.sh [CRATE_DIR]   (default: fmi-layer)
set -euo pipefail
crate="${1:-fmi-layer}"
total=0
while IFS= read -r f; do
    n=$(awk '
        prev_cfg && /^[[:space:]]*(pub(\([^)]*\))?[[:space:]]+)?mod[[:space:]]/ { count--; exit }
        { prev_cfg = ($0 ~ /^[[:space:]]*#\[cfg\(test\)\][[:space:]]*$/); count++ }
        END { print count + 0 }
    ' "$f")
    printf '%6d %s\n' "$n" "$f"
    total=$((total + n))
done < <(find "$crate/src" -name '*.rs' -not -path "$crate/src/tests/*" | sort)
printf '%6d total\n' "$total"
