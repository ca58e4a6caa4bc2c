// classmate eval rgbd --dataset DIR|S.cms [--intrinsics fx,fy,cx,cy] [--depth-scale S] [--list]
// RGB-D odometry (engine/rgbd) over consecutive frames of a TUM, Redwood or
// ICL-NUIM folder, or of a session, each pair scored against the reference poses.
// The last stdout line is JSON: {"pairs": [{"i", "j", "trans_err_m",
// "rot_err_deg", "failed", "ms"}]} (errors null where there is no reference).
// --list prints the folder's index as JSON instead (scripts/bench_rgbd.py
// runs Open3D on exactly the frames this tool reads).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "cli/args.h"
#include "cli/eval_commands.h"
#include "engine/io/rgbd_dataset.h"
#include "engine/io/session_reader.h"
#include "engine/rgbd/rgbd_odometry.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate eval rgbd --dataset DIR|SESSION.cms [--intrinsics fx,fy,cx,cy] "
    "[--depth-scale S]\n"
    "                           [--list] [--prior odometry|none]\n"
    "  --dataset      a TUM RGB-D, Redwood (Open3D) or ICL-NUIM folder (docs/evaluation.md), or a\n"
    "                 session (its frames' ground truth is the reference)\n"
    "  --intrinsics   override the layout's intrinsics (pixels)\n"
    "  --depth-scale  override its depth units per metre\n"
    "  --list         print the folder's frames, intrinsics and poses as JSON and stop\n"
    "  --prior        odometry (default) | none: for a session, the wheel odometry between two\n"
    "                 frames gates the odometry's hypotheses, as on the robot (datasets have "
    "none)\n";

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

struct SourceFrame {
  RgbdFrame frame;
  std::optional<Eigen::Isometry3d> world_from_camera;  ///< the reference pose, if known
  std::optional<Eigen::Isometry3d> odom_from_camera;   ///< by wheel odometry: the prior, if used
};

constexpr std::size_t kVerbosePairs = 40;  // one line per pair up to this many

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// Odometry over consecutive frames of `next`, scored where both have a
// reference pose; prints the lines and the JSON summary.
int Evaluate(const std::function<bool(SourceFrame*)>& next) {
  const rgbd::OdometryConfig config;
  bool verbose = true;
  using Clock = std::chrono::steady_clock;
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  std::shared_ptr<const rgbd::PreparedFrame> previous;
  double previous_ms = 0.0;
  int failed = 0;
  SourceFrame source;
  std::optional<Eigen::Isometry3d> previous_pose, previous_odom;
  std::vector<double> trans_errors, rot_errors, times;
  for (std::size_t j = 0; next(&source); ++j) {  // reading files is not odometry: not timed
    const Clock::time_point t0 = Clock::now();
    std::shared_ptr<const rgbd::PreparedFrame> current = rgbd::Prepare(source.frame, config);
    const double prepare_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (j == 0) {
      previous = current, previous_ms = prepare_ms, previous_pose = source.world_from_camera;
      previous_odom = source.odom_from_camera;
      continue;
    }
    const Clock::time_point t1 = Clock::now();
    std::optional<Eigen::Isometry3d> prior;
    if (previous_odom && source.odom_from_camera)
      prior = previous_odom->inverse() * *source.odom_from_camera;
    const rgbd::OdometryResult r =
        rgbd::EstimateOdometry(*previous, *current, config, prior ? &*prior : nullptr);
    // A pair's time: preparing its new frame, and the first pair both.
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t1).count() +
                      prepare_ms + (j == 1 ? previous_ms : 0.0);
    nlohmann::ordered_json e = {{"i", j - 1}, {"j", j}};
    const std::optional<Eigen::Isometry3d>& ti = previous_pose;
    const std::optional<Eigen::Isometry3d>& tj = source.world_from_camera;
    double trans = 0.0, rot = 0.0;
    if (ti && tj && r.ok) {
      const Eigen::Isometry3d error = (ti->inverse() * *tj).inverse() * r.i_from_j;
      trans = error.translation().norm();
      rot = Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI;
      trans_errors.push_back(trans);
      rot_errors.push_back(rot);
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
    times.push_back(ms);
    failed += r.ok ? 0 : 1;
    if (verbose) {
      if (!r.ok)
        std::printf("  %zu-%zu: failed (%s), %.1f ms\n", j - 1, j, r.failure.c_str(), ms);
      else if (ti && tj)
        std::printf(
            "  %zu-%zu: %.2f mm, %.3f deg, %d inliers, overlap %.2f, free space %.3f, %.1f ms\n",
            j - 1, j, trans * 1e3, rot, r.inliers, r.overlap, r.free_space, ms);
      else
        std::printf("  %zu-%zu: no reference; %d inliers, overlap %.2f, %.1f ms\n", j - 1, j,
                    r.inliers, r.overlap, ms);
    }
    previous = current;
    previous_pose = source.world_from_camera;
    previous_odom = source.odom_from_camera;
    verbose = verbose && pairs.size() < kVerbosePairs;
  }
  std::printf("%zu pairs, %d failed", pairs.size(), failed);
  if (!trans_errors.empty())
    std::printf("; error median %.2f mm / %.3f deg, p95 %.2f mm / %.3f deg",
                Quantile(trans_errors, 0.5) * 1e3, Quantile(rot_errors, 0.5),
                Quantile(trans_errors, 0.95) * 1e3, Quantile(rot_errors, 0.95));
  if (!times.empty())
    std::printf("; %.1f ms a pair (median), %.1f frames/s", Quantile(times, 0.5),
                1000.0 / Quantile(times, 0.5));
  std::printf("\n");
  std::cout << nlohmann::ordered_json{{"pairs", pairs}}.dump() << std::endl;
  return 0;
}

