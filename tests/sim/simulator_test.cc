#include "engine/sim/simulator.h"

#include <gtest/gtest.h>

#include <cstring>

#include "tests/sim/sim_test_util.h"

namespace classmate::sim {
namespace {

world::World Classroom() {
  return world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml");
}

// A daemon advances the simulator by whatever wall-clock time has passed; the
// readings must not depend on how the time was sliced.
TEST(Simulator, OutputDoesNotDependOnHowTimeIsSliced) {
  const world::World w = Classroom();
  SimConfig c;
  c.seed = 5;
  Simulator whole(w, c), sliced(w, c);
  testing::Capture a, b;
  whole.SetVelocityCommand(0.3, 0.2);
  sliced.SetVelocityCommand(0.3, 0.2);
  whole.AdvanceTo(3.0, &a);
  for (double t = 0.0137; t < 3.0; t += 0.0137) sliced.AdvanceTo(t, &b);
  sliced.AdvanceTo(3.0, &b);
  ASSERT_EQ(a.scans.size(), b.scans.size());
  ASSERT_EQ(a.frames.size(), b.frames.size());
  ASSERT_EQ(a.odometry.size(), b.odometry.size());
  for (std::size_t i = 0; i < a.scans.size(); ++i) {
    // Bitwise: NaN readings must match too.
    ASSERT_EQ(a.scans[i].ranges.size(), b.scans[i].ranges.size());
    EXPECT_EQ(std::memcmp(a.scans[i].ranges.data(), b.scans[i].ranges.data(), a.scans[i].ranges.size() * sizeof(float)), 0) << i;
  }
  for (std::size_t i = 0; i < a.frames.size(); ++i) EXPECT_TRUE(a.frames[i].depth == b.frames[i].depth) << i;
  EXPECT_DOUBLE_EQ(a.odometry.back().odom_from_base.x, b.odometry.back().odom_from_base.x);
  EXPECT_DOUBLE_EQ(a.states.back().map_from_base.x, b.states.back().map_from_base.x);
}

// A real-time daemon renders the camera on another thread: a deferred shot,
// rendered later, is the frame the simulator would have rendered at once.
TEST(Simulator, ADeferredCameraShotRendersTheFrameOfItsStamp) {
  const world::World w = Classroom();
  SimConfig c;
  c.seed = 5;
  SimConfig deferred_config = c;
  deferred_config.defer_camera = true;
  Simulator inline_sim(w, c), deferred(w, deferred_config);
  testing::Capture a;
  struct Shots : SensorSink {
    std::vector<CameraShot> shots;
    std::vector<LaserScan> scans;
    void OnScan(const LaserScan& scan, const ScanTruth&) override { scans.push_back(scan); }
    void OnRgbd(const RgbdFrame&, const FrameTruth&) override { ADD_FAILURE() << "rendered inline"; }
    void OnCameraShot(const CameraShot& shot) override { shots.push_back(shot); }
  } b;
  inline_sim.SetVelocityCommand(0.3, 0.4);
  deferred.SetVelocityCommand(0.3, 0.4);
  inline_sim.AdvanceTo(2.0, &a);
  deferred.AdvanceTo(2.0, &b);
  ASSERT_EQ(a.frames.size(), b.shots.size());
  ASSERT_GT(b.shots.size(), 20u);
  for (std::size_t i = 0; i < b.shots.size(); ++i) {
    RgbdFrame frame;
    FrameTruth truth;
    ASSERT_TRUE(deferred.RenderShot(b.shots[i], &frame, &truth));
    EXPECT_EQ(frame.stamp, a.frames[i].stamp);
    EXPECT_TRUE(frame.depth == a.frames[i].depth) << i;
    EXPECT_TRUE(frame.rgb == a.frames[i].rgb) << i;
  }
  // The rest of the output is the same as without deferring.
  ASSERT_EQ(a.scans.size(), b.scans.size());
  EXPECT_EQ(std::memcmp(a.scans.back().ranges.data(), b.scans.back().ranges.data(),
                        a.scans.back().ranges.size() * sizeof(float)),
            0);
}

TEST(Simulator, SensorsFireAtTheirRatesWithTruthAtEveryStamp) {
  const world::World w = Classroom();
  SimConfig c;
  c.lidar.rate_hz = 5.5;  // the A1's slow end
  c.camera.rate_hz = 30.0;
  Simulator sim(w, c);
  testing::Capture cap;
  sim.AdvanceTo(10.0, &cap);
  EXPECT_EQ(cap.scans.size(), 56u);    // t = 0, 1/5.5, ..., <= 10
  EXPECT_EQ(cap.frames.size(), 301u);
  EXPECT_EQ(cap.odometry.size(), 501u);
  for (std::size_t i = 1; i < cap.scans.size(); ++i) {
    EXPECT_NEAR(cap.scans[i].stamp - cap.scans[i - 1].stamp, 1.0 / 5.5, 1e-9);
  }
  // Every reading's stamp has a state with the same stamp and pose.
  std::size_t s = 0;
  for (const LaserScan& scan : cap.scans) {
    while (s < cap.states.size() && cap.states[s].stamp < scan.stamp) ++s;
    ASSERT_LT(s, cap.states.size());
    EXPECT_DOUBLE_EQ(cap.states[s].stamp, scan.stamp);
  }
  for (std::size_t i = 0; i < cap.frames.size(); ++i) {
    const Eigen::Vector3d cam = cap.frame_truths[i].map_from_camera.translation();
    const Rigid2& base = cap.frame_truths[i].map_from_base;
    EXPECT_NEAR(cam.z(), c.lidar_height + c.camera_mount.epsilon.z(), 1e-9);
    EXPECT_NEAR((cam.head<2>() - base.translation()).norm(), c.camera_mount.epsilon.head<2>().norm(), 1e-9);
  }
}

TEST(Simulator, TheBumperStopsTheBaseAtTheToyNotACellBeforeIt) {
  // A toy drum (r 0.12 m, 0.12 m high) ahead; the base (r 0.2 m) drives at
  // it. The bumper fires when the body touches the drum: its exact
  // geometry, not the 5 cm clearance grid (which grows solids up to a cell
  // and stopped the base 5 cm short).
  SimConfig config = testing::NoiselessConfig();
  config.camera_enabled = false;
  Simulator sim(testing::FlatWorld("objects:\n  - {type: cylinder, class: toy, name: drum, pose: [1.0, 0.03], radius: 0.12, height: 0.12}\n"),
                config);
  testing::Capture capture;
  double gap = 1e9;
  bool bumped = false;
  for (int k = 0; k < 600 && !bumped; ++k) {
    sim.SetVelocityCommand(0.2, 0.0);
    sim.AdvanceTo(sim.now() + 0.01, &capture);
    const WorldState s = sim.State();
    gap = (s.map_from_base.translation() - Eigen::Vector2d(1.0, 0.03)).norm() - 0.12 - config.base.footprint_radius;
    bumped = s.bumped;
  }
  ASSERT_TRUE(bumped);
  EXPECT_LT(gap, 0.01);
  EXPECT_GE(gap, 0.0);
}

TEST(Simulator, RejectsBadConfiguration) {
  const world::World w = Classroom();
  SimConfig c;
  c.camera.rate_hz = 0.0;
  EXPECT_THROW(Simulator(w, c), std::invalid_argument);
  c = SimConfig();
  c.lidar.range_min = 5.0;
  c.lidar.range_max = 1.0;
  EXPECT_THROW(Simulator(w, c), std::invalid_argument);
  c = SimConfig();
  c.camera.width = 2;
  EXPECT_THROW(Simulator(w, c), std::invalid_argument);
}

TEST(Simulator, LidarFromCameraIsSeed001DeltaEpsilon) {
  CameraMount m;
  m.epsilon = {0.1, -0.02, 0.3};
  m.pitch_deg = 0.0;
  const Eigen::Isometry3d t = m.LidarFromCamera();
  // The optical axis (z) looks along the laser's x; optical y (down) is -z.
  EXPECT_TRUE(t.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(t.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((t * Eigen::Vector3d::Zero()).isApprox(m.epsilon));
  EXPECT_NEAR(t.linear().determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace classmate::sim
