#!/bin/bash
# Reproduces the "RGB-D odometry on simulated sessions" table of
# docs/benchmarks.md: 30 s in the classroom (children walking) at 320x240
# and 640x480, `classmate eval rgbd` on one core against the ground truth,
# with the wheel odometry as the prior (as on the robot) and without.
# Usage: scripts/bench_rgbd_sim.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-/tmp/classmate_bench_rgbd_sim}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
CLASSMATE=$BUILD/cli/classmate
mkdir -p "$OUT"
echo "commit $(git -C "$ROOT" rev-parse --short HEAD), $(nproc) cores; one core each (taskset -c 0)"
echo "| resolution | prior | pairs | failed | error median | error p95 | worst accepted | ms a pair (median) | frames/s |"
echo "|---|---|---|---|---|---|---|---|---|"
for res in 320x240 640x480; do
  session=$OUT/classroom_$res.cms
  "$CLASSMATE" sim --world "$ROOT/resources/worlds/classroom.yaml" --duration 30 --seed 4 --resolution "$res" \
    --out "$session" >/dev/null
  for prior in odometry none; do
    taskset -c 0 "$CLASSMATE" eval rgbd --dataset "$session" --prior "$prior" > "$OUT/$res.$prior.out"
    python3 - "$res" "$prior" "$OUT/$res.$prior.out" <<'PY'
import json, sys
res, prior, path = sys.argv[1:]
pairs = json.loads(open(path).read().strip().splitlines()[-1])["pairs"]
ok = [p for p in pairs if not p["failed"]]
t = sorted(p["trans_err_m"] for p in ok)
r = sorted(p["rot_err_deg"] for p in ok)
ms = sorted(p["ms"] for p in pairs)
q = lambda v, f: v[int(f * (len(v) - 1) + 0.5)]
print("| %s | %s | %d | %d (%.0f %%) | %.2f mm, %.3f° | %.2f mm, %.3f° | %.1f mm | %.1f | %.0f |" % (
    res, prior, len(pairs), len(pairs) - len(ok), 100.0 * (len(pairs) - len(ok)) / len(pairs),
    q(t, 0.5) * 1e3, q(r, 0.5), q(t, 0.95) * 1e3, q(r, 0.95), t[-1] * 1e3, q(ms, 0.5), 1000.0 / q(ms, 0.5)))
PY
  done
  rm -f "$session"
done
