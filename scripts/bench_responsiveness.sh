#!/usr/bin/env bash
# What a user feels of the console (issue 12) and the 3D view at 10^6 points
# (issue 13), under xvfb-run (Mesa llvmpipe), 1400x800 window:
#  1. responsiveness while mapping: the built-in classroom robot drives the
#     classroom loop (10 Hz scans, 15 Hz RGB-D at 320x240) until the live 3D
#     map in the 3D view holds 300 000 points, then for SECONDS (default 60)
#     the console's frame time (each render of the 2D and 3D views) and
#     input latency (a wheel event on the 2D map every 250 ms, posted ->
#     the map's next render) are measured; RUNS runs (default 3).
#     Targets: frame time p95 <= 33 ms, input latency p95 <= 50 ms.
#  2. the 3D view orbiting a saved 3D map of 1.18 M points (the 30 s
#     classroom session at 640x480, `classmate cloud --poses truth`) for 10 s,
#     5 runs. Target: >= 20 frames/s with >= 10^6 points.
# Usage: [PARTS="mapping orbit"] scripts/bench_responsiveness.sh [BUILD_DIR] [SECONDS] [RUNS] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
seconds="${2:-60}"
runs="${3:-3}"
out="${4:-/tmp/classmate_bench_responsiveness}"
mkdir -p "$out"
console="$build/gui/classmate-console"
echo "machine: $(lscpu | grep 'Model name' | sed 's/Model name: *//'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "commit: $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo '+changes')"

parts="${PARTS:-mapping orbit}"
if [[ " $parts " == *" mapping "* ]]; then
echo "## 1. mapping with a 300 000-point cloud in the 3D view, ${seconds} s, ${runs} runs"
for i in $(seq 1 "$runs"); do
  xvfb-run -a -s "-screen 0 1600x1000x24" "$console" --world "$root/resources/worlds/classroom.yaml" \
    --size 1400x800 --seed "$i" --bench-mapping "$seconds" --bench-cloud-points 300000 \
    --bench-json "$out/mapping_$i.json" > "$out/mapping_$i.log" 2>&1
done
python3 - "$out" "$runs" <<'PY'
import json, sys
out, runs = sys.argv[1], int(sys.argv[2])
print("| run | cloud points (start → end) | frame ms p50 / p95 / max | 2D render p95 | 3D render p95 | input latency ms p50 / p95 / max | event loop late p95 | map redraw Hz | process % core |")
print("|---|---|---|---|---|---|---|---|---|")
met = True
for i in range(1, runs + 1):
    d = json.load(open("%s/mapping_%d.json" % (out, i)))
    r = d["responsiveness"]
    f, l, v = r["frame_ms"], r["input_latency_ms"], r["render_ms_by_view"]
    print("| %d | %d → %d | %.1f / %.1f / %.1f | %.1f | %.1f | %.1f / %.1f / %.1f | %.1f | %.1f | %.0f |" % (
        i, r["cloud_points_at_start"], r["cloud_points_at_end"], f["p50"], f["p95"], f["max"], v[0]["p95"], v[1]["p95"],
        l["p50"], l["p95"], l["max"], r["event_loop_late_ms"]["p95"], d["map_redraw_hz"], d["process_cpu_percent"]))
    met = met and r["targets_met"]
print("targets (frame p95 <= 33 ms, input p95 <= 50 ms): %s" % ("met in every run" if met else "MISSED"))
PY

fi

if [[ " $parts " == *" orbit "* ]]; then
echo "## 2. the 3D view orbiting a 640x480 classroom cloud, 10 s, 5 runs"
if [[ ! -f "$out/room640.ply" ]]; then
  "$build/cli/classmate" sim --world "$root/resources/worlds/classroom.yaml" --duration 30 --seed 4 \
    --resolution 640x480 --out "$out/s640.cms" > /dev/null
  "$build/cli/classmate" cloud --input "$out/s640.cms" --out "$out/room640.ply" --poses truth | tail -1
fi
for i in 1 2 3 4 5; do
  xvfb-run -a -s "-screen 0 1600x1000x24" "$console" --no-robot --size 1400x800 --cloud "$out/room640.ply" \
    --bench-orbit 10 --bench-json "$out/orbit_$i.json" > "$out/orbit_$i.log" 2>&1
done
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
print("| run | points | view | frames/s | render ms p50 / p95 |")
print("|---|---|---|---|---|")
fps = []
for i in range(1, 6):
    d = json.load(open("%s/orbit_%d.json" % (out, i)))
    fps.append(d["frames_per_second"])
    print("| %d | %d | %s | %.1f | %.1f / %.1f |" % (i, d["points"], d["view_size"], d["frames_per_second"],
                                                   d["frame_ms"]["p50"], d["frame_ms"]["p95"]))
fps.sort()
print("median %.1f frames/s; target >= 20: %s" % (fps[2], "met" if fps[2] >= 20 else "MISSED"))
PY
fi
