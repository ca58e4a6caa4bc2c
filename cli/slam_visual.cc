#include "cli/slam_visual.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/io/session_reader.h"

namespace classmate::cli {
namespace {

bool LooksLikeSession(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof(magic));
  return in && std::string(magic, 8) == "CLMTSESS";  // io/session_format.h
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
  rgbd::VisualLinker linker;
  const auto start = std::chrono::steady_clock::now();
  io::SessionRecord record;
  while (reader.Next(&record)) {
    if (record.type != io::SessionChunk::kRgbd) continue;
    const std::optional<Rigid2> estimate = slam::InterpolatePose(laser, record.frame.stamp);
    if (!estimate) continue;
    // Between the frames' stamps: the graph carries each onto the scans
    // nearest them (slam::ScanTrajectory::BetweenNodes).
    if (std::optional<rgbd::VisualLink> link = linker.Add(record.frame, *base_from_camera, *estimate))
      run.links.push_back(*link);
  }
  run.stats = linker.stats();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace classmate::cli
