// The acceptance tests of the robot link over loopback (docs/protocol.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include "net/handshake.h"
#include "raw_console.h"
#include "test_backend.h"

namespace classmate::net::testing {
namespace {

using namespace std::chrono_literals;

/// Sends `v` at 20 Hz for `seconds`.
void Drive(RobotClient& client, double v, double seconds) {
  for (double t = 0; t < seconds; t += 0.05) {
    client.SendVelocity(v, 0.0);
    std::this_thread::sleep_for(50ms);
  }
}

TEST(RobotLink, GoodHandshakeStreamsOdometryAndStatus) {
  KinematicBackend backend;
  TestRobot robot(backend);
  Inbox inbox;  // outlives the client, whose io thread writes to it
  RobotClient client(TestClientConfig(robot.port(), "teacher", false));
  inbox.Attach(client);
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return client.state() == LinkState::kConnected; }, 5.0));
  ASSERT_TRUE(WaitFor([&] {
    return inbox.Count(v1::RobotMessage::kOdometry) >= 10 && inbox.Count(v1::RobotMessage::kStatus) >= 2 &&
           inbox.Count(v1::RobotMessage::kHeartbeatAck) >= 2;
  }, 5.0));
  const LinkStats stats = client.Stats();
  EXPECT_EQ(stats.connects, 1u);
  EXPECT_EQ(stats.robot_name, "test robot");
  EXPECT_GT(stats.bytes, 0u);
  EXPECT_GT(stats.rtt_ms, 0.0);
  EXPECT_EQ(stats.dropped, 0u);
  EXPECT_TRUE(robot.LogContains("authenticated: 'teacher'"));
  EXPECT_EQ(robot.Snapshot().sessions, 1);
}

TEST(RobotLink, WrongKeyIsRejectedAndTheRobotNeverMoves) {
  KinematicBackend backend;
  TestRobot robot(backend);
  ClientConfig config = TestClientConfig(robot.port(), "intruder", true);
  config.pairing_key = "a guessed key that is wrong";
  RobotClient client(config);
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return client.state() == LinkState::kFailed; }, 5.0));
  EXPECT_FALSE(client.SendVelocity(0.5, 0.0));
  EXPECT_NE(client.Stats().last_error.find("wrong pairing key"), std::string::npos) << client.Stats().last_error;

  // A hand-made intruder sends its commands right behind a wrong proof.
  RawConsole raw(robot.port());
  ClientHandshake hs("another wrong key 0123456789", "raw intruder");
  ASSERT_TRUE(raw.SendBytes(EncodeFrame(hs.Start())));
  auto challenge = raw.ReceivePayload(2.0);
  ASSERT_TRUE(challenge);
  const HandshakeStep step = hs.OnFrame(*challenge);
  v1::ConsoleMessage lease, drive;
  lease.mutable_lease()->set_acquire(true);
  drive.mutable_velocity()->set_seq(1);
  drive.mutable_velocity()->set_linear(0.5);
  RecordCipher forged(std::string(32, 'f'), RecordCipher::kClientToServer);
  ASSERT_TRUE(raw.SendBytes(EncodeFrame(step.replies.at(0)) + EncodeFrame(lease.SerializeAsString()) +
                            EncodeFrame(forged.Seal(lease.SerializeAsString())) +
                            EncodeFrame(forged.Seal(drive.SerializeAsString()))));
  auto reply = raw.ReceivePayload(2.0);
  ASSERT_TRUE(reply);
  v1::Handshake error;
  ASSERT_TRUE(error.ParseFromString(*reply));
  EXPECT_EQ(error.error().code(), v1::AUTH_FAILED);
  EXPECT_TRUE(raw.WaitClosed(2.0));

  std::this_thread::sleep_for(200ms);
  const ServerSnapshot s = robot.Snapshot();
  EXPECT_EQ(s.auth_failures, 2u);
  EXPECT_EQ(s.accepted_commands, 0u);
  EXPECT_FALSE(s.lease_held);
  EXPECT_FALSE(backend.EverMoved());
}

