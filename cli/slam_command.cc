// classmate slam --input LOG --trajectory OUT.txt [--map OUT.yaml] [--config FILE] [--strict] [--online]
// Runs the 2D LiDAR graph SLAM on a CARMEN log or ROS1 bag and writes the
// optimised pose of every scan. The last line on stdout is a JSON summary.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "cli/commands.h"
#include "cli/config_file.h"
#include "cli/slam_online.h"
#include "cli/slam_visual.h"
#include "engine/io/log_data.h"
#include "engine/io/log_replay.h"
#include "engine/io/map_writer.h"
#include "engine/io/ply_file.h"
#include "engine/io/trajectory_io.h"
#include "engine/slam/slam_2d.h"

namespace classmate::cli {
namespace {

void Usage() {
  std::cerr << "usage: classmate slam --input LOG --trajectory OUT.txt [--map OUT.yaml] [--config FILE.yaml]\n"
               "                      [--strict] [--online [--realtime F]] [--initial-pose X,Y,YAW_DEG]\n"
               "                      [--resume MAP.cmap | --localize MAP [--localizer L]] [--memory-log FILE]\n"
               "                      [--camera on|off] [--cloud OUT.ply]\n"
               "  LOG: CARMEN log (.clf/.log, optionally .gz), ROS1 bag (.bag) or session (.cms)\n"
               "  --strict: stop at the first malformed record (exit 1) instead of skipping it\n"
               "  --online: exactly the console's engine (threads, collator, snapshots, no batch\n"
               "            refinement), as fast as it can; --realtime F streams the log at F x real time\n"
               "  --initial-pose: the robot's pose in the map frame at the first scan\n"
               "  --memory-log FILE: (--online) resident memory, nodes and submaps every 60 s of data\n"
               "  --cloud OUT.ply: (--online, a session with a camera) the console's live 3D map built\n"
               "            beside, written at the end; the memory log gains its columns\n"
               "  --resume MAP.cmap: continue mapping on a saved map (online; starts at its last pose\n"
               "            unless --initial-pose)\n"
               "  --localizer matcher|mcl[:laser|:amcl]: with --localize, scan matching (default) or seed\n"
               "            000's particle filter with its beam model U (mcl, mcl:laser) or the likelihood\n"
               "            field (mcl:amcl); a log has no camera for the fused model\n"
               "  --beam-model F.json: (mcl) the beam model's q, delta, lambda from learn-beam-model\n"
               "  --localize MAP: localize on a saved map (.cmap or map_server .yaml; online; global\n"
               "            localization unless --initial-pose); the trajectory is the pose at each scan\n"
               "  --map OUT.yaml: the final map (map_server YAML + PGM; online mapping also OUT.cmap)\n"
               "  --camera on|off: (sessions with the camera) RGB-D odometry between keyframes joins\n"
               "            the pose graph (default on; batch: it maps the laser alone first, for the\n"
               "            registrations' prior; online: local SLAM's motion is the prior, as in the\n"
               "            console); off: laser and wheel odometry alone\n";
}

class ProgressBar {
 public:
  explicit ProgressBar(std::size_t total) : total_(total), enabled_(isatty(STDERR_FILENO) == 1) {}
  void Update(std::size_t done) {
    if (!enabled_ || total_ == 0) return;
    const int percent = static_cast<int>(100 * done / total_);
    if (percent == last_) return;
    last_ = percent;
    const int width = 40, filled = percent * width / 100;
    std::fprintf(stderr, "\r[%s%s] %3d%% (%zu/%zu scans)", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), percent, done, total_);
    if (done == total_) std::fprintf(stderr, "\n");
  }

