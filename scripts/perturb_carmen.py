#!/usr/bin/env python3
"""Makes a Freiburg CARMEN log harder, for the large-loop benchmark of
docs/benchmarks.md ("held-out proxies"):

* a dark stretch: the laser goes dark (FLASER lines dropped) while the
  odometry there turns by an extra DEG_PER_M degrees per metre driven, so
  that when the laser returns the estimate is metres and tens of degrees off
  -- beyond the loop-closure window, as on a long campus loop. Only the ODOM
  lines' poses change (by composing the original increments, biased inside
  the stretch);
* a short-sighted stretch (--clip-range M): every return beyond M metres is
  "no return" (the log's range_max), as in open outdoor areas where few
  returns are within range; odometry may drift there too (--clip-deg-per-m).

Stamps, velocities and the other scans are untouched, so the log's Freiburg
relations still score it.

  scripts/perturb_carmen.py IN.clf.gz OUT.clf --dark-from S --dark-to S --deg-per-m D
  scripts/perturb_carmen.py IN.clf.gz OUT.clf --clip-range 6 --clip-from S --clip-to S [--clip-deg-per-m D]

S are seconds from the first record; both kinds may be combined.
"""
import argparse
import gzip
import math


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], math.remainder(a[2] + b[2], 2 * math.pi))


def between(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return (c * dx + s * dy, -s * dx + c * dy, math.remainder(b[2] - a[2], 2 * math.pi))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("input")
    p.add_argument("output")
    p.add_argument("--dark-from", type=float, default=0.0)
    p.add_argument("--dark-to", type=float, default=0.0)
    p.add_argument("--deg-per-m", type=float, default=0.0, help="odometry heading bias in the dark stretch")
    p.add_argument("--clip-range", type=float, help="metres; farther returns become no return")
    p.add_argument("--clip-from", type=float, default=0.0)
    p.add_argument("--clip-to", type=float, default=0.0)
    p.add_argument("--clip-deg-per-m", type=float, default=0.0, help="odometry heading bias in the clipped stretch")
    a = p.parse_args()
    if a.dark_to <= a.dark_from and a.clip_range is None:
        p.error("nothing to do: give --dark-from/--dark-to and/or --clip-range with --clip-from/--clip-to")
    range_max = 80.0  # the reader's default without a "# laser:" header
    opener = gzip.open if a.input.endswith(".gz") else open
    first = None
    previous = None  # original pose of the previous ODOM line
    pose = None      # perturbed pose
    dropped = kept = clipped = 0
    with opener(a.input, "rt") as src, open(a.output, "w") as out:
        for line in src:
            t = line.split()
            if not t or t[0] not in ("ODOM", "FLASER"):
                if line.startswith("# laser:") and "range_max" in line.split():
                    words = line.split()
                    range_max = float(words[words.index("range_max") + 1])
                out.write(line)
                continue
            stamp = float(t[7]) if t[0] == "ODOM" else float(t[2 + int(t[1]) + 6])
            first = stamp if first is None else first
            dark = a.dark_from <= stamp - first < a.dark_to
            short = a.clip_range is not None and a.clip_from <= stamp - first < a.clip_to
            if t[0] == "FLASER":
                if dark:
                    dropped += 1
                    continue
                kept += 1
                if short:
                    n = int(t[1])
                    for i in range(2, 2 + n):
                        if float(t[i]) > a.clip_range:
                            t[i] = "%.2f" % range_max
                            clipped += 1
                    line = " ".join(t) + "\n"
                out.write(line)
                continue
            original = (float(t[1]), float(t[2]), float(t[3]))
            if previous is None:
                pose = original
            else:
                d = between(previous, original)
                bias = a.deg_per_m if dark else a.clip_deg_per_m if short else 0.0
                if bias:
                    d = (d[0], d[1], d[2] + math.radians(bias) * math.hypot(d[0], d[1]))
                pose = compose(pose, d)
            previous = original
            t[1:4] = ["%.6f" % pose[0], "%.6f" % pose[1], "%.6f" % pose[2]]
            out.write(" ".join(t) + "\n")
    print("scans kept %d, dropped %d (dark %.0f-%.0f s, %.2f deg/m); %d returns clipped" %
          (kept, dropped, a.dark_from, a.dark_to, a.deg_per_m, clipped))


if __name__ == "__main__":
    main()
