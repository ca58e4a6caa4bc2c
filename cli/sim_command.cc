// classmate sim: runs the simulated classroom robot and writes a session
// file (docs/sessions.md), or measures the simulator's speed (--bench).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdint>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "engine/io/camera_mount_file.h"
#include "engine/io/session_reader.h"
#include "engine/io/session_writer.h"
#include "engine/sim/route_driver.h"
#include "engine/sim/session_recording.h"
#include "engine/sim/simulator.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate sim --world W.yaml [options]\n"
    "       classmate sim --check FILE.cms   (verify a session file and summarise it)\n"
    "  --duration S         simulated seconds (default 60)\n"
    "  --seed N             random seed (default 1); equal seeds give equal sessions\n"
    "  --out FILE           write a session file (docs/sessions.md)\n"
    "  --route P1,P2,...    drive to these named places in turn (default: random walk)\n"
    "  --lidar NAME         rplidar_a1 (default) or vlp16_ring\n"
    "  --lidar-rate HZ      scan rate (default: the profile's)\n"
    "  --lidar-height M     mounting height (default 0.2)\n"
    "  --resolution WxH     RGB-D resolution (default 320x240)\n"
    "  --camera-rate HZ     RGB-D rate, 15..30 (default 15)\n"
    "  --no-camera          LiDAR and odometry only\n"
    "  --children N         exactly N children (extra ones walk at random)\n"
    "  --wheel-errors L,R,B true/nominal - 1 of left radius, right radius, wheelbase\n"
    "  --odometry-noise K   wheel travel noise per sqrt(metre) (default 0.01)\n"
    "  --camera-mount X,Y,Z,ROLL,PITCH,YAW  camera in the LiDAR frame (seed 001's epsilon\n"
    "                       and delta; m and degrees, positive pitch looks down;\n"
    "                       default 0.05,0,0.45,0,5,0)\n"
    "  --camera-mount-file F  the same from a camera mount file (`classmate calibrate --write`)\n"
    "  --depth-noise C      depth sigma = C * z^2 (default 0.005)\n"
    "  --range-noise S      LiDAR Gaussian range sigma in m (default: the profile's)\n"
    "  --lidar-errors S,PS,L,PG,PD,PR  seed 000's error sources: U1 sigma (m), U2 short-return\n"
    "                       probability and rate (1/m), U3 failure probability on glass\n"
    "                       and on dark surfaces, U4 random-return probability\n"
    "  --compression L      zlib level 0..9 for scans and frames (default 1)\n"
    "  --bench              time the default profile (6 children, no file) and print JSON\n"
    "  --bench-time S       simulated seconds for --bench (default 60)\n";

class CountingSink : public sim::SensorSink {
 public:
  explicit CountingSink(sim::SensorSink* next) : next_(next) {}
  void OnState(const WorldState& s) override { if (next_) next_->OnState(s); }
  void OnOdometry(const OdometryReading& o) override {
    ++odometry;
    if (next_) next_->OnOdometry(o);
  }
  void OnScan(const LaserScan& s, const ScanTruth& t) override {
    ++scans;
    if (next_) next_->OnScan(s, t);
  }
  void OnRgbd(const RgbdFrame& f, const FrameTruth& t) override {
    ++frames;
    if (next_) next_->OnRgbd(f, t);
  }
  std::uint64_t odometry = 0, scans = 0, frames = 0;

 private:
  sim::SensorSink* next_;
};

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

struct Options {
  std::string world, out, route, lidar = "rplidar_a1", check;
  double duration = 60.0, lidar_rate = 0.0, lidar_height = 0.2, camera_rate = 15.0;
  double odometry_noise = 0.01, bench_time = 60.0;
  double wheel_errors[3] = {0.0, 0.0, 0.0};
  double camera_mount[6] = {0.05, 0.0, 0.45, 0.0, 5.0, 0.0};
  double depth_noise = 0.005, range_noise = -1.0;
  std::vector<double> lidar_errors;  // empty: the profile's
  int width = 320, height = 240, children = -1, compression = 1;
  std::uint64_t seed = 1;
  bool camera = true, bench = false;
};

