#!/usr/bin/env bash
# System packages the build and the main job need on a fresh Debian machine:
# libclang-dev (bindgen in fmi-sys, the rust-fmi importer the runner uses) and
# fonts-dejavu-core (text in the PNG plots). Installs only what is missing;
# needs root for apt-get. Sourced by scripts/main.sh and scripts/test.sh.
# Extra packages can be passed in the array EXTRA_DEBS.
need=()
dpkg -s libclang-dev >/dev/null 2>&1 || need+=(libclang-dev)
[[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ]] || need+=(fonts-dejavu-core)
for p in "${EXTRA_DEBS[@]:-}"; do
    [[ -n $p ]] && { dpkg -s "$p" >/dev/null 2>&1 || need+=("$p"); }
done
if ((${#need[@]})); then
    if [[ $(id -u) == 0 ]] && command -v apt-get >/dev/null; then
        echo "installing: ${need[*]}"
        apt-get update -q
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${need[@]}"
    else
        echo "error: missing ${need[*]}; install them (needs root)" >&2
        exit 1
    fi
fi
