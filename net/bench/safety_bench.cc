// The robot's safety layer on the simulator (docs/benchmarks.md, "Safety
// layer"). Three measurements:
//
//   classmate_safety_bench stops WORLD.yaml... [--minutes 10] [--seed 1] [--every-return-counts]
//     Random driving with the children moving, in simulated time (as fast as
//     it runs): the safety layer of net/safety.h exactly as the daemon runs it
//     (SafetyConfigFor the simulated base, a cycle every 10 ms), fed by the
//     simulated LiDAR. Every protective stop is checked against the ground
//     truth: was a real obstacle in the corridor within the stopping distance?
//     And every real one: was it caught (no drive at it, no collision)?
//   classmate_safety_bench brake WORLD.yaml
//     From 0.5 m/s: the time to a commanded zero and to a standstill of the
//     simulated base after an explicit zero command, the e-stop and silence.
//   classmate_safety_bench cycle WORLD.yaml [--seconds 60] [--width 640 --height 480 --rate 30]
//     The daemon (RobotHost + the simulated robot) in real time with a console
//     on loopback that drives at random and decodes every RGB-D frame:
//     the control loop's cycle times while the camera streams.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <random>
#include <thread>

#include "engine/sim/clearance_map.h"
#include "engine/sim/simulator.h"
#include "engine/world/world_loader.h"
#include "net/builtin_robot.h"
#include "net/client.h"
#include "net/convert.h"
#include "net/robot_host.h"
#include "net/safety.h"
#include "net/sim_backend.h"

using namespace classmate;
using namespace classmate::net;

namespace {

constexpr double kControlPeriod = 0.01;  // s, as the daemon

// ------------------------------------------------------------ random driving

/// What a console driving at random sends: a goal speed for a few seconds,
/// mostly forward; after a refusal (protective stop) or a collision it turns
/// on the spot for a while and picks again.
class RandomDriver {
 public:
  explicit RandomDriver(std::uint64_t seed) : rng_(seed) {}
  Twist Command(double t) {
    if (t >= until_) Pick(t);
    return goal_;
  }
  void Escape(double t) {
    const double w = Uniform(0.6, 1.5) * (rng_() % 2 ? 1.0 : -1.0);
    goal_ = {0.0, w};
    until_ = t + Uniform(0.5, 2.0);
  }

