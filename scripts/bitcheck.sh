#!/usr/bin/env bash
# Is a change pure? Runs the same closed loops and the cross-check on the FMUs
# of the working tree and of a base commit and compares the outputs byte for
# byte; for a file that differs it prints, per column, how many rows differ
# and by how much.
#
#   bash scripts/bitcheck.sh [BASE]      # BASE: a commit, default HEAD
#
# Runs: the 15 s combined scenario with every output at every step; 3 s
# loops in Jacobi order, with the paper's Euler scheme, with plan.feedback =
# false + ctrl.method = conventional + solver = dormand_prince, with every
# other plan.method and ctrl.method, with solver = modal and with a
# disturbance; and `fmu-build crosscheck` (_in.csv, _ref.csv of both FMUs).
# The base is built in a git worktree under target/bitcheck/ with its own
# target directory (the first run builds it from scratch). Exit status 0
# when everything is identical, 1 otherwise.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD
BASE=${1:-HEAD}
WORK=$ROOT/target/bitcheck
BASE_TREE=$WORK/base-tree
rm -rf "$WORK/new" "$WORK/base"
mkdir -p "$WORK"

git worktree remove --force "$BASE_TREE" >/dev/null 2>&1 || rm -rf "$BASE_TREE"
git worktree prune
git worktree add --detach --quiet "$BASE_TREE" "$BASE"
trap 'git worktree remove --force "$BASE_TREE" >/dev/null 2>&1 || true' EXIT

# the runs of one tree: $1 source tree, $2 cargo target directory, $3 output
runs() {
    local tree=$1 target=$2 out=$3
    mkdir -p "$out"
    (cd "$tree" && CARGO_TARGET_DIR=$target cargo build -q --release -p fmu-build)
    local fb=$target/release/fmu-build
    (cd "$tree" && CARGO_TARGET_DIR=$target "$fb" build --out "$out/fmu" >/dev/null)
    loop() {
        local name=$1
        shift
        "$fb" loop --fmus "$out/fmu" --record-every 1 --csv "$out/$name.csv" "$@" >"$out/$name.txt" 2>&1 ||
            echo "loop $name failed" >>"$out/$name.txt"
    }
    loop main --t-end 15
    loop jacobi --t-end 3 --order jacobi
    loop euler --t-end 3 --plant solver=1 --ctrl ctrl.zoh_comp=false
    loop fb0m4s3 --t-end 3 --ctrl plan.feedback=0 --ctrl ctrl.method=4 --plant solver=3
    for m in 2 3 4 5; do loop "plan$m" --t-end 3 --ctrl "plan.method=$m"; done
    for m in 0 2 3; do loop "ctrl$m" --t-end 3 --ctrl "ctrl.method=$m"; done
    loop modal --t-end 3 --plant solver=4
    loop dist --t-end 3 --plant dist.amp=0.01
    "$fb" crosscheck --fmus "$out/fmu" --out "$out/cc" >/dev/null
}

echo "base $(git -C "$BASE_TREE" log --oneline -1)"
runs "$BASE_TREE" "$WORK/base-target" "$WORK/base"
echo "new: the working tree"
runs "$ROOT" "$ROOT/target" "$WORK/new"

status=0
while IFS= read -r f; do
    if ! cmp -s "$WORK/base/$f" "$WORK/new/$f"; then
        status=1
        echo "DIFFERS: $f"
        python3 - "$WORK/base/$f" "$WORK/new/$f" <<'EOF'
import csv, sys
a = list(csv.reader(open(sys.argv[1])))
b = list(csv.reader(open(sys.argv[2])))
if a[0] != b[0] or len(a) != len(b):
    print("  the columns or the number of rows differ")
    sys.exit()
def gap(x, y):
    # a cell is one number, or an FMI 3.0 array's elements separated by spaces
    xs, ys = x.split(), y.split()
    if len(xs) != len(ys):
        return float("inf")
    return max((abs(float(u) - float(v)) for u, v in zip(xs, ys)), default=0.0)
for j, name in enumerate(a[0]):
    d = [gap(x[j], y[j]) for x, y in zip(a[1:], b[1:]) if x[j] != y[j]]
    if d:
        print(f"  {name}: {len(d)} rows differ, by at most {max(d):.3e}")
EOF
    fi
done < <(cd "$WORK/base" && find . -name '*.csv' | sort)
if [[ $status == 0 ]]; then
    echo "BIT-IDENTICAL: every loop and cross-check file"
fi
exit $status