TEST(RobotLink, OldProtocolVersionIsRejectedWithAMessage) {
  KinematicBackend backend;
  TestRobot robot(backend);
  ClientConfig config = TestClientConfig(robot.port(), "old console", false);
  config.min_version = config.max_version = 0;
  RobotClient client(config);
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return client.state() == LinkState::kFailed; }, 5.0));
  const std::string error = client.Stats().last_error;
  EXPECT_NE(error.find("protocol version mismatch: robot supports 1..1, console offered 0..0"), std::string::npos)
      << error;
  std::this_thread::sleep_for(300ms);  // no retry against an incompatible robot
  EXPECT_EQ(client.state(), LinkState::kFailed);
  EXPECT_EQ(client.Stats().connects, 0u);
  EXPECT_TRUE(WaitFor([&] { return robot.Snapshot().connections == 0; }, 2.0));
}

TEST(RobotLink, RobotStopsWithin300msWhenTheConsoleGoesSilent) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  v1::ConsoleMessage m;
  m.mutable_lease()->set_acquire(true);
  ASSERT_TRUE(raw.Send(m));
  for (std::uint64_t seq = 1; seq <= 30; ++seq) {  // 1.5 s at 20 Hz
    v1::ConsoleMessage v;
    v.mutable_velocity()->set_seq(seq);
    v.mutable_velocity()->set_linear(0.5);
    v.mutable_velocity()->set_ttl_ms(150);
    ASSERT_TRUE(raw.Send(v));
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_GT(backend.Wheels().linear, 0.4);
  // The console goes silent; its socket stays open (a frozen tablet, a dead Wi-Fi).
  ASSERT_TRUE(WaitFor([&] { return backend.Wheels().linear == 0.0; }, 2.0));
  // The backend gets its wheels before the control cycle publishes its
  // snapshot: wait for the snapshot, not just the wheels.
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().stopped_since >= 0.0; }, 1.0));
  const ServerSnapshot s = robot.Snapshot();
  EXPECT_LE(s.stopped_since - s.last_controller_input, 0.30);
  EXPECT_TRUE(robot.LogContains("watchdog"));
}

TEST(RobotLink, RobotStopsWithin300msWhenTheConsoleProcessIsKilled) {
  // Fork before any thread exists; the child is a console that drives until killed.
  int port_pipe[2];
  ASSERT_EQ(pipe(port_pipe), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(port_pipe[1]);
    std::uint16_t port = 0;
    if (read(port_pipe[0], &port, sizeof(port)) != sizeof(port)) _exit(1);
    RobotClient client(TestClientConfig(port, "doomed console", true));
    client.Start();
    for (;;) {
      client.SendVelocity(0.5, 0.0);
      std::this_thread::sleep_for(50ms);
    }
  }
  close(port_pipe[0]);
  KinematicBackend backend;
  TestRobot robot(backend);
  const std::uint16_t port = robot.port();
  ASSERT_EQ(write(port_pipe[1], &port, sizeof(port)), static_cast<ssize_t>(sizeof(port)));
  close(port_pipe[1]);
  const bool moving = WaitFor([&] { return backend.Wheels().linear > 0.4; }, 10.0);
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  ASSERT_TRUE(moving);
  ASSERT_TRUE(WaitFor([&] { return backend.Wheels().linear == 0.0; }, 2.0));
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().stopped_since >= 0.0; }, 1.0));  // see above
  const ServerSnapshot s = robot.Snapshot();
  EXPECT_LE(s.stopped_since - s.last_controller_input, 0.30);
  EXPECT_TRUE(WaitFor([&] { return !robot.Snapshot().lease_held; }, 2.0));
}

TEST(RobotLink, EstopLatchesThroughReconnects) {
  KinematicBackend backend;
  TestRobot robot(backend);
  {
    RobotClient first(TestClientConfig(robot.port(), "first", true));
    first.Start();
    ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().lease_held; }, 5.0));
    Drive(first, 0.3, 0.5);
    ASSERT_GT(backend.Wheels().linear, 0.0);
    ASSERT_TRUE(first.EngageEstop("child on the path"));
    ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().estop_latched; }, 2.0));
  }  // the console goes away
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().sessions == 0; }, 2.0));

  Inbox inbox;  // outlives the client, whose io thread writes to it
  RobotClient second(TestClientConfig(robot.port(), "second", true));
  inbox.Attach(second);
  second.Start();
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().lease_holder == "second"; }, 5.0));
  ASSERT_TRUE(WaitFor([&] { auto s = inbox.LastStatus(); return s && s->estop_latched(); }, 2.0));
  EXPECT_EQ(inbox.LastStatus()->mode(), v1::MODE_ESTOP);
  EXPECT_NE(inbox.LastStatus()->estop_reason().find("child on the path"), std::string::npos);
  Drive(second, 0.3, 0.5);
  EXPECT_EQ(backend.Wheels().linear, 0.0);
  EXPECT_TRUE(inbox.HasError(v1::ESTOP_LATCHED));
  EXPECT_TRUE(robot.LogContains("refused command"));

  ASSERT_TRUE(second.ReleaseEstop());
  ASSERT_TRUE(WaitFor([&] { return !robot.Snapshot().estop_latched; }, 2.0));
  Drive(second, 0.3, 0.6);
  EXPECT_GT(backend.Wheels().linear, 0.0);
}

