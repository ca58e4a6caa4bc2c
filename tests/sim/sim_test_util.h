#pragma once
// Small worlds with known geometry and a sink that keeps the readings.

#include <string>
#include <vector>

#include "engine/sim/simulator.h"
#include "engine/world/world_loader.h"
#include "tests/read_bytes.h"

namespace classmate::sim::testing {

using classmate::testing::ReadBytes;

/// A 12 m x 12 m floor centred on the origin, the robot at the origin facing
/// +x, and `extra` YAML appended (walls:, objects:, ...).
inline world::World FlatWorld(const std::string& extra) {
  const std::string text = "version: 1\nname: test\n"
                           "floor: [[-6, -6], [6, -6], [6, 6], [-6, 6]]\n"
                           "robot: {start: [0, 0, 0]}\n" + extra;
  return world::ParseWorld(text, "test.yaml");
}

/// A single straight wall across the x axis, its near face at x = face.
inline std::string WallAt(double face, const std::string& material = "opaque") {
  const double c = face + 0.05;  // 0.1 m thick
  return "walls:\n  - {points: [[" + std::to_string(c) + ", -5], [" + std::to_string(c) +
         ", 5]], material: " + material + ", height: 2.5}\n";
}

/// A configuration with every random error switched off.
inline SimConfig NoiselessConfig() {
  SimConfig c;
  LidarProfile& l = c.lidar;
  l.range_noise_stddev = l.range_noise_proportional = 0.0;
  l.short_return_probability = l.random_return_probability = 0.0;
  l.opaque_failure_probability = 0.0;
  c.camera.depth_noise_coefficient = 0.0;
  c.camera_mount.pitch_deg = 0.0;
  c.odometry.wheel_travel_noise = 0.0;
  return c;
}

struct Capture : SensorSink {
  void OnState(const WorldState& s) override { states.push_back(s); }
  void OnOdometry(const OdometryReading& o) override { odometry.push_back(o); }
  void OnScan(const LaserScan& s, const ScanTruth& t) override {
    scans.push_back(s);
    scan_truths.push_back(t);
  }
  void OnRgbd(const RgbdFrame& f, const FrameTruth& t) override {
    frames.push_back(f);
    frame_truths.push_back(t);
  }
  std::vector<WorldState> states;
  std::vector<OdometryReading> odometry;
  std::vector<LaserScan> scans;
  std::vector<ScanTruth> scan_truths;
  std::vector<RgbdFrame> frames;
  std::vector<FrameTruth> frame_truths;
};

/// The readings of the first stamp (t = 0).
inline Capture FirstReadings(const world::World& w, const SimConfig& c) {
  Simulator sim(w, c);
  Capture cap;
  sim.AdvanceTo(0.0, &cap);
  return cap;
}

}  // namespace classmate::sim::testing
