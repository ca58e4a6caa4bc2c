#!/usr/bin/env bash
# Times the build from a fresh clone: cold (empty ccache), warm (the cache
# that cold build filled, new build dir), and incremental (one engine
# source touched).
# Prints one JSON line. Run it on an otherwise idle machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mktemp -d -t classmate-bench-build.XXXXXX)"
trap 'rm -rf "$work"' EXIT
git clone -q "$root" "$work/src"
export CCACHE_DIR="$work/ccache"

seconds() {  # prints the seconds a command took, with one decimal
  local t0 t1; t0=$(date +%s%N); "$@" >/dev/null; t1=$(date +%s%N)
  local ds=$(( (t1 - t0) / 100000000 )); echo "$((ds / 10)).$((ds % 10))"
}
configure() { cmake -S "$work/src" -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null; }

cold=$(seconds bash -c "$(declare -f configure); configure '$work/b1' && cmake --build '$work/b1' -j $(nproc)")
warm=$(seconds bash -c "$(declare -f configure); configure '$work/b3' && cmake --build '$work/b3' -j $(nproc)")
touch "$work/src/engine/world/world_loader.cc"
incremental=$(seconds cmake --build "$work/b3" -j "$(nproc)")
printf '{"cores": %d, "cold_s": %.0f, "warm_ccache_s": %.0f, "incremental_s": %.1f}\n' \
  "$(nproc)" "$cold" "$warm" "$incremental"