TEST(RobotLink, ClientReconnectsAfterTheDaemonRestarts) {
  KinematicBackend backend;
  auto robot = std::make_unique<TestRobot>(backend);
  const std::uint16_t port = robot->port();
  std::atomic<int> backoffs{0};
  RobotClient client(TestClientConfig(port, "teacher", false));  // after what its handler uses
  client.SetStateHandler([&](LinkState s, const std::string&) { backoffs += s == LinkState::kBackingOff; });
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return client.state() == LinkState::kConnected; }, 5.0));
  robot.reset();
  ASSERT_TRUE(WaitFor([&] { return client.state() != LinkState::kConnected; }, 3.0));
  std::this_thread::sleep_for(300ms);  // a few failed attempts against a dead port
  robot = std::make_unique<TestRobot>(backend, port);
  ASSERT_TRUE(WaitFor([&] { return client.state() == LinkState::kConnected && client.Stats().connects == 2; }, 5.0));
  EXPECT_GE(backoffs.load(), 2);
}

TEST(RobotLink, SecondConsoleCannotStealTheLease) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RobotClient holder(TestClientConfig(robot.port(), "holder", true));
  holder.Start();
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().lease_holder == "holder"; }, 5.0));

  Inbox inbox;  // outlives the client, whose io thread writes to it
  RobotClient thief(TestClientConfig(robot.port(), "thief", true));
  inbox.Attach(thief);
  thief.Start();
  ASSERT_TRUE(WaitFor([&] { return inbox.HasError(v1::LEASE_HELD); }, 5.0));
  ASSERT_TRUE(thief.AcquireLease());
  Drive(thief, 0.4, 0.5);
  EXPECT_TRUE(inbox.HasError(v1::NOT_LEASE_HOLDER));
  EXPECT_FALSE(backend.EverMoved());
  EXPECT_EQ(robot.Snapshot().lease_holder, "holder");
  EXPECT_TRUE(robot.LogContains("refused command seq=1 from 'thief'"));
  // The thief may still watch.
  EXPECT_GT(inbox.Count(v1::RobotMessage::kOdometry), 5);

  ASSERT_TRUE(holder.ReleaseLease());
  ASSERT_TRUE(WaitFor([&] { return !robot.Snapshot().lease_held; }, 2.0));
  ASSERT_TRUE(thief.AcquireLease());
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().lease_holder == "thief"; }, 2.0));
  Drive(thief, 0.4, 0.5);
  EXPECT_TRUE(backend.EverMoved());
}

TEST(RobotLink, ProtectiveStopBeforeAWallSeenByTheRobotsLidar) {
  KinematicBackend::Options options;
  options.wall_x = 1.2;
  KinematicBackend backend(options);
  TestRobot robot(backend);
  Inbox inbox;  // outlives the client, whose io thread writes to it
  RobotClient client(TestClientConfig(robot.port(), "teacher", true));
  inbox.Attach(client);
  client.Start();
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().lease_held; }, 5.0));
  Drive(client, 0.5, 4.0);  // would reach x = 2 without the protective stop
  EXPECT_EQ(backend.Wheels().linear, 0.0);
  const double front = backend.Pose().x + BoundingBox(SafetyConfig{}.footprint).front;
  EXPECT_LT(front, 1.2);
  EXPECT_GT(front, 0.6);
  EXPECT_TRUE(inbox.HasError(v1::PROTECTIVE_STOP));
  EXPECT_TRUE(robot.LogContains("protective stop"));
}

}  // namespace
}  // namespace classmate::net::testing
