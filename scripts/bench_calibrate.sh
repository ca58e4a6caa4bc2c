#!/bin/bash
# Reproduces the "Camera-LiDAR calibration" table of docs/benchmarks.md: for
# each shipped world, a 60 s simulated drive with a camera mount the
# calibration is not told, then `classmate calibrate` from the built-in
# robot's nominal mount (0.05,0,0.45,0,5,0); the error of each component.
# Usage: scripts/bench_calibrate.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-/tmp/classmate_bench_calibrate}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
CLASSMATE=$BUILD/cli/classmate
mkdir -p "$OUT"
# world  seed  true mount x,y,z,roll,pitch,yaw (m, deg)
RUNS=(
  "classroom       3  0.08,-0.03,0.42,1.5,8,-2"
  "classroom       9  0.12,0.06,0.40,-3,10,8"
  "playroom        5  0.02,0.04,0.5,-1,3,4"
  "corridor_rooms  5  0.1,0,0.35,0,12,0"
  "maze            5  -0.03,-0.05,0.55,2,6,-5"
  "corridor        2  0.08,-0.03,0.42,1.5,8,-2"
)
echo "commit $(git -C "$ROOT" rev-parse --short HEAD), $(nproc) cores"
echo "| world | seed | true mount | estimate | error x, y, z (mm) | error roll, pitch, yaw (deg) | formal sigma z (mm), yaw (deg) | views | calibrate s |"
echo "|---|---|---|---|---|---|---|---|---|"
for run in "${RUNS[@]}"; do
  read -r world seed mount <<<"$run"
  session=$OUT/${world}_$seed.cms
  route=()
  [ "$world" = corridor ] && route=(--route west,east)  # its random walk stays near the start
  "$CLASSMATE" sim --world "$ROOT/resources/worlds/$world.yaml" --duration 60 --seed "$seed" \
    --camera-mount "$mount" "${route[@]}" --out "$session" >/dev/null
  start=$(date +%s.%N)
  out=$("$CLASSMATE" calibrate --input "$session")
  end=$(date +%s.%N)
  json=$(tail -n 1 <<<"$out")
  views=$(grep -o '[0-9]* views used' <<<"$out" | cut -d' ' -f1)
  python3 - "$world" "$seed" "$mount" "$json" "$views" "$start" "$end" <<'PY'
import json, sys
world, seed, mount, js, views, start, end = sys.argv[1:]
t = [float(v) for v in mount.split(",")]
e = json.loads(js)
k = ["x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"]
est = [e[n] for n in k]
err = [abs(a - b) for a, b in zip(est, t)]
print("| %s | %s | %s | %s | %.1f, %.1f, %.1f | %.3f, %.3f, %.3f | %.2f, %.3f | %s | %.1f |" % (
    world, seed, mount, ",".join("%.4f" % v if i < 3 else "%.3f" % v for i, v in enumerate(est)),
    err[0] * 1e3, err[1] * 1e3, err[2] * 1e3, err[3], err[4], err[5],
    e["sigma"]["z"] * 1e3, e["sigma"]["yaw_deg"], views, float(end) - float(start)))
PY
  rm -f "$session"
done
