#!/usr/bin/env bash
# Times the build from a fresh clone: cold (empty ccache), warm (build dir
# deleted and rebuilt from the cache the cold build filled), and incremental
# (one engine source touched). Prints one JSON line. Run it on an otherwise idle machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mktemp -d -t classmate-bench-build.XXXXXX)"
trap 'rm -rf "$work"' EXIT
git clone -q "$root" "$work/src"
export CCACHE_DIR="$work/ccache"

build() {  # configure and build everything in build dir $1
  cmake -S "$work/src" -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$1" -j "$(nproc)" >/dev/null
}
seconds() {  # runs a command, prints the seconds it took with one decimal
  local t0 t1 ds
  t0=$(date +%s%N)
  "$@"
  t1=$(date +%s%N)
  ds=$(( (t1 - t0) / 100000000 ))
  echo "$((ds / 10)).$((ds % 10))"
}

cold=$(seconds build "$work/b1")
rm -rf "$work/b1"
warm=$(seconds build "$work/b1")
touch "$work/src/engine/world/world_loader.cc"
incremental=$(seconds build "$work/b1")
echo "{\"cores\": $(nproc), \"cold_s\": $cold, \"warm_ccache_s\": $warm, \"incremental_s\": $incremental}"
