#!/usr/bin/env bash
# The console mapping live: runs classmate-console under xvfb-run on the
# built-in robot in the Sunflower classroom, drives the classroom loop
# (ScriptedDrive::ClassroomLoop, through the normal command path, so the
# robot's safety layer applies) for SECONDS (default 60), and reports the map
# view's redraw rate and the CPU use of the engine's threads (slam-local,
# slam-global, slam-map), of the GUI thread and of the whole process, as % of
# one core. Targets: redraw >= 5 Hz, engine <= 25 % of one core. Usage:
#   scripts/bench_console.sh [BUILD_DIR] [SECONDS] [OUT_DIR]
# Writes OUT_DIR/bench_console.json and a screenshot of the end beside it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
seconds="${2:-60}"
out="${3:-/tmp/classmate_bench_console}"
mkdir -p "$out"
echo "machine: $(lscpu | grep 'Model name' | sed 's/Model name: *//'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "commit: $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo '+changes')"
xvfb-run -a -s "-screen 0 1600x1000x24" "$build/gui/classmate-console" \
  --world "$root/resources/worlds/classroom.yaml" --size 1400x800 \
  --bench-mapping "$seconds" --bench-json "$out/bench_console.json" > "$out/bench_console.log" 2>&1
python3 - "$out/bench_console.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
s = r.get("slam", {})
print("| measured s | map redraw Hz | 3D redraw Hz | snapshots/s | engine % core (local / global / map) | GUI thread % | render threads % | process % | scans | nodes | loop closures | latency p99 ms | occupied cells |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
e = r["engine_threads_cpu_percent"]
print("| %.1f | %.1f | %.1f | %.1f | %.1f (%.1f / %.1f / %.1f) | %.1f | %.1f | %.1f | %d | %d | %d | %.1f | %d |" % (
    r["seconds"], r["map_redraw_hz"], r["scene_redraw_hz"], r["snapshots_per_second"], r["engine_cpu_percent"],
    e.get("slam-local", 0), e.get("slam-global", 0), e.get("slam-map", 0), r["gui_thread_cpu_percent"],
    r["render_threads_cpu_percent"], r["process_cpu_percent"], s.get("scans", 0), s.get("nodes", 0),
    s.get("loop_closures", 0), s.get("latency_p99_ms", 0), s.get("occupied_cells", 0)))
print("targets (redraw >= 5 Hz, engine <= 25 %% of one core): %s" % ("met" if r["targets_met"] else "MISSED"))
print("goals missed by the drive: %d; all threads: %s" % (r["drive"]["goals_missed"],
      ", ".join("%s %.1f" % kv for kv in sorted(r["threads_cpu_percent"].items(), key=lambda kv: -kv[1]))))
PY