// Returns 0 on success, else prints the problem and returns 2.
int Parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= argc) return false;
      *v = argv[++i];
      return true;
    };
    auto number = [&](double* v) {
      std::string s;
      return value(&s) && ParseNumber(s, v);
    };
    double d = 0.0;
    std::string s;
    bool ok = true;
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return -1;
    } else if (a == "--world") ok = value(&o->world);
    else if (a == "--check") ok = value(&o->check);
    else if (a == "--out") ok = value(&o->out);
    else if (a == "--route") ok = value(&o->route);
    else if (a == "--lidar") ok = value(&o->lidar);
    else if (a == "--duration") ok = number(&o->duration) && o->duration > 0;
    else if (a == "--bench-time") ok = number(&o->bench_time) && o->bench_time > 0;
    else if (a == "--lidar-rate") ok = number(&o->lidar_rate) && o->lidar_rate > 0;
    else if (a == "--lidar-height") ok = number(&o->lidar_height) && o->lidar_height > 0;
    else if (a == "--camera-rate") ok = number(&o->camera_rate) && o->camera_rate > 0;
    else if (a == "--odometry-noise") ok = number(&o->odometry_noise) && o->odometry_noise >= 0;
    else if (a == "--depth-noise") ok = number(&o->depth_noise) && o->depth_noise >= 0 && o->depth_noise < 1;
    else if (a == "--range-noise") ok = number(&o->range_noise) && o->range_noise >= 0 && o->range_noise < 1;
    else if (a == "--seed") ok = number(&d) && d >= 0 && d < 9e15 && (o->seed = static_cast<std::uint64_t>(d), true);
    else if (a == "--children") ok = number(&d) && d >= 0 && d <= 50 && (o->children = static_cast<int>(d), true);
    else if (a == "--compression") ok = number(&d) && d >= 0 && d <= 9 && (o->compression = static_cast<int>(d), true);
    else if (a == "--no-camera") o->camera = false;
    else if (a == "--bench") o->bench = true;
    else if (a == "--resolution") {
      ok = value(&s);
      const auto wh = Split(s, 'x');
      double w = 0, h = 0;
      ok = ok && wh.size() == 2 && ParseNumber(wh[0], &w) && ParseNumber(wh[1], &h) && w >= 8 &&
           h >= 8 && w <= 4096 && h <= 4096;
      o->width = static_cast<int>(w);
      o->height = static_cast<int>(h);
    } else if (a == "--wheel-errors") {
      ok = value(&s);
      const auto v = Split(s, ',');
      ok = ok && v.size() == 3;
      for (std::size_t k = 0; ok && k < 3; ++k) ok = ParseNumber(v[k], &o->wheel_errors[k]) && o->wheel_errors[k] > -0.5 && o->wheel_errors[k] < 0.5;
    } else if (a == "--lidar-errors") {
      ok = value(&s);
      const auto v = Split(s, ',');
      ok = ok && v.size() == 6;
      o->lidar_errors.assign(6, 0.0);
      for (std::size_t k = 0; ok && k < 6; ++k) {
        ok = ParseNumber(v[k], &o->lidar_errors[k]) && o->lidar_errors[k] >= 0 &&
             (k == 2 ? o->lidar_errors[k] > 0 && o->lidar_errors[k] < 100 : o->lidar_errors[k] <= 1);
      }
    } else if (a == "--camera-mount-file") {
      ok = value(&s);
      if (ok) {
        try {
          const MountPose m = io::ReadCameraMountFile(s).mount;
          const double v[6] = {m.x, m.y, m.z, m.roll_deg, m.pitch_deg, m.yaw_deg};
          std::copy(v, v + 6, o->camera_mount);
        } catch (const io::CameraMountFileError& e) {
          std::cerr << "classmate sim: " << e.what() << "\n";
          return 2;
        }
      }
    } else if (a == "--camera-mount") {
      ok = value(&s);
      const auto v = Split(s, ',');
      ok = ok && v.size() == 6;
      for (std::size_t k = 0; ok && k < 6; ++k) {
        ok = ParseNumber(v[k], &o->camera_mount[k]) && std::abs(o->camera_mount[k]) <= (k < 3 ? 2.0 : 180.0);
      }
    } else {
      std::cerr << "classmate sim: unknown option '" << a << "'\n" << kUsage;
      return 2;
    }
    if (!ok) {
      std::cerr << "classmate sim: bad or missing value for " << a << "\n" << kUsage;
      return 2;
    }
  }
  if (!o->check.empty()) return 0;
  if (o->world.empty()) {
    std::cerr << "classmate sim: --world is required\n" << kUsage;
    return 2;
  }
  if (!o->bench && o->out.empty()) {
    std::cerr << "classmate sim: give --out FILE (or --bench)\n" << kUsage;
    return 2;
  }
  return 0;
}

