#!/bin/bash
# Reproduces the "What the camera adds to the laser" table of
# docs/benchmarks.md: a 60 s simulated session per shipped world (seed 3,
# the worlds' children walking), `classmate eval camera` on each: the
# navigator's depth layer at the frames' true poses against the obstacles
# the laser misses. Usage: scripts/bench_camera.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-/tmp/classmate_bench_camera}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
CLASSMATE=$BUILD/cli/classmate
mkdir -p "$OUT"
echo "commit $(git -C "$ROOT" rev-parse --short HEAD)"
echo "| world | low: seen, found | overhang: seen, found | missed by the laser: recall | glass: seen, found | free floor (≥ 10 cm from a solid): seen, marked | within 10 cm of a solid: marked |"
echo "|---|---|---|---|---|---|---|"
for world in classroom playroom corridor_rooms maze corridor; do
  session=$OUT/$world.cms
  route=()
  [ "$world" = corridor ] && route=(--route west,east)
  "$CLASSMATE" sim --world "$ROOT/resources/worlds/$world.yaml" --duration 60 --seed 3 "${route[@]}" \
    --out "$session" >/dev/null
  json=$("$CLASSMATE" eval camera --session "$session" | tail -n 1)
  python3 - "$world" "$json" <<'PY'
import json, sys
w, j = sys.argv[1], json.loads(sys.argv[2])
pct = lambda a, b: "%.1f %%" % (100.0 * a / b) if b else "—"
print("| %s | %d, %d | %d, %d | **%s** (%d of %d) | %d, %d | %d, %d (**%s**) | %d of %d (%s) |" % (
    w, j["low"]["seen"], j["low"]["found"], j["overhang"]["seen"], j["overhang"]["found"],
    pct(j["missed_by_laser"]["found"], j["missed_by_laser"]["seen"]), j["missed_by_laser"]["found"],
    j["missed_by_laser"]["seen"], j["glass"]["seen"], j["glass"]["found"], j["free_floor_seen"],
    j["false_marks"], pct(j["false_marks"], j["free_floor_seen"]), j["near_solid_marks"], j["near_solid_seen"],
    pct(j["near_solid_marks"], j["near_solid_seen"])))
PY
  rm -f "$session"
done
