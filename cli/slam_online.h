#pragma once
// `classmate slam --online`: a log through exactly the console's engine path
// (collator, engine threads, snapshots; no batch refinement), as fast as it
// can or paced at a multiple of real time, in any of the console's modes:
// mapping, continue mapping on a saved map (--resume), localization on a
// saved map (--localize); with the session's camera, the live 3D map beside
// (--cloud).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/cloud/cloud_mapper.h"
#include "engine/common/grid.h"
#include "engine/io/log_data.h"
#include "engine/slam/scan_trajectory.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/slam_snapshot.h"

namespace classmate::cli {

struct OnlineRunOptions {
  double realtime_factor = 0.0;  ///< > 0: stream the log at this multiple of real time
  /// The robot's pose in the map frame at the first scan (mapping: the
  /// map's anchor; resumed and localization: where it stands on the map).
  std::optional<Rigid2> map_from_base_at_start;
  std::string resume;    ///< continue mapping on this .cmap
  std::string localize;  ///< localize on this map (.cmap or map_server .yaml)
  /// With `localize`: "matcher" (slam::MapLocalizer), or seed 000's particle
  /// filter with the beam model ("laser") or the likelihood field ("amcl").
  std::string localizer = "matcher";
  std::string beam_model;  ///< with localizer "laser": a learn-beam-model file instead of the seed's q
  std::string save_map;  ///< mapping: write the final map (STEM.cmap, STEM.yaml, STEM.pgm)
  /// Non-empty: every `memory_log_period` seconds of data, a line
  /// "data_s rss_mib nodes submaps trimmed_submaps" is appended here.
  std::string memory_log;
  double memory_log_period = 60.0;
  /// Mapping, non-empty: the RGB-D frames of this session stream beside the
  /// scans, in stamp order (each after the odometry that brackets it), to
  /// the engine (OnlineSlamOptions::camera: its keyframes' links join the
  /// pose graph) and, with `cloud`, into the console's live 3D map
  /// (cloud::CloudMapper, fed every snapshot as the console feeds it; the
  /// memory log then also has its columns). Not paced, the replay waits for
  /// both to take each frame, so none is dropped.
  std::string frames_session;
  bool camera_links = true;
  bool cloud = false;
};

struct OnlineRunResult {
  slam::SlamMode mode = slam::SlamMode::kMapping;
  /// Mapping: every scan at its final optimised pose; localization: the pose
  /// estimated when the scan came in.
  std::vector<slam::TrajectoryPose> trajectory;
  OccupancyGrid map;          ///< mapping: the composed map at the end
  slam::SnapshotStats stats;  ///< of the final snapshot
  std::size_t snapshots = 0;
  std::size_t tracked_scans = 0;  ///< snapshots reporting `tracking`
  double latency_p50_ms = 0.0, latency_p99_ms = 0.0, latency_max_ms = 0.0;  ///< scan -> snapshot, every scan
  /// With `cloud`: the live 3D map at the end (after a flush).
  std::shared_ptr<const cloud::CloudSnapshot> cloud;
  std::uint64_t frames = 0;  ///< of `frames_session`, handed on
  std::string frames_warning;  ///< why the frames ended early (a corrupt chunk), if they did
};

/// @throws std::exception (bad map file, bad configuration) with a message.
OnlineRunResult RunOnline(const io::LogData& log, const slam::SlamConfig& config, const Rigid2& base_from_laser,
                          const OnlineRunOptions& options);

}  // namespace classmate::cli
