#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "net/recording.h"
#include "net/replay_backend.h"
#include "test_backend.h"

namespace classmate::net::testing {
namespace {

using namespace std::chrono_literals;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("classmate_link_" + std::to_string(::getpid()) + name)).string();
}

int CountOdometry(const std::string& path, double* duration) {
  RecordingReader reader(path);
  int n = 0;
  while (auto r = reader.Next()) {
    v1::RobotMessage m;
    if (m.ParseFromString(r->payload) && m.has_odometry()) ++n;
    *duration = r->time_ns * 1e-9;
  }
  return n;
}

std::string Record(double seconds) {
  const std::string path = TempPath("rec.cmrec");
  KinematicBackend::Options options;
  options.wall_x = 5.0;
  KinematicBackend backend(options);
  TestRobot robot(backend);
  RobotClient client(TestClientConfig(robot.port(), "recorder", false));
  client.Start();
  EXPECT_TRUE(WaitFor([&] { return client.state() == LinkState::kConnected; }, 5.0));
  EXPECT_TRUE(client.StartRecording(path));
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  EXPECT_TRUE(client.StopRecording());
  return path;
}

void ExpectReplay(const std::string& path, double speed, double min_fraction, double max_fraction) {
  double duration = 0.0;
  const int recorded = CountOdometry(path, &duration);
  ASSERT_GT(recorded, 20);
  ReplayBackend backend(path, speed);
  ASSERT_EQ(backend.error(), "");
  TestRobot robot(backend, 0, [](ServerConfig& c) { c.hold_backend_until_client = true; });
  std::this_thread::sleep_for(200ms);  // nothing is served before a console is there
  Inbox inbox;  // outlives the client, whose io thread writes to it
  RobotClient client(TestClientConfig(robot.port(), "viewer", false));
  inbox.Attach(client);
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return client.state() == LinkState::kConnected; }, 5.0));
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().backend_finished; }, 10.0));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(WaitFor([&] { return inbox.Count(v1::RobotMessage::kOdometry) == recorded; }, 2.0))
      << inbox.Count(v1::RobotMessage::kOdometry) << " of " << recorded;
  EXPECT_GT(inbox.Count(v1::RobotMessage::kScan), 3);
  EXPECT_GE(elapsed, duration * min_fraction);
  EXPECT_LE(elapsed, duration * max_fraction + 0.2);
  auto status = inbox.LastStatus();
  ASSERT_TRUE(status);
  EXPECT_EQ(status->mode(), v1::MODE_REPLAY);
}

TEST(RecordAndReplay, ReplaysEverythingAtTheRecordedPace) {
  const std::string path = Record(1.5);
  ExpectReplay(path, 1.0, 0.8, 1.3);
  std::remove(path.c_str());
}

TEST(RecordAndReplay, ReplaysFaster) {
  const std::string path = Record(1.5);
  ExpectReplay(path, 5.0, 0.1, 0.35);
  std::remove(path.c_str());
}

TEST(RecordAndReplay, AReplayedRobotRefusesToMove) {
  const std::string path = Record(0.5);
  ReplayBackend backend(path, 1.0);
  TestRobot robot(backend);
  Inbox inbox;  // outlives the client, whose io thread writes to it
  RobotClient client(TestClientConfig(robot.port(), "driver", true));
  inbox.Attach(client);
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().lease_held; }, 5.0));
  client.SendVelocity(0.3, 0.0);
  EXPECT_TRUE(WaitFor([&] { return inbox.HasError(v1::NOT_SUPPORTED); }, 2.0));
  EXPECT_TRUE(robot.LogContains("cannot move"));
  std::remove(path.c_str());
}


TEST(RecordAndReplay, ADamagedRecordingIsRefusedWithWhereItIsDamaged) {
  const std::string path = TempPath("damaged.cmrec");
  {
    RecordingWriter writer(path, 1, 0);
    v1::RobotMessage m;
    m.mutable_odometry()->set_stamp(1.0);
    writer.Write(1, m.SerializeAsString());
  }
  {
    std::ofstream append(path, std::ios::binary | std::ios::app);
    append << std::string(8, '\0') << std::string("\xff\xff\xff\xff", 4) << "rest";
  }
  ReplayBackend backend(path, 1.0);
  EXPECT_NE(backend.error().find("is damaged: record 2"), std::string::npos) << backend.error();
  EXPECT_TRUE(backend.Finished());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace classmate::net::testing
