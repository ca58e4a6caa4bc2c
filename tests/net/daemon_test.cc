// classmate-robot as a process: command line, --world, restart.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <thread>

#include "engine/world/world_loader.h"
#include "net/builtin_robot.h"
#include "net/recording.h"
#include "raw_console.h"
#include "test_backend.h"

namespace classmate::net::testing {
namespace {

const std::string kDaemon = std::string(CLASSMATE_BINARY_DIR) + "/net/classmate-robot";
const std::string kWorld = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml";

/// Runs the daemon; reads its stdout until "listening on HOST:PORT".
class Daemon {
 public:
  explicit Daemon(std::vector<std::string> args) {
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      std::vector<char*> argv{const_cast<char*>(kDaemon.c_str())};
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(kDaemon.c_str(), argv.data());
      _exit(127);
    }
    close(out[1]);
    out_ = fdopen(out[0], "r");
    char line[512];
    while (out_ && std::fgets(line, sizeof(line), out_)) {
      const std::string s(line);
      output_ += s;
      const auto at = s.find("listening on ");
      if (at != std::string::npos) {
        port_ = static_cast<std::uint16_t>(std::stoi(s.substr(s.rfind(':') + 1)));
        break;
      }
    }
  }
  ~Daemon() {
    if (pid_ > 0 && !stopped_) Stop();
    if (out_) fclose(out_);
  }
  /// SIGTERM, then the exit status (or -1).
  int Stop() {
    stopped_ = true;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  /// Waits for the exit of a daemon that should not start.
  int Wait() {
    stopped_ = true;
    int status = 0;
    waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::uint16_t port() const { return port_; }
  const std::string& output() const { return output_; }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
  std::uint16_t port_ = 0;
  std::string output_;
  bool stopped_ = false;
};

TEST(RobotDaemon, ServesTheSimulatorAndTheClientReconnectsAfterARestart) {
  auto daemon = std::make_unique<Daemon>(std::vector<std::string>{
      "--world", kWorld, "--bind", "127.0.0.1", "--port", "0", "--pairing-key", kTestKey, "--seed", "2"});
  const std::uint16_t port = daemon->port();
  ASSERT_NE(port, 0) << daemon->output();
  Inbox inbox;  // outlives the client, whose io thread writes to it
  RobotClient client(TestClientConfig(port, "teacher", true));
  inbox.Attach(client);
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return inbox.Count(v1::RobotMessage::kScan) >= 3; }, 10.0));
  EXPECT_EQ(daemon->Stop(), 0);
  ASSERT_TRUE(WaitFor([&] { return client.state() != LinkState::kConnected; }, 3.0));

  daemon = std::make_unique<Daemon>(std::vector<std::string>{
      "--world", kWorld, "--bind", "127.0.0.1", "--port", std::to_string(port), "--pairing-key", kTestKey});
  ASSERT_EQ(daemon->port(), port) << daemon->output();
  ASSERT_TRUE(WaitFor([&] { return client.state() == LinkState::kConnected && client.Stats().connects == 2; }, 10.0));
  ASSERT_TRUE(WaitFor([&] { auto l = inbox.LastLease(); return l && l->held_by_you(); }, 5.0));
}

v1::SafetyProfile ProfileOf(std::uint16_t port, const std::string& key) {
  RawConsole raw(port);
  EXPECT_TRUE(raw.Handshake(key));
  for (int i = 0; i < 200; ++i) {  // the profile follows AuthOk and LeaseState
    auto m = raw.Receive(0.05);
    if (m && m->has_safety_profile()) return m->safety_profile();
  }
  ADD_FAILURE() << "no SafetyProfile from port " << port;
  return {};
}

TEST(RobotDaemon, TheDaemonAndTheConsolesBuiltinRobotGetTheSameSafetyConfiguration) {
  Daemon daemon({"--world", kWorld, "--bind", "127.0.0.1", "--port", "0", "--pairing-key", kTestKey});
  ASSERT_NE(daemon.port(), 0) << daemon.output();
  const world::World world = world::LoadWorldFile(kWorld);
  BuiltinRobot builtin(world, 1);  // as gui::ConsoleController starts it
  const v1::SafetyProfile from_daemon = ProfileOf(daemon.port(), kTestKey);
  const v1::SafetyProfile from_builtin = ProfileOf(builtin.port(), builtin.pairing_key());
  EXPECT_EQ(from_daemon.SerializeAsString(), from_builtin.SerializeAsString())
      << "daemon:\n" << from_daemon.DebugString() << "built-in:\n" << from_builtin.DebugString();
  // And it is the simulated base's: a 0.2 m disc, 0.1 s + its 50 ms latency.
  EXPECT_EQ(from_builtin.footprint_size(), 16);
  EXPECT_NEAR(from_builtin.corridor_front(), 0.2, 1e-12);
  EXPECT_NEAR(from_builtin.corridor_half_width(), 0.25, 1e-12);
  EXPECT_NEAR(from_builtin.reaction_time(), 0.15, 1e-12);
  EXPECT_NEAR(builtin.safety_config().reaction_time, 0.15, 1e-12);
}

TEST(RobotDaemon, ExplainsABadWorldAndAShortKey) {
  Daemon missing({"--world", "/nonexistent/world.yaml", "--port", "0", "--pairing-key", kTestKey});
  EXPECT_NE(missing.Wait(), 0);
  Daemon short_key({"--world", kWorld, "--port", "0", "--pairing-key", "short"});
  EXPECT_EQ(short_key.Wait(), 2);
  Daemon nothing({"--port", "0"});
  EXPECT_EQ(nothing.Wait(), 2);
  // A camera mount file cut in half (classmate calibrate --write's format).
  const std::string mount = ::testing::TempDir() + "classmate_mount_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(mount) << "camera_mount: {x: 0.05, y: 0, z: 0.4";
  Daemon bad_mount({"--world", kWorld, "--port", "0", "--pairing-key", kTestKey, "--camera-mount-file", mount});
  EXPECT_EQ(bad_mount.Wait(), 2);
  std::remove(mount.c_str());
}

TEST(RobotDaemon, StartsOnTheCameraMountFileItIsGiven) {
  const std::string mount = ::testing::TempDir() + "classmate_mount_ok_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(mount) << "camera_mount: {x: 0.07, y: -0.01, z: 0.42, roll_deg: 0, pitch_deg: 9, yaw_deg: 0}\n";
  Daemon daemon({"--world", kWorld, "--port", "0", "--pairing-key", kTestKey, "--camera-mount-file", mount});
  ASSERT_GT(daemon.port(), 0) << "the daemon did not start";
  std::remove(mount.c_str());
}


TEST(RobotDaemon, RefusesADamagedRecordingAtStart) {
  const std::string path = ::testing::TempDir() + "classmate_damaged_" + std::to_string(::getpid()) + ".cmrec";
  {
    RecordingWriter writer(path, 1, 0);
    writer.Write(1, "whole");
  }
  {
    std::ofstream append(path, std::ios::binary | std::ios::app);
    append << std::string(8, '\0') << std::string("\x7f\xff\xff\xff", 4) << "rest";
  }
  Daemon damaged({"--replay", path, "--port", "0", "--pairing-key", kTestKey});
  EXPECT_EQ(damaged.Wait(), 1);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace classmate::net::testing