// The odometry pose at `stamp` from the last reading before it, moved on at
// its velocities (readings come at 50 Hz: at most 20 ms of arc).
Rigid2 OdometryAt(const OdometryReading& o, double stamp) {
  return o.odom_from_base * ArcMotion(o.linear_velocity, o.angular_velocity, stamp - o.stamp);
}

// A Classmate session (docs/sessions.md) rather than a folder.
bool IsSession(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

}  // namespace

int RunEvalRgbd(int argc, char** argv) {
  std::string dir, intrinsics;
  double depth_scale = 0.0;
  bool list = false;
  bool use_prior = true;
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
    else if (a == "--prior" && has_value) {
      const std::string v = argv[++i];
      ok = v == "odometry" || v == "none";
      use_prior = v == "odometry";
    } else
      ok = false;
    if (!ok) return std::cerr << "classmate eval rgbd: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (dir.empty()) return std::cerr << kUsage, 2;
  try {
    if (IsSession(dir)) {
      if (list || !intrinsics.empty() || depth_scale > 0.0)
        return std::cerr << "classmate eval rgbd: --list, --intrinsics and --depth-scale are for "
                            "dataset folders; a session says its own\n",
               2;
      io::SessionReader reader(dir);
      const std::optional<Eigen::Isometry3d> mount = io::BaseFromCamera(reader.meta());
      if (use_prior && !mount)
        throw std::runtime_error(dir +
                                 ": the META does not give the camera's mount; give --prior none");
      const Eigen::Isometry3d base_from_camera = mount.value_or(Eigen::Isometry3d::Identity());
      std::printf(
          "%s: a session; its RGB-D frames against their ground truth (map_from_camera)%s\n",
          dir.c_str(), use_prior ? ", wheel odometry as the prior" : ", no prior");
      io::SessionRecord record;
      std::optional<OdometryReading> odom;
      return Evaluate([&](SourceFrame* out) {
        while (reader.Next(&record)) {
          if (record.type == io::SessionChunk::kOdom) odom = record.odometry;
          if (record.type != io::SessionChunk::kRgbd) continue;
          out->frame = std::move(record.frame);
          out->world_from_camera.reset();
          out->odom_from_camera.reset();
          if (record.has_truth) out->world_from_camera = record.frame_truth.map_from_camera;
          if (use_prior && odom)
            out->odom_from_camera = Lift(OdometryAt(*odom, out->frame.stamp)) * base_from_camera;
          return true;
        }
        return false;
      });
    }
    io::RgbdDataset dataset = io::OpenRgbdDataset(dir);
    if (!intrinsics.empty() && !ParseIntrinsics(intrinsics, &dataset.intrinsics))
      return std::cerr << "classmate eval rgbd: --intrinsics wants fx,fy,cx,cy (fx, fy not 0)\n", 2;
    if (depth_scale > 0.0) dataset.depth_scale = depth_scale;
    for (const std::string& w : dataset.warnings) std::cerr << "warning: " << w << "\n";
    if (list) return std::cout << Listing(dataset).dump() << std::endl, 0;

    std::printf("%s: %s layout, %zu frames, fx %.1f fy %.1f cx %.1f cy %.1f, %.0f depth units/m\n",
                dir.c_str(), dataset.layout.c_str(), dataset.frames.size(), dataset.intrinsics.fx,
                dataset.intrinsics.fy, dataset.intrinsics.cx, dataset.intrinsics.cy,
                dataset.depth_scale);
    std::size_t next = 0;
    return Evaluate([&](SourceFrame* out) {
      if (next >= dataset.frames.size()) return false;
      out->frame = io::LoadRgbdFrame(dataset, next);
      out->world_from_camera = dataset.frames[next].world_from_camera;
      ++next;
      return true;
    });
  } catch (const std::exception& ex) {
    std::cerr << "classmate eval rgbd: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
