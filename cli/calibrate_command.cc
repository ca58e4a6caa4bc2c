// classmate calibrate --input SESSION.cms [--initial X,Y,Z,ROLL,PITCH,YAW] [--lidar-height H]
//                     [--max-views N] [--write FILE.yaml]
// The camera's mount on the LiDAR (laser_from_camera, seed 001's eq. 2)
// estimated from a recorded drive (engine/rgbd/mount_calibration.h). The
// last stdout line is JSON: {"x", "y", "z" (m), "roll_deg", "pitch_deg",
// "yaw_deg"} of the camera in the laser frame, the convention of
// `classmate sim --camera-mount`, with "sigma" beside.

#include <cstdio>
#include <deque>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "engine/io/camera_mount_file.h"
#include "engine/io/session_reader.h"
#include "engine/rgbd/mount_calibration.h"
#include "engine/sim/rgbd_camera.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate calibrate --input SESSION.cms [--initial X,Y,Z,ROLL,PITCH,YAW] "
    "[--lidar-height H]\n"
    "                           [--max-views N] [--write FILE.yaml]\n"
    "  --input         a session with laser scans, odometry and RGB-D frames (simulated or "
    "recorded)\n"
    "  --initial       where to start: the robot description's mount (default: the built-in "
    "robot's,\n"
    "                  0.05,0,0.45,0,5,0), metres and degrees, the convention of `sim "
    "--camera-mount`\n"
    "  --lidar-height  the laser plane above the floor, m (default: the session's lidar.height)\n"
    "  --max-views     camera frames used, at most (default 600)\n"
    "  --write         write the mount as YAML (atomically) for `sim --camera-mount-file` and\n"
    "                  `classmate-robot --camera-mount-file`\n";

constexpr double kMaxSkew = 0.02;  // s between a frame and the scan it is paired with

bool ParseMount(const std::string& s, MountPose* m) {
  std::stringstream in(s);
  double v[6];
  std::string part;
  for (double& x : v)
    if (!std::getline(in, part, ',') || !ParseNumber(part, &x)) return false;
  if (std::getline(in, part, ',')) return false;
  *m = {v[0], v[1], v[2], v[3], v[4], v[5]};
  return true;
}

}  // namespace