 private:
  double Uniform(double a, double b) { return a + (b - a) * static_cast<double>(rng_()) / 4294967296.0; }
  void Pick(double t) {
    const double u = Uniform(0.0, 1.0);
    if (u < 0.7) {
      goal_ = {Uniform(0.15, 0.5), Uniform(-0.6, 0.6)};
    } else if (u < 0.85) {
      goal_ = {0.0, Uniform(0.5, 1.5) * (rng_() % 2 ? 1.0 : -1.0)};
    } else {
      goal_ = {Uniform(-0.3, -0.1), Uniform(-0.3, 0.3)};
    }
    until_ = t + Uniform(1.0, 4.0);
  }
  std::mt19937 rng_;
  Twist goal_;
  double until_ = -1.0;
};

// ------------------------------------------------------------ ground truth

/// The world reduced to what one LiDAR plane cuts, with and without glass.
struct PlaneWorld {
  PlaneWorld(const world::World& w, double height) {
    world::World plane = w, visible = w;
    plane.solids.clear();
    visible.solids.clear();
    for (const world::Solid& s : w.solids) {
      const double z0 = s.shape == world::Solid::Shape::kBox ? s.box.z_min : s.cylinder.z_min;
      const double z1 = s.shape == world::Solid::Shape::kBox ? s.box.z_max : s.cylinder.z_max;
      if (z0 > height || z1 < height) continue;
      plane.solids.push_back(s);
      if (s.material != world::Material::kGlass) visible.solids.push_back(s);
    }
    in_plane = std::make_unique<sim::ClearanceMap>(plane, 0.02, height - 1e-3, height + 1e-3);
    lidar_visible = std::make_unique<sim::ClearanceMap>(visible, 0.01, height - 1e-3, height + 1e-3);
    base = std::make_unique<sim::ClearanceMap>(w, 0.02, 0.04, 0.7);
  }
  std::unique_ptr<sim::ClearanceMap> in_plane, lidar_visible, base;
};

/// Lateral tolerance of the truth check: the LiDAR's range noise (3 sigma at
/// a metre) puts returns of a surface just outside the corridor inside it.
constexpr double kNoise = 0.03;  // m

/// The true free distance from the footprint's edge along the corridor
/// (widened by kNoise), from a scan's noise-free ranges (every beam that hit
/// something, seen or not).
double TrueFreeDistance(const SafetyLayer& safety, const ScanTruth& truth, const LaserScan& scan,
                        const Rigid2& base_from_laser, double direction, bool lidar_visible_only,
                        double widen, int* object_id) {
  double best = std::numeric_limits<double>::infinity();
  const FootprintBox& box = safety.footprint_box();
  for (std::size_t i = 0; i < truth.true_ranges.size(); ++i) {
    if (truth.object_ids[i] == ScanTruth::kNoObject || !std::isfinite(truth.true_ranges[i])) continue;
    const auto cls = static_cast<world::ObjectClass>(truth.classes[i]);
    if (lidar_visible_only && cls == world::ObjectClass::kGlass) continue;
    const double a = scan.AngleOf(i), r = truth.true_ranges[i];
    const Eigen::Vector2d p = base_from_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    if (std::abs(p.y()) > safety.corridor_half_width() + widen) continue;
    const double free = direction >= 0.0 ? (p.x() >= 0.0 ? p.x() - box.front : 1e9)
                                         : (p.x() < 0.0 ? -p.x() - box.back : 1e9);
    if (free < best) {
      best = free;
      *object_id = truth.object_ids[i];
    }
  }
  return best;
}

/// How near the footprint an obstacle it touched may be found: the base's
/// collision grid is 5 cm, the blocked step a few mm.
constexpr double kTouch = 0.08;  // m

struct StopsResult {
  double seconds = 0.0, driven = 0.0;
  int scans = 0;
  int stops = 0, justified = 0, justified_child = 0, unjustified = 0;
  int missed = 0;
  int collisions = 0, collisions_glass = 0, collisions_off_plane = 0, collisions_child = 0, collisions_grid = 0,
      collisions_visible = 0, collisions_child_driven_at = 0;
  std::uint64_t ignored = 0;
  std::vector<std::string> notes;
};

class Recorder : public sim::SensorSink {
 public:
  void OnState(const WorldState& state) override { state_ = state; }
  void OnOdometry(const OdometryReading& odometry) override { odometry_.push_back(odometry); }
  void OnScan(const LaserScan& scan, const ScanTruth& truth) override {
    scan_ = scan;
    truth_ = truth;
    fresh_ = true;
  }
  WorldState state_;
  std::vector<OdometryReading> odometry_;  // since the last cycle
  LaserScan scan_;
  ScanTruth truth_;
  bool fresh_ = false;
};

/// --trace: the scans around a moment, as the layer saw them and as they were.
void Trace(double t, const SafetyLayer& safety, const Recorder& rec, const Rigid2& base_from_laser) {
  std::printf("  t=%.2f commanded %.2f m/s %.2f rad/s, cause %s, free ahead %.3f behind %.3f; returns in the corridor"
              " (beam: x,y base_link; outcome 0 hit, 3 short U2, 4 random U4):",
              t, safety.output().linear, safety.output().angular, ToString(safety.stop_cause()), safety.FreeDistance(1.0),
              safety.FreeDistance(-1.0));
  for (std::size_t i = 0; i < rec.scan_.ranges.size(); ++i) {
    if (!rec.scan_.IsValid(i)) continue;
    const double a = rec.scan_.AngleOf(i), range = rec.scan_.ranges[i];
    const Eigen::Vector2d p = base_from_laser * Eigen::Vector2d(range * std::cos(a), range * std::sin(a));
    if (std::abs(p.y()) > safety.corridor_half_width() || std::abs(p.x()) > 1.5) continue;
    std::printf(" [%zu: %.2f,%.2f o%d]", i, p.x(), p.y(), static_cast<int>(rec.truth_.outcomes[i]));
  }
  std::printf("\n");
}

StopsResult RunStops(const world::World& w, double minutes, std::uint64_t seed, bool every_return_counts,
                     double trace) {
  sim::SimConfig config;
  config.seed = seed;
  config.camera_enabled = false;
  sim::Simulator sim(w, config);
  SafetyConfig policy;
  if (every_return_counts) policy.confirm_scans = 1;  // the rule before: any return counts
  policy.control_period = kControlPeriod;
  SafetyLayer safety(SafetyConfigFor(DescribeBase(config.base), policy));
  const PlaneWorld plane(w, config.lidar_height);
  const world::World& sw = sim.world();
  RandomDriver driver(seed * 7919 + 1);
  Recorder rec;
  StopsResult r;
  std::uint64_t seq = 0;
  StopCause last_cause = StopCause::kIdle;
  bool bumped = false;
  int inside_for = 0;  // scans a visible obstacle has been inside the stopping distance
  double requested = 0.0;
  const double radius = config.base.footprint_radius;
  Rigid2 last_pose = w.robot_start;
  const int steps = static_cast<int>(minutes * 60.0 / kControlPeriod);
  for (int step = 0; step < steps; ++step) {
    const double t = step * kControlPeriod;
    if (step % 5 == 0) {  // 20 Hz
      const Twist goal = driver.Command(t);
      requested = goal.linear;
      if (safety.OnCommand(t, ++seq, goal.linear, goal.angular, 0.15) == CommandVerdict::kRejectedObstacle) {
        driver.Escape(t);
      }
    }
    const double before = safety.output().linear;
    const Twist wheels = safety.Update(t, kControlPeriod);
    sim.SetVelocityCommand(wheels.linear, wheels.angular);
    sim.AdvanceTo(t + kControlPeriod, &rec);
    // As the daemon's control loop: odometry first, then the scan.
    for (const OdometryReading& o : rec.odometry_) safety.OnOdometry(t + kControlPeriod, o);
    rec.odometry_.clear();
    r.driven += (rec.state_.map_from_base.translation() - last_pose.translation()).norm();
    last_pose = rec.state_.map_from_base;

    if (rec.fresh_) {
      rec.fresh_ = false;
      ++r.scans;
      safety.OnScan(t + kControlPeriod, rec.scan_, config.base_from_laser);
      if (std::abs(t - trace) <= 0.5) Trace(t, safety, rec, config.base_from_laser);
      // A visible obstacle inside the stopping distance while the robot
      // still drives at it: for three scans running, that is a miss.
      const double v = safety.output().linear;
      int id = -1;
      // Clearly inside: the corridor narrowed by the noise.
      const double free = TrueFreeDistance(safety, rec.truth_, rec.scan_, config.base_from_laser, v, true, -kNoise, &id);
      const bool inside = std::abs(v) > 0.05 && free < safety.StoppingDistance(v) - 0.05 &&
                          safety.stop_cause() != StopCause::kProtective;
      inside_for = inside ? inside_for + 1 : 0;
      if (inside_for == 3) {
        ++r.missed;
        char note[200];
        std::snprintf(note, sizeof(note), "missed at t=%.1f s: %s %.2f m ahead at %.2f m/s", t,
                      id >= 0 ? sw.objects[static_cast<std::size_t>(id)].name.c_str() : "?", free, v);
        r.notes.push_back(note);
      }
    }
    const StopCause cause = safety.stop_cause();
    if (cause == StopCause::kProtective && last_cause != StopCause::kProtective) {
      ++r.stops;
      // The layer checks the speed it commands and the one asked for: the
      // stop is justified when a real obstacle is within the stopping
      // distance of either, in its direction.
      int id = -1;
      bool justified = false;
      double nearest = std::numeric_limits<double>::infinity(), needed = 0.0, v = 0.0;
      for (const double speed : {before, safety.output().linear, requested}) {
        if (speed == 0.0) continue;
        int hit = -1;
        const double free =
            TrueFreeDistance(safety, rec.truth_, rec.scan_, config.base_from_laser, speed, false, kNoise, &hit);
        if (free <= safety.CorridorLength(speed) + kNoise) {
          justified = true;
          id = hit;
        } else if (free < nearest) {
          nearest = free;
          needed = safety.CorridorLength(speed);
          v = speed;
        }
      }
      if (justified) {
        ++r.justified;
        if (id >= 0 && sw.objects[static_cast<std::size_t>(id)].cls == world::ObjectClass::kChild) ++r.justified_child;
      } else {
        ++r.unjustified;
        char note[200];
        std::snprintf(note, sizeof(note), "stop without a real obstacle at t=%.1f s: nearest true %.2f m, needed %.2f m at %.2f m/s",
                      t, nearest, needed, v);
        r.notes.push_back(note);
      }
    }
    last_cause = cause;
    if (rec.state_.bumped && !bumped) {
      ++r.collisions;
      const Eigen::Vector2d p = rec.state_.map_from_base.translation();
      bool child = false, child_driven_at = false;
      char child_note[120] = "";
      for (const AgentTruth& a : rec.state_.agents) {
        const Eigen::Vector2d d = a.map_from_agent.translation() - p;
        if (child || d.norm() >= radius + a.radius + kTouch) continue;
        child = true;
        // Where the child was (base_link bearing) and how fast it came at the robot.
        const Eigen::Vector2d in_base = rec.state_.map_from_base.inverse() * a.map_from_agent.translation();
        const double closing = -a.velocity.dot(d.normalized());
        // Did the robot drive at the child (ahead and forward, or behind and backward)?
        const bool ahead = in_base.x() > 0.0;
        child_driven_at = (ahead && wheels.linear > 0.01) || (!ahead && wheels.linear < -0.01);
        std::snprintf(child_note, sizeof(child_note), " (at %.0f deg, closing at %.2f m/s)",
                      std::atan2(in_base.y(), in_base.x()) * 180.0 / M_PI, closing);
      }
      std::string what = "a visible obstacle";
      if (child) {
        ++r.collisions_child;
        r.collisions_child_driven_at += child_driven_at ? 1 : 0;
        what = std::string("a child") + child_note;
      } else if (plane.in_plane->Clearance(p) > radius + kTouch) {
        ++r.collisions_off_plane;
        what = "something below or above the LiDAR plane";
      } else if (plane.lidar_visible->Clearance(p) > radius + kTouch) {
        ++r.collisions_glass;
        what = "glass";
      } else if (plane.lidar_visible->Clearance(p) - radius > 0.03) {
        ++r.collisions_grid;  // the base's 5 cm collision grid, not the solid
        what = "the simulator's 5 cm collision grid near a LiDAR-visible solid";
      } else {
        ++r.collisions_visible;
      }
      // The true gap to what the LiDAR sees (the simulator's collision grid is 5 cm).
      char note[240];
      std::snprintf(note, sizeof(note),
                    "collision at t=%.1f s with %s at (%.2f, %.2f), commanded %.2f m/s; true gap to the nearest LiDAR-visible solid %.3f m",
                    t, what.c_str(), p.x(), p.y(), wheels.linear, plane.lidar_visible->Clearance(p) - radius);
      r.notes.push_back(note);
      driver.Escape(t);
    }
    bumped = rec.state_.bumped;
  }
  r.seconds = steps * kControlPeriod;
  r.ignored = safety.ignored_returns();
  return r;
}

int Stops(const std::vector<std::string>& worlds, double minutes, std::uint64_t seed, bool every_return_counts,
          double trace) {
  std::printf("safety layer, random driving, children moving: %.0f simulated minutes per world, seed %llu, %s\n",
              minutes, static_cast<unsigned long long>(seed),
              every_return_counts ? "EVERY RETURN COUNTS (the rule before)" : "returns must persist (neighbours or 3 scans)");
  int unjustified = 0, missed = 0;
  for (const std::string& path : worlds) {
    const world::World w = world::LoadWorldFile(path);
    const auto t0 = std::chrono::steady_clock::now();
    const StopsResult r = RunStops(w, minutes, seed, every_return_counts, trace);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double per10 = 600.0 / r.seconds;
    std::printf("\n%s (%s): %.0f s, %d scans, %.0f m driven (%.1f s of computing)\n", w.name.c_str(), path.c_str(),
                r.seconds, r.scans, r.driven, wall);
    std::printf("  protective stops: %d (%.1f per 10 min); with a real obstacle in the corridor within the stopping distance: %d (children: %d); without: %d\n",
                r.stops, r.stops * per10, r.justified, r.justified_child, r.unjustified);
    std::printf("  returns that did not count (isolated, or inside the footprint): %llu\n",
                static_cast<unsigned long long>(r.ignored));
    std::printf("  missed (a LiDAR-visible obstacle inside the stopping distance for 3 scans while driving at it): %d\n", r.missed);
    std::printf("  collisions: %d: glass (no LiDAR return) %d, below/above the LiDAR plane %d, a child touching the robot %d "
                "(of which the robot drove at the child: %d), grid (the simulator's 5 cm collision grid, > 3 cm from the "
                "solid) %d, LiDAR-visible obstacle %d\n",
                r.collisions, r.collisions_glass, r.collisions_off_plane, r.collisions_child, r.collisions_child_driven_at,
                r.collisions_grid, r.collisions_visible);
    for (const std::string& note : r.notes) std::printf("    %s\n", note.c_str());
    unjustified += r.unjustified;
    missed += r.missed + r.collisions_visible + r.collisions_child_driven_at;
  }
  std::printf("\ntotal: %d stops without a real obstacle, %d real obstacles missed or hit\n", unjustified, missed);
  return 0;
}

// ------------------------------------------------------------ stop times

struct StopTime {
  double commanded = -1.0;  ///< s to a commanded zero
  double standstill = -1.0; ///< s to the simulated base standing still
};

enum class StopBy { kZeroCommand, kEstop, kSilence };

StopTime MeasureStop(const world::World& room, StopBy how) {
  sim::SimConfig config;
  config.camera_enabled = false;
  sim::Simulator sim(room, config);
  SafetyConfig policy;
  policy.control_period = kControlPeriod;
  SafetyLayer safety(SafetyConfigFor(DescribeBase(config.base), policy));
  Recorder rec;
  std::uint64_t seq = 0;
  StopTime result;
  constexpr int kEventStep = 200;  // at 2 s
  double event = kEventStep * kControlPeriod;  // the zero command, the e-stop; silence: the last command before
  for (int step = 0; step < 400; ++step) {
    const double t = step * kControlPeriod;
    if (step == kEventStep && how == StopBy::kEstop) safety.EngageEstop("bench");
    if (step % 5 == 0) {
      if (step < kEventStep) {
        safety.OnCommand(t, ++seq, 0.5, 0.0, 0.15);
        if (how == StopBy::kSilence) event = t;
      } else if (how == StopBy::kZeroCommand) {
        safety.OnCommand(t, ++seq, 0.0, 0.0, 0.15);  // as §7 says: zero, at 20 Hz
      }
    }
    const Twist wheels = safety.Update(t, kControlPeriod);
    sim.SetVelocityCommand(wheels.linear, wheels.angular);
    sim.AdvanceTo(t + kControlPeriod, &rec);
    for (const OdometryReading& o : rec.odometry_) safety.OnOdometry(t + kControlPeriod, o);
    rec.odometry_.clear();
    if (rec.fresh_) {
      rec.fresh_ = false;
      safety.OnScan(t + kControlPeriod, rec.scan_, config.base_from_laser);
    }
    if (step < kEventStep) continue;
    if (result.commanded < 0.0 && wheels.linear == 0.0) result.commanded = t - event;
    const double v = sim.State().linear_velocity;
    if (result.standstill < 0.0 && std::abs(v) < 1e-6) result.standstill = t + kControlPeriod - event;
  }
  return result;
}

int Brake(const std::string& path) {
  world::World room = world::LoadWorldFile(path);
  room.children.clear();  // nobody in the way: the stop is the command's, not a protective one
  std::printf("stop from 0.5 m/s in %s (no children), the simulated base (50 ms latency, braking 5 m/s^2); times from the event\n",
              room.name.c_str());
  std::printf("  (event on the robot: the zero command received, the e-stop received, the last valid command for silence)\n");
  const struct {
    StopBy how;
    const char* name;
  } cases[] = {{StopBy::kZeroCommand, "explicit zero command"}, {StopBy::kEstop, "e-stop"}, {StopBy::kSilence, "silent console (watchdog)"}};
  for (const auto& c : cases) {
    const StopTime s = MeasureStop(room, c.how);
    std::printf("  %-28s commanded speed zero after %.2f s, base standing still after %.2f s\n", c.name, s.commanded,
                s.standstill);
  }
  return 0;
}

// ------------------------------------------------------------ the control loop in real time

int Cycle(const std::string& path, double seconds, int width, int height, double rate, bool realtime) {
  const world::World w = world::LoadWorldFile(path);
  sim::SimConfig config;
  config.seed = 1;
  config.camera = sim::CameraProfile::RealsenseD455(width, height, rate);
  ServerConfig server;
  server.bind_address = "127.0.0.1";
  server.realtime_control = realtime;
  std::string realtime_refused;
  server.log = [&realtime_refused](const std::string& line) {
    if (line.find("real-time") != std::string::npos) realtime_refused = line;
  };
  auto backend = MakeSimulatedRobot(w, config);
  SimBackend* sim_backend = backend.get();
  RobotHost host(std::move(backend), server);

  ClientConfig client_config;
  client_config.host = "127.0.0.1";
  client_config.port = host.port();
  client_config.pairing_key = host.pairing_key();
  client_config.name = "safety bench";
  client_config.acquire_lease = true;
  RobotClient client(client_config);
  // As the console does: images are decoded on a thread of their own, newest first.
  std::mutex mutex;
  std::condition_variable wake;
  std::optional<v1::RgbdFrame> pending;
  bool done = false;
  std::atomic<int> frames{0}, decoded{0}, scans{0};
  std::thread decoder([&] {
    for (;;) {
      v1::RgbdFrame frame;
      {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [&] { return done || pending.has_value(); });
        if (done) return;
        frame = std::move(*pending);
        pending.reset();
      }
      decoded += DecodeRgbd(frame).has_value() ? 1 : 0;
    }
  });
  client.SetMessageHandler([&](const v1::RobotMessage& m) {
    scans += m.has_scan() ? 1 : 0;
    if (!m.has_rgbd()) return;
    ++frames;
    std::lock_guard<std::mutex> lock(mutex);
    pending = m.rgbd();
    wake.notify_one();
  });
  client.Start();
  for (int i = 0; i < 500 && !host.Snapshot().lease_held; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const ServerSnapshot before = host.Snapshot();
  RandomDriver driver(11);
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (t >= seconds) break;
    const Twist goal = driver.Command(t);
    client.SendVelocity(goal.linear, goal.angular);
    if (host.Snapshot().protective_stop) driver.Escape(t);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const ServerSnapshot s = host.Snapshot();
  client.Stop();
  {
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
    wake.notify_one();
  }
  decoder.join();
  const std::uint64_t cycles = s.control_cycles - before.control_cycles;
  std::uint64_t over = 0, total = 0;
  std::array<std::uint64_t, kCycleHistogramBins> h{};
  for (std::size_t i = 0; i < kCycleHistogramBins; ++i) {
    h[i] = s.control_cycle_ms[i] - before.control_cycle_ms[i];
    total += h[i];
    if (i >= 12) over += h[i];
  }
  auto percentile = [&](double p) {
    std::uint64_t acc = 0;
    for (std::size_t i = 0; i < kCycleHistogramBins; ++i) {
      acc += h[i];
      if (static_cast<double>(acc) >= p * static_cast<double>(total)) return static_cast<int>(i + 1);
    }
    return static_cast<int>(kCycleHistogramBins);
  };
  std::printf("control loop with the simulated robot in %s, RGB-D %dx%d at %.0f Hz, a console on loopback driving at random and decoding every frame, %.0f s\n",
              w.name.c_str(), width, height, rate, seconds);
  std::printf("  control thread: %s\n", !realtime                  ? "normal priority (--no-realtime)"
                                         : realtime_refused.empty() ? "SCHED_FIFO priority 10"
                                                                    : realtime_refused.c_str());
  std::printf("  cycles: %llu (%.1f per second); longest %.2f ms wall, %.2f ms on the control thread's CPU; %llu over 10 ms, %llu of 12 ms or more\n",
              static_cast<unsigned long long>(cycles), static_cast<double>(cycles) / seconds, s.max_control_cycle * 1e3,
              s.max_control_cycle_cpu * 1e3, static_cast<unsigned long long>(s.control_overruns - before.control_overruns),
              static_cast<unsigned long long>(over));
  std::printf("  cycle wall time: p50 < %d ms, p99 < %d ms, p99.9 < %d ms\n", percentile(0.5), percentile(0.99),
              percentile(0.999));
  std::printf("  camera: %llu frames coded (%.1f Hz), %llu replaced before coding, %llu shots skipped by the renderer; console received %d (%.1f Hz), decoded %d; scans %d\n",
              static_cast<unsigned long long>(s.images_coded - before.images_coded),
              static_cast<double>(s.images_coded - before.images_coded) / seconds,
              static_cast<unsigned long long>(s.images_skipped - before.images_skipped),
              static_cast<unsigned long long>(sim_backend->skipped_shots()), frames.load(), frames.load() / seconds,
              decoded.load(), scans.load());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"classmate_safety_bench: the safety layer on the simulator (docs/benchmarks.md)"};
  app.require_subcommand(1);
  std::vector<std::string> worlds;
  double minutes = 10.0, seconds = 60.0, rate = 30.0;
  std::uint64_t seed = 1;
  bool every = false;
  int width = 640, height = 480;
  auto* stops = app.add_subcommand("stops", "protective stops while driving at random, checked against the truth");
  stops->add_option("worlds", worlds, "world files")->required()->check(CLI::ExistingFile);
  stops->add_option("--minutes", minutes, "simulated minutes per world")->check(CLI::PositiveNumber);
  stops->add_option("--seed", seed, "simulator and driver seed");
  stops->add_flag("--every-return-counts", every, "the rule before: any single return counts");
  double trace = -1.0;
  stops->add_option("--trace", trace, "print the scans within 0.5 s of this simulated time");
  auto* brake = app.add_subcommand("brake", "stop times from 0.5 m/s");
  brake->add_option("world", worlds, "world file")->required()->check(CLI::ExistingFile);
  auto* cycle = app.add_subcommand("cycle", "the control loop's cycle times in the daemon with RGB-D streaming");
  cycle->add_option("world", worlds, "world file")->required()->check(CLI::ExistingFile);
  cycle->add_option("--seconds", seconds)->check(CLI::PositiveNumber);
  cycle->add_option("--width", width)->check(CLI::Range(8, 4096));
  cycle->add_option("--height", height)->check(CLI::Range(8, 4096));
  cycle->add_option("--rate", rate, "camera Hz")->check(CLI::Range(1.0, 60.0));
  bool no_realtime = false;
  cycle->add_flag("--no-realtime", no_realtime, "run the control loop at normal priority");
  CLI11_PARSE(app, argc, argv);
  try {
    if (stops->parsed()) return Stops(worlds, minutes, seed, every, trace);
    if (brake->parsed()) return Brake(worlds.front());
    return Cycle(worlds.front(), seconds, width, height, rate, !no_realtime);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "classmate_safety_bench: %s\n", e.what());
    return 1;
  }
}
