#!/bin/bash
# Reproduces the "2D SLAM online" tables of docs/benchmarks.md: the engine the
# console runs (`classmate slam --online`), default configuration. Usage:
#   scripts/bench_online.sh [BUILD_DIR] [OUT_DIR] [PARTS...]
# PARTS (default all but cloud): freiburg worlds latency memory cloud
#   freiburg  the three Freiburg logs online on ONE core (taskset -c ${CORE:-0}): relation
#             error and speed
#   worlds    every shipped world, 600 s with its children (seed 3): ATE, map F1
#   latency   scan -> snapshot latency streamed at 1x on one core (corridor_rooms,
#             600 s, 10 Hz scans; the global optimisation runs as it does live)
#   memory    2 simulated hours in the classroom (seed 5) streamed at 12x on both
#             cores, resident memory every 60 s of data (--memory-log)
#   cloud     the same 2 hours recorded with the camera (an 11.5 GB session, written to OUT_DIR),
#             the console's composition: the camera's links in the engine and its live 3D map
#             beside (--cloud), streamed at 12x: resident memory and the 3D map's size every
#             60 s of data
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-/tmp/classmate_bench_online}
shift $(( $# > 2 ? 2 : $# ))
PARTS=${*:-freiburg worlds latency memory}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DATA=$ROOT/../shared/data/slam2d
CLASSMATE=$BUILD/cli/classmate
mkdir -p "$OUT"
echo "machine: $(lscpu | grep 'Model name' | sed 's/Model name: *//'), $(nproc) cores; commit $(git -C "$ROOT" rev-parse --short HEAD)"

summary() {  # JSON line of `classmate slam` -> selected fields
  python3 -c 'import json,sys; s=json.loads(sys.argv[1]); print(" ".join("%s=%s" % (k, s[k]) for k in sys.argv[2:]))' "$@"
}

memory_summary() {  # a --memory-log file -> growth after the first 600 s (and the 3D map's, if logged)
  python3 - "$1" <<'PY'
import sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1]) if not l.startswith("#")]
def slope(r, col):
    t = [x[0] / 3600 for x in r]; y = [x[col] for x in r]
    mt, my = sum(t) / len(t), sum(y) / len(y)
    return sum((a - mt) * (b - my) for a, b in zip(t, y)) / sum((a - mt) ** 2 for a in t)
cloud = len(rows[0]) > 10  # --cloud: the 3D map's columns follow
if cloud:
    for x in rows[::10] + [rows[-1]]:
        print("%5.0f s: RSS %.0f MiB, heap %.0f MiB, cloud %d points (keyframes' %d, %d keyframes), landmark keyframes %d"
              % (x[0], x[1], x[9], x[10], x[11], x[12], x[13]))
r = [x for x in rows if x[0] >= 600]
line = ("after 600 s: RSS %.0f -> %.0f MiB (max %.0f), least-squares slope %.1f MiB/h; heap in use slope %.1f MiB/h;"
        " kept submaps %d..%d; global queue max %d" % (r[0][1], r[-1][1], max(x[1] for x in r), slope(r, 1),
        slope(r, 9), min(x[3] for x in r), max(x[3] for x in r), max(x[5] for x in r)))
if cloud:
    line += "; cloud points %d -> %d (max %d)" % (r[0][10], r[-1][10], max(x[10] for x in r))
print(line)
PY
}

for part in $PARTS; do
  case $part in
  freiburg)
    echo "## Freiburg, online, one core"
    for log in intel aces mit-csail; do
      out=$(taskset -c "${CORE:-0}" "$CLASSMATE" slam --online --input "$DATA/$log.clf.gz" --trajectory "$OUT/$log.txt" \
            --map "$OUT/$log.yaml" 2> "$OUT/$log.log" | tail -1)
      eval=$("$CLASSMATE" eval relations --trajectory "$OUT/$log.txt" --relations "$DATA/$log.relations")
      python3 - "$out" "$eval" "$log" <<'PY'