// Drives the robot with the route driver at 10 Hz; records commands if a writer is given.
void Drive(sim::Simulator* simulator, sim::RouteDriver* driver, double duration,
           sim::SensorSink* sink, io::SessionWriter* writer) {
  const double control_period = 0.1;
  double t = 0.0;
  while (t < duration - 1e-9) {
    const sim::DriveCommand cmd = sim::Steer(driver, simulator);
    if (writer) writer->WriteCommand({simulator->now(), cmd.linear, cmd.angular});
    t = std::min(duration, t + control_period);
    simulator->AdvanceTo(t, sink);
  }
}

// Reads a whole session, checking every chunk; prints what it holds.
int CheckSession(const std::string& path) {
  try {
    io::SessionReader reader(path);
    io::SessionRecord r;
    std::map<std::string, std::uint64_t> counts;
    double first = -1.0, last = -1.0;
    std::uint64_t truth = 0;
    auto stamp = [&](double t) {
      if (first < 0) first = t;
      last = std::max(last, t);
    };
    while (reader.Next(&r)) {
      ++counts[io::FourCcName(static_cast<std::uint32_t>(r.type))];
      switch (r.type) {
        case io::SessionChunk::kState: stamp(r.state.stamp); break;
        case io::SessionChunk::kOdom: stamp(r.odometry.stamp); break;
        case io::SessionChunk::kScan: stamp(r.scan.stamp); truth += r.has_truth; break;
        case io::SessionChunk::kRgbd: stamp(r.frame.stamp); truth += r.has_truth; break;
        default: break;
      }
    }
    std::cout << path << ": session format " << reader.version() << ", " << reader.meta().objects.size()
              << " objects, " << (last >= first && first >= 0 ? last - first : 0.0) << " s of readings, "
              << truth << " readings with ground truth\n";
    for (const auto& [name, n] : counts) std::cout << "  " << name << ": " << n << "\n";
    return 0;
  } catch (const io::SessionError& e) {
    std::cerr << "classmate sim: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int RunSim(int argc, char** argv) {
  Options o;
  const int parsed = Parse(argc, argv, &o);
  if (parsed != 0) return parsed < 0 ? 0 : parsed;
  if (!o.check.empty()) return CheckSession(o.check);

  world::World w;
  try {
    w = world::LoadWorldFile(o.world);
  } catch (const world::WorldFormatError& e) {
    std::cerr << "classmate sim: " << e.what() << "\n";
    return 1;
  }

  sim::SimConfig config;
  config.seed = o.seed;
  if (!sim::LidarProfile::ByName(o.lidar, &config.lidar)) {
    std::cerr << "classmate sim: unknown LiDAR profile '" << o.lidar << "' (rplidar_a1, vlp16_ring)\n";
    return 2;
  }
  if (o.lidar_rate > 0) config.lidar.rate_hz = o.lidar_rate;
  config.lidar_height = o.lidar_height;
  config.camera = sim::CameraProfile::RealsenseD455(o.width, o.height, o.camera_rate);
  config.camera_enabled = o.camera;
  config.base.left_wheel_radius_error = o.wheel_errors[0];
  config.base.right_wheel_radius_error = o.wheel_errors[1];
  config.base.wheelbase_error = o.wheel_errors[2];
  config.odometry.wheel_travel_noise = o.odometry_noise;
  config.camera.depth_noise_coefficient = o.depth_noise;
  if (o.range_noise >= 0) {
    config.lidar.range_noise_stddev = o.range_noise;
    config.lidar.range_noise_proportional = 0.0;
  }
  if (!o.lidar_errors.empty()) {
    config.lidar.range_noise_stddev = o.lidar_errors[0];
    config.lidar.range_noise_proportional = 0.0;
    config.lidar.short_return_probability = o.lidar_errors[1];
    config.lidar.short_return_lambda = o.lidar_errors[2];
    config.lidar.glass_failure_probability = o.lidar_errors[3];
    config.lidar.dark_failure_probability = o.lidar_errors[4];
    config.lidar.random_return_probability = o.lidar_errors[5];
  }
  config.camera_mount.epsilon = Eigen::Vector3d(o.camera_mount[0], o.camera_mount[1], o.camera_mount[2]);
  config.camera_mount.roll_deg = o.camera_mount[3];
  config.camera_mount.pitch_deg = o.camera_mount[4];
  config.camera_mount.yaw_deg = o.camera_mount[5];
  const double duration = o.bench ? o.bench_time : o.duration;
  const int children = o.bench && o.children < 0 ? 6 : o.children;

  try {
    if (children >= 0) {
      const sim::ClearanceMap clearance(w, 0.05, 0.04, config.base.body_height);
      sim::SetChildCount(&w, clearance, children, o.seed);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    sim::Simulator simulator(w, config);
    sim::RouteDriver driver(simulator.clearance(), config.base.footprint_radius, 0.45,
                            sim::Random(o.seed).Fork(99));
    if (!o.route.empty()) {
      std::vector<Eigen::Vector2d> goals;
      for (const std::string& name : Split(o.route, ',')) {
        bool found = false;
        for (const auto& p : w.places) {
          if (p.name == name) {
            goals.push_back(p.map_from_place.translation());
            found = true;
          }
        }
        if (!found) {
          std::cerr << "classmate sim: " << o.world << ": no place named '" << name << "'\n";
          return 2;
        }
      }
      driver.SetRoute(goals);
    }

    if (o.bench) {
      CountingSink counter(nullptr);
      Drive(&simulator, &driver, duration, &counter, nullptr);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // CPU time of this (single-threaded) process: the speed on one
      // uncontended core, whatever else the machine is doing.
      const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
      auto r2 = [](double v) { return std::round(v * 100.0) / 100.0; };
      nlohmann::ordered_json j;
      j["world"] = w.name;
      j["sim_time_s"] = duration;
      j["wall_time_s"] = std::round(wall * 1000.0) / 1000.0;
      j["lidar"] = config.lidar.name;
      j["beams"] = config.lidar.beams;
      j["lidar_rate_hz"] = config.lidar.rate_hz;
      j["rgbd"] = std::to_string(config.camera.width) + "x" + std::to_string(config.camera.height);
      j["rgbd_rate_hz"] = config.camera_enabled ? config.camera.rate_hz : 0.0;
      j["children"] = w.children.size();
      j["scans"] = counter.scans;
      j["rgbd_frames"] = counter.frames;
      j["scans_per_s"] = r2(static_cast<double>(counter.scans) / wall);
      j["rgbd_frames_per_s"] = r2(static_cast<double>(counter.frames) / wall);
      j["realtime_factor"] = r2(duration / wall);
      j["cpu_time_s"] = std::round(cpu * 1000.0) / 1000.0;
      j["realtime_factor_cpu"] = r2(duration / std::max(cpu, 1e-6));
      j["goals_reached"] = driver.goals_reached();
      std::cout << j.dump() << std::endl;
      return 0;
    }

    io::SessionWriter writer(o.out, sim::SessionMetaJson(w, config), o.compression);
    sim::SessionSink recorder(&writer);
    CountingSink counter(&recorder);
    Drive(&simulator, &driver, duration, &counter, &writer);
    writer.Finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << o.out << ": " << duration << " s of " << w.name << ", " << counter.scans << " scans, "
              << counter.frames << " RGB-D frames, " << counter.odometry << " odometry readings, "
              << driver.goals_reached() << " goals reached, " << writer.bytes_written() << " bytes, "
              << wall << " s wall\n";
    return 0;
  } catch (const io::SessionError& e) {
    std::cerr << "classmate sim: " << e.what() << "\n";
    return 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "classmate sim: bad configuration: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace classmate::cli
