#include "cli/slam_visual.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/io/session_reader.h"
#include "engine/slam/odometry_model.h"

namespace classmate::cli {
namespace {

bool LooksLikeSession(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof(magic));
  return in && std::string(magic, 8) == "CLMTSESS";  // io/session_format.h
}

// The scan stamp nearest `stamp` (scans sorted by stamp).
double NearestScan(const std::vector<LaserScan>& scans, double stamp) {
  const auto it = std::lower_bound(scans.begin(), scans.end(), stamp,
                                   [](const LaserScan& s, double t) { return s.stamp < t; });
  if (it == scans.end()) return scans.back().stamp;
  if (it == scans.begin()) return it->stamp;
  return stamp - std::prev(it)->stamp < it->stamp - stamp ? std::prev(it)->stamp : it->stamp;
}

}  // namespace

bool SessionHasCamera(const std::string& path) {
  if (!LooksLikeSession(path)) return false;
  io::SessionReader reader(path);
  if (!io::BaseFromCamera(reader.meta())) return false;
  const nlohmann::json meta = nlohmann::json::parse(reader.meta_json(), nullptr, false);
  // A live recording may not say; the simulator says "enabled" false for --no-camera.
  if (meta.is_discarded() || !meta.is_object() || !meta.contains("camera")) return true;
  const nlohmann::json& camera = meta.at("camera");
  if (!camera.is_object() || !camera.contains("enabled") || !camera.at("enabled").is_boolean())
    return true;
  return camera.at("enabled").get<bool>();
}

VisualLinkRun LinkSessionFrames(const std::string& path, const io::LogData& log,
                                const std::vector<slam::TrajectoryPose>& laser) {
  VisualLinkRun run;
  if (log.scans.empty() || log.odometry.empty() || !LooksLikeSession(path)) return run;
  io::SessionReader reader(path);
  const std::optional<Eigen::Isometry3d> base_from_camera = io::BaseFromCamera(reader.meta());
  if (!base_from_camera) return run;
  // Fed up to just past each frame (the buffer keeps 10 s, and links span
  // at most max_gap_seconds).
  slam::OdometryBuffer odometry;
  std::size_t next_reading = 0;
  rgbd::VisualLinker linker;
  const auto start = std::chrono::steady_clock::now();
  io::SessionRecord record;
  while (reader.Next(&record)) {
    if (record.type != io::SessionChunk::kRgbd) continue;
    while (next_reading < log.odometry.size() &&
           log.odometry[next_reading].stamp <= record.frame.stamp + 0.2) {
      odometry.Add(log.odometry[next_reading++]);
    }
    const std::optional<Rigid2> estimate = slam::InterpolatePose(laser, record.frame.stamp);
    if (!estimate) continue;
    std::optional<rgbd::VisualLink> link = linker.Add(record.frame, *base_from_camera, *estimate);
    if (!link) continue;
    // From the frames' stamps to the nearest scans' (a few tens of
    // milliseconds apart), by wheel odometry over that short while.
    const double scan_from = NearestScan(log.scans, link->stamp_from);
    const double scan_to = NearestScan(log.scans, link->stamp_to);
    const std::optional<Rigid2> o_sf = odometry.PoseAt(scan_from),
                                o_ff = odometry.PoseAt(link->stamp_from);
    const std::optional<Rigid2> o_ft = odometry.PoseAt(link->stamp_to),
                                o_st = odometry.PoseAt(scan_to);
    if (!o_sf || !o_ff || !o_ft || !o_st || scan_from == scan_to) continue;
    link->from_from_to = Between(*o_sf, *o_ff) * link->from_from_to * Between(*o_ft, *o_st);
    link->stamp_from = scan_from;
    link->stamp_to = scan_to;
    run.links.push_back(*link);
  }
  run.stats = linker.stats();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace classmate::cli