import json, sys
s, e = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print("| %s | %.4f ± %.4f | %.3f ± %.3f | %d/%d | %d/%d | %d | %.1f | %.1f |" % (
    sys.argv[3], e["trans_mean_m"], e["trans_std_m"], e["rot_mean_deg"], e["rot_std_deg"],
    s["loop_closures"], s["loop_searches"], s["global_closures"], s["global_searches"],
    s["trimmed_submaps"], s["wall_seconds"], s["realtime_factor"]))
PY
    done ;;
  worlds)
    echo "## Worlds, 600 s, online"
    for world in classroom playroom corridor_rooms maze; do
      session=$OUT/$world.cms
      [ -f "$session" ] || "$CLASSMATE" sim --world "$ROOT/resources/worlds/$world.yaml" --duration 600 --seed 3 \
                               --no-camera --out "$session" > /dev/null
      "$CLASSMATE" slam --online --input "$session" --trajectory "$OUT/$world.txt" --map "$OUT/$world.yaml" \
        > "$OUT/$world.json" 2> "$OUT/$world.log"
      ate=$("$CLASSMATE" eval ate --trajectory "$OUT/$world.txt" --session "$session" | tail -1)
      map=$("$CLASSMATE" eval map --map "$OUT/$world.yaml" --session "$session" | tail -1)
      python3 - "$ate" "$map" "$world" <<'PY'
import json, sys
a, m = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print("| %s | %.4f | %.4f | %.3f | %.3f | %.3f | %.4f |" % (sys.argv[3], a["trans_m"]["rmse"],
      a["aligned_trans_m"]["rmse"], m["precision"], m["recall"], m["f1"], m["false_occupied_fraction"]))
PY
    done ;;
  latency)
    echo "## Latency at 1x, one core"
    session=$OUT/corridor_rooms.cms
    [ -f "$session" ] || "$CLASSMATE" sim --world "$ROOT/resources/worlds/corridor_rooms.yaml" --duration 600 \
                             --seed 3 --no-camera --out "$session" > /dev/null
    out=$(taskset -c "${CORE:-0}" "$CLASSMATE" slam --online --realtime 1 --input "$session" --trajectory "$OUT/latency.txt" \
          2> "$OUT/latency.log" | tail -1)
    summary "$out" scans optimizations loop_closures latency_p50_ms latency_p99_ms latency_max_ms ;;
  memory)
    echo "## Memory, 2 h classroom at 12x"
    session=$OUT/classroom2h.cms
    [ -f "$session" ] || "$CLASSMATE" sim --world "$ROOT/resources/worlds/classroom.yaml" --duration 7200 \
                             --seed 5 --no-camera --out "$session" > /dev/null
    out=$("$CLASSMATE" slam --online --realtime 12 --input "$session" --trajectory "$OUT/memory.txt" \
          --memory-log "$OUT/memory.log" 2> "$OUT/memory.err" | tail -1)
    summary "$out" scans submaps trimmed_submaps loop_closures realtime_factor latency_p99_ms
    memory_summary "$OUT/memory.log"
    ;;
  cloud)
    echo "## Memory with the live 3D map, 2 h classroom with the camera, 12x"
    session=$OUT/classroom2h_camera.cms
    [ -f "$session" ] || "$CLASSMATE" sim --world "$ROOT/resources/worlds/classroom.yaml" --duration 7200 \
                             --seed 5 --out "$session" > /dev/null
    out=$("$CLASSMATE" slam --online --realtime 12 --input "$session" --trajectory "$OUT/cloud.txt" --cloud "$OUT/cloud.ply" \
          --memory-log "$OUT/cloud.log" 2> "$OUT/cloud.err" | tail -1)
    summary "$out" scans submaps trimmed_submaps camera_links_in_graph camera_frames_dropped cloud_frames \
      cloud_frames_dropped cloud_points cloud_keyframes landmark_keyframes wall_seconds realtime_factor
    memory_summary "$OUT/cloud.log"
    ;;
  *) echo "unknown part $part" >&2; exit 2 ;;
  esac
done
