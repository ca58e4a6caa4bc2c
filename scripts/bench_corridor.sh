#!/usr/bin/env bash
# Issue 13's laser-degenerate corridor (resources/worlds/corridor.yaml): for each
# seed, a 120 s drive between its two places with the wheels' radii 1 % off
# either way and the wheelbase 2 %, mapped four ways — batch and online (the
# console's engine), without and with the camera's keyframe links — and scored
# against the simulator's truth (ATE RMSE as is / aligned). Usage:
#   scripts/bench_corridor.sh [BUILD_DIR] [OUT_DIR] [SEEDS...]   (default seeds 1..5)
# Sessions (≈ 215 MB each) are kept in OUT_DIR and reused.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-/tmp/classmate_bench_corridor}"
shift $(( $# > 2 ? 2 : $# ))
seeds=${*:-1 2 3 4 5}
classmate="$build/cli/classmate"
mkdir -p "$out"
echo "machine: $(lscpu | grep 'Model name' | sed 's/Model name: *//'), $(nproc) cores; commit $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo '+changes')"
echo "| seed | batch, laser + wheels | batch + camera | online, laser + wheels | online + camera |"
echo "|---|---|---|---|---|"
for seed in $seeds; do
  session="$out/corridor_seed$seed.cms"
  [ -f "$session" ] || "$classmate" sim --world "$root/resources/worlds/corridor.yaml" --duration 120 --seed "$seed" \
                          --route west,east --wheel-errors 0.01,-0.01,0.02 --out "$session" > /dev/null
  line="| $seed"
  for mode in "--camera off" "" "--online --camera off" "--online"; do
    # shellcheck disable=SC2086  # $mode is two words or none
    "$classmate" slam $mode --input "$session" --trajectory "$out/trajectory.txt" > "$out/slam.json" 2> /dev/null
    ate=$("$classmate" eval ate --trajectory "$out/trajectory.txt" --session "$session" | tail -1)
    line="$line | $(python3 -c 'import json, sys; a = json.loads(sys.argv[1]); print("%.4f / %.4f m" % (a["trans_m"]["rmse"], a["aligned_trans_m"]["rmse"]))' "$ate")"
  done
  echo "$line |"
done