int RunCalibrate(int argc, char** argv) {
  std::string input, write;
  const sim::CameraMount builtin;
  MountPose initial{builtin.epsilon.x(), builtin.epsilon.y(), builtin.epsilon.z(),
                    builtin.roll_deg,    builtin.pitch_deg,   builtin.yaw_deg};
  double lidar_height = 0.0, max_views = 600;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--input" && has_value)
      input = argv[++i];
    else if (a == "--write" && has_value)
      write = argv[++i];
    else if (a == "--initial" && has_value)
      ok = ParseMount(argv[++i], &initial);
    else if (a == "--lidar-height" && has_value)
      ok = ParseNumber(argv[++i], &lidar_height) && lidar_height > 0.0;
    else if (a == "--max-views" && has_value)
      ok = ParseNumber(argv[++i], &max_views) && max_views >= 10;
    else
      ok = false;
    if (!ok) return std::cerr << "classmate calibrate: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (input.empty()) return std::cerr << kUsage, 2;
  try {
    io::SessionReader reader(input);
    const io::SessionMeta& meta = reader.meta();
    rgbd::CalibrationConfig config;
    if (lidar_height > 0.0)
      config.lidar_height = lidar_height;
    else if (meta.lidar_height)
      config.lidar_height = *meta.lidar_height;
    else
      return std::cerr << "classmate calibrate: " << input
                       << " does not say the laser's height; give --lidar-height\n",
             1;
    const Rigid2 base_from_laser = meta.base_from_laser.value_or(Rigid2());

    // Pair each frame with the scan nearest in time (within kMaxSkew), in one pass.
    std::vector<rgbd::CalibrationView> views;
    std::deque<RgbdFrame> pending;  // frames waiting for the next scan
    LaserScan last_scan;
    bool have_scan = false;
    OdometryReading odom;
    auto pair = [&](RgbdFrame&& frame, const LaserScan& scan) {
      if (static_cast<double>(views.size()) >= max_views) return;
      rgbd::CalibrationView v;
      v.laser_points = rgbd::LaserPointsAt(scan, base_from_laser, odom.linear_velocity,
                                           odom.angular_velocity, frame.stamp);
      v.frame = std::move(frame);
      views.push_back(std::move(v));
    };
    io::SessionRecord record;
    int frames = 0, scans = 0;
    while (reader.Next(&record)) {
      if (record.type == io::SessionChunk::kOdom) {
        odom = record.odometry;
      } else if (record.type == io::SessionChunk::kScan) {
        ++scans;
        for (RgbdFrame& f : pending)
          if (std::abs(f.stamp - record.scan.stamp) <= kMaxSkew) pair(std::move(f), record.scan);
        pending.clear();
        last_scan = record.scan;
        have_scan = true;
      } else if (record.type == io::SessionChunk::kRgbd) {
        ++frames;
        if (have_scan && std::abs(record.frame.stamp - last_scan.stamp) <= kMaxSkew) {
          pair(std::move(record.frame), last_scan);
        } else {
          pending.push_back(std::move(record.frame));
          if (pending.size() > 3) pending.pop_front();
        }
      }
    }
    std::printf(
        "%s: %d scans, %d camera frames, %zu paired within %.0f ms; laser %.3f m above the floor\n",
        input.c_str(), scans, frames, views.size(), kMaxSkew * 1e3, config.lidar_height);
    if (views.empty()) {
      std::cerr << "classmate calibrate: " << input << ": no camera frame with a scan within "
                << kMaxSkew * 1e3 << " ms (a session recorded with the camera is needed)\n";
      return 1;
    }
    const rgbd::MountCalibration c = rgbd::CalibrateMount(views, initial, config);
    std::printf(
        "  %d views used, %d floor points (RMS %.1f mm), %d laser returns on camera surfaces (RMS "
        "%.1f mm)\n",
        c.views, c.floor_points, c.floor_rms_m * 1e3, c.surface_points, c.surface_rms_m * 1e3);
    if (!c.ok) {
      std::cerr << "classmate calibrate: " << c.failure << "\n";
      return 1;
    }
    std::printf(
        "  the mount, with its formal standard deviation (what the data determine; not the error "
        "of\n"
        "  the assumptions: a flat floor, a level laser):\n");
    std::printf("  x %.4f ± %.4f m, y %.4f ± %.4f m, z %.4f ± %.4f m\n", c.mount.x, c.sigma[0],
                c.mount.y, c.sigma[1], c.mount.z, c.sigma[2]);
    std::printf("  roll %.3f ± %.3f deg, pitch %.3f ± %.3f deg, yaw %.3f ± %.3f deg\n",
                c.mount.roll_deg, c.sigma[3], c.mount.pitch_deg, c.sigma[4], c.mount.yaw_deg,
                c.sigma[5]);
    std::printf("  as an option: --camera-mount %.4f,%.4f,%.4f,%.3f,%.3f,%.3f\n", c.mount.x,
                c.mount.y, c.mount.z, c.mount.roll_deg, c.mount.pitch_deg, c.mount.yaw_deg);
    if (!write.empty()) {
      io::CameraMountFile file;
      file.mount = c.mount;
      file.sigma =
          MountPose{c.sigma[0], c.sigma[1], c.sigma[2], c.sigma[3], c.sigma[4], c.sigma[5]};
      file.source = input;
      io::WriteCameraMountFile(write, file);
      std::printf("  written to %s\n", write.c_str());
    }
    auto r = [](double v, double per) { return std::round(v * per) / per; };
    nlohmann::ordered_json j = {{"x", r(c.mount.x, 1e5)},
                                {"y", r(c.mount.y, 1e5)},
                                {"z", r(c.mount.z, 1e5)},
                                {"roll_deg", r(c.mount.roll_deg, 1e4)},
                                {"pitch_deg", r(c.mount.pitch_deg, 1e4)},
                                {"yaw_deg", r(c.mount.yaw_deg, 1e4)}};
    j["sigma"] = {{"x", r(c.sigma[0], 1e5)},         {"y", r(c.sigma[1], 1e5)},
                  {"z", r(c.sigma[2], 1e5)},         {"roll_deg", r(c.sigma[3], 1e4)},
                  {"pitch_deg", r(c.sigma[4], 1e4)}, {"yaw_deg", r(c.sigma[5], 1e4)}};
    std::cout << j.dump() << std::endl;
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "classmate calibrate: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
