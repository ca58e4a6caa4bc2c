// classmate cloud --input SESSION.cms --out ROOM.ply [--poses slam|truth] [--voxel M]
// The 3D map of issue 13: the session's RGB-D frames placed on the robot's
// trajectory — the 2D SLAM's, optimised, by default; the simulator's ground
// truth with --poses truth — and merged into a coloured, voxel-filtered
// cloud (engine/rgbd/voxel_cloud.h), written as binary PLY. The last stdout
// line is JSON: {"frames", "points", "dropped", "voxel_m", "poses"}.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "engine/eval/reference_map.h"
#include "engine/io/log_data.h"
#include "engine/io/log_replay.h"
#include "engine/io/ply_file.h"
#include "engine/io/session_reader.h"
#include "engine/nav/depth_obstacle_layer.h"
#include "engine/nav/dwa_controller.h"
#include "engine/nav/obstacle_tracker.h"
#include "engine/rgbd/voxel_cloud.h"
#include "engine/slam/slam_2d.h"
#include "engine/world/floor_plan.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate cloud --input SESSION.cms --out ROOM.ply [--poses slam|truth] [--voxel M]\n"
    "  --poses  slam (default): the batch 2D SLAM's optimised trajectory from the session's scans "
    "and\n"
    "           odometry; truth: the simulator's ground truth (a simulated session)\n"
    "  --voxel  voxel edge, m (default 0.02; 0.005..0.5)\n";

}  // namespace

int RunCloud(int argc, char** argv) {
  std::string input, out, poses = "slam";
  rgbd::VoxelCloudConfig config;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--input" && has_value)
      input = argv[++i];
    else if (a == "--out" && has_value)
      out = argv[++i];
    else if (a == "--poses" && has_value) {
      poses = argv[++i];
      ok = poses == "slam" || poses == "truth";
    } else if (a == "--voxel" && has_value)
      ok = ParseNumber(argv[++i], &config.voxel) && config.voxel >= 0.005 && config.voxel <= 0.5;
    else
      ok = false;
    if (!ok) return std::cerr << "classmate cloud: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (input.empty() || out.empty()) return std::cerr << kUsage, 2;
  try {
    std::vector<slam::TrajectoryPose> trajectory;
    // The people, left out as the navigator leaves them out of its depth
    // layer: the laser tracker on the map (SLAM's, or for --poses truth the
    // world's laser reference), discs of a track's radius and a margin.
    nav::ObstacleTracker tracker;
    if (poses == "slam") {
      const io::LogData log = io::ReadLog(input);
      slam::Slam2D slam;
      io::ReplayInStampOrder(
          log, [&](const OdometryReading& o) { return slam.AddOdometry(o), true; },
          [&](const LaserScan& scan) { return slam.AddScan(scan, log.base_from_laser), true; });
      slam.Finish();
      trajectory = slam.Trajectory();
      tracker.SetMap(slam.BuildMap());
    }
    io::SessionReader reader(input);
    const std::optional<Eigen::Isometry3d> base_from_camera = io::BaseFromCamera(reader.meta());
    if (poses == "truth" && !reader.meta().world_file.empty()) {
      const world::World world = world::LoadWorldFile(reader.meta().world_file);
      const MapLimits limits = world::CoveringLimits(world, 0.05, 0.5);
      tracker.SetMap(
          eval::ReferenceMap(world, limits, Rigid2(), reader.meta().lidar_height.value_or(0.2)));
    }
    const Rigid2 base_from_laser = reader.meta().base_from_laser.value_or(Rigid2());
    if (poses == "slam" && !base_from_camera)
      throw std::runtime_error(
          input + ": the META does not give the camera's mount (camera.lidar_from_camera)");
    rgbd::VoxelCloud cloud(config);
    io::SessionRecord record;
    int frames = 0, unplaced = 0;
    while (reader.Next(&record)) {
      if (record.type == io::SessionChunk::kScan) {
        std::optional<Rigid2> map_from_base;
        if (poses == "truth" && record.has_truth) map_from_base = record.scan_truth.map_from_base;
        if (poses == "slam") map_from_base = slam::InterpolatePose(trajectory, record.scan.stamp);
        if (map_from_base)
          tracker.Update(record.scan.stamp, *map_from_base * base_from_laser, record.scan);
      }
      if (record.type != io::SessionChunk::kRgbd) continue;
      std::optional<Eigen::Isometry3d> map_from_camera;
      if (poses == "truth") {
        if (record.has_truth) map_from_camera = record.frame_truth.map_from_camera;
      } else if (const std::optional<Rigid2> p = slam::InterpolatePose(trajectory, record.frame.stamp)) {
        map_from_camera = Lift(*p) * *base_from_camera;
      }
      if (!map_from_camera) {
        ++unplaced;
        continue;
      }
      std::vector<rgbd::ExcludedDisc> people;
      for (const nav::TrackedObstacle& o : tracker.tracks())
        if (nav::PersonLike(o)) people.push_back({o.position, o.radius + nav::kPersonDepthMargin});
      cloud.AddFrame(record.frame, *map_from_camera, people);
      ++frames;
    }
    if (frames == 0)
      throw std::runtime_error(
          input + ": no RGB-D frame could be placed (" + std::to_string(unplaced) +
          " frames; a session with the camera, and for --poses truth a simulated one)");
    const std::vector<ColouredPoint> points = cloud.Points();
    io::WritePly(out, points);
    std::printf(
        "%s: %d frames placed by %s (%d without a pose), %zu points at %.3f m voxels, %llu "
        "dropped\n",
        input.c_str(), frames, poses.c_str(), unplaced, points.size(), config.voxel,
        static_cast<unsigned long long>(cloud.dropped()));
    std::printf("  written to %s\n", out.c_str());
    std::cout << nlohmann::ordered_json{{"frames", frames},
                                        {"points", points.size()},
                                        {"dropped", cloud.dropped()},
                                        {"voxel_m", config.voxel},
                                        {"poses", poses}}
                     .dump()
              << std::endl;
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "classmate cloud: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
