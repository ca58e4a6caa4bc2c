#!/bin/bash
# Reproduces the "Localization (issue 14)" tables of docs/benchmarks.md:
#  1. `classmate experiment localization` (100 runs of 30 s, seed 1) on the
#     classroom and the playroom: fused, laser-only, visual-only and
#     AMCL-equivalent filters on the same runs;
#  2. the Freiburg intel log localized, laser only, on the map our SLAM makes
#     of it, against the SLAM trajectory; with the seed's q and with the q
#     learn-beam-model fits to the log.
# Usage: scripts/bench_localization.sh [BUILD_DIR] [OUT_DIR] [RUNS]
# (about 45 CPU-minutes per world at 100 runs on this machine; the worlds run
# one after the other)
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-/tmp/classmate_bench_localization}
RUNS=${3:-100}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
CLASSMATE=$BUILD/cli/classmate
DATA=$ROOT/../shared/data/slam2d
mkdir -p "$OUT"
echo "commit $(git -C "$ROOT" rev-parse --short HEAD), $(nproc) cores"
for world in classroom playroom; do
  "$CLASSMATE" experiment localization --world "$ROOT/resources/worlds/$world.yaml" --runs "$RUNS" --seed 1 \
    --json "$OUT/$world.json"
done
# intel: our SLAM's map and trajectory, then the particle filter on that map.
"$CLASSMATE" slam --input "$DATA/intel.clf.gz" --trajectory "$OUT/intel_slam.txt" --map "$OUT/intel.yaml" | tail -1
"$CLASSMATE" slam --input "$DATA/intel.clf.gz" --localize "$OUT/intel.yaml" --localizer mcl --initial-pose 0,0,0 \
  --trajectory "$OUT/intel_mcl.txt" | tail -1
"$CLASSMATE" eval ate --trajectory "$OUT/intel_mcl.txt" --reference "$OUT/intel_slam.txt" | sed -n 2p
"$CLASSMATE" learn-beam-model --input "$DATA/intel.clf.gz" --map "$OUT/intel.yaml" --reference "$OUT/intel_slam.txt" \
  --write "$OUT/intel_beam.json" | sed -n 1,3p
"$CLASSMATE" slam --input "$DATA/intel.clf.gz" --localize "$OUT/intel.yaml" --localizer mcl --initial-pose 0,0,0 \
  --beam-model "$OUT/intel_beam.json" --trajectory "$OUT/intel_mcl_em.txt" | tail -1
"$CLASSMATE" eval ate --trajectory "$OUT/intel_mcl_em.txt" --reference "$OUT/intel_slam.txt" | sed -n 2p
# The share of scans farther than 0.3 m from the reference, and the 95th percentile.
python3 - "$OUT" <<'PY'
import math, sys
out = sys.argv[1]
ref = {round(float(l.split()[0]), 6): list(map(float, l.split())) for l in open(out + "/intel_slam.txt")
       if l.strip() and not l.startswith("#")}
for name in ("intel_mcl.txt", "intel_mcl_em.txt"):
    e = []
    for l in open(out + "/" + name):
        if not l.strip() or l.startswith("#"):
            continue
        p = list(map(float, l.split()))
        q = ref.get(round(p[0], 6))
        if q:
            e.append(math.hypot(p[1] - q[1], p[2] - q[2]))
    e.sort()
    print("%s: %d scans, median %.4f m, p95 %.4f m, farther than 0.3 m: %.1f %%"
          % (name, len(e), e[len(e) // 2], e[int(0.95 * len(e))], 100.0 * sum(x > 0.3 for x in e) / len(e)))
PY
