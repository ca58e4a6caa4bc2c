#!/usr/bin/env python3
"""RGB-D odometry, ours beside Open3D's, in one run on the same frames.

For each dataset folder (default: ../shared/data/rgbd's Redwood, ICL-NUIM and
TUM samples) this runs `classmate eval rgbd` (pinned to one core) and
Open3D's `compute_rgbd_odometry` (hybrid term, its defaults, all cores) on
consecutive pairs, and prints one markdown table for docs/benchmarks.md.

Open3D's `success` flag is true even when nothing matches, so its failures
are read off the information matrix instead: info[5,5] counts its
correspondences, and a pair fails when fewer than 30 % of the pixels found
one (the threshold Open3D's own reconstruction system applies to fragment
pairs). Both answers are scored with the same error:
E = (T_i^-1 T_j)^-1 * estimate, translation |t(E)|, rotation angle(E).

Times are the fastest of --repeat runs (default 5) of each: the machines we
measure on are shared, and the same pair's time varies twofold between runs
minutes apart; the answers are the same every run (both are deterministic).

Usage: scripts/bench_rgbd.py [--build BUILD] [--repeat N] [DATASET_DIR...]
Needs python3-open3d (Debian); installs nothing itself.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "..", "shared", "data", "rgbd")


def ours(classmate, folder, repeat):
    best = None
    for _ in range(repeat):
        out = subprocess.run(["taskset", "-c", "0", classmate, "eval", "rgbd", "--dataset", folder],
                             check=True, capture_output=True, text=True).stdout
        run = {(p["i"], p["j"]): p for p in json.loads(out.strip().splitlines()[-1])["pairs"]}
        if best is None:
            best = run
        for key, p in run.items():  # the same answer every run (deterministic); the fastest time
            best[key]["ms"] = min(best[key]["ms"], p["ms"])
    return best


def errors(reference, estimate):
    e = np.linalg.inv(reference) @ estimate
    angle = math.degrees(math.acos(max(-1.0, min(1.0, (np.trace(e[:3, :3]) - 1) / 2))))
    return float(np.linalg.norm(e[:3, 3])), angle


def open3d_pairs(classmate, folder, repeat):
    import open3d as o3d
    listing = json.loads(subprocess.run([classmate, "eval", "rgbd", "--dataset", folder, "--list"],
                                        check=True, capture_output=True, text=True).stdout.strip().splitlines()[-1])
    k = listing["intrinsics"]
    camera = o3d.camera.PinholeCameraIntrinsic(k["width"], k["height"], k["fx"], k["fy"], k["cx"], k["cy"])
    frames = []
    for f in listing["frames"]:
        color = o3d.io.read_image(f["color"])
        depth = o3d.io.read_image(f["depth"])
        frames.append(o3d.geometry.RGBDImage.create_from_color_and_depth(
            color, depth, depth_scale=listing["depth_scale"], depth_trunc=4.0, convert_rgb_to_intensity=True))
    option = o3d.pipelines.odometry.OdometryOption()
    jacobian = o3d.pipelines.odometry.RGBDOdometryJacobianFromHybridTerm()
    result = {}
    pixels = k["width"] * k["height"]
    for j in range(1, len(frames)):
        i = j - 1
        ms = float("inf")
        for _ in range(repeat):
            t0 = time.perf_counter()
            # source j, target i: the transform maps j's points into i's frame (i_from_j)
            success, trans, info = o3d.pipelines.odometry.compute_rgbd_odometry(
                frames[j], frames[i], camera, np.identity(4), jacobian, option)
            ms = min(ms, (time.perf_counter() - t0) * 1e3)
        fitness = info[5, 5] / pixels
        entry = {"success_flag": bool(success), "fitness": fitness, "failed": not success or fitness < 0.3, "ms": ms}
        wi, wj = listing["frames"][i]["world_from_camera"], listing["frames"][j]["world_from_camera"]
        if wi and wj:
            ref = np.linalg.inv(np.array(wi).reshape(4, 4)) @ np.array(wj).reshape(4, 4)
            entry["trans_err_m"], entry["rot_err_deg"] = errors(ref, np.asarray(trans))
        result[(i, j)] = entry
    return result, o3d.__version__


def cell(p):
    if p.get("trans_err_m") is None:
        return "no reference"
    return "%.2f mm, %.3f°" % (p["trans_err_m"] * 1e3, p["rot_err_deg"])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--repeat", type=int, default=5, help="runs of each; the fastest time is kept")
    parser.add_argument("datasets", nargs="*")
    args = parser.parse_args()
    classmate = os.path.join(args.build, "cli", "classmate")
    folders = args.datasets or [os.path.join(DATA, d) for d in ("redwood_sample", "icl_nuim_livingroom", "tum_fr1_pair")]
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    print("commit %s, %d cores, fastest of %d runs" % (commit, os.cpu_count(), args.repeat))
    print("| dataset | pair | ours: error | ours: verdict | ours ms (1 core) | Open3D: error | Open3D: success flag, fitness | Open3D verdict | Open3D ms (%d cores) |"
          % os.cpu_count())
    print("|---|---|---|---|---|---|---|---|---|")
    version = "?"
    for folder in folders:
        mine = ours(classmate, folder, args.repeat)
        theirs, version = open3d_pairs(classmate, folder, args.repeat)
        for key in sorted(mine):
            a, b = mine[key], theirs.get(key, {})
            print("| %s | %d–%d | %s | %s | %.1f | %s | %s, %.2f | %s | %.0f |" % (
                os.path.basename(folder.rstrip("/")), key[0] + 1, key[1] + 1,
                "—" if a["failed"] else cell(a), "failed" if a["failed"] else "pose", a["ms"],
                cell(b), b.get("success_flag"), b.get("fitness", float("nan")),
                "failed" if b.get("failed") else "pose", b.get("ms", float("nan"))))
    print("Open3D %s" % version)
    return 0


if __name__ == "__main__":
    sys.exit(main())
