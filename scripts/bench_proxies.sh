#!/bin/bash
# Reproduces the "held-out proxies" table of docs/benchmarks.md: Freiburg logs
# made harder by scripts/perturb_carmen.py (a dark stretch with odometry
# heading drift, or a stretch where few returns are within range), mapped
# online with the default configuration on one core, scored against the
# log's own relations. Usage:
#   scripts/bench_proxies.sh [BUILD_DIR] [OUT_DIR] [PROXY...]
# PROXY (default all): the names in the table below.
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-/tmp/classmate_bench_proxies}
shift $(( $# > 2 ? 2 : $# ))
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DATA=$ROOT/../shared/data/slam2d
CLASSMATE=$BUILD/cli/classmate
mkdir -p "$OUT"

# name  log  perturb_carmen.py arguments
PROXIES=(
  "aces_dark300      aces      --dark-from 300 --dark-to 360 --deg-per-m 1.5"
  "aces_dark1000     aces      --dark-from 1000 --dark-to 1060 --deg-per-m 1.5"
  "intel_dark600     intel     --dark-from 600 --dark-to 660 --deg-per-m 1.5"
  "mit_dark150       mit-csail --dark-from 150 --dark-to 190 --deg-per-m 1.0"
  "aces_clip6        aces      --clip-range 6 --clip-from 300 --clip-to 480 --clip-deg-per-m 0.5"
  "intel_clip4       intel     --clip-range 4 --clip-from 1200 --clip-to 1500 --clip-deg-per-m 0.5"
  "mit_clip6         mit-csail --clip-range 6 --clip-from 100 --clip-to 250 --clip-deg-per-m 0.5"
)
WANTED=${*:-}
echo "machine: $(lscpu | grep 'Model name' | sed 's/Model name: *//'), $(nproc) cores; commit $(git -C "$ROOT" rev-parse --short HEAD)"
echo "| proxy | perturbation | trans. error m (mean ± std) | relations > 1 m | loop / global closures | rejected pairs | breaks | wall s | × real time |"
for row in "${PROXIES[@]}"; do
  read -r name log args <<< "$row"
  if [ -n "$WANTED" ] && [[ " $WANTED " != *" $name "* ]]; then continue; fi
  # shellcheck disable=SC2086
  python3 "$ROOT/scripts/perturb_carmen.py" "$DATA/$log.clf.gz" "$OUT/$name.clf" $args > /dev/null
  out=$(taskset -c "${CORE:-0}" "$CLASSMATE" slam --online --input "$OUT/$name.clf" --trajectory "$OUT/$name.txt" \
        2> "$OUT/$name.log" | tail -1)
  eval=$("$CLASSMATE" eval relations --trajectory "$OUT/$name.txt" --relations "$DATA/$log.relations")
  python3 - "$out" "$eval" "$name" "$args" "$OUT/$name.txt" "$DATA/$log.relations" <<'PY'
import json, math, sys, bisect
s, e = json.loads(sys.argv[1]), json.loads(sys.argv[2])
# Relations whose error exceeds 1 m: the loops that did not close (stamps
# matched within 0.5 ms, as `classmate eval relations` does).
rows = sorted(tuple(map(float, l.split()[:4])) for l in open(sys.argv[5]) if len(l.split()) >= 4 and l[0] != "#")
stamps = [r[0] for r in rows]
def pose(t):
    i = bisect.bisect_left(stamps, t)
    near = [j for j in (i - 1, i) if 0 <= j < len(rows) and abs(stamps[j] - t) <= 5e-4]
    return rows[min(near, key=lambda j: abs(stamps[j] - t))][1:] if near else None
def between(a, b):
    c, s_ = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return (c * dx + s_ * dy, -s_ * dx + c * dy)
far = 0
for l in open(sys.argv[6]):
    t = l.split()
    if len(t) < 8 or l.startswith("#"):
        continue
    a, b = pose(float(t[0])), pose(float(t[1]))
    if a is None or b is None:
        continue
    d = between(a, b)
    far += math.hypot(d[0] - float(t[2]), d[1] - float(t[3])) > 1.0
print("| %s | `%s` | %.4f ± %.4f | %d | %d / %d | %d | %d | %.1f | %.1f |" % (
    sys.argv[3], sys.argv[4], e["trans_mean_m"], e["trans_std_m"], far, s["loop_closures"], s["global_closures"],
    s.get("rejected_closures", 0), s.get("tracking_breaks", 0), s["wall_seconds"], s["realtime_factor"]))
PY
done