 private:
  std::size_t total_;
  bool enabled_;
  int last_ = -1;
};


bool ParseLocalizer(const std::string& text, OnlineRunOptions* options) {
  if (text == "matcher" || text == "mcl" || text == "mcl:laser" || text == "mcl:amcl") {
    options->localizer = text == "mcl:amcl" ? "amcl" : text == "matcher" ? "matcher" : "laser";
    return true;
  }
  return false;
}

bool ParsePose(const std::string& text, Rigid2* pose) {
  double v[3];
  char sep1 = 0, sep2 = 0;
  std::istringstream in(text);
  in >> v[0] >> sep1 >> v[1] >> sep2 >> v[2];
  if (!in || sep1 != ',' || sep2 != ',' || in.peek() != std::char_traits<char>::eof()) return false;
  *pose = Rigid2(v[0], v[1], v[2] * M_PI / 180.0);
  return true;
}

struct Summary {
  std::string input, mode;
  slam::SlamStats stats;
  std::size_t skipped = 0;
  double data = 0.0, wall = 0.0;
  const OnlineRunResult* online = nullptr;
  const VisualLinkRun* visual = nullptr;
};

void PrintSummary(const Summary& s) {
  const slam::SlamStats& t = s.stats;
  std::printf(
      "{\"input\": \"%s\", \"mode\": \"%s\", \"scans\": %d, \"nodes\": %d, \"submaps\": %d, "
      "\"loop_searches\": %d, \"loop_closures\": %d, \"global_searches\": %d, \"global_closures\": %d, "
      "\"rejected_closures\": %d, \"tracking_breaks\": %d, "
      "\"correlative_searches\": %d, \"rejected_matches\": %d, \"degenerate_matches\": %d, "
      "\"degenerate_nodes_unsearched\": %d, \"recoveries_held_along_weak_axis\": %d, "
      "\"optimizations\": %d, \"trimmed_submaps\": %d, "
      "\"dropped_readings\": %llu, \"skipped_records\": %zu, \"data_seconds\": %.3f, \"wall_seconds\": %.3f, "
      "\"realtime_factor\": %.2f",
      s.input.c_str(), s.mode.c_str(), t.scans, t.nodes, t.submaps, t.loop_searches, t.loop_closures,
      t.global_searches, t.global_closures, t.rejected_closures, t.tracking_breaks, t.correlative_searches,
      t.rejected_matches, t.degenerate_matches, t.degenerate_nodes_unsearched, t.recoveries_held_along_weak_axis,
      t.optimizations, t.trimmed_submaps,
      static_cast<unsigned long long>(t.dropped_readings), s.skipped, s.data, s.wall,
      s.wall > 0 ? s.data / s.wall : 0.0);
  if (s.online != nullptr) {
    std::printf(", \"snapshots\": %zu, \"tracked_scans\": %zu, \"relocalizations\": %d, \"latency_p50_ms\": %.2f, "
                "\"latency_p99_ms\": %.2f, \"latency_max_ms\": %.2f",
                s.online->snapshots, s.online->tracked_scans, s.online->stats.relocalizations, s.online->latency_p50_ms,
                s.online->latency_p99_ms, s.online->latency_max_ms);
    const slam::SnapshotStats& st = s.online->stats;
    if (s.online->mode != slam::SlamMode::kLocalization && st.camera_frames > 0) {
      std::printf(", \"camera_frames\": %d, \"camera_keyframes\": %d, \"camera_links\": %d, \"camera_failures\": %d, "
                  "\"camera_links_in_graph\": %d, \"camera_frames_dropped\": %llu",
                  st.camera_frames, st.camera_keyframes, st.camera_links, st.camera_failures, st.visual_constraints,
                  static_cast<unsigned long long>(st.camera_frames_dropped));
    }
    if (const auto& c = s.online->cloud) {
      std::printf(", \"cloud_frames\": %llu, \"cloud_points\": %zu, \"cloud_keyframes\": %d, "
                  "\"cloud_keyframes_replaced\": %llu, \"cloud_frames_no_room\": %llu, "
                  "\"cloud_frames_dropped\": %llu, \"cloud_frames_unplaced\": %llu, \"landmark_keyframes\": %d",
                  static_cast<unsigned long long>(s.online->frames), c->stats.points, c->stats.keyframes,
                  static_cast<unsigned long long>(c->stats.keyframes_replaced),
                  static_cast<unsigned long long>(c->stats.frames_no_room),
                  static_cast<unsigned long long>(c->frames_dropped),
                  static_cast<unsigned long long>(c->frames_unplaced), c->landmarks.keyframes);
    }
  }
  if (s.visual != nullptr) {
    std::printf(", \"camera_keyframes\": %d, \"camera_links\": %d, \"camera_failures\": %d, \"camera_links_in_graph\": %d, "
                "\"camera_seconds\": %.3f",
                s.visual->stats.keyframes, s.visual->stats.links, s.visual->stats.failures, s.visual->in_graph,
                s.visual->seconds);
  }
  std::printf("}\n");
}

slam::SlamStats FromSnapshot(const slam::SnapshotStats& s) {
  slam::SlamStats t;
  t.scans = s.scans;
  t.nodes = s.nodes;
  t.submaps = s.submaps;
  t.correlative_searches = s.correlative_searches;
  t.rejected_matches = s.rejected_matches;
  t.degenerate_matches = s.degenerate_matches;
  t.recoveries_held_along_weak_axis = s.recoveries_held_along_weak_axis;
  t.degenerate_nodes_unsearched = s.degenerate_nodes_unsearched;
  t.loop_searches = s.loop_searches;
  t.loop_closures = s.loop_closures;
  t.global_searches = s.global_searches;
  t.global_closures = s.global_closures;
  t.rejected_closures = s.rejected_closures;
  t.tracking_breaks = s.tracking_breaks;
  t.optimizations = s.optimizations;
  t.trimmed_submaps = s.trimmed_submaps;
  t.dropped_readings = s.dropped_readings;
  return t;
}

std::vector<slam::TrajectoryPose> LaserOnlyTrajectory(const io::LogData& log, const slam::SlamConfig& config,
                                                      const Rigid2& base_from_laser,
                                                      const std::optional<Rigid2>& initial_pose) {
  slam::Slam2D slam(config, initial_pose.value_or(Rigid2()));
  io::ReplayInStampOrder(
      log, [&](const OdometryReading& o) { return slam.AddOdometry(o), true; },
      [&](const LaserScan& scan) { return slam.AddScan(scan, base_from_laser), true; });
  slam.Finish();
  return slam.Trajectory();
}

}  // namespace

