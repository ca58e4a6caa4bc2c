// classmate slam --input LOG --trajectory OUT.txt [--map OUT.yaml] [--config FILE] [--strict]
// Runs the 2D LiDAR graph SLAM on a CARMEN log or ROS1 bag and writes the
// optimised pose of every scan. The last line on stdout is a JSON summary.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/config_file.h"
#include "engine/io/log_data.h"
#include "engine/io/map_writer.h"
#include "engine/io/trajectory_io.h"
#include "engine/slam/slam_2d.h"

namespace classmate::cli {
namespace {

void Usage() {
  std::cerr << "usage: classmate slam --input LOG --trajectory OUT.txt [--map OUT.yaml] [--config FILE.yaml]\n"
               "                      [--strict]\n"
               "  LOG: CARMEN log (.clf/.log, optionally .gz) or ROS1 bag (.bag)\n"
               "  --strict: stop at the first malformed record (exit 1) instead of skipping it\n";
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

}  // namespace

int RunSlam(int argc, char** argv) {
  std::string input, trajectory_path, map_path, config_path;
  io::ReadOptions read_options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    bool ok = true;
    if (a == "--input") ok = value(&input);
    else if (a == "--trajectory") ok = value(&trajectory_path);
    else if (a == "--map") ok = value(&map_path);
    else if (a == "--config") ok = value(&config_path);
    else if (a == "--strict") read_options.strict = true;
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
  const auto start = std::chrono::steady_clock::now();
  try {
    slam::SlamConfig config;
    if (!config_path.empty()) LoadSlamConfig(config_path, &config);
    const io::LogData log = io::ReadLog(input, read_options);
    for (std::size_t k = 0; k < log.warnings.size() && k < 20; ++k) std::cerr << "warning: " << log.warnings[k] << "\n";
    if (log.warnings.size() > 20) std::cerr << "warning: ... " << log.warnings.size() - 20 << " more skipped records\n";

    slam::Slam2D slam(config);
    ProgressBar progress(log.scans.size());
    std::size_t o = 0;
    for (std::size_t k = 0; k < log.scans.size(); ++k) {
      const LaserScan& scan = log.scans[k];
      // Odometry up to the first reading at or after the scan, so that the
      // scan's odometry pose is interpolated rather than extrapolated.
      while (o < log.odometry.size() && log.odometry[o].stamp < scan.stamp) slam.AddOdometry(log.odometry[o++]);
      if (o < log.odometry.size()) slam.AddOdometry(log.odometry[o++]);
      slam.AddScan(scan);
      progress.Update(k + 1);
    }
    slam.Finish();

    std::vector<io::StampedPose> poses;
    for (const slam::TrajectoryPose& p : slam.Trajectory()) poses.push_back({p.stamp, p.global_from_base});
    io::WriteTrajectory(trajectory_path, poses);
    if (!map_path.empty()) {
      io::WriteRosMap(map_path, slam.BuildMap());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double data = log.scans.back().stamp - log.scans.front().stamp;
    const slam::SlamStats s = slam.stats();
    std::printf(
        "{\"input\": \"%s\", \"scans\": %d, \"nodes\": %d, \"submaps\": %d, \"loop_searches\": %d, "
        "\"loop_closures\": %d, \"correlative_searches\": %d, \"rejected_matches\": %d, \"skipped_records\": %zu, \"data_seconds\": %.3f, "
        "\"wall_seconds\": %.3f, \"realtime_factor\": %.2f}\n",
        input.c_str(), s.scans, s.nodes, s.submaps, s.loop_searches, s.loop_closures, s.correlative_searches, s.rejected_matches,
        log.warnings.size(), data, wall, wall > 0 ? data / wall : 0.0);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "classmate slam: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
