#!/usr/bin/env bash
# Work per communication step of the combined scenario, counted exactly:
# the instructions (cachegrind's I refs) of `fmu-build loop` over model
# seconds 0.5 to 2.5 (the difference of two runs, so start-up and the
# archives' unpacking drop out), for the paper's scheme, the defaults in
# Gauss-Seidel order (ctrl.delay auto and off) and in Jacobi order, on the
# FMUs of the working tree and of a base commit, through the same runner.
# Wall-clock real-time factors on a shared machine move by 2x from run to
# run; these counts do not (they leave out cache and pipeline effects, so
# they are a measure of work, not of time: examples/bench_rtf.py times).
#
#   bash scripts/instructions.sh [BASE]    # BASE: a commit, default HEAD
#
# Needs valgrind. The base is built in a git worktree under
# target/instructions/ with its own target directory.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD
BASE=${1:-HEAD}
WORK=$ROOT/target/instructions
mkdir -p "$WORK"
git worktree remove --force "$WORK/base-tree" >/dev/null 2>&1 || rm -rf "$WORK/base-tree"
git worktree prune
git worktree add --detach --quiet "$WORK/base-tree" "$BASE"
trap 'git worktree remove --force "$WORK/base-tree" >/dev/null 2>&1 || true' EXIT
echo "base $(git log --oneline -1 "$BASE")"
(cd "$WORK/base-tree" && CARGO_TARGET_DIR=$WORK/base-target cargo run -q --release -p fmu-build -- build --out "$WORK/base-fmu" >/dev/null)
cargo run -q --release -p fmu-build -- build --out "$WORK/new-fmu" >/dev/null
FB=$ROOT/target/release/fmu-build

irefs() {
    valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null \
        "$FB" loop --fmus "$1" --t-end "$2" "${@:3}" 2>&1 |
        awk '/I *refs/ {gsub(",", "", $4); print $4}'
}

printf '%-34s %14s %14s %7s\n' "instructions per 1 ms step" "base" "new" "new/base"
declare -A count
for setting in paper gs off jacobi; do
    case $setting in
    paper) args=(--plant solver=1 --ctrl ctrl.zoh_comp=false --ctrl ctrl.delay=1) ;;
    gs) args=() ;;
    off) args=(--ctrl ctrl.delay=1) ;;
    jacobi) args=(--order jacobi) ;;
    esac
    per=()
    for fmu in "$WORK/base-fmu" "$WORK/new-fmu"; do
        a=$(irefs "$fmu" 0.5 "${args[@]}")
        b=$(irefs "$fmu" 2.5 "${args[@]}")
        per+=($(((b - a) / 2000)))
    done
    printf '%-34s %14d %14d %7.3f\n' "$setting" "${per[0]}" "${per[1]}" \
        "$(echo "${per[1]} / ${per[0]}" | bc -l)"
    count[$setting,base]=${per[0]}
    count[$setting,new]=${per[1]}
done
# the paper's scheme over each setting: the real-time factor ratios of
# examples/bench_rtf.py if time were proportional to instructions
for setting in gs off jacobi; do
    printf '%-34s %14.3f %14.3f\n' "paper / $setting" \
        "$(echo "${count[paper,base]} / ${count[$setting,base]}" | bc -l)" \
        "$(echo "${count[paper,new]} / ${count[$setting,new]}" | bc -l)"
done
