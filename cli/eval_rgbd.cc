// classmate eval rgbd --dataset DIR [--intrinsics fx,fy,cx,cy] [--depth-scale S] [--list]
// RGB-D odometry (engine/rgbd) over consecutive frames of a TUM, Redwood or
// ICL-NUIM folder, each pair scored against the dataset's reference poses.
// The last stdout line is JSON: {"pairs": [{"i", "j", "trans_err_m",
// "rot_err_deg", "failed", "ms"}]} (errors null where there is no reference).
// --list prints the folder's index as JSON instead (scripts/bench_rgbd.py
// runs Open3D on exactly the frames this tool reads).

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/args.h"
#include "cli/eval_commands.h"
#include "engine/io/rgbd_dataset.h"
#include "engine/rgbd/rgbd_odometry.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate eval rgbd --dataset DIR [--intrinsics fx,fy,cx,cy] [--depth-scale S] "
    "[--list]\n"
    "  --dataset      a TUM RGB-D, Redwood (Open3D) or ICL-NUIM folder (docs/evaluation.md)\n"
    "  --intrinsics   override the layout's intrinsics (pixels)\n"
    "  --depth-scale  override its depth units per metre\n"
    "  --list         print the folder's frames, intrinsics and poses as JSON and stop\n";

bool ParseIntrinsics(const std::string& s, CameraIntrinsics* k) {
  std::stringstream in(s);
  double v[4];
  std::string part;
  for (double& x : v) {
    if (!std::getline(in, part, ',') || !ParseNumber(part, &x)) return false;
  }
  if (std::getline(in, part, ',')) return false;
  k->fx = v[0], k->fy = v[1], k->cx = v[2], k->cy = v[3];
  return k->fx != 0.0 && k->fy != 0.0;
}

nlohmann::ordered_json Listing(const io::RgbdDataset& d) {
  nlohmann::ordered_json j;
  j["layout"] = d.layout;
  const CameraIntrinsics& k = d.intrinsics;
  j["intrinsics"] = {{"width", k.width}, {"height", k.height}, {"fx", k.fx},
                     {"fy", k.fy},       {"cx", k.cx},         {"cy", k.cy}};
  j["depth_scale"] = d.depth_scale;
  j["frames"] = nlohmann::ordered_json::array();
  for (const io::RgbdDatasetFrame& f : d.frames) {
    nlohmann::ordered_json e = {
        {"stamp", f.stamp}, {"color", f.color_path}, {"depth", f.depth_path}};
    if (f.world_from_camera) {
      const Eigen::Matrix4d& m = f.world_from_camera->matrix();
      std::vector<double> rows;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) rows.push_back(m(r, c));
      e["world_from_camera"] = rows;
    } else {
      e["world_from_camera"] = nullptr;
    }
    j["frames"].push_back(e);
  }
  return j;
}

}  // namespace

int RunEvalRgbd(int argc, char** argv) {
  std::string dir, intrinsics;
  double depth_scale = 0.0;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--dataset" && has_value)
      dir = argv[++i];
    else if (a == "--intrinsics" && has_value)
      intrinsics = argv[++i];
    else if (a == "--depth-scale" && has_value)
      ok = ParseNumber(argv[++i], &depth_scale) && depth_scale > 0.0;
    else if (a == "--list")
      list = true;
    else
      ok = false;
    if (!ok) return std::cerr << "classmate eval rgbd: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (dir.empty()) return std::cerr << kUsage, 2;
  try {
    io::RgbdDataset dataset = io::OpenRgbdDataset(dir);
    if (!intrinsics.empty() && !ParseIntrinsics(intrinsics, &dataset.intrinsics))
      return std::cerr << "classmate eval rgbd: --intrinsics wants fx,fy,cx,cy (fx, fy not 0)\n", 2;
    if (depth_scale > 0.0) dataset.depth_scale = depth_scale;
    for (const std::string& w : dataset.warnings) std::cerr << "warning: " << w << "\n";
    if (list) return std::cout << Listing(dataset).dump() << std::endl, 0;

    const rgbd::OdometryConfig config;
    std::printf("%s: %s layout, %zu frames, fx %.1f fy %.1f cx %.1f cy %.1f, %.0f depth units/m\n",
                dir.c_str(), dataset.layout.c_str(), dataset.frames.size(), dataset.intrinsics.fx,
                dataset.intrinsics.fy, dataset.intrinsics.cx, dataset.intrinsics.cy,
                dataset.depth_scale);
    using Clock = std::chrono::steady_clock;
    nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
    std::shared_ptr<const rgbd::PreparedFrame> previous;
    double previous_ms = 0.0;
    int failed = 0;
    for (std::size_t j = 0; j < dataset.frames.size(); ++j) {
      const RgbdFrame frame =
          io::LoadRgbdFrame(dataset, j);  // reading files is not odometry: not timed
      const Clock::time_point t0 = Clock::now();
      std::shared_ptr<const rgbd::PreparedFrame> current = rgbd::Prepare(frame, config);
      const double prepare_ms =
          std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      if (j == 0) {
        previous = current, previous_ms = prepare_ms;
        continue;
      }
      const Clock::time_point t1 = Clock::now();
      const rgbd::OdometryResult r = rgbd::EstimateOdometry(*previous, *current, config);
      // A pair's time: preparing its new frame, and the first pair both.
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t1).count() +
                        prepare_ms + (j == 1 ? previous_ms : 0.0);
      nlohmann::ordered_json e = {{"i", j - 1}, {"j", j}};
      const auto& ti = dataset.frames[j - 1].world_from_camera;
      const auto& tj = dataset.frames[j].world_from_camera;
      double trans = 0.0, rot = 0.0;
      if (ti && tj && r.ok) {
        const Eigen::Isometry3d error = (ti->inverse() * *tj).inverse() * r.i_from_j;
        trans = error.translation().norm();
        rot = Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI;
        e["trans_err_m"] = Rounded(trans, 1e6);
        e["rot_err_deg"] = Rounded(rot, 1e4);
      } else {
        e["trans_err_m"] = nullptr;
        e["rot_err_deg"] = nullptr;
      }
      e["failed"] = !r.ok;
      e["ms"] = Rounded(ms, 1e2);
      e["inliers"] = r.inliers;
      e["overlap"] = Rounded(r.overlap, 1e3);
      e["free_space"] = Rounded(r.free_space, 1e3);
      if (!r.ok) e["reason"] = r.failure;
      pairs.push_back(e);
      failed += r.ok ? 0 : 1;
      if (!r.ok)
        std::printf("  %zu-%zu: failed (%s), %.1f ms\n", j - 1, j, r.failure.c_str(), ms);
      else if (ti && tj)
        std::printf(
            "  %zu-%zu: %.2f mm, %.3f deg, %d inliers, overlap %.2f, free space %.3f, %.1f ms\n",
            j - 1, j, trans * 1e3, rot, r.inliers, r.overlap, r.free_space, ms);
      else
        std::printf("  %zu-%zu: no reference; %d inliers, overlap %.2f, %.1f ms\n", j - 1, j,
                    r.inliers, r.overlap, ms);
      previous = current;
    }
    std::printf("%zu pairs, %d failed\n", pairs.size(), failed);
    std::cout << nlohmann::ordered_json{{"pairs", pairs}}.dump() << std::endl;
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "classmate eval rgbd: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
