// classmate-robot --world: the simulator behind the link.
#include <gtest/gtest.h>

#include <mutex>
#include <thread>

#include "engine/world/world_loader.h"
#include "net/convert.h"
#include "net/sim_backend.h"
#include "test_backend.h"

namespace classmate::net::testing {
namespace {

using namespace std::chrono_literals;

TEST(SimulatedRobotLink, StreamsSimulatedSensorsAndDrives) {
  const world::World world = world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml");
  sim::SimConfig config;
  config.seed = 3;
  SimBackend backend(world, config);
  TestRobot robot(backend);
  std::mutex mutex;
  std::vector<v1::Odometry> odometry;
  int scans = 0, frames = 0, decoded = 0;
  RobotClient client(TestClientConfig(robot.port(), "teacher", true));  // after what its handler uses
  client.SetMessageHandler([&](const v1::RobotMessage& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (m.has_odometry()) odometry.push_back(m.odometry());
    if (m.has_scan()) {
      scans++;
      EXPECT_TRUE(FromProto(m.scan()).has_value());
    }
    if (m.has_rgbd()) {
      frames++;
      decoded += DecodeRgbd(m.rgbd()).has_value();
    }
  });
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().lease_held; }, 5.0));
  for (int i = 0; i < 30; ++i) {  // 1.5 s; slowly, turning, to stay clear of furniture
    client.SendVelocity(0.1, 0.3);
    std::this_thread::sleep_for(50ms);
  }
  std::this_thread::sleep_for(400ms);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_GT(odometry.size(), 40u);
  EXPECT_GT(scans, 8);
  EXPECT_GT(frames, 5);
  EXPECT_EQ(decoded, frames);
  // The wheels turned: odometry shows rotation and some travel.
  const auto& last = odometry.back().odom_from_base();
  EXPECT_GT(std::abs(last.theta()) + std::hypot(last.x(), last.y()), 0.1);
  EXPECT_EQ(robot.Snapshot().wheels.linear, 0.0);  // and stopped once commands ceased
}

TEST(SimulatedRobotLink, ProtectiveStopKeepsTheSimulatedBaseOffTheWall) {
  const world::World world = world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml");
  sim::SimConfig config;
  config.seed = 3;
  config.camera_enabled = false;
  SimBackend backend(world, config);
  TestRobot robot(backend);  // the server adapts its safety layer to the simulated base
  std::atomic<int> collisions{0};
  std::mutex mutex;
  double heading = 0.0, last_scan = -1.0;
  RobotClient client(TestClientConfig(robot.port(), "teacher", true));  // after what its handler uses
  client.SetMessageHandler([&](const v1::RobotMessage& m) {
    if (m.has_event() && m.event().code() == "collision") collisions++;
    std::lock_guard<std::mutex> lock(mutex);
    if (m.has_odometry()) heading = m.odometry().odom_from_base().theta();
    if (m.has_scan()) last_scan = m.scan().stamp();
  });
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().lease_held; }, 5.0));
  // From the charging dock (1, 1) turn round to face the wall at x = 0,
  // 0.8 m from the footprint's edge, then drive at it.
  auto facing_wall = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return std::abs(heading) > 3.0;
  };
  for (int i = 0; i < 200 && !facing_wall(); ++i) {
    client.SendVelocity(0.0, 1.0);
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(facing_wall());
  bool protective = false;
  for (int i = 0; i < 100 && !protective; ++i) {
    client.SendVelocity(0.5, 0.0);
    std::this_thread::sleep_for(50ms);
    protective = robot.Snapshot().protective_stop;
  }
  for (int i = 0; i < 20; ++i) {  // keep pushing: the robot must not creep on
    client.SendVelocity(0.5, 0.0);
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_TRUE(protective);
  EXPECT_TRUE(robot.LogContains("protective stop"));
  EXPECT_EQ(collisions.load(), 0);
  std::lock_guard<std::mutex> lock(mutex);
  const auto truth = backend.TrueMapFromBaseAt(last_scan);
  ASSERT_TRUE(truth.has_value());
  EXPECT_GT(truth->x - 0.2, 0.05);  // the footprint's edge stayed off the wall
  EXPECT_LT(truth->x - 0.2, 0.5);   // and it drove up to it
}

}  // namespace
}  // namespace classmate::net::testing
