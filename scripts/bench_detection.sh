#!/usr/bin/env bash
# Seed 001's Table 1 our way (docs/perception.md, docs/benchmarks.md): the
# detection experiment on the shipped worlds with furniture (none seen in
# training) and on generated rooms from seeds the detector never saw, then
# the totals over all obstacles.
#   scripts/bench_detection.sh [BUILD_DIR] [RUNS] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(dirname "$here")"
build="${1:-$repo/build}"
runs="${2:-6}"
out="${3:-$(mktemp -d -t classmate-detection.XXXXXX)}"
mkdir -p "$out"
worlds=()
for w in classroom playroom corridor_rooms maze; do worlds+=("$repo/resources/worlds/$w.yaml"); done
for s in 900000 900001 900002 900003; do worlds+=("generated:$s"); done
for w in "${worlds[@]}"; do
  name="$(basename "${w%.yaml}")"; name="${name/:/_}"
  "$build/cli/classmate" experiment detection --world "$w" --runs "$runs" --seed 1 --json "$out/$name.json" \
    | sed "s|^|$name: |" | grep -v "wrote"
done
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
folder = sys.argv[1]
rows = [json.load(open(os.path.join(folder, f))) for f in sorted(os.listdir(folder)) if f.endswith(".json")]
n = sum(r["obstacles"] for r in rows)
total = {"obstacles": n, "worlds": len(rows), "modalities": {}}
for m in ("lidar", "rgbd", "fused", "fused_detector"):
    det = sum(r["modalities"][m]["detected"] for r in rows)
    tp = sum(r["modalities"][m]["true_reports"] for r in rows)
    fp = sum(r["modalities"][m]["false_reports"] for r in rows)
    total["modalities"][m] = {"recall": det / n if n else 0, "precision": tp / (tp + fp) if tp + fp else 0}
boxes = sum(r["child_boxes_4m"] for r in rows)
total["child_recall_4m"] = sum(r["child_recall_4m"] * r["child_boxes_4m"] for r in rows) / boxes if boxes else 0
total["map50_mean_over_worlds"] = sum(r["map50"] for r in rows) / len(rows)
ts = sum(r["track_seconds"] for r in rows)
total["id_switches_per_100s"] = 100 * sum(r["id_switches"] for r in rows) / ts if ts else 0
total["detector_ms_median"] = sorted(r["detector_ms"]["median"] for r in rows)[len(rows) // 2]
total["perception_ms_median"] = sorted(r["perception_ms"]["median"] for r in rows)[len(rows) // 2]
print(json.dumps(total))
PY
