#!/bin/bash
# Reproduces the "2D SLAM (Freiburg)" table of docs/benchmarks.md:
# runs `classmate slam` on the CARMEN and the bag recording of each log with
# the default configuration, evaluates with `classmate eval relations`, and
# records wall time and peak RSS (/usr/bin/time -v). Usage:
#   scripts/bench_slam.sh [BUILD_DIR] [OUT_DIR]
# Maps are written to OUT_DIR/<log>.{pgm,yaml}.
set -euo pipefail
BUILD=${1:-build-slam}
OUT=${2:-/tmp/classmate_bench_slam}
DATA=$(cd "$(dirname "$0")/../.." && pwd)/shared/data/slam2d
CLASSMATE=$BUILD/cli/classmate
mkdir -p "$OUT"
echo "machine: $(lscpu | grep 'Model name' | sed 's/Model name: *//'), $(nproc) cores"
printf "| log | input | scans | data s | wall s | x real time | RSS MiB | trans m (mean ± std) | rot deg (mean ± std) | matched |\n"
printf "|---|---|---|---|---|---|---|---|---|---|\n"
for log in intel aces mit-csail; do
  for input in "$log.clf.gz" "$log.bag"; do
    ext=${input#"$log".}
    traj=$OUT/$log.$ext.txt
    /usr/bin/time -v -o "$OUT/$log.$ext.time" "$CLASSMATE" slam --input "$DATA/$input" \
      --trajectory "$traj" --map "$OUT/$log.$ext.yaml" > "$OUT/$log.$ext.json" 2> "$OUT/$log.$ext.log"
    summary=$(tail -1 "$OUT/$log.$ext.json")
    eval=$("$CLASSMATE" eval relations --trajectory "$traj" --relations "$DATA/$log.relations")
    rss_kb=$(grep 'Maximum resident set size' "$OUT/$log.$ext.time" | awk '{print $NF}')
    python3 - "$summary" "$eval" "$rss_kb" "$log" "$input" <<'PY'
import json, sys
s, e = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print("| %s | %s | %d | %.0f | %.1f | %.1f | %.0f | %.4f ± %.4f | %.3f ± %.3f | %d/%d |" % (
    sys.argv[4], sys.argv[5], s["scans"], s["data_seconds"], s["wall_seconds"], s["realtime_factor"],
    int(sys.argv[3]) / 1024, e["trans_mean_m"], e["trans_std_m"], e["rot_mean_deg"], e["rot_std_deg"],
    e["matched"], e["relations"]))
PY
  done
  # Both recordings must give the same trajectory.
  python3 - "$OUT/$log.clf.gz.txt" "$OUT/$log.bag.txt" <<'PY'
import sys
a = [l.split() for l in open(sys.argv[1])]
b = [l.split() for l in open(sys.argv[2])]
same_stamps = len(a) == len(b) and all(x[0] == y[0] for x, y in zip(a, b))
import math
wrap = lambda v: abs(math.remainder(v, 2 * math.pi))
d = max((max(abs(float(x[1]) - float(y[1])), abs(float(x[2]) - float(y[2])), wrap(float(x[3]) - float(y[3]))) for x, y in zip(a, b)), default=0.0)
print("|  | clf vs bag: %d vs %d poses, identical stamps: %s, max pose difference %.2g |||||||||" % (
    len(a), len(b), same_stamps, d))
PY
done
