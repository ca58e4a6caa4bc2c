#!/usr/bin/env bash
# Configures and builds Classmate in ${BUILD_DIR:-build} with Ninja (and ccache when present).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
extra=()
[[ "${CI:-}" == "true" ]] && extra+=(-DCLASSMATE_WERROR=ON)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${extra[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)"
