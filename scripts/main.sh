#!/usr/bin/env bash
# The README's first command: installs the system packages the build needs
# (if missing), builds both FMUs and runs the main job (the paper's combined
# scenario through the Rust co-simulation runner). Results under out/main/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/deps.sh
exec cargo run --release -p fmu-build -- run "$@"
