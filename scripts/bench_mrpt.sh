#!/bin/bash
# The peer column of docs/benchmarks.md "2D SLAM (Freiburg)": MRPT's icp-slam
# (Debian's mrpt-apps, not installed by setup.sh: `sudo apt-get install
# mrpt-apps`) on the three logs, with its shipped classic configuration
# (file paths changed, 3D window and scene off; nothing tuned), scored by
# `classmate eval relations`. Usage:
#   scripts/bench_mrpt.sh [BUILD_DIR] [OUT_DIR]
#
# icp-slam writes one row per rawlog entry and no stamps. carmen2rawlog
# writes an action (odometry) and an observation (the scan) per FLASER line,
# so row 2k+1 is the pose at scan k; the script checks the count, and scoring
# MRPT's own odometry rows the same way reproduces raw odometry's error.
set -euo pipefail
BUILD=${1:-build-slam}
OUT=${2:-/tmp/classmate_bench_mrpt}
DATA=$(cd "$(dirname "$0")/../.." && pwd)/shared/data/slam2d
CLASSMATE=$BUILD/cli/classmate
INI=/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini
for tool in carmen2rawlog icp-slam; do
  command -v $tool > /dev/null || { echo "$tool not found: sudo apt-get install mrpt-apps" >&2; exit 1; }
done
mkdir -p "$OUT"
echo "MRPT $(dpkg-query -W -f='${Version}' mrpt-apps 2>/dev/null || echo '?'), $INI"
printf "| log | wall s | RSS MiB | icp-slam trans m (mean ± std) | rot deg (mean ± std) | its odometry rows, trans m |\n"
printf "|---|---|---|---|---|---|\n"
for log in intel aces mit-csail; do
  dir=$OUT/$log
  rm -rf "$dir" && mkdir -p "$dir"
  zcat "$DATA/$log.clf.gz" > "$dir/$log.log"
  carmen2rawlog -q -w -i "$dir/$log.log" -o "$dir/$log.rawlog" > "$dir/carmen2rawlog.out" 2>&1
  sed -e "s|^rawlog_file=.*|rawlog_file=$dir/$log.rawlog|" -e "s|^logOutput_dir=.*|logOutput_dir=$dir/out|" \
      -e "s|^SHOW_PROGRESS_3D_REAL_TIME=.*|SHOW_PROGRESS_3D_REAL_TIME=0|" -e "s|^SAVE_3D_SCENE=.*|SAVE_3D_SCENE=0|" \
      "$INI" > "$dir/icp-slam.ini"
  /usr/bin/time -v -o "$dir/time" icp-slam "$dir/icp-slam.ini" > "$dir/icp-slam.out" 2>&1
  for rows in estimated odometry; do
    python3 - "$dir/$log.log" "$dir/out/log_${rows}_path.txt" "$dir/$rows.txt" <<'PY'
import sys
log, path, out = sys.argv[1:4]
stamps = [f[-3] for f in (line.split() for line in open(log)) if f and f[0] == 'FLASER']
rows = [l.split() for l in open(path) if l.strip()]
if len(rows) != 2 * len(stamps):
    sys.exit("%s: %d rows for %d scans: cannot pair" % (path, len(rows), len(stamps)))
with open(out, 'w') as o:
    for k, s in enumerate(stamps):
        o.write("%s %s %s %s\n" % (s, rows[2 * k + 1][1], rows[2 * k + 1][2], rows[2 * k + 1][3]))
PY
  done
  est=$("$CLASSMATE" eval relations --trajectory "$dir/estimated.txt" --relations "$DATA/$log.relations")
  odo=$("$CLASSMATE" eval relations --trajectory "$dir/odometry.txt" --relations "$DATA/$log.relations")
  wall=$(grep 'Elapsed (wall clock)' "$dir/time" | awk '{print $NF}')
  rss_kb=$(grep 'Maximum resident set size' "$dir/time" | awk '{print $NF}')
  python3 - "$log" "$wall" "$rss_kb" "$est" "$odo" <<'PY'
import json, sys
log, wall, rss, e, o = sys.argv[1], sys.argv[2], int(sys.argv[3]), json.loads(sys.argv[4]), json.loads(sys.argv[5])
m, s = wall.split(':')[-2:]
print("| %s | %.1f | %.0f | %.4f ± %.4f | %.2f ± %.2f | %.4f |" % (
    log, float(m) * 60 + float(s), rss / 1024, e["trans_mean_m"], e["trans_std_m"], e["rot_mean_deg"],
    e["rot_std_deg"], o["trans_mean_m"]))
PY
done