int RunSlam(int argc, char** argv) {
  std::string input, trajectory_path, map_path, config_path;
  io::ReadOptions read_options;
  bool online = false;
  OnlineRunOptions online_options;
  std::optional<Rigid2> initial_pose;
  bool use_camera = true;
  std::string cloud_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    std::string text;
    bool ok = true;
    if (a == "--input") ok = value(&input);
    else if (a == "--trajectory") ok = value(&trajectory_path);
    else if (a == "--map") ok = value(&map_path);
    else if (a == "--config") ok = value(&config_path);
    else if (a == "--strict") read_options.strict = true;
    else if (a == "--online") online = true;
    else if (a == "--realtime") ok = value(&text) && (online_options.realtime_factor = std::atof(text.c_str())) > 0.0;
    else if (a == "--initial-pose") {
      Rigid2 pose;
      ok = value(&text) && ParsePose(text, &pose);
      initial_pose = pose;
    } else if (a == "--resume") ok = value(&online_options.resume) && (online = true);
    else if (a == "--localize") ok = value(&online_options.localize) && (online = true);
    else if (a == "--localizer") ok = value(&text) && ParseLocalizer(text, &online_options);
    else if (a == "--beam-model") ok = value(&online_options.beam_model);
    else if (a == "--memory-log") ok = value(&online_options.memory_log);
    else if (a == "--cloud") ok = value(&cloud_path);
    else if (a == "--camera") ok = value(&text) && (text == "on" || text == "off") && ((use_camera = text == "on"), true);
    else if (a == "--help" || a == "-h") return Usage(), 0;
    else ok = false;
    if (!ok) {
      std::cerr << "classmate slam: bad argument '" << a << "'\n";
      Usage();
      return 2;
    }
  }
  if (input.empty() || trajectory_path.empty()) {
    Usage();
    return 2;
  }
  if ((online_options.realtime_factor > 0.0 || !online_options.memory_log.empty() || !cloud_path.empty()) &&
      !online) {
    std::cerr << "classmate slam: --realtime, --memory-log and --cloud need --online\n";
    return 2;
  }
  if (!cloud_path.empty() && !online_options.localize.empty()) {
    std::cerr << "classmate slam: --cloud builds the 3D map while mapping, not with --localize\n";
    return 2;
  }
  online_options.cloud = !cloud_path.empty();
  online_options.camera_links = use_camera;
  if (online_options.localize.empty() && (online_options.localizer != "matcher")) {
    std::cerr << "classmate slam: --localizer needs --localize MAP\n";
    return 2;
  }
  if (!online_options.beam_model.empty() && online_options.localizer != "laser") {
    std::cerr << "classmate slam: --beam-model needs --localizer mcl (the beam model U)\n";
    return 2;
  }
  if (!online_options.resume.empty() && !online_options.localize.empty()) {
    std::cerr << "classmate slam: --resume (continue mapping) and --localize exclude each other\n";
    return 2;
  }
  online_options.map_from_base_at_start = initial_pose;
  const auto start = std::chrono::steady_clock::now();
  try {
    slam::SlamConfig config;
    if (!config_path.empty()) LoadSlamConfig(config_path, &config);
    const io::LogData log = io::ReadLog(input, read_options);
    for (std::size_t k = 0; k < log.warnings.size() && k < 20; ++k) std::cerr << "warning: " << log.warnings[k] << "\n";
    if (log.warnings.size() > 20) std::cerr << "warning: ... " << log.warnings.size() - 20 << " more skipped records\n";
    const Rigid2 base_from_laser = log.base_from_laser;
    // The camera's links (on by default) and the 3D map read the session's frames.
    const bool camera = (online_options.cloud || use_camera) && online_options.localize.empty() &&
                        SessionHasCamera(input);
    if (online_options.cloud && !camera)
      throw std::runtime_error("--cloud: " + input + " has no camera frames to build a 3D map from");
    if (online && camera) online_options.frames_session = input;

    Summary summary;
    summary.input = input;
    std::vector<io::StampedPose> poses;
    OccupancyGrid map;
    OnlineRunResult online_result;
    VisualLinkRun visual;
    if (online) {
      // The map (online mapping): the native file beside the map_server one.
      if (!map_path.empty() && online_options.localize.empty()) online_options.save_map = map_path;
      online_result = RunOnline(log, config, base_from_laser, online_options);
      if (!online_result.frames_warning.empty())
        std::cerr << "warning: the camera's frames end early: " << online_result.frames_warning << "\n";
      if (!cloud_path.empty()) {
        if (!online_result.cloud || !online_result.cloud->points)
          throw std::runtime_error("the 3D map holds nothing: no frame could be placed");
        io::WritePly(cloud_path, *online_result.cloud->points);
      }
      summary.mode = std::string("online ") + slam::ModeName(online_result.mode);
      for (const slam::TrajectoryPose& p : online_result.trajectory) poses.push_back({p.stamp, p.map_from_base});
      summary.stats = FromSnapshot(online_result.stats);
      summary.online = &online_result;
    } else {
      summary.mode = "batch";
      slam::Slam2D slam(config, initial_pose.value_or(Rigid2()));
      // The camera's links: registered with the laser-only trajectory's
      // motion as the prior (a first pass; wheel odometry's heading drifts
      // out of the registration's gate), then joined to the graph once the
      // scans at both their ends are in it (the batch collator holds a scan
      // until odometry passes it).
      if (camera) {
        visual = LinkSessionFrames(input, log, LaserOnlyTrajectory(log, config, base_from_laser, initial_pose));
      }
      std::size_t next_link = 0;
      auto add_links = [&](double up_to) {
        for (; next_link < visual.links.size() && visual.links[next_link].stamp_to <= up_to; ++next_link) {
          const rgbd::VisualLink& l = visual.links[next_link];
          // False when both ends fall on one graph node (or on none).
          if (slam.AddRelativeConstraint(l.stamp_from, l.stamp_to, l.from_from_to, l.translation_sigma,
                                         l.rotation_sigma, l.huber_scale))
            ++visual.in_graph;
        }
      };
      ProgressBar progress(log.scans.size());
      std::size_t k = 0;
      io::ReplayInStampOrder(
          log, [&](const OdometryReading& o) { return slam.AddOdometry(o), true; },
          [&](const LaserScan& scan) {
            slam.AddScan(scan, base_from_laser);
            add_links(scan.stamp - 1.0);
            progress.Update(++k);
            return true;
          });
      slam.Flush();
      add_links(std::numeric_limits<double>::infinity());
      slam.Finish();
      if (!visual.links.empty() || visual.stats.keyframes > 0) summary.visual = &visual;
      for (const slam::TrajectoryPose& p : slam.Trajectory()) poses.push_back({p.stamp, p.map_from_base});
      if (!map_path.empty()) map = slam.BuildMap();
      summary.stats = slam.stats();
    }
    io::WriteTrajectory(trajectory_path, poses);
    if (!map_path.empty() && !online) io::WriteRosMap(map_path, map);
    summary.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.data = log.scans.back().stamp - log.scans.front().stamp;
    summary.skipped = log.warnings.size();
    PrintSummary(summary);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "classmate slam: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
